/* keypoint_recovery: a lost target moved to where its keypoint model's
 * consensus lies (ct_target_recover in ct-private.h); the model itself is
 * ct-keymodel.c's. */
#include "ct-private.h"

#include <math.h>

/* A target moves its own width across and its own height up or down in a
 * frame at most: the window widens by that for every frame it has not been
 * seen. Its larger side on both axes made a walker's window three times as
 * wide as his height allows, and ORB's cost follows the window's area. */
static ct_pt
reach (const ct_target *tg)
{
  const ct_box *seen = &tg->seen_box;
  float frames = (float) (tg->unseen + 1);
  ct_pt r = { frames * seen->w, frames * seen->h };
  return r;
}

ct_box
ct_recover_window (const ct_target *tg)
{
  /* The centres within reach, and the box around each. */
  ct_pt c = ct_box_centre (tg->seen_box), r = reach (tg);
  float hw = tg->box.w / 2 + r.x, hh = tg->box.h / 2 + r.y;
  ct_box w = { c.x - hw, c.y - hh, 2 * hw, 2 * hh };
  return w;
}

bool
ct_target_recover (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, const ct_keypoint *kps, int n, ct_recover_scratch *s,
    const ct_target *all, int n_slots)
{
  float cx, cy;
  int votes;
  if (!ct_keymodel_locate (&tg->keys, kps, n, s, &cx, &cy, &votes))
    return false;
  /* Within the ellipse of the reach's axes. */
  ct_pt seen = ct_box_centre (tg->seen_box), r = reach (tg);
  float ex = (cx - seen.x) / r.x, ey = (cy - seen.y) / r.y;
  if (!(ex * ex + ey * ey <= 1.0f))
    return false;
  ct_box b = { cx - tg->box.w / 2, cy - tg->box.h / 2, tg->box.w,
    tg->box.h };
  if (!ct_box_centre_inside (b, obs->width, obs->height))
    return false;
  /* Where another target is tracked, the keypoints are most likely its:
   * duplicates are not started, as ct_tracker's suppression would lose one
   * of the two again. */
  for (int j = 0; j < n_slots; j++) {
    const ct_target *o = &all[j];
    if (o != tg && o->phase == CT_TARGET_ACTIVE && o->state != CT_TRACK_LOST
        && ct_box_iou (o->box, b) > ctx->p->duplicate_iou)
      return false;
  }
  ct_box whole = b;
  b = ct_box_clip (b, obs->width, obs->height);
  /* Its colour must agree as well: keypoints alone mistake a look-alike
   * for the target where the first box held few of them. */
  ct_binmap_fill_box (obs->map, obs->frame, b);
  double rho = ct_box_similarity (obs->map, b, tg->model, ctx->box_scratch);
  if (!(rho >= ctx->p->colour_hold))
    return false;
  ct_target_start_at (tg, obs, ctx, b);
  /* The search's offset from its target is measured again here, as on the
   * first frame: the keypoints, not the search, placed the box, and the
   * first frame's offset, of a target seen then in another pose, pulled a
   * box they had placed well off its target in the next frame. */
  ct_target_measure_search_offset (tg, obs, ctx, whole);
  tg->box_rho = rho;
  return true;
}
