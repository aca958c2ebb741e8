/* The three branches of eq. 5 and their exact conditions, on hand-built
 * observations. */
#include <math.h>
#include <string.h>

#include "ct-check.h"
#include "ct-private.h"

#define N_CORNERS 4

static ct_params params;
static ct_target tg;
static ct_rng rng;
static ct_pt near_buf[64];
static int near_idx[64], zone_idx[64];
static ct_hist_scratch hist[3];
static float box_scratch[2 * CT_HIST_BINS];
static ct_box occluders[2];
static uint32_t taken[8];
static ct_step_ctx ctx;

static void
setup (void)
{
  ct_params_init (&params);
  params.n_corners = N_CORNERS;
  params.n_particles = 10;
  params.sigma = 1.0;
  params.tra = 3;
  params.reassoc_radius = 8.0;
  params.reassoc_motion = 1.5;
  ck_assert (ct_target_alloc (&tg, &params));
  ct_rng_seed (&rng, 1);
  ct_step_ctx c = { &params, &rng, occluders, 0, taken, 0, near_buf, near_idx,
    zone_idx, hist, NULL, box_scratch, NULL, NULL };
  ctx = c;
  /* Four corners of a target moving right by 2 px a frame. */
  for (int i = 0; i < N_CORNERS; i++) {
    tg.est[i].x = 100.0f + 20.0f * (i % 2);
    tg.est[i].y = 100.0f + 20.0f * (i / 2);
    tg.assoc[i].feature = 10 + i;
    tg.assoc[i].vx = 2.0f;
    tg.assoc[i].has_motion = true;
    tg.assoc[i].lost_frames = 0;
  }
  ct_box b = { 90, 90, 40, 40 };
  tg.box = b;
  tg.phase = CT_TARGET_ACTIVE;
}

static void
teardown (void)
{
  ct_target_release (&tg);
}

static ct_klt_feature
feat (uint32_t id, float x, float y, float dx, float dy, ct_feature_status s)
{
  ct_klt_feature f = { id, x, y, dx, dy, s, CT_LOST_NONE };
  return f;
}

static ct_observation
observe (const ct_klt_feature *f, int n)
{
  ct_observation obs = { f, n, NULL, NULL, 640, 480, { 0.0f, 0.0f },
    { 0.0f, 0.0f } };
  return obs;
}

START_TEST (test_tracked_feature_uses_klt)
{
  ct_klt_feature f[4];
  for (int i = 0; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 2.1f, tg.est[i].y, 2.1f, 0.0f,
        CT_FEATURE_TRACKED);
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  for (int i = 0; i < 4; i++) {
    ck_assert_int_eq (tg.proposal[i].mode, CT_MODE_KLT);
    ck_assert_float_eq (tg.proposal[i].mx, 2.1f);
    ck_assert_float_eq (tg.proposal[i].var, 1.0f);
    ck_assert_float_eq (tg.assoc[i].vx, 2.1f);
  }
}
END_TEST

START_TEST (test_lost_feature_uses_ar2_until_tra)
{
  /* Corner 0's feature is lost; it keeps its last motion with twice the
   * variance for Tra - 1 frames, then tries re-association. */
  ct_klt_feature f[4];
  f[0] = feat (10, tg.est[0].x, tg.est[0].y, 0, 0, CT_FEATURE_LOST);
  for (int i = 1; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 2, tg.est[i].y, 2, 0,
        CT_FEATURE_TRACKED);
  ct_observation obs = observe (f, 4);
  for (int k = 1; k < params.tra; k++) {
    ct_target_choose_proposals (&tg, &obs, &ctx);
    ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
    ck_assert_float_eq (tg.proposal[0].mx, 2.0f);
    ck_assert_float_eq (tg.proposal[0].var, 2.0f);
    ck_assert_int_eq (tg.assoc[0].lost_frames, k);
    ck_assert_uint_eq (tg.assoc[0].feature, 0);
  }
}
END_TEST

START_TEST (test_occluded_corner_uses_ar2)
{
  /* Corner 3 lies in another target's box: even with its feature tracked it
   * keeps its last motion and drops the association. */
  ct_box occ = { 115, 115, 30, 30 };
  occluders[0] = occ;
  ctx.n_occluders = 1;
  ct_klt_feature f[4];
  for (int i = 0; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 2, tg.est[i].y, 2, 0,
        CT_FEATURE_TRACKED);
  f[3].dx = -5.0f; /* the occluder's motion */
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[3].mode, CT_MODE_OCCLUDED);
  ck_assert_float_eq (tg.proposal[3].mx, 2.0f);
  ck_assert_float_eq (tg.proposal[3].var, 2.0f);
  ck_assert_uint_eq (tg.assoc[3].feature, 0);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_KLT);
}
END_TEST

START_TEST (test_reassociation_after_tra)
{
  tg.assoc[0].feature = 0;
  tg.assoc[0].lost_frames = params.tra - 1;
  ct_klt_feature f[6];
  for (int i = 1; i < 4; i++)
    f[i - 1] = feat (10 + i, tg.est[i].x + 2, tg.est[i].y, 2, 0,
        CT_FEATURE_TRACKED);
  /* Near the predicted spot (est + 2, 0) but moving the other way: refused. */
  f[3] = feat (20, tg.est[0].x + 3, tg.est[0].y, -2, 0, CT_FEATURE_TRACKED);
  /* Similar motion but beyond 8 sigma: refused. */
  f[4] = feat (21, tg.est[0].x + 2, tg.est[0].y + 9, 2, 0,
      CT_FEATURE_TRACKED);
  /* Similar motion, 3 px off: chosen. */
  f[5] = feat (22, tg.est[0].x + 2, tg.est[0].y + 3, 2.5f, 0.5f,
      CT_FEATURE_TRACKED);
  ct_observation obs = observe (f, 6);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_REASSOCIATED);
  ck_assert_float_eq (tg.proposal[0].mx, f[5].x);
  ck_assert_float_eq (tg.proposal[0].my, f[5].y);
  ck_assert_float_eq (tg.proposal[0].var, 1.0f);
  ck_assert_uint_eq (tg.assoc[0].feature, 22);
  ck_assert_int_eq (tg.assoc[0].lost_frames, 0);
}
END_TEST

START_TEST (test_no_reassociation_in_occlusion)
{
  tg.assoc[0].feature = 0;
  tg.assoc[0].lost_frames = params.tra;
  ct_klt_feature f[4];
  for (int i = 1; i < 4; i++)
    f[i - 1] = feat (10 + i, tg.est[i].x + 2, tg.est[i].y, 2, 0,
        CT_FEATURE_TRACKED);
  f[3] = feat (22, tg.est[0].x + 2, tg.est[0].y + 3, 2, 0,
      CT_FEATURE_TRACKED);
  /* The candidate lies in another target's box, the corner does not. */
  ct_box occ = { f[3].x - 1, f[3].y - 1, 2, 2 };
  occluders[0] = occ;
  ctx.n_occluders = 1;
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
  /* A feature another target holds is refused too. */
  ctx.n_occluders = 0;
  taken[0] = 22;
  ctx.n_taken = 1;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
  ctx.n_taken = 0;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_REASSOCIATED);
}
END_TEST

/* Corner 0 lost for 2 Tra frames, with no similar feature near it, and the
 * other three followed, moving dx a frame; the features of extra also in
 * view, and the camera moving camera_x. Checks the branch corner 0 takes
 * and the feature it then holds. */
static void
check_long_loss (float dx, float camera_x, const ct_klt_feature *extra,
    int n_extra, ct_corner_mode mode, uint32_t feature)
{
  ct_klt_feature f[8];
  tg.assoc[0].feature = 0;
  tg.assoc[0].lost_frames = 2 * params.tra - 1;
  for (int i = 1; i < 4; i++) {
    tg.assoc[i].vx = dx;
    f[i - 1] = feat (10 + i, tg.est[i].x + dx, tg.est[i].y, dx, 0,
        CT_FEATURE_TRACKED);
  }
  memcpy (f + 3, extra, (size_t) n_extra * sizeof *f);
  ct_observation obs = observe (f, 3 + n_extra);
  obs.camera.x = camera_x;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, mode);
  ck_assert_uint_eq (tg.assoc[0].feature, feature);
}

START_TEST (test_feature_in_box_after_long_loss)
{
  /* A still target: a Gaussian on a live feature in the box, new ones
   * included, the one farthest from the other corners. */
  const ct_klt_feature extra[] = {
    feat (30, 118, 102, 0, 0, CT_FEATURE_NEW),   /* next to corner 1 */
    feat (31, 95, 95, 0, 0, CT_FEATURE_NEW),     /* far from all */
  };
  check_long_loss (0.0f, 0.0f, extra, 2, CT_MODE_REASSOCIATED, 31);
  ck_assert_float_eq (tg.proposal[0].mx, 95.0f);
}
END_TEST

START_TEST (test_new_feature_serves_still_target_only)
{
  /* The target moves 2 px a frame, over reassoc_motion (1.5): a new
   * feature in its box, with no motion yet, is not taken; a tracked one
   * that moves with the target is, and a still one is not. */
  const ct_klt_feature extra[] = {
    feat (31, 95, 95, 0, 0, CT_FEATURE_NEW),
    feat (32, 96, 128, 2, 0, CT_FEATURE_TRACKED),
    feat (33, 128, 92, 0, 0, CT_FEATURE_TRACKED),
  };
  check_long_loss (2.0f, 0.0f, extra, 1, CT_MODE_AR2, 0);
  check_long_loss (2.0f, 0.0f, extra, 3, CT_MODE_REASSOCIATED, 32);
  /* With the camera moving as the target does, the target is still
   * against it, and the new feature serves again. */
  const ct_klt_feature moved[] = { feat (31, 95, 95, 2, 0, CT_FEATURE_NEW) };
  check_long_loss (2.0f, 2.0f, moved, 1, CT_MODE_REASSOCIATED, 31);
}
END_TEST

START_TEST (test_distractor_motion_is_a_failure)
{
  /* Corner 2's feature stays still while the other three move 2 px: it is
   * treated as lost, the others as tracked. */
  ct_klt_feature f[4];
  for (int i = 0; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 2, tg.est[i].y, 2, 0,
        CT_FEATURE_TRACKED);
  f[2].dx = 0.0f;
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[2].mode, CT_MODE_AR2);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_KLT);
}
END_TEST

START_TEST (test_tolerance_grows_with_speed)
{
  /* A walker at about 9 px a frame (median of -8, -8, -10, -14): a limb 1 to
   * 2 px off is within 0.35 of the speed and followed; 5 px off is a
   * distractor. */
  ct_klt_feature f[4];
  for (int i = 0; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x - 8, tg.est[i].y, -8, 0,
        CT_FEATURE_TRACKED);
  f[1].dx = -10.0f;
  f[2].dx = -14.0f;
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[1].mode, CT_MODE_KLT);
  ck_assert_int_eq (tg.proposal[2].mode, CT_MODE_AR2);
}
END_TEST

START_TEST (test_corner_without_history_takes_target_motion)
{
  /* Corner 0 was never followed (no motion of its own) and its feature is
   * lost: it coasts with the target's median motion, not with zero. */
  for (int i = 0; i < N_CORNERS; i++)
    tg.assoc[i].has_motion = i != 0;
  tg.assoc[0].vx = 0.0f;
  ct_klt_feature f[4];
  f[0] = feat (10, tg.est[0].x, tg.est[0].y, 0, 0, CT_FEATURE_LOST);
  for (int i = 1; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 3, tg.est[i].y + 1, 3, 1,
        CT_FEATURE_TRACKED);
  ct_observation obs = observe (f, 4);
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
  ck_assert_float_eq (tg.proposal[0].mx, 3.0f);
  ck_assert_float_eq (tg.proposal[0].my, 1.0f);
}
END_TEST

/* Corners 0-1 on static background, 2-3 on an object moving -8 px a frame,
 * and four tracked features in the box's ring moving ring_dx. */
static ct_observation
object_and_ring (ct_klt_feature *f, float ring_dx)
{
  for (int i = 0; i < 4; i++) {
    float d = i < 2 ? 0.0f : -8.0f;
    f[i] = feat (10 + i, tg.est[i].x + d, tg.est[i].y, d, 0,
        CT_FEATURE_TRACKED);
  }
  float ring[4][2] = { { 80, 80 }, { 140, 80 }, { 80, 140 }, { 140, 140 } };
  for (int k = 0; k < 4; k++)
    f[4 + k] = feat (50 + k, ring[k][0], ring[k][1], ring_dx, 0,
        CT_FEATURE_TRACKED);
  return observe (f, 8);
}

/* object_and_ring's object corners followed, its background ones taken for
 * distractors. */
static void
assert_object_followed (void)
{
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
  ck_assert_int_eq (tg.proposal[1].mode, CT_MODE_AR2);
  ck_assert_int_eq (tg.proposal[2].mode, CT_MODE_KLT);
  ck_assert_int_eq (tg.proposal[3].mode, CT_MODE_KLT);
}

START_TEST (test_figure_over_ground)
{
  /* Two corners on static background inside the box, two on the object
   * moving 8 px a frame, static features all around the box: the object's
   * corners say how the target moves, the background ones are distractors.
   * Without the rule the median (-4) suits neither. */
  ct_klt_feature f[8];
  ct_observation obs = object_and_ring (f, 0.0f);
  params.figure_ground = 1;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  assert_object_followed ();

  for (int i = 0; i < 4; i++)
    tg.assoc[i].feature = 10 + i;
  params.figure_ground = 0;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_ne (tg.proposal[2].mode, CT_MODE_KLT);
  ck_assert_int_ne (tg.proposal[3].mode, CT_MODE_KLT);
}
END_TEST

START_TEST (test_figure_against_dominant_motion)
{
  /* The same corners, but the ring around the box moves with the object,
   * as the front of a target does beyond a box that trails it; the image's
   * dominant motion is still. The ring's median would make the object's
   * corners the distractors; against the dominant motion the static ones
   * are. Then a camera panning with the object: everything static in the
   * image moves by -8, so the corners that moved by 0 are the object's. */
  ct_klt_feature f[8];
  ct_observation obs = object_and_ring (f, -8.0f);
  params.figure_ground = 1;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  assert_object_followed ();

  for (int i = 0; i < 4; i++)
    tg.assoc[i].feature = 10 + i;
  obs.dominant.x = -8.0f;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_KLT);
  ck_assert_int_eq (tg.proposal[1].mode, CT_MODE_KLT);
  ck_assert_int_ne (tg.proposal[2].mode, CT_MODE_KLT);
  ck_assert_int_ne (tg.proposal[3].mode, CT_MODE_KLT);
}
END_TEST

START_TEST (test_camera_refine)
{
  /* The coarse estimate (3, -1) picks the background's motion; the features
   * within a tolerance of it refine it by their median, and a target's own
   * features, lost ones and too few agreeing leave it alone. */
  ct_klt_feature f[7];
  f[0] = feat (1, 10, 10, 3.4f, -1.2f, CT_FEATURE_TRACKED);
  f[1] = feat (2, 20, 10, 3.5f, -1.1f, CT_FEATURE_TRACKED);
  f[2] = feat (3, 30, 10, 3.6f, -1.3f, CT_FEATURE_TRACKED);
  f[3] = feat (4, 40, 10, -9.0f, 7.0f, CT_FEATURE_TRACKED);
  f[4] = feat (5, 50, 10, -9.2f, 7.1f, CT_FEATURE_TRACKED);
  f[5] = feat (6, 60, 10, 3.5f, -1.2f, CT_FEATURE_LOST);
  f[6] = feat (7, 70, 10, 3.5f, -1.2f, CT_FEATURE_NEW);
  float scratch[14];
  ct_pt coarse = { 3.0f, -1.0f };
  ct_pt m = ct_camera_refine (f, 7, coarse, 1.0f, scratch);
  ck_assert_float_eq (m.x, 3.5f);
  ck_assert_float_eq (m.y, -1.2f);
  m = ct_camera_refine (f, 2, coarse, 1.0f, scratch);
  ck_assert_float_eq (m.x, 3.0f);
  ck_assert_float_eq (m.y, -1.0f);
}
END_TEST

START_TEST (test_lost_corner_moves_with_camera)
{
  /* The camera pans by (3, 1) px; corner 0's feature is lost after it moved
   * by 2 px of its own. Its AR(2) proposal is its own motion plus the
   * camera's; the followed corners store their own motion. */
  ct_klt_feature f[4];
  f[0] = feat (10, tg.est[0].x, tg.est[0].y, 0, 0, CT_FEATURE_LOST);
  for (int i = 1; i < 4; i++)
    f[i] = feat (10 + i, tg.est[i].x + 5, tg.est[i].y + 1, 5, 1,
        CT_FEATURE_TRACKED);
  ct_observation obs = observe (f, 4);
  obs.camera.x = 3.0f;
  obs.camera.y = 1.0f;
  ct_target_choose_proposals (&tg, &obs, &ctx);
  ck_assert_int_eq (tg.proposal[0].mode, CT_MODE_AR2);
  ck_assert_float_eq (tg.proposal[0].mx, 5.0f);
  ck_assert_float_eq (tg.proposal[0].my, 1.0f);
  ck_assert_int_eq (tg.proposal[1].mode, CT_MODE_KLT);
  ck_assert_float_eq (tg.proposal[1].mx, 5.0f);
  ck_assert_float_eq (tg.assoc[1].vx, 2.0f);
  ck_assert_float_eq (tg.assoc[1].vy, 0.0f);
}
END_TEST

START_TEST (test_occluders_reaching)
{
  /* The boxes a region's points can lie in come first, and a point of the
   * region (its edges included) lies in some box exactly when it lies in
   * one of those; the others are kept behind them. */
  enum { N = 12, POINTS = 400 };
  ct_rng r;
  ct_rng_seed (&r, 9);
  for (int trial = 0; trial < 200; trial++) {
    ct_box all[N], boxes[N];
    for (int i = 0; i < N; i++) {
      ct_box b = { (float) (ct_rng_uniform (&r) * 300),
        (float) (ct_rng_uniform (&r) * 300),
        (float) (ct_rng_uniform (&r) * 60), (float) (ct_rng_uniform (&r) * 60)
      };
      all[i] = boxes[i] = b;
    }
    ct_pt pts[POINTS];
    float cx = (float) (ct_rng_uniform (&r) * 300);
    float cy = (float) (ct_rng_uniform (&r) * 300);
    for (int k = 0; k < POINTS; k++) {
      pts[k].x = cx + (float) (ct_rng_uniform (&r) * 40 - 20);
      pts[k].y = cy + (float) (ct_rng_uniform (&r) * 40 - 20);
    }
    ct_step_ctx c = ctx;
    c.occluders = boxes;
    c.n_occluders = N;
    ct_box region = ct_box_bounds (pts, POINTS, 0.0f);
    int n = ct_occluders_reaching (&c, region);
    ck_assert (n >= 0 && n <= N);
    for (int k = 0; k < POINTS; k++)
      ck_assert (ct_in_boxes (boxes, n, pts[k].x, pts[k].y)
          == ct_in_boxes (all, N, pts[k].x, pts[k].y));
    /* The region's own corners, on the edge of every box that stops there. */
    ct_pt corner = { region.x + region.w, region.y + region.h };
    ck_assert (ct_in_boxes (boxes, n, corner.x, corner.y)
        == ct_in_boxes (all, N, corner.x, corner.y));
    for (int i = 0; i < N; i++) {
      bool found = false;
      for (int j = 0; j < N; j++)
        found |= memcmp (&boxes[j], &all[i], sizeof all[i]) == 0;
      ck_assert (found);
    }
  }
}
END_TEST

static Suite *
proposal_suite (void)
{
  Suite *s = suite_create ("proposal");
  TCase *tc = tcase_create ("eq5");
  tcase_add_checked_fixture (tc, setup, teardown);
  tcase_add_test (tc, test_tracked_feature_uses_klt);
  tcase_add_test (tc, test_lost_feature_uses_ar2_until_tra);
  tcase_add_test (tc, test_occluded_corner_uses_ar2);
  tcase_add_test (tc, test_reassociation_after_tra);
  tcase_add_test (tc, test_no_reassociation_in_occlusion);
  tcase_add_test (tc, test_feature_in_box_after_long_loss);
  tcase_add_test (tc, test_new_feature_serves_still_target_only);
  tcase_add_test (tc, test_distractor_motion_is_a_failure);
  tcase_add_test (tc, test_tolerance_grows_with_speed);
  tcase_add_test (tc, test_corner_without_history_takes_target_motion);
  tcase_add_test (tc, test_figure_over_ground);
  tcase_add_test (tc, test_figure_against_dominant_motion);
  tcase_add_test (tc, test_camera_refine);
  tcase_add_test (tc, test_lost_corner_moves_with_camera);
  tcase_add_test (tc, test_occluders_reaching);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (proposal_suite)
