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

/* The most pixels a side of a patch's square holds: patch_radius is at
 * most 64. */
#define CT_PATCH_SIDE_MAX (2 * 64 + 1)

/* A patch's square as accumulate reads it, and the squared offsets of its
 * columns, +inf past its last one: the pair's square is side pixels a side
 * for both, and a pixel beyond a patch's own rows or columns then weighs
 * exactly 0 (1 - inf is -inf, and its maximum with 0 is 0), as adding 0
 * changes no sum. */
typedef struct {
  float cx, cy;
  int x0, y0, x1, y1;
  float dx2[CT_PATCH_SIDE_MAX];
} patch_square;

static bool
square_of (const ct_binmap *map, float cx, float cy, float h, int side,
    patch_square *q)
{
  float fx = ceilf (cx - h), fy = ceilf (cy - h);
  /* Also false for a NaN centre. */
  if (!(fx >= 0.0f && fy >= 0.0f && fx + side <= (float) map->width
          && fy + side <= (float) map->height))
    return false;
  q->cx = cx;
  q->cy = cy;
  q->x0 = (int) fx;
  q->y0 = (int) fy;
  q->x1 = (int) floorf (cx + h);
  q->y1 = (int) floorf (cy + h);
  for (int j = 0; j < side; j++) {
    int x = q->x0 + j;
    q->dx2[j] = x <= q->x1 ? (x - cx) * (x - cx) : INFINITY;
  }
  return true;
}

/* accumulate for two patches at once, each its own adds in its own order:
 * one patch is bound by its chains of float adds (the total, and a bin's
 * sum when neighbours share it), and two independent ones overlap. */
static void
accumulate_pair (const ct_binmap *map, const patch_square *q, int side,
    float h, ct_hist_scratch *s, float *total)
{
  float inv_h2 = 1.0f / (h * h), ta = 0.0f, tb = 0.0f;
  float *da = s[0].dense, *db = s[1].dense;
  uint16_t *la = s[0].touched, *lb = s[1].touched;
  int na = 0, nb = 0;
  for (int r = 0; r < side; r++) {
    int ya = q[0].y0 + r, yb = q[1].y0 + r;
    float dya2 = ya <= q[0].y1 ? (ya - q[0].cy) * (ya - q[0].cy) : INFINITY;
    float dyb2 = yb <= q[1].y1 ? (yb - q[1].cy) * (yb - q[1].cy) : INFINITY;
    const uint16_t *ra = map->bins + (size_t) ya * map->width + q[0].x0;
    const uint16_t *rb = map->bins + (size_t) yb * map->width + q[1].x0;
    for (int j = 0; j < side; j++) {
      float ka = ct_epanechnikov ((q[0].dx2[j] + dya2) * inv_h2);
      float kb = ct_epanechnikov ((q[1].dx2[j] + dyb2) * inv_h2);
      uint16_t ua = ra[j], ub = rb[j];
      la[na] = ua;
      na += (da[ua] == 0.0f) & (ka > 0.0f);
      lb[nb] = ub;
      nb += (db[ub] == 0.0f) & (kb > 0.0f);
      da[ua] += ka;
      db[ub] += kb;
      ta += ka;
      tb += kb;
    }
  }
  s[0].n_touched = na;
  s[1].n_touched = nb;
  total[0] = ta;
  total[1] = tb;
}

/* Eq. 9 from a patch's sums in s, which it leaves zeroed. */
static double
coefficient (ct_hist_scratch *s, float total, const float *sqrt_ref)
{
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
ct_patch_bhattacharyya (const ct_binmap *map, float cx, float cy, float h,
    const float *sqrt_ref, ct_hist_scratch *s)
{
  s->n_touched = 0;
  return coefficient (s, accumulate (map, cx, cy, h, s->dense, s), sqrt_ref);
}

/* The coefficient of the patch in q that waits for a partner, read alone;
 * 0 when none waits, which adds nothing to a sum. */
static double
flush (const ct_binmap *map, const patch_square *q, float h,
    const float **waiting, ct_hist_scratch *s)
{
  if (*waiting == NULL)
    return 0.0;
  double rho = ct_patch_bhattacharyya (map, q->cx, q->cy, h, *waiting, s);
  *waiting = NULL;
  return rho;
}

double
ct_colour_likelihood (const ct_binmap *map, const ct_pt *corners,
    const bool *visible, int n, float h, const float *sqrt_refs,
    ct_hist_scratch *scratch, int *n_visible)
{
  int side = 2 * (int) ceilf (h) + 1, count = 0;
  patch_square q[2];
  const float *waiting = NULL;  /* the reference of the patch in q[0] */
  double sum = 0.0;
  for (int i = 0; i < n; i++) {
    if (!visible[i])
      continue;
    count++;
    const float *ref = sqrt_refs + (size_t) i * CT_HIST_BINS;
    if (square_of (map, corners[i].x, corners[i].y, h, side,
            &q[waiting != NULL])) {
      if (waiting == NULL) {
        waiting = ref;
        continue;
      }
      float total[2];
      accumulate_pair (map, q, side, h, scratch, total);
      sum += coefficient (&scratch[0], total[0], waiting);
      sum += coefficient (&scratch[1], total[1], ref);
      waiting = NULL;
      continue;
    }
    /* A patch at the frame's edge is read alone, after the one waiting, so
     * that the sum keeps the corners' order. */
    sum += flush (map, &q[0], h, &waiting, scratch);
    sum += ct_patch_bhattacharyya (map, corners[i].x, corners[i].y, h, ref,
        scratch);
  }
  sum += flush (map, &q[0], h, &waiting, scratch);
  if (n_visible != NULL)
    *n_visible = count;
  return count > 0 ? sum / count : 0.0;
}
