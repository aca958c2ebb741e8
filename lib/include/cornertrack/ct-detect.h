/* cornertrack motion detection: moving objects in front of a static camera.
 *
 * Background subtraction by OpenCV's Gaussian mixture (MOG2; Zivkovic,
 * ICPR 2004) on the frame's colour (its luma for GRAY8), shadows dropped, the mask opened and closed,
 * its connected components kept by size and fill and split between objects
 * side by side. The second part of the
 * library that sees OpenCV; this header is plain C.
 *
 * Threads: a detector is not thread-safe; calls on one must not overlap.
 * Distinct detectors are independent. */
#ifndef CT_DETECT_H
#define CT_DETECT_H

#include "ct-box.h"
#include "ct-error.h"
#include "ct-image.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int history;           /* frames the background model spans, 1..100000;
                          * 500 (20 s at 25 fps) */
  double var_threshold;  /* squared Mahalanobis distance from the model
                          * above which a pixel is foreground, (0, 10000];
                          * 16, MOG2's */
  double learning_rate;  /* [0, 1], or -1 for MOG2's own schedule: 1 /
                          * (2 n) on the n-th frame, down to 1 / history;
                          * -1 */
  int detect_shadows;    /* 1 drops pixels MOG2 marks as shadow; 1 */
  int min_area;          /* smallest object, px, 1..2^30; 100 */
  int max_area;          /* largest object, px, 1..2^30, >= min_area;
                          * 2^30 */
  double min_fill;       /* foreground share of the object's box, [0, 1];
                          * 0.2 drops thin diagonal streaks */
  int downscale;         /* the model runs on the frame reduced this many
                          * times on each axis (area average), 1..8; areas,
                          * boxes and the closing's size stay in the
                          * frame's pixels. 1; 2 costs a quarter and tracks
                          * PETS a little worse (docs/evaluation.md) */
  double split_valley;   /* a blob is split between objects side by side
                          * where its column profile falls below this share
                          * of the lower peak beside it, [0, 1], 0: never;
                          * 0.6, chosen on ADL-Rundle-6 and scored on PETS
                          * (docs/parameters.md) */
  double stack_gap;      /* components stacked one above another (their
                          * columns overlapping by half the narrower's
                          * width) less than this many times the shorter
                          * one's height apart are one object, unless the
                          * two are too tall for one object where they
                          * stand (a line of the objects' heights against
                          * their foot rows, learnt as they are found),
                          * [0, 10], 0: never; 10 (docs/parameters.md,
                          * "Pieces stacked one above another") */
} ct_detect_params;

/* One detected object: its box and its foreground area, px. */
typedef struct {
  ct_box box;
  int area;
} ct_detection;

typedef struct ct_detector ct_detector;

/* Fills p with the defaults documented above. */
void ct_detect_params_init (ct_detect_params *p);

/* Checks every field; names the first bad one. */
ct_status ct_detect_params_validate (const ct_detect_params *p,
    ct_error *err);

/* Creates a detector; *out is the caller's, freed with ct_detector_free. */
ct_status ct_detector_new (const ct_detect_params *p, ct_detector **out,
    ct_error *err);
void ct_detector_free (ct_detector *d);

/* Takes new params (checked first; on failure d keeps its own). A change
 * of history, var_threshold, detect_shadows or downscale starts a new
 * model; the other fields apply from the next frame. */
ct_status ct_detector_set_params (ct_detector *d, const ct_detect_params *p,
    ct_error *err);

/* Forgets the background: the next frame starts a new model. */
void ct_detector_reset (ct_detector *d);

/* Updates the background with frame and finds the objects in front of it,
 * largest first. frame is borrowed for the call only; a change of size or
 * of the number of channels (GRAY8 or colour) starts a new model. */
ct_status ct_detector_process (ct_detector *d, const ct_frame *frame,
    ct_error *err);

/* This frame's objects, owned by d until the next process or reset. */
const ct_detection *ct_detector_objects (const ct_detector *d, int *n);

#ifdef __cplusplus
}
#endif
#endif
