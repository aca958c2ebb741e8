/* keypoint_recovery: the keypoint model's votes (ct-recover.c), the window
 * a lost target is sought in, and a lost target found again by the tracker
 * after it jumped out of reach, in the frame it is back. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct-check.h"
#include "ct-private.h"
#include "ct-keymodel.h"
#include "scene.h"

static ct_keymodel model;
static ct_recover_scratch scratch;

static void
setup (void)
{
  ck_assert (ct_keymodel_alloc (&model));
  ck_assert (ct_recover_scratch_alloc (&scratch));
}

static void
teardown (void)
{
  ct_keymodel_release (&model);
  ct_recover_scratch_release (&scratch);
}

static void
random_descriptor (uint8_t *d, unsigned *state)
{
  for (int i = 0; i < CT_ORB_BYTES; i++)
    d[i] = (uint8_t) (rand_r (state) >> 7);
}

/* 40 keypoints inside the box (100, 80, 60x40), 60 outside it, drawn from
 * seed, and the model built from them. */
static int
first_frame (ct_keypoint *kps, ct_box *box, unsigned seed)
{
  unsigned s = seed, *state = &s;
  *box = (ct_box) { 100, 80, 60, 40 };
  int n = 0;
  for (; n < 40; n++) {
    kps[n].x = 101.0f + (float) (rand_r (state) % 58);
    kps[n].y = 81.0f + (float) (rand_r (state) % 38);
    random_descriptor (kps[n].d, state);
  }
  for (; n < 100; n++) {
    kps[n].x = 200.0f + (float) (rand_r (state) % 100);
    kps[n].y = (float) (rand_r (state) % 300);
    random_descriptor (kps[n].d, state);
  }
  ct_keymodel_build (&model, kps, n, *box);
  return n;
}

START_TEST (test_locate_moved_and_scaled)
{
  ct_keypoint first[100], now[100];
  ct_box box;
  int n = first_frame (first, &box, 3);
  ck_assert_int_eq (model.n_fg, 40);
  ck_assert_int_eq (model.n, 100);

  /* The box's keypoints 1.5 times as far apart around (300, 200), the
   * background's where they were, in reverse order. */
  float cx = box.x + box.w / 2, cy = box.y + box.h / 2;
  for (int j = 0; j < n; j++) {
    now[n - 1 - j] = first[j];
    if (j < 40) {
      now[n - 1 - j].x = 300.0f + 1.5f * (first[j].x - cx);
      now[n - 1 - j].y = 200.0f + 1.5f * (first[j].y - cy);
    }
  }
  float x, y;
  int votes;
  ck_assert (ct_keymodel_locate (&model, now, n, &scratch, &x, &y, &votes));
  ck_assert_int_eq (votes, 40);
  ck_assert_float_eq_tol (x, 300.0f, 1e-3f);
  ck_assert_float_eq_tol (y, 200.0f, 1e-3f);
}
END_TEST

START_TEST (test_background_does_not_vote)
{
  ct_keypoint first[100];
  ct_box box;
  int n = first_frame (first, &box, 5);
  float x, y;
  int votes;
  /* Only the background is in view: its keypoints match their own. */
  ck_assert (!ct_keymodel_locate (&model, first + 40, n - 40, &scratch, &x,
          &y, &votes));
  ck_assert_int_eq (votes, 0);
  /* The box's keypoints seen two bits off, and as far from a background
   * descriptor as from their own: the ratio test refuses them all. */
  ct_keypoint twins[40];
  memcpy (twins, first, sizeof twins);
  for (int j = 0; j < 40; j++) {
    twins[j].d[0] ^= 3;
    memcpy (model.kps[40 + j].d, first[j].d, CT_ORB_BYTES);
    model.kps[40 + j].d[0] ^= 6;
  }
  ck_assert (!ct_keymodel_locate (&model, twins, 40, &scratch, &x, &y,
          &votes));
}
END_TEST

START_TEST (test_consensus_needs_a_tenth)
{
  ct_keypoint first[100];
  ct_box box;
  first_frame (first, &box, 7);
  float x, y;
  int votes;
  /* Four of 40 is a tenth, not more: CMT reports no target. */
  ck_assert (!ct_keymodel_locate (&model, first, 4, &scratch, &x, &y,
          &votes));
  ck_assert (ct_keymodel_locate (&model, first, 5, &scratch, &x, &y,
          &votes));
  ck_assert_int_eq (votes, 5);
  /* Five votes spread wider than the cluster distance have no consensus
   * of more than a tenth. */
  ct_keypoint spread[5];
  memcpy (spread, first, sizeof spread);
  for (int j = 0; j < 5; j++)
    spread[j].x += 50.0f * (float) j;
  ck_assert (!ct_keymodel_locate (&model, spread, 5, &scratch, &x, &y,
          &votes));
}
END_TEST

/* A 60x50 object of sharp-edged blocks (ORB's FAST corners need them) on
 * a smooth background, that jumps 150 px in one frame: further than KLT,
 * and than the box's colour search, reach. */
enum { W = 352, H = 288, OW = 60, OH = 50 };
static uint8_t rgb[W * H * 3], gray[W * H];

static float
blocks (float u, float v)
{
  uint32_t h = ((uint32_t) (u / 6) * 73856093u) ^ ((uint32_t) (v / 6)
      * 19349663u);
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (float) (h & 255) / 255.0f;
}

static void
render (float ox, float oy, bool shown, bool flat)
{
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      bool in = shown && x >= ox && x < ox + OW && y >= oy && y < oy + OH;
      float u = in ? x - ox : x, v = in ? y - oy : y;
      float n = in ? blocks (u, v)
          : flat ? 0.5f : scene_noise (12u, u, v, 3.0f);
      uint8_t *p = &rgb[3 * (y * W + x)];
      p[0] = (uint8_t) (in ? 40 + 200 * n : 90 + 60 * n);
      p[1] = (uint8_t) (in ? 220 - 180 * n : 90 + 60 * n);
      p[2] = (uint8_t) (in ? 60 : 100);
      gray[y * W + x] = (uint8_t) ((p[0] * 77 + p[1] * 150 + p[2] * 29) >> 8);
    }
}

/* The box of the object's track after 12 frames before the jump and
 * `after' frames after it, with or without recovery; with `detector', a
 * detector that sees the object before the jump and nothing after it. The
 * object is hidden for the first `hidden' frames after the jump, over a
 * flat background then: one with texture gives the lost corners features
 * to settle on, and the target would be tracking again, on the background,
 * before the object is back. states, unless NULL, takes the track's state
 * in each frame from the jump's. With `neighbour', a second target, on the
 * background just below where the object jumps from, is tracked too. */
static ct_box
run_jump (int recovery, bool detector, int hidden, int after,
    ct_track_state *state, ct_track_state *states, bool neighbour)
{
  ct_params p;
  ct_params_init (&p);
  p.max_targets = 2;
  p.keypoint_recovery = recovery;
  ct_rng rng;
  ct_rng_seed (&rng, 1);
  ct_tracker *t;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, NULL), CT_OK);
  ct_box first = { 40, 60, OW, OH };
  ck_assert_int_eq (ct_tracker_add_target (t, &first, 0, NULL, NULL), CT_OK);
  ct_box above = { 40, 8, 80, 40 };
  if (neighbour)
    ck_assert_int_eq (ct_tracker_add_target (t, &above, 0, NULL, NULL),
        CT_OK);
  int n_tracks = neighbour ? 2 : 1;
  ct_frame fr = { CT_FORMAT_RGB, W, H, { rgb, NULL, NULL }, { 3 * W, 0, 0 } };
  ct_gray_view g = { gray, W, H, W };
  for (int f = 0; f < 12 + after; f++) {
    ct_box seen = { f < 12 ? 40.0f + f : 190.0f + f, 60.0f + f, OW, OH };
    render (seen.x, seen.y, f < 12 || f >= 12 + hidden, hidden > 0);
    int n_seen = !detector ? -1 : f < 12 ? 1 : 0;
    ck_assert_int_eq (ct_tracker_process_detections (t, &fr, &g, &seen,
            n_seen, NULL), CT_OK);
    int n;
    const ct_track *tr = ct_tracker_get_tracks (t, &n);
    ck_assert_int_eq (n, n_tracks);
    if (neighbour && f >= 12)
      ck_assert_int_eq (tr[1].state, CT_TRACK_TRACKING);
    if (states != NULL && f >= 12)
      states[f - 12] = tr[0].state;
  }
  int n;
  const ct_track *tr = ct_tracker_get_tracks (t, &n);
  ck_assert_int_eq (n, n_tracks);
  ct_box b = tr[0].box;
  *state = tr[0].state;
  ct_tracker_free (t);
  return b;
}

/* run_jump's track 8 frames after the jump, never hidden: its IoU with
 * the object. */
static float
iou_after_jump (int recovery, bool detector, bool neighbour,
    ct_track_state *state)
{
  enum { AFTER = 8 };
  ct_box truth = { 190.0f + 11 + AFTER, 60.0f + 11 + AFTER, OW, OH };
  ct_box b = run_jump (recovery, detector, 0, AFTER, state, NULL,
      neighbour);
  return ct_box_iou (b, truth);
}

START_TEST (test_lost_target_found_again)
{
  ct_track_state state;
  ck_assert_float_lt (iou_after_jump (0, false, false, &state), 0.1f);
  ck_assert_float_gt (iou_after_jump (1, false, false, &state), 0.7f);
  ck_assert_int_eq (state, CT_TRACK_TRACKING);
}
END_TEST

/* The frame after the jump in which the track is first tracking again. */
static int
found_after (int hidden)
{
  enum { AFTER = 24 };
  ct_track_state states[AFTER], state;
  run_jump (1, false, hidden, AFTER, &state, states, false);
  for (int f = 0; f < AFTER; f++)
    if (states[f] == CT_TRACK_TRACKING)
      return f;
  return AFTER;
}

/* A lost target is sought in every frame: an object back after any time
 * hidden is found in the frame it is back. A search that skipped frames
 * once the target had been lost for long would be cheaper, but deer's
 * recoveries each had one frame to be found in (docs/parameters.md, "A
 * sparser search of a long-lost target"). */
START_TEST (test_lost_target_sought_every_frame)
{
  ck_assert_int_eq (found_after (4), 4);
  ck_assert_int_eq (found_after (7), 7);
  ck_assert_int_eq (found_after (12), 12);
  ck_assert_int_eq (found_after (19), 19);
}
END_TEST

/* A track that its detector misses is the detector's to find again: the
 * keypoint search leaves it where it was lost, and it stays lost. */
START_TEST (test_missed_track_left_to_the_detector)
{
  ct_track_state state;
  ck_assert_float_lt (iou_after_jump (1, true, false, &state), 0.1f);
  ck_assert_int_eq (state, CT_TRACK_LOST);
}
END_TEST

/* A lost box beside another target is that target's to hide or to have
 * slid onto: the keypoint search leaves it, and the object that jumped
 * away is not found while its box stays there (its corners settle on the
 * background instead). Alone, it is found (test_lost_target_found_again). */
START_TEST (test_lost_beside_tracked_not_sought)
{
  ct_track_state state;
  ck_assert_float_lt (iou_after_jump (1, false, true, &state), 0.1f);
}
END_TEST

/* An object colour alone can move (its luma is fresh noise in every frame
 * but two, so KLT follows nothing), red left and blue right on a red
 * background with gray stripes: the background weights keep the blue
 * half, and the search's first-frame offset is a fifth of a width right.
 * It jumps out of the search's reach and stands still, seen the other way
 * round (blue left), so that the search now settles left of its centre;
 * its texture shows in the luma on the first frame and on the frame it is
 * found again in, where the keypoint search finds it. The centre error 5
 * frames after that. */
static float
error_after_recovery (void)
{
  ct_params p;
  ct_params_init (&p);
  ct_rng rng, noise;
  ct_rng_seed (&rng, 1);
  ct_rng_seed (&noise, 9);
  ct_tracker *t;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, NULL), CT_OK);
  float cx = 70, cy = 85;
  ct_box first = { cx - OW / 2, cy - OH / 2, OW, OH };
  ck_assert_int_eq (ct_tracker_add_target (t, &first, 0, NULL, NULL), CT_OK);
  ct_frame fr = { CT_FORMAT_RGB, W, H, { rgb, NULL, NULL }, { 3 * W, 0, 0 } };
  ct_gray_view g = { gray, W, H, W };
  enum { JUMP = 6, BACK = 9, LAST = 14 };
  for (int f = 0; f <= LAST; f++) {
    if (f == JUMP) {
      cx = 250;
      cy = 190;
    } else if (f > 0 && f < JUMP) {
      cx += 2;
    }
    bool textured = f == 0 || f == BACK;
    for (int y = 0; y < H; y++)
      for (int x = 0; x < W; x++) {
        float u = x + 0.5f - (cx - OW / 2), v = y + 0.5f - (cy - OH / 2);
        bool in = u >= 0 && u < OW && v >= 0 && v < OH;
        bool blue = in && (f >= JUMP ? u < OW / 2 : u >= OW / 2);
        bool stripe = !in && x % 8 == 0;
        uint8_t *c = &rgb[3 * (y * W + x)];
        c[0] = stripe ? 110 : blue ? 40 : 200;
        c[1] = stripe ? 110 : 40;
        c[2] = stripe ? 110 : blue ? 200 : 40;
        gray[y * W + x] = !textured ? (uint8_t) ct_rng_below (&noise, 256)
            : in ? (uint8_t) (40 + 200 * blocks (u, v)) : 128;
      }
    ck_assert_int_eq (ct_tracker_process (t, &fr, &g, NULL), CT_OK);
  }
  int n;
  const ct_track *tr = ct_tracker_get_tracks (t, &n);
  ck_assert_int_eq (n, 1);
  float ex = tr[0].box.x + tr[0].box.w / 2 - cx;
  float ey = tr[0].box.y + tr[0].box.h / 2 - cy;
  printf ("found again the other way round: centre error %.2f px, state %d\n",
      hypotf (ex, ey), tr[0].state);
  ct_tracker_free (t);
  return hypotf (ex, ey);
}

/* Where the keypoints placed the box, the search's offset is measured
 * again: the first frame's would carry the box two fifths of a width off
 * the object (25 px). */
START_TEST (test_search_offset_measured_where_found)
{
  ck_assert_float_le (error_after_recovery (), 3.0f);
}
END_TEST

START_TEST (test_orb_window_and_arguments)
{
  ct_orb *orb;
  ct_error err;
  ck_assert_int_eq (ct_orb_new (0, &orb, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_orb_new (500, NULL, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_orb_new (500, &orb, &err), CT_OK);
  render (100.0f, 100.0f, true, false);
  ct_gray_view g = { gray, W, H, W };
  const ct_keypoint *kps;
  int n;
  ct_box all = { 0, 0, W, H }, object = { 100, 100, OW, OH };
  ck_assert_int_eq (ct_orb_detect (orb, &g, object, &kps, &n, &err), CT_OK);
  ck_assert_int_gt (n, 10);
  /* The window is searched to its edge, and nothing beyond the patch's
   * reach of it is reported, in the frame's coordinates. */
  int inside = 0;
  for (int j = 0; j < n; j++) {
    ck_assert (kps[j].x >= 100 - 31 && kps[j].x <= 100 + OW + 31);
    ck_assert (kps[j].y >= 100 - 31 && kps[j].y <= 100 + OH + 31);
    inside += ct_box_contains (&object, kps[j].x, kps[j].y);
  }
  ck_assert_int_gt (inside, 10);
  ct_box away = { -500, -500, 20, 20 }, huge = { -3e9f, -3e9f, 6e9f, 6e9f };
  ck_assert_int_eq (ct_orb_detect (orb, &g, away, &kps, &n, &err), CT_OK);
  ck_assert_int_eq (n, 0);
  ct_box nan = { NAN, 0, 10, 10 };
  ck_assert_int_eq (ct_orb_detect (orb, &g, nan, &kps, &n, &err), CT_OK);
  ck_assert_int_eq (n, 0);
  /* A window wider than int reaches is the whole frame. */
  ck_assert_int_eq (ct_orb_detect (orb, &g, huge, &kps, &n, &err), CT_OK);
  int in_huge = n;
  ck_assert_int_eq (ct_orb_detect (orb, &g, all, &kps, &n, &err), CT_OK);
  ck_assert_int_eq (in_huge, n);
  ck_assert_int_eq (ct_orb_detect (orb, NULL, all, &kps, &n, &err),
      CT_ERR_INVALID);
  ct_gray_view narrow = { gray, W, H, W - 1 };
  ck_assert_int_eq (ct_orb_detect (orb, &narrow, all, &kps, &n, &err),
      CT_ERR_INVALID);
  ct_orb_free (orb);
  ct_orb_free (NULL);
}
END_TEST

/* A frame wider than 1280 px is searched at half its size: the keypoints
 * still fall on the object, in the frame's coordinates. */
START_TEST (test_orb_wide_frame)
{
  enum { WW = 1400, WH = 240 };
  static uint8_t wide[WW * WH];
  ct_box object = { 1000, 80, 2 * OW, 2 * OH };
  for (int y = 0; y < WH; y++)
    for (int x = 0; x < WW; x++)
      wide[y * WW + x] = ct_box_contains (&object, x, y)
          ? (uint8_t) (255 * blocks ((x - 1000) / 2.0f, (y - 80) / 2.0f))
          : 128;
  ct_orb *orb;
  ck_assert_int_eq (ct_orb_new (500, &orb, NULL), CT_OK);
  ct_gray_view g = { wide, WW, WH, WW };
  ct_box all = { 0, 0, WW, WH };
  const ct_keypoint *kps;
  int n;
  ck_assert_int_eq (ct_orb_detect (orb, &g, all, &kps, &n, NULL), CT_OK);
  ck_assert_int_gt (n, 10);
  ct_box near = ct_box_grow (object, 4);
  for (int j = 0; j < n; j++)
    ck_assert_msg (ct_box_contains (&near, kps[j].x, kps[j].y),
        "keypoint at (%g, %g)", kps[j].x, kps[j].y);
  ct_orb_free (orb);
}
END_TEST

START_TEST (test_window_reaches_each_axis_by_its_side)
{
  /* A walker's box, 20x60, last seen 2 frames ago: his centre may have
   * moved 3 widths across and 3 heights up or down since, and the window
   * holds every box around such a centre. */
  ct_target tg;
  memset (&tg, 0, sizeof tg);
  tg.seen_box = (ct_box) { 100, 50, 20, 60 };
  tg.box = (ct_box) { 104, 60, 20, 60 };
  tg.unseen = 2;
  ct_box w = ct_recover_window (&tg);
  ck_assert_float_eq_tol (w.w, 20 + 2 * 3 * 20, 1e-3);
  ck_assert_float_eq_tol (w.h, 60 + 2 * 3 * 60, 1e-3);
  ck_assert_float_eq_tol (w.x + w.w / 2, 110, 1e-3);
  ck_assert_float_eq_tol (w.y + w.h / 2, 80, 1e-3);
}
END_TEST

static Suite *
recover_suite (void)
{
  Suite *s = suite_create ("recover");
  TCase *votes = tcase_create ("votes");
  tcase_add_checked_fixture (votes, setup, teardown);
  tcase_add_test (votes, test_locate_moved_and_scaled);
  tcase_add_test (votes, test_background_does_not_vote);
  tcase_add_test (votes, test_consensus_needs_a_tenth);
  tcase_add_test (votes, test_window_reaches_each_axis_by_its_side);
  suite_add_tcase (s, votes);
  TCase *tracker = tcase_create ("tracker");
  tcase_set_timeout (tracker, 60);
  tcase_add_test (tracker, test_lost_target_found_again);
  tcase_add_test (tracker, test_lost_target_sought_every_frame);
  tcase_add_test (tracker, test_missed_track_left_to_the_detector);
  tcase_add_test (tracker, test_lost_beside_tracked_not_sought);
  tcase_add_test (tracker, test_search_offset_measured_where_found);
  tcase_add_test (tracker, test_orb_window_and_arguments);
  tcase_add_test (tracker, test_orb_wide_frame);
  suite_add_tcase (s, tracker);
  return s;
}

CT_CHECK_MAIN (recover_suite)
