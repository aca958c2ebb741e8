/* The tracker's public contract: arguments, ids, lifecycle, errors. */
#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "ct-check.h"
#include "scene.h"

static ct_params params;
static ct_rng rng;
static ct_tracker *tracker;
static scene *sc;

static void
setup (void)
{
  ct_params_init (&params);
  params.max_targets = 4;
  ct_rng_seed (&rng, 1);
  ck_assert_int_eq (ct_tracker_new (&params, &rng, &tracker, NULL), CT_OK);
  scene_object o = { 60, 60, 1.0f, 0.0f, 40, 30, 1.0f, 0.0f, 5 };
  sc = scene_of (160, 120, 4, &o, 1);
}

static void
teardown (void)
{
  ct_tracker_free (tracker);
  scene_free (sc);
}

static void
step (int f)
{
  scene_render (sc, f);
  ct_frame fr = scene_frame (sc);
  ct_gray_view g = scene_gray (sc);
  ct_error err;
  ck_assert_msg (ct_tracker_process (tracker, &fr, &g, &err) == CT_OK, "%s",
      err.message);
}

START_TEST (test_bad_params)
{
  ct_params p;
  ct_params_init (&p);
  ck_assert_int_eq (ct_params_validate (&p, NULL), CT_OK);
  ct_error err;
  ct_tracker *t = NULL;
  p.n_corners = 0;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, &err), CT_ERR_INVALID);
  ck_assert_ptr_null (t);
  ck_assert_ptr_nonnull (strstr (err.message, "n_corners"));
  ct_params_init (&p);
  p.alpha = 1.5;
  ck_assert_int_eq (ct_params_validate (&p, &err), CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "alpha"));
  ct_params_init (&p);
  p.sigma = NAN;
  ck_assert_int_eq (ct_params_validate (&p, &err), CT_ERR_INVALID);
  ct_params_init (&p);
  p.klt.pyramid_levels = 20;
  ck_assert_int_eq (ct_params_validate (&p, &err), CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "pyramid_levels"));
  ct_params_init (&p);
  ck_assert_int_eq (ct_tracker_new (&p, NULL, &t, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_new (&p, &rng, NULL, &err), CT_ERR_INVALID);
  ck_assert_str_eq (ct_status_name (CT_ERR_FULL), "tracker full");
}
END_TEST

START_TEST (test_range_table)
{
  /* Every field of the table: its default inside, each end accepted, a
   * step past either end refused and named. */
  int n;
  const ct_param_range *r = ct_params_ranges (&n);
  ck_assert_int_ge (n, 25);
  for (int i = 0; i < n; i++) {
    ck_assert_ptr_eq (ct_params_find_range (r[i].name), &r[i]);
    ct_params p;
    ct_params_init (&p);
    double def = ct_params_get (&p, &r[i]);
    ck_assert_msg (def >= r[i].min && def <= r[i].max, "%s", r[i].name);
    double step = r[i].type == CT_PARAM_INT ? 1.0 : 1e-3 * (1 + r[i].max);
    double ends[2] = { r[i].min, r[i].max };
    for (int e = 0; e < 2; e++) {
      ct_params_set (&p, &r[i], ends[e]);
      ck_assert_msg (ct_params_validate (&p, NULL) == CT_OK, "%s", r[i].name);
      ct_error err;
      ct_params_set (&p, &r[i], ends[e] + (e ? step : -step));
      ck_assert_int_eq (ct_params_validate (&p, &err), CT_ERR_INVALID);
      ck_assert_msg (strstr (err.message, r[i].name) != NULL, "%s: %s",
          r[i].name, err.message);
    }
  }
  ck_assert_ptr_null (ct_params_find_range ("no_such_field"));
  /* A double far past int is clamped on the way in, never cast as is. */
  ct_params p;
  ct_params_init (&p);
  ct_params_set (&p, ct_params_find_range ("n_particles"), 1e300);
  ck_assert_int_eq (p.n_particles, INT_MAX);
}
END_TEST

START_TEST (test_add_rejects_bad_boxes)
{
  ct_error err;
  ct_box zero = { 10, 10, 0, 20 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &zero, 0, NULL, &err),
      CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "1x1 px"));
  ct_box nan = { NAN, 10, 10, 10 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &nan, 0, NULL, &err),
      CT_ERR_INVALID);
  /* Beyond what a float counts in whole pixels (it crashed the colour
   * search), and under a pixel (never published). */
  ct_box far = { 3e9f, 10, 10, 10 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &far, 0, NULL, &err),
      CT_ERR_INVALID);
  ct_box wide = { 0, 0, 2 * CT_BOX_LIMIT, 10 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &wide, 0, NULL, &err),
      CT_ERR_INVALID);
  ct_box speck = { 0, 0, 0.4f, 0.4f };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &speck, 0, NULL, &err),
      CT_ERR_INVALID);
  ct_box edge = { -CT_BOX_LIMIT, CT_BOX_LIMIT, 1, 1 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &edge, 0, NULL, &err),
      CT_OK);
  ct_tracker_reset (tracker);
  ck_assert_int_eq (ct_tracker_add_target (tracker, NULL, 0, NULL, &err),
      CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_n_targets (tracker), 0);
}
END_TEST

START_TEST (test_ids)
{
  ct_box b = { 40, 45, 40, 30 };
  uint32_t a, c, d, e;
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &a, NULL), CT_OK);
  ck_assert_uint_eq (a, 1);
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 10, &c, NULL), CT_OK);
  ck_assert_uint_eq (c, 10);
  /* A requested id in use is refused; the next free one follows the
   * largest given. */
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 10, NULL, NULL),
      CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &d, NULL), CT_OK);
  ck_assert_uint_eq (d, 11);
  ck_assert_int_eq (ct_tracker_remove_target (tracker, a, NULL), CT_OK);
  ct_error err;
  ck_assert_int_eq (ct_tracker_remove_target (tracker, a, &err),
      CT_ERR_NOT_FOUND);
  ck_assert_ptr_nonnull (strstr (err.message, "no target"));
  /* Ids are never reused, not after removal and not after a reset. */
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &e, NULL), CT_OK);
  ck_assert_uint_eq (e, 12);
  ct_tracker_reset (tracker);
  ck_assert_int_eq (ct_tracker_n_targets (tracker), 0);
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &e, NULL), CT_OK);
  ck_assert_uint_eq (e, 13);
}
END_TEST

START_TEST (test_full)
{
  ct_box b = { 40, 45, 40, 30 };
  ct_error err;
  for (int i = 0; i < params.max_targets; i++)
    ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, NULL, NULL),
        CT_OK);
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, NULL, &err),
      CT_ERR_FULL);
  ck_assert_int_eq (err.code, CT_ERR_FULL);
}
END_TEST

START_TEST (test_pending_then_listed)
{
  ct_box b = scene_truth (sc, 0, 0);
  uint32_t id;
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &id, NULL), CT_OK);
  int n = -1;
  ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 0);
  step (0);
  const ct_track *t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 1);
  ck_assert_uint_eq (t[0].id, id);
  ck_assert_int_eq (t[0].n_corners, params.n_corners);
  ck_assert_int_eq (t[0].state, CT_TRACK_TRACKING);
  ck_assert_float_ge (box_iou (t[0].box, b), 0.99f);
  for (int f = 1; f < 10; f++)
    step (f);
  t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (t[0].age, 9);
  ck_assert_int_eq (t[0].since_confident, 0);
  ck_assert_float_ge (box_iou (t[0].box, scene_truth (sc, 0, 9)), 0.7f);
}
END_TEST

START_TEST (test_box_outside_is_dropped)
{
  ct_box b = { 500, 500, 20, 20 };
  uint32_t id;
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &id, NULL), CT_OK);
  step (0);
  int n, nd;
  ct_tracker_get_tracks (tracker, &n);
  const uint32_t *dropped = ct_tracker_get_dropped (tracker, &nd);
  ck_assert_int_eq (n, 0);
  ck_assert_int_eq (nd, 1);
  ck_assert_uint_eq (dropped[0], id);
  step (1);
  ct_tracker_get_dropped (tracker, &nd);
  ck_assert_int_eq (nd, 0);
}
END_TEST

START_TEST (test_restart_and_rescale)
{
  ct_box b = scene_truth (sc, 0, 0);
  uint32_t id;
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &id, NULL), CT_OK);
  for (int f = 0; f < 5; f++)
    step (f);
  /* After a jump the target starts again inside its last box. */
  ct_tracker_restart (tracker);
  step (20);
  int n;
  const ct_track *t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 1);
  ck_assert_uint_eq (t[0].id, id);
  ct_box before = t[0].box;
  ck_assert_int_eq (ct_tracker_rescale (tracker, 2.0, 0.5, NULL), CT_OK);
  t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 0); /* pending until the next frame */
  ck_assert_int_eq (ct_tracker_n_targets (tracker), 1);
  ck_assert_int_eq (ct_tracker_rescale (tracker, 0.0, 1.0, NULL),
      CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_rescale (tracker, 0.5, 2.0, NULL), CT_OK);
  step (21);
  t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 1);
  ck_assert_float_ge (box_iou (t[0].box, before), 0.9f);
}
END_TEST

START_TEST (test_process_rejects_bad_frames)
{
  ct_box b = { 40, 45, 40, 30 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, NULL, NULL), CT_OK);
  scene_render (sc, 0);
  ct_frame fr = scene_frame (sc);
  ct_gray_view g = scene_gray (sc);
  ct_error err;
  ct_gray_view small = g;
  small.width = 100;
  ck_assert_int_eq (ct_tracker_process (tracker, &fr, &small, &err),
      CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "does not match"));
  ct_frame bad = fr;
  bad.strides[0] = 10;
  ck_assert_int_eq (ct_tracker_process (tracker, &bad, &g, &err),
      CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_process (tracker, NULL, &g, &err),
      CT_ERR_INVALID);
  ck_assert_int_eq (ct_tracker_process (tracker, &fr, NULL, &err),
      CT_ERR_INVALID);
  /* Refusals leave it working. */
  ck_assert_int_eq (ct_tracker_process (tracker, &fr, &g, &err), CT_OK);
}
END_TEST

START_TEST (test_idle_tracker)
{
  step (0);
  int n = -1;
  ck_assert_ptr_nonnull (ct_tracker_get_tracks (tracker, &n));
  ck_assert_int_eq (n, 0);
  ct_tracker_free (NULL);
}
END_TEST

START_TEST (test_yuv_matches_rgb)
{
  /* The same scene as RGB and as I420 (converted here, BT.601) gives tracks
   * within a pixel: colour is histogrammed in RGB for every format. */
  enum { W = 160, H = 120 };
  static uint8_t y[W * H], u[W * H / 4], v[W * H / 4], gray[W * H];
  ct_rng r2;
  ct_rng_seed (&r2, 1);
  ct_tracker *yuv;
  ck_assert_int_eq (ct_tracker_new (&params, &r2, &yuv, NULL), CT_OK);
  ct_box b = scene_truth (sc, 0, 0);
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, NULL, NULL), CT_OK);
  ck_assert_int_eq (ct_tracker_add_target (yuv, &b, 0, NULL, NULL), CT_OK);
  for (int f = 0; f < 30; f++) {
    step (f);
    ct_frame rgb = scene_frame (sc);
    for (int py = 0; py < H; py++)
      for (int px = 0; px < W; px++) {
        const uint8_t *p = rgb.planes[0] + py * rgb.strides[0] + px * 3;
        y[py * W + px] = (uint8_t) ((66 * p[0] + 129 * p[1] + 25 * p[2] + 128)
            / 256 + 16);
        if (px % 2 == 0 && py % 2 == 0) {
          int cu = (-38 * p[0] - 74 * p[1] + 112 * p[2] + 128) / 256 + 128;
          int cv = (112 * p[0] - 94 * p[1] - 18 * p[2] + 128) / 256 + 128;
          u[(py / 2) * (W / 2) + px / 2] = (uint8_t) cu;
          v[(py / 2) * (W / 2) + px / 2] = (uint8_t) cv;
        }
      }
    ct_frame i420 = { CT_FORMAT_I420, W, H, { y, u, v }, { W, W / 2, W / 2 } };
    ck_assert_int_eq (ct_frame_to_gray (&i420, gray, W, NULL), CT_OK);
    ct_gray_view g = { gray, W, H, W };
    ck_assert_int_eq (ct_tracker_process (yuv, &i420, &g, NULL), CT_OK);
  }
  int na, nb;
  const ct_track *ta = ct_tracker_get_tracks (tracker, &na);
  const ct_track *tb = ct_tracker_get_tracks (yuv, &nb);
  ck_assert_int_eq (na, 1);
  ck_assert_int_eq (nb, 1);
  ck_assert_float_le (box_centre_error (ta[0].box, tb[0].box), 1.0f);
  ct_tracker_free (yuv);
}
END_TEST

START_TEST (test_duplicates)
{
  /* Two targets on one object: the next frame one is lost, and it is
   * dropped after lost_timeout frames; with duplicate_iou 1 both live. */
  for (int off = 0; off < 2; off++) {
    ct_tracker_free (tracker);
    params.lost_timeout = 3;
    params.duplicate_iou = off ? 1.0 : 0.4;
    ct_rng_seed (&rng, 1);
    ck_assert_int_eq (ct_tracker_new (&params, &rng, &tracker, NULL), CT_OK);
    ct_box b = scene_truth (sc, 0, 0);
    uint32_t first, second;
    ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &first, NULL),
        CT_OK);
    ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, &second, NULL),
        CT_OK);
    step (0);
    step (1);
    int n, lost = 0;
    const ct_track *t = ct_tracker_get_tracks (tracker, &n);
    ck_assert_int_eq (n, 2);
    for (int i = 0; i < n; i++)
      lost += t[i].state == CT_TRACK_LOST;
    ck_assert_int_eq (lost, off ? 0 : 1);
    for (int f = 2; f < 8; f++)
      step (f);
    ct_tracker_get_tracks (tracker, &n);
    ck_assert_int_eq (n, off ? 2 : 1);
  }
}
END_TEST

/* The colour of pixel (x, y) of a frame whose object is at (cx, cy). */
typedef void (*paint_fn) (int x, int y, float cx, float cy, uint8_t *rgb);

static void
put (uint8_t *p, uint8_t r, uint8_t g, uint8_t b)
{
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

/* A red disc of radius 10 on plain gray. */
static void
paint_disc (int x, int y, float cx, float cy, uint8_t *p)
{
  if ((x - cx) * (x - cx) + (y - cy) * (y - cy) < 100.0f)
    put (p, 200, 40, 40);
  else
    put (p, 110, 110, 110);
}

/* A 20x20 square, red left of cx and blue right of it, on red with a gray
 * stripe every eighth column: the background weights keep the blue half
 * and weigh the red one down, so mean shift settles right of the square. */
static void
paint_halves (int x, int y, float cx, float cy, uint8_t *p)
{
  if (fabsf (x + 0.5f - cx) < 10.0f && fabsf (y + 0.5f - cy) < 10.0f)
    put (p, x < cx ? 200 : 40, 40, x < cx ? 40 : 200);
  else if (x % 8 == 0)
    put (p, 110, 110, 110);
  else
    put (p, 200, 40, 40);
}

/* Tracks one frame painted by paint around (cx, cy), whose luma is fresh
 * noise every frame: colour that stays, and no feature KLT can follow from
 * one frame to the next (as under heavy motion blur). */
static void
track_painted (paint_fn paint, float cx, float cy, ct_rng *noise)
{
  enum { W = 160, H = 120 };
  static uint8_t rgb[W * H * 3], gray[W * H];
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      paint (x, y, cx, cy, rgb + (y * W + x) * 3);
      gray[y * W + x] = (uint8_t) ct_rng_below (noise, 256);
    }
  ct_frame fr = { CT_FORMAT_RGB, W, H, { rgb }, { W * 3 } };
  ct_gray_view g = { gray, W, H, W };
  ck_assert_int_eq (ct_tracker_process (tracker, &fr, &g, NULL), CT_OK);
}

/* Starts the one target on a 20x20 box at (x, y), and its noise. */
static void
start_object (float x, float y, ct_rng *noise)
{
  ct_box b = { x, y, 20, 20 };
  ck_assert_int_eq (ct_tracker_add_target (tracker, &b, 0, NULL, NULL),
      CT_OK);
  ct_rng_seed (noise, 9);
}

/* The centre error of the one track against a 20x20 box centred at (cx,
 * cy). */
static float
object_error (float cx, float cy)
{
  int n;
  const ct_track *t = ct_tracker_get_tracks (tracker, &n);
  ck_assert_int_eq (n, 1);
  ct_box truth = { cx - 10, cy - 10, 20, 20 };
  return box_centre_error (t[0].box, truth);
}

START_TEST (test_colour_search_without_features)
{
  float err[2];
  for (int search = 0; search < 2; search++) {
    ct_tracker_free (tracker);
    params.colour_search = search ? CT_COLOUR_SEARCH_ALWAYS
        : CT_COLOUR_SEARCH_OFF;
    ct_rng_seed (&rng, 1);
    ck_assert_int_eq (ct_tracker_new (&params, &rng, &tracker, NULL), CT_OK);
    float cx = 40, cy = 60;
    ct_rng noise;
    start_object (30, 50, &noise);
    for (int f = 0; f < 20; f++, cx += 4.0f)
      track_painted (paint_disc, cx, cy, &noise);
    err[search] = object_error (cx - 4.0f, cy);
    printf ("flickering disc, colour search %s: centre error %.2f px\n",
        search ? "always" : "off", err[search]);
  }
  ck_assert_float_le (err[1], 2.0f);
  ck_assert_float_gt (err[0], 10.0f);
}
END_TEST

/* The disc rises until a quarter of it is above the frame, then runs along
 * the top edge: its box, across the edge, is still moved by its colour. */
START_TEST (test_colour_search_across_edge)
{
  float cx = 40, cy = 40;
  ct_rng noise;
  start_object (30, 30, &noise);
  for (int f = 0; f < 30; f++) {
    track_painted (paint_disc, cx, cy, &noise);
    if (cy > 5.0f)
      cy -= 5.0f;
    else
      cx += 3.0f;
  }
  float err = object_error (cx - 3.0f, cy);
  printf ("disc along the top edge: centre error %.2f px\n", err);
  ck_assert_float_le (err, 3.0f);
}
END_TEST

/* The square of paint_halves moves right under flickering luma, so that
 * only the colour search moves its box: the search's own offset, measured
 * on the first frame, keeps the box on the square rather than on the mode
 * right of it. */
START_TEST (test_colour_search_offset)
{
  float cx = 40, cy = 60;
  ct_rng noise;
  start_object (cx - 10, cy - 10, &noise);
  for (int f = 0; f < 20; f++, cx += 3.0f)
    track_painted (paint_halves, cx, cy, &noise);
  float err = object_error (cx - 3.0f, cy);
  printf ("two-coloured square, colour search alone: centre error %.2f px\n",
      err);
  ck_assert_float_le (err, 1.5f);
}
END_TEST

/* The published box of the first of three objects whose heights grow
 * downwards (h = y / 3), the first walking down while its size stays. */
static ct_box
walked_down (int perspective)
{
  ct_params p;
  ct_params_init (&p);
  p.max_targets = 4;
  p.perspective = perspective;
  ct_rng r;
  ct_rng_seed (&r, 1);
  ct_tracker *t;
  ck_assert_int_eq (ct_tracker_new (&p, &r, &t, NULL), CT_OK);
  scene_object o[3] = {
    { 60, 60, 0.0f, 2.0f, 16, 20, 1.0f, 0.0f, 11 },
    { 160, 120, 0.0f, 0.0f, 32, 40, 1.0f, 0.0f, 12 },
    { 260, 180, 0.0f, 0.0f, 48, 60, 1.0f, 0.0f, 13 },
  };
  scene *s = scene_of (320, 240, 4, o, 3);
  for (int i = 0; i < 3; i++) {
    ct_box b = scene_truth (s, i, 0);
    ck_assert_int_eq (ct_tracker_add_target (t, &b, 0, NULL, NULL), CT_OK);
  }
  for (int f = 0; f <= 15; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    ck_assert_int_eq (ct_tracker_process (t, &fr, &g, NULL), CT_OK);
  }
  int n;
  const ct_track *tr = ct_tracker_get_tracks (t, &n);
  ck_assert_int_eq (n, 3);
  ct_box b = tr[0].box;
  ct_tracker_free (t);
  scene_free (s);
  return b;
}

START_TEST (test_perspective_sizes_published_boxes)
{
  /* The tracker's box keeps about the first size (20 px); the published
   * one takes the ground plane's height at its centre, in its aspect, and
   * the tracks are otherwise the same. */
  ct_box own = walked_down (0), sized = walked_down (1);
  float own_cy = own.y + own.h / 2, sized_cy = sized.y + sized.h / 2;
  ck_assert_float_gt (own_cy, 80.0f);
  ck_assert_float_eq_tol (own.h, 20.0f, 2.0f);
  ck_assert_float_eq_tol (sized.h, sized_cy / 3.0f, 0.01f);
  ck_assert_float_eq_tol (sized.w / sized.h, own.w / own.h, 1e-4f);
  ck_assert_float_eq_tol (sized.x + sized.w / 2, own.x + own.w / 2, 1e-3f);
  ck_assert_float_eq_tol (sized_cy, own_cy, 1e-3f);
}
END_TEST

static Suite *
tracker_suite (void)
{
  Suite *s = suite_create ("tracker");
  TCase *api = tcase_create ("api");
  tcase_add_checked_fixture (api, setup, teardown);
  tcase_add_test (api, test_bad_params);
  tcase_add_test (api, test_range_table);
  tcase_add_test (api, test_add_rejects_bad_boxes);
  tcase_add_test (api, test_ids);
  tcase_add_test (api, test_full);
  tcase_add_test (api, test_pending_then_listed);
  tcase_add_test (api, test_box_outside_is_dropped);
  tcase_add_test (api, test_restart_and_rescale);
  tcase_add_test (api, test_process_rejects_bad_frames);
  tcase_add_test (api, test_idle_tracker);
  tcase_add_test (api, test_yuv_matches_rgb);
  tcase_add_test (api, test_duplicates);
  tcase_add_test (api, test_colour_search_without_features);
  tcase_add_test (api, test_colour_search_across_edge);
  tcase_add_test (api, test_colour_search_offset);
  tcase_add_test (api, test_perspective_sizes_published_boxes);
  suite_add_tcase (s, api);
  return s;
}

CT_CHECK_MAIN (tracker_suite)
