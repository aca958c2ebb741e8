/* The camera's motion in a frame: the image's dominant motion, refined on
 * the KLT features that share it. */
#include "ct-private.h"

#include <math.h>

ct_pt
ct_camera_refine (const ct_klt_feature *feats, int n_feats, ct_pt coarse,
    float tolerance, float *scratch)
{
  float *dx = scratch, *dy = scratch + n_feats;
  int n = 0;
  for (int j = 0; j < n_feats; j++) {
    const ct_klt_feature *f = &feats[j];
    if (f->status == CT_FEATURE_TRACKED
        && fabsf (f->dx - coarse.x) <= tolerance
        && fabsf (f->dy - coarse.y) <= tolerance) {
      dx[n] = f->dx;
      dy[n++] = f->dy;
    }
  }
  if (n < CT_CAMERA_MIN_FEATURES)
    return coarse;
  ct_pt m = { ct_median (dx, n), ct_median (dy, n) };
  return m;
}

ct_status
ct_camera_motion (ct_klt *klt, float *scratch, ct_pt *out, ct_error *err)
{
  double cx, cy;
  ct_status st = ct_klt_global_motion (klt, &cx, &cy, NULL, err);
  if (st != CT_OK)
    return st;
  int n;
  const ct_klt_feature *feats = ct_klt_features (klt, &n);
  ct_pt coarse = { (float) cx, (float) cy };
  float tolerance = (float) (1 << ct_klt_global_level (klt));
  *out = ct_camera_refine (feats, n, coarse, tolerance, scratch);
  return CT_OK;
}
