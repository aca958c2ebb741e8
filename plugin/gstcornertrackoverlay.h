/* cornertrackoverlay: draws region-of-interest metadata onto the video. */
#ifndef GST_CORNER_TRACK_OVERLAY_H
#define GST_CORNER_TRACK_OVERLAY_H

#include <gst/video/video.h>
#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_CORNER_TRACK_OVERLAY (gst_corner_track_overlay_get_type ())
G_DECLARE_FINAL_TYPE (GstCornerTrackOverlay, gst_corner_track_overlay, GST,
    CORNER_TRACK_OVERLAY, GstVideoFilter)

GST_ELEMENT_REGISTER_DECLARE (cornertrackoverlay);

G_END_DECLS

#endif
