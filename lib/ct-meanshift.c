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

/* Whether the pixel at normalised offset (nx, ny) from the ellipse's centre
 * is inside it: the one test both the histogram and the shift use. */
static inline bool
inside_ellipse (float nx, float ny)
{
  return nx * nx + ny * ny < 1.0f;
}

/* The first and last columns inside the ellipse of the row at normalised
 * height ny (xa > xb when none). Rounding keeps the test monotone in
 * |x - cx|, so the inside of a row is one run: found from the chord's
 * closed form, then settled by the test itself, it holds exactly the pixels
 * a scan of the whole row would keep. Skipping the rest saves a fifth of
 * the box and a mispredicted branch at each end of every row. */
static void
row_run (const ellipse *e, float ny, int *xa, int *xb)
{
  float half = e->ax * sqrtf (fmaxf (1.0f - ny * ny, 0.0f));
  int a = (int) fmaxf (ceilf (e->cx - half), (float) e->x0);
  int b = (int) fminf (floorf (e->cx + half), (float) e->x1);
  while (a > e->x0 && inside_ellipse ((a - 1 - e->cx) / e->ax, ny))
    a--;
  while (a <= b && !inside_ellipse ((a - e->cx) / e->ax, ny))
    a++;
  if (b < a - 1)
    b = a - 1;
  while (b < e->x1 && inside_ellipse ((b + 1 - e->cx) / e->ax, ny))
    b++;
  while (b >= a && !inside_ellipse ((b - e->cx) / e->ax, ny))
    b--;
  *xa = a;
  *xb = b;
}

/* A large box is read on a grid of every step-th pixel, the step as long
 * as leaves CT_SEARCH_SAMPLES pixels of the ellipse on it: on 1080p video a
 * near walker's box has ten times as many, and reading them all was a
 * fifth of the frame's time. The grid is the image's, so that every
 * position of the search reads pixels of the same lattice. */
int
ct_box_grid_step (ct_box b)
{
  float step = sqrtf (3.14159265f * (b.w / 2) * (b.h / 2) / CT_SEARCH_SAMPLES);
  return step < 2.0f ? 1 : (int) step;
}

static int
grid_first (int from, int step)
{
  return (from + step - 1) / step * step;
}

float
ct_box_histogram (const ct_binmap *map, ct_box b, float *hist)
{
  ellipse e = ellipse_of (map, b);
  if (!(e.ax > 0.5f && e.ay > 0.5f))
    return 0.0f;
  float cx = e.cx, cy = e.cy, ax = e.ax, ay = e.ay;
  float total = 0.0f;
  int step = ct_box_grid_step (b);
  for (int y = grid_first (e.y0, step); y <= e.y1; y += step) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    float ny = (y - cy) / ay;
    int xa, xb;
    row_run (&e, ny, &xa, &xb);
    for (int x = grid_first (xa, step); x <= xb; x += step) {
      float nx = (x - cx) / ax;
      float k = ct_epanechnikov (nx * nx + ny * ny);
      hist[row[x]] += k;
      total += k;
    }
  }
  return total;
}

/* Counts row's pixels from xa to xb into hist; returns how many. */
static float
count_run (const uint16_t *row, int xa, int xb, float *hist)
{
  for (int x = xa; x <= xb; x++)
    hist[row[x]] += 1.0f;
  return xb >= xa ? (float) (xb - xa + 1) : 0.0f;
}

void
ct_ring_histogram (const ct_binmap *map, ct_box b, float margin, float *hist)
{
  int x0 = (int) fmaxf (floorf (b.x - margin), 0.0f);
  int y0 = (int) fmaxf (floorf (b.y - margin), 0.0f);
  int x1 = (int) fminf (ceilf (b.x + b.w + margin), (float) map->width - 1);
  int y1 = (int) fminf (ceilf (b.y + b.h + margin), (float) map->height - 1);
  /* A row that crosses b leaves out the pixels ct_box_contains puts in it,
   * ceil (b.x) to floor (b.x + b.w); the counts are whole numbers, so the
   * order they are added in does not matter. */
  int in0 = (int) fmaxf (ceilf (b.x), (float) x0);
  int in1 = (int) fminf (floorf (b.x + b.w), (float) x1);
  float total = 0.0f;
  for (int y = y0; y <= y1; y++) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    if ((float) y >= b.y && (float) y <= b.y + b.h && in0 <= in1)
      total += count_run (row, x0, in0 - 1, hist)
          + count_run (row, in1 + 1, x1, hist);
    else
      total += count_run (row, x0, x1, hist);
  }
  ct_hist_normalise (hist, total);
}

/* Each colour of the normalised model weighted by the posterior that a pixel
 * of it lies in the box, from the two regions' pixel counts: H_O / (H_O +
 * H_S) (Possegger, Mauthner and Bischof, CVPR 2015). The counts are the
 * shares times the areas, so a ring larger than its box makes its colours
 * that much likelier background; a colour the ring lacks keeps its weight,
 * and one the target shares with its surroundings keeps part of it. */
static void
surround_weights (float *model, const float *ring, ct_box b, float margin)
{
  double ao = (double) b.w * b.h;
  double as = (double) (b.w + 2 * margin) * (b.h + 2 * margin) - ao;
  float total = 0.0f;
  for (int u = 0; u < CT_HIST_BINS; u++) {
    double ho = model[u] * ao, hs = ring[u] * as;
    if (ho > 0.0)
      model[u] = (float) (model[u] * (ho / (ho + hs)));
    total += model[u];
  }
  ct_hist_normalise (model, total);
}

void
ct_box_models (const ct_binmap *map, ct_box b, float margin,
    ct_colour_model kind, float *model, float *surround, float *scratch)
{
  memset (model, 0, CT_HIST_BINS * sizeof *model);
  memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
  float in_box = ct_box_histogram (map, b, model);
  ct_ring_histogram (map, b, margin, scratch);
  if (surround != NULL) {
    memcpy (surround, model, CT_HIST_BINS * sizeof *surround);
    ct_hist_normalise (surround, in_box);
    surround_weights (surround, scratch, b, margin);
  }
  if (kind == CT_COLOUR_MODEL_SURROUND) {
    ct_hist_normalise (model, in_box);
    surround_weights (model, scratch, b, margin);
    return;
  }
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

void
ct_box_model (const ct_binmap *map, ct_box b, float margin,
    ct_colour_model kind, float *model, float *scratch)
{
  ct_box_models (map, b, margin, kind, model, NULL, scratch);
}

double
ct_box_similarity (const ct_binmap *map, ct_box b, const float *model,
    float *scratch)
{
  memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
  ct_hist_normalise (scratch, ct_box_histogram (map, b, scratch));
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
  float cy = e.cy, ay = e.ay;
  double sx = 0.0, sy = 0.0, sw = 0.0;
  int step = ct_box_grid_step (b);
  for (int y = grid_first (e.y0, step); y <= e.y1; y += step) {
    const uint16_t *row = map->bins + (size_t) y * map->width;
    float ny = (y - cy) / ay;
    int xa, xb;
    row_run (&e, ny, &xa, &xb);
    for (int x = grid_first (xa, step); x <= xb; x += step) {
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
    double *rho_start, double *rho, float *start_hist)
{
  ct_box b = start;
  if (max_iterations < 1) {
    ct_binmap_fill_box (map, frame, start);
    *rho_start = ct_box_similarity (map, start, model, scratch);
    if (start_hist != NULL)
      memcpy (start_hist, scratch, CT_HIST_BINS * sizeof *scratch);
  }
  for (int it = 0; it < max_iterations; it++) {
    ct_binmap_fill_box (map, frame, b);
    memset (scratch, 0, CT_HIST_BINS * sizeof *scratch);
    ct_hist_normalise (scratch, ct_box_histogram (map, b, scratch));
    if (it == 0) {
      *rho_start = ct_bhattacharyya (scratch, model);
      if (start_hist != NULL)
        memcpy (start_hist, scratch, CT_HIST_BINS * sizeof *scratch);
    }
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
