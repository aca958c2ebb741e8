/* Milliseconds per frame of the tracker, split into the shared KLT pass and
 * the particle filters, on synthetic scenes with 1 to 32 targets, with the
 * filters on 1 and on 2 threads in the same run: the cost of a target beyond
 * the first is what the shared KLT pass saves, and the second thread's gain
 * is the rest. The tracks are the same on both (test-threads). Each row
 * is the fastest of its runs in several rounds, every row run once a round.
 * Usage: bench-tracker [frames [rounds]]   (default 60 frames, the first 10
 * warm-up, and 3 rounds) */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene.h"

typedef struct {
  double klt, filter, error;
} timing;

/* One scene with n_targets objects, all frames minus the warm-up's share. */
static timing
measure_once (scene *s, int n_targets, int n_threads, int frames)
{
  ct_params p;
  ct_params_init (&p);
  p.max_targets = n_targets;
  p.n_threads = n_threads;
  scene_result *r = calloc ((size_t) n_targets, sizeof *r);
  double klt_warm, filter_warm, klt_all, filter_all;
  if (r == NULL || scene_run (s, &p, 1, 10, r, &klt_warm, &filter_warm) != 0
      || scene_run (s, &p, 1, frames, r, &klt_all, &filter_all) != 0) {
    fprintf (stderr, "bench-tracker: run failed\n");
    exit (1);
  }
  int timed = frames - 10;
  timing t = { (klt_all - klt_warm) / timed,
    (filter_all - filter_warm) / timed, 0.0 };
  for (int i = 0; i < n_targets; i++)
    t.error += r[i].mean_error / n_targets;
  free (r);
  return t;
}

/* The faster of two runs of one configuration: the machine's other load
 * only adds. The tracks, and so the error, are the same in every run. */
static timing
faster (timing a, timing b)
{
  return b.klt + b.filter < a.klt + a.filter ? b : a;
}

static scene *
grid (int width, int height, int n_targets)
{
  scene *s = scene_new (width, height, 17);
  /* A grid of objects, each drifting a little, so that all stay in view. */
  int cols = 1;
  while (cols * cols < n_targets)
    cols++;
  int rows = (n_targets + cols - 1) / cols;
  float cw = (float) width / cols, ch = (float) height / rows;
  float ow = cw * 0.55f > 80 ? 80 : cw * 0.55f;
  float oh = ch * 0.55f > 64 ? 64 : ch * 0.55f;
  for (int i = 0; i < n_targets; i++) {
    scene_object o = { cw * (i % cols + 0.5f) - 10, ch * (i / cols + 0.5f),
      0.3f, 0.1f * (i % 3 - 1), ow, oh, 1.0f, 0.0f, 100u + (uint32_t) i };
    scene_add_object (s, &o);
  }
  return s;
}

enum { N_SIZES = 2, N_COUNTS = 6 };

static const int sizes[N_SIZES][2] = { { 352, 288 }, { 768, 576 } };
static const int counts[N_COUNTS] = { 1, 2, 4, 8, 16, 32 };

/* The smaller size's rows: enough to see that the ratios hold there. */
static bool
measured (int z, int c)
{
  return z == 1 || counts[c] == 1 || counts[c] == 4 || counts[c] == 16;
}

int
main (int argc, char **argv)
{
  int frames = argc > 1 ? atoi (argv[1]) : 60;
  int rounds = argc > 2 ? atoi (argv[2]) : 3;
  if (frames < 20 || rounds < 1) {
    fprintf (stderr, "bench-tracker: at least 20 frames and 1 round\n");
    return 2;
  }
  printf ("cornertrack tracker, %d frames per row (10 warm-up), 8 corners, "
      "160 particles; the filters on 1 and on 2 threads; each row the "
      "fastest of %d rounds\n\n", frames, rounds);
  /* Every row once a round, in turn, rather than each row's runs one after
   * another: a slow minute of the shared machine then costs one run of
   * every row, where it took all the runs of one, and the ratios to the
   * one target's row moved with it (docs/evaluation.md, "Eq. 3 by the
   * reference's support"). */
  static timing best[N_SIZES][N_COUNTS][2];
  for (int k = 0; k < rounds; k++)
    for (int z = 0; z < N_SIZES; z++)
      for (int c = 0; c < N_COUNTS; c++) {
        if (!measured (z, c))
          continue;
        int n = counts[c];
        scene *s = grid (sizes[z][0], sizes[z][1], n);
        for (int th = 0; th < 2; th++) {
          timing t = measure_once (s, n, th + 1, frames);
          best[z][c][th] = k == 0 ? t : faster (best[z][c][th], t);
        }
        scene_free (s);
      }
  printf ("| size | targets | KLT ms | filter ms, 1 thread | filter ms, 2 "
      "threads | total ms, 1 thread | total ms, 2 threads | total / 1 "
      "target's, 2 threads | mean centre error px |\n");
  printf ("|---|---|---|---|---|---|---|---|---|\n");
  for (int z = 0; z < N_SIZES; z++) {
    const timing *one = &best[z][0][1];
    for (int c = 0; c < N_COUNTS; c++) {
      if (!measured (z, c))
        continue;
      const timing *a = &best[z][c][0], *b = &best[z][c][1];
      double total2 = b->klt + b->filter;
      printf ("| %dx%d | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | "
          "%.2f |\n", sizes[z][0], sizes[z][1], counts[c],
          (a->klt + b->klt) / 2, a->filter, b->filter, a->klt + a->filter,
          total2, total2 / (one->klt + one->filter), b->error);
    }
  }
  return 0;
}
