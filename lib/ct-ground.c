/* The ground plane, for the size of published boxes (ct_params.perspective).
 * Not in the paper. A still camera that looks down on objects standing on
 * flat ground shows each one taller the lower it stands: its height in the
 * image is linear in the distance of its foot below the horizon (Hoiem,
 * Efros and Hebert, CVPR 2006), so whatever its own size an object's height
 * at one place over its height at another is the ratio of one line's
 * values there. The line is fitted to the first boxes, where the caller or
 * the detector gave the size. docs/parameters.md measures it. */
#include "ct-private.h"

#include <math.h>

void
ct_ground_reset (ct_ground *g)
{
  *g = (ct_ground) { 0 };
}

void
ct_ground_add (ct_ground *g, ct_box first, int width, int height)
{
  /* A box that meets the frame's edge holds part of its object: its height
   * is not the object's. */
  if (!ct_box_inside (ct_box_grow (first, 1.0f), width, height))
    return;
  double y = first.y + first.h / 2.0, h = first.h;
  g->n += 1.0;
  g->sy += y;
  g->sh += h;
  g->syy += y * y;
  g->syh += y * h;
  g->shh += h * h;
  g->slog_aspect += log ((double) first.w / first.h);
  /* Fitted here, where the sums change (once a target), not for every
   * published box. */
  g->plane = ct_ground_fit (g, &g->slope, &g->intercept);
  g->aspect = exp (g->slog_aspect / g->n);
}

/* Student's t at the one-sided 5% level, dof degrees of freedom: the table
 * to 30, then the Cornish-Fisher expansion about the normal's 1.645, within
 * 0.001 of the exact value from 30 on. */
static double
t_critical (int dof)
{
  static const double table[] = { 6.314, 2.920, 2.353, 2.132, 2.015,
    1.943, 1.895, 1.860, 1.833, 1.812, 1.796, 1.782, 1.771, 1.761, 1.753,
    1.746, 1.740, 1.734, 1.729, 1.725, 1.721, 1.717, 1.714, 1.711, 1.708,
    1.706, 1.703, 1.701, 1.699, 1.697 };
  if (dof <= 30)
    return table[dof - 1];
  double z = 1.6448536, v = dof;
  return z + (z * z * z + z) / (4.0 * v)
      + (5.0 * pow (z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * v * v);
}

bool
ct_ground_fit (const ct_ground *g, double *slope, double *intercept)
{
  double n = g->n;
  if (n < 3.0)
    return false;
  double sxx = g->syy - g->sy * g->sy / n;
  double sxy = g->syh - g->sy * g->sh / n;
  double shh = g->shh - g->sh * g->sh / n;
  if (!(sxx > 0.0))
    return false;
  double a = sxy / sxx, residual = (shh - a * sxy) / (n - 2.0);
  /* Heights that do not grow downwards beyond chance (a camera at eye
   * level, one kind of object at one depth) give no plane. */
  if (!(a > 0.0) || (residual > 0.0
          && !(a / sqrt (residual / sxx) > t_critical ((int) n - 2))))
    return false;
  *slope = a;
  *intercept = (g->sh - a * g->sy) / n;
  return true;
}

ct_box
ct_ground_box (const ct_ground *g, ct_box box, ct_box first)
{
  if (!g->plane)
    return box;
  double a = g->slope, b = g->intercept;
  ct_pt c = ct_box_centre (box);
  double at_first = a * (first.y + first.h / 2.0) + b, here = a * c.y + b;
  /* Above the horizon the line says nothing. */
  if (!(at_first > 0.0 && here > 0.0))
    return box;
  /* The width from the aspect of all the first boxes, not this one's: a
   * first box shows its object in one pose (a walker mid-stride, or half
   * in view as he comes in), and where a plane holds, the objects are of
   * one kind (docs/parameters.md, "The first boxes' aspect in published
   * boxes"). */
  double tall = first.h * here / at_first;
  ct_box out = { 0, 0, (float) (tall * g->aspect), (float) tall };
  out.x = c.x - out.w / 2;
  out.y = c.y - out.h / 2;
  return out;
}
