/* The KLT shim on synthetic textures whose motion is known exactly. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct-check.h"
#include "ct-klt.h"
#include "scene.h"

#define W 320
#define H 240

/* Renders the texture seen through an inverse warp: pixel (x, y) shows the
 * texture at warp(x, y). */
static void
render (uint8_t *img, int stride, void (*warp) (float, float, float *,
        float *, const void *), const void *data)
{
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      float u, v;
      warp ((float) x, (float) y, &u, &v, data);
      float n = 0.6f * scene_noise (3, u, v, 7.0f)
          + 0.4f * scene_noise (4, u, v, 3.0f);
      img[(size_t) y * stride + x] = (uint8_t) (20.0f + 215.0f * n);
    }
}

typedef struct {
  float dx, dy;
} shift;

static void
warp_shift (float x, float y, float *u, float *v, const void *data)
{
  const shift *s = data;
  *u = x - s->dx;
  *v = y - s->dy;
}

typedef struct {
  float angle, cx, cy;
} rotation;

static void
warp_rotate (float x, float y, float *u, float *v, const void *data)
{
  const rotation *r = data;
  float c = cosf (-r->angle), s = sinf (-r->angle);
  float rx = x - r->cx, ry = y - r->cy;
  *u = r->cx + c * rx - s * ry;
  *v = r->cy + s * rx + c * ry;
}

static ct_klt *
new_klt (void)
{
  ct_klt_params p;
  ct_klt_params_init (&p);
  ct_klt *klt = NULL;
  ck_assert_int_eq (ct_klt_new (&p, &klt, NULL), CT_OK);
  return klt;
}

static void
process (ct_klt *klt, const uint8_t *img, int stride)
{
  ct_gray_view v = { img, W, H, stride };
  ct_error err;
  ck_assert_msg (ct_klt_process (klt, &v, NULL, 0, &err) == CT_OK, "%s",
      err.message);
}

/* Two frames of the texture moving by (2.3, -1.7) px. */
static void
render_step (uint8_t *a, uint8_t *b)
{
  shift s0 = { 0, 0 }, s1 = { 2.3f, -1.7f };
  render (a, W, warp_shift, &s0);
  render (b, W, warp_shift, &s1);
}

START_TEST (test_subpixel_shift)
{
  static uint8_t a[W * H], b[W * H];
  render_step (a, b);
  ct_klt *klt = new_klt ();
  process (klt, a, W);
  process (klt, b, W);
  int n;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  static float dx[1000], dy[1000];
  int k = 0;
  for (int i = 0; i < n; i++)
    if (f[i].status == CT_FEATURE_TRACKED) {
      dx[k] = f[i].dx;
      dy[k++] = f[i].dy;
    }
  ck_assert_int_ge (k, 100);
  qsort (dx, k, sizeof *dx, ct_check_cmp_float);
  qsort (dy, k, sizeof *dy, ct_check_cmp_float);
  ck_assert_float_le (fabsf (dx[k / 2] - 2.3f), 0.05f);
  ck_assert_float_le (fabsf (dy[k / 2] + 1.7f), 0.05f);
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_global_motion)
{
  /* The whole image shifts by (6.4, -3.2) px: the phase correlation finds
   * it within one pixel of the coarse level it works on (4 px here; 0.9 px
   * off, measured); a single frame has no motion yet. */
  static uint8_t a[W * H], b[W * H];
  shift s0 = { 0, 0 }, s1 = { 6.4f, -3.2f };
  render (a, W, warp_shift, &s0);
  render (b, W, warp_shift, &s1);
  ct_klt *klt = new_klt ();
  double dx, dy, response;
  process (klt, a, W);
  ck_assert_int_eq (ct_klt_global_motion (klt, &dx, &dy, &response, NULL),
      CT_OK);
  ck_assert (dx == 0.0 && dy == 0.0 && response == 0.0);
  process (klt, b, W);
  ck_assert_int_eq (ct_klt_global_motion (klt, &dx, &dy, &response, NULL),
      CT_OK);
  printf ("global %f %f %f\n", dx, dy, response);
  ck_assert_double_le (fabs (dx - 6.4), 4.0);
  ck_assert_double_le (fabs (dy + 3.2), 4.0);
  ck_assert_int_eq (ct_klt_global_level (klt), 2);
  ck_assert_double_gt (response, 0.1);
  ck_assert_int_eq (ct_klt_global_motion (NULL, &dx, &dy, NULL, NULL),
      CT_ERR_INVALID);
  ct_klt_free (klt);
}
END_TEST

/* The spectrum kept from the frame before gives what a fresh transform of
 * both frames gives, and asking twice for one frame changes nothing. */
START_TEST (test_global_motion_kept_spectrum)
{
  static uint8_t a[W * H], b[W * H], c[W * H];
  shift s0 = { 0, 0 }, s1 = { 6.4f, -3.2f }, s2 = { 9.0f, 2.0f };
  render (a, W, warp_shift, &s0);
  render (b, W, warp_shift, &s1);
  render (c, W, warp_shift, &s2);
  ct_klt *kept = new_klt (), *fresh = new_klt ();
  double dx, dy, r, fx, fy, fr, again_x, again_y;
  process (kept, a, W);
  process (kept, b, W);
  ck_assert_int_eq (ct_klt_global_motion (kept, &dx, &dy, &r, NULL), CT_OK);
  process (kept, c, W);
  ck_assert_int_eq (ct_klt_global_motion (kept, &dx, &dy, &r, NULL), CT_OK);
  ck_assert_int_eq (ct_klt_global_motion (kept, &again_x, &again_y, NULL,
          NULL), CT_OK);
  process (fresh, b, W);
  process (fresh, c, W);
  ck_assert_int_eq (ct_klt_global_motion (fresh, &fx, &fy, &fr, NULL), CT_OK);
  printf ("kept %f %f, fresh %f %f\n", dx, dy, fx, fy);
  ck_assert (dx == fx && dy == fy && r == fr);
  ck_assert (again_x == dx && again_y == dy);
  ck_assert_double_le (fabs (dx - 2.6), 4.0);
  ck_assert_double_le (fabs (dy - 5.2), 4.0);
  ct_klt_free (kept);
  ct_klt_free (fresh);
}
END_TEST

/* A full-HD frame's level 2 is nearly five times a PETS frame's in area:
 * wide frames go one level up. */
START_TEST (test_global_level_wide)
{
  static uint8_t wide[1920 * 16];
  ct_klt *klt = new_klt ();
  ct_gray_view v = { wide, 1920, 16, 1920 };
  ck_assert_int_eq (ct_klt_process (klt, &v, NULL, 0, NULL), CT_OK);
  ck_assert_int_eq (ct_klt_global_level (klt), 3);
  v.width = 1280;
  ck_assert_int_eq (ct_klt_process (klt, &v, NULL, 0, NULL), CT_OK);
  ck_assert_int_eq (ct_klt_global_level (klt), 2);
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_rotation)
{
  static uint8_t a[W * H], b[W * H];
  rotation r0 = { 0, W / 2.0f, H / 2.0f };
  rotation r1 = { 3.0f * (float) M_PI / 180.0f, W / 2.0f, H / 2.0f };
  render (a, W, warp_rotate, &r0);
  render (b, W, warp_rotate, &r1);
  ct_klt *klt = new_klt ();
  process (klt, a, W);
  process (klt, b, W);
  int n;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  static float res[1000];
  int k = 0;
  float c = cosf (r1.angle), s = sinf (r1.angle);
  for (int i = 0; i < n; i++) {
    if (f[i].status != CT_FEATURE_TRACKED)
      continue;
    float px = f[i].x - f[i].dx - r1.cx, py = f[i].y - f[i].dy - r1.cy;
    float ex = r1.cx + c * px - s * py, ey = r1.cy + s * px + c * py;
    res[k++] = hypotf (f[i].x - ex, f[i].y - ey);
  }
  ck_assert_int_ge (k, 100);
  qsort (res, k, sizeof *res, ct_check_cmp_float);
  ck_assert_float_le (res[k / 2], 0.2f);
  /* Nine in ten fit the rotation within 0.2 px. */
  ck_assert_float_le (res[(k * 9) / 10], 0.2f);
  ct_klt_free (klt);
}
END_TEST

/* Features tracked at the last frame whose motion is within tol px of
 * (vx, vy); an infinite tol counts every tracked one. */
static int
followed_within (ct_klt *klt, float vx, float vy, float tol)
{
  int n, k = 0;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  for (int i = 0; i < n; i++)
    if (f[i].status == CT_FEATURE_TRACKED
        && hypotf (f[i].dx - vx, f[i].dy - vy) < tol)
      k++;
  return k;
}

/* 24 px a frame from the first frame on: a new feature has no motion to be
 * sought along, and the pyramid must catch the whole of it (one level less
 * follows 89 of the 480). Those that left the frame at the left are not
 * counted. */
START_TEST (test_fast_from_the_start)
{
  static uint8_t img[W * H];
  ct_klt *klt = new_klt ();
  for (int t = 0; t <= 3; t++) {
    shift s = { -24.0f * t, 0 };
    render (img, W, warp_shift, &s);
    process (klt, img, W);
    if (t > 0)
      ck_assert_int_ge (followed_within (klt, -24.0f, 0.0f, 0.5f), 300);
  }
  ct_klt_free (klt);
}
END_TEST

/* A camera shake: 14 px right, then back, every frame. Sought along its
 * last motion, every feature is 28 px off, beyond the reach of the two
 * finest levels, and must be found by the second search, from where it
 * was, which is 14 px off. */
START_TEST (test_shake)
{
  static uint8_t img[W * H];
  ct_klt *klt = new_klt ();
  for (int t = 0; t <= 6; t++) {
    shift s = { 14.0f * (float) (t % 2), 0 };
    render (img, W, warp_shift, &s);
    process (klt, img, W);
    if (t > 0)
      ck_assert_int_ge (followed_within (klt, t % 2 ? 14.0f : -14.0f, 0.0f,
              0.5f), 300);
  }
  ct_klt_free (klt);
}
END_TEST

/* Without a pyramid, a search from where a feature was reaches a few
 * pixels (218 features at 9 px a frame, 99 at 12); sought around where
 * its last motion puts it, a texture that speeds up by 3 px a frame is
 * followed up to 30 px a frame (235 features, the rest gone at the left). */
START_TEST (test_prediction_follows_speeding_texture)
{
  static uint8_t img[W * H];
  ct_klt_params p;
  ct_klt_params_init (&p);
  p.pyramid_levels = 0;
  ct_klt *klt = NULL;
  ck_assert_int_eq (ct_klt_new (&p, &klt, NULL), CT_OK);
  float x = 0.0f;
  for (int t = 0; t <= 10; t++) {
    x -= 3.0f * (float) t;
    shift s = { x, 0 };
    render (img, W, warp_shift, &s);
    process (klt, img, W);
    if (t > 1)
      ck_assert_int_ge (followed_within (klt, -3.0f * (float) t, 0.0f,
              0.5f), 200);
  }
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_out_of_bounds)
{
  static uint8_t img[W * H];
  ct_klt *klt = new_klt ();
  int oob = 0;
  for (int t = 0; t < 10 && oob == 0; t++) {
    shift s = { -6.0f * t, 0 };
    render (img, W, warp_shift, &s);
    process (klt, img, W);
    int n;
    const ct_klt_feature *f = ct_klt_features (klt, &n);
    for (int i = 0; i < n; i++)
      if (f[i].status == CT_FEATURE_OUT_OF_BOUNDS) {
        oob++;
        /* Its last known position is at the left rim it left by. */
        ck_assert_float_lt (f[i].x, 12.0f);
      }
  }
  ck_assert_int_gt (oob, 0);
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_noise_patch_lost)
{
  static uint8_t a[W * H], b[W * H];
  shift s0 = { 0, 0 };
  render (a, W, warp_shift, &s0);
  memcpy (b, a, sizeof b);
  ct_rng rng;
  ct_rng_seed (&rng, 9);
  for (int y = 80; y < 160; y++)
    for (int x = 100; x < 200; x++)
      b[y * W + x] = (uint8_t) ct_rng_below (&rng, 256);
  ct_klt *klt = new_klt ();
  process (klt, a, W);
  process (klt, b, W);
  int n, inside = 0, lost = 0;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  for (int i = 0; i < n; i++) {
    /* Only those whose whole window lay in the noise. */
    if (f[i].x < 110 || f[i].x > 190 || f[i].y < 90 || f[i].y > 150)
      continue;
    if (f[i].status == CT_FEATURE_NEW)
      continue;
    inside++;
    if (f[i].status == CT_FEATURE_LOST) {
      lost++;
      ck_assert_int_ne (f[i].reason, CT_LOST_NONE);
    }
  }
  ck_assert_int_ge (inside, 10);
  ck_assert_int_ge (lost * 10, inside * 9);
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_ids_stable)
{
  static uint8_t img[W * H];
  ct_klt *klt = new_klt ();
  static uint32_t ids[1000];
  static float x0[1000], y0[1000];
  int n0 = 0;
  for (int t = 0; t <= 50; t++) {
    shift s = { 0.4f * t, 0.25f * t };
    render (img, W, warp_shift, &s);
    process (klt, img, W);
    int n;
    const ct_klt_feature *f = ct_klt_features (klt, &n);
    for (int i = 1; i < n; i++)
      ck_assert_uint_gt (f[i].id, f[i - 1].id);
    if (t == 0) {
      for (int i = 0; i < n; i++) {
        ids[n0] = f[i].id;
        x0[n0] = f[i].x;
        y0[n0++] = f[i].y;
      }
      continue;
    }
    if (t < 50)
      continue;
    int kept = 0, checked = 0;
    for (int k = 0; k < n0; k++) {
      /* Those that stay well inside the frame all the way. */
      if (x0[k] < 20 || x0[k] > W - 45 || y0[k] < 20 || y0[k] > H - 35)
        continue;
      checked++;
      for (int i = 0; i < n; i++)
        if (f[i].id == ids[k] && f[i].status == CT_FEATURE_TRACKED
            && hypotf (f[i].x - x0[k] - 20.0f, f[i].y - y0[k] - 12.5f)
            < 0.5f)
          kept++;
    }
    ck_assert_int_ge (checked, 50);
    ck_assert_int_ge (kept * 10, checked * 9);
  }
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_stride_equals_packed)
{
  enum { PAD = 37 };
  static uint8_t packed[2][W * H], padded[2][(W + PAD) * H];
  for (int t = 0; t < 2; t++) {
    shift s = { 1.3f * t, 0.6f * t };
    render (packed[t], W, warp_shift, &s);
    memset (padded[t], 0xAA, sizeof padded[t]);
    render (padded[t], W + PAD, warp_shift, &s);
  }
  ct_klt *a = new_klt (), *b = new_klt ();
  for (int t = 0; t < 2; t++) {
    process (a, packed[t], W);
    process (b, padded[t], W + PAD);
  }
  int na, nb;
  const ct_klt_feature *fa = ct_klt_features (a, &na);
  const ct_klt_feature *fb = ct_klt_features (b, &nb);
  ck_assert_int_eq (na, nb);
  ck_assert_int_gt (na, 0);
  ck_assert_mem_eq (fa, fb, (size_t) na * sizeof *fa);
  ct_klt_free (a);
  ct_klt_free (b);
}
END_TEST

START_TEST (test_regions_limit_detection)
{
  static uint8_t img[W * H];
  shift s = { 0, 0 };
  render (img, W, warp_shift, &s);
  ct_klt *klt = new_klt ();
  ct_box r[2] = { { 10, 10, 60, 40 }, { 200, 150, 50, 50 } };
  ct_klt_region regions[2] = { { r[0], 0 }, { r[1], 0 } };
  ct_gray_view v = { img, W, H, W };
  ck_assert_int_eq (ct_klt_process (klt, &v, regions, 2, NULL), CT_OK);
  int n;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  ck_assert_int_gt (n, 10);
  for (int i = 0; i < n; i++)
    ck_assert (ct_box_inside_any (r, 2, f[i].x, f[i].y));
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_regions_on_level_one)
{
  /* Corners found on half the resolution lie in their regions, keep
   * min_distance on the frame, and are followed as well as the frame's own:
   * the next frame moves by (2.3, -1.7) px. A level above the pyramid's is
   * taken as its top. */
  static uint8_t a[W * H], b[W * H];
  render_step (a, b);
  ct_klt *klt = new_klt ();
  ct_box r[2] = { { 20, 20, 120, 100 }, { 171, 101, 129, 119 } };
  ct_klt_region regions[2] = { { r[0], 1 }, { r[1], 9 } };
  ct_gray_view va = { a, W, H, W }, vb = { b, W, H, W };
  ck_assert_int_eq (ct_klt_process (klt, &va, regions, 2, NULL), CT_OK);
  int n;
  const ct_klt_feature *f = ct_klt_features (klt, &n);
  ck_assert_int_gt (n, 20);
  for (int i = 0; i < n; i++) {
    ck_assert (ct_box_inside_any (r, 2, f[i].x, f[i].y));
    for (int j = 0; j < i; j++)
      ck_assert_float_ge (hypotf (f[i].x - f[j].x, f[i].y - f[j].y), 5.0f);
  }
  int detected = n;
  ck_assert_int_eq (ct_klt_process (klt, &vb, regions, 2, NULL), CT_OK);
  int tracked = followed_within (klt, 2.3f, -1.7f, INFINITY);
  int close = followed_within (klt, 2.3f, -1.7f, 0.1f);
  ck_assert_int_ge (10 * tracked, 9 * detected);
  ck_assert_int_ge (10 * close, 9 * tracked);
  ct_klt_free (klt);
}
END_TEST

START_TEST (test_invalid_input)
{
  ct_klt_params p;
  ct_klt_params_init (&p);
  ct_klt *klt = NULL;
  ct_error err;
  ck_assert_int_eq (ct_klt_new (NULL, &klt, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_klt_new (&p, NULL, &err), CT_ERR_INVALID);
  ct_klt_params bad = p;
  bad.window_size = 4;
  ck_assert_int_eq (ct_klt_new (&bad, &klt, &err), CT_ERR_INVALID);
  ck_assert_ptr_null (klt);
  ck_assert_ptr_nonnull (strstr (err.message, "window_size"));
  bad = p;
  bad.quality_level = NAN;
  ck_assert_int_eq (ct_klt_params_validate (&bad, &err), CT_ERR_INVALID);
  bad = p;
  bad.predicted_levels = -1;
  ck_assert_int_eq (ct_klt_params_validate (&bad, &err), CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "predicted_levels"));
  bad.predicted_levels = 9;
  ck_assert_int_eq (ct_klt_params_validate (&bad, &err), CT_ERR_INVALID);
  bad = p;
  bad.max_features = 0;
  ck_assert_int_eq (ct_klt_params_validate (&bad, &err), CT_ERR_INVALID);

  ck_assert_int_eq (ct_klt_new (&p, &klt, &err), CT_OK);
  static uint8_t img[W * H];
  ct_gray_view v = { img, W, H, W };
  ck_assert_int_eq (ct_klt_process (NULL, &v, NULL, 0, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_klt_process (klt, NULL, NULL, 0, &err), CT_ERR_INVALID);
  ct_gray_view no_data = { NULL, W, H, W };
  ck_assert_int_eq (ct_klt_process (klt, &no_data, NULL, 0, &err),
      CT_ERR_INVALID);
  ct_gray_view zero = { img, 0, H, W };
  ck_assert_int_eq (ct_klt_process (klt, &zero, NULL, 0, &err),
      CT_ERR_INVALID);
  ct_gray_view narrow = { img, W, H, W - 1 };
  ck_assert_int_eq (ct_klt_process (klt, &narrow, NULL, 0, &err),
      CT_ERR_INVALID);
  ck_assert_ptr_nonnull (strstr (err.message, "stride"));
  ck_assert_int_eq (ct_klt_process (klt, &v, NULL, 3, &err), CT_ERR_INVALID);
  /* Still usable after every refusal. */
  ck_assert_int_eq (ct_klt_process (klt, &v, NULL, 0, &err), CT_OK);
  int n = -1;
  ck_assert_ptr_null (ct_klt_features (NULL, &n));
  ck_assert_int_eq (n, 0);
  ct_klt_free (klt);
  ct_klt_free (NULL);
}
END_TEST

static Suite *
klt_suite (void)
{
  Suite *s = suite_create ("klt");
  TCase *motion = tcase_create ("motion");
  tcase_add_test (motion, test_subpixel_shift);
  tcase_add_test (motion, test_global_motion);
  tcase_add_test (motion, test_global_motion_kept_spectrum);
  tcase_add_test (motion, test_global_level_wide);
  tcase_add_test (motion, test_rotation);
  tcase_add_test (motion, test_ids_stable);
  tcase_add_test (motion, test_fast_from_the_start);
  tcase_add_test (motion, test_shake);
  tcase_add_test (motion, test_prediction_follows_speeding_texture);
  suite_add_tcase (s, motion);
  TCase *status = tcase_create ("status");
  tcase_add_test (status, test_out_of_bounds);
  tcase_add_test (status, test_noise_patch_lost);
  suite_add_tcase (s, status);
  TCase *input = tcase_create ("input");
  tcase_add_test (input, test_stride_equals_packed);
  tcase_add_test (input, test_regions_limit_detection);
  tcase_add_test (input, test_regions_on_level_one);
  tcase_add_test (input, test_invalid_input);
  suite_add_tcase (s, input);
  return s;
}

CT_CHECK_MAIN (klt_suite)
