/* The colour cue's cost on a map of 10x10 patches of colour. The box
 * search's per box size, from a Crossing pedestrian to a walker near
 * ADL-Rundle-6's camera: one mean-shift step (the box's histogram, the
 * shift, the histogram where it ends) and one model update (the box and its
 * ring). And eq. 3's patch coefficient per patch radius (6 is the default),
 * which every particle's corner pays, timed as the filter calls it: a
 * corner's 144 cells in one call. The figures behind
 * docs/evaluation.md's "box search" and "eq. 3" sections.
 * Usage: bench-search [calls]   (default 4000 per size and round) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ct-private.h"

enum { W = 1920, H = 1080 };

static double
now_us (void)
{
  struct timespec t;
  clock_gettime (CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e6 + t.tv_nsec / 1e3;
}

int
main (int argc, char **argv)
{
  int calls = argc > 1 ? atoi (argv[1]) : 4000;
  if (calls < 1) {
    fprintf (stderr, "bench-search: at least one call\n");
    return 1;
  }
  static uint16_t bins[W * H], patch[256];
  uint32_t s = 2026;
  for (int i = 0; i < 256; i++) {
    s = s * 1664525u + 1013904223u;
    patch[i] = (uint16_t) (s >> 23);
  }
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++)
      bins[y * W + x] = patch[((y / 10) * 7 + x / 10 * 3) % 256];
  ct_binmap m = { W, H, bins, NULL, 0 };
  static float model[CT_HIST_BINS], scratch[CT_HIST_BINS];
  const float sizes[][2] = { { 17, 50 }, { 30, 80 }, { 60, 60 },
    { 100, 360 }, { 200, 600 } };
  printf ("| box | mean-shift step, us | model update, us |\n|---|---|---|\n");
  for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
    ct_box b = { 600.3f, 200.7f, sizes[k][0], sizes[k][1] };
    ct_box_model (&m, b, 16.0f, CT_COLOUR_MODEL_BACKGROUND,
        model, scratch);
    double step = 1e30, update = 1e30;
    /* The best of three rounds: the machine's other load only adds. */
    for (int r = 0; r < 3; r++) {
      double t0 = now_us ();
      for (int i = 0; i < calls; i++) {
        ct_box c = b;
        c.x += (float) (i % 7) * 0.3f;
        c.y += (float) (i % 5) * 0.2f;
        double rho0, rho;
        ct_mean_shift (&m, NULL, c, model, 1, 10.0f, scratch, &rho0, &rho,
            NULL);
      }
      double t1 = now_us ();
      for (int i = 0; i < calls; i++) {
        ct_box c = b;
        c.x += (float) (i % 7) * 0.3f;
        ct_box_model (&m, c, 16.0f, CT_COLOUR_MODEL_BACKGROUND,
            model, scratch);
      }
      double t2 = now_us ();
      if ((t1 - t0) / calls < step)
        step = (t1 - t0) / calls;
      if ((t2 - t1) / calls < update)
        update = (t2 - t1) / calls;
    }
    printf ("| %gx%g | %.2f | %.2f |\n", sizes[k][0], sizes[k][1], step,
        update);
  }

  /* As the filter pays it: a corner's cells against one reference in one
   * call (ct_particles_colour's), its support taken once, its patches read
   * in threes. */
  enum { CELLS = 144 };
  static ct_hist_scratch hs[3];
  static ct_pt centres[CELLS];
  static double coef[CELLS];
  for (int i = 0; i < CELLS; i++) {
    centres[i].x = 600.0f + (float) (i % 12) / CT_CELLS_PER_PX;
    centres[i].y = 200.0f + (float) (i / 12) / CT_CELLS_PER_PX;
  }
  printf ("\n| patch radius | eq. 3 coefficient, us |\n|---|---|\n");
  const float radii[] = { 3, 6, 12, 24 };
  for (size_t k = 0; k < sizeof radii / sizeof radii[0]; k++) {
    ct_patch_histogram (&m, 600.3f, 200.7f, radii[k], model);
    ct_hist_sqrt (model);
    double best = 1e30;
    int batches = 50 * calls / CELLS + 1;
    for (int r = 0; r < 3; r++) {
      double t0 = now_us ();
      /* 50 patches a call of the box's: a patch is far smaller. */
      for (int i = 0; i < batches; i++)
        ct_patch_coefficients (&m, centres, CELLS, radii[k], model, hs,
            coef);
      double t1 = now_us ();
      if ((t1 - t0) / ((double) batches * CELLS) < best)
        best = (t1 - t0) / ((double) batches * CELLS);
    }
    printf ("| %g | %.3f |\n", radii[k], best);
  }
  return 0;
}
