/* What cornertrack writes for downstream: region-of-interest meta on the
 * buffer and the per-frame element message. */
#ifndef GST_CORNER_TRACK_META_H
#define GST_CORNER_TRACK_META_H

#include <gst/gst.h>

#include "ct-box.h"
#include "ct-tracker.h"

G_BEGIN_DECLS

const gchar *gst_corner_track_state_name (ct_track_state state);
const gchar *gst_corner_track_mode_name (ct_corner_mode mode);

/* Adds one GstVideoRegionOfInterestMeta per track whose box, clipped to the
 * width x height frame, is not empty; buffer must be writable. */
void gst_corner_track_attach_meta (GstBuffer * buffer, const ct_track * tracks,
    int n_tracks, GQuark roi_type, int width, int height);

/* The "cornertrack" element message's structure (documented in the element's
 * SECTION comment). */
GstStructure *gst_corner_track_message_new (const ct_track * tracks,
    int n_tracks, GstClockTime timestamp, GstClockTime stream_time,
    GstClockTime running_time, GstClockTime duration, int width, int height);

/* The mark a detector leaves on every buffer it ran on, found or not: a
 * GstCustomMeta named GstCornerTrackDetectorMeta whose structure holds
 * `roi-type` (the type of its region-of-interest meta) and `objects` (how
 * many it wrote). Without it, a buffer that carries no region of interest
 * cannot tell a detector that found nothing from one that did not run. */
#define GST_CORNER_TRACK_DETECTOR_META "GstCornerTrackDetectorMeta"

/* Marks buffer (writable) as seen by a detector of roi_type. */
void gst_corner_track_add_detector_meta (GstBuffer * buffer, GQuark roi_type,
    guint objects);

/* True when a detector of roi_type marked buffer. */
gboolean gst_corner_track_detector_ran (GstBuffer * buffer, GQuark roi_type);

G_END_DECLS

#endif
