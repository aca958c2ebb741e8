/* cornertrack: box geometry every layer shares, so that the element, the
 * tools and the core agree on what overlaps, what is in the frame and what a
 * box is in whole pixels.
 *
 * Pure functions of their arguments: callable from any thread. */
#ifndef CT_BOX_H
#define CT_BOX_H

#include <stdbool.h>

#include "ct-image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The largest magnitude of a box coordinate or size the tracker takes, px:
 * 2^24, where a float still counts whole pixels. Frames are at most 32768
 * px a side (ct_frame_validate), so no real box comes near it. */
#define CT_BOX_LIMIT 16777216.0f /* 2^24 */

/* A box in whole pixels, inside a frame. */
typedef struct {
  int x, y, w, h;
} ct_rect;

/* True when x and y lie within CT_BOX_LIMIT and w, h within [1,
 * CT_BOX_LIMIT]: a box under a pixel has nothing to track or publish. */
bool ct_box_valid (const ct_box *b);

/* Intersection over union; 0 when the union is empty. */
float ct_box_iou (ct_box a, ct_box b);

/* True when the box overlaps the width x height frame by some area. */
bool ct_box_in_frame (const ct_box *b, int width, int height);

/* The part of b inside the width x height frame (w or h 0 when none). */
ct_box ct_box_clip (ct_box b, int width, int height);

/* b's edges rounded to the nearest pixel and clipped to the frame; false,
 * with *out untouched, when nothing is left. */
bool ct_box_to_rect (const ct_box *b, int width, int height, ct_rect *out);

#ifdef __cplusplus
}
#endif
#endif
