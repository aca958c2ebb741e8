/* The detector-free start (auto_init = MOTION): an object that moves over
 * a textured background starts one track on it, under camera shake too;
 * a still scene starts none; and a group's box grows to the whole of the
 * object that changed with it (ct-moving.h). */
#include "ct-check.h"
#include "ct-moving.h"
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

enum { EXT_W = 240, EXT_H = 200 };

/* Frame t of a textured background the camera moves by cam a frame and a
 * textured 16x48 object at (60 + step t, 70) on the background's pixels,
 * whose frame box is written to truth. */
static void
render_extent (uint8_t *px, int t, ct_pt cam, float step, ct_box *truth)
{
  ct_box o = { 60.0f + step * t + cam.x * t, 70.0f + cam.y * t, 16, 48 };
  for (int y = 0; y < EXT_H; y++)
    for (int x = 0; x < EXT_W; x++) {
      float u = x - cam.x * t, v = y - cam.y * t;
      bool inside = x >= o.x && x < o.x + o.w && y >= o.y && y < o.y + o.h;
      float n = inside ? scene_noise (9, x - o.x, y - o.y, 3.0f)
          : scene_noise (8, u, v, 5.0f);
      px[y * EXT_W + x] = (uint8_t) (30.0f + 200.0f * n);
    }
  *truth = o;
}

/* The extent of the object's middle third at frame 2 of three: the extent
 * reaches the seed's own size past it at most. */
static ct_box
extent_of (ct_pt cam, float step, ct_box *truth)
{
  static uint8_t px[EXT_H * EXT_W];
  ct_moving m = { 0 };
  ct_gray_view g = { px, EXT_W, EXT_H, EXT_W };
  for (int t = 0; t < 2; t++) {
    render_extent (px, t, cam, step, truth);
    ck_assert (!ct_moving_begin (&m, &g, cam));
    ck_assert (ct_moving_keep (&m, &g, cam));
  }
  render_extent (px, 2, cam, step, truth);
  ck_assert (ct_moving_begin (&m, &g, cam));
  ct_box seed = { truth->x, truth->y + truth->h / 3, truth->w,
    truth->h / 3 };
  ct_pt motion = { step + cam.x, cam.y };
  ct_box b = ct_moving_extent (&m, &g, cam, seed, motion, 2.0f, 15.0f);
  ct_moving_release (&m);
  return b;
}

START_TEST (test_extent_covers_the_moving_object)
{
  /* Still, and a camera's motion of a fraction of a pixel on each axis. */
  static const ct_pt cams[] = { { 0.0f, 0.0f }, { 2.5f, -1.5f } };
  for (int k = 0; k < 2; k++) {
    ct_box truth, b = extent_of (cams[k], 8.0f, &truth);
    float iou = ct_box_iou (b, truth);
    printf ("extent, camera (%.1f, %.1f): %.0fx%.0f at (%.0f, %.0f), "
        "IoU %.2f\n", cams[k].x, cams[k].y, b.w, b.h, b.x, b.y, iou);
    /* The seed held a third; the double difference leaves no ghost. */
    ck_assert_float_gt (iou, 0.8f);
  }
}
END_TEST

START_TEST (test_extent_of_a_still_object_is_its_seed)
{
  /* The object moves with the camera only: nothing changed unlike it. */
  ct_box truth, b = extent_of ((ct_pt) { 2.5f, -1.5f }, 0.0f, &truth);
  ct_box seed = { truth.x, truth.y + truth.h / 3, truth.w, truth.h / 3 };
  ck_assert_float_eq (b.x, seed.x);
  ck_assert_float_eq (b.y, seed.y);
  ck_assert_float_eq (b.w, seed.w);
  ck_assert_float_eq (b.h, seed.h);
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
  tcase_add_test (tc, test_extent_covers_the_moving_object);
  tcase_add_test (tc, test_extent_of_a_still_object_is_its_seed);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (autoinit_suite)
