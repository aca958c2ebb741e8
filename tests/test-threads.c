/* Targets stepped on several threads: the pool runs every item once, and
 * the tracks are byte for byte the same for any number of threads. */
#include <stdatomic.h>
#include <stdbool.h>
#include <string.h>

#include "ct-check.h"
#include "ct-pool.h"
#include "scene.h"

enum { N_ITEMS = 1000 };

static atomic_int visits[N_ITEMS];
static atomic_int worker_seen[8];

static void
visit (void *data, int item, int worker)
{
  atomic_fetch_add (&visits[item], 1);
  atomic_fetch_add (&worker_seen[worker], 1);
  atomic_store ((atomic_int *) data, 1);
}

START_TEST (test_pool_runs_each_item_once)
{
  for (int threads = 1; threads <= 4; threads++) {
    ct_pool *pool = ct_pool_new (threads);
    ck_assert_ptr_nonnull (pool);
    ck_assert_int_ge (ct_pool_size (pool), 1);
    ck_assert_int_le (ct_pool_size (pool), threads);
    for (int round = 0; round < 50; round++) {
      for (int i = 0; i < N_ITEMS; i++)
        atomic_store (&visits[i], 0);
      for (int w = 0; w < 8; w++)
        atomic_store (&worker_seen[w], 0);
      atomic_int touched = 0;
      int n = round % 2 ? N_ITEMS : round;
      ct_pool_run (pool, n, visit, &touched);
      for (int i = 0; i < N_ITEMS; i++)
        ck_assert_int_eq (atomic_load (&visits[i]), i < n ? 1 : 0);
      int total = 0;
      for (int w = 0; w < 8; w++) {
        if (w >= ct_pool_size (pool))
          ck_assert_int_eq (atomic_load (&worker_seen[w]), 0);
        total += atomic_load (&worker_seen[w]);
      }
      ck_assert_int_eq (total, n);
      ck_assert_int_eq (atomic_load (&touched), n > 0);
    }
    ct_pool_free (pool);
  }
  ck_assert_int_ge (ct_pool_cores (), 1);
}
END_TEST

/* Twelve objects on crossing paths, so that occlusion areas and features
 * held by other targets both come into play. */
static scene *
crowd (void)
{
  scene *s = scene_new (352, 288, 23);
  for (int i = 0; i < 12; i++) {
    scene_object o = { 40.0f + 25.0f * i, 60.0f + 15.0f * (i % 4),
      i % 2 ? 1.5f : -1.2f, 0.6f * (i % 3 - 1), 36, 30, 1.0f, 0.0f,
      200u + (uint32_t) i };
    scene_add_object (s, &o);
  }
  scene_set_shake (s, 0.5f);
  return s;
}

enum { FRAMES = 60, MAX_ROWS = 12 * FRAMES };

/* Every track field and corner of every frame, as bytes. */
typedef struct {
  ct_track track;
  ct_corner corners[8];
} row;

/* With extras, the camera's motion is on and every third frame brings the
 * objects' boxes as detections, so that the serial parts those add run
 * too. */
static int
run (scene *s, int n_threads, bool extras, row *rows)
{
  ct_params p;
  ct_params_init (&p);
  p.n_threads = n_threads;
  p.camera_motion = extras;
  ct_rng rng;
  ct_rng_seed (&rng, 7);
  ct_tracker *t;
  ct_error err;
  ck_assert_msg (ct_tracker_new (&p, &rng, &t, &err) == CT_OK, "%s",
      err.message);
  for (int i = 0; i < scene_n_objects (s); i++) {
    ct_box b = scene_truth (s, i, 0);
    ck_assert_int_eq (ct_tracker_add_target (t, &b, 0, NULL, NULL), CT_OK);
  }
  int n_rows = 0;
  for (int f = 0; f < FRAMES; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    ct_box dets[12];
    int n_dets = extras && f % 3 == 0 ? scene_n_objects (s) : -1;
    for (int i = 0; i < n_dets; i++)
      dets[i] = scene_truth (s, i, f);
    ck_assert_msg (ct_tracker_process_detections (t, &fr, &g, dets, n_dets,
            &err) == CT_OK, "%s", err.message);
    int n;
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    for (int k = 0; k < n && n_rows < MAX_ROWS; k++) {
      row *r = &rows[n_rows++];
      memset (r, 0, sizeof *r);
      r->track = tr[k];
      r->track.corners = NULL;
      memcpy (r->corners, tr[k].corners, (size_t) tr[k].n_corners
          * sizeof *tr[k].corners);
    }
  }
  ct_tracker_free (t);
  return n_rows;
}

START_TEST (test_tracks_do_not_depend_on_threads)
{
  static row one[MAX_ROWS], many[MAX_ROWS];
  scene *s = crowd ();
  for (int extras = 0; extras < 2; extras++) {
    int n_one = run (s, 1, extras, one);
    ck_assert_int_gt (n_one, 6 * FRAMES);
    for (int threads = 2; threads <= 4; threads += 2) {
      int n = run (s, threads, extras, many);
      ck_assert_int_eq (n, n_one);
      for (int i = 0; i < n; i++)
        ck_assert_msg (memcmp (&one[i], &many[i], sizeof one[i]) == 0,
            "%d threads%s: row %d (id %u) differs from 1 thread", threads,
            extras ? " with detections" : "", i, many[i].track.id);
    }
  }
  scene_free (s);
}
END_TEST

static Suite *
threads_suite (void)
{
  Suite *s = suite_create ("threads");
  TCase *tc = tcase_create ("threads");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_pool_runs_each_item_once);
  tcase_add_test (tc, test_tracks_do_not_depend_on_threads);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (threads_suite)
