/* The detector-free start (auto_init = MOTION): an object that moves over
 * a textured background starts one track on it, under camera shake too;
 * a still scene starts none. */
#include "ct-check.h"
#include "scene.h"

/* Runs auto-init over frames of s; returns the listed tracks at the end
 * and the IoU of the first with object 0. */
static int
run (scene *s, int frames, float *iou)
{
  ct_params p;
  ct_params_init (&p);
  p.auto_init = CT_AUTO_INIT_MOTION;
  ct_rng rng;
  ct_rng_seed (&rng, 4);
  ct_tracker *t;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, NULL), CT_OK);
  int n = 0;
  *iou = 0.0f;
  for (int f = 0; f < frames; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    ct_error err;
    ck_assert_msg (ct_tracker_process (t, &fr, &g, &err) == CT_OK, "%s",
        err.message);
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    if (n > 0)
      *iou = ct_box_iou (tr[0].box, scene_truth (s, 0, f));
  }
  ct_tracker_free (t);
  return n;
}

START_TEST (test_moving_object_starts_a_track)
{
  static const float shake[] = { 0.0f, 1.5f };
  for (int k = 0; k < 2; k++) {
    scene *s = scene_single (2.0f, 0.5f, 1.0f, 0.0f, shake[k]);
    float iou;
    int n = run (s, 40, &iou);
    printf ("moving object, shake %.1f px: %d tracks, IoU %.2f\n", shake[k],
        n, iou);
    ck_assert_int_eq (n, 1);
    ck_assert_float_gt (iou, 0.3f);
    scene_free (s);
  }
}
END_TEST

START_TEST (test_still_scene_starts_nothing)
{
  scene *s = scene_single (0.0f, 0.0f, 1.0f, 0.0f, 0.0f);
  float iou;
  ck_assert_int_eq (run (s, 40, &iou), 0);
  scene_free (s);
  /* Shaking moves the whole image, the object with it: nothing moves
   * unlike the camera. */
  s = scene_single (0.0f, 0.0f, 1.0f, 0.0f, 1.5f);
  ck_assert_int_eq (run (s, 40, &iou), 0);
  scene_free (s);
}
END_TEST

static Suite *
autoinit_suite (void)
{
  Suite *s = suite_create ("autoinit");
  TCase *tc = tcase_create ("autoinit");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_moving_object_starts_a_track);
  tcase_add_test (tc, test_still_scene_starts_nothing);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (autoinit_suite)
