/* cornertrack KLT: Shi-Tomasi corners tracked by pyramidal Lucas-Kanade.
 *
 * The only part of cornertrack that sees OpenCV; this header is plain C.
 * One context follows one video stream: it keeps the previous frame's pyramid
 * and features, so each ct_klt_process() call tracks from the frame before.
 *
 * Threads: a context is not thread-safe; calls on one context must not
 * overlap. Distinct contexts are independent. */
#ifndef CT_KLT_H
#define CT_KLT_H

#include <stdint.h>

#include "ct-error.h"
#include "ct-image.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CT_KLT_MAX_FEATURES_MIN 1
#define CT_KLT_MAX_FEATURES_MAX 100000

typedef struct {
  int max_features;       /* features kept at most, CT_KLT_MAX_FEATURES_MIN
                           * ..CT_KLT_MAX_FEATURES_MAX; default 500 */
  double quality_level;   /* Shi-Tomasi: fraction of the strongest corner's
                           * eigenvalue a new corner needs, (0, 1); 0.01 */
  double min_distance;    /* px between features, >= 0; default 5 */
  int window_size;        /* Lucas-Kanade window side, odd, 5..63; 15 */
  int pyramid_levels;     /* levels above the base, 0..8; default 3 */
  int predicted_levels;   /* levels above the base that a feature is first
                           * sought on, around where its last motion puts
                           * it, 0..8; one lost that way is sought again on
                           * pyramid_levels from where it was; default 1 */
  double fb_threshold;    /* forward-backward error in px above which a
                           * feature is lost, > 0; default 1.0 */
  double max_residual;    /* mean absolute intensity difference over the
                           * window above which a feature is lost, > 0;
                           * default 20 (of 255) */
  int max_iterations;     /* Lucas-Kanade iterations per level, 1..100; 30 */
  double epsilon;         /* Lucas-Kanade stop on update below this, px; 0.01 */
  double min_eigen;       /* Lucas-Kanade minimum eigenvalue, scaled by
                           * OpenCV by the window area, > 0; 1e-4 */
} ct_klt_params;

typedef enum {
  CT_FEATURE_TRACKED,      /* followed from the previous frame */
  CT_FEATURE_NEW,          /* detected in this frame; no motion yet */
  CT_FEATURE_LOST,         /* could not be followed; see reason */
  CT_FEATURE_OUT_OF_BOUNDS /* moved out of the image */
} ct_feature_status;

typedef enum {
  CT_LOST_NONE,
  CT_LOST_NOT_FOUND,  /* Lucas-Kanade did not converge */
  CT_LOST_RESIDUAL,   /* converged with a large intensity residual */
  CT_LOST_FB_ERROR    /* the backward track missed the start point */
} ct_lost_reason;

typedef struct {
  uint32_t id;               /* stable while the feature lives; never reused */
  float x, y;                /* position in this frame (lost: last known) */
  float dx, dy;              /* motion since the previous frame (tracked) */
  ct_feature_status status;
  ct_lost_reason reason;
} ct_klt_feature;

/* Where ct_klt_process may detect new corners. */
typedef struct {
  ct_box box;   /* clipped to the frame */
  int level;    /* the pyramid level searched, 0 (the frame itself) to
                 * pyramid_levels, or fewer when the frame is too small for
                 * them (a level outside is taken as the nearest one there
                 * is): a corner found on level l is as good a feature to
                 * track, and scoring the region costs 4^l times less, so a
                 * large region may be searched on level 1. min_distance is
                 * divided by 2^l there, so that it still holds on the
                 * frame. */
} ct_klt_region;

typedef struct ct_klt ct_klt;

/* Fills p with the defaults documented above. */
void ct_klt_params_init (ct_klt_params *p);

/* Checks every field; returns CT_ERR_INVALID naming the first bad one. */
ct_status ct_klt_params_validate (const ct_klt_params *p, ct_error *err);

/* Creates a context; *out is the caller's, freed with ct_klt_free(). */
ct_status ct_klt_new (const ct_klt_params *p, ct_klt **out, ct_error *err);

/* Frees the context; NULL is allowed. */
void ct_klt_free (ct_klt *klt);

/* Forgets the previous frame: the next frame only detects. */
void ct_klt_reset (ct_klt *klt);

/* Tracks the previous frame's live features into frame, then tops up with new
 * corners at least min_distance from the live ones. When regions is not NULL,
 * new corners are searched only inside those n_regions regions, so detection
 * cost follows the targets; n_regions may then be 0. NULL searches the whole
 * frame on level 0. frame is borrowed for the call only. A change of frame
 * size resets. */
ct_status ct_klt_process (ct_klt *klt, const ct_gray_view *frame,
    const ct_klt_region *regions, int n_regions, ct_error *err);

/* The whole image's motion between the last two frames, px: the phase
 * correlation (Kuglin and Hines, 1975) of pyramid level
 * ct_klt_global_level, whose peak is the motion most of the image shares,
 * the camera's when the targets cover less than half of it; good to about
 * one pixel of that level. *response in [0, 1] is the peak's share of the
 * correlation. Zero motion before a second frame. Deterministic: no random
 * draw. */
ct_status ct_klt_global_motion (ct_klt *klt, double *dx, double *dy,
    double *response, ct_error *err);

/* The pyramid level ct_klt_global_motion works on: 2 (a quarter of the
 * size), 3 for frames wider than 1280 px, or fewer when the pyramid has
 * fewer. */
int ct_klt_global_level (const ct_klt *klt);

/* This frame's features, sorted by id: the live ones (tracked, new) and those
 * that became lost or out of bounds in this frame, reported once. The array
 * belongs to klt and stays valid until the next process or reset call. */
const ct_klt_feature *ct_klt_features (const ct_klt *klt, int *n_features);

#ifdef __cplusplus
}
#endif
#endif
