/* GStreamer
 * cornertrack: multi-target tracking with a corner-based particle filter
 *
 * This library is free software; you can redistribute it and/or modify it
 * under the terms of the GNU Library General Public License as published by
 * the Free Software Foundation; either version 2 of the License, or (at your
 * option) any later version.
 */

/**
 * SECTION:element-cornertrack
 * @title: cornertrack
 * @see_also: cornertrackoverlay
 *
 * Follows objects through a video with the corner-based particle filter of
 * Dore, Beoldo and Regazzoni ("Multitarget Tracking with a Corner-based
 * Particle Filter"): each target is a set of KLT corners sampled by a
 * particle filter, and all targets share one KLT pass per frame. Pixels pass
 * through untouched; every buffer leaves with one
 * #GstVideoRegionOfInterestMeta per live track.
 *
 * Beyond the paper, and measured on real video in the project's
 * docs/evaluation.md: the box is also sought by mean shift towards its first
 * colour (#GstCornerTrack:colour-search), of two tracks that converge on one
 * object the worse is lost (#GstCornerTrack:duplicate-iou), and the corners'
 * scale change is damped (#GstCornerTrack:scale-gain); where the first boxes
 * show a ground plane, published boxes take its perspective size
 * (#GstCornerTrack:perspective). `colour-search=off duplicate-iou=1
 * scale-gain=1 perspective=false` comes closest to the paper's filter alone.
 *
 * Targets start from boxes: the #GstCornerTrack:targets property at start,
 * the #GstCornerTrack::add-target action signal at any time, or a
 * detector's upstream region-of-interest meta of the type
 * #GstCornerTrack:detections names (`cornertrackdetect` or `facedetect`
 * upstream drives the tracker, and corrects it).
 * A track runs until it is lost for #GstCornerTrack:lost-timeout frames,
 * then #GstCornerTrack::target-dropped announces it; a track alone in the
 * element is kept, reported lost, until it is found again.
 *
 * A box must be 1x1 px at least, within +-2^24 px, and overlap the frame
 * (a box given before the first caps is checked when they arrive). Boxes
 * refused are reported in one warning for each start, signal or frame.
 * Properties marked "applies at start" are refused, with a warning, once
 * the element has left READY.
 *
 * Frames are RGB-family, I420, NV12, YUY2 (a webcam's, read as it comes)
 * or GRAY8 (grayscale and infrared cameras: the colour cue then sees grey),
 * 8 to 32768 px a side.
 *
 * ## The meta
 * Each #GstVideoRegionOfInterestMeta has `roi_type` from
 * #GstCornerTrack:roi-type, the box clipped to the frame, and `id` set to
 * the track id (elements that copy the meta, such as videoscale, keep `id`
 * but drop the params). Its params are:
 *
 * * `cornertrack`: `id` (G_TYPE_UINT), `state` (G_TYPE_STRING: "tracking",
 *   "occluded" or "lost"), `confidence` (G_TYPE_DOUBLE, 0 to 1), `age`
 *   (G_TYPE_INT, frames since the track started), `since-confident`
 *   (G_TYPE_INT), `x`, `y`, `w`, `h` (G_TYPE_DOUBLE, the unclipped box),
 *   `corners` (GstValueArray of GstValueArray pairs of doubles, x then y),
 *   `corner-modes` (GstValueArray of strings: "klt", "ar2", "reassociated"
 *   or "occluded", which branch of the paper's eq. 5 moved each corner).
 * * `object_id`: `id` (G_TYPE_INT), the convention DL Streamer uses.
 *
 * ## The messages
 * With #GstCornerTrack:post-messages, an element message named `cornertrack`
 * is posted for every frame, with the fields:
 *
 * * `timestamp` (G_TYPE_UINT64): the buffer's presentation time stamp.
 * * `stream-time` (G_TYPE_UINT64): its stream time.
 * * `running-time` (G_TYPE_UINT64): its running time.
 * * `duration` (G_TYPE_UINT64): its duration.
 * * `tracks` (GstValueArray of GstStructure `track`): for each live track
 *   `id` (G_TYPE_UINT), `x`, `y`, `w`, `h` (G_TYPE_UINT, the clipped box),
 *   `state` (G_TYPE_STRING) and `confidence` (G_TYPE_DOUBLE).
 *
 * and a `cornertrack-dropped` element message with `id` (G_TYPE_UINT) when a
 * track is dropped.
 *
 * ## Discontinuities and resolution changes
 * A flush, a new segment (a seek), a discontinuous buffer or EOS makes the
 * next frame start afresh: features are detected again and every target is
 * re-initialised inside its last box, instead of being tracked across the
 * jump. A change of resolution scales every target's box to the new size and
 * re-initialises it there.
 *
 * ## Example launch lines
 * |[
 * gst-launch-1.0 filesrc location=vtest.avi ! decodebin ! videoconvert ! \
 *     cornertrack targets="440,150,40,110;600,190,40,100" ! \
 *     cornertrackoverlay ! videoconvert ! autovideosink
 * ]| Tracks two people from their first boxes and draws them.
 * |[
 * gst-launch-1.0 -m videotestsrc is-live=true pattern=ball ! \
 *     cornertrack post-messages=true targets="140,100,40,40" ! fakesink
 * ]| Prints a `cornertrack` message a frame.
 */

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "gstcornertrack.h"

#include <math.h>

#include "cornertrack.h"
#include "gstcornertrackboxes.h"
#include "gstcornertrackformats.h"
#include "gstcornertrackmeta.h"

GST_DEBUG_CATEGORY_STATIC (gst_corner_track_debug);
#define GST_CAT_DEFAULT gst_corner_track_debug

/* The tracker's own defaults come from ct_params_init(), the one place they
 * are documented; these are the element's. */
#define DEFAULT_SEED 1
#define DEFAULT_TARGETS NULL
#define DEFAULT_ROI_TYPE "object"
#define DEFAULT_POST_MESSAGES FALSE
#define DEFAULT_DETECTIONS NULL

enum
{
  PROP_0,
  PROP_N_CORNERS,
  PROP_N_PARTICLES,
  PROP_ALPHA,
  PROP_SIGMA,
  PROP_TRA,
  PROP_PATCH_RADIUS,
  PROP_RESAMPLE_THRESHOLD,
  PROP_PROPOSAL_CORRECTION,
  PROP_SEED,
  PROP_MAX_TARGETS,
  PROP_LOST_TIMEOUT,
  PROP_MAX_FEATURES,
  PROP_COLOUR_SEARCH,
  PROP_COLOUR_MODEL,
  PROP_COLOUR_HOLD,
  PROP_MODEL_UPDATE,
  PROP_SCALE_GAIN,
  PROP_PERSPECTIVE,
  PROP_DUPLICATE_IOU,
  PROP_N_THREADS,
  PROP_CAMERA_MOTION,
  PROP_KEYPOINT_RECOVERY,
  PROP_TARGETS,
  PROP_ROI_TYPE,
  PROP_POST_MESSAGES,
  PROP_INIT_FROM_META,
  PROP_DETECTIONS,
  PROP_PROBATION,
  PROP_DETECTION_IOU,
  PROP_DETECTION_GAIN,
  PROP_REID_TIMEOUT,
  PROP_AUTO_INIT,
  PROP_STATS,
};

enum
{
  SIGNAL_ADD_TARGET,
  SIGNAL_REMOVE_TARGET,
  SIGNAL_CLEAR,
  SIGNAL_TARGET_DROPPED,
  N_SIGNALS
};

static guint signals[N_SIGNALS];

struct _GstCornerTrack
{
  GstVideoFilter parent;

  /* Settings, under the object lock. */
  ct_params params;
  guint64 seed;
  gchar *targets;
  GQuark roi_type;         /* the roi-type property, interned */
  gboolean post_messages;
  GQuark detection_type;   /* the detections property, interned; 0: off */

  /* Stream state, under lock: the tracker runs in the streaming thread and
   * the action signals come from any thread. */
  GMutex lock;
  ct_rng rng;
  ct_tracker *tracker;
  GArray *initial;          /* boxes of `targets`, added at the first caps */
  GArray *detections;       /* ct_box: this buffer's upstream meta */
  GArray *pending;          /* pending_box: added since the last frame; they
                             * start at the next one, and those added before
                             * the first caps are checked against the frame
                             * then */
  guint refused;            /* boxes refused since the last report */
  gchar *first_refusal;     /* why the first of them was */
  gboolean restart;
  gint width, height;
  ct_format format;
  guint8 *gray;
  guint64 frames, busy_ns, klt_ns, filter_ns;
};

typedef struct
{
  guint id;
  ct_box box;
} pending_box;

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_CORNER_TRACK_CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (GST_CORNER_TRACK_CAPS));

#define gst_corner_track_parent_class parent_class
G_DEFINE_TYPE (GstCornerTrack, gst_corner_track, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (cornertrack, "cornertrack", GST_RANK_NONE,
    GST_TYPE_CORNER_TRACK);

/* Notes a refused box under self->lock; the bus hears of it later, from
 * report_refusals(), outside every lock: a bus handler may call back into
 * the element. */
static void
refuse_locked (GstCornerTrack * self, const ct_box * b, const gchar * from,
    const gchar * why)
{
  GST_DEBUG_OBJECT (self, "box %g,%g,%g,%g from %s refused: %s", b->x, b->y,
      b->w, b->h, from, why);
  if (self->refused++ == 0)
    self->first_refusal = g_strdup_printf ("%g,%g,%g,%g from %s: %s", b->x,
        b->y, b->w, b->h, from, why);
}

/* One warning for every box refused since the last report. Call without
 * self->lock. */
static void
report_refusals (GstCornerTrack * self)
{
  g_mutex_lock (&self->lock);
  guint n = self->refused;
  gchar *first = self->first_refusal;
  self->refused = 0;
  self->first_refusal = NULL;
  g_mutex_unlock (&self->lock);
  if (n == 1)
    GST_ELEMENT_WARNING (self, RESOURCE, SETTINGS,
        ("Target box %s; ignored.", first), (NULL));
  else if (n > 1)
    GST_ELEMENT_WARNING (self, RESOURCE, SETTINGS,
        ("%u target boxes ignored; the first, %s.", n, first), (NULL));
  g_free (first);
}

static void
refuse_outside_locked (GstCornerTrack * self, const ct_box * b,
    const gchar * from)
{
  gchar why[64];
  g_snprintf (why, sizeof why, "lies outside the %dx%d frame", self->width,
      self->height);
  refuse_locked (self, b, from, why);
}

/* Adds a box for the tracker under self->lock; 0, and a refusal, when it
 * cannot start. Before the first caps the frame is not known yet: the box
 * is checked against it when the caps arrive. */
static guint
add_box_locked (GstCornerTrack * self, const ct_box * b, const gchar * from)
{
  if (self->width > 0 && !ct_box_in_frame (b, self->width, self->height)) {
    refuse_outside_locked (self, b, from);
    return 0;
  }
  ct_error err;
  uint32_t id = 0;
  if (ct_tracker_add_target (self->tracker, b, 0, &id, &err) != CT_OK) {
    refuse_locked (self, b, from, err.message);
    return 0;
  }
  pending_box p = { id, *b };
  g_array_append_val (self->pending, p);
  GST_DEBUG_OBJECT (self, "target %u from %s: %g,%g,%g,%g", id, from, b->x,
      b->y, b->w, b->h);
  return id;
}

static guint
gst_corner_track_add_target (GstCornerTrack * self, gdouble x, gdouble y,
    gdouble w, gdouble h)
{
  /* A value past a float's range becomes infinite, which the library's
   * ct_box_valid refuses like any box beyond CT_BOX_LIMIT. */
  ct_box b = { (float) x, (float) y, (float) w, (float) h };
  guint id = 0;
  g_mutex_lock (&self->lock);
  if (self->tracker == NULL)
    refuse_locked (self, &b, "add-target", "the element has not started");
  else
    id = add_box_locked (self, &b, "add-target");
  g_mutex_unlock (&self->lock);
  report_refusals (self);
  return id;
}

static gboolean
gst_corner_track_remove_target (GstCornerTrack * self, guint id)
{
  gboolean found = FALSE;
  g_mutex_lock (&self->lock);
  if (self->tracker != NULL)
    found = ct_tracker_remove_target (self->tracker, id, NULL) == CT_OK;
  g_mutex_unlock (&self->lock);
  return found;
}

static void
gst_corner_track_clear (GstCornerTrack * self)
{
  g_mutex_lock (&self->lock);
  if (self->tracker != NULL)
    ct_tracker_reset (self->tracker);
  g_array_set_size (self->pending, 0);
  g_mutex_unlock (&self->lock);
}

static gboolean
gst_corner_track_start (GstBaseTransform * trans)
{
  GstCornerTrack *self = GST_CORNER_TRACK (trans);
  GST_OBJECT_LOCK (self);
  ct_params p = self->params;
  guint64 seed = self->seed;
  gchar *targets = g_strdup (self->targets);
  GST_OBJECT_UNLOCK (self);

  GError *gerr = NULL;
  GArray *boxes = gst_corner_track_parse_boxes (targets, &gerr);
  g_free (targets);
  if (boxes == NULL) {
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS,
        ("Could not parse the targets property: %s", gerr->message),
        ("expected boxes x,y,w,h separated by ';'"));
    g_error_free (gerr);
    return FALSE;
  }

  g_mutex_lock (&self->lock);
  ct_rng_seed (&self->rng, seed);
  ct_error err;
  ct_status st = ct_tracker_new (&p, &self->rng, &self->tracker, &err);
  if (st == CT_OK) {
    self->initial = boxes;
    self->restart = TRUE;
    self->width = self->height = 0;
    self->frames = self->busy_ns = self->klt_ns = self->filter_ns = 0;
  }
  g_mutex_unlock (&self->lock);
  if (st != CT_OK) {
    g_array_free (boxes, TRUE);
    GST_ELEMENT_ERROR (self, RESOURCE, SETTINGS,
        ("Invalid tracker settings: %s", err.message), (NULL));
    return FALSE;
  }
  return TRUE;
}

static gboolean
gst_corner_track_stop (GstBaseTransform * trans)
{
  GstCornerTrack *self = GST_CORNER_TRACK (trans);
  g_mutex_lock (&self->lock);
  ct_tracker_free (self->tracker);
  self->tracker = NULL;
  if (self->initial != NULL)
    g_array_free (self->initial, TRUE);
  self->initial = NULL;
  g_clear_pointer (&self->gray, g_free);
  g_array_set_size (self->pending, 0);
  g_mutex_unlock (&self->lock);
  return TRUE;
}

/* Boxes added before the first caps could not be checked against the frame:
 * those outside it are removed now. */
static void
drop_boxes_outside_locked (GstCornerTrack * self)
{
  for (guint i = 0; i < self->pending->len;) {
    const pending_box *p = &g_array_index (self->pending, pending_box, i);
    if (ct_box_in_frame (&p->box, self->width, self->height)) {
      i++;
      continue;
    }
    refuse_outside_locked (self, &p->box, "add-target");
    ct_tracker_remove_target (self->tracker, p->id, NULL);
    g_array_remove_index (self->pending, i);
  }
}

static gboolean
gst_corner_track_set_info (GstVideoFilter * filter, GstCaps * incaps,
    GstVideoInfo * in_info, GstCaps * outcaps, GstVideoInfo * out_info)
{
  GstCornerTrack *self = GST_CORNER_TRACK (filter);
  ct_format format;
  if (!gst_corner_track_format (GST_VIDEO_INFO_FORMAT (in_info), &format)) {
    GST_ELEMENT_ERROR (self, CORE, NEGOTIATION,
        ("Unsupported video format %s",
            gst_video_format_to_string (GST_VIDEO_INFO_FORMAT (in_info))),
        (NULL));
    return FALSE;
  }
  /* The caps template keeps the size within the library's range. */
  gint width = GST_VIDEO_INFO_WIDTH (in_info);
  gint height = GST_VIDEO_INFO_HEIGHT (in_info);

  g_mutex_lock (&self->lock);
  if (self->width > 0 && (self->width != width || self->height != height)) {
    GST_INFO_OBJECT (self, "resolution %dx%d -> %dx%d: targets rescaled",
        self->width, self->height, width, height);
    ct_tracker_rescale (self->tracker, (double) width / self->width,
        (double) height / self->height, NULL);
  }
  if (self->width != width || self->height != height) {
    g_free (self->gray);
    self->gray = g_malloc ((gsize) width * height);
  }
  gboolean first = self->width == 0;
  self->width = width;
  self->height = height;
  self->format = format;
  if (first)
    drop_boxes_outside_locked (self);
  if (self->initial != NULL) {
    for (guint i = 0; i < self->initial->len; i++)
      add_box_locked (self, &g_array_index (self->initial, ct_box, i),
          "the targets property");
    g_array_free (self->initial, TRUE);
    self->initial = NULL;
  }
  g_mutex_unlock (&self->lock);
  report_refusals (self);
  return TRUE;
}

static gboolean
gst_corner_track_sink_event (GstBaseTransform * trans, GstEvent * event)
{
  GstCornerTrack *self = GST_CORNER_TRACK (trans);
  switch (GST_EVENT_TYPE (event)) {
    case GST_EVENT_FLUSH_STOP:
    case GST_EVENT_SEGMENT:
    case GST_EVENT_EOS:
    case GST_EVENT_STREAM_START:
      g_mutex_lock (&self->lock);
      self->restart = TRUE;
      g_mutex_unlock (&self->lock);
      break;
    default:
      break;
  }
  return GST_BASE_TRANSFORM_CLASS (parent_class)->sink_event (trans, event);
}

/* The boxes of the upstream meta of type into self->detections; -1 when
 * the buffer carries none and no detector of that type marked it (no
 * detector output on this frame). */
static gint
collect_detections_locked (GstCornerTrack * self, GstBuffer * buf,
    GQuark type)
{
  g_array_set_size (self->detections, 0);
  gpointer state = NULL;
  GstMeta *m;
  while ((m = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) m;
    if (roi->roi_type != type || roi->w == 0 || roi->h == 0)
      continue;
    ct_box b = { roi->x, roi->y, roi->w, roi->h };
    g_array_append_val (self->detections, b);
  }
  if (self->detections->len > 0 || gst_corner_track_detector_ran (buf, type))
    return (gint) self->detections->len;
  return -1;
}

/* The settings one buffer is tracked and published with, read once under
 * the object lock. */
typedef struct
{
  GQuark roi_type;
  gboolean post_messages;
  GQuark detection_type;
} frame_settings;

static frame_settings
snapshot_settings (GstCornerTrack * self)
{
  frame_settings fs;
  GST_OBJECT_LOCK (self);
  fs.roi_type = self->roi_type;
  fs.post_messages = self->post_messages;
  fs.detection_type = self->detection_type;
  GST_OBJECT_UNLOCK (self);
  return fs;
}

/* What one tracked buffer leaves for the bus, posted outside every lock. */
typedef struct
{
  GstStructure *message;    /* the per-frame message, or NULL */
  GArray *dropped;          /* guint ids, or NULL */
} frame_output;

/* Tracks one mapped frame and attaches the meta, under self->lock. */
static ct_status
track_locked (GstCornerTrack * self, GstBuffer * buf, const GstVideoFrame * vf,
    const frame_settings * fs, frame_output * out, ct_error * err)
{
  GstClockTime ts = GST_BUFFER_PTS (buf);
  if (self->restart || GST_BUFFER_FLAG_IS_SET (buf, GST_BUFFER_FLAG_DISCONT)) {
    GST_DEBUG_OBJECT (self, "discontinuity: starting afresh at %"
        GST_TIME_FORMAT, GST_TIME_ARGS (ts));
    ct_tracker_restart (self->tracker);
    self->restart = FALSE;
  }
  gint n_detections = fs->detection_type != 0
      ? collect_detections_locked (self, buf, fs->detection_type) : -1;

  ct_frame f = gst_corner_track_frame_view (vf, self->format);
  ct_gray_view g = gst_corner_track_gray_view (&f, self->gray);
  const ct_box *dets = (const ct_box *) self->detections->data;
  ct_status st = ct_tracker_process_detections (self->tracker, &f, &g, dets,
      n_detections, err);
  gint first, ignored = ct_tracker_ignored_detections (self->tracker, &first);
  for (gint k = 0; k < ignored; k++)
    refuse_locked (self, &dets[first], "upstream meta",
        "max-targets tracks are live");
  g_array_set_size (self->pending, 0);
  if (st != CT_OK)
    return st;

  gint n, n_dropped;
  const ct_track *tracks = ct_tracker_get_tracks (self->tracker, &n);
  gst_corner_track_attach_meta (buf, tracks, n, fs->roi_type, f.width,
      f.height);
  if (fs->post_messages) {
    GstSegment *seg = &GST_BASE_TRANSFORM (self)->segment;
    out->message = gst_corner_track_message_new (tracks, n, ts,
        gst_segment_to_stream_time (seg, GST_FORMAT_TIME, ts),
        gst_segment_to_running_time (seg, GST_FORMAT_TIME, ts),
        GST_BUFFER_DURATION (buf), f.width, f.height);
  }
  const uint32_t *ids = ct_tracker_get_dropped (self->tracker, &n_dropped);
  if (n_dropped > 0) {
    out->dropped = g_array_new (FALSE, FALSE, sizeof (guint));
    g_array_append_vals (out->dropped, ids, (guint) n_dropped);
  }
  ct_timing tm = ct_tracker_get_timing (self->tracker);
  self->frames++;
  self->klt_ns += (guint64) (tm.klt_ms * 1e6);
  self->filter_ns += (guint64) (tm.filter_ms * 1e6);
  return CT_OK;
}

static void
post_output (GstCornerTrack * self, frame_output * out, gboolean post)
{
  if (out->message != NULL)
    gst_element_post_message (GST_ELEMENT (self),
        gst_message_new_element (GST_OBJECT (self), out->message));
  for (guint i = 0; out->dropped != NULL && i < out->dropped->len; i++) {
    guint id = g_array_index (out->dropped, guint, i);
    GST_DEBUG_OBJECT (self, "track %u dropped", id);
    g_signal_emit (self, signals[SIGNAL_TARGET_DROPPED], 0, id);
    if (post)
      gst_element_post_message (GST_ELEMENT (self),
          gst_message_new_element (GST_OBJECT (self),
              gst_structure_new ("cornertrack-dropped", "id", G_TYPE_UINT, id,
                  NULL)));
  }
  if (out->dropped != NULL)
    g_array_free (out->dropped, TRUE);
}

static GstFlowReturn
gst_corner_track_transform_ip (GstBaseTransform * trans, GstBuffer * buf)
{
  GstCornerTrack *self = GST_CORNER_TRACK (trans);
  GstVideoFilter *filter = GST_VIDEO_FILTER (trans);
  if (G_UNLIKELY (!filter->negotiated)) {
    GST_ELEMENT_ERROR (self, CORE, NEGOTIATION, (NULL),
        ("buffer before caps"));
    return GST_FLOW_NOT_NEGOTIATED;
  }

  /* Read only: the pixels are never written, so shared memory is not
   * copied; only the metadata changes. NO_REF keeps the buffer writable. */
  GstVideoFrame vf;
  if (!gst_video_frame_map (&vf, &filter->in_info, buf,
          GST_MAP_READ | GST_VIDEO_FRAME_MAP_FLAG_NO_REF)) {
    GST_ELEMENT_ERROR (self, STREAM, FAILED,
        ("Could not map a video buffer for reading"), (NULL));
    return GST_FLOW_ERROR;
  }

  frame_settings fs = snapshot_settings (self);
  frame_output out = { NULL, NULL };
  ct_error err;
  gint64 t0 = g_get_monotonic_time ();
  g_mutex_lock (&self->lock);
  ct_status st = track_locked (self, buf, &vf, &fs, &out, &err);
  if (st == CT_OK)
    self->busy_ns += (guint64) (g_get_monotonic_time () - t0) * 1000;
  g_mutex_unlock (&self->lock);
  gst_video_frame_unmap (&vf);

  report_refusals (self);
  if (st != CT_OK) {
    GST_ELEMENT_ERROR (self, STREAM, FAILED, ("Tracking failed"),
        ("%s", err.message));
    return GST_FLOW_ERROR;
  }
  post_output (self, &out, fs.post_messages);
  return GST_FLOW_OK;
}

static GstStructure *
stats_locked (GstCornerTrack * self)
{
  return gst_structure_new ("cornertrack-stats",
      "frames", G_TYPE_UINT64, self->frames,
      "process-time", G_TYPE_UINT64, self->busy_ns,
      "klt-time", G_TYPE_UINT64, self->klt_ns,
      "filter-time", G_TYPE_UINT64, self->filter_ns,
      "targets", G_TYPE_INT,
      self->tracker ? ct_tracker_n_targets (self->tracker) : 0, NULL);
}

/* The ct_params field behind each tracker property: its range, offset and
 * C type come from the library's table (ct_params_find_range), so the
 * property specs offer exactly what the tracker takes. */
static const struct
{
  guint prop;
  const gchar *field;
} tracker_fields[] = {
  {PROP_N_CORNERS, "n_corners"},
  {PROP_N_PARTICLES, "n_particles"},
  {PROP_ALPHA, "alpha"},
  {PROP_SIGMA, "sigma"},
  {PROP_TRA, "tra"},
  {PROP_PATCH_RADIUS, "patch_radius"},
  {PROP_RESAMPLE_THRESHOLD, "resample_threshold"},
  {PROP_PROPOSAL_CORRECTION, "proposal_correction"},
  {PROP_MAX_TARGETS, "max_targets"},
  {PROP_LOST_TIMEOUT, "lost_timeout"},
  {PROP_MAX_FEATURES, "klt.max_features"},
  {PROP_COLOUR_SEARCH, "colour_search"},
  {PROP_COLOUR_MODEL, "colour_model"},
  {PROP_COLOUR_HOLD, "colour_hold"},
  {PROP_MODEL_UPDATE, "model_update"},
  {PROP_SCALE_GAIN, "scale_gain"},
  {PROP_PERSPECTIVE, "perspective"},
  {PROP_DUPLICATE_IOU, "duplicate_iou"},
  {PROP_N_THREADS, "n_threads"},
  {PROP_CAMERA_MOTION, "camera_motion"},
  {PROP_KEYPOINT_RECOVERY, "keypoint_recovery"},
  {PROP_PROBATION, "probation"},
  {PROP_DETECTION_IOU, "detection_iou"},
  {PROP_DETECTION_GAIN, "detection_gain"},
  {PROP_REID_TIMEOUT, "reid_timeout"},
  {PROP_AUTO_INIT, "auto_init"},
};

static const ct_param_range *
tracker_range (guint prop_id)
{
  for (guint i = 0; i < G_N_ELEMENTS (tracker_fields); i++)
    if (tracker_fields[i].prop == prop_id)
      return ct_params_find_range (tracker_fields[i].field);
  return NULL;
}

/* Copies between a tracker property's value and its field. */
static void
tracker_field (ct_params * params, const ct_param_range * r, GValue * value,
    gboolean set)
{
  switch (G_TYPE_FUNDAMENTAL (G_VALUE_TYPE (value))) {
    case G_TYPE_DOUBLE:
      if (set)
        ct_params_set (params, r, g_value_get_double (value));
      else
        g_value_set_double (value, ct_params_get (params, r));
      break;
    case G_TYPE_BOOLEAN:
      if (set)
        ct_params_set (params, r, g_value_get_boolean (value));
      else
        g_value_set_boolean (value, ct_params_get (params, r) != 0);
      break;
    case G_TYPE_ENUM:
      if (set)
        ct_params_set (params, r, g_value_get_enum (value));
      else
        g_value_set_enum (value, (gint) ct_params_get (params, r));
      break;
    default:
      if (set)
        ct_params_set (params, r, g_value_get_int (value));
      else
        g_value_set_int (value, (gint) ct_params_get (params, r));
      break;
  }
}

/* True when a property that applies at start is set after it: refused with
 * a warning, as its value could only be read back, never used. */
static gboolean
refuse_while_running (GstCornerTrack * self, GParamSpec * pspec)
{
  if (!(pspec->flags & GST_PARAM_MUTABLE_READY))
    return FALSE;
  GST_OBJECT_LOCK (self);
  gboolean running = GST_STATE (self) > GST_STATE_READY
      || GST_STATE_PENDING (self) > GST_STATE_READY;
  GST_OBJECT_UNLOCK (self);
  if (running)
    GST_ELEMENT_WARNING (self, RESOURCE, SETTINGS,
        ("Property %s applies at start only; set it in the READY or NULL "
            "state. Ignored.", pspec->name), (NULL));
  return running;
}

static void
gst_corner_track_set_property (GObject * object, guint prop_id,
    const GValue * value, GParamSpec * pspec)
{
  GstCornerTrack *self = GST_CORNER_TRACK (object);
  if (refuse_while_running (self, pspec))
    return;
  const ct_param_range *r = tracker_range (prop_id);
  GST_OBJECT_LOCK (self);
  if (r != NULL) {
    tracker_field (&self->params, r, (GValue *) value, TRUE);
    GST_OBJECT_UNLOCK (self);
    return;
  }
  switch (prop_id) {
    case PROP_SEED:
      self->seed = g_value_get_uint64 (value);
      break;
    case PROP_TARGETS:
      g_free (self->targets);
      self->targets = g_value_dup_string (value);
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
    case PROP_INIT_FROM_META:
    case PROP_DETECTIONS:
    {
      const gchar *type = g_value_get_string (value);
      self->detection_type = type && type[0] ? g_quark_from_string (type) : 0;
    }
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_get_property (GObject * object, guint prop_id,
    GValue * value, GParamSpec * pspec)
{
  GstCornerTrack *self = GST_CORNER_TRACK (object);
  if (prop_id == PROP_STATS) {
    g_mutex_lock (&self->lock);
    g_value_take_boxed (value, stats_locked (self));
    g_mutex_unlock (&self->lock);
    return;
  }
  const ct_param_range *r = tracker_range (prop_id);
  GST_OBJECT_LOCK (self);
  if (r != NULL) {
    tracker_field (&self->params, r, value, FALSE);
    GST_OBJECT_UNLOCK (self);
    return;
  }
  switch (prop_id) {
    case PROP_SEED:
      g_value_set_uint64 (value, self->seed);
      break;
    case PROP_TARGETS:
      g_value_set_string (value, self->targets);
      break;
    case PROP_ROI_TYPE:
      g_value_set_string (value, g_quark_to_string (self->roi_type));
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean (value, self->post_messages);
      break;
    case PROP_INIT_FROM_META:
    case PROP_DETECTIONS:
      g_value_set_string (value, g_quark_to_string (self->detection_type));
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_corner_track_finalize (GObject * object)
{
  GstCornerTrack *self = GST_CORNER_TRACK (object);
  ct_tracker_free (self->tracker);
  if (self->initial != NULL)
    g_array_free (self->initial, TRUE);
  g_free (self->gray);
  g_free (self->targets);
  g_free (self->first_refusal);
  g_array_free (self->pending, TRUE);
  g_array_free (self->detections, TRUE);
  g_mutex_clear (&self->lock);
  G_OBJECT_CLASS (parent_class)->finalize (object);
}

#define TRACKER_FLAGS \
    (G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)

/* A numeric tracker property's spec, its range and default the library's. */
static GParamSpec *
tracker_pspec (guint prop_id, const gchar * name, const gchar * nick,
    const gchar * blurb)
{
  ct_params def;
  ct_params_init (&def);
  const ct_param_range *r = tracker_range (prop_id);
  gdouble v = ct_params_get (&def, r);
  if (r->type == CT_PARAM_DOUBLE)
    return g_param_spec_double (name, nick, blurb, r->min, r->max, v,
        TRACKER_FLAGS);
  return g_param_spec_int (name, nick, blurb, (gint) r->min, (gint) r->max,
      (gint) v, TRACKER_FLAGS);
}

/* Registers the enum name of values once, whichever thread asks first. */
static GType
enum_type (gsize * type, const gchar * name, const GEnumValue * values)
{
  if (g_once_init_enter (type)) {
    GType t = g_enum_register_static (name, values);
    g_once_init_leave (type, t);
  }
  return (GType) * type;
}

GType
gst_corner_track_colour_search_get_type (void)
{
  static gsize type = 0;
  static const GEnumValue values[] = {
    {CT_COLOUR_SEARCH_OFF, "Corners only, as in the paper", "off"},
    {CT_COLOUR_SEARCH_LOST,
        "Only when fewer than two corners were followed", "lost"},
    {CT_COLOUR_SEARCH_ALWAYS,
        "Every frame; against two or more followed corners, a shift only "
        "on a second pull the same way that keeps half of the target's "
        "own", "always"},
    {0, NULL, NULL}
  };
  return enum_type (&type, "GstCornerTrackColourSearch", values);
}

GType
gst_corner_track_colour_model_get_type (void)
{
  static gsize type = 0;
  static const GEnumValue values[] = {
    {CT_COLOUR_MODEL_BACKGROUND,
        "The ring's colours weighted down by their share of it (Ning et al.)",
        "background"},
    {CT_COLOUR_MODEL_SURROUND,
          "Each colour weighted by the posterior that it lies in the box "
          "rather than its ring (Possegger et al.)", "surround"},
    {CT_COLOUR_MODEL_BOTH,
          "The background model, a shift against followed corners or "
          "beside another target only where the surround model matches no "
          "worse", "both"},
    {0, NULL, NULL}
  };
  return enum_type (&type, "GstCornerTrackColourModel", values);
}

GType
gst_corner_track_auto_init_get_type (void)
{
  static gsize type = 0;
  static const GEnumValue values[] = {
    {CT_AUTO_INIT_OFF, "Only targets, add-target and detections", "off"},
    {CT_AUTO_INIT_MOTION,
        "Also groups of features that move unlike the camera", "motion"},
    {0, NULL, NULL}
  };
  return enum_type (&type, "GstCornerTrackAutoInit", values);
}

static void
gst_corner_track_class_init (GstCornerTrackClass * klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  ct_params def;
  ct_params_init (&def);
  gst_type_mark_as_plugin_api (GST_TYPE_CORNER_TRACK_COLOUR_SEARCH, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_CORNER_TRACK_COLOUR_MODEL, 0);
  gst_type_mark_as_plugin_api (GST_TYPE_CORNER_TRACK_AUTO_INIT, 0);

  gobject_class->set_property = gst_corner_track_set_property;
  gobject_class->get_property = gst_corner_track_get_property;
  gobject_class->finalize = gst_corner_track_finalize;

  /**
   * GstCornerTrack:n-corners:
   *
   * Corners per target, the paper's nx/2 (8: a 16-dimensional state).
   * Applies from the next start.
   */
  g_object_class_install_property (gobject_class, PROP_N_CORNERS,
      tracker_pspec (PROP_N_CORNERS, "n-corners", "Corners",
          "Corners in each target's state (applies at start)"));
  /**
   * GstCornerTrack:n-particles:
   *
   * Particles per target (160 in the paper).
   */
  g_object_class_install_property (gobject_class, PROP_N_PARTICLES,
      tracker_pspec (PROP_N_PARTICLES, "n-particles", "Particles",
          "Particles per target (applies at start)"));
  /**
   * GstCornerTrack:alpha:
   *
   * Weight of the shape likelihood in the paper's eq. 10; colour gets
   * 1 - alpha.
   */
  g_object_class_install_property (gobject_class, PROP_ALPHA,
      tracker_pspec (PROP_ALPHA, "alpha", "Alpha",
          "Shape weight of the likelihood; colour gets 1 - alpha "
          "(applies at start)"));
  /**
   * GstCornerTrack:sigma:
   *
   * Standard deviation of the proposal (eq. 5), pixels.
   */
  g_object_class_install_property (gobject_class, PROP_SIGMA,
      tracker_pspec (PROP_SIGMA, "sigma", "Sigma",
          "Proposal standard deviation in pixels (applies at start)"));
  /**
   * GstCornerTrack:tra:
   *
   * Frames a corner may stay without a feature before re-association (Tra).
   */
  g_object_class_install_property (gobject_class, PROP_TRA,
      tracker_pspec (PROP_TRA, "tra", "Tra",
          "Frames a corner coasts before it is re-associated "
          "(applies at start)"));
  /**
   * GstCornerTrack:patch-radius:
   *
   * Radius h of the colour patch around each corner, pixels.
   */
  g_object_class_install_property (gobject_class, PROP_PATCH_RADIUS,
      tracker_pspec (PROP_PATCH_RADIUS, "patch-radius", "Patch radius",
          "Radius of each corner's colour histogram patch in pixels "
          "(applies at start)"));
  /**
   * GstCornerTrack:resample-threshold:
   *
   * Particles are resampled when the estimate's spread passes this many
   * pixels; 0 resamples every frame.
   */
  g_object_class_install_property (gobject_class, PROP_RESAMPLE_THRESHOLD,
      tracker_pspec (PROP_RESAMPLE_THRESHOLD, "resample-threshold", "Resample threshold",
          "Spread of the estimate in pixels above which particles are "
          "resampled (applies at start)"));
  /**
   * GstCornerTrack:proposal-correction:
   *
   * Divide each weight by the proposal density, as the paper's eq. 1
   * writes. Off by default: measured, it spreads the estimate (see
   * docs/parameters.md).
   */
  g_object_class_install_property (gobject_class, PROP_PROPOSAL_CORRECTION,
      g_param_spec_boolean ("proposal-correction", "Proposal correction",
          "Divide weights by the proposal density (applies at start)",
          def.proposal_correction, TRACKER_FLAGS));
  /**
   * GstCornerTrack:colour-search:
   *
   * Not in the paper: mean shift of the whole box towards its first colour
   * (a background-weighted RGB histogram), from where the corners put it;
   * on a better match the box and its corners move there (while KLT follows
   * two corners or more, only when the frame before's search pulled the
   * same way, and when the shifted box keeps half or more of the followed
   * corners inside it that move unlike the background and like the box).
   * It keeps the box on targets KLT cannot follow: motion blur, smooth
   * objects, walkers whose box holds more background corners than their
   * own (docs/evaluation.md).
   */
  g_object_class_install_property (gobject_class, PROP_COLOUR_SEARCH,
      g_param_spec_enum ("colour-search", "Colour search",
          "When the box is also sought by its colour (applies at start)",
          GST_TYPE_CORNER_TRACK_COLOUR_SEARCH, def.colour_search,
          TRACKER_FLAGS));
  /**
   * GstCornerTrack:colour-model:
   *
   * How the colour search's model weighs down the colours of a ring around
   * the first box. `background` keeps the box off background seen inside
   * it; `surround` keeps the colours a target shares with its
   * surroundings, and holds it better among look-alikes (a walker crossed
   * by another in the same clothes, a deer in its herd) while losing some
   * targets set against their own background. `both` (the default)
   * searches with the background model, and while KLT follows two corners
   * or more, or another target's box reaches the box's ring, refuses a
   * shift that the surround model matches worse than where the box
   * stands: most of surround's gains, few of its losses.
   * docs/parameters.md measures each on every sequence.
   */
  g_object_class_install_property (gobject_class, PROP_COLOUR_MODEL,
      g_param_spec_enum ("colour-model", "Colour model",
          "What the colour search's model weighs down (applies at start)",
          GST_TYPE_CORNER_TRACK_COLOUR_MODEL, def.colour_model,
          TRACKER_FLAGS));
  /**
   * GstCornerTrack:colour-hold:
   *
   * A target whose corners are lost stays tracking while the colour search
   * matches its box at least this well (Bhattacharyya coefficient).
   */
  g_object_class_install_property (gobject_class, PROP_COLOUR_HOLD,
      tracker_pspec (PROP_COLOUR_HOLD, "colour-hold", "Colour hold",
          "Colour match of the box that keeps a target without corners "
          "tracking (applies at start)"));
  /**
   * GstCornerTrack:model-update:
   *
   * Share of each frame's box colour that a track's colour model takes
   * while the track holds (tracking, and matching at least
   * #GstCornerTrack:colour-hold), so that the model follows a slowly
   * changing look; 0 keeps the first box's colours.
   */
  g_object_class_install_property (gobject_class, PROP_MODEL_UPDATE,
      tracker_pspec (PROP_MODEL_UPDATE, "model-update", "Model update",
          "Share of each frame's box colour the colour model takes while the "
          "track holds; 0: the first box's for ever (applies at start)"));
  /**
   * GstCornerTrack:scale-gain:
   *
   * Fraction of the scale change measured on the corners that the box takes
   * each frame: 1 follows the corners, 0 keeps the first box's size.
   */
  g_object_class_install_property (gobject_class, PROP_SCALE_GAIN,
      tracker_pspec (PROP_SCALE_GAIN, "scale-gain", "Scale gain",
          "Fraction of the corners' scale change the box takes each frame "
          "(applies at start)"));
  /**
   * GstCornerTrack:perspective:
   *
   * Not in the paper. When three first boxes or more grow taller the lower
   * they stand in the image, beyond chance (a still camera looking down on
   * a ground plane, as surveillance cameras do; a one-sided t test at 5%),
   * a published box that no detection sizes takes the height that line
   * gives at its centre, in the proportion of its own first box, and the
   * mean aspect of the first boxes: a walker who walks away keeps matching
   * his box, and one first seen half in view or mid-stride is as wide as a
   * walker. Only the published boxes change; off, they are the tracker's
   * own. A camera that tilts moves the horizon the line was fitted to:
   * turn it off there.
   */
  g_object_class_install_property (gobject_class, PROP_PERSPECTIVE,
      g_param_spec_boolean ("perspective", "Perspective",
          "Size published boxes by the ground plane of the first boxes, "
          "where they show one (applies at start)", def.perspective,
          TRACKER_FLAGS));
  /**
   * GstCornerTrack:duplicate-iou:
   *
   * Two tracks whose boxes overlap by more than this IoU are not both seen
   * (one has converged on the other's object, or stands behind it): the one
   * matching its own colour less is lost while they overlap (and dropped
   * after #GstCornerTrack:lost-timeout frames). 1 turns it off.
   */
  g_object_class_install_property (gobject_class, PROP_DUPLICATE_IOU,
      tracker_pspec (PROP_DUPLICATE_IOU, "duplicate-iou", "Duplicate IoU",
          "Overlap above which the worse of two tracks is lost; 1: off "
          "(applies at start)"));
  /**
   * GstCornerTrack:seed:
   *
   * Seed of the tracker's random numbers: the same seed on the same input
   * gives the same tracks.
   */
  g_object_class_install_property (gobject_class, PROP_SEED,
      g_param_spec_uint64 ("seed", "Seed",
          "Random seed (applies at start)", 0, G_MAXUINT64, DEFAULT_SEED,
          TRACKER_FLAGS));
  /**
   * GstCornerTrack:max-targets:
   *
   * Targets followed at once at most; more are refused with a warning.
   */
  g_object_class_install_property (gobject_class, PROP_MAX_TARGETS,
      tracker_pspec (PROP_MAX_TARGETS, "max-targets", "Maximum targets",
          "Targets followed at once at most (applies at start)"));
  /**
   * GstCornerTrack:camera-motion:
   *
   * Not in the paper: a corner whose feature is lost moves by its own last
   * motion plus the camera's in this frame (the image's dominant motion, by
   * phase correlation, refined on the features that share it), and so does
   * a coasting box; off, eq. 5 as the paper writes it.
   */
  g_object_class_install_property (gobject_class, PROP_CAMERA_MOTION,
      g_param_spec_boolean ("camera-motion", "Camera motion",
          "Add the camera's motion to lost corners and coasting boxes "
          "(applies at start)", def.camera_motion, TRACKER_FLAGS));
  /**
   * GstCornerTrack:keypoint-recovery:
   *
   * Not in the paper: a lost target is sought by the ORB keypoints of its
   * first box, matched and voted for as CMT does, in a window that widens by
   * its own width and height per frame lost around where it was last
   * tracked (one lost target a frame, in turn). Found, and matching its
   * colour model by colour-hold, its box moves there and its corners are
   * placed again. A lost box within 16 px of another target's is not
   * sought: that target hides it or it has slid onto that target. A
   * track that the detections (#GstCornerTrack:detections) miss is left
   * to them.
   */
  g_object_class_install_property (gobject_class, PROP_KEYPOINT_RECOVERY,
      g_param_spec_boolean ("keypoint-recovery", "Keypoint recovery",
          "Seek a lost target by the ORB keypoints of its first box "
          "(applies at start)", def.keypoint_recovery, TRACKER_FLAGS));
  /**
   * GstCornerTrack:n-threads:
   *
   * Threads for the targets' particle filters, the streaming thread's
   * included; 0 takes the machine's cores. The tracks are the same for
   * every value: each target draws from its own random stream, derived from
   * #GstCornerTrack:seed and its id. With several pipelines on few cores,
   * 1 leaves the other cores to them.
   */
  g_object_class_install_property (gobject_class, PROP_N_THREADS,
      tracker_pspec (PROP_N_THREADS, "n-threads", "Threads",
          "Threads for the targets' filters, 0 for the machine's cores "
          "(applies at start)"));
  /**
   * GstCornerTrack:lost-timeout:
   *
   * Consecutive lost frames after which a track is dropped. A track alone
   * in the element is kept, reported lost, until it is found again or
   * removed: there is no other target it could come back on.
   */
  g_object_class_install_property (gobject_class, PROP_LOST_TIMEOUT,
      tracker_pspec (PROP_LOST_TIMEOUT, "lost-timeout", "Lost timeout",
          "Frames a track may stay lost before it is dropped, unless it is "
          "the only one (applies at start)"));
  /**
   * GstCornerTrack:max-features:
   *
   * KLT features kept at most, for all targets together.
   */
  g_object_class_install_property (gobject_class, PROP_MAX_FEATURES,
      tracker_pspec (PROP_MAX_FEATURES, "max-features", "Maximum features",
          "KLT features kept at most (applies at start)"));
  /**
   * GstCornerTrack:targets:
   *
   * Boxes to start tracking at the first frame, in pixels: "x,y,w,h", boxes
   * separated by ';', for example "120,80,40,90;300,60,35,80". A string that
   * does not parse fails the start with an error; a box outside the frame
   * is ignored with a warning.
   */
  g_object_class_install_property (gobject_class, PROP_TARGETS,
      g_param_spec_string ("targets", "Targets",
          "Boxes to track from the first frame: \"x,y,w,h\" in pixels, "
          "separated by ';', e.g. targets=\"120,80,40,90;300,60,35,80\" "
          "(applies at start; a string that does not parse fails the start)",
          DEFAULT_TARGETS, TRACKER_FLAGS));
  /**
   * GstCornerTrack:roi-type:
   *
   * The roi_type of the region-of-interest meta written for each track.
   */
  g_object_class_install_property (gobject_class, PROP_ROI_TYPE,
      g_param_spec_string ("roi-type", "ROI type",
          "roi_type of the GstVideoRegionOfInterestMeta written for each "
          "live track: id = track id, box clipped to the frame, params "
          "'cornertrack' (id, state tracking/occluded/lost, confidence, age, "
          "since-confident, x, y, w, h, corners as [x, y] pairs, "
          "corner-modes) and 'object_id' (id)", DEFAULT_ROI_TYPE,
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrack:post-messages:
   *
   * Post a `cornertrack` element message for every frame (see above).
   */
  g_object_class_install_property (gobject_class, PROP_POST_MESSAGES,
      g_param_spec_boolean ("post-messages", "Post messages",
          "Post an element message 'cornertrack' for every frame with "
          "timestamp, stream-time, running-time, duration (guint64, ns) and "
          "tracks (array of 'track' structures: id, x, y, w, h as guint "
          "pixels, state string, confidence double); and "
          "'cornertrack-dropped' (id) when a track is dropped",
          DEFAULT_POST_MESSAGES, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrack:detections:
   *
   * The roi_type of the upstream region-of-interest meta that are a
   * detector's output (`motion` from cornertrackdetect, `face` from
   * facedetect). On a buffer that carries such meta, before tracking:
   * detections are matched to tracks by the optimal assignment on IoU,
   * gated at #GstCornerTrack:detection-iou; a matched track's box moves
   * #GstCornerTrack:detection-gain of the way to its detection (its
   * corners are drawn again inside it when their IoU is under 0.5); a
   * detection that matches no track starts one, published once
   * #GstCornerTrack:probation detections have matched it, unless half of
   * it lies inside a track's box; a published track that a buffer with
   * detections misses is `lost` until one matches it again, and dropped
   * after more than #GstCornerTrack:lost-timeout such buffers (see
   * #GstCornerTrack:reid-timeout for its id). A buffer without such meta,
   * and without the mark cornertrackdetect leaves on every buffer it ran
   * on, is tracked only, so the detector may run on every k-th frame.
   * Empty or NULL: off.
   */
  g_object_class_install_property (gobject_class, PROP_DETECTIONS,
      g_param_spec_string ("detections", "Detections",
          "roi_type of the upstream GstVideoRegionOfInterestMeta a detector "
          "writes, matched to tracks and starting new ones (empty: off)",
          DEFAULT_DETECTIONS, G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS
          | GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrack:init-from-meta:
   *
   * The former name of #GstCornerTrack:detections, kept as an alias: both
   * set the same value.
   */
  g_object_class_install_property (gobject_class, PROP_INIT_FROM_META,
      g_param_spec_string ("init-from-meta", "Start from meta",
          "Alias of detections", DEFAULT_DETECTIONS,
          G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS |
          GST_PARAM_MUTABLE_PLAYING));
  /**
   * GstCornerTrack:probation:
   *
   * Detections that must match a track started by #GstCornerTrack:detections
   * before it is published, the first included: 1 publishes it at once.
   */
  g_object_class_install_property (gobject_class, PROP_PROBATION,
      tracker_pspec (PROP_PROBATION, "probation", "Probation",
          "Detections that confirm a new track before it is published "
          "(applies at start)"));
  /**
   * GstCornerTrack:detection-iou:
   *
   * Smallest IoU between a track's box and a detection for the two to be
   * matched.
   */
  g_object_class_install_property (gobject_class, PROP_DETECTION_IOU,
      tracker_pspec (PROP_DETECTION_IOU, "detection-iou", "Detection IoU",
          "Smallest IoU of a track and a detection that match "
          "(applies at start)"));
  /**
   * GstCornerTrack:detection-gain:
   *
   * Share of the way a matched track's box moves towards its detection.
   */
  g_object_class_install_property (gobject_class, PROP_DETECTION_GAIN,
      tracker_pspec (PROP_DETECTION_GAIN, "detection-gain", "Detection gain",
          "Share of the way a track's box moves to its detection "
          "(applies at start)"));
  /**
   * GstCornerTrack:auto-init:
   *
   * `motion` starts targets with no detector and no boxes, as the paper
   * suggests (sec. 4.3), for moving cameras where background subtraction
   * cannot work: every 5th frame the whole frame's KLT features are
   * followed from the 5th frame before, those that move unlike the camera
   * (the image's dominant motion) are grouped where their windows overlap
   * and their motions agree, and a group of #GstCornerTrack:n-corners / 2
   * features or more that persists over #GstCornerTrack:probation such
   * searches, outside every live track, starts one. Buffers that carry
   * #GstCornerTrack:detections do not search.
   */
  g_object_class_install_property (gobject_class, PROP_AUTO_INIT,
      g_param_spec_enum ("auto-init", "Automatic start",
          "Start targets from features that move unlike the camera "
          "(applies at start)", GST_TYPE_CORNER_TRACK_AUTO_INIT,
          def.auto_init, TRACKER_FLAGS));
  /**
   * GstCornerTrack:reid-timeout:
   *
   * Frames a lost track's last box, motion and colour are kept. A track
   * that #GstCornerTrack:detections starts, once confirmed, takes back the
   * id of the lost one whose colour it matches best (at least
   * #GstCornerTrack:colour-hold) where that one's last motion can have
   * taken it, so that ids survive occlusions; so it does from a published
   * track the last detections missed, which then ends without a
   * `cornertrack-dropped` message. A dropped id may thus come back within
   * this many frames. 0: off.
   */
  g_object_class_install_property (gobject_class, PROP_REID_TIMEOUT,
      tracker_pspec (PROP_REID_TIMEOUT, "reid-timeout",
          "Re-identification timeout",
          "Frames a lost track is remembered so that a new track can take "
          "its id back (0: off; applies at start)"));
  /**
   * GstCornerTrack:stats:
   *
   * Counters since start: `frames`, `process-time`, `klt-time` and
   * `filter-time` (nanoseconds spent in the element, in its KLT pass and in
   * its particle filters), `targets` (followed or waiting now).
   */
  g_object_class_install_property (gobject_class, PROP_STATS,
      g_param_spec_boxed ("stats", "Statistics",
          "Frames and processing time since start", GST_TYPE_STRUCTURE,
          G_PARAM_READABLE | G_PARAM_STATIC_STRINGS));

  /**
   * GstCornerTrack::add-target:
   * @self: the element
   * @x: left, pixels
   * @y: top, pixels
   * @w: width, pixels
   * @h: height, pixels
   *
   * Starts a track at the next frame. Callable from any thread once the
   * element has started.
   *
   * Returns: the new track id, or 0 when the box was refused (a warning
   * says why).
   */
  signals[SIGNAL_ADD_TARGET] = g_signal_new_class_handler ("add-target",
      G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      G_CALLBACK (gst_corner_track_add_target), NULL, NULL, NULL,
      G_TYPE_UINT, 4, G_TYPE_DOUBLE, G_TYPE_DOUBLE, G_TYPE_DOUBLE,
      G_TYPE_DOUBLE);
  /**
   * GstCornerTrack::remove-target:
   * @self: the element
   * @id: a track id
   *
   * Stops a track at once.
   *
   * Returns: whether there was such a track.
   */
  signals[SIGNAL_REMOVE_TARGET] = g_signal_new_class_handler ("remove-target",
      G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      G_CALLBACK (gst_corner_track_remove_target), NULL, NULL, NULL,
      G_TYPE_BOOLEAN, 1, G_TYPE_UINT);
  /**
   * GstCornerTrack::clear:
   * @self: the element
   *
   * Stops every track. Ids are never reused.
   */
  signals[SIGNAL_CLEAR] = g_signal_new_class_handler ("clear",
      G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST | G_SIGNAL_ACTION,
      G_CALLBACK (gst_corner_track_clear), NULL, NULL, NULL, G_TYPE_NONE, 0);
  /**
   * GstCornerTrack::target-dropped:
   * @self: the element
   * @id: the track id
   *
   * A track was lost for lost-timeout frames (or began wholly outside the
   * frame) and is no more. Emitted from the streaming thread.
   */
  signals[SIGNAL_TARGET_DROPPED] = g_signal_new ("target-dropped",
      G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
      G_TYPE_NONE, 1, G_TYPE_UINT);

  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);
  gst_element_class_set_static_metadata (element_class,
      "Corner-based particle filter tracker", "Filter/Analyzer/Video",
      "Tracks objects with KLT corners in a particle filter and attaches "
      "region-of-interest meta", "cornertrack developers");

  trans_class->start = GST_DEBUG_FUNCPTR (gst_corner_track_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_corner_track_stop);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_corner_track_sink_event);
  trans_class->transform_ip = GST_DEBUG_FUNCPTR (gst_corner_track_transform_ip);
  filter_class->set_info = GST_DEBUG_FUNCPTR (gst_corner_track_set_info);

  GST_DEBUG_CATEGORY_INIT (gst_corner_track_debug, "cornertrack", 0,
      "corner-based particle filter tracker");
}

static void
gst_corner_track_init (GstCornerTrack * self)
{
  ct_params_init (&self->params);
  self->seed = DEFAULT_SEED;
  self->roi_type = g_quark_from_static_string (DEFAULT_ROI_TYPE);
  self->post_messages = DEFAULT_POST_MESSAGES;
  self->pending = g_array_new (FALSE, FALSE, sizeof (pending_box));
  self->detections = g_array_new (FALSE, FALSE, sizeof (ct_box));
  g_mutex_init (&self->lock);
  /* GstVideoFilter turns QoS on, which drops late buffers before they reach
   * us: a tracker must see every frame, and none may leave without meta. */
  gst_base_transform_set_qos_enabled (GST_BASE_TRANSFORM (self), FALSE);
}
