/* Detections matched to targets (ct-detections.c). */
#ifndef CT_DETECTIONS_H
#define CT_DETECTIONS_H

#include "ct-assign.h"
#include "ct-private.h"

/* Sized once for a tracker of max_targets: at most max_targets live targets
 * and as many detections a frame are matched. */
typedef struct {
  int size;          /* 2 * max_targets */
  double *cost;      /* size x size */
  int *rows;         /* the live slots, one per row */
  int *match;        /* per row its column; after matching, the columns of
                      * the unmatched detections */
  bool *taken;       /* per column */
  ct_assign_scratch assign;
} ct_match_scratch;

bool ct_match_scratch_alloc (ct_match_scratch *s, int max_targets);
void ct_match_scratch_release (ct_match_scratch *s);

/* Matches the frame's detections to the live targets of targets[0..n_slots)
 * (with start_only, to the tentative ones alone: the candidates of
 * ct-autoinit.h confirm what they started, and leave the rest be) and
 * corrects, confirms or removes them (ct_params.probation,
 * detection_iou, detection_gain, lost_timeout). A tentative target that the
 * frame misses is freed; the slots of the confirmed ones missed too long
 * are written to lapsed, *n_lapsed of them, for the caller to drop. A
 * target confirmed now is marked reid_pending. Returns how many detections
 * start a target: their indices are s->match[0..returned), those that
 * matched none and are not a part of a live target's box. Detections
 * beyond max_targets are ignored (a detector lists the largest first). */
int ct_match_detections (ct_target *targets, int n_slots, const ct_params *p,
    const ct_box *dets, int n_dets, bool start_only, ct_match_scratch *s,
    int *lapsed, int *n_lapsed);

#endif
