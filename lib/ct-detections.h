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
 * and corrects, confirms or drops them (ct_params.probation, detection_iou,
 * detection_gain, lost_timeout); the ids of the confirmed targets dropped
 * are appended to dropped. Returns how many detections matched none: their
 * indices are s->match[0..returned), for the caller to start. Detections
 * beyond max_targets are ignored (a detector lists the largest first). */
int ct_match_detections (ct_target *targets, int n_slots, const ct_params *p,
    const ct_box *dets, int n_dets, ct_match_scratch *s, uint32_t *dropped,
    int *n_dropped);

#endif
