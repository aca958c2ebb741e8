/* The effect of alpha (eq. 10) and of the motion tolerance on the synthetic
 * scenes, over three seeds of the crossing: the figures behind the defaults
 * in docs/parameters.md.  Usage: bench-params */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scene.h"

static scene *
single (float vx, float vy, float scale_rate, float rot_rate, float shake)
{
  scene *s = scene_new (352, 288, 7);
  scene_object o = { 90, 140, vx, vy, 60, 50, scale_rate, rot_rate, 11 };
  if (scale_rate != 1.0f || rot_rate != 0.0f) {
    o.x0 = 176;
    o.y0 = 144;
  }
  scene_add_object (s, &o);
  scene_set_shake (s, shake);
  return s;
}

int
main (void)
{
  printf ("| alpha | motion tol px | translation err | scale 2x IoU | "
      "rotation IoU | shake err | crossing A err (seeds 1-3) | "
      "crossing B err |\n|---|---|---|---|---|---|---|---|\n");
  double alphas[] = { 0.1, 0.2, 0.3, 0.5 }, tols[] = { 0.75, 1.5 };
  for (int t = 0; t < 2; t++)
    for (int a = 0; a < 4; a++) {
      ct_params p;
      ct_params_init (&p);
      p.alpha = alphas[a];
      p.reassoc_motion = tols[t];
      scene *sc[4] = { single (1.5f, 0.3f, 1, 0, 0),
        single (0, 0, powf (2, 1 / 99.f), 0, 0),
        single (0.3f, 0, 1, (float) M_PI / 2 / 99, 0),
        single (1.5f, 0.3f, 1, 0, 5)
      };
      scene_result r[4];
      for (int k = 0; k < 4; k++) {
        if (scene_run (sc[k], &p, 1, 100, &r[k], NULL, NULL) != 0)
          return 1;
        scene_free (sc[k]);
      }
      scene *s = scene_new (352, 288, 9);
      scene_object oa = { 76, 130, 1.5f, 0.0f, 60, 50, 1.0f, 0.0f, 21 };
      scene_object ob = { 276, 155, -1.5f, 0.0f, 60, 50, 1.0f, 0.0f, 22 };
      scene_add_object (s, &oa);
      scene_add_object (s, &ob);
      char ca[64] = "", cb[64] = "";
      for (int seed = 1; seed <= 3; seed++) {
        scene_result c[2];
        if (scene_run (s, &p, (uint64_t) seed, 120, c, NULL, NULL) != 0)
          return 1;
        char buf[16];
        snprintf (buf, sizeof buf, "%s%.2f", seed > 1 ? " / " : "",
            c[0].mean_error);
        strcat (ca, buf);
        snprintf (buf, sizeof buf, "%s%.2f", seed > 1 ? " / " : "",
            c[1].mean_error);
        strcat (cb, buf);
      }
      scene_free (s);
      printf ("| %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %s |\n",
          alphas[a], tols[t], r[0].mean_error, r[1].final_iou,
          r[2].final_iou, r[3].mean_error, ca, cb);
    }
  return 0;
}
