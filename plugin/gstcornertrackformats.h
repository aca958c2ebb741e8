/* The raw video both cornertrack elements take, and its mapping onto the
 * library's frame views. */
#ifndef GST_CORNER_TRACK_FORMATS_H
#define GST_CORNER_TRACK_FORMATS_H

#include <gst/video/video.h>

#include "ct-image.h"

G_BEGIN_DECLS

/* Sizes within the library's limits (ct_frame_validate), so that caps the
 * tracker cannot take are refused at negotiation. */
#define GST_CORNER_TRACK_CAPS_OF(formats) \
    "video/x-raw, format = (string) { " formats " }, " \
    "width = (int) [ 8, 32768 ], height = (int) [ 8, 32768 ], " \
    "framerate = (fraction) [ 0, MAX ]"

/* What cornertrackoverlay draws on. */
#define GST_CORNER_TRACK_DRAWN_FORMATS \
    "RGB, BGR, RGBx, BGRx, xRGB, xBGR, RGBA, BGRA, ARGB, ABGR, I420, NV12, " \
    "GRAY8"
#define GST_CORNER_TRACK_OVERLAY_CAPS \
    GST_CORNER_TRACK_CAPS_OF (GST_CORNER_TRACK_DRAWN_FORMATS)

/* What cornertrack and cornertrackdetect read: YUY2 too, last, so that a
 * source with a choice keeps the order above. A webcam's YUY2 read as it
 * comes saves videoconvert's conversion to xBGR. */
#define GST_CORNER_TRACK_CAPS \
    GST_CORNER_TRACK_CAPS_OF (GST_CORNER_TRACK_DRAWN_FORMATS ", YUY2")

/* The library's format for a GStreamer one; FALSE for one it lacks. */
gboolean gst_corner_track_format (GstVideoFormat format, ct_format * out);

/* A borrowed view of a mapped frame's planes. */
ct_frame gst_corner_track_frame_view (const GstVideoFrame * frame,
    ct_format format);

/* The frame's luma: its own plane for I420, NV12 and GRAY8; for the
 * packed formats, converted into scratch (width x height bytes). */
ct_gray_view gst_corner_track_gray_view (const ct_frame * frame,
    guint8 * scratch);

G_END_DECLS

#endif
