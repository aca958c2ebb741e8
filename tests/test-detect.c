/* The motion detector on synthetic frames: a textured static background
 * and a square moving over it. */
#include <string.h>

#include "ct-check.h"
#include "ct-detect.h"
#include "scene.h"

#define W 320
#define H 240

static uint8_t img[W * H];

/* The background, and when size > 0 a flat square of that side at (x, y). */
static void
render (int x, int y, int size)
{
  for (int v = 0; v < H; v++)
    for (int u = 0; u < W; u++) {
      float n = scene_noise (5, (float) u, (float) v, 9.0f);
      bool in = size > 0 && u >= x && u < x + size && v >= y && v < y + size;
      img[v * W + u] = in ? 235 : (uint8_t) (30.0f + 120.0f * n);
    }
}

/* A flat rectangle over what render drew. */
static void
paint (int x, int y, int w, int h)
{
  for (int v = y; v < y + h; v++)
    memset (img + v * W + x, 235, (size_t) w);
}

static ct_detector *
detector_from (const ct_detect_params *p)
{
  ct_detector *d = NULL;
  ck_assert_int_eq (ct_detector_new (p, &d, NULL), CT_OK);
  return d;
}

static ct_detector *
detector_with (int downscale, double split_valley)
{
  ct_detect_params p;
  ct_detect_params_init (&p);
  p.downscale = downscale;
  p.split_valley = split_valley;
  return detector_from (&p);
}

static ct_detector *
detector_scaled (int downscale)
{
  ct_detect_params p;
  ct_detect_params_init (&p);
  return detector_with (downscale, p.split_valley);
}

static ct_detector *
detector (void)
{
  return detector_scaled (1);
}

/* The objects d finds on f. */
static int
process_frame (ct_detector *d, const ct_frame *f)
{
  ct_error err;
  ck_assert_msg (ct_detector_process (d, f, &err) == CT_OK, "%s",
      err.message);
  int n;
  ct_detector_objects (d, &n);
  return n;
}

static int
process (ct_detector *d)
{
  ct_frame g = { CT_FORMAT_GRAY8, W, H, { img, NULL, NULL }, { W, 0, 0 } };
  return process_frame (d, &g);
}

/* 60 frames of the background alone. */
static void
learn_background (ct_detector *d)
{
  for (int f = 0; f < 60; f++) {
    render (0, 0, 0);
    process (d);
  }
}

/* The objects found in a frame that holds only the given rectangles. */
static const ct_detection *
objects_in (ct_detector *d, const ct_box *rects, int k, int *n)
{
  render (0, 0, 0);
  for (int i = 0; i < k; i++)
    paint ((int) rects[i].x, (int) rects[i].y, (int) rects[i].w,
        (int) rects[i].h);
  process (d);
  return ct_detector_objects (d, n);
}

/* How many of the n objects o cover box with at least IoU iou. */
static int
covering (const ct_detection *o, int n, ct_box box, float iou)
{
  int k = 0;
  for (int i = 0; i < n; i++)
    k += ct_box_iou (o[i].box, box) >= iou;
  return k;
}

START_TEST (test_moving_square_is_found)
{
  /* Early in its life MOG2 learns at 1 / frames seen: a model of 200
   * frames takes 8 frames of a square in for 4% of its weight, too little
   * to count as background. At downscale 1, 2 and 3 the box and the area
   * are in the frame's pixels. */
  ct_detector *d = detector_scaled (_i);
  for (int f = 0; f < 200; f++) {
    render (0, 0, 0);
    process (d);
  }
  /* Moving 5 px a frame: each pixel is covered for 8 frames. */
  int found = 0;
  for (int f = 0; f < 30; f++) {
    int x = 20 + 5 * f, y = 90;
    render (x, y, 40);
    int n = process (d);
    if (f < 5)
      continue;
    ck_assert_int_eq (n, 1);
    const ct_detection *o = ct_detector_objects (d, &n);
    ct_box truth = { (float) x, (float) y, 40, 40 };
    ck_assert_float_ge (ct_box_iou (o[0].box, truth), 0.8f);
    ck_assert_int_ge (o[0].area, 1200);
    found++;
  }
  ck_assert_int_eq (found, 25);
  ct_detector_free (d);
}
END_TEST

START_TEST (test_static_scene_has_no_objects)
{
  ct_detector *d = detector ();
  int n = 0;
  for (int f = 0; f < 60; f++) {
    render (0, 0, 0);
    n = process (d);
  }
  ck_assert_int_eq (n, 0);
  /* A square that stops is learnt into the background. */
  ct_detect_params p;
  ct_detect_params_init (&p);
  for (int f = 0; f < 3 * p.history; f++) {
    render (100, 100, 30);
    n = process (d);
  }
  ck_assert_int_eq (n, 0);
  ct_detector_free (d);
}
END_TEST

START_TEST (test_small_and_thin_objects_are_dropped)
{
  ct_detector *d = detector ();
  learn_background (d);
  /* An 8x8 square: 64 px, under min_area. */
  render (150, 100, 8);
  ck_assert_int_eq (process (d), 0);
  ct_detector_free (d);
}
END_TEST

/* Two walkers side by side, 24x60 each, their feet joined by a 12 px bar
 * 4 px high: one blob, whose column profile is 60 over each body and 4
 * between them; and a car, 70x30, whose profile is flat. */
static int
side_by_side (ct_detector *d)
{
  const ct_box rects[] = { {60, 50, 24, 60}, {84, 106, 12, 4},
    {96, 50, 24, 60}, {200, 150, 70, 30} };
  int n;
  learn_background (d);
  objects_in (d, rects, 4, &n);
  return n;
}

START_TEST (test_side_by_side_are_split)
{
  ct_detector *d = detector ();
  ck_assert_int_eq (side_by_side (d), 3);
  int n;
  const ct_detection *o = ct_detector_objects (d, &n);
  ct_box car = { 200, 150, 70, 30 }, left = { 60, 50, 24, 60 },
      right = { 96, 50, 24, 60 };
  /* Largest first: the car (2100 px), then the two walkers, each with
   * half of the bar. */
  ck_assert_float_ge (ct_box_iou (o[0].box, car), 0.9f);
  ct_box a = o[1].box, b = o[2].box;
  if (a.x > b.x) {
    ct_box t = a;
    a = b;
    b = t;
  }
  ck_assert_float_ge (ct_box_iou (a, left), 0.75f);
  ck_assert_float_ge (ct_box_iou (b, right), 0.75f);
  ck_assert_int_ge (o[1].area, 24 * 60);
  ck_assert_int_le (o[1].area + o[2].area, 2 * 24 * 60 + 12 * 4 + 200);
  ct_detector_free (d);

  /* split_valley 0 keeps the blob whole. */
  d = detector_with (1, 0.0);
  ck_assert_int_eq (side_by_side (d), 2);
  o = ct_detector_objects (d, &n);
  ct_box both = { 60, 50, 60, 60 };
  ck_assert_float_ge (ct_box_iou (o[0].box, both), 0.9f);
  ct_detector_free (d);
}
END_TEST

/* A walker whose middle matches the background: a torso of 24x30 and legs
 * of 24x28, 14 px apart, more than the closing bridges; and two squares
 * in the same columns, 100 px apart. The objects found with stack_gap. */
static int
stacked_pieces (double stack_gap)
{
  ct_detect_params p;
  ct_detect_params_init (&p);
  p.stack_gap = stack_gap;
  ct_detector *d = detector_from (&p);
  learn_background (d);
  const ct_box rects[] = { {60, 40, 24, 30}, {62, 84, 20, 28},
    {200, 20, 30, 30}, {200, 150, 30, 30} };
  int n;
  const ct_detection *o = objects_in (d, rects, 4, &n);
  ct_box walker = { 60, 40, 24, 72 };
  int whole = covering (o, n, walker, 0.9f);
  int squares = covering (o, n, rects[2], 0.9f)
      + covering (o, n, rects[3], 0.9f);
  ct_detector_free (d);
  ck_assert_int_eq (squares, 2);
  return n * 10 + whole;
}

START_TEST (test_stacked_pieces_are_merged)
{
  /* 0: the torso, the legs and the squares, four objects. 1: the walker
   * whole, and the squares, too far apart to be one, as they are. */
  ck_assert_int_eq (stacked_pieces (0.0), 40);
  ck_assert_int_eq (stacked_pieces (1.0), 31);
}
END_TEST

/* Walkers on flat ground seen from above: the lower the feet, the taller
 * (height 0.25 times the foot's row, plus 5). */
static void
paint_walker (int x, int foot)
{
  int h = foot / 4 + 5;
  paint (x, foot - h, h / 3, h);
}

/* A detector with the default parameters that has seen three walkers at
 * three depths, 90 objects to learn their heights from. */
static ct_detector *
detector_with_heights (void)
{
  ct_detect_params p;
  ct_detect_params_init (&p);
  ct_detector *d = detector_from (&p);
  learn_background (d);
  for (int f = 0; f < 30; f++) {
    render (0, 0, 0);
    paint_walker (10 + 5 * f, 80);
    paint_walker (100 + 5 * f, 150);
    paint_walker (20 + 5 * f, 220);
    ck_assert_int_eq (process (d), 3);
  }
  return d;
}

START_TEST (test_stacked_at_two_depths_kept_apart)
{
  ct_detector *d = detector_with_heights ();
  /* A far walker (feet at row 100, 30 px tall) 15 px above a near one's
   * head (feet at 190, 52 px tall): together, twice as tall as one
   * walker standing at row 190. And at feet row 200, one walker of 55
   * px in two pieces 15 px apart, as tall as a walker there. */
  const ct_box rects[] = { {40, 70, 10, 30}, {36, 138, 17, 52},
    {200, 145, 18, 25}, {200, 180, 18, 20} };
  int n;
  const ct_detection *o = objects_in (d, rects, 4, &n);
  ct_box cut = { 200, 145, 18, 55 };
  ck_assert_int_eq (n, 3);
  ck_assert_int_eq (covering (o, n, rects[0], 0.8f), 1);
  ck_assert_int_eq (covering (o, n, rects[1], 0.8f), 1);
  ck_assert_int_eq (covering (o, n, cut, 0.8f), 1);
  ct_detector_free (d);
}
END_TEST

START_TEST (test_stack_judged_whole)
{
  ct_detector *d = detector_with_heights ();
  /* Three pieces in one column down to row 200, where a walker is 55 px
   * tall: each two neighbours could be one walker, the three together
   * (90 px) are more than one. */
  const ct_box rects[] = { {200, 110, 18, 25}, {200, 145, 18, 25},
    {200, 180, 18, 20} };
  int n;
  objects_in (d, rects, 3, &n);
  ck_assert_int_eq (n, 2);
  ct_detector_free (d);
}
END_TEST

START_TEST (test_bad_params_and_input)
{
  ct_detect_params p;
  ct_detect_params_init (&p);
  ct_detector *d = NULL;
  ct_error err;
  ct_detect_params bad = p;
  bad.history = 0;
  ck_assert_int_eq (ct_detector_new (&bad, &d, &err), CT_ERR_INVALID);
  ck_assert (strstr (err.message, "history") != NULL);
  bad = p;
  bad.learning_rate = 2.0;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad = p;
  bad.max_area = bad.min_area - 1;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad = p;
  bad.min_fill = -0.1;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad = p;
  bad.downscale = 0;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad.downscale = 9;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad = p;
  bad.split_valley = -0.1;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad.split_valley = 1.5;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad = p;
  bad.stack_gap = -0.5;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  bad.stack_gap = 11.0;
  ck_assert_int_eq (ct_detect_params_validate (&bad, NULL), CT_ERR_INVALID);
  ck_assert_ptr_null (d);
  ck_assert_int_eq (ct_detector_new (&p, &d, NULL), CT_OK);
  ct_frame tiny = { CT_FORMAT_GRAY8, 4, 4, { img, NULL, NULL }, { 4, 0, 0 } };
  ck_assert_int_eq (ct_detector_process (d, &tiny, NULL), CT_ERR_INVALID);
  ck_assert_int_eq (ct_detector_process (d, NULL, NULL), CT_ERR_INVALID);
  /* A change of size or of channels starts a new model instead of
   * failing. */
  ct_frame small = { CT_FORMAT_GRAY8, 160, 120, { img, NULL, NULL },
    { 160, 0, 0 } };
  ck_assert_int_eq (ct_detector_process (d, &small, NULL), CT_OK);
  static uint8_t rgb[W * H * 3];
  ct_frame colour = { CT_FORMAT_RGB, W, H, { rgb, NULL, NULL },
    { 3 * W, 0, 0 } };
  ck_assert_int_eq (ct_detector_process (d, &colour, NULL), CT_OK);
  ct_detector_reset (d);
  int n = -1;
  ct_detector_objects (d, &n);
  ck_assert_int_eq (n, 0);
  ct_detector_free (d);
  ct_detector_free (NULL);
}
END_TEST

/* img as colour in one of the packed layouts, three distinct channels. */
static void
colourise (ct_format format, uint8_t *out)
{
  int bpp = format == CT_FORMAT_BGRX ? 4 : 3;
  for (int i = 0; i < W * H; i++) {
    uint8_t r = img[i], g = (uint8_t) (60 + img[i] / 2),
        b = (uint8_t) (200 - img[i] / 2);
    uint8_t *p = out + (size_t) i * bpp;
    p[0] = format == CT_FORMAT_RGB ? r : b;
    p[1] = g;
    p[2] = format == CT_FORMAT_RGB ? b : r;
    if (bpp == 4)
      p[3] = (uint8_t) (i * 37);  /* the x byte is not the image's */
  }
}

START_TEST (test_colour_formats_agree)
{
  /* Every packed layout is converted to RGB before MOG2, and the x byte
   * ignored: one scene gives the same objects in each. */
  static uint8_t buf[3][W * H * 4];
  const ct_format formats[3] = { CT_FORMAT_RGB, CT_FORMAT_BGR,
    CT_FORMAT_BGRX };
  ct_detector *d[3];
  for (int k = 0; k < 3; k++)
    d[k] = detector ();
  for (int f = 0; f < 50; f++) {
    render (f < 40 ? 0 : 40 + 5 * f - 200, 100, f < 40 ? 0 : 36);
    const ct_detection *o[3];
    int n[3];
    for (int k = 0; k < 3; k++) {
      int stride = W * (formats[k] == CT_FORMAT_BGRX ? 4 : 3);
      colourise (formats[k], buf[k]);
      ct_frame fr = { formats[k], W, H, { buf[k], NULL, NULL },
        { stride, 0, 0 } };
      n[k] = process_frame (d[k], &fr);
      o[k] = ct_detector_objects (d[k], NULL);
    }
    if (f >= 45)
      ck_assert_int_eq (n[0], 1);
    for (int k = 1; k < 3; k++) {
      ck_assert_int_eq (n[k], n[0]);
      for (int i = 0; i < n[0]; i++)
        ck_assert_float_ge (ct_box_iou (o[k][i].box, o[0][i].box), 0.99f);
    }
  }
  for (int k = 0; k < 3; k++)
    ct_detector_free (d[k]);
}
END_TEST

static Suite *
detect_suite (void)
{
  Suite *s = suite_create ("detect");
  TCase *tc = tcase_create ("detect");
  tcase_set_timeout (tc, 120);
  tcase_add_loop_test (tc, test_moving_square_is_found, 1, 4);
  tcase_add_test (tc, test_static_scene_has_no_objects);
  tcase_add_test (tc, test_small_and_thin_objects_are_dropped);
  tcase_add_test (tc, test_side_by_side_are_split);
  tcase_add_test (tc, test_stacked_pieces_are_merged);
  tcase_add_test (tc, test_stacked_at_two_depths_kept_apart);
  tcase_add_test (tc, test_stack_judged_whole);
  tcase_add_test (tc, test_colour_formats_agree);
  tcase_add_test (tc, test_bad_params_and_input);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (detect_suite)
