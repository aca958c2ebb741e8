/* Detections matched to tracks: the assignment is optimal, a stream of
 * detections corrects a drifted box, tentative tracks wait for probation,
 * and tracks no detection confirms are dropped. */
#include <math.h>
#include <string.h>

#include "ct-assign.h"
#include "ct-check.h"
#include "scene.h"

START_TEST (test_assignment_is_optimal)
{
  /* Against every permutation of 6 columns, on random costs. */
  enum { N = 6 };
  ct_assign_scratch s;
  ck_assert (ct_assign_scratch_alloc (&s, N));
  ct_rng rng;
  ct_rng_seed (&rng, 3);
  for (int trial = 0; trial < 200; trial++) {
    double cost[N * N];
    for (int i = 0; i < N * N; i++)
      cost[i] = ct_rng_uniform (&rng);
    int out[N];
    ct_assign (cost, N, N, &s, out);
    double got = 0.0;
    int seen = 0;
    for (int r = 0; r < N; r++) {
      got += cost[r * N + out[r]];
      seen |= 1 << out[r];
    }
    ck_assert_int_eq (seen, (1 << N) - 1);
    /* Heap's algorithm over the permutations. */
    int perm[N], c[N] = { 0 };
    for (int i = 0; i < N; i++)
      perm[i] = i;
    double best = 0.0;
    for (int r = 0; r < N; r++)
      best += cost[r * N + perm[r]];
    for (int i = 1; i < N;) {
      if (c[i] < i) {
        int j = i % 2 ? c[i] : 0, t = perm[j];
        perm[j] = perm[i];
        perm[i] = t;
        double sum = 0.0;
        for (int r = 0; r < N; r++)
          sum += cost[r * N + perm[r]];
        best = fmin (best, sum);
        c[i]++;
        i = 1;
      } else {
        c[i++] = 0;
      }
    }
    ck_assert_double_le (got, best + 1e-9);
  }
  ct_assign_scratch_release (&s);
}
END_TEST

static ct_tracker *
tracker_reid (int probation, int reid_timeout)
{
  ct_params p;
  ct_params_init (&p);
  p.max_targets = 8;
  p.probation = probation;
  p.lost_timeout = 5;
  p.reid_timeout = reid_timeout;
  ct_rng rng;
  ct_rng_seed (&rng, 2);
  ct_tracker *t;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, NULL), CT_OK);
  return t;
}

static ct_tracker *
tracker (int probation)
{
  return tracker_reid (probation, 0);
}

static int
step (ct_tracker *t, scene *s, int f, const ct_box *dets, int n)
{
  scene_render (s, f);
  ct_frame fr = scene_frame (s);
  ct_gray_view g = scene_gray (s);
  ct_error err;
  ck_assert_msg (ct_tracker_process_detections (t, &fr, &g, dets, n, &err)
      == CT_OK, "%s", err.message);
  int listed;
  ct_tracker_get_tracks (t, &listed);
  return listed;
}

START_TEST (test_detections_correct_a_drifted_box)
{
  /* A box started 12 px off its object stays off on corners alone; with
   * the object's detection every third frame it comes onto it. */
  float error[2];
  for (int with = 0; with < 2; with++) {
    scene *s = scene_single (1.0f, 0.5f, 1.0f, 0.0f, 0.0f);
    ct_tracker *t = tracker (1);
    ct_box b = scene_truth (s, 0, 0);
    b.x += 12;
    b.y += 8;
    ck_assert_int_eq (ct_tracker_add_target (t, &b, 0, NULL, NULL), CT_OK);
    for (int f = 0; f < 40; f++) {
      ct_box truth = scene_truth (s, 0, f);
      step (t, s, f, &truth, with && f % 3 == 0 ? 1 : -1);
    }
    int n;
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    ck_assert_int_eq (n, 1);
    error[with] = box_centre_error (tr[0].box, scene_truth (s, 0, 39));
    printf ("drifted box, %s detections: centre error %.1f px\n",
        with ? "with" : "without", error[with]);
    ct_tracker_free (t);
    scene_free (s);
  }
  ck_assert_float_gt (error[0], 5.0f);
  ck_assert_float_lt (error[1], 3.0f);
}
END_TEST

START_TEST (test_tentative_until_probation)
{
  /* Probation 3: a detected object is listed from its third detection on;
   * a detection seen once (noise) never is, and is not reported dropped. */
  scene *s = scene_single (1.0f, 0.0f, 1.0f, 0.0f, 0.0f);
  ct_tracker *t = tracker (3);
  ct_box noise = { 10, 10, 20, 20 };
  for (int f = 0; f < 6; f++) {
    ct_box dets[2] = { scene_truth (s, 0, f), noise };
    int listed = step (t, s, f, dets, f == 0 ? 2 : 1);
    ck_assert_int_eq (listed, f >= 2 ? 1 : 0);
    int n_dropped;
    ct_tracker_get_dropped (t, &n_dropped);
    ck_assert_int_eq (n_dropped, 0);
  }
  ck_assert_int_eq (ct_tracker_n_targets (t), 1);
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

START_TEST (test_unconfirmed_track_is_dropped)
{
  /* Detection frames that find nothing drop a listed track after
   * lost_timeout (5) of them, and it is lost from the first; frames
   * without a detector (-1) do not. */
  scene *s = scene_single (1.0f, 0.0f, 1.0f, 0.0f, 0.0f);
  ct_tracker *t = tracker (1);
  ct_box b = scene_truth (s, 0, 0);
  step (t, s, 0, &b, 1);
  for (int f = 1; f < 20; f++)
    ck_assert_int_eq (step (t, s, f, NULL, -1), 1);
  int dropped_at = -1;
  for (int f = 20; f < 30 && dropped_at < 0; f++) {
    step (t, s, f, NULL, 0);
    /* Listed, but lost to the detector from its first miss. */
    int n;
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    ck_assert (n == 0 || tr[0].state == CT_TRACK_LOST);
    ct_tracker_get_dropped (t, &n);
    if (n == 1)
      dropped_at = f;
  }
  ck_assert_int_eq (dropped_at, 25);
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

START_TEST (test_part_of_a_track_starts_nothing)
{
  /* A walker split at the waist: his track takes the whole blob, and the
   * half of him that the detector sees apart starts no second track; a
   * blob elsewhere does. */
  scene *s = scene_single (1.0f, 0.0f, 1.0f, 0.0f, 0.0f);
  ct_tracker *t = tracker (1);
  for (int f = 0; f < 6; f++) {
    ct_box whole = scene_truth (s, 0, f), legs = whole;
    legs.y += whole.h / 2;
    legs.h = whole.h / 2;
    ct_box dets[2] = { whole, legs };
    step (t, s, f, f == 0 ? &whole : dets, f == 0 ? 1 : 2);
    ck_assert_int_eq (ct_tracker_n_targets (t), 1);
  }
  ct_box elsewhere = { 20, 200, 30, 30 };
  ct_box dets[2] = { scene_truth (s, 0, 6), elsewhere };
  step (t, s, 6, dets, 2);
  ck_assert_int_eq (ct_tracker_n_targets (t), 2);
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

START_TEST (test_group_blob_moves_no_track)
{
  /* Two walkers side by side, detected apart, then as one merged blob: the
   * track the blob matches keeps its own box instead of taking the
   * group's. */
  scene_object o[2] = {
    { 100, 140, 1.0f, 0.0f, 50, 60, 1.0f, 0.0f, 31 },
    { 156, 140, 1.0f, 0.0f, 50, 60, 1.0f, 0.0f, 32 } };
  scene *s = scene_of (352, 288, 5, o, 2);
  ct_tracker *t = tracker (1);
  for (int f = 0; f < 12; f++) {
    ct_box da = scene_truth (s, 0, f), db = scene_truth (s, 1, f);
    ct_box both = { da.x, da.y, db.x + db.w - da.x, da.h };
    ct_box apart[2] = { da, db };
    step (t, s, f, f < 8 ? apart : &both, f < 8 ? 2 : 1);
    if (f < 8)
      continue;
    int n;
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    ck_assert_int_eq (n, 2);
    for (int i = 0; i < n; i++) {
      float best = fmaxf (ct_box_iou (tr[i].box, da),
          ct_box_iou (tr[i].box, db));
      ck_assert_msg (best > 0.6f, "frame %d: track %u IoU %.2f", f,
          tr[i].id, best);
    }
  }
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

/* The id of the one listed track after frame f, 0 for none. */
static uint32_t
listed_id (ct_tracker *t, scene *s, int f, bool detected)
{
  ct_box b = scene_truth (s, 0, f);
  if (step (t, s, f, &b, detected ? 1 : 0) == 0)
    return 0;
  return ct_tracker_get_tracks (t, NULL)[0].id;
}

START_TEST (test_reid_after_occlusion)
{
  /* The detector misses the object for 12 frames: its track is dropped
   * after lost_timeout (5) of them. When it is seen again, the new track,
   * confirmed after probation (3), takes the old id back within
   * reid_timeout, and gets a new one without it or once it has passed. */
  static const struct
  {
    int reid_timeout, hidden;
    bool same;
  } cases[] = { {50, 12, true}, {0, 12, false}, {10, 30, false} };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    scene *s = scene_single (1.0f, 0.5f, 1.0f, 0.0f, 0.0f);
    ct_tracker *t = tracker_reid (3, cases[k].reid_timeout);
    int f = 0;
    uint32_t before = 0, after = 0;
    for (; f < 10; f++)
      before = listed_id (t, s, f, true);
    bool dropped = false;
    for (int end = f + cases[k].hidden; f < end; f++) {
      listed_id (t, s, f, false);
      int n;
      ct_tracker_get_dropped (t, &n);
      dropped |= n == 1;
    }
    for (int end = f + 3; f < end; f++)
      after = listed_id (t, s, f, true);
    ck_assert (dropped);
    ck_assert_uint_ne (before, 0);
    ck_assert_uint_ne (after, 0);
    ck_assert_msg ((after == before) == cases[k].same,
        "case %zu: id %u, then %u", k, before, after);
    ct_tracker_free (t);
    scene_free (s);
  }
}
END_TEST

START_TEST (test_bad_detections)
{
  scene *s = scene_single (1.0f, 0.0f, 1.0f, 0.0f, 0.0f);
  ct_tracker *t = tracker (1);
  scene_render (s, 0);
  ct_frame fr = scene_frame (s);
  ct_gray_view g = scene_gray (s);
  ct_box bad = { 10, 10, 0, 5 };
  ck_assert_int_eq (ct_tracker_process_detections (t, &fr, &g, &bad, 1,
          NULL), CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_process_detections (t, &fr, &g, NULL, 2,
          NULL), CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_n_targets (t), 0);
  /* More detections than max_targets: the first eight are taken. */
  ct_box many[20];
  for (int i = 0; i < 20; i++) {
    ct_box d = { 5.0f + 15 * i, 20, 12, 12 };
    many[i] = d;
  }
  ck_assert_int_eq (ct_tracker_process_detections (t, &fr, &g, many, 20,
          NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_n_targets (t), 8);
  int first;
  ck_assert_int_eq (ct_tracker_ignored_detections (t, &first), 12);
  ck_assert_int_eq (first, 8);
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

static Suite *
detections_suite (void)
{
  Suite *s = suite_create ("detections");
  TCase *tc = tcase_create ("detections");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_assignment_is_optimal);
  tcase_add_test (tc, test_detections_correct_a_drifted_box);
  tcase_add_test (tc, test_tentative_until_probation);
  tcase_add_test (tc, test_unconfirmed_track_is_dropped);
  tcase_add_test (tc, test_part_of_a_track_starts_nothing);
  tcase_add_test (tc, test_group_blob_moves_no_track);
  tcase_add_test (tc, test_reid_after_occlusion);
  tcase_add_test (tc, test_bad_detections);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (detections_suite)
