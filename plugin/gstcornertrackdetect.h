/* cornertrackdetect: moving objects in front of a static camera, as
 * region-of-interest metadata. */
#ifndef GST_CORNER_TRACK_DETECT_H
#define GST_CORNER_TRACK_DETECT_H

#include <gst/video/video.h>
#include <gst/video/gstvideofilter.h>

G_BEGIN_DECLS

#define GST_TYPE_CORNER_TRACK_DETECT (gst_corner_track_detect_get_type ())
G_DECLARE_FINAL_TYPE (GstCornerTrackDetect, gst_corner_track_detect, GST,
    CORNER_TRACK_DETECT, GstVideoFilter)

GST_ELEMENT_REGISTER_DECLARE (cornertrackdetect);

G_END_DECLS

#endif
