/* Finding a lost target again by the keypoints of its first frame, as CMT
 * does (Nebehay and Pflugfelder, CVPR 2015): ORB descriptors inside the
 * first box, with their offsets from its centre, and those outside it, the
 * background a match must not belong to. Colour alone cannot tell a target
 * from a look-alike (docs/parameters.md, "Recovery by a widening colour
 * search"); the texture of its first corners can. */
#ifndef CT_KEYMODEL_H
#define CT_KEYMODEL_H

#include <stdbool.h>

#include "ct-box.h"
#include "ct-orb.h"

/* CMT's matching rules: a descriptor matches when it differs in at most a
 * quarter of its bits, and by less than 0.8 times the second best (Lowe's
 * ratio test). */
#define CT_RECOVER_MAX_BITS (CT_ORB_BYTES * 8 / 4)
#define CT_RECOVER_RATIO 0.8f
/* CMT's outlier distance, px: votes for the centre further apart than this
 * are not one consensus. */
#define CT_RECOVER_CLUSTER 20.0f
/* The keypoints a model keeps at most: ORB's default per frame. */
#define CT_RECOVER_KEYPOINTS 500

typedef struct {
  ct_keypoint *kps;  /* CT_RECOVER_KEYPOINTS: the box's first, then the
                      * background's */
  float *ox, *oy;    /* n_fg offsets from the first box's centre */
  int n_fg, n;
  bool built;        /* taken for the track in its slot */
} ct_keymodel;

/* Per call of ct_keymodel_locate, for a frame of CT_RECOVER_KEYPOINTS. */
typedef struct {
  int *match;        /* per model keypoint: the frame's, or -1 */
  int *dist;
  float *px, *py, *vx, *vy, *ratios;
} ct_recover_scratch;

bool ct_keymodel_alloc (ct_keymodel *m);
void ct_keymodel_release (ct_keymodel *m);
bool ct_recover_scratch_alloc (ct_recover_scratch *s);
void ct_recover_scratch_release (ct_recover_scratch *s);

/* Where a model's keypoints are detected: the box grown by its larger side,
 * whose ring holds the background a search near the box will meet. */
ct_box ct_keymodel_window (ct_box box);

/* The model of the target in box, from its frame's keypoints. */
void ct_keymodel_build (ct_keymodel *m, const ct_keypoint *kps, int n,
    ct_box box);

/* The target's centre in a frame of n keypoints: each keypoint that matches
 * one of the box's votes for the centre at its offset, scaled by the median
 * ratio of the matches' pairwise distances; the largest group of votes
 * within CT_RECOVER_CLUSTER px of one another is the consensus. True when
 * it holds more than a tenth of the box's keypoints, two at least (CMT's
 * rule), with (*cx, *cy) its mean and *votes its size. */
bool ct_keymodel_locate (const ct_keymodel *m, const ct_keypoint *kps, int n,
    ct_recover_scratch *s, float *cx, float *cy, int *votes);

#endif
