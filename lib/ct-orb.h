/* ORB keypoints (Rublee et al. 2011) of a frame, behind a C API: what a
 * lost target is searched for again by (ct-recover.c). Private to the
 * library; OpenCV types never leave lib/keypoints/ct-orb.cpp. */
#ifndef CT_ORB_H
#define CT_ORB_H

#include <stdint.h>

#include "ct-box.h"
#include "ct-error.h"
#include "ct-image.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CT_ORB_BYTES 32  /* a 256-bit binary descriptor */

typedef struct {
  float x, y;
  uint8_t d[CT_ORB_BYTES];
} ct_keypoint;

typedef struct ct_orb ct_orb;

/* A detector of at most max_keypoints (1..100000) per frame. */
ct_status ct_orb_new (int max_keypoints, ct_orb **out, ct_error *err);

/* NULL is allowed. */
void ct_orb_free (ct_orb *orb);

/* The keypoints of frame inside roi (clipped to the frame), in frame
 * coordinates: *kps belongs to orb and stays valid until the next call.
 * Deterministic. */
ct_status ct_orb_detect (ct_orb *orb, const ct_gray_view *frame, ct_box roi,
    const ct_keypoint **kps, int *n, ct_error *err);

#ifdef __cplusplus
}
#endif
#endif
