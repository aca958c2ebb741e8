/* cornertrack: the multi-target corner-based particle filter.
 *
 * One tracker follows one video stream. Targets are added with a box; at the
 * next frame each gets n_corners corners chosen by zones of that box (sec.
 * 4.3), then every frame runs one KLT pass shared by all targets and one
 * particle filter per target (sec. 4.1-4.2).
 *
 * Ownership: the tracker owns everything it returns (tracks, corners,
 * dropped ids), valid until the next call that changes it; frames and
 * params are borrowed for the call only.
 *
 * Threads: a tracker is not thread-safe. Calls on one tracker must not
 * overlap; the caller serialises them (the GStreamer element holds a mutex).
 * Inside ct_tracker_process the targets' filters run on ct_params.n_threads
 * threads of the tracker's own; the tracks do not depend on how many.
 * Distinct trackers are independent and may run in parallel. Functions that
 * take no tracker (ct_frame_*, ct_rgb_to_yuv, ct_box_*) are pure and
 * thread-safe. */
#ifndef CT_TRACKER_H
#define CT_TRACKER_H

#include <stdbool.h>
#include <stdint.h>

#include "ct-box.h"
#include "ct-error.h"
#include "ct-image.h"
#include "ct-params.h"
#include "ct-rng.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which branch of eq. 5 moved a corner in the last frame. */
typedef enum {
  CT_MODE_KLT,          /* its feature was tracked: KLT motion */
  CT_MODE_AR2,          /* its feature is lost: last motion, doubled variance */
  CT_MODE_REASSOCIATED, /* moved onto a new feature (similar motion nearby, or
                         * after a longer loss any feature in the box) */
  CT_MODE_OCCLUDED      /* inside another target's box: last motion, and left
                         * out of the likelihood */
} ct_corner_mode;

typedef enum {
  CT_TRACK_TRACKING,
  CT_TRACK_OCCLUDED, /* half or more of the corners lie in other targets */
  CT_TRACK_LOST      /* too few corners follow features, or the box left the
                      * image; dropped after lost_timeout such frames unless
                      * it is the only target. With detections, also while
                      * the last detection frame matched it to none */
} ct_track_state;

typedef struct {
  float x, y;
  ct_corner_mode mode;
} ct_corner;

typedef struct {
  uint32_t id;
  ct_box box;               /* not clipped to the frame; sized by the
                             * ground plane where ct_params.perspective
                             * finds one */
  int n_corners;
  const ct_corner *corners; /* n_corners, owned by the tracker */
  float confidence;         /* [0, 1]: followed corners times colour match */
  ct_track_state state;
  int age;                  /* frames processed since the target started */
  int since_confident;      /* frames since confidence >= confident_threshold */
} ct_track;

/* Milliseconds the last ct_tracker_process() spent, for benchmarks. */
typedef struct {
  double klt_ms;
  double filter_ms;
} ct_timing;

typedef struct ct_tracker ct_tracker;

/* Creates a tracker. rng is read here only: the tracker draws from it the
 * key of its targets' random streams, and each target draws from its own
 * stream, derived from that key and its id (ct_rng_derive), so that the
 * same rng state and the same frames give the same tracks on any number of
 * threads. All the tracker's memory but the per-resolution colour map, and
 * its threads, are taken here; threads that cannot be started only slow it
 * down. */
ct_status ct_tracker_new (const ct_params *p, ct_rng *rng, ct_tracker **out,
    ct_error *err);
void ct_tracker_free (ct_tracker *t);

/* Adds a target that starts at the next processed frame. requested_id 0 picks
 * the next free id; any other must not be in use. Ids are never reused, even
 * after removal or reset. The box must pass ct_box_valid() (1x1 px at least,
 * within CT_BOX_LIMIT); it is clipped to the next frame. *out_id may be
 * NULL. */
ct_status ct_tracker_add_target (ct_tracker *t, const ct_box *box,
    uint32_t requested_id, uint32_t *out_id, ct_error *err);

/* Removes a target at once; CT_ERR_NOT_FOUND when there is none with id. */
ct_status ct_tracker_remove_target (ct_tracker *t, uint32_t id,
    ct_error *err);

/* Removes every target and forgets the previous frame; ids continue. */
void ct_tracker_reset (ct_tracker *t);

/* Forgets the previous frame but keeps the targets, for a discontinuity
 * (seek, flush): the next frame re-detects features and every target is
 * re-initialised inside its last box instead of tracked across the jump. */
void ct_tracker_restart (ct_tracker *t);

/* Scales every target (and forgets the previous frame), for a change of
 * resolution by sx, sy > 0. */
ct_status ct_tracker_rescale (ct_tracker *t, double sx, double sy,
    ct_error *err);

/* Runs one frame. colour and gray are borrowed for the call; gray is the
 * luma of colour, same width and height (ct_frame_gray_view() gives it for
 * formats that carry one; ct_frame_to_gray() makes one for the others). */
ct_status ct_tracker_process (ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, ct_error *err);

/* ct_tracker_process with the boxes a detector found in this frame.
 * Before the filters run, each detection is matched to at most one live
 * track by the optimal assignment on the IoU of their boxes (the track's
 * moved by its last motion), gated at detection_iou. A matched track's box
 * moves detection_gain of the way to its detection, or, under IoU 0.5, its
 * corners are drawn again inside it. A detection that matches none starts
 * a track, listed once probation detections have matched it, unless half of
 * it lies inside a live track's box (a part of what that track follows). A
 * tentative track that a detection frame misses is removed unlisted; a
 * listed one is CT_TRACK_LOST from its first missed detection frame, and
 * dropped after more than lost_timeout of them. A track confirmed now may
 * take back the id of a lost one (ct_params.reid_timeout).
 * n_detections -1 means the detector did not run on this frame (the frame
 * is tracked only, as by ct_tracker_process); 0 that it found nothing. At
 * most max_targets detections are read. */
ct_status ct_tracker_process_detections (ct_tracker *t,
    const ct_frame *colour, const ct_gray_view *gray,
    const ct_box *detections, int n_detections, ct_error *err);

/* The targets after the last frame, in id order; owned by the tracker, valid
 * until the next call that changes it. Targets added since are not listed. */
const ct_track *ct_tracker_get_tracks (const ct_tracker *t, int *n_tracks);

/* The ids the last ct_tracker_process() dropped (lost too long), owned by the
 * tracker like the tracks. Re-identification may give a dropped id to a new
 * track within reid_timeout frames. */
const uint32_t *ct_tracker_get_dropped (const ct_tracker *t, int *n_dropped);

/* How many of the last frame's detections neither matched a track nor
 * started one (the tracker was full, or they were beyond max_targets);
 * *first, when not NULL, is the index of the first of them (-1: none). */
int ct_tracker_ignored_detections (const ct_tracker *t, int *first);

/* Number of targets, pending ones included. */
int ct_tracker_n_targets (const ct_tracker *t);

ct_timing ct_tracker_get_timing (const ct_tracker *t);

/* Writes the BT.601 limited-range luma of a packed RGB-family frame into dst
 * (width x height, dst_stride bytes a row); for I420, NV12 and GRAY8 copies the
 * plane, for YUY2 its Y bytes. Matches the Y that a YUV conversion of the
 * same frame carries. */
ct_status ct_frame_to_gray (const ct_frame *frame, uint8_t *dst,
    int dst_stride, ct_error *err);

/* Writes the frame as packed R, G, B bytes into dst (width x height,
 * dst_stride bytes a row): YUV through BT.601 (the colour histograms'
 * conversion), GRAY8 as grey. */
ct_status ct_frame_to_rgb (const ct_frame *frame, uint8_t *dst,
    int dst_stride, ct_error *err);

/* The frame's own luma plane, when its format has one (I420, NV12, GRAY8):
 * borrowed like the frame. False for packed formats, which need
 * ct_frame_to_gray. */
bool ct_frame_gray_view (const ct_frame *frame, ct_gray_view *out);

/* BT.601 limited-range Y, Cb, Cr of an RGB triple (each 0..255), the luma
 * ct_frame_to_gray writes. */
void ct_rgb_to_yuv (int r, int g, int b, uint8_t yuv[3]);

/* Checks a frame view: known format, size, planes, strides. */
ct_status ct_frame_validate (const ct_frame *frame, ct_error *err);

#ifdef __cplusplus
}
#endif
#endif
