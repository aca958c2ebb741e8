/* Soak: the tracker over many frames with targets added and removed all the
 * time, its resident memory sampled; a leak or a growing buffer shows as
 * growth per 10,000 frames. A benchmark, not a test: it takes minutes.
 * Usage: bench-soak [frames]   (default 100000) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scene.h"

#define LOOP 100  /* frames rendered once and played in a loop */
#define W 320
#define H 240

static double
rss_mib (void)
{
  long pages = 0, resident = 0;
  FILE *f = fopen ("/proc/self/statm", "r");
  if (f == NULL || fscanf (f, "%ld %ld", &pages, &resident) != 2)
    resident = 0;
  if (f != NULL)
    fclose (f);
  return resident * (double) sysconf (_SC_PAGESIZE) / (1024.0 * 1024.0);
}

int
main (int argc, char **argv)
{
  long frames = argc > 1 ? strtol (argv[1], NULL, 10) : 100000;
  /* Ten samples, 10,000 frames apart for the default run. */
  long every = frames >= 10 ? frames / 10 : 1;
  scene *s = scene_new (W, H, 23);
  for (int i = 0; i < 4; i++) {
    scene_object o = { 60.0f + 70 * i, 80.0f + 25 * (i % 2), 0.4f, 0.2f,
      44, 56, 1.0f, 0.0f, 200u + (uint32_t) i };
    scene_add_object (s, &o);
  }
  uint8_t *rgb = malloc ((size_t) LOOP * W * H * 3);
  uint8_t *gray = malloc ((size_t) LOOP * W * H);
  for (int f = 0; f < LOOP; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    for (int y = 0; y < H; y++) {
      memcpy (rgb + ((size_t) f * H + y) * W * 3,
          fr.planes[0] + (size_t) y * fr.strides[0], W * 3);
      memcpy (gray + ((size_t) f * H + y) * W,
          g.data + (size_t) y * g.stride, W);
    }
  }
  ct_params p;
  ct_params_init (&p);
  ct_rng rng;
  ct_rng_seed (&rng, 1);
  ct_tracker *t;
  if (ct_tracker_new (&p, &rng, &t, NULL) != CT_OK)
    return 1;
  uint32_t live[64];
  int n_live = 0;
  double first = 0, last = 0;
  printf ("| frames | RSS MiB | growth since the first sample, MiB per 10k "
      "frames |\n"
      "|---|---|---|\n");
  for (long k = 0; k < frames; k++) {
    int f = (int) (k % LOOP);
    /* Churn: every 10 frames a target starts on an object, and the oldest
     * goes once five are live. */
    if (k % 10 == 0) {
      ct_box b = scene_truth (s, (int) (k / 10 % 4), f);
      uint32_t id;
      if (ct_tracker_add_target (t, &b, 0, &id, NULL) == CT_OK)
        live[n_live++] = id;
      if (n_live > 4) {
        ct_tracker_remove_target (t, live[0], NULL);
        memmove (live, live + 1, (size_t) --n_live * sizeof *live);
      }
    }
    ct_frame fr = { CT_FORMAT_RGB, W, H,
      { rgb + (size_t) f * W * H * 3, NULL, NULL }, { W * 3, 0, 0 } };
    ct_gray_view g = { gray + (size_t) f * W * H, W, H, W };
    if (ct_tracker_process (t, &fr, &g, NULL) != CT_OK)
      return 1;
    /* Tracks the tracker dropped leave the churn list. */
    int n_dropped;
    const uint32_t *dropped = ct_tracker_get_dropped (t, &n_dropped);
    for (int d = 0; d < n_dropped; d++)
      for (int i = 0; i < n_live; i++)
        if (live[i] == dropped[d]) {
          memmove (live + i, live + i + 1, (size_t) (--n_live - i)
              * sizeof *live);
          break;
        }
    if ((k + 1) % every == 0) {
      last = rss_mib ();
      if (k + 1 == every)
        first = last;
      double growth = k + 1 > every
          ? (last - first) / ((k + 1 - every) / 10000.0) : 0.0;
      printf ("| %ld | %.1f | %.3f |\n", k + 1, last, growth);
      fflush (stdout);
    }
  }
  ct_tracker_free (t);
  free (rgb);
  free (gray);
  scene_free (s);
  return 0;
}
