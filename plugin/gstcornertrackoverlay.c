/* GStreamer
 * cornertrackoverlay: draws region-of-interest metadata onto the video
 *
 * This library is free software; you can redistribute it and/or modify it
 * under the terms of the GNU Library General Public License as published by
 * the Free Software Foundation; either version 2 of the License, or (at your
 * option) any later version.
 */

/**
 * SECTION:element-cornertrackoverlay
 * @title: cornertrackoverlay
 * @see_also: cornertrack
 *
 * Draws every #GstVideoRegionOfInterestMeta on a buffer, whichever element
 * wrote it: its box and its id, in a colour that stays the same for an id.
 * For the meta of `cornertrack` it also draws the corners (a cross each)
 * and a trail of the box centre's last positions.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc pattern=ball ! cornertrack \
 *     targets="140,100,40,40" ! cornertrackoverlay ! videoconvert ! \
 *     autovideosink
 * ]|
 */

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "gstcornertrackoverlay.h"

#include <math.h>

#include "ct-box.h"
#include "ct-tracker.h"
#include "gstcornertrackformats.h"

GST_DEBUG_CATEGORY_STATIC (gst_corner_track_overlay_debug);
#define GST_CAT_DEFAULT gst_corner_track_overlay_debug

#define DEFAULT_LINE_WIDTH 2
#define DEFAULT_TRAIL_LENGTH 30
#define DEFAULT_DRAW_CORNERS TRUE

enum
{
  PROP_0,
  PROP_LINE_WIDTH,
  PROP_TRAIL_LENGTH,
  PROP_DRAW_CORNERS,
  PROP_ROI_TYPE,
};

typedef struct
{
  gfloat x, y;
} point;

typedef struct
{
  GArray *points;   /* the centre's last positions, oldest first */
  guint64 seen;     /* the frame it was last drawn in */
} trail;

struct _GstCornerTrackOverlay
{
  GstVideoFilter parent;

  /* Settings, under the object lock. */
  gint line_width;
  gint trail_length;
  gboolean draw_corners;
  GQuark roi_type;      /* 0: every type */

  /* Streaming thread only. */
  GHashTable *trails;   /* id -> trail */
  guint64 frame;
};

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS,
    GST_STATIC_CAPS (GST_CORNER_TRACK_OVERLAY_CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS,
    GST_STATIC_CAPS (GST_CORNER_TRACK_OVERLAY_CAPS));

#define gst_corner_track_overlay_parent_class parent_class
G_DEFINE_TYPE (GstCornerTrackOverlay, gst_corner_track_overlay,
    GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (cornertrackoverlay, "cornertrackoverlay",
    GST_RANK_NONE, GST_TYPE_CORNER_TRACK_OVERLAY);

/* Digits 0-9 in a 3x5 font, one row of three bits each. */
static const guint8 digits[10][5] = {
  {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7},
  {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1},
  {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
};

/* A colour in the frame's own components: R, G, B, or Y, U, V, or Y. */
typedef struct
{
  guint8 c[3];
} colour;

/* Well-spread hues by the golden ratio, so that near ids differ. */
static colour
colour_for (const GstVideoFrame * f, gint id)
{
  gdouble h = fmod (id * 0.618033988749895, 1.0) * 6.0;
  gdouble x = 1.0 - fabs (fmod (h, 2.0) - 1.0);
  gdouble r = 0, g = 0, b = 0;
  switch ((int) h) {
    case 0: r = 1; g = x; break;
    case 1: r = x; g = 1; break;
    case 2: g = 1; b = x; break;
    case 3: g = x; b = 1; break;
    case 4: r = x; b = 1; break;
    default: r = 1; b = x; break;
  }
  colour out;
  gint R = (gint) (r * 255), G = (gint) (g * 255), B = (gint) (b * 255);
  if (!GST_VIDEO_FORMAT_INFO_IS_RGB (f->info.finfo)) {
    ct_rgb_to_yuv (R, G, B, out.c);
  } else {
    out.c[0] = (guint8) R;
    out.c[1] = (guint8) G;
    out.c[2] = (guint8) B;
  }
  return out;
}

static void
put (GstVideoFrame * f, gint x, gint y, const colour * col)
{
  if (x < 0 || y < 0 || x >= GST_VIDEO_FRAME_WIDTH (f)
      || y >= GST_VIDEO_FRAME_HEIGHT (f))
    return;
  const GstVideoFormatInfo *fi = f->info.finfo;
  for (guint c = 0; c < GST_VIDEO_FRAME_N_COMPONENTS (f) && c < 3; c++) {
    gint cx = GST_VIDEO_FORMAT_INFO_SCALE_WIDTH (fi, c, x + 1) - 1;
    gint cy = GST_VIDEO_FORMAT_INFO_SCALE_HEIGHT (fi, c, y + 1) - 1;
    guint8 *data = GST_VIDEO_FRAME_COMP_DATA (f, c);
    data[cy * GST_VIDEO_FRAME_COMP_STRIDE (f, c)
        + cx * GST_VIDEO_FRAME_COMP_PSTRIDE (f, c)] = col->c[c];
  }
}

static void
fill (GstVideoFrame * f, gint x0, gint y0, gint x1, gint y1,
    const colour * col)
{
  for (gint y = y0; y < y1; y++)
    for (gint x = x0; x < x1; x++)
      put (f, x, y, col);
}

static void
draw_box (GstVideoFrame * f, gint x, gint y, gint w, gint h, gint lw,
    const colour * col)
{
  fill (f, x, y, x + w, y + lw, col);
  fill (f, x, y + h - lw, x + w, y + h, col);
  fill (f, x, y, x + lw, y + h, col);
  fill (f, x + w - lw, y, x + w, y + h, col);
}

static void
draw_number (GstVideoFrame * f, gint x, gint y, guint n, gint scale,
    const colour * col)
{
  gchar text[16];
  g_snprintf (text, sizeof text, "%u", n);
  for (gint i = 0; text[i]; i++) {
    const guint8 *glyph = digits[text[i] - '0'];
    for (gint r = 0; r < 5; r++)
      for (gint c = 0; c < 3; c++)
        if (glyph[r] & (4 >> c))
          fill (f, x + (i * 4 + c) * scale, y + r * scale,
              x + (i * 4 + c + 1) * scale, y + (r + 1) * scale, col);
  }
}

static void
draw_cross (GstVideoFrame * f, gint x, gint y, const colour * col)
{
  for (gint d = -2; d <= 2; d++) {
    put (f, x + d, y, col);
    put (f, x, y + d, col);
  }
}

static trail *
trail_for (GstCornerTrackOverlay * self, gint id)
{
  trail *t = g_hash_table_lookup (self->trails, GINT_TO_POINTER (id));
  if (t == NULL) {
    t = g_new0 (trail, 1);
    t->points = g_array_new (FALSE, FALSE, sizeof (point));
    g_hash_table_insert (self->trails, GINT_TO_POINTER (id), t);
  }
  return t;
}

static void
trail_free (gpointer data)
{
  trail *t = data;
  g_array_free (t->points, TRUE);
  g_free (t);
}

static gboolean
trail_stale (gpointer key, gpointer value, gpointer user_data)
{
  const trail *t = value;
  return t->seen != *(const guint64 *) user_data;
}

static void
draw_corners (GstVideoFrame * f, const GstStructure * s, const colour * col)
{
  const GValue *corners = gst_structure_get_value (s, "corners");
  if (corners == NULL || !GST_VALUE_HOLDS_ARRAY (corners))
    return;
  for (guint i = 0; i < gst_value_array_get_size (corners); i++) {
    const GValue *pt = gst_value_array_get_value (corners, i);
    if (!GST_VALUE_HOLDS_ARRAY (pt) || gst_value_array_get_size (pt) != 2)
      continue;
    gdouble x = g_value_get_double (gst_value_array_get_value (pt, 0));
    gdouble y = g_value_get_double (gst_value_array_get_value (pt, 1));
    draw_cross (f, (gint) lround (x), (gint) lround (y), col);
  }
}

static GstFlowReturn
gst_corner_track_overlay_transform_frame_ip (GstVideoFilter * filter,
    GstVideoFrame * f)
{
  GstCornerTrackOverlay *self = GST_CORNER_TRACK_OVERLAY (filter);
  GST_OBJECT_LOCK (self);
  gint lw = self->line_width, trail_length = self->trail_length;
  gboolean corners = self->draw_corners;
  GQuark type = self->roi_type;
  GST_OBJECT_UNLOCK (self);

  self->frame++;
  gint scale = MAX (1, GST_VIDEO_FRAME_HEIGHT (f) / 240);
  gpointer state = NULL;
  GstMeta *m;
  gint index = 0;
  while ((m = gst_buffer_iterate_meta_filtered (f->buffer, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) m;
    if (type != 0 && roi->roi_type != type)
      continue;
    /* Meta without an id still gets a colour of its own. */
    gint id = roi->id != 0 ? roi->id : -(++index);
    colour col = colour_for (f, id);
    /* Any element may write the meta: its box is clipped before drawing. */
    ct_box box = { roi->x, roi->y, roi->w, roi->h };
    ct_rect r;
    if (!ct_box_to_rect (&box, GST_VIDEO_FRAME_WIDTH (f),
            GST_VIDEO_FRAME_HEIGHT (f), &r))
      continue;
    draw_box (f, r.x, r.y, r.w, r.h, lw, &col);
    if (roi->id > 0)
      draw_number (f, r.x + lw + 1, r.y + lw + 1, (guint) roi->id, scale,
          &col);
    GstStructure *s = gst_video_region_of_interest_meta_get_param (roi,
        "cornertrack");
    if (s == NULL)
      continue;
    if (corners)
      draw_corners (f, s, &col);
    if (trail_length <= 0)
      continue;
    trail *t = trail_for (self, id);
    point p = { r.x + r.w / 2.0f, r.y + r.h / 2.0f };
    g_array_append_val (t->points, p);
    if (t->points->len > (guint) trail_length)
      g_array_remove_range (t->points, 0, t->points->len - trail_length);
    t->seen = self->frame;
    for (guint i = 0; i < t->points->len; i++) {
      const point *q = &g_array_index (t->points, point, i);
      fill (f, (gint) q->x - 1, (gint) q->y - 1, (gint) q->x + 1,
          (gint) q->y + 1, &col);
    }
  }
  /* Ids that vanished take their trails with them. */
  g_hash_table_foreach_remove (self->trails, trail_stale, &self->frame);
  return GST_FLOW_OK;
}

static gboolean
gst_corner_track_overlay_sink_event (GstBaseTransform * trans,
    GstEvent * event)
{
  GstCornerTrackOverlay *self = GST_CORNER_TRACK_OVERLAY (trans);
  if (GST_EVENT_TYPE (event) == GST_EVENT_FLUSH_STOP)
    g_hash_table_remove_all (self->trails);
  return GST_BASE_TRANSFORM_CLASS (parent_class)->sink_event (trans, event);
}

static void
gst_corner_track_overlay_set_property (GObject * object, guint prop_id,
    const GValue * value, GParamSpec * pspec)
{
  GstCornerTrackOverlay *self = GST_CORNER_TRACK_OVERLAY (object);
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      self->line_width = g_value_get_int (value);
      break;
    case PROP_TRAIL_LENGTH:
      self->trail_length = g_value_get_int (value);
      break;
    case PROP_DRAW_CORNERS:
      self->draw_corners = g_value_get_boolean (value);
      break;
    case PROP_ROI_TYPE:
    {
      const gchar *type = g_value_get_string (value);
      self->roi_type = type && type[0] ? g_quark_from_string (type) : 0;
    }
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_overlay_get_property (GObject * object, guint prop_id,
    GValue * value, GParamSpec * pspec)
{
  GstCornerTrackOverlay *self = GST_CORNER_TRACK_OVERLAY (object);
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LINE_WIDTH:
      g_value_set_int (value, self->line_width);
      break;
    case PROP_TRAIL_LENGTH:
      g_value_set_int (value, self->trail_length);
      break;
    case PROP_DRAW_CORNERS:
      g_value_set_boolean (value, self->draw_corners);
      break;
    case PROP_ROI_TYPE:
      g_value_set_string (value, self->roi_type
          ? g_quark_to_string (self->roi_type) : "");
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_overlay_finalize (GObject * object)
{
  GstCornerTrackOverlay *self = GST_CORNER_TRACK_OVERLAY (object);
  g_hash_table_unref (self->trails);
  G_OBJECT_CLASS (parent_class)->finalize (object);
}

static void
gst_corner_track_overlay_class_init (GstCornerTrackOverlayClass * klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);

  gobject_class->set_property = gst_corner_track_overlay_set_property;
  gobject_class->get_property = gst_corner_track_overlay_get_property;
  gobject_class->finalize = gst_corner_track_overlay_finalize;

  /**
   * GstCornerTrackOverlay:line-width:
   *
   * Width of the box outline, pixels.
   */
  g_object_class_install_property (gobject_class, PROP_LINE_WIDTH,
      g_param_spec_int ("line-width", "Line width",
          "Box outline width in pixels", 1, 16, DEFAULT_LINE_WIDTH,
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrackOverlay:trail-length:
   *
   * Past box centres drawn behind each cornertrack track; 0: no trail.
   */
  g_object_class_install_property (gobject_class, PROP_TRAIL_LENGTH,
      g_param_spec_int ("trail-length", "Trail length",
          "Past centres drawn behind each track (0: none)", 0, 1000,
          DEFAULT_TRAIL_LENGTH, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrackOverlay:draw-corners:
   *
   * Draw the corners of cornertrack tracks.
   */
  g_object_class_install_property (gobject_class, PROP_DRAW_CORNERS,
      g_param_spec_boolean ("draw-corners", "Draw corners",
          "Draw a cross on each corner of cornertrack tracks",
          DEFAULT_DRAW_CORNERS, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));

  /**
   * GstCornerTrackOverlay:roi-type:
   *
   * Draw only the region-of-interest meta of this type, e.g. `object` for
   * cornertrack's tracks and not the `motion` detections they came from.
   * Empty: every type.
   */
  g_object_class_install_property (gobject_class, PROP_ROI_TYPE,
      g_param_spec_string ("roi-type", "ROI type",
          "Draw only region-of-interest meta of this type (empty: all)", "",
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));

  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);
  gst_element_class_set_static_metadata (element_class,
      "Region of interest overlay", "Filter/Effect/Video",
      "Draws region-of-interest meta: boxes, ids, corners and trails",
      "cornertrack developers");

  trans_class->sink_event =
      GST_DEBUG_FUNCPTR (gst_corner_track_overlay_sink_event);
  filter_class->transform_frame_ip =
      GST_DEBUG_FUNCPTR (gst_corner_track_overlay_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_corner_track_overlay_debug,
      "cornertrackoverlay", 0, "region-of-interest overlay");
}

static void
gst_corner_track_overlay_init (GstCornerTrackOverlay * self)
{
  self->line_width = DEFAULT_LINE_WIDTH;
  self->trail_length = DEFAULT_TRAIL_LENGTH;
  self->draw_corners = DEFAULT_DRAW_CORNERS;
  self->trails = g_hash_table_new_full (NULL, NULL, NULL, trail_free);
}
