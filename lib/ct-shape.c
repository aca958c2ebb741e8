/* The shape cue of eq. 6-8: how well a particle's corners sit one by one on
 * the corners the KLT detector observed. */
#include "ct-private.h"

#include <math.h>

#define CT_SHAPE_CUTOFF2 (CT_SHAPE_REACH * CT_SHAPE_REACH)

double
ct_shape_s (ct_pt x, const ct_pt *z, int n_z, double scale)
{
  double inv = 1.0 / (scale * scale), s = 0.0;
  for (int j = 0; j < n_z; j++) {
    double dx = z[j].x - x.x, dy = z[j].y - x.y;
    double d2 = (dx * dx + dy * dy) * inv;
    if (d2 < CT_SHAPE_CUTOFF2)
      s += exp (-d2);
  }
  return s;
}

void
ct_shape_sums (const ct_pt *particles, int np, int n, const ct_pt *z,
    int n_z, double scale, ct_pt *near, double *s)
{
  float margin = (float) (CT_SHAPE_REACH * scale) + 1.0f;
  for (int i = 0; i < n; i++) {
    ct_box r = ct_box_bounds_every (particles + i, (size_t) np, (size_t) n,
        margin);
    int k = 0;
    for (int j = 0; j < n_z; j++)
      if (ct_box_contains (&r, z[j].x, z[j].y))
        near[k++] = z[j];
    for (int m = 0; m < np; m++)
      s[(size_t) m * n + i] = ct_shape_s (particles[(size_t) m * n + i],
          near, k, scale);
  }
}

double
ct_shape_likelihood_of (const double *s, const bool *visible, int n)
{
  double v = 0.0;
  for (int i = 0; i < n; i++)
    if (visible[i])
      v += (s[i] - 1.0) * (s[i] - 1.0);
  return exp (-v);
}
