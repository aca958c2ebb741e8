/* A seeded synthetic scene with known truth, shared by tests and benchmarks:
 * textured objects on a textured background, moving, scaling, rotating,
 * crossing, under camera shake. The texture is smooth value noise evaluated
 * at real coordinates, so a sub-pixel motion is rendered exactly. */
#ifndef CT_TEST_SCENE_H
#define CT_TEST_SCENE_H

#include <stdint.h>

#include "cornertrack.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  float x0, y0;        /* centre at frame 0 */
  float vx, vy;        /* px per frame */
  float w, h;          /* size at scale 1 */
  float scale_rate;    /* scale multiplies by this every frame (1: none) */
  float rot_rate;      /* radians per frame */
  uint32_t texture;    /* seed of the object's own texture */
} scene_object;

typedef struct scene scene;

scene *scene_new (int width, int height, uint64_t seed);
/* scene_new with the n objects added in order. */
scene *scene_of (int width, int height, uint64_t seed,
    const scene_object *objects, int n);
void scene_free (scene *s);
/* Objects are drawn in the order added, later ones in front; returns index. */
int scene_add_object (scene *s, const scene_object *o);
/* Global jitter of the whole image, uniform in [-amplitude, amplitude] px a
 * frame and axis, drawn from the scene's seed. */
void scene_set_shake (scene *s, float amplitude);
/* Renders frame f into the scene's RGB and gray buffers. */
void scene_render (scene *s, int f);
/* The axis-aligned truth box of object i at frame f (shake included). */
ct_box scene_truth (const scene *s, int i, int f);
ct_frame scene_frame (const scene *s);
ct_gray_view scene_gray (const scene *s);

/* The scenes the tests and benchmarks share, at 352x288. One 60x50 textured
 * object moving by (vx, vy) a frame, scaling and turning by the given rates
 * (then starting at the centre), under camera shake; and the crossing: B
 * passes in front of A, offset by half A's height, covering a quarter to a
 * half of A from frame 57 to 77. */
scene *scene_single (float vx, float vy, float scale_rate, float rot_rate,
    float shake);
scene *scene_crossing (void);

/* Smooth noise in [0, 1) at real coordinates (u, v), for the KLT tests. */
float scene_noise (uint32_t seed, float u, float v, float cell);

/* What scene_run measured for one object. */
typedef struct {
  uint32_t id;          /* the id the tracker gave it */
  double mean_error;    /* centre error, px, over the frames it was listed */
  float final_iou;      /* at the last frame it was listed */
  float final_error;
  int frames_listed;    /* frames with a track of this id */
  int id_switches;      /* frames where the nearest track was another id */
  ct_track_state final_state;
  int dropped_at;       /* frame the tracker dropped it, or -1 */
  int first_lost;       /* first frame reported lost, or -1 */
} scene_result;

/* Runs the tracker over frames [0, n_frames) of the scene, every object
 * added with its truth box at frame 0, and measures each object. Returns the
 * tracker's per-frame timings summed in *klt_ms and *filter_ms (may be NULL).
 * Any tracker error fails with a message on stderr and returns -1. */
int scene_run (scene *s, const ct_params *p, uint64_t seed, int n_frames,
    scene_result *out, double *klt_ms, double *filter_ms);
int scene_n_objects (const scene *s);

/* Box geometry for the assertions. */
float box_iou (ct_box a, ct_box b);
float box_centre_error (ct_box a, ct_box b);
int ct_box_inside_any (const ct_box *boxes, int n, float x, float y);

#ifdef __cplusplus
}
#endif
#endif
