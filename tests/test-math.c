/* The mathematics of each part, against values computed by hand. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct-check.h"
#include "ct-private.h"

/* ---- RNG ---- */

START_TEST (test_rng_reproducible)
{
  ct_rng a, b, c;
  ct_rng_seed (&a, 42);
  ct_rng_seed (&b, 42);
  ct_rng_seed (&c, 43);
  int differ = 0;
  for (int i = 0; i < 1000; i++) {
    uint64_t x = ct_rng_next (&a);
    ck_assert_uint_eq (x, ct_rng_next (&b));
    differ += x != ct_rng_next (&c);
  }
  ck_assert_int_ge (differ, 999);
}
END_TEST

START_TEST (test_rng_moments)
{
  ct_rng r;
  ct_rng_seed (&r, 7);
  enum { N = 200000 };
  double su = 0, sg = 0, sg2 = 0;
  int counts[10] = { 0 };
  for (int i = 0; i < N; i++) {
    double u = ct_rng_uniform (&r);
    ck_assert (u >= 0.0 && u < 1.0);
    su += u;
    double g = ct_rng_gaussian (&r);
    sg += g;
    sg2 += g * g;
    uint32_t k = ct_rng_below (&r, 10);
    ck_assert_uint_lt (k, 10);
    counts[k]++;
  }
  ck_assert_double_eq_tol (su / N, 0.5, 0.005);
  ck_assert_double_eq_tol (sg / N, 0.0, 0.01);
  ck_assert_double_eq_tol (sg2 / N, 1.0, 0.015);
  for (int k = 0; k < 10; k++)
    ck_assert_int_lt (abs (counts[k] - N / 10), N / 100);
}
END_TEST

/* ---- colour, eq. 3 and 9 ---- */

static ct_binmap
small_map (uint16_t *bins, int w, int h, uint16_t fill)
{
  for (int i = 0; i < w * h; i++)
    bins[i] = fill;
  ct_binmap m = { w, h, bins, NULL, 0 };
  return m;
}

START_TEST (test_epanechnikov_profile)
{
  ck_assert_float_eq (ct_epanechnikov (0.0f), 1.0f);
  ck_assert_float_eq (ct_epanechnikov (0.25f), 0.75f);
  ck_assert_float_eq (ct_epanechnikov (1.0f), 0.0f);
  ck_assert_float_eq (ct_epanechnikov (2.0f), 0.0f);
}
END_TEST

START_TEST (test_patch_histogram_by_hand)
{
  /* h = 2 at (2, 2): the centre weighs 1, its 4 neighbours 3/4, the 4
   * diagonals 1/2, the pixels at distance 2 nothing: 6 in all. */
  uint16_t bins[25];
  ct_binmap m = small_map (bins, 5, 5, 9);
  bins[2 * 5 + 2] = 3;
  static float hist[CT_HIST_BINS];
  ct_patch_histogram (&m, 2.0f, 2.0f, 2.0f, hist);
  ck_assert_float_eq_tol (hist[3], 1.0f / 6.0f, 1e-6f);
  ck_assert_float_eq_tol (hist[9], 5.0f / 6.0f, 1e-6f);
  static float ref[CT_HIST_BINS];
  ref[3] = 0.5f;
  ref[9] = 0.5f;
  /* sqrt(1/12) + sqrt(5/12) */
  ck_assert_double_eq_tol (ct_bhattacharyya (hist, ref), 0.934172, 1e-5);
  ck_assert_double_eq_tol (ct_bhattacharyya (hist, hist), 1.0, 1e-6);
}
END_TEST

START_TEST (test_patch_at_frame_edge)
{
  /* At the corner (0, 0) only a quarter of the patch exists: it is still
   * normalised, and a patch wholly outside is empty. */
  uint16_t bins[25];
  ct_binmap m = small_map (bins, 5, 5, 1);
  static float hist[CT_HIST_BINS];
  ct_patch_histogram (&m, 0.0f, 0.0f, 2.0f, hist);
  ck_assert_float_eq_tol (hist[1], 1.0f, 1e-6f);
  ct_patch_histogram (&m, -10.0f, -10.0f, 2.0f, hist);
  ck_assert_float_eq (hist[1], 0.0f);
}
END_TEST

/* A patch's scratch is left as it was found: every sum 0, the spilled
 * ones too. */
static void
assert_scratch_clear (const ct_hist_scratch *s)
{
  for (int u = 0; u < CT_HIST_BINS + CT_HIST_SPILL; u++)
    ck_assert_float_eq (s->sums[u], 0.0f);
}

START_TEST (test_sparse_bhattacharyya_matches_dense)
{
  /* The sparse path the filter uses against the plain two-histogram sum, on
   * random bin maps, positions and radii. */
  enum { W = 40, H = 30 };
  static uint16_t bins[W * H];
  static float ref[CT_HIST_BINS], hist[CT_HIST_BINS];
  static ct_hist_scratch scratch;
  ct_rng r;
  ct_rng_seed (&r, 3);
  for (int trial = 0; trial < 200; trial++) {
    for (int i = 0; i < W * H; i++)
      bins[i] = (uint16_t) ct_rng_below (&r, 24);
    ct_binmap m = { W, H, bins, NULL, 0 };
    ct_patch_histogram (&m, (float) (ct_rng_uniform (&r) * W),
        (float) (ct_rng_uniform (&r) * H), 5.0f, ref);
    float cx = (float) (ct_rng_uniform (&r) * W - 3);
    float cy = (float) (ct_rng_uniform (&r) * H - 3);
    float h = (float) (1.0 + ct_rng_uniform (&r) * 8);
    ct_patch_histogram (&m, cx, cy, h, hist);
    double want = ct_bhattacharyya (hist, ref);
    ct_hist_sqrt (ref);
    double got = ct_patch_bhattacharyya (&m, cx, cy, h, ref, &scratch);
    ck_assert_double_eq_tol (got, want, 1e-5);
  }
  assert_scratch_clear (&scratch);
  /* A patch holding every one of the 512 bins against a reference that
   * holds them all: a support of 512 places, the last bin's at the last,
   * and no spill. */
  enum { S = 64 };
  static uint16_t all[S * S];
  for (int i = 0; i < S * S; i++)
    all[i] = (uint16_t) (i % CT_HIST_BINS); /* 8 rows hold every bin */
  ct_binmap m = { S, S, all, NULL, 0 };
  for (int u = 0; u < CT_HIST_BINS; u++)
    ref[u] = 1.0f / CT_HIST_BINS;
  ct_patch_histogram (&m, 32.0f, 32.0f, 40.0f, hist);
  int present = 0;
  for (int u = 0; u < CT_HIST_BINS; u++)
    present += hist[u] > 0.0f;
  ck_assert_int_eq (present, CT_HIST_BINS);
  double want = ct_bhattacharyya (hist, ref);
  ct_hist_sqrt (ref);
  ck_assert_double_eq_tol (ct_patch_bhattacharyya (&m, 32.0f, 32.0f, 40.0f,
          ref, &scratch), want, 1e-5);
  assert_scratch_clear (&scratch);
}
END_TEST

START_TEST (test_colour_likelihood_visible_only)
{
  uint16_t bins[100];
  ct_binmap m = small_map (bins, 10, 10, 5);
  static float refs[2 * CT_HIST_BINS];
  refs[5] = 1.0f;                 /* corner 0: matches */
  refs[CT_HIST_BINS + 7] = 1.0f;  /* corner 1: disjoint */
  static ct_hist_scratch scratch[3];
  ct_pt c[2] = { { 4, 4 }, { 5, 5 } };
  bool both[2] = { true, true }, first[2] = { true, false };
  int nv;
  ck_assert_double_eq_tol (ct_colour_likelihood (&m, c, both, 2, 3.0f, refs,
          scratch, &nv), 0.5, 1e-6);
  ck_assert_int_eq (nv, 2);
  ck_assert_double_eq_tol (ct_colour_likelihood (&m, c, first, 2, 3.0f, refs,
          scratch, &nv), 1.0, 1e-6);
  ck_assert_int_eq (nv, 1);
}
END_TEST

START_TEST (test_colour_groups_match_single_patches)
{
  /* ct_colour_likelihood reads its patches three (or two) at a time; each
   * patch's sum must be the bits that reading it alone gives, for any
   * radius (whole or not, past the kept kernel's too), any sub-pixel
   * centre or a whole pixel's (eq. 9's cells, read with the kept kernel),
   * a patch at or past the edge, and any corners hidden. Runs of one bin,
   * as real patches have, and single pixels alternate on the map. */
  enum { W = 48, H = 40, N = 7 };
  static uint16_t bins[W * H];
  static float refs[N * CT_HIST_BINS];
  static ct_hist_scratch group[3], alone;
  ct_rng r;
  ct_rng_seed (&r, 11);
  const float radii[] = { 1.0f, 2.5f, 3.0f, 6.0f, 6.7f, 17.0f };
  for (int trial = 0; trial < 600; trial++) {
    for (int i = 0; i < W * H; i++)
      bins[i] = (i / 3) % 2 ? (uint16_t) ct_rng_below (&r, 40)
          : (uint16_t) ((i / 6) % 5);
    ct_binmap m = { W, H, bins, NULL, 0 };
    float h = radii[trial % 6];
    bool whole = trial % 12 >= 6;
    ct_pt c[N];
    bool vis[N];
    for (int i = 0; i < N; i++) {
      c[i].x = (float) (ct_rng_uniform (&r) * (W + 8) - 4);
      c[i].y = (float) (ct_rng_uniform (&r) * (H + 8) - 4);
      if (whole) {
        c[i].x = floorf (c[i].x);
        c[i].y = floorf (c[i].y);
      }
      vis[i] = ct_rng_uniform (&r) < 0.8;
      ct_patch_histogram (&m, (float) (ct_rng_uniform (&r) * W),
          (float) (ct_rng_uniform (&r) * H), 4.0f, refs + i * CT_HIST_BINS);
      ct_hist_sqrt (refs + i * CT_HIST_BINS);
    }
    double want = 0.0;
    int count = 0, nv;
    for (int i = 0; i < N; i++)
      if (vis[i]) {
        want += ct_patch_bhattacharyya (&m, c[i].x, c[i].y, h,
            refs + i * CT_HIST_BINS, &alone);
        count++;
      }
    want = count > 0 ? want / count : 0.0;
    double got = ct_colour_likelihood (&m, c, vis, N, h, refs, group, &nv);
    ck_assert_int_eq (nv, count);
    ck_assert_msg (memcmp (&got, &want, sizeof got) == 0,
        "trial %d, radius %g: %.17g read together, %.17g alone", trial,
        (double) h, got, want);
  }
  for (int g = 0; g < 3; g++)
    assert_scratch_clear (&group[g]);
}
END_TEST

START_TEST (test_particles_colour_by_cell)
{
  /* ct_particles_colour reads a corner's patch once a cell: each particle's
   * eq. 9 must be the bits ct_colour_likelihood gives at its corners moved
   * to their cells' centres, for particles that share cells, particles
   * at and past the edge, hidden corners, and a second call on other
   * particles (the table must be left empty). */
  enum { W = 48, H = 40, N = 5, NP = 60 };
  static uint16_t bins[W * H];
  static float refs[N * CT_HIST_BINS];
  static ct_hist_scratch group[3], alone[3];
  static ct_pt particles[NP * N];
  ct_colour_cells cells;
  ck_assert (ct_colour_cells_alloc (&cells, NP, N));
  ct_rng r;
  ct_rng_seed (&r, 5);
  for (int i = 0; i < W * H; i++)
    bins[i] = (uint16_t) ct_rng_below (&r, 30);
  ct_binmap m = { W, H, bins, NULL, 0 };
  for (int i = 0; i < N; i++) {
    ct_patch_histogram (&m, (float) (ct_rng_uniform (&r) * W),
        (float) (ct_rng_uniform (&r) * H), 4.0f, refs + i * CT_HIST_BINS);
    ct_hist_sqrt (refs + i * CT_HIST_BINS);
  }
  for (int call = 0; call < 2; call++) {
    /* Corners within a few pixels of one place each, so that cells are
     * shared; corner 4 around the frame's corner. */
    for (int k = 0; k < NP * N; k++) {
      int i = k % N;
      float cx = i == 4 ? 1.0f : 8.0f + 8.0f * i + 3.0f * call;
      particles[k].x = cx + (float) (ct_rng_uniform (&r) * 3 - 1.5);
      particles[k].y = (i == 4 ? 1.0f : 20.0f)
          + (float) (ct_rng_uniform (&r) * 3 - 1.5);
      cells.visible[k] = ct_rng_uniform (&r) < 0.85;
    }
    ct_particles_colour (&m, particles, NP, N, 3.5f, refs, &cells, group);
    for (int p = 0; p < NP; p++) {
      ct_pt at[N];
      for (int i = 0; i < N; i++) {
        at[i].x = floorf (particles[p * N + i].x * CT_CELLS_PER_PX + 0.5f)
            / CT_CELLS_PER_PX;
        at[i].y = floorf (particles[p * N + i].y * CT_CELLS_PER_PX + 0.5f)
            / CT_CELLS_PER_PX;
      }
      int nv;
      double want = ct_colour_likelihood (&m, at, cells.visible + p * N, N,
          3.5f, refs, alone, &nv);
      ck_assert_int_eq (cells.n_visible[p], nv);
      ck_assert_msg (memcmp (&cells.colour[p], &want, sizeof want) == 0,
          "call %d, particle %d: %.17g by cell, %.17g alone", call, p,
          cells.colour[p], want);
    }
  }
  for (int s = 0; s <= cells.mask; s++)
    ck_assert (cells.keys[s] == CT_CELL_EMPTY);
  assert_scratch_clear (&group[0]);
  ct_colour_cells_release (&cells);
}
END_TEST

/* ---- the box-level colour search ---- */

/* A 60x60 map: background bin 1 with every fifth column bin 2, and a 12x12
 * square of bin 7 at (24, 24). */
static ct_binmap
square_map (uint16_t *bins)
{
  enum { W = 60 };
  for (int y = 0; y < W; y++)
    for (int x = 0; x < W; x++)
      bins[y * W + x] = x >= 24 && x < 36 && y >= 24 && y < 36 ? 7
          : x % 5 == 0 ? 2 : 1;
  ct_binmap m = { W, W, bins, NULL, 0 };
  return m;
}

START_TEST (test_box_model_background_weighted)
{
  /* The ring is about 80% bin 1 and 20% bin 2: bin 1 is weighted by about
   * 0.2 / 0.8 in the model, bin 2, the ring's rarest, by 1, and bin 7
   * (absent from the ring) by 1. */
  static uint16_t bins[60 * 60];
  ct_binmap m = square_map (bins);
  static float plain[CT_HIST_BINS], model[CT_HIST_BINS], scratch[CT_HIST_BINS];
  ct_box box = { 20, 20, 20, 20 };
  ct_box_model (&m, box, 0.0f, CT_COLOUR_MODEL_BACKGROUND,
      plain, scratch);
  ct_box_model (&m, box, 8.0f, CT_COLOUR_MODEL_BACKGROUND,
      model, scratch);
  ck_assert_float_gt (plain[1], 0.0f);
  float r1 = model[1] / model[7], p1 = plain[1] / plain[7];
  float r2 = model[2] / model[7], p2 = plain[2] / plain[7];
  ck_assert_float_gt (r1 / p1, 0.15f);
  ck_assert_float_lt (r1 / p1, 0.3f);
  ck_assert_float_eq_tol (r2 / p2, 1.0f, 0.03f);
  double sum = 0.0;
  for (int u = 0; u < CT_HIST_BINS; u++)
    sum += model[u];
  ck_assert_double_eq_tol (sum, 1.0, 1e-5);
}
END_TEST

START_TEST (test_box_model_surround)
{
  /* Each colour of the plain model times H_O / (H_O + H_S), the counts its
   * share times the box's area (400) and the ring's (36^2 - 400 = 896):
   * bin 7, absent from the ring, keeps its weight. Unlike the background
   * weighting, bin 2 (the ring's rarest) loses some of its weight too. */
  static uint16_t bins[60 * 60];
  ct_binmap m = square_map (bins);
  static float plain[CT_HIST_BINS], model[CT_HIST_BINS], ning[CT_HIST_BINS],
      ring[CT_HIST_BINS], scratch[CT_HIST_BINS];
  ct_box box = { 20, 20, 20, 20 };
  ct_box_model (&m, box, 0.0f, CT_COLOUR_MODEL_BACKGROUND, plain, scratch);
  ct_box_model (&m, box, 8.0f, CT_COLOUR_MODEL_SURROUND, model, scratch);
  ct_box_model (&m, box, 8.0f, CT_COLOUR_MODEL_BACKGROUND, ning, scratch);
  memset (ring, 0, sizeof ring);
  ct_ring_histogram (&m, box, 8.0f, ring);
  ck_assert_float_eq_tol (ring[1] + ring[2], 1.0f, 1e-5f);
  for (int u = 1; u <= 2; u++) {
    double w = plain[u] * 400.0 / (plain[u] * 400.0 + ring[u] * 896.0);
    ck_assert_double_eq_tol (model[u] / model[7], plain[u] * w / plain[7],
        1e-4);
  }
  ck_assert_float_lt (model[2] / model[7], 0.99f * plain[2] / plain[7]);
  ck_assert_float_eq_tol (ning[2] / ning[7], plain[2] / plain[7], 0.03f);
  double sum = 0.0;
  for (int u = 0; u < CT_HIST_BINS; u++) {
    ck_assert_float_ge (model[u], 0.0f);
    sum += model[u];
  }
  ck_assert_double_eq_tol (sum, 1.0, 1e-5);
  /* Both models from one pass over the box and its ring: the same bits. */
  static float both[CT_HIST_BINS], both_surround[CT_HIST_BINS];
  ct_box_models (&m, box, 8.0f, CT_COLOUR_MODEL_BOTH, both, both_surround,
      scratch);
  ck_assert_int_eq (memcmp (both, ning, sizeof both), 0);
  ck_assert_int_eq (memcmp (both_surround, model, sizeof model), 0);
}
END_TEST

/* The scans the box and ring histograms replaced: every pixel of the box's
 * rectangle, those outside the ellipse weighed 0, and every pixel of the
 * grown rectangle tested against the box for the ring. */
static float
scan_box (const ct_binmap *m, ct_box b, float *hist)
{
  ct_pt c = ct_box_centre (b);
  float ax = b.w / 2, ay = b.h / 2, total = 0.0f;
  int x0 = (int) fmaxf (ceilf (c.x - ax), 0.0f);
  int y0 = (int) fmaxf (ceilf (c.y - ay), 0.0f);
  int x1 = (int) fminf (floorf (c.x + ax), (float) m->width - 1);
  int y1 = (int) fminf (floorf (c.y + ay), (float) m->height - 1);
  for (int y = y0; y <= y1; y++)
    for (int x = x0; x <= x1; x++) {
      float nx = (x - c.x) / ax, ny = (y - c.y) / ay;
      float k = ct_epanechnikov (nx * nx + ny * ny);
      hist[m->bins[y * m->width + x]] += k;
      total += k;
    }
  return total;
}

static void
scan_ring (const ct_binmap *m, ct_box b, float margin, float *ring)
{
  int x0 = (int) fmaxf (floorf (b.x - margin), 0.0f);
  int y0 = (int) fmaxf (floorf (b.y - margin), 0.0f);
  int x1 = (int) fminf (ceilf (b.x + b.w + margin), (float) m->width - 1);
  int y1 = (int) fminf (ceilf (b.y + b.h + margin), (float) m->height - 1);
  float n = 0.0f;
  for (int y = y0; y <= y1; y++)
    for (int x = x0; x <= x1; x++)
      if (!ct_box_contains (&b, (float) x, (float) y)) {
        ring[m->bins[y * m->width + x]] += 1.0f;
        n += 1.0f;
      }
  ct_hist_normalise (ring, n);
}

START_TEST (test_box_histogram_as_scanned)
{
  /* Boxes small enough to be read at every pixel, at sub-pixel positions,
   * some across the map's edges: the same bits as the whole scan. */
  enum { W = 97, H = 83 };
  static uint16_t bins[W * H];
  uint32_t s = 12345;
  for (int i = 0; i < W * H; i++) {
    s = s * 1664525u + 1013904223u;
    bins[i] = (uint16_t) (s >> 23);
  }
  ct_binmap m = { W, H, bins, NULL, 0 };
  static float got[CT_HIST_BINS], want[CT_HIST_BINS];
  for (int i = 0; i < 300; i++) {
    s = s * 1664525u + 1013904223u;
    float x = (float) (s % 12000) / 100.0f - 15.0f;
    s = s * 1664525u + 1013904223u;
    float y = (float) (s % 10000) / 100.0f - 15.0f;
    s = s * 1664525u + 1013904223u;
    float w = 1.0f + (float) (s % 7000) / 100.0f;
    float h = 1.0f + (float) ((s >> 16) % 7000) / 100.0f;
    ct_box b = { x, y, w, h };
    memset (got, 0, sizeof got);
    memset (want, 0, sizeof want);
    ck_assert_float_eq (ct_box_histogram (&m, b, got), scan_box (&m, b, want));
    ck_assert_mem_eq (got, want, sizeof got);
    memset (got, 0, sizeof got);
    memset (want, 0, sizeof want);
    ct_ring_histogram (&m, b, 8.0f, got);
    scan_ring (&m, b, 8.0f, want);
    ck_assert_mem_eq (got, want, sizeof got);
  }
}
END_TEST

START_TEST (test_box_histogram_grid)
{
  /* A 300x300 box is read on a grid of every third pixel, over the 10x10
   * patches of colour of a scene: the histogram is nearly the whole
   * scan's, from a ninth of the pixels. */
  enum { W = 400 };
  static uint16_t bins[W * W];
  uint32_t s = 777;
  uint16_t patch[40 * 40];
  for (int i = 0; i < 40 * 40; i++) {
    s = s * 1664525u + 1013904223u;
    patch[i] = (uint16_t) (s >> 23);
  }
  for (int y = 0; y < W; y++)
    for (int x = 0; x < W; x++)
      bins[y * W + x] = patch[(y / 10) * 40 + x / 10];
  ct_binmap m = { W, W, bins, NULL, 0 };
  static float grid[CT_HIST_BINS], full[CT_HIST_BINS];
  ct_box b = { 50.5f, 40.25f, 300, 300 };
  float n_grid = ct_box_histogram (&m, b, grid);
  float n_full = scan_box (&m, b, full);
  ck_assert_float_lt (n_grid, n_full / 8.0f);
  ck_assert_float_gt (n_grid, n_full / 10.0f);
  ct_hist_normalise (grid, n_grid);
  ct_hist_normalise (full, n_full);
  ck_assert_double_gt (ct_bhattacharyya (grid, full),
      1.0 - CT_SEARCH_GAIN_MARGIN);
  /* The grid's least count is the one the margin asks for. */
  ck_assert_double_ge (CT_SEARCH_SAMPLES,
      (CT_HIST_BINS - 1) / (8 * CT_SEARCH_GAIN_MARGIN));
}
END_TEST

START_TEST (test_mean_shift_converges)
{
  static uint16_t bins[60 * 60];
  ct_binmap m = square_map (bins);
  static float model[CT_HIST_BINS], scratch[CT_HIST_BINS];
  /* A pixel's position is its index, as in KLT: the square's centre is at
   * 29.5. */
  ct_box truth = { 21.5f, 21.5f, 16, 16 };
  ct_box_model (&m, truth, 8.0f, CT_COLOUR_MODEL_BACKGROUND,
      model, scratch);
  ct_box start = { 27, 18, 16, 16 };
  double rho0 = ct_box_similarity (&m, start, model, scratch), rho, first;
  static float start_hist[CT_HIST_BINS];
  ct_box got = ct_mean_shift (&m, NULL, start, model, 20, 16.0f, scratch,
      &first, &rho, start_hist);
  ck_assert_double_eq_tol (first, rho0, 1e-9);
  /* The two histograms it leaves are the ones its coefficients came from. */
  ck_assert (ct_bhattacharyya (start_hist, model) == first);
  ck_assert (ct_bhattacharyya (scratch, model) == rho);
  ck_assert_float_eq_tol (got.x, truth.x, 1.0f);
  ck_assert_float_eq_tol (got.y, truth.y, 1.0f);
  ck_assert_float_eq (got.w, start.w);
  ck_assert_double_gt (rho, rho0);
  ck_assert_double_ge (rho, 0.95);
  /* A shorter leash stops it max_shift px from the start on each axis. */
  got = ct_mean_shift (&m, NULL, start, model, 20, 2.0f, scratch, &first,
      &rho, NULL);
  ck_assert_float_eq_tol (got.x, start.x - 2.0f, 1e-4f);
  ck_assert_float_eq_tol (got.y, start.y + 2.0f, 1e-4f);
}
END_TEST

/* A box search over square_map, its model from the square's box. The
 * context and observation point into the fixture, which stays put. */
typedef struct {
  uint16_t bins[60 * 60];
  float model[CT_HIST_BINS], scratch[2 * CT_HIST_BINS];
  ct_binmap map;
  ct_params p;
  ct_step_ctx ctx;
  ct_observation obs;
  bool followed;          /* the one corner's: moved by KLT */
  ct_corner_assoc assoc;
} search_fixture;

static const ct_box square_box = { 21.5f, 21.5f, 16, 16 };

static void
search_fixture_init (search_fixture *f, int n_particles)
{
  f->map = square_map (f->bins);
  ct_box_model (&f->map, square_box, 8.0f, CT_COLOUR_MODEL_BACKGROUND,
      f->model, f->scratch);
  ct_params_init (&f->p);
  f->p.n_corners = 1;
  f->p.n_particles = n_particles;
  f->ctx = (ct_step_ctx) { .p = &f->p, .box_scratch = f->scratch };
  f->obs = (ct_observation) { .map = &f->map, .width = 60, .height = 60 };
}

START_TEST (test_search_from_last_box)
{
  /* The box coasted 20 px past the square, out of mean shift's reach from
   * there: the search from the box of the frame before finds it, and moves
   * the corners and particles with the box. */
  static search_fixture f;
  search_fixture_init (&f, 2);
  ct_box truth = square_box;
  ct_box last = { 23, 20, 16, 16 }, coasted = { 23, 40, 16, 16 };
  for (int from_last = 0; from_last < 2; from_last++) {
    ct_pt est = { 30, 48 }, particles[2] = { { 30, 48 }, { 31, 47 } };
    ct_target tg = { .box = coasted, .model = f.model, .est = &est,
      .particles = particles };
    ct_target_search_box (&tg, &f.obs, &f.ctx, from_last ? last : coasted,
        0);
    if (!from_last) {
      ck_assert_float_gt (tg.box.y, 30.0f);
      continue;
    }
    ck_assert_float_eq_tol (tg.box.x, truth.x, 1.0f);
    ck_assert_float_eq_tol (tg.box.y, truth.y, 1.0f);
    ck_assert_double_ge (tg.box_rho, 0.95);
    float dy = tg.box.y - coasted.y;
    ck_assert_float_eq_tol (est.y, 48 + dy, 1e-4f);
    ck_assert_float_eq_tol (particles[1].y, 47 + dy, 1e-4f);
  }
}
END_TEST

START_TEST (test_held_box_shifts_on_a_second_pull)
{
  /* The box stands 5.5 px right of the square. With two corners or more
   * followed, one frame's pull leaves it there; the next frame's, the same
   * way, moves it, corners and particles too; a pull against the frame
   * before's does not. With fewer followed the first pull moves it. A
   * search that gains nothing proposes nothing. */
  static search_fixture f;
  search_fixture_init (&f, 1);
  ck_assert_int_eq (f.p.colour_search, CT_COLOUR_SEARCH_ALWAYS);
  ct_box truth = square_box, off = { 27, 21.5f, 16, 16 };
  ct_pt est = { 35, 30 }, particle = { 35, 30 };
  ct_target tg = { .box = off, .model = f.model, .est = &est,
    .particles = &particle, .followed = &f.followed, .assoc = &f.assoc };
  ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD);
  ck_assert_float_eq (tg.box.x, off.x);
  ck_assert_float_eq (est.x, 35.0f);
  ck_assert_float_lt (tg.proposed.x, -4.0f);
  ck_assert_double_eq (tg.box_rho, ct_box_similarity (&f.map, off, f.model,
          f.scratch));
  ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD);
  ck_assert_float_eq_tol (tg.box.x, truth.x, 1.0f);
  ck_assert_float_eq_tol (est.x, 35.0f + tg.box.x - off.x, 1e-4f);
  ck_assert_float_eq_tol (particle.x, est.x, 1e-4f);
  /* At the square, nothing to gain. */
  ct_target_search_box (&tg, &f.obs, &f.ctx, tg.box, CT_SEARCH_HELD);
  ck_assert_float_eq (tg.proposed.x, 0.0f);
  ck_assert_float_eq (tg.proposed.y, 0.0f);
  /* The frame before pulled the other way. */
  tg.box = off;
  tg.proposed.x = 3.0f;
  ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD);
  ck_assert_float_eq (tg.box.x, off.x);
  /* Corners too few to hold the box: the first pull moves it. */
  tg.proposed.x = tg.proposed.y = 0.0f;
  ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD - 1);
  ck_assert_float_eq_tol (tg.box.x, truth.x, 1.0f);
}
END_TEST

START_TEST (test_held_shift_keeps_its_corners)
{
  /* A second pull moves the box 5.5 px left, onto the square. The one
   * corner KLT follows stands at the box's right edge: moving unlike the
   * background, it is the target's and the shift would leave it outside,
   * so the box stays; still like the background, or inside the box after
   * the shift, or outside the box before it, it does not hold the box;
   * nor does it where the image pans at 10 px a frame and it moves 1 px
   * less (the ground's parallax), nor where it moves against the box (a
   * corner passed to another walker). */
  static search_fixture f;
  search_fixture_init (&f, 1);
  ct_box off = { 27, 21.5f, 16, 16 };
  const float xs[6] = { 41, 41, 35, 44, 41, 41 };
  const float vxs[6] = { 2, 0, 2, 2, 9, 2 }, box_vxs[6] = { 2, 0, 2, 2, 9, -2 };
  for (int c = 0; c < 6; c++) {
    f.obs.dominant.x = c == 4 ? 10.0f : 0.0f;
    ct_pt est = { xs[c], 30 }, particle = est;
    f.followed = true;
    f.assoc = (ct_corner_assoc) { .vx = vxs[c] };
    ct_target tg = { .box = off, .model = f.model, .est = &est,
      .particles = &particle, .followed = &f.followed, .assoc = &f.assoc,
      .proposed = { -5.0f, 0.0f }, .box_vx = box_vxs[c] };
    ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD);
    ck_assert_float_lt (tg.proposed.x, -4.0f);
    if (c == 0) {
      ck_assert_float_eq (tg.box.x, off.x);
      ck_assert_float_eq (est.x, xs[c]);
    } else {
      ck_assert_float_eq_tol (tg.box.x, square_box.x, 1.0f);
    }
  }
}
END_TEST

START_TEST (test_both_models_gate_a_shift)
{
  /* colour_model both: with corners followed, a second pull towards the
   * square is not taken where the surround model matches the square worse
   * than the box where it stands (a model of the background right of the
   * square), and is taken where it matches it no worse (a model of the
   * square). */
  static search_fixture f;
  search_fixture_init (&f, 1);
  static float surround[CT_HIST_BINS], scratch[CT_HIST_BINS];
  ct_box off = { 27, 21.5f, 16, 16 }, elsewhere = { 40, 21.5f, 16, 16 };
  ct_pt est = { 35, 30 }, particle = { 35, 30 };
  ct_target tg = { .box = off, .model = f.model, .surround = surround,
    .est = &est, .particles = &particle, .followed = &f.followed,
    .assoc = &f.assoc };
  const ct_box *models[2] = { &elsewhere, &square_box };
  for (int allows = 0; allows < 2; allows++) {
    ct_box_model (&f.map, *models[allows], 8.0f, CT_COLOUR_MODEL_SURROUND,
        surround, scratch);
    tg.box = off;
    tg.proposed.x = -5.0f;
    tg.proposed.y = 0.0f;
    ct_target_search_box (&tg, &f.obs, &f.ctx, off, CT_SEARCH_HELD);
    ck_assert_float_lt (tg.proposed.x, -4.0f);
    if (allows)
      ck_assert_float_eq_tol (tg.box.x, square_box.x, 1.0f);
    else
      ck_assert_float_eq (tg.box.x, off.x);
  }
  /* With no corner followed, the background model's search alone moves a
   * box that stands alone, and the surround model's refusal holds one
   * that another target's box stands beside. */
  ct_box_model (&f.map, elsewhere, 8.0f, CT_COLOUR_MODEL_SURROUND, surround,
      scratch);
  ct_box other = { 2, 2, 12, 12 };
  for (int beside = 0; beside < 2; beside++) {
    f.ctx.occluders = &other;
    f.ctx.n_occluders = beside;
    tg.box = off;
    ct_target_search_box (&tg, &f.obs, &f.ctx, off, 0);
    if (beside)
      ck_assert_float_eq (tg.box.x, off.x);
    else
      ck_assert_float_eq_tol (tg.box.x, square_box.x, 1.0f);
  }
}
END_TEST

START_TEST (test_model_update)
{
  /* The square turns from bin 7 to bin 8: a track that holds takes 1% of
   * the new look a frame; one that is lost, matches under colour_hold, or
   * whose ring leaves the image, takes nothing. */
  static uint16_t bins[60 * 60];
  ct_binmap m = square_map (bins);
  static float model[CT_HIST_BINS], first[CT_HIST_BINS],
      scratch[2 * CT_HIST_BINS];
  ct_box box = { 21.5f, 21.5f, 16, 16 };
  ct_box_model (&m, box, 16.0f, CT_COLOUR_MODEL_BACKGROUND,
      first, scratch);
  for (int i = 0; i < 60 * 60; i++)
    bins[i] = bins[i] == 7 ? 8 : bins[i];
  ct_params p;
  ct_params_init (&p);
  ck_assert_double_eq_tol (p.model_update, 0.01, 1e-12);
  ct_step_ctx ctx = { .p = &p, .box_scratch = scratch };
  ct_observation obs = { .map = &m, .width = 60, .height = 60 };
  for (int c = 0; c < 5; c++) {
    memcpy (model, first, sizeof model);
    ct_target tg = { .box = box, .model = model, .box_rho = 0.9,
      .state = CT_TRACK_TRACKING };
    p.model_update = c == 1 ? 0.0 : 0.01;
    if (c == 2)
      tg.state = CT_TRACK_LOST;
    if (c == 3)
      tg.box_rho = p.colour_hold - 0.01;
    if (c == 4)
      tg.box.x = 4.0f;
    ct_target_update_model (&tg, &obs, &ctx);
    if (c > 0) {
      ck_assert_mem_eq (model, first, sizeof model);
      continue;
    }
    ck_assert_float_eq_tol (model[7], 0.99f * first[7], 1e-6f);
    ck_assert_float_gt (model[8], 0.005f);
    ck_assert_float_le (model[8], 0.01f);
  }
}
END_TEST

/* ---- shape, eq. 6-8, and eq. 10 ---- */

/* Eq. 7 and 8 over corners measured against every observation. */
static double
shape_likelihood (const ct_pt *corners, const bool *visible, int n,
    const ct_pt *z, int n_z, double scale)
{
  double s[8];
  for (int i = 0; i < n; i++)
    s[i] = ct_shape_s (corners[i], z, n_z, scale);
  return ct_shape_likelihood_of (s, visible, n);
}

START_TEST (test_shape_by_hand)
{
  ct_pt z[2] = { { 10, 10 }, { 30, 11 } };
  ct_pt x = { 10, 10 };
  /* One observed corner on it, the other 20 px away. */
  ck_assert_double_eq_tol (ct_shape_s (x, z, 2, 1.0), 1.0, 1e-9);
  ct_pt y = { 30, 10 };
  ck_assert_double_eq_tol (ct_shape_s (y, z, 2, 1.0), exp (-1.0), 1e-9);
  /* The distance unit scales d. */
  ck_assert_double_eq_tol (ct_shape_s (y, z, 2, 2.0), exp (-0.25), 1e-9);

  ct_pt corners[2] = { x, y };
  bool vis[2] = { true, true };
  double v = (exp (-1.0) - 1.0) * (exp (-1.0) - 1.0);
  ck_assert_double_eq_tol (shape_likelihood (corners, vis, 2, z, 2, 1.0),
      exp (-v), 1e-9);
  /* Two observed corners on one state corner also cost: s = 2, V = 1. */
  ct_pt zz[2] = { { 10, 10 }, { 10, 10 } };
  bool one[2] = { true, false };
  ck_assert_double_eq_tol (shape_likelihood (corners, one, 2, zz, 2, 1.0),
      exp (-1.0), 1e-9);
  /* A hidden corner is left out: nothing visible costs nothing. */
  bool none[2] = { false, false };
  ck_assert_double_eq_tol (shape_likelihood (corners, none, 2, z, 2, 1.0),
      1.0, 1e-12);
}
END_TEST

/* ct_shape_sums leaves out the observed corners far from a corner's
 * particles; each sum must still be ct_shape_s's to the bit, whether the
 * observations lie near, on the edge of its reach or far. */
START_TEST (test_shape_sums_match_every_observation)
{
  enum { NP = 40, N = 4, NZ = 60 };
  static ct_pt particles[NP * N], z[NZ], near[NZ];
  static double s[NP * N];
  uint32_t r = 99;
  for (int m = 0; m < NP; m++)
    for (int i = 0; i < N; i++) {
      r = r * 1664525u + 1013904223u;
      float jx = (float) (r >> 16) / 65536.0f * 6.0f - 3.0f;
      r = r * 1664525u + 1013904223u;
      float jy = (float) (r >> 16) / 65536.0f * 6.0f - 3.0f;
      particles[m * N + i] = (ct_pt) { 50.0f + 40.0f * i + jx, 80.0f + jy };
    }
  for (int j = 0; j < NZ; j++) {
    r = r * 1664525u + 1013904223u;
    float x = (float) (r >> 12 & 0xfff) / 4096.0f * 220.0f;
    r = r * 1664525u + 1013904223u;
    float y = 60.0f + (float) (r >> 12 & 0xfff) / 4096.0f * 40.0f;
    z[j] = (ct_pt) { x, y };
  }
  for (double scale = 1.0; scale <= 4.0; scale *= 2.0) {
    ct_shape_sums (particles, NP, N, z, NZ, scale, near, s);
    for (int k = 0; k < NP * N; k++)
      ck_assert (s[k] == ct_shape_s (particles[k], z, NZ, scale));
  }
}
END_TEST

START_TEST (test_mixed_likelihood)
{
  ck_assert_double_eq_tol (ct_mixed_likelihood (0.3, 0.5, 0.9), 0.78, 1e-12);
  ck_assert_double_eq_tol (ct_mixed_likelihood (1.0, 0.5, 0.9), 0.5, 1e-12);
  ck_assert_double_eq_tol (ct_mixed_likelihood (0.0, 0.5, 0.9), 0.9, 1e-12);
}
END_TEST

/* ---- initialisation by zones, sec. 4.3 ---- */

START_TEST (test_zones_quadrants)
{
  /* A 4x4 grid in a square, 4 zones: one corner in each quadrant. */
  ct_pt pts[16];
  int idx[16], out_index[4];
  for (int i = 0; i < 16; i++) {
    pts[i].x = 5.0f + 10.0f * (i % 4);
    pts[i].y = 5.0f + 10.0f * (i / 4);
  }
  ct_box box = { 0, 0, 40, 40 };
  ct_rng r;
  ct_rng_seed (&r, 1);
  for (int trial = 0; trial < 20; trial++) {
    ct_pt out[4];
    ct_init_zones (pts, idx, 16, box, 4, &r, out, out_index);
    int seen = 0;
    for (int i = 0; i < 4; i++) {
      ck_assert_int_ge (out_index[i], 0);
      ck_assert_float_eq (out[i].x, pts[out_index[i]].x);
      seen |= 1 << ((out[i].x > 20) + 2 * (out[i].y > 20));
    }
    ck_assert_int_eq (seen, 15);
  }
}
END_TEST

START_TEST (test_zones_equal_counts)
{
  /* Points bunched at the left: zones follow the points, not the area, so
   * every zone still holds 64 / 8 = 8 of them and every pick is distinct. */
  ct_pt pts[64];
  int idx[64], out_index[8];
  ct_rng r;
  ct_rng_seed (&r, 5);
  for (int i = 0; i < 64; i++) {
    double u = ct_rng_uniform (&r);
    pts[i].x = (float) (100.0 * u * u * u);
    pts[i].y = (float) (50.0 * ct_rng_uniform (&r));
  }
  ct_box box = { 0, 0, 100, 50 };
  ct_pt out[8];
  ct_init_zones (pts, idx, 64, box, 8, &r, out, out_index);
  for (int i = 0; i < 8; i++)
    for (int j = i + 1; j < 8; j++)
      ck_assert_int_ne (out_index[i], out_index[j]);
  /* The picks come in zone order: the first four zones, left of the median
   * in x, hold the 32 leftmost points. */
  float xs[64];
  for (int i = 0; i < 64; i++)
    xs[i] = pts[i].x;
  float median = ct_median (xs, 64);
  for (int i = 0; i < 4; i++)
    ck_assert_float_le (out[i].x, median);
  for (int i = 4; i < 8; i++)
    ck_assert_float_ge (out[i].x, median);
}
END_TEST

/* The selection's median is the sorted array's middle, or the mean of its
 * two middles, for every size, with ties (values drawn from few levels). */
START_TEST (test_median_matches_sort)
{
  ct_rng r;
  ct_rng_seed (&r, 5);
  static float v[600], sorted[600];
  for (int n = 1; n <= 600; n += (n < 40 ? 1 : 37)) {
    for (int levels = 3; levels <= 1000; levels *= 10) {
      for (int i = 0; i < n; i++)
        v[i] = sorted[i] = (float) (int) (ct_rng_uniform (&r) * levels) - 7.5f;
      qsort (sorted, (size_t) n, sizeof *sorted, ct_check_cmp_float);
      float want = n % 2 ? sorted[n / 2]
          : 0.5f * (sorted[n / 2 - 1] + sorted[n / 2]);
      ck_assert_float_eq (ct_median (v, n), want);
    }
  }
}
END_TEST

START_TEST (test_zones_too_few_points)
{
  ct_pt pts[3] = { { 10, 10 }, { 50, 10 }, { 90, 40 } };
  int idx[3], out_index[8];
  ct_pt out[8];
  ct_rng r;
  ct_rng_seed (&r, 2);
  ct_box box = { 0, 0, 100, 50 };
  ct_init_zones (pts, idx, 3, box, 8, &r, out, out_index);
  int chosen = 0;
  for (int i = 0; i < 8; i++) {
    if (out_index[i] >= 0) {
      chosen++;
      continue;
    }
    ck_assert (out[i].x > 0 && out[i].x < 100 && out[i].y > 0
        && out[i].y < 50);
  }
  ck_assert_int_eq (chosen, 3);
}
END_TEST

/* ---- weights, estimates, resampling: eq. 1-2, sec. 4.3 ---- */

START_TEST (test_normalise)
{
  double logw[2] = { 0.0, log (3.0) }, w[2];
  ck_assert (ct_normalise_weights (logw, w, 2));
  ck_assert_double_eq_tol (w[0], 0.25, 1e-12);
  ck_assert_double_eq_tol (w[1], 0.75, 1e-12);
  /* Huge log weights do not overflow. */
  double big[2] = { 1000.0, 1000.0 + log (3.0) };
  ck_assert (ct_normalise_weights (big, w, 2));
  ck_assert_double_eq_tol (w[1], 0.75, 1e-12);
  double none[2] = { -INFINITY, -INFINITY };
  ck_assert (!ct_normalise_weights (none, w, 2));
  ck_assert_double_eq_tol (w[0], 0.5, 1e-12);
}
END_TEST

START_TEST (test_estimates)
{
  ct_pt parts[2] = { { 0, 0 }, { 10, 0 } };
  double w[2] = { 0.25, 0.75 };
  ct_pt est;
  ct_estimate_state (parts, w, 2, 1, CT_ESTIMATE_MMSE, &est);
  ck_assert_float_eq_tol (est.x, 7.5f, 1e-6f);
  ck_assert_double_eq_tol (ct_estimate_spread (parts, w, 2, 1, &est),
      sqrt (0.25 * 56.25 + 0.75 * 6.25), 1e-6);
  ct_estimate_state (parts, w, 2, 1, CT_ESTIMATE_MAP, &est);
  ck_assert_float_eq (est.x, 10.0f);
}
END_TEST

START_TEST (test_systematic_resample)
{
  double w[4] = { 0.5, 0.25, 0.25, 0.0 };
  ct_rng r;
  ct_rng_seed (&r, 11);
  for (int trial = 0; trial < 50; trial++) {
    int idx[4], counts[4] = { 0 };
    ct_systematic_resample (w, 4, &r, idx);
    for (int m = 0; m < 4; m++)
      counts[idx[m]]++;
    /* Systematic resampling gives every particle floor or ceil of N w. */
    ck_assert_int_eq (counts[0], 2);
    ck_assert_int_eq (counts[1], 1);
    ck_assert_int_eq (counts[2], 1);
    ck_assert_int_eq (counts[3], 0);
  }
}
END_TEST

/* ---- proposal, eq. 5, and the prior window of eq. 1 ---- */

static void
proposal_moments (ct_corner_mode mode, float mx, float my, float var, ct_pt prev,
    float want_x, float want_y)
{
  ct_corner_proposal pr = { mode, mx, my, var };
  ct_rng r, r_plain;
  ct_rng_seed (&r, 21);
  ct_rng_seed (&r_plain, 21);
  enum { N = 40000 };
  double sx = 0, sy = 0, sxx = 0;
  for (int i = 0; i < N; i++) {
    ct_pt out, plain;
    double lq = 0.0;
    ct_proposal_draw (&pr, prev, &r, &out, &lq);
    /* Without log q, the same draw. */
    ct_proposal_draw (&pr, prev, &r_plain, &plain, NULL);
    ck_assert (out.x == plain.x && out.y == plain.y);
    double dx = out.x - want_x, dy = out.y - want_y;
    ck_assert_double_eq_tol (lq, ct_log_gauss2 (dx, dy, var), 1e-3);
    sx += out.x;
    sy += out.y;
    sxx += dx * dx;
  }
  ck_assert_double_eq_tol (sx / N, want_x, 0.03);
  ck_assert_double_eq_tol (sy / N, want_y, 0.03);
  ck_assert_double_eq_tol (sxx / N, var, 0.05 * var);
}

START_TEST (test_proposal_branches)
{
  ct_pt prev = { 100, 50 };
  proposal_moments (CT_MODE_KLT, 2.5f, -1.0f, 1.0f, prev, 102.5f, 49.0f);
  proposal_moments (CT_MODE_AR2, 1.0f, 1.0f, 2.0f, prev, 101.0f, 51.0f);
  /* Re-association is centred on the feature, not on the last state. */
  proposal_moments (CT_MODE_REASSOCIATED, 7.0f, 8.0f, 1.0f, prev, 7.0f, 8.0f);
  ck_assert_double_eq_tol (ct_log_gauss2 (0, 0, 1.0), -log (2 * M_PI), 1e-12);
  ck_assert_double_eq_tol (ct_log_gauss2 (1, 1, 2.0),
      -0.5 - log (4 * M_PI), 1e-12);
}
END_TEST

START_TEST (test_prior_window)
{
  ct_pt prev[2] = { { 0, 0 }, { 0, 0 } };
  ct_pt cur[2] = { { 3, 4 }, { 100, 100 } };
  ct_corner_proposal pr[2] = { { CT_MODE_KLT, 0, 0, 1 },
    { CT_MODE_REASSOCIATED, 100, 100, 1 } };
  /* Corner 0 moved 5 px; corner 1 jumped to a feature and is not bound. */
  ck_assert (ct_prior_inside (prev, cur, pr, 2, 5.0));
  ck_assert (!ct_prior_inside (prev, cur, pr, 2, 4.9));
  pr[1].mode = CT_MODE_AR2;
  ck_assert (!ct_prior_inside (prev, cur, pr, 2, 5.0));
}
END_TEST

/* ---- frames ---- */

START_TEST (test_yuv_and_luma)
{
  int rgb[3];
  ct_yuv_to_rgb (16, 128, 128, rgb);
  ck_assert (rgb[0] == 0 && rgb[1] == 0 && rgb[2] == 0);
  ct_yuv_to_rgb (235, 128, 128, rgb);
  ck_assert (rgb[0] == 255 && rgb[1] == 255 && rgb[2] == 255);
  /* BT.601 red: Y 82, U 90, V 240. */
  ct_yuv_to_rgb (82, 90, 240, rgb);
  ck_assert_int_ge (rgb[0], 253);
  ck_assert_int_le (rgb[1], 2);
  ck_assert_int_le (rgb[2], 2);

  uint8_t px[8 * 8 * 3], gray[8 * 8];
  for (int i = 0; i < 64; i++) {
    px[3 * i] = 255;
    px[3 * i + 1] = 0;
    px[3 * i + 2] = 0;
  }
  ct_frame f = { CT_FORMAT_RGB, 8, 8, { px, NULL, NULL }, { 24, 0, 0 } };
  ck_assert_int_eq (ct_frame_to_gray (&f, gray, 8, NULL), CT_OK);
  ck_assert_int_eq (gray[0], 82);
  f.format = CT_FORMAT_BGR;
  ck_assert_int_eq (ct_frame_to_gray (&f, gray, 8, NULL), CT_OK);
  ck_assert_int_eq (gray[0], 41); /* now pure blue */
}
END_TEST

/* ct_frame_to_gray takes each packed layout's own bytes (a loop per layout
 * in ct-frame.c, 16 pixels a step for the 4-byte ones where SSE2 is): every
 * format, bytes drawn at random, rows of 37 pixels (two steps and a tail)
 * padded, against BT.601's limited-range luma written out here. */
START_TEST (test_gray_every_packed_layout)
{
  const struct {
    ct_format format;
    int r, g, b, bpp;
  } layouts[] = {
    { CT_FORMAT_RGB, 0, 1, 2, 3 }, { CT_FORMAT_BGR, 2, 1, 0, 3 },
    { CT_FORMAT_RGBX, 0, 1, 2, 4 }, { CT_FORMAT_BGRX, 2, 1, 0, 4 },
    { CT_FORMAT_XRGB, 1, 2, 3, 4 }, { CT_FORMAT_XBGR, 3, 2, 1, 4 },
    { CT_FORMAT_RGBA, 0, 1, 2, 4 }, { CT_FORMAT_BGRA, 2, 1, 0, 4 },
    { CT_FORMAT_ARGB, 1, 2, 3, 4 }, { CT_FORMAT_ABGR, 3, 2, 1, 4 },
  };
  enum { W = 37, H = 9, STRIDE = 4 * W + 5 };
  uint8_t px[H * STRIDE], gray[H * W];
  unsigned state = 7;
  for (int i = 0; i < H * STRIDE; i++)
    px[i] = (uint8_t) (rand_r (&state) >> 5);
  for (size_t k = 0; k < sizeof layouts / sizeof layouts[0]; k++) {
    ct_frame f = { layouts[k].format, W, H, { px, NULL, NULL },
      { STRIDE, 0, 0 } };
    ck_assert_int_eq (ct_frame_to_gray (&f, gray, W, NULL), CT_OK);
    for (int y = 0; y < H; y++)
      for (int x = 0; x < W; x++) {
        const uint8_t *p = px + y * STRIDE + x * layouts[k].bpp;
        int want = (66 * p[layouts[k].r] + 129 * p[layouts[k].g]
            + 25 * p[layouts[k].b] + 128) / 256 + 16;
        ck_assert_int_eq (gray[y * W + x], want);
      }
  }
}
END_TEST

/* The bin map's YUV rows skip the RGB row, and the RGB rows share each
 * chroma sample's terms between two pixels; both must give exactly what
 * ct_yuv_to_rgb gives, over the whole range of Y, U and V, and for an odd
 * width, whose last pixel has a chroma sample of its own. YUY2 carries the
 * same samples, each chroma pair repeated on both rows it covers in I420,
 * and its luma is the Y plane. */
START_TEST (test_yuv_rows_match_conversion)
{
  enum { W = 67, H = 64, CW = (W + 1) / 2, CH = H / 2 };
  static uint8_t y[W * H], u[CW * CH], v[CW * CH], uv[2 * CW * CH];
  uint32_t s = 12345;
  for (int i = 0; i < W * H; i++)
    y[i] = (uint8_t) ((s = s * 1664525u + 1013904223u) >> 24);
  for (int i = 0; i < CW * CH; i++) {
    u[i] = uv[2 * i] = (uint8_t) ((s = s * 1664525u + 1013904223u) >> 24);
    v[i] = uv[2 * i + 1] = (uint8_t) ((s = s * 1664525u + 1013904223u) >> 24);
  }
  ct_frame i420 = { CT_FORMAT_I420, W, H, { y, u, v }, { W, CW, CW } };
  ct_frame nv12 = { CT_FORMAT_NV12, W, H, { y, uv, NULL }, { W, 2 * CW, 0 } };
  static uint8_t yuy2[4 * CW * H], gray[W * H];
  for (int r = 0; r < H; r++)
    for (int j = 0; j < CW; j++) {
      uint8_t *q = yuy2 + r * 4 * CW + 4 * j;
      q[0] = y[r * W + 2 * j];
      q[1] = u[(r / 2) * CW + j];
      q[2] = 2 * j + 1 < W ? y[r * W + 2 * j + 1] : 0;
      q[3] = v[(r / 2) * CW + j];
    }
  ct_frame yuyv = { CT_FORMAT_YUY2, W, H, { yuy2, NULL, NULL },
    { 4 * CW, 0, 0 } };
  ck_assert_int_eq (ct_frame_to_gray (&yuyv, gray, W, NULL), CT_OK);
  ck_assert (memcmp (gray, y, sizeof gray) == 0);
  const ct_frame *frames[] = { &i420, &nv12, &yuyv };
  static uint8_t packed[3 * W * H];
  for (int k = 0; k < 3; k++) {
    ct_binmap map = { 0 };
    ck_assert (ct_binmap_resize (&map, W, H));
    ct_binmap_fill (&map, frames[k], 0, 0, W, H);
    ck_assert_int_eq (ct_frame_to_rgb (frames[k], packed, 3 * W, NULL),
        CT_OK);
    for (int r = 0; r < H; r++)
      for (int c = 0; c < W; c++) {
        int rgb[3], ci = (r / 2) * CW + c / 2;
        const uint8_t *p = packed + 3 * (r * W + c);
        ct_yuv_to_rgb (y[r * W + c], u[ci], v[ci], rgb);
        ck_assert_uint_eq (map.bins[r * W + c],
            ct_rgb_bin (rgb[0], rgb[1], rgb[2]));
        ck_assert (p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2]);
      }
    ct_binmap_release (&map);
  }
}
END_TEST

START_TEST (test_frame_validate)
{
  static uint8_t buf[64 * 64 * 4];
  ct_error err;
  ct_frame f = { CT_FORMAT_BGRX, 64, 64, { buf, NULL, NULL }, { 256, 0, 0 } };
  ck_assert_int_eq (ct_frame_validate (&f, &err), CT_OK);
  f.strides[0] = 200;
  ck_assert_int_eq (ct_frame_validate (&f, &err), CT_ERR_INVALID);
  f.strides[0] = 256;
  f.width = 4;
  ck_assert_int_eq (ct_frame_validate (&f, &err), CT_ERR_INVALID);
  ct_frame i420 = { CT_FORMAT_I420, 64, 64, { buf, buf, NULL },
    { 64, 32, 32 } };
  ck_assert_int_eq (ct_frame_validate (&i420, &err), CT_ERR_INVALID);
  i420.planes[2] = buf;
  ck_assert_int_eq (ct_frame_validate (&i420, &err), CT_OK);
  ct_frame nv12 = { CT_FORMAT_NV12, 64, 64, { buf, buf, NULL },
    { 64, 32, 0 } };
  ck_assert_int_eq (ct_frame_validate (&nv12, &err), CT_ERR_INVALID);
  nv12.strides[1] = 64;
  ck_assert_int_eq (ct_frame_validate (&nv12, &err), CT_OK);
  /* An odd width's last pixel takes a whole pair's four bytes. */
  ct_frame yuy2 = { CT_FORMAT_YUY2, 63, 64, { buf, NULL, NULL },
    { 126, 0, 0 } };
  ck_assert_int_eq (ct_frame_validate (&yuy2, &err), CT_ERR_INVALID);
  yuy2.strides[0] = 128;
  ck_assert_int_eq (ct_frame_validate (&yuy2, &err), CT_OK);
  ct_frame bad = f;
  bad.format = (ct_format) 99;
  ck_assert_int_eq (ct_frame_validate (&bad, &err), CT_ERR_INVALID);
  ck_assert_int_eq (ct_frame_validate (NULL, &err), CT_ERR_INVALID);
}
END_TEST

START_TEST (test_ground_plane)
{
  /* Three first boxes on the line h = y / 3 give it; a box that meets the
   * frame's edge is left out; heights that do not grow downwards beyond
   * chance give no line. The three aspects, 0.8, 1.25 and 1, have the
   * geometric mean 1. */
  ct_ground g;
  ct_ground_reset (&g);
  double a, b;
  ct_box first[3] = { { 52, 50, 16, 20 }, { 135, 100, 50, 40 },
    { 230, 150, 60, 60 } };
  ct_ground_add (&g, first[0], 320, 240);
  ct_ground_add (&g, first[1], 320, 240);
  ct_ground_add (&g, (ct_box) { 0, 150, 48, 60 }, 320, 240);
  ck_assert (!ct_ground_fit (&g, &a, &b));
  ct_ground_add (&g, first[2], 320, 240);
  ck_assert (ct_ground_fit (&g, &a, &b));
  ck_assert_double_eq_tol (a, 1.0 / 3.0, 1e-9);
  ck_assert_double_eq_tol (b, 0.0, 1e-6);
  /* The first object, now centred on row 90, is half as tall again as at
   * row 60, about its centre, and in the first boxes' aspect rather than
   * in its own (24 px wide) or in one that counts the box at the edge
   * (28.4 px). */
  ct_box moved = { 52, 80, 16, 20 };
  ct_box sized = ct_ground_box (&g, moved, first[0]);
  ck_assert_float_eq_tol (sized.h, 30.0f, 1e-3f);
  ck_assert_float_eq_tol (sized.w, 30.0f, 1e-3f);
  ck_assert_float_eq_tol (sized.x + sized.w / 2, 60.0f, 1e-3f);
  ck_assert_float_eq_tol (sized.y + sized.h / 2, 90.0f, 1e-3f);
  /* Above the horizon the box stays as it is. */
  ct_box above = { 50, -40, 20, 20 };
  ct_box kept = ct_ground_box (&g, above, first[0]);
  ck_assert_float_eq (kept.h, above.h);
  /* Eye level: heights 60, 20 and 50 at rows 110, 120 and 130. */
  ct_ground_reset (&g);
  ct_ground_add (&g, (ct_box) { 10, 80, 20, 60 }, 320, 240);
  ct_ground_add (&g, (ct_box) { 50, 110, 10, 20 }, 320, 240);
  ct_ground_add (&g, (ct_box) { 90, 105, 20, 50 }, 320, 240);
  ck_assert (!ct_ground_fit (&g, &a, &b));
  kept = ct_ground_box (&g, moved, first[0]);
  ck_assert_float_eq (kept.h, moved.h);
  /* A slope that the t test takes at 5% with 5 boxes (t = 3.96 against
   * 2.353) and refuses with the first 3 (t = 0.58 against 6.314). */
  ct_ground_reset (&g);
  static const float rows[5] = { 100, 110, 120, 130, 140 };
  static const float heights[5] = { 40, 44, 42, 50, 52 };
  for (int i = 0; i < 5; i++) {
    ct_ground_add (&g, (ct_box) { 100, rows[i] - heights[i] / 2, 20,
            heights[i] }, 320, 240);
    if (i == 2)
      ck_assert (!ct_ground_fit (&g, &a, &b));
  }
  ck_assert (ct_ground_fit (&g, &a, &b));
}
END_TEST

static Suite *
math_suite (void)
{
  Suite *s = suite_create ("math");
  TCase *rng = tcase_create ("rng");
  tcase_add_test (rng, test_rng_reproducible);
  tcase_add_test (rng, test_rng_moments);
  suite_add_tcase (s, rng);
  TCase *lik = tcase_create ("likelihood");
  tcase_add_test (lik, test_epanechnikov_profile);
  tcase_add_test (lik, test_patch_histogram_by_hand);
  tcase_add_test (lik, test_patch_at_frame_edge);
  tcase_add_test (lik, test_sparse_bhattacharyya_matches_dense);
  tcase_add_test (lik, test_colour_likelihood_visible_only);
  tcase_add_test (lik, test_colour_groups_match_single_patches);
  tcase_add_test (lik, test_particles_colour_by_cell);
  tcase_add_test (lik, test_shape_by_hand);
  tcase_add_test (lik, test_shape_sums_match_every_observation);
  tcase_add_test (lik, test_mixed_likelihood);
  suite_add_tcase (s, lik);
  TCase *ms = tcase_create ("meanshift");
  tcase_add_test (ms, test_box_model_background_weighted);
  tcase_add_test (ms, test_box_model_surround);
  tcase_add_test (ms, test_box_histogram_as_scanned);
  tcase_add_test (ms, test_box_histogram_grid);
  tcase_add_test (ms, test_mean_shift_converges);
  tcase_add_test (ms, test_search_from_last_box);
  tcase_add_test (ms, test_held_box_shifts_on_a_second_pull);
  tcase_add_test (ms, test_held_shift_keeps_its_corners);
  tcase_add_test (ms, test_both_models_gate_a_shift);
  tcase_add_test (ms, test_model_update);
  suite_add_tcase (s, ms);
  TCase *init = tcase_create ("init");
  tcase_add_test (init, test_zones_quadrants);
  tcase_add_test (init, test_zones_equal_counts);
  tcase_add_test (init, test_zones_too_few_points);
  tcase_add_test (init, test_median_matches_sort);
  suite_add_tcase (s, init);
  TCase *est = tcase_create ("estimate");
  tcase_add_test (est, test_normalise);
  tcase_add_test (est, test_estimates);
  tcase_add_test (est, test_systematic_resample);
  tcase_add_test (est, test_ground_plane);
  suite_add_tcase (s, est);
  TCase *prop = tcase_create ("proposal");
  tcase_add_test (prop, test_proposal_branches);
  tcase_add_test (prop, test_prior_window);
  suite_add_tcase (s, prop);
  TCase *frame = tcase_create ("frame");
  tcase_add_test (frame, test_yuv_and_luma);
  tcase_add_test (frame, test_gray_every_packed_layout);
  tcase_add_test (frame, test_yuv_rows_match_conversion);
  tcase_add_test (frame, test_frame_validate);
  suite_add_tcase (s, frame);
  return s;
}

CT_CHECK_MAIN (math_suite)
