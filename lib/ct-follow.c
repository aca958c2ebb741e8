/* The box follows its corners: the median motion and scale change of the
 * corners KLT followed, or its own last velocity when none was followed. The
 * paper takes the rectangle around the corners; corners sit inside the
 * object and a few drift, so the box moves with their medians instead. */
#include "ct-private.h"

#include <math.h>

ct_box
ct_box_follow (ct_box box, const ct_pt *prev, const ct_pt *cur,
    const bool *use, int n, float scale_gain)
{
  float ratio[32 * 31 / 2], dx[32], dy[32];
  int r = 0, k = 0;
  bool any = false;
  for (int i = 0; i < n; i++) {
    any |= use[i];
    for (int j = 0; use[i] && j < i; j++) {
      if (!use[j])
        continue;
      float d0 = hypotf (prev[i].x - prev[j].x, prev[i].y - prev[j].y);
      float d1 = hypotf (cur[i].x - cur[j].x, cur[i].y - cur[j].y);
      if (d0 > 2.0f)
        ratio[r++] = d1 / d0;
    }
  }
  /* Four corners (six pairs) at least, so that one or two distracted
   * corners cannot set the scale. */
  float scale = r >= CT_SCALE_MIN_PAIRS
      ? 1.0f + scale_gain * (ct_median (ratio, r) - 1.0f) : 1.0f;
  /* Scaling about the box centre c, a corner at p moves to
   * c + t + scale (p - c): each corner implies a translation t; the median
   * of those is the centre's motion. */
  ct_pt c = ct_box_centre (box);
  float cx = c.x, cy = c.y;
  for (int i = 0; i < n; i++) {
    if (any && !use[i])
      continue;
    dx[k] = cur[i].x - cx - scale * (prev[i].x - cx);
    dy[k++] = cur[i].y - cy - scale * (prev[i].y - cy);
  }
  ct_box out;
  out.w = box.w * scale;
  out.h = box.h * scale;
  out.x = cx + ct_median (dx, k) - out.w / 2;
  out.y = cy + ct_median (dy, k) - out.h / 2;
  return out;
}

int
ct_target_follow_box (ct_target *tg, const ct_params *p, ct_pt camera)
{
  int n = p->n_corners, followed = 0;
  /* The others are extrapolated (AR), jumped (re-associated) or hidden. */
  for (int i = 0; i < n; i++)
    followed += tg->followed[i] = tg->proposal[i].mode == CT_MODE_KLT;
  if (followed >= CT_BOX_MIN_FOLLOWED) {
    ct_box b = ct_box_follow (tg->box, tg->prev, tg->est, tg->followed, n,
        (float) p->scale_gain);
    ct_pt to = ct_box_centre (b), from = ct_box_centre (tg->box);
    tg->box_vx = to.x - from.x - camera.x;
    tg->box_vy = to.y - from.y - camera.y;
    tg->box = b;
  } else {
    tg->box.x += tg->box_vx + camera.x;
    tg->box.y += tg->box_vy + camera.y;
  }
  return followed;
}
