/* The thread pool of ct-pool.h. Workers sleep on a condition variable
 * between calls rather than spin: a frame's parallel part lasts a few
 * milliseconds, and several pipelines may share the cores. */
#include "ct-pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

struct ct_pool {
  int n_threads;            /* the caller included */
  pthread_t *threads;       /* n_threads - 1 workers */
  pthread_mutex_t lock;
  pthread_cond_t start, done;
  uint64_t generation;      /* one per ct_pool_run */
  int busy;                 /* workers not yet finished with this call */
  bool quit;

  ct_pool_fn fn;
  void *data;
  int n_items;
  atomic_int next;          /* the next item to take */
};

typedef struct {
  ct_pool *pool;
  int worker;
} worker_arg;

static void
drain (ct_pool *pool, int worker)
{
  for (;;) {
    int item = atomic_fetch_add_explicit (&pool->next, 1,
        memory_order_relaxed);
    if (item >= pool->n_items)
      return;
    pool->fn (pool->data, item, worker);
  }
}

static void *
worker_main (void *arg)
{
  worker_arg a = *(worker_arg *) arg;
  free (arg);
  ct_pool *pool = a.pool;
  uint64_t seen = 0;
  pthread_mutex_lock (&pool->lock);
  for (;;) {
    while (pool->generation == seen && !pool->quit)
      pthread_cond_wait (&pool->start, &pool->lock);
    if (pool->quit)
      break;
    seen = pool->generation;
    pthread_mutex_unlock (&pool->lock);
    drain (pool, a.worker);
    pthread_mutex_lock (&pool->lock);
    if (--pool->busy == 0)
      pthread_cond_signal (&pool->done);
  }
  pthread_mutex_unlock (&pool->lock);
  return NULL;
}

int
ct_pool_cores (void)
{
  long n = sysconf (_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int) n : 1;
}

ct_pool *
ct_pool_new (int n_threads)
{
  ct_pool *pool = calloc (1, sizeof *pool);
  if (pool == NULL)
    return NULL;
  pool->n_threads = 1;
  atomic_init (&pool->next, 0);
  if (n_threads <= 1)
    return pool;
  pool->threads = calloc ((size_t) n_threads - 1, sizeof *pool->threads);
  if (pool->threads == NULL) {
    free (pool);
    return NULL;
  }
  pthread_mutex_init (&pool->lock, NULL);
  pthread_cond_init (&pool->start, NULL);
  pthread_cond_init (&pool->done, NULL);
  for (int w = 1; w < n_threads; w++) {
    worker_arg *a = malloc (sizeof *a);
    if (a == NULL)
      break;
    a->pool = pool;
    a->worker = w;
    if (pthread_create (&pool->threads[w - 1], NULL, worker_main, a) != 0) {
      free (a);
      break;
    }
    pool->n_threads++;
  }
  return pool;
}

void
ct_pool_free (ct_pool *pool)
{
  if (pool == NULL)
    return;
  if (pool->threads != NULL) {
    pthread_mutex_lock (&pool->lock);
    pool->quit = true;
    pthread_cond_broadcast (&pool->start);
    pthread_mutex_unlock (&pool->lock);
    for (int w = 0; w < pool->n_threads - 1; w++)
      pthread_join (pool->threads[w], NULL);
    pthread_cond_destroy (&pool->start);
    pthread_cond_destroy (&pool->done);
    pthread_mutex_destroy (&pool->lock);
    free (pool->threads);
  }
  free (pool);
}

int
ct_pool_size (const ct_pool *pool)
{
  return pool != NULL ? pool->n_threads : 1;
}

void
ct_pool_run (ct_pool *pool, int n_items, ct_pool_fn fn, void *data)
{
  if (n_items <= 0)
    return;
  if (pool->n_threads == 1 || n_items == 1) {
    for (int i = 0; i < n_items; i++)
      fn (data, i, 0);
    return;
  }
  pthread_mutex_lock (&pool->lock);
  pool->fn = fn;
  pool->data = data;
  pool->n_items = n_items;
  atomic_store_explicit (&pool->next, 0, memory_order_relaxed);
  pool->busy = pool->n_threads - 1;
  pool->generation++;
  pthread_cond_broadcast (&pool->start);
  pthread_mutex_unlock (&pool->lock);
  drain (pool, 0);
  pthread_mutex_lock (&pool->lock);
  while (pool->busy > 0)
    pthread_cond_wait (&pool->done, &pool->lock);
  pthread_mutex_unlock (&pool->lock);
}
