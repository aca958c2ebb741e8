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

double
ct_shape_likelihood_of (const double *s, const bool *visible, int n)
{
  double v = 0.0;
  for (int i = 0; i < n; i++)
    if (visible[i])
      v += (s[i] - 1.0) * (s[i] - 1.0);
  return exp (-v);
}

double
ct_shape_likelihood (const ct_pt *corners, const bool *visible, int n,
    const ct_pt *z, int n_z, double scale)
{
  double s[n > 0 ? n : 1];
  for (int i = 0; i < n; i++)
    s[i] = visible[i] ? ct_shape_s (corners[i], z, n_z, scale) : 0.0;
  return ct_shape_likelihood_of (s, visible, n);
}
