/* GStreamer's video formats as the library's frame views. */
#include "gstcornertrackformats.h"

#include "ct-tracker.h"

gboolean
gst_corner_track_format (GstVideoFormat f, ct_format * out)
{
  switch (f) {
    case GST_VIDEO_FORMAT_RGB: *out = CT_FORMAT_RGB; return TRUE;
    case GST_VIDEO_FORMAT_BGR: *out = CT_FORMAT_BGR; return TRUE;
    case GST_VIDEO_FORMAT_RGBx: *out = CT_FORMAT_RGBX; return TRUE;
    case GST_VIDEO_FORMAT_BGRx: *out = CT_FORMAT_BGRX; return TRUE;
    case GST_VIDEO_FORMAT_xRGB: *out = CT_FORMAT_XRGB; return TRUE;
    case GST_VIDEO_FORMAT_xBGR: *out = CT_FORMAT_XBGR; return TRUE;
    case GST_VIDEO_FORMAT_RGBA: *out = CT_FORMAT_RGBA; return TRUE;
    case GST_VIDEO_FORMAT_BGRA: *out = CT_FORMAT_BGRA; return TRUE;
    case GST_VIDEO_FORMAT_ARGB: *out = CT_FORMAT_ARGB; return TRUE;
    case GST_VIDEO_FORMAT_ABGR: *out = CT_FORMAT_ABGR; return TRUE;
    case GST_VIDEO_FORMAT_I420: *out = CT_FORMAT_I420; return TRUE;
    case GST_VIDEO_FORMAT_NV12: *out = CT_FORMAT_NV12; return TRUE;
    case GST_VIDEO_FORMAT_GRAY8: *out = CT_FORMAT_GRAY8; return TRUE;
    case GST_VIDEO_FORMAT_YUY2: *out = CT_FORMAT_YUY2; return TRUE;
    default: return FALSE;
  }
}

ct_frame
gst_corner_track_frame_view (const GstVideoFrame * vf, ct_format format)
{
  ct_frame f = { format, GST_VIDEO_FRAME_WIDTH (vf),
    GST_VIDEO_FRAME_HEIGHT (vf), { NULL, NULL, NULL }, { 0, 0, 0 } };
  for (guint i = 0; i < GST_VIDEO_FRAME_N_PLANES (vf) && i < 3; i++) {
    f.planes[i] = GST_VIDEO_FRAME_PLANE_DATA (vf, i);
    f.strides[i] = GST_VIDEO_FRAME_PLANE_STRIDE (vf, i);
  }
  return f;
}

ct_gray_view
gst_corner_track_gray_view (const ct_frame * f, guint8 * scratch)
{
  ct_gray_view g;
  if (!ct_frame_gray_view (f, &g)) {
    ct_frame_to_gray (f, scratch, f->width, NULL);
    ct_gray_view packed = { scratch, f->width, f->height, f->width };
    g = packed;
  }
  return g;
}
