/* The tracker on synthetic scenes with known truth: each test asserts a
 * figure, and prints it so that the log shows the margin. */
#include <math.h>
#include <stdio.h>

#include "ct-check.h"
#include "scene.h"

static ct_params
defaults (void)
{
  ct_params p;
  ct_params_init (&p);
  return p;
}

/* The paper's filter alone, for the effects of its own values: the colour
 * search would mask them. */
static ct_params
paper_filter (void)
{
  ct_params p = defaults ();
  p.colour_search = CT_COLOUR_SEARCH_OFF;
  return p;
}

static scene_result
run_one (scene *s, const ct_params *p, int frames, const char *what)
{
  scene_result r[1];
  ck_assert_int_eq (scene_run (s, p, 1, frames, r, NULL, NULL), 0);
  printf ("%-28s mean error %6.2f px, final IoU %.2f, final error %6.2f, "
      "listed %d/%d\n", what, r[0].mean_error, r[0].final_iou,
      r[0].final_error, r[0].frames_listed, frames);
  return r[0];
}

/* Listed on each of 100 frames, its centre within 2 px on average; frees
 * s. */
static void
assert_follows (scene *s, const ct_params *p, const char *what)
{
  scene_result r = run_one (s, p, 100, what);
  ck_assert_int_eq (r.frames_listed, 100);
  ck_assert_double_le (r.mean_error, 2.0);
  scene_free (s);
}

START_TEST (test_translation)
{
  ct_params p = defaults ();
  assert_follows (scene_single (1.5f, 0.3f, 1.0f, 0.0f, 0.0f), &p,
      "translation");
}
END_TEST

START_TEST (test_large_translation)
{
  /* A box this large (ellipse over 4 x 6400 px) seeks its new corners on
   * pyramid level 1 (lib/ct-tracker.c); its corners alone, without the
   * colour search, must follow it as a small box's do. */
  scene_object o = { 200, 240, 1.5f, 0.3f, 240, 200, 1.0f, 0.0f, 11 };
  ct_params p = paper_filter ();
  assert_follows (scene_of (640, 480, 7, &o, 1), &p, "large translation");
}
END_TEST

START_TEST (test_scale_2x)
{
  scene *s = scene_single (0.0f, 0.0f, powf (2.0f, 1.0f / 99.0f), 0.0f, 0.0f);
  ct_params p = defaults ();
  /* The rectangle following its corners, as in the paper. */
  p.scale_gain = 1.0;
  scene_result r = run_one (s, &p, 100, "scale 2x, scale gain 1");
  ck_assert_float_ge (r.final_iou, 0.7f);
  /* The default takes a quarter of each frame's change: the box grows, but
   * lags (one that kept its size would end at IoU 0.25). */
  p = defaults ();
  r = run_one (s, &p, 100, "scale 2x, default gain");
  ck_assert_float_ge (r.final_iou, 0.3f);
  scene_free (s);
}
END_TEST

START_TEST (test_rotation_90)
{
  scene *s = scene_single (0.3f, 0.0f, 1.0f, (float) M_PI / 2 / 99, 0.0f);
  ct_params p = defaults ();
  scene_result r = run_one (s, &p, 100, "rotation 90 deg");
  /* Still on target: centre inside the object, most of the box shared. */
  ck_assert_float_le (r.final_error, 10.0f);
  ck_assert_float_ge (r.final_iou, 0.5f);
  ck_assert_int_ne (r.final_state, CT_TRACK_LOST);
  scene_free (s);
}
END_TEST

START_TEST (test_camera_shake)
{
  scene *s = scene_single (1.5f, 0.3f, 1.0f, 0.0f, 5.0f);
  ct_params p = defaults ();
  scene_result r = run_one (s, &p, 100, "camera shake 5 px");
  ck_assert_int_eq (r.frames_listed, 100);
  ck_assert_double_le (r.mean_error, 4.0);
  scene_free (s);
}
END_TEST

START_TEST (test_crossing)
{
  scene *s = scene_crossing ();
  ct_params p = defaults ();
  for (uint64_t seed = 1; seed <= 3; seed++) {
    scene_result r[2];
    ck_assert_int_eq (scene_run (s, &p, seed, 120, r, NULL, NULL), 0);
    for (int i = 0; i < 2; i++) {
      printf ("crossing seed %d %c: id %u mean error %.2f px, final %.2f px, "
          "listed %d/120, nearest-id switches %d\n", (int) seed, 'A' + i,
          r[i].id, r[i].mean_error, r[i].final_error, r[i].frames_listed,
          r[i].id_switches);
      ck_assert_int_eq (r[i].frames_listed, 120);
      ck_assert_int_eq (r[i].id_switches, 0);
      ck_assert_double_le (r[i].mean_error, 6.0);
    }
  }
  scene_free (s);
}
END_TEST

/* An object that leaves the frame at frame 34 ((352 - 250) / 3), with
 * lost_timeout LEAVING_TIMEOUT; with_other adds a second object that stays
 * in view, far from the first's path. r holds both objects' results. */
enum { LEAVING_TIMEOUT = 10 };

static void
run_leaving (bool with_other, const char *label, scene_result *r)
{
  scene_object o[2] = { { 250, 140, 3.0f, 0.0f, 50, 40, 1.0f, 0.0f, 31 },
    { 60, 220, 0.0f, 0.0f, 50, 40, 1.0f, 0.0f, 32 } };
  scene *s = scene_of (352, 288, 3, o, with_other ? 2 : 1);
  ct_params p = defaults ();
  p.lost_timeout = LEAVING_TIMEOUT;
  ck_assert_int_eq (scene_run (s, &p, 1, 90, r, NULL, NULL), 0);
  printf ("%s: lost at %d, dropped at %d, listed %d/90\n", label,
      r[0].first_lost, r[0].dropped_at, r[0].frames_listed);
  ck_assert_int_ge (r[0].first_lost, 25);
  ck_assert_int_le (r[0].first_lost, 40);
  scene_free (s);
}

START_TEST (test_leaves_frame)
{
  scene_result r[2];
  run_leaving (true, "leaving", r);
  ck_assert_int_eq (r[0].dropped_at, r[0].first_lost + LEAVING_TIMEOUT);
  ck_assert_int_eq (r[1].dropped_at, -1);
}
END_TEST

START_TEST (test_leaves_frame_alone)
{
  /* A target alone in the tracker has no other to come back on: it is
   * kept, and reported lost, however long it stays lost. */
  scene_result r[1];
  run_leaving (false, "leaving alone", r);
  ck_assert_int_eq (r[0].dropped_at, -1);
  ck_assert_int_eq (r[0].frames_listed, 90);
  ck_assert_int_eq (r[0].final_state, CT_TRACK_LOST);
}
END_TEST

START_TEST (test_determinism)
{
  scene *s = scene_single (1.5f, 0.3f, 1.0f, 0.02f, 2.0f);
  ct_params p = defaults ();
  ct_rng ra, rb, rc;
  ct_rng_seed (&ra, 5);
  ct_rng_seed (&rb, 5);
  ct_rng_seed (&rc, 6);
  ct_tracker *a, *b, *c;
  ck_assert_int_eq (ct_tracker_new (&p, &ra, &a, NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_new (&p, &rb, &b, NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_new (&p, &rc, &c, NULL), CT_OK);
  ct_box box = scene_truth (s, 0, 0);
  ck_assert_int_eq (ct_tracker_add_target (a, &box, 0, NULL, NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_add_target (b, &box, 0, NULL, NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_add_target (c, &box, 0, NULL, NULL), CT_OK);
  int differ = 0;
  for (int f = 0; f < 40; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    ck_assert_int_eq (ct_tracker_process (a, &fr, &g, NULL), CT_OK);
    ck_assert_int_eq (ct_tracker_process (b, &fr, &g, NULL), CT_OK);
    ck_assert_int_eq (ct_tracker_process (c, &fr, &g, NULL), CT_OK);
    int na, nb, nc;
    const ct_track *ta = ct_tracker_get_tracks (a, &na);
    const ct_track *tb = ct_tracker_get_tracks (b, &nb);
    const ct_track *tc = ct_tracker_get_tracks (c, &nc);
    ck_assert_int_eq (na, 1);
    ck_assert_int_eq (nb, 1);
    ck_assert_mem_eq (&ta[0].box, &tb[0].box, sizeof ta[0].box);
    ck_assert_mem_eq (ta[0].corners, tb[0].corners,
        (size_t) ta[0].n_corners * sizeof *ta[0].corners);
    ck_assert_float_eq (ta[0].confidence, tb[0].confidence);
    differ += nc == 1 && memcmp (&ta[0].box, &tc[0].box, sizeof ta[0].box);
  }
  /* Another seed draws other particles. */
  ck_assert_int_gt (differ, 0);
  ct_tracker_free (a);
  ct_tracker_free (b);
  ct_tracker_free (c);
  scene_free (s);
}
END_TEST

/* ---- the effect of the values the paper leaves open ---- */

START_TEST (test_effect_proposal_correction)
{
  /* Dividing by q (eq. 1) favours the particles the proposal made least
   * likely; on a plain translation it spreads the estimate. Measured, not
   * assumed: docs/parameters.md reports the figures. */
  scene *s = scene_single (1.5f, 0.3f, 1.0f, 0.0f, 0.0f);
  ct_params p = paper_filter ();
  p.proposal_correction = 0;
  scene_result off = run_one (s, &p, 100, "proposal correction off");
  p.proposal_correction = 1;
  scene_result on = run_one (s, &p, 100, "proposal correction on");
  ck_assert_double_lt (off.mean_error, on.mean_error);
  scene_free (s);
}
END_TEST

START_TEST (test_effect_resample_threshold)
{
  scene *s = scene_single (1.5f, 0.3f, 1.0f, 0.0f, 0.0f);
  ct_params p = paper_filter ();
  double errors[3];
  double thresholds[3] = { 0.0, 2.0, 1000.0 };
  for (int i = 0; i < 3; i++) {
    p.resample_threshold = thresholds[i];
    char what[64];
    snprintf (what, sizeof what, "resample threshold %g", thresholds[i]);
    errors[i] = run_one (s, &p, 100, what).mean_error;
  }
  /* Resampling every frame and at the default both track; never resampling
   * lets the particles degenerate and drift. */
  ck_assert_double_le (errors[0], 2.0);
  ck_assert_double_le (errors[1], 2.0);
  ck_assert_double_gt (errors[2], errors[1]);
  scene_free (s);
}
END_TEST

START_TEST (test_effect_alpha)
{
  /* Shape alone, colour alone and the mix all follow a textured object. */
  scene *s = scene_single (1.5f, 0.3f, 1.0f, 0.0f, 0.0f);
  ct_params p = defaults ();
  double alphas[3] = { 0.0, 0.5, 1.0 };
  for (int i = 0; i < 3; i++) {
    p.alpha = alphas[i];
    char what[64];
    snprintf (what, sizeof what, "alpha %g", alphas[i]);
    ck_assert_double_le (run_one (s, &p, 100, what).mean_error, 4.0);
  }
  scene_free (s);
}
END_TEST

static Suite *
scenes_suite (void)
{
  Suite *s = suite_create ("scenes");
  TCase *motion = tcase_create ("motion");
  tcase_set_timeout (motion, 120);
  tcase_add_test (motion, test_translation);
  tcase_add_test (motion, test_large_translation);
  tcase_add_test (motion, test_scale_2x);
  tcase_add_test (motion, test_rotation_90);
  tcase_add_test (motion, test_camera_shake);
  suite_add_tcase (s, motion);
  TCase *multi = tcase_create ("multi");
  tcase_set_timeout (multi, 120);
  tcase_add_test (multi, test_crossing);
  tcase_add_test (multi, test_leaves_frame);
  tcase_add_test (multi, test_leaves_frame_alone);
  tcase_add_test (multi, test_determinism);
  suite_add_tcase (s, multi);
  TCase *effects = tcase_create ("effects");
  tcase_set_timeout (effects, 300);
  tcase_add_test (effects, test_effect_proposal_correction);
  tcase_add_test (effects, test_effect_resample_threshold);
  tcase_add_test (effects, test_effect_alpha);
  suite_add_tcase (s, effects);
  return s;
}

CT_CHECK_MAIN (scenes_suite)
