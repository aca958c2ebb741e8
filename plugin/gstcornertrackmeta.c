/* The track meta on buffers and the per-frame element message: the
 * element's whole output, built from the tracker's tracks. */
#include "gstcornertrackmeta.h"

#include <math.h>

#include <gst/video/video.h>

/* Registered on first use, by whichever element comes first. */
static void
detector_meta_register (void)
{
  static gsize done = 0;
  if (g_once_init_enter (&done)) {
    static const gchar *tags[] = { NULL };
    /* No transform function: the default copies the structure. */
    gst_meta_register_custom (GST_CORNER_TRACK_DETECTOR_META, tags, NULL,
        NULL, NULL);
    g_once_init_leave (&done, 1);
  }
}

void
gst_corner_track_add_detector_meta (GstBuffer * buffer, GQuark roi_type,
    guint objects)
{
  detector_meta_register ();
  GstCustomMeta *m = gst_buffer_add_custom_meta (buffer,
      GST_CORNER_TRACK_DETECTOR_META);
  if (m == NULL)
    return;
  gst_structure_set (gst_custom_meta_get_structure (m), "roi-type",
      G_TYPE_STRING, g_quark_to_string (roi_type), "objects", G_TYPE_UINT,
      objects, NULL);
}

gboolean
gst_corner_track_detector_ran (GstBuffer * buffer, GQuark roi_type)
{
  detector_meta_register ();
  GstCustomMeta *m = gst_buffer_get_custom_meta (buffer,
      GST_CORNER_TRACK_DETECTOR_META);
  const gchar *type = m ? gst_structure_get_string
      (gst_custom_meta_get_structure (m), "roi-type") : NULL;
  return type != NULL && g_quark_try_string (type) == roi_type;
}

const gchar *
gst_corner_track_state_name (ct_track_state state)
{
  switch (state) {
    case CT_TRACK_TRACKING: return "tracking";
    case CT_TRACK_OCCLUDED: return "occluded";
    case CT_TRACK_LOST: return "lost";
  }
  return "unknown";
}

const gchar *
gst_corner_track_mode_name (ct_corner_mode mode)
{
  switch (mode) {
    case CT_MODE_KLT: return "klt";
    case CT_MODE_AR2: return "ar2";
    case CT_MODE_REASSOCIATED: return "reassociated";
    case CT_MODE_OCCLUDED: return "occluded";
  }
  return "unknown";
}

static void
append_double (GValue * array, gdouble v)
{
  GValue d = G_VALUE_INIT;
  g_value_init (&d, G_TYPE_DOUBLE);
  g_value_set_double (&d, v);
  gst_value_array_append_and_take_value (array, &d);
}

static GstStructure *
track_params (const ct_track * t)
{
  GValue corners = G_VALUE_INIT, modes = G_VALUE_INIT;
  g_value_init (&corners, GST_TYPE_ARRAY);
  g_value_init (&modes, GST_TYPE_ARRAY);
  for (int i = 0; i < t->n_corners; i++) {
    GValue pt = G_VALUE_INIT, mode = G_VALUE_INIT;
    g_value_init (&pt, GST_TYPE_ARRAY);
    append_double (&pt, t->corners[i].x);
    append_double (&pt, t->corners[i].y);
    gst_value_array_append_and_take_value (&corners, &pt);
    g_value_init (&mode, G_TYPE_STRING);
    g_value_set_static_string (&mode,
        gst_corner_track_mode_name (t->corners[i].mode));
    gst_value_array_append_and_take_value (&modes, &mode);
  }
  GstStructure *s = gst_structure_new ("cornertrack",
      "id", G_TYPE_UINT, t->id,
      "state", G_TYPE_STRING, gst_corner_track_state_name (t->state),
      "confidence", G_TYPE_DOUBLE, (gdouble) t->confidence,
      "age", G_TYPE_INT, t->age,
      "since-confident", G_TYPE_INT, t->since_confident,
      "x", G_TYPE_DOUBLE, (gdouble) t->box.x,
      "y", G_TYPE_DOUBLE, (gdouble) t->box.y,
      "w", G_TYPE_DOUBLE, (gdouble) t->box.w,
      "h", G_TYPE_DOUBLE, (gdouble) t->box.h, NULL);
  gst_structure_take_value (s, "corners", &corners);
  gst_structure_take_value (s, "corner-modes", &modes);
  return s;
}

void
gst_corner_track_attach_meta (GstBuffer * buffer, const ct_track * tracks,
    int n_tracks, GQuark roi_type, int width, int height)
{
  for (int k = 0; k < n_tracks; k++) {
    const ct_track *t = &tracks[k];
    ct_rect r;
    if (!ct_box_to_rect (&t->box, width, height, &r))
      continue;
    GstVideoRegionOfInterestMeta *meta =
        gst_buffer_add_video_region_of_interest_meta_id (buffer, roi_type,
        r.x, r.y, r.w, r.h);
    if (meta == NULL)
      continue;
    /* id survives elements that copy the meta but drop its params. */
    meta->id = (gint) t->id;
    gst_video_region_of_interest_meta_add_param (meta, track_params (t));
    gst_video_region_of_interest_meta_add_param (meta,
        gst_structure_new ("object_id", "id", G_TYPE_INT, (gint) t->id,
            NULL));
  }
}

GstStructure *
gst_corner_track_message_new (const ct_track * tracks, int n_tracks,
    GstClockTime timestamp, GstClockTime stream_time,
    GstClockTime running_time, GstClockTime duration, int width, int height)
{
  GValue list = G_VALUE_INIT;
  g_value_init (&list, GST_TYPE_ARRAY);
  for (int k = 0; k < n_tracks; k++) {
    const ct_track *t = &tracks[k];
    ct_rect r;
    if (!ct_box_to_rect (&t->box, width, height, &r))
      continue;
    GValue v = G_VALUE_INIT;
    g_value_init (&v, GST_TYPE_STRUCTURE);
    g_value_take_boxed (&v, gst_structure_new ("track",
            "id", G_TYPE_UINT, t->id,
            "x", G_TYPE_UINT, (guint) r.x, "y", G_TYPE_UINT, (guint) r.y,
            "w", G_TYPE_UINT, (guint) r.w, "h", G_TYPE_UINT, (guint) r.h,
            "state", G_TYPE_STRING, gst_corner_track_state_name (t->state),
            "confidence", G_TYPE_DOUBLE, (gdouble) t->confidence, NULL));
    gst_value_array_append_and_take_value (&list, &v);
  }
  GstStructure *s = gst_structure_new ("cornertrack",
      "timestamp", G_TYPE_UINT64, timestamp,
      "stream-time", G_TYPE_UINT64, stream_time,
      "running-time", G_TYPE_UINT64, running_time,
      "duration", G_TYPE_UINT64, duration, NULL);
  gst_structure_take_value (s, "tracks", &list);
  return s;
}
