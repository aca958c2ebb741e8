/* The effect of alpha (eq. 10) and of the motion tolerance on the synthetic
 * scenes, over three seeds of the crossing: the figures behind the defaults
 * in docs/parameters.md.  Usage: bench-params */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scene.h"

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
      scene *sc[4] = { scene_single (1.5f, 0.3f, 1, 0, 0),
        scene_single (0, 0, powf (2, 1 / 99.f), 0, 0),
        scene_single (0.3f, 0, 1, (float) M_PI / 2 / 99, 0),
        scene_single (1.5f, 0.3f, 1, 0, 5)
      };
      scene_result r[4];
      for (int k = 0; k < 4; k++) {
        if (scene_run (sc[k], &p, 1, 100, &r[k], NULL, NULL) != 0)
          return 1;
        scene_free (sc[k]);
      }
      scene *s = scene_crossing ();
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
