/* Milliseconds per frame of the tracker, split into the shared KLT pass and
 * the particle filters, on synthetic scenes with 1 to 32 targets: the cost
 * of a target beyond the first is what the shared KLT pass saves.
 * Usage: bench-tracker [frames]   (default 60; the first 10 are warm-up) */
#include <stdio.h>
#include <stdlib.h>

#include "scene.h"

static void
run (int width, int height, int n_targets, int frames)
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
  ct_params p;
  ct_params_init (&p);
  p.max_targets = n_targets;
  scene_result *r = calloc ((size_t) n_targets, sizeof *r);
  double klt_warm, filter_warm, klt_all, filter_all;
  /* Timed: all frames minus the warm-up's share, from two runs. */
  if (scene_run (s, &p, 1, 10, r, &klt_warm, &filter_warm) != 0
      || scene_run (s, &p, 1, frames, r, &klt_all, &filter_all) != 0) {
    fprintf (stderr, "bench-tracker: run failed\n");
    exit (1);
  }
  int timed = frames - 10;
  double klt = (klt_all - klt_warm) / timed;
  double filter = (filter_all - filter_warm) / timed;
  double err = 0;
  for (int i = 0; i < n_targets; i++)
    err += r[i].mean_error;
  printf ("| %dx%d | %d | %.2f | %.2f | %.2f | %.3f | %.2f |\n",
      width, height, n_targets, klt, filter, klt + filter,
      filter / n_targets, err / n_targets);
  free (r);
  scene_free (s);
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
      "160 particles\n\n", frames);
  printf ("| size      | targets | KLT ms | filter ms | total ms | filter ms "
      "per target | mean centre error px |\n");
  printf ("|---|---|---|---|---|---|---|\n");
  int sizes[2][2] = { { 352, 288 }, { 768, 576 } };
  int counts[] = { 1, 2, 4, 8, 16, 32 };
  for (int z = 0; z < 2; z++)
    for (int c = 0; c < 6; c++) {
      if (z == 0 && counts[c] != 1 && counts[c] != 4 && counts[c] != 16)
        continue;
      run (sizes[z][0], sizes[z][1], counts[c], frames);
    }
  return 0;
}
