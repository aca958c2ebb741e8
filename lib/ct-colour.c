/* The colour cue: Epanechnikov-weighted RGB 8x8x8 patch histograms (eq. 3)
 * compared by the Bhattacharyya coefficient (eq. 9). */
#include "ct-private.h"

#include <math.h>
#include <string.h>

/* The support of a reference given as roots (ct_hist_sqrt), into sup. */
static void
support_of (const float *sqrt_ref, ct_hist_support *sup)
{
  int n = 0;
  for (int u = 0; u < CT_HIST_BINS; u++) {
    if (sqrt_ref[u] > 0.0f) {
      sup->root[n] = sqrt_ref[u];
      sup->place[u] = (uint16_t) n++;
    } else {
      sup->place[u] = (uint16_t) (CT_HIST_BINS + (u & (CT_HIST_SPILL - 1)));
    }
  }
  sup->n = n;
}

/* Visits every pixel of the patch with its kernel weight, adding it to
 * sums at its bin's place (place NULL: at its bin); returns the sum of
 * weights, the 1 / C_h of eq. 3. */
static float
accumulate (const ct_binmap *map, float cx, float cy, float h, float *sums,
    const uint16_t *place)
{
  int y0 = (int) ceilf (cy - h), y1 = (int) floorf (cy + h);
  int x0 = (int) ceilf (cx - h), x1 = (int) floorf (cx + h);
  if (y0 < 0) y0 = 0;
  if (y1 > map->height - 1) y1 = map->height - 1;
  if (x0 < 0) x0 = 0;
  if (x1 > map->width - 1) x1 = map->width - 1;
  float h2 = h * h, inv_h2 = 1.0f / h2, total = 0.0f;
  for (int y = y0; y <= y1; y++) {
    float dy2 = (y - cy) * (y - cy);
    const uint16_t *row = map->bins + (size_t) y * map->width;
    /* Every row spans the disc's square, its corners weighed 0: a row of
     * one length is a loop the branch predictor learns, where the disc's
     * chord changed length every row, and adding 0 changes no sum. */
    for (int x = x0; x <= x1; x++) {
      float k = ct_epanechnikov (((x - cx) * (x - cx) + dy2) * inv_h2);
      uint16_t u = row[x];
      sums[place != NULL ? place[u] : u] += k;
      total += k;
    }
  }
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

/* A patch's square as accumulate reads it, and (once columns_of has run)
 * the squared offsets of its columns, +inf past its last one: the squares
 * of a group read together are all side pixels a side, and a pixel beyond
 * a patch's own rows or columns then weighs exactly 0 (1 - inf is -inf,
 * and its maximum with 0 is 0), as adding 0 changes no sum. whole: its
 * centre is a whole pixel, and edge its square's edges less the centre. */
typedef struct {
  float cx, cy;
  int x0, y0, x1, y1;
  bool whole;
  int edge[4];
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
  q->whole = cx == floorf (cx) && cy == floorf (cy);
  if (q->whole) {
    q->edge[0] = q->x0 - (int) cx;
    q->edge[1] = q->x1 - (int) cx;
    q->edge[2] = q->y0 - (int) cy;
    q->edge[3] = q->y1 - (int) cy;
  }
  return true;
}

static void
columns_of (patch_square *q, int side)
{
  for (int j = 0; j < side; j++) {
    int x = q->x0 + j;
    q->dx2[j] = x <= q->x1 ? (x - q->cx) * (x - q->cx) : INFINITY;
  }
}

/* How far pixel j of a square of radius h lies, on its axis, from the
 * nearest place the centre can take: x0 = ceil (cx - h) puts cx - x0 in
 * (h - 1, h]. */
static float
reach_of (int j, float h)
{
  return (float) j > h ? (float) j - h
      : (float) j < h - 1.0f ? h - 1.0f - (float) j : 0.0f;
}

/* The columns of each row of the square that can weigh more than 0 for
 * some centre, into s: a pixel half a pixel further than h from every
 * place the centre can take weighs 0 in any rounding (its r^2 exceeds
 * 1 + 1/h), and is not visited: about a fifth of the square at radius 6.
 * The exact rows and columns (patch_square's +inf) still decide which of
 * the visited pixels count. */
static void
spans_for (float h, int side, ct_hist_scratch *s)
{
  float far2 = (h + 0.5f) * (h + 0.5f);
  for (int r = 0; r < side; r++) {
    float dr = reach_of (r, h);
    s->span_lo[r] = side;
    s->span_hi[r] = -1;
    for (int j = 0; j < side; j++) {
      float dj = reach_of (j, h);
      if (dr * dr + dj * dj < far2) {
        if (j < s->span_lo[r])
          s->span_lo[r] = j;
        s->span_hi[r] = j;
      }
    }
  }
  s->span_h = h;
}

/* The kernel weights of columns lo..hi of one row of a patch's square
 * (dy2: the row's squared offset) into k, four at a time where SSE is:
 * each is ct_epanechnikov's own subtraction, product and maximum, so the
 * weights are the same bits either way. */
static inline void
row_weights (const patch_square *q, float dy2, int lo, int hi, float inv_h2,
    float *k)
{
  int j = lo;
#ifdef __SSE__
  __m128 vdy2 = _mm_set1_ps (dy2), vinv = _mm_set1_ps (inv_h2);
  __m128 one = _mm_set1_ps (1.0f), zero = _mm_setzero_ps ();
  for (; j + 3 <= hi; j += 4) {
    __m128 r2 = _mm_mul_ps (_mm_add_ps (_mm_loadu_ps (q->dx2 + j), vdy2),
        vinv);
    _mm_storeu_ps (k + j, _mm_max_ps (_mm_sub_ps (one, r2), zero));
  }
#endif
  for (; j <= hi; j++)
    k[j] = ct_epanechnikov ((q->dx2[j] + dy2) * inv_h2);
}

/* Pixel j of a row of a patch's square (row: its bins from the square's
 * first column; k: its weights), as accumulate adds it. */
static inline void
add_pixel (const uint16_t *row, const float *k, int j, const uint16_t *place,
    float *sums, float *total)
{
  sums[place[row[j]]] += k[j];
  *total += k[j];
}

/* Row r of a patch's square, its bins from the square's first column. */
static inline const uint16_t *
square_row (const ct_binmap *map, const patch_square *q, int r)
{
  return map->bins + (size_t) (q->y0 + r) * map->width + q->x0;
}

static inline const uint16_t *
row_of (const ct_binmap *map, const patch_square *q, int r, float *dy2)
{
  int y = q->y0 + r;
  *dy2 = y <= q->y1 ? (y - q->cy) * (y - q->cy) : INFINITY;
  return square_row (map, q, r);
}

/* accumulate for two or three patches at once, each its own adds in its own
 * order: one patch is bound by its chains of float adds (the total, and a
 * bin's sum when neighbours share it), and independent ones overlap. The
 * third is a copy of the loop, not an index: over arrays indexed by the
 * patch, GCC kept the sums in memory and the loop ran at half the speed. */
static void
accumulate_group (const ct_binmap *map, patch_square *q, int count,
    int side, float h, const ct_hist_support **sup, ct_hist_scratch *s,
    float *total)
{
  const uint16_t *pa = sup[0]->place, *pb = sup[1]->place;
  const uint16_t *pc = sup[count - 1]->place;
  float inv_h2 = 1.0f / (h * h), ta = 0.0f, tb = 0.0f, tc = 0.0f;
  float ka[CT_PATCH_SIDE_MAX], kb[CT_PATCH_SIDE_MAX], kc[CT_PATCH_SIDE_MAX];
  /* Squares on eq. 9's grid share their weights, and accumulate_kernel
   * reads those kept once; the ones here are off it, each its own. */
  for (int g = 0; g < count; g++)
    columns_of (&q[g], side);
  for (int r = 0; r < side; r++) {
    float dya2, dyb2, dyc2;
    const uint16_t *ra = row_of (map, &q[0], r, &dya2);
    const uint16_t *rb = row_of (map, &q[1], r, &dyb2);
    int lo = s[0].span_lo[r], hi = s[0].span_hi[r];
    row_weights (&q[0], dya2, lo, hi, inv_h2, ka);
    row_weights (&q[1], dyb2, lo, hi, inv_h2, kb);
    if (count == 3) {
      const uint16_t *rc = row_of (map, &q[2], r, &dyc2);
      row_weights (&q[2], dyc2, lo, hi, inv_h2, kc);
      for (int j = lo; j <= hi; j++) {
        add_pixel (ra, ka, j, pa, s[0].sums, &ta);
        add_pixel (rb, kb, j, pb, s[1].sums, &tb);
        add_pixel (rc, kc, j, pc, s[2].sums, &tc);
      }
    } else {
      for (int j = lo; j <= hi; j++) {
        add_pixel (ra, ka, j, pa, s[0].sums, &ta);
        add_pixel (rb, kb, j, pb, s[1].sums, &tb);
      }
    }
  }
  total[0] = ta;
  total[1] = tb;
  total[2] = tc;
}

/* The weights of a square centred on a whole pixel with q's edges into s,
 * computed as row_weights computes them: a whole pixel's offsets are whole
 * numbers, so (x - cx)^2 is the same float for every such centre. Only
 * the columns of spans_for's spans are kept, so that the weights and
 * their sum are the bits accumulate_group adds. */
static void
kernel_for (const patch_square *q, float h, int side, ct_hist_scratch *s)
{
  float inv_h2 = 1.0f / (h * h), total = 0.0f;
  for (int r = 0; r < side; r++) {
    int dy = q->edge[2] + r;
    float dy2 = dy <= q->edge[3] ? (float) dy * (float) dy : INFINITY;
    float *k = s->kern + (size_t) r * side;
    s->kern_lo[r] = side;
    s->kern_hi[r] = -1;
    for (int j = 0; j < side; j++) {
      int dx = q->edge[0] + j;
      float dx2 = dx <= q->edge[1] ? (float) dx * (float) dx : INFINITY;
      k[j] = ct_epanechnikov ((dx2 + dy2) * inv_h2);
      if (k[j] > 0.0f && j >= s->span_lo[r] && j <= s->span_hi[r]) {
        if (j < s->kern_lo[r])
          s->kern_lo[r] = j;
        s->kern_hi[r] = j;
      }
    }
    for (int j = s->kern_lo[r]; j <= s->kern_hi[r]; j++)
      total += k[j];
  }
  memcpy (s->kern_edge, q->edge, sizeof s->kern_edge);
  s->kern_total = total;
  s->kern_h = h;
}

/* Whether the count squares of q can be read with s's kernel, computed
 * for them if need be: all centred on whole pixels with the same edges. */
static bool
kernel_serves (const patch_square *q, int count, float h, int side,
    ct_hist_scratch *s)
{
  if (side > CT_KERNEL_SIDE_MAX)
    return false;
  for (int g = 0; g < count; g++)
    if (!q[g].whole || memcmp (q[g].edge, q[0].edge, sizeof q->edge) != 0)
      return false;
  if (s->kern_h != h || memcmp (s->kern_edge, q[0].edge,
          sizeof s->kern_edge) != 0)
    kernel_for (&q[0], h, side, s);
  return true;
}

/* accumulate_group for squares kernel_serves: the kernel's weights of a
 * row, and only those above 0, which add to no sum when left out. */
static void
accumulate_kernel (const ct_binmap *map, const patch_square *q, int count,
    int side, const ct_hist_support **sup, ct_hist_scratch *s, float *total)
{
  const uint16_t *pa = sup[0]->place, *pb = sup[1]->place;
  const uint16_t *pc = sup[count - 1]->place;
  float *sa = s[0].sums, *sb = s[1].sums, *sc = s[count - 1].sums;
  for (int r = 0; r < side; r++) {
    int lo = s[0].kern_lo[r], hi = s[0].kern_hi[r];
    const float *k = s[0].kern + (size_t) r * side;
    const uint16_t *ra = square_row (map, &q[0], r);
    const uint16_t *rb = square_row (map, &q[1], r);
    if (count == 3) {
      const uint16_t *rc = square_row (map, &q[2], r);
      for (int j = lo; j <= hi; j++) {
        sa[pa[ra[j]]] += k[j];
        sb[pb[rb[j]]] += k[j];
        sc[pc[rc[j]]] += k[j];
      }
    } else {
      for (int j = lo; j <= hi; j++) {
        sa[pa[ra[j]]] += k[j];
        sb[pb[rb[j]]] += k[j];
      }
    }
  }
  for (int g = 0; g < count; g++)
    total[g] = s[0].kern_total;
}

/* Eq. 9 from a patch's sums in s by the places of sup, which it leaves
 * zeroed: sum_u sqrt (p_u / total) sqrt (q_u) over the reference's support,
 * in bin order, the reference's roots taken once a frame and the
 * normalisation once a patch. A bin outside the support would add
 * exactly 0, and one inside it that no pixel touched adds exactly 0, so
 * the sum is the one over the bins both hold. */
static double
coefficient (ct_hist_scratch *s, const ct_hist_support *sup, float total)
{
  float rho = 0.0f;
  for (int p = 0; p < sup->n; p++) {
    rho += sqrtf (s->sums[p]) * sup->root[p];
    s->sums[p] = 0.0f;
  }
  for (int k = 0; k < CT_HIST_SPILL; k++)
    s->sums[CT_HIST_BINS + k] = 0.0f;
  return total > 0.0f ? rho / sqrtf (total) : 0.0;
}

static double
patch_coefficient (const ct_binmap *map, float cx, float cy, float h,
    const ct_hist_support *sup, ct_hist_scratch *s)
{
  return coefficient (s, sup, accumulate (map, cx, cy, h, s->sums,
          sup->place));
}

double
ct_patch_bhattacharyya (const ct_binmap *map, float cx, float cy, float h,
    const float *sqrt_ref, ct_hist_scratch *s)
{
  support_of (sqrt_ref, &s->support);
  return patch_coefficient (map, cx, cy, h, &s->support, s);
}

/* The coefficients of the n patches waiting in q, each against its
 * reference's support sup[g], into out[at[g]]; n becomes 0. */
static void
flush (const ct_binmap *map, patch_square *q, int *n, int side, float h,
    const ct_hist_support **sup, ct_hist_scratch *s, double *out,
    const int *at)
{
  if (*n == 1) {
    out[at[0]] = patch_coefficient (map, q[0].cx, q[0].cy, h, sup[0], s);
  } else if (*n > 1) {
    float total[3];
    if (kernel_serves (q, *n, h, side, &s[0]))
      accumulate_kernel (map, q, *n, side, sup, s, total);
    else
      accumulate_group (map, q, *n, side, h, sup, s, total);
    for (int g = 0; g < *n; g++)
      out[at[g]] = coefficient (&s[g], sup[g], total[g]);
  }
  *n = 0;
}

/* The coefficient of each patch centred at centres[k] (visible[k], where
 * visible is given) against the reference at sqrt_refs + k * ref_stride,
 * into out[k]. Patches inside the frame are read in threes; one at the
 * frame's edge alone. One reference (a stride of 0) has its support taken
 * once; otherwise each patch's is taken into the scratch it is summed in. */
static void
coefficients (const ct_binmap *map, const ct_pt *centres, const bool *visible,
    int n, float h, const float *sqrt_refs, size_t ref_stride,
    ct_hist_scratch *scratch, double *out)
{
  int side = 2 * (int) ceilf (h) + 1, waiting = 0, at[3];
  patch_square q[3];
  const ct_hist_support *sup[3];
  if (scratch[0].span_h != h)
    spans_for (h, side, &scratch[0]);
  if (ref_stride == 0) {
    support_of (sqrt_refs, &scratch[0].support);
    sup[0] = sup[1] = sup[2] = &scratch[0].support;
  }
  for (int k = 0; k < n; k++) {
    if (visible != NULL && !visible[k])
      continue;
    if (ref_stride != 0) {
      support_of (sqrt_refs + (size_t) k * ref_stride,
          &scratch[waiting].support);
      sup[waiting] = &scratch[waiting].support;
    }
    if (square_of (map, centres[k].x, centres[k].y, h, side, &q[waiting])) {
      at[waiting++] = k;
      if (waiting == 3)
        flush (map, q, &waiting, side, h, sup, scratch, out, at);
      continue;
    }
    out[k] = patch_coefficient (map, centres[k].x, centres[k].y, h,
        sup[waiting], &scratch[waiting]);
  }
  flush (map, q, &waiting, side, h, sup, scratch, out, at);
}

void
ct_patch_coefficients (const ct_binmap *map, const ct_pt *centres, int n,
    float h, const float *sqrt_ref, ct_hist_scratch *scratch, double *out)
{
  coefficients (map, centres, NULL, n, h, sqrt_ref, 0, scratch, out);
}

double
ct_colour_likelihood (const ct_binmap *map, const ct_pt *corners,
    const bool *visible, int n, float h, const float *sqrt_refs,
    ct_hist_scratch *scratch, int *n_visible)
{
  double coef[CT_MAX_CORNERS], sum = 0.0;
  int count = 0;
  coefficients (map, corners, visible, n, h, sqrt_refs, CT_HIST_BINS,
      scratch, coef);
  /* In the corners' order, whatever order the patches were read in. */
  for (int i = 0; i < n; i++)
    if (visible[i]) {
      sum += coef[i];
      count++;
    }
  if (n_visible != NULL)
    *n_visible = count;
  return count > 0 ? sum / count : 0.0;
}
