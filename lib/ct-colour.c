/* The colour cue: Epanechnikov-weighted RGB 8x8x8 patch histograms (eq. 3)
 * compared by the Bhattacharyya coefficient (eq. 9). */
#include "ct-private.h"

#include <math.h>
#include <string.h>

/* Visits every pixel of the patch with its kernel weight; returns the sum of
 * weights, the 1 / C_h of eq. 3. */
static float
accumulate (const ct_binmap *map, float cx, float cy, float h, float *dense,
    ct_hist_scratch *scratch)
{
  int y0 = (int) ceilf (cy - h), y1 = (int) floorf (cy + h);
  int x0 = (int) ceilf (cx - h), x1 = (int) floorf (cx + h);
  if (y0 < 0) y0 = 0;
  if (y1 > map->height - 1) y1 = map->height - 1;
  if (x0 < 0) x0 = 0;
  if (x1 > map->width - 1) x1 = map->width - 1;
  float h2 = h * h, inv_h2 = 1.0f / h2, total = 0.0f;
  int n_touched = scratch != NULL ? scratch->n_touched : 0;
  for (int y = y0; y <= y1; y++) {
    float dy2 = (y - cy) * (y - cy);
    const uint16_t *row = map->bins + (size_t) y * map->width;
    /* Every row spans the disc's square, its corners weighed 0 and listed
     * nowhere: a row of one length is a loop the branch predictor learns,
     * where the disc's chord changed length every row, and adding 0
     * changes no sum. */
    for (int x = x0; x <= x1; x++) {
      float k = ct_epanechnikov (((x - cx) * (x - cx) + dy2) * inv_h2);
      uint16_t u = row[x];
      if (scratch != NULL) {
        /* Without a branch: the first touch of a bin is unpredictable. */
        scratch->touched[n_touched] = u;
        n_touched += (dense[u] == 0.0f) & (k > 0.0f);
      }
      dense[u] += k;
      total += k;
    }
  }
  if (scratch != NULL)
    scratch->n_touched = n_touched;
  return total;
}

void
ct_patch_histogram (const ct_binmap *map, float cx, float cy, float h,
    float *out)
{
  memset (out, 0, CT_HIST_BINS * sizeof *out);
  ct_hist_normalise (out, accumulate (map, cx, cy, h, out, NULL));
}

void
ct_hist_normalise (float *hist, float total)
{
  if (total <= 0.0f)
    return;
  for (int u = 0; u < CT_HIST_BINS; u++)
    hist[u] /= total;
}

double
ct_bhattacharyya (const float *p, const float *q)
{
  double rho = 0.0;
  for (int u = 0; u < CT_HIST_BINS; u++)
    rho += sqrt ((double) p[u] * q[u]);
  return rho;
}

void
ct_hist_sqrt (float *hist)
{
  for (int u = 0; u < CT_HIST_BINS; u++)
    hist[u] = sqrtf (hist[u]);
}

double
ct_patch_bhattacharyya (const ct_binmap *map, float cx, float cy, float h,
    const float *sqrt_ref, ct_hist_scratch *s)
{
  s->n_touched = 0;
  float total = accumulate (map, cx, cy, h, s->dense, s);
  /* sum_u sqrt (p_u / total) sqrt (q_u): one root a bin, the reference's
   * taken once a frame, and the normalisation once a patch. */
  float rho = 0.0f;
  for (int i = 0; i < s->n_touched; i++) {
    uint16_t u = s->touched[i];
    rho += sqrtf (s->dense[u]) * sqrt_ref[u];
    s->dense[u] = 0.0f;
  }
  return total > 0.0f ? rho / sqrtf (total) : 0.0;
}

double
ct_colour_likelihood (const ct_binmap *map, const ct_pt *corners,
    const bool *visible, int n, float h, const float *sqrt_refs,
    ct_hist_scratch *scratch, int *n_visible)
{
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < n; i++) {
    if (!visible[i])
      continue;
    sum += ct_patch_bhattacharyya (map, corners[i].x, corners[i].y, h,
        sqrt_refs + (size_t) i * CT_HIST_BINS, scratch);
    count++;
  }
  if (n_visible != NULL)
    *n_visible = count;
  return count > 0 ? sum / count : 0.0;
}
