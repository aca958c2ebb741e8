/* Milliseconds per frame of the tracker, split into the shared KLT pass and
 * the particle filters, on synthetic scenes with 1 to 32 targets, with the
 * filters on 1 and on 2 threads in the same run: the cost of a target beyond
 * the first is what the shared KLT pass saves, and the second thread's gain
 * is the rest. The tracks are the same on both (test-threads). Each row
 * is the fastest of three runs.
 * Usage: bench-tracker [frames]   (default 60; the first 10 are warm-up) */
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

/* The fastest of ROUNDS runs: the machine's other load only adds, and one
 * slow run of the one target's row moved every ratio by a third. The
 * tracks, and so the error, are the same in every run. */
enum { ROUNDS = 3 };

static timing
measure (scene *s, int n_targets, int n_threads, int frames)
{
  timing best = measure_once (s, n_targets, n_threads, frames);
  for (int k = 1; k < ROUNDS; k++) {
    timing t = measure_once (s, n_targets, n_threads, frames);
    if (t.klt + t.filter < best.klt + best.filter)
      best = t;
  }
  return best;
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

int
main (int argc, char **argv)
{
  int frames = argc > 1 ? atoi (argv[1]) : 60;
  if (frames < 20) {
    fprintf (stderr, "bench-tracker: at least 20 frames\n");
    return 2;
  }
  printf ("cornertrack tracker, %d frames per row (10 warm-up), 8 corners, "
      "160 particles; the filters on 1 and on 2 threads\n\n", frames);
  printf ("| size | targets | KLT ms | filter ms, 1 thread | filter ms, 2 "
      "threads | total ms, 1 thread | total ms, 2 threads | total / 1 "
      "target's, 2 threads | mean centre error px |\n");
  printf ("|---|---|---|---|---|---|---|---|---|\n");
  int sizes[2][2] = { { 352, 288 }, { 768, 576 } };
  int counts[] = { 1, 2, 4, 8, 16, 32 };
  for (int z = 0; z < 2; z++) {
    double one = 0.0;
    for (int c = 0; c < 6; c++) {
      int n = counts[c];
      if (z == 0 && n != 1 && n != 4 && n != 16)
        continue;
      scene *s = grid (sizes[z][0], sizes[z][1], n);
      timing a = measure (s, n, 1, frames), b = measure (s, n, 2, frames);
      scene_free (s);
      double klt = (a.klt + b.klt) / 2, total2 = b.klt + b.filter;
      if (n == 1)
        one = total2;
      printf ("| %dx%d | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | "
          "%.2f |\n", sizes[z][0], sizes[z][1], n, klt, a.filter, b.filter,
          a.klt + a.filter, total2, total2 / one, b.error);
    }
  }
  return 0;
}
