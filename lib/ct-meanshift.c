/* The box-level colour search: mean shift over the whole box (Comaniciu,
 * Ramesh and Meer, "Kernel-based object tracking", 2003) with the corrected
 * background-weighted model of Ning et al. (2012). Not in the paper, whose
 * colour cue lives in the corners' patches: it holds the box on a target
 * that KLT cannot follow (blur, fast or smooth objects), where every corner
 * is in the AR branch of eq. 5 and nothing else would move the box. */
#include "ct-private.h"

#include <math.h>
#include <string.h>

/* The ellipse inscribed in a box: its centre, half-axes, and the pixels of
 * the map it may cover. */
typedef struct {
  float cx, cy, ax, ay;
  int x0, y0, x1, y1;
} ellipse;

static ellipse
ellipse_of (const ct_binmap *map, ct_box b)
{
  ellipse e;
  ct_pt c = ct_box_centre (b);
  e.cx = c.x;
  e.cy = c.y;
  e.ax = b.w / 2;
  e.ay = b.h / 2;
  e.x0 = (int) fmaxf (ceilf (e.cx - e.ax), 0.0f);
  e.y0 = (int) fmaxf (ceilf (e.cy - e.ay), 0.0f);
  e.x1 = (int) fminf (floorf (e.cx + e.ax), (float) map->width - 1);
  e.y1 = (int) fminf (floorf (e.cy + e.ay), (float) map->height - 1);
  return e;
}

/* Adds the box's pixels to hist with the Epanechnikov profile over the
 * ellipse inscribed in it; returns the sum of the weights. */
static float
box_histogram (const ct_binmap *map, ct_box b, float *hist)
{
  ellipse e = ellipse_of (map, b);
  if (!(e.ax > 0.5f && e.ay > 0.5f))
    return 0.0f;
  float cx = e.cx, cy = e.cy, ax = e.ax, ay = e.ay;
  float total = 0.0f;
  for (int y = e.y0; y <= e.y1; y++) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    float ny = (y - cy) / ay;
    for (int x = e.x0; x <= e.x1; x++) {
      float nx = (x - cx) / ax;
      float k = ct_epanechnikov (nx * nx + ny * ny);
      hist[row[x]] += k;
      total += k;
    }
  }
  return total;
}

/* The ring between b and b grown by margin on every side, unweighted. */
static void
ring_histogram (const ct_binmap *map, ct_box b, float margin, float *hist)
{
  int x0 = (int) fmaxf (floorf (b.x - margin), 0.0f);
  int y0 = (int) fmaxf (floorf (b.y - margin), 0.0f);
  int x1 = (int) fminf (ceilf (b.x + b.w + margin), (float) map->width - 1);
  int y1 = (int) fminf (ceilf (b.y + b.h + margin), (float) map->height - 1);
  float total = 0.0f;
  for (int y = y0; y <= y1; y++) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    for (int x = x0; x <= x1; x++) {
      if (ct_box_contains (&b, (float) x, (float) y))
        continue;
      hist[row[x]] += 1.0f;
      total += 1.0f;
    }
  }
  ct_hist_normalise (hist, total);
}

void
ct_box_model (const ct_binmap *map, ct_box b, float margin, float *model,
    float *scratch)
{
  memset (model, 0, CT_HIST_BINS * sizeof *model);
  memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
  box_histogram (map, b, model);
  ring_histogram (map, b, margin, scratch);
  /* Colours common around the box count less in the model: v_u = o* / o_u,
   * o* the smallest non-zero share of the ring. */
  float least = INFINITY;
  for (int u = 0; u < CT_HIST_BINS; u++)
    if (scratch[u] > 0.0f)
      least = fminf (least, scratch[u]);
  float total = 0.0f;
  for (int u = 0; u < CT_HIST_BINS; u++) {
    if (scratch[u] > 0.0f)
      model[u] *= least / scratch[u];
    total += model[u];
  }
  ct_hist_normalise (model, total);
}

double
ct_box_similarity (const ct_binmap *map, ct_box b, const float *model,
    float *scratch)
{
  memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
  ct_hist_normalise (scratch, box_histogram (map, b, scratch));
  return ct_bhattacharyya (scratch, model);
}

/* One mean-shift step: the weighted mean of the pixel positions, weights
 * sqrt (q_u / p_u); the Epanechnikov profile's derivative is constant, so
 * every pixel inside the ellipse counts alike. */
static bool
shift_once (const ct_binmap *map, ct_box b, const float *model,
    const float *cand, float *nx_out, float *ny_out)
{
  /* A weight a bin, not a pixel: a box has far more pixels than bins. */
  double weight[CT_HIST_BINS];
  for (int u = 0; u < CT_HIST_BINS; u++)
    weight[u] = cand[u] > 0.0f && model[u] > 0.0f
        ? sqrt ((double) model[u] / cand[u]) : 0.0;
  ellipse e = ellipse_of (map, b);
  float cx = e.cx, cy = e.cy, ax = e.ax, ay = e.ay;
  double sx = 0.0, sy = 0.0, sw = 0.0;
  for (int y = e.y0; y <= e.y1; y++) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    float ny = (y - cy) / ay;
    for (int x = e.x0; x <= e.x1; x++) {
      float nx = (x - cx) / ax;
      if (nx * nx + ny * ny >= 1.0f)
        continue;
      double w = weight[row[x]];
      if (w == 0.0)
        continue;
      sx += w * x;
      sy += w * y;
      sw += w;
    }
  }
  if (sw <= 0.0)
    return false;
  *nx_out = (float) (sx / sw);
  *ny_out = (float) (sy / sw);
  return true;
}

ct_box
ct_mean_shift (ct_binmap *map, const ct_frame *frame, ct_box start,
    const float *model, int max_iterations, float max_shift, float *scratch,
    double *rho_start, double *rho)
{
  ct_box b = start;
  if (max_iterations < 1) {
    ct_binmap_fill_box (map, frame, start);
    *rho_start = ct_box_similarity (map, start, model, scratch);
  }
  for (int it = 0; it < max_iterations; it++) {
    ct_binmap_fill_box (map, frame, b);
    memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
    ct_hist_normalise (scratch, box_histogram (map, b, scratch));
    if (it == 0)
      *rho_start = ct_bhattacharyya (scratch, model);
    float nx, ny;
    if (!shift_once (map, b, model, scratch, &nx, &ny))
      break;
    nx = fminf (fmaxf (nx - start.w / 2, start.x - max_shift),
        start.x + max_shift);
    ny = fminf (fmaxf (ny - start.h / 2, start.y - max_shift),
        start.y + max_shift);
    float dx = nx - b.x, dy = ny - b.y;
    b.x = nx;
    b.y = ny;
    if (dx * dx + dy * dy < 0.25f)
      break;
  }
  ct_binmap_fill_box (map, frame, b);
  *rho = ct_box_similarity (map, b, model, scratch);
  return b;
}
