/* The detector-free start (ct-autoinit.c): clusters of KLT features that
 * move unlike the camera, as boxes for the tracker to start targets from. */
#ifndef CT_AUTOINIT_H
#define CT_AUTOINIT_H

#include "ct-private.h"

/* Frames between two searches: motion over five frames stands above the
 * features' own noise for a walker's 1 px a frame, and the search's KLT
 * pass over the whole frame costs a fifth. */
#define CT_AUTOINIT_EVERY 5

typedef struct ct_autoinit ct_autoinit;

/* A search context for p (klt parameters, max_targets clusters at most). */
ct_status ct_autoinit_new (const ct_params *p, ct_autoinit **out,
    ct_error *err);
void ct_autoinit_free (ct_autoinit *a);

/* Forgets the frames before: the next search starts afresh. */
void ct_autoinit_reset (ct_autoinit *a);

/* Counts one frame. On every CT_AUTOINIT_EVERY-th it follows the features
 * of the whole frame from the last such frame, clusters those that moved
 * unlike the camera (ct_params doc, auto_init) and points *boxes at their
 * boxes, each grown over the pixels that changed with its group
 * (ct_moving_extent), *n_boxes of them; on the others *n_boxes is -1. */
ct_status ct_autoinit_search (ct_autoinit *a, const ct_gray_view *gray,
    const ct_box **boxes, int *n_boxes, ct_error *err);

#endif
