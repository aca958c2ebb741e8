/* A small pool of threads for the per-target part of a frame: the caller and
 * n - 1 workers share the items of one call, each taken once. Plain POSIX
 * threads, so the core depends on nothing but libc. */
#ifndef CT_POOL_H
#define CT_POOL_H

typedef struct ct_pool ct_pool;

/* Runs item `item` on thread `worker` (0 is the caller, then 1..n-1): each
 * worker owns its scratch, indexed by it. */
typedef void (*ct_pool_fn) (void *data, int item, int worker);

/* A pool of n_threads threads in all, the caller included; n_threads <= 1
 * creates no thread. Threads that cannot be started are left out, which
 * changes only the speed: ct_pool_size says how many there are. NULL only
 * when out of memory. */
ct_pool *ct_pool_new (int n_threads);
void ct_pool_free (ct_pool *pool);

/* Threads in the pool, the caller included: at least 1. */
int ct_pool_size (const ct_pool *pool);

/* Calls fn for every item of [0, n_items), spread over the pool, and
 * returns when all are done. Not reentrant: one call at a time. */
void ct_pool_run (ct_pool *pool, int n_items, ct_pool_fn fn, void *data);

/* The machine's online cores, at least 1. */
int ct_pool_cores (void);

#endif
