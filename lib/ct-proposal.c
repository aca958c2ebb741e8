/* Drawing from the mixed proposal of eq. 5 and the uniform windowed prior of
 * eq. 1; which branch a corner takes is decided in ct-associate.c. */
#include "ct-private.h"

#include <math.h>

double
ct_log_gauss2 (double dx, double dy, double var)
{
  return -(dx * dx + dy * dy) / (2.0 * var) - log (2.0 * M_PI * var);
}

void
ct_proposal_draw (const ct_corner_proposal *pr, ct_pt prev, ct_rng *rng,
    ct_pt *out, double *log_q)
{
  double sd = sqrt (pr->var);
  double nx = ct_rng_gaussian (rng) * sd, ny = ct_rng_gaussian (rng) * sd;
  double mx = pr->mx, my = pr->my;
  if (!ct_proposal_jumps (pr)) {
    mx += prev.x;
    my += prev.y;
  }
  out->x = (float) (mx + nx);
  out->y = (float) (my + ny);
  if (log_q != NULL)
    *log_q += ct_log_gauss2 (nx, ny, pr->var);
}

bool
ct_prior_inside (const ct_pt *prev, const ct_pt *cur,
    const ct_corner_proposal *pr, int n, double window)
{
  double w2 = window * window;
  for (int i = 0; i < n; i++) {
    if (ct_proposal_jumps (&pr[i]))
      continue;
    double dx = cur[i].x - prev[i].x, dy = cur[i].y - prev[i].y;
    if (dx * dx + dy * dy > w2)
      return false;
  }
  return true;
}
