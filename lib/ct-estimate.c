/* Normalisation, the MMSE and MAP estimates (sec. 3) and systematic
 * resampling when the estimate spreads too far (sec. 4.3). */
#include "ct-private.h"

#include <math.h>

bool
ct_normalise_weights (const double *logw, double *w, int n)
{
  double top = -INFINITY;
  for (int m = 0; m < n; m++)
    if (logw[m] > top)
      top = logw[m];
  if (!isfinite (top)) {
    for (int m = 0; m < n; m++)
      w[m] = 1.0 / n;
    return false;
  }
  double sum = 0.0;
  for (int m = 0; m < n; m++) {
    w[m] = exp (logw[m] - top);
    sum += w[m];
  }
  for (int m = 0; m < n; m++)
    w[m] /= sum;
  return true;
}

void
ct_estimate_state (const ct_pt *particles, const double *w, int n_particles,
    int n, ct_estimate kind, ct_pt *out)
{
  if (kind == CT_ESTIMATE_MAP) {
    int best = 0;
    for (int m = 1; m < n_particles; m++)
      if (w[m] > w[best])
        best = m;
    for (int i = 0; i < n; i++)
      out[i] = particles[(size_t) best * n + i];
    return;
  }
  for (int i = 0; i < n; i++) {
    double x = 0.0, y = 0.0;
    for (int m = 0; m < n_particles; m++) {
      x += w[m] * particles[(size_t) m * n + i].x;
      y += w[m] * particles[(size_t) m * n + i].y;
    }
    out[i].x = (float) x;
    out[i].y = (float) y;
  }
}

double
ct_estimate_spread (const ct_pt *particles, const double *w, int n_particles,
    int n, const ct_pt *est)
{
  double acc = 0.0;
  for (int m = 0; m < n_particles; m++) {
    const ct_pt *x = particles + (size_t) m * n;
    double d = 0.0;
    for (int i = 0; i < n; i++) {
      double dx = x[i].x - est[i].x, dy = x[i].y - est[i].y;
      d += dx * dx + dy * dy;
    }
    acc += w[m] * d;
  }
  return sqrt (acc / n);
}

void
ct_systematic_resample (const double *w, int n_particles, ct_rng *rng,
    int *out_index)
{
  double step = 1.0 / n_particles;
  double u = ct_rng_uniform (rng) * step;
  double c = w[0];
  int j = 0;
  for (int m = 0; m < n_particles; m++) {
    double target = u + m * step;
    while (target > c && j < n_particles - 1)
      c += w[++j];
    out_index[m] = j;
  }
}
