/* The camera's motion in a frame, from the KLT features around the targets
 * that belong to none of them. */
#include "ct-private.h"

ct_pt
ct_camera_motion (const ct_klt_feature *feats, int n_feats,
    const ct_box *boxes, int n_boxes, float *scratch)
{
  ct_pt none = { 0.0f, 0.0f };
  float *dx = scratch, *dy = scratch + n_feats;
  int n = 0;
  for (int j = 0; j < n_feats; j++) {
    const ct_klt_feature *f = &feats[j];
    if (f->status != CT_FEATURE_TRACKED)
      continue;
    bool inside = false;
    for (int b = 0; b < n_boxes && !inside; b++)
      inside = ct_box_contains (&boxes[b], f->x, f->y);
    if (inside)
      continue;
    dx[n] = f->dx;
    dy[n++] = f->dy;
  }
  if (n < CT_CAMERA_MIN_FEATURES)
    return none;
  ct_pt m = { ct_median (dx, n), ct_median (dy, n) };
  return m;
}
