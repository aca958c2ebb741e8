/* GStreamer
 * cornertrackdetect: moving objects in front of a static camera
 *
 * This library is free software; you can redistribute it and/or modify it
 * under the terms of the GNU Library General Public License as published by
 * the Free Software Foundation; either version 2 of the License, or (at your
 * option) any later version.
 */

/**
 * SECTION:element-cornertrackdetect
 * @title: cornertrackdetect
 * @see_also: cornertrack, cornertrackoverlay
 *
 * Finds the objects that move in front of a static camera and writes one
 * #GstVideoRegionOfInterestMeta per object on the buffer, of type
 * #GstCornerTrackDetect:roi-type, largest first. The picture passes
 * unchanged.
 *
 * The background is OpenCV's Gaussian mixture (MOG2, Zivkovic 2004) of the
 * frame's colour (of its luma for GRAY8), reduced by
 * #GstCornerTrackDetect:downscale: pixels it cannot explain are foreground,
 * those it marks as shadow are dropped, the mask is opened (speckle) and
 * closed (the parts of one walker), and its connected components are kept when their area lies
 * between #GstCornerTrackDetect:min-area and #GstCornerTrackDetect:max-area
 * and they fill at least #GstCornerTrackDetect:min-fill of their box. A
 * component that holds objects side by side is cut between them
 * (#GstCornerTrackDetect:split-valley); pieces stacked one above another
 * are merged first (#GstCornerTrackDetect:stack-gap). The
 * model learns for about #GstCornerTrackDetect:history frames before an
 * object that stops becomes background. A moving camera moves the whole
 * background: use `cornertrack auto-init` there instead.
 *
 * Every buffer it runs on (every one, or every
 * #GstCornerTrackDetect:interval-th) also carries a #GstCustomMeta named
 * `GstCornerTrackDetectorMeta` (`roi-type`, `objects`), even when it found
 * nothing, so that `cornertrack detections` counts a frame without objects
 * as one where every track was missed, and not as one the detector skipped.
 *
 * Each buffer's objects are also posted, with #GstCornerTrackDetect:post-messages,
 * as a `cornertrackdetect` element message: `boxes` (a string of
 * `x,y,w,h` joined by `;`) and `timestamp`.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 filesrc location=walkers.avi ! decodebin ! videoconvert ! \
 *     cornertrackdetect ! cornertrackoverlay ! videoconvert ! autovideosink
 * ]|
 */

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "gstcornertrackdetect.h"

#include "ct-box.h"
#include "ct-detect.h"
#include "ct-tracker.h"
#include "gstcornertrackformats.h"
#include "gstcornertrackmeta.h"

GST_DEBUG_CATEGORY_STATIC (gst_corner_track_detect_debug);
#define GST_CAT_DEFAULT gst_corner_track_detect_debug

#define DEFAULT_ROI_TYPE "motion"

enum
{
  PROP_0,
  PROP_HISTORY,
  PROP_VAR_THRESHOLD,
  PROP_LEARNING_RATE,
  PROP_DETECT_SHADOWS,
  PROP_MIN_AREA,
  PROP_MAX_AREA,
  PROP_MIN_FILL,
  PROP_DOWNSCALE,
  PROP_SPLIT_VALLEY,
  PROP_STACK_GAP,
  PROP_ROI_TYPE,
  PROP_POST_MESSAGES,
  PROP_INTERVAL,
  PROP_STATS,
};

#define DEFAULT_INTERVAL 1

struct _GstCornerTrackDetect
{
  GstVideoFilter parent;

  /* Settings, under the object lock. */
  ct_detect_params params;
  GQuark roi_type;      /* interned once, read every frame */
  gboolean post_messages;
  guint interval;

  /* Streaming thread only. */
  ct_detector *detector;
  ct_format format;
  guint64 n_buffers;    /* since start or the last flush */

  /* Counters since start, written by the streaming thread under the object
   * lock, read by the stats property. */
  guint64 frames, detected, busy_ns;
};

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_CORNER_TRACK_CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_CORNER_TRACK_CAPS));

#define gst_corner_track_detect_parent_class parent_class
G_DEFINE_TYPE (GstCornerTrackDetect, gst_corner_track_detect,
    GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (cornertrackdetect, "cornertrackdetect",
    GST_RANK_NONE, GST_TYPE_CORNER_TRACK_DETECT);

static gboolean
gst_corner_track_detect_set_info (GstVideoFilter * filter, GstCaps * in,
    GstVideoInfo * in_info, GstCaps * out, GstVideoInfo * out_info)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (filter);
  if (!gst_corner_track_format (GST_VIDEO_INFO_FORMAT (in_info),
          &self->format)) {
    GST_ELEMENT_ERROR (self, STREAM, FORMAT, ("Unsupported video format %s",
            gst_video_format_to_string (GST_VIDEO_INFO_FORMAT (in_info))),
        (NULL));
    return FALSE;
  }
  /* A new size starts a new background in the library. */
  return TRUE;
}

static gboolean
gst_corner_track_detect_start (GstBaseTransform * trans)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (trans);
  GST_OBJECT_LOCK (self);
  ct_detect_params p = self->params;
  GST_OBJECT_UNLOCK (self);
  ct_error err;
  if (ct_detector_new (&p, &self->detector, &err) != CT_OK) {
    GST_ELEMENT_ERROR (self, LIBRARY, INIT, ("Could not start the detector"),
        ("%s", err.message));
    return FALSE;
  }
  self->n_buffers = 0;
  GST_OBJECT_LOCK (self);
  self->frames = self->detected = self->busy_ns = 0;
  GST_OBJECT_UNLOCK (self);
  return TRUE;
}

static gboolean
gst_corner_track_detect_stop (GstBaseTransform * trans)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (trans);
  g_clear_pointer (&self->detector, ct_detector_free);
  return TRUE;
}

static gboolean
gst_corner_track_detect_sink_event (GstBaseTransform * trans,
    GstEvent * event)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (trans);
  /* After a seek the old background no longer fits the picture. */
  if (GST_EVENT_TYPE (event) == GST_EVENT_FLUSH_STOP && self->detector) {
    ct_detector_reset (self->detector);
    self->n_buffers = 0;
  }
  return GST_BASE_TRANSFORM_CLASS (parent_class)->sink_event (trans, event);
}

static void
post_boxes (GstCornerTrackDetect * self, GstBuffer * buf,
    const ct_detection * o, int n)
{
  GString *boxes = g_string_new (NULL);
  for (int i = 0; i < n; i++)
    g_string_append_printf (boxes, "%s%.0f,%.0f,%.0f,%.0f", i ? ";" : "",
        o[i].box.x, o[i].box.y, o[i].box.w, o[i].box.h);
  GstStructure *s = gst_structure_new ("cornertrackdetect",
      "boxes", G_TYPE_STRING, boxes->str,
      "timestamp", G_TYPE_UINT64, GST_BUFFER_PTS (buf), NULL);
  g_string_free (boxes, TRUE);
  gst_element_post_message (GST_ELEMENT (self),
      gst_message_new_element (GST_OBJECT (self), s));
}

static GstFlowReturn
gst_corner_track_detect_transform_frame_ip (GstVideoFilter * filter,
    GstVideoFrame * vf)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (filter);
  GST_OBJECT_LOCK (self);
  ct_detect_params p = self->params;
  GQuark type = self->roi_type;
  gboolean post = self->post_messages;
  guint interval = self->interval;
  self->frames++;
  GST_OBJECT_UNLOCK (self);

  /* A buffer it skips carries no meta at all, which cornertrack tracks by
   * its corners alone. */
  if (self->n_buffers++ % interval != 0)
    return GST_FLOW_OK;

  gint64 t0 = g_get_monotonic_time ();
  ct_error err;
  ct_frame f = gst_corner_track_frame_view (vf, self->format);
  if (ct_detector_set_params (self->detector, &p, &err) != CT_OK
      || ct_detector_process (self->detector, &f, &err) != CT_OK) {
    GST_ELEMENT_ERROR (self, LIBRARY, FAILED, ("Motion detection failed"),
        ("%s", err.message));
    return GST_FLOW_ERROR;
  }
  int n;
  const ct_detection *o = ct_detector_objects (self->detector, &n);
  for (int i = 0; i < n; i++) {
    ct_rect r;
    if (!ct_box_to_rect (&o[i].box, f.width, f.height, &r))
      continue;
    gst_buffer_add_video_region_of_interest_meta_id (vf->buffer, type, r.x,
        r.y, r.w, r.h);
  }
  gst_corner_track_add_detector_meta (vf->buffer, type, (guint) n);
  GST_LOG_OBJECT (self, "%d objects", n);
  GST_OBJECT_LOCK (self);
  self->detected++;
  self->busy_ns += (guint64) (g_get_monotonic_time () - t0) * 1000;
  GST_OBJECT_UNLOCK (self);
  if (post)
    post_boxes (self, vf->buffer, o, n);
  return GST_FLOW_OK;
}

static void
gst_corner_track_detect_set_property (GObject * object, guint prop_id,
    const GValue * value, GParamSpec * pspec)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (object);
  GST_OBJECT_LOCK (self);
  ct_detect_params *p = &self->params;
  switch (prop_id) {
    case PROP_HISTORY:
      p->history = g_value_get_int (value);
      break;
    case PROP_VAR_THRESHOLD:
      p->var_threshold = g_value_get_double (value);
      break;
    case PROP_LEARNING_RATE:
      p->learning_rate = g_value_get_double (value);
      /* Below 0 means MOG2's own schedule, which the library spells -1. */
      if (p->learning_rate < 0.0)
        p->learning_rate = -1.0;
      break;
    case PROP_DETECT_SHADOWS:
      p->detect_shadows = g_value_get_boolean (value);
      break;
    case PROP_MIN_AREA:
      p->min_area = g_value_get_int (value);
      break;
    case PROP_MAX_AREA:
      p->max_area = g_value_get_int (value);
      break;
    case PROP_MIN_FILL:
      p->min_fill = g_value_get_double (value);
      break;
    case PROP_DOWNSCALE:
      p->downscale = g_value_get_int (value);
      break;
    case PROP_SPLIT_VALLEY:
      p->split_valley = g_value_get_double (value);
      break;
    case PROP_STACK_GAP:
      p->stack_gap = g_value_get_double (value);
      break;
    case PROP_ROI_TYPE:
    {
      const gchar *type = g_value_get_string (value);
      self->roi_type = g_quark_from_string (type && type[0] ? type
          : DEFAULT_ROI_TYPE);
    }
      break;
    case PROP_POST_MESSAGES:
      self->post_messages = g_value_get_boolean (value);
      break;
    case PROP_INTERVAL:
      self->interval = g_value_get_uint (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  /* max-area below min-area would stop every frame; the pair is kept in
   * order by moving the other bound, as the last one set is the intent. */
  if (prop_id == PROP_MIN_AREA && p->max_area < p->min_area)
    p->max_area = p->min_area;
  if (prop_id == PROP_MAX_AREA && p->min_area > p->max_area)
    p->min_area = p->max_area;
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_detect_get_property (GObject * object, guint prop_id,
    GValue * value, GParamSpec * pspec)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (object);
  GST_OBJECT_LOCK (self);
  const ct_detect_params *p = &self->params;
  switch (prop_id) {
    case PROP_HISTORY:
      g_value_set_int (value, p->history);
      break;
    case PROP_VAR_THRESHOLD:
      g_value_set_double (value, p->var_threshold);
      break;
    case PROP_LEARNING_RATE:
      g_value_set_double (value, p->learning_rate);
      break;
    case PROP_DETECT_SHADOWS:
      g_value_set_boolean (value, p->detect_shadows);
      break;
    case PROP_MIN_AREA:
      g_value_set_int (value, p->min_area);
      break;
    case PROP_MAX_AREA:
      g_value_set_int (value, p->max_area);
      break;
    case PROP_MIN_FILL:
      g_value_set_double (value, p->min_fill);
      break;
    case PROP_DOWNSCALE:
      g_value_set_int (value, p->downscale);
      break;
    case PROP_SPLIT_VALLEY:
      g_value_set_double (value, p->split_valley);
      break;
    case PROP_STACK_GAP:
      g_value_set_double (value, p->stack_gap);
      break;
    case PROP_ROI_TYPE:
      g_value_set_string (value, g_quark_to_string (self->roi_type));
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean (value, self->post_messages);
      break;
    case PROP_INTERVAL:
      g_value_set_uint (value, self->interval);
      break;
    case PROP_STATS:
      g_value_take_boxed (value, gst_structure_new ("cornertrackdetect-stats",
              "frames", G_TYPE_UINT64, self->frames,
              "detected-frames", G_TYPE_UINT64, self->detected,
              "process-time", G_TYPE_UINT64, self->busy_ns, NULL));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_detect_finalize (GObject * object)
{
  GstCornerTrackDetect *self = GST_CORNER_TRACK_DETECT (object);
  ct_detector_free (self->detector);
  G_OBJECT_CLASS (parent_class)->finalize (object);
}

#define DETECT_FLAGS \
    (G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING)

static void
gst_corner_track_detect_class_init (GstCornerTrackDetectClass * klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  ct_detect_params def;
  ct_detect_params_init (&def);

  gobject_class->set_property = gst_corner_track_detect_set_property;
  gobject_class->get_property = gst_corner_track_detect_get_property;
  gobject_class->finalize = gst_corner_track_detect_finalize;

  /**
   * GstCornerTrackDetect:history:
   *
   * Frames the background model spans; changing it while playing starts a
   * new model.
   */
  g_object_class_install_property (gobject_class, PROP_HISTORY,
      g_param_spec_int ("history", "History",
          "Frames the background model spans (a change restarts it)", 1,
          100000, def.history, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:var-threshold:
   *
   * Squared Mahalanobis distance from the background above which a pixel
   * is foreground: lower finds fainter objects and more noise. Changing it
   * while playing starts a new model.
   */
  g_object_class_install_property (gobject_class, PROP_VAR_THRESHOLD,
      g_param_spec_double ("var-threshold", "Variance threshold",
          "Squared distance from the background for foreground "
          "(a change restarts the model)", 1e-3, 10000.0, def.var_threshold,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:learning-rate:
   *
   * How fast the background follows the picture, 0 to 1; negative (the
   * default) takes MOG2's own schedule: 1 / (2 n) on the n-th frame, until
   * that falls to 1 / #GstCornerTrackDetect:history. The fast start clears
   * the ghosts of what moved in the first frames; the price is that an
   * object that stands still joins the background after about 0.1 / rate
   * frames (MOG2's background ratio is 0.9), 50 frames once the rate is
   * 1 / 500.
   */
  g_object_class_install_property (gobject_class, PROP_LEARNING_RATE,
      g_param_spec_double ("learning-rate", "Learning rate",
          "How fast the background follows the picture; negative: "
          "MOG2's own, 1 / (2 x frames) down to 1 / history", -1.0, 1.0,
          def.learning_rate, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:detect-shadows:
   *
   * Drop the pixels the model takes for shadows (darker background of the
   * same colour) from the objects. Changing it while playing starts a new
   * model.
   */
  g_object_class_install_property (gobject_class, PROP_DETECT_SHADOWS,
      g_param_spec_boolean ("detect-shadows", "Detect shadows",
          "Leave shadows out of the objects (a change restarts the model)",
          def.detect_shadows, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:min-area:
   *
   * Smallest object, in foreground pixels; setting it above
   * #GstCornerTrackDetect:max-area raises that too.
   */
  g_object_class_install_property (gobject_class, PROP_MIN_AREA,
      g_param_spec_int ("min-area", "Minimum area",
          "Smallest object, foreground pixels", 1, 1 << 30, def.min_area,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:max-area:
   *
   * Largest object, in foreground pixels; setting it below
   * #GstCornerTrackDetect:min-area lowers that too.
   */
  g_object_class_install_property (gobject_class, PROP_MAX_AREA,
      g_param_spec_int ("max-area", "Maximum area",
          "Largest object, foreground pixels", 1, 1 << 30, def.max_area,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:min-fill:
   *
   * Share of its box an object's foreground must fill: thin diagonal
   * streaks (a swaying cable, a rain streak) fill little of theirs.
   */
  g_object_class_install_property (gobject_class, PROP_MIN_FILL,
      g_param_spec_double ("min-fill", "Minimum fill",
          "Share of its box an object must fill", 0.0, 1.0, def.min_fill,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:downscale:
   *
   * The background model runs on the frame reduced this many times on each
   * axis (an area average), for speed: 2 costs a quarter of 1, and on PETS
   * 2009 the tracks it starts score 0.04 MOTA less (docs/evaluation.md).
   * Areas and boxes stay in the frame's pixels. A change starts a new
   * model.
   */
  g_object_class_install_property (gobject_class, PROP_DOWNSCALE,
      g_param_spec_int ("downscale", "Downscale",
          "Times the frame is reduced on each axis for the model", 1, 8,
          def.downscale, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:split-valley:
   *
   * People who walk side by side make one blob. Its column profile (the
   * foreground pixels of each column) has a peak per person; the blob is
   * cut at the deepest column where the profile falls below this share of
   * the lower peak beside it, and each piece again (W4, Haritaoglu et al.
   * 2000). 0 keeps every blob whole; a car's profile has no valley to cut.
   */
  g_object_class_install_property (gobject_class, PROP_SPLIT_VALLEY,
      g_param_spec_double ("split-valley", "Split valley",
          "Share of the lower peak below which a blob's column profile is cut "
          "between objects side by side; 0: never", 0.0, 1.0,
          def.split_valley, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:stack-gap:
   *
   * A walker whose shirt matches the background comes out as pieces one
   * above another (a head, the legs). Two pieces whose columns overlap by
   * half the narrower one's width, and whose rows lie less than this many
   * times the shorter one's height apart, are merged into one object before
   * the split, unless the two stacks they join are together half again as
   * tall as an object standing where they stand: a near walker just below a
   * far one stays apart. That height is a line in the foot's row (the ground
   * plane), fitted to the objects found lately, used once it explains 90% of
   * their heights' variance. 0 merges nothing. The tracks started go from
   * MOTA 0.426 to 0.500 on PETS 2009 and from -1.145 to -0.073 on
   * ADL-Rundle-6 (docs/parameters.md, "Pieces stacked one above another").
   */
  g_object_class_install_property (gobject_class, PROP_STACK_GAP,
      g_param_spec_double ("stack-gap", "Stack gap",
          "Pieces one above another less than this many times the shorter "
          "one's height apart are merged into one object, unless too tall "
          "for one object there; 0: never",
          0.0, 10.0, def.stack_gap, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:roi-type:
   *
   * The type of the region-of-interest meta written, the name
   * `cornertrack detections=` reads.
   */
  g_object_class_install_property (gobject_class, PROP_ROI_TYPE,
      g_param_spec_string ("roi-type", "ROI type",
          "Type of the region-of-interest meta written", DEFAULT_ROI_TYPE,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:post-messages:
   *
   * Post a `cornertrackdetect` element message with each buffer's boxes.
   */
  g_object_class_install_property (gobject_class, PROP_POST_MESSAGES,
      g_param_spec_boolean ("post-messages", "Post messages",
          "Post the boxes of every buffer as an element message", FALSE,
          DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:interval:
   *
   * Run on the first buffer and then on every n-th one only, for speed:
   * the buffers between pass unchanged and carry no meta, and
   * `cornertrack detections` follows its tracks through them by their
   * corners. The model then learns only from the buffers it runs on, so
   * #GstCornerTrackDetect:history counts those.
   */
  g_object_class_install_property (gobject_class, PROP_INTERVAL,
      g_param_spec_uint ("interval", "Interval",
          "Run on every n-th buffer only; the others pass without meta", 1,
          1000, DEFAULT_INTERVAL, DETECT_FLAGS));
  /**
   * GstCornerTrackDetect:stats:
   *
   * Counters since start: `frames` (buffers seen), `detected-frames` (the
   * buffers it ran on, every #GstCornerTrackDetect:interval-th) and
   * `process-time` (nanoseconds spent detecting them and writing their
   * meta), so that an application can weigh the detector's share of a
   * pipeline's time beside `cornertrack`'s own `stats`.
   */
  g_object_class_install_property (gobject_class, PROP_STATS,
      g_param_spec_boxed ("stats", "Statistics",
          "Frames and processing time since start", GST_TYPE_STRUCTURE,
          G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));

  gst_element_class_set_static_metadata (element_class,
      "Motion detector", "Filter/Analyzer/Video",
      "Finds moving objects in front of a static camera and writes them "
      "as region-of-interest metadata", "cornertrack developers");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  trans_class->start = GST_DEBUG_FUNCPTR (gst_corner_track_detect_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_corner_track_detect_stop);
  trans_class->sink_event =
      GST_DEBUG_FUNCPTR (gst_corner_track_detect_sink_event);
  filter_class->set_info = GST_DEBUG_FUNCPTR (gst_corner_track_detect_set_info);
  filter_class->transform_frame_ip =
      GST_DEBUG_FUNCPTR (gst_corner_track_detect_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_corner_track_detect_debug, "cornertrackdetect",
      0, "cornertrack motion detector");
}

static void
gst_corner_track_detect_init (GstCornerTrackDetect * self)
{
  ct_detect_params_init (&self->params);
  self->roi_type = g_quark_from_static_string (DEFAULT_ROI_TYPE);
  self->interval = DEFAULT_INTERVAL;
}
