/* The cornertrack element under GstHarness, on synthetic frames with truth. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include "scene.h"

#define W 352
#define H 288
#define FRAME_NS (GST_SECOND / 25)

static scene *
one_object (int width, int height, float k)
{
  scene_object o = { 90 * k, 140 * k, 1.5f * k, 0.3f * k, 60 * k, 50 * k,
    1.0f, 0.0f, 11 };
  return scene_of (width, height, 7, &o, 1);
}

/* The scene's RGB frame f, converted to format by GStreamer's converter. */
static GstBuffer *
scene_buffer (scene * s, int f, GstVideoFormat format, int width, int height)
{
  scene_render (s, f);
  ct_frame rgb = scene_frame (s);
  GstVideoInfo in, out;
  gst_video_info_set_format (&in, GST_VIDEO_FORMAT_RGB, width, height);
  gst_video_info_set_format (&out, format, width, height);
  GstBuffer *src = gst_buffer_new_allocate (NULL, in.size, NULL);
  GstVideoFrame sf, df;
  gst_video_frame_map (&sf, &in, src, GST_MAP_WRITE);
  for (int y = 0; y < height; y++)
    memcpy ((guint8 *) GST_VIDEO_FRAME_PLANE_DATA (&sf, 0)
        + y * GST_VIDEO_FRAME_PLANE_STRIDE (&sf, 0),
        rgb.planes[0] + y * rgb.strides[0], (size_t) width * 3);
  gst_video_frame_unmap (&sf);
  GstBuffer *dst = gst_buffer_new_allocate (NULL, out.size, NULL);
  gst_video_frame_map (&sf, &in, src, GST_MAP_READ);
  gst_video_frame_map (&df, &out, dst, GST_MAP_WRITE);
  GstVideoConverter *conv = gst_video_converter_new (&in, &out, NULL);
  gst_video_converter_frame (conv, &sf, &df);
  gst_video_converter_free (conv);
  gst_video_frame_unmap (&df);
  gst_video_frame_unmap (&sf);
  gst_buffer_unref (src);
  GST_BUFFER_PTS (dst) = f * FRAME_NS;
  GST_BUFFER_DURATION (dst) = FRAME_NS;
  return dst;
}

static void
set_caps (GstHarness * h, GstVideoFormat format, int width, int height)
{
  gchar *caps = g_strdup_printf ("video/x-raw,format=%s,width=%d,height=%d,"
      "framerate=25/1", gst_video_format_to_string (format), width, height);
  gst_harness_set_src_caps_str (h, caps);
  g_free (caps);
}

static gchar *
targets_for (const ct_box * b)
{
  return g_strdup_printf ("targets=\"%.1f,%.1f,%.1f,%.1f\"", b->x, b->y,
      b->w, b->h);
}

/* The track metas (ours: they carry a "cornertrack" param) of a buffer. */
static GList *
track_metas (GstBuffer * buf)
{
  GList *out = NULL;
  gpointer state = NULL;
  GstMeta *m;
  while ((m = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) m;
    if (gst_video_region_of_interest_meta_get_param (roi, "cornertrack"))
      out = g_list_append (out, roi);
  }
  return out;
}

static ct_box
meta_box (const GstVideoRegionOfInterestMeta * roi)
{
  ct_box b = { roi->x, roi->y, roi->w, roi->h };
  return b;
}

/* The cornertrack element itself: gst_harness_new_parse wraps it in a bin. */
static GstElement *
tracker_of (GstHarness * h)
{
  if (!GST_IS_BIN (h->element))
    return h->element;
  GstElement *e = gst_bin_get_by_name (GST_BIN (h->element), "ct");
  gst_object_unref (e);         /* the bin keeps it alive */
  return e;
}

static GstHarness *
tracker_harness (scene * s, GstVideoFormat format, const gchar * extra)
{
  ct_box b = scene_truth (s, 0, 0);
  gchar *t = targets_for (&b);
  gchar *launch = g_strdup_printf ("cornertrack name=ct %s %s", t,
      extra ? extra : "");
  GstHarness *h = gst_harness_new_parse (launch);
  g_free (launch);
  g_free (t);
  set_caps (h, format, W, H);
  return h;
}

GST_START_TEST (test_meta_on_every_buffer)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = tracker_harness (s, GST_VIDEO_FORMAT_RGB, NULL);
  float worst = 1.0f;
  for (int f = 0; f < 60; f++) {
    GstBuffer *in = scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H);
    GstMapInfo before;
    gst_buffer_map (in, &before, GST_MAP_READ);
    guint8 *copy = g_memdup2 (before.data, before.size);
    gsize size = before.size;
    gst_buffer_unmap (in, &before);
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GList *metas = track_metas (out);
    fail_unless_equals_int (g_list_length (metas), 1);
    GstVideoRegionOfInterestMeta *roi = metas->data;
    fail_unless_equals_int (roi->id, 1);
    fail_unless_equals_string (g_quark_to_string (roi->roi_type), "object");
    GstStructure *p = gst_video_region_of_interest_meta_get_param (roi,
        "cornertrack");
    guint id;
    fail_unless (gst_structure_get_uint (p, "id", &id));
    fail_unless_equals_int (id, 1);
    fail_unless (gst_structure_has_field_typed (p, "state", G_TYPE_STRING));
    fail_unless (gst_structure_has_field_typed (p, "confidence",
            G_TYPE_DOUBLE));
    const GValue *corners = gst_structure_get_value (p, "corners");
    fail_unless (corners != NULL && GST_VALUE_HOLDS_ARRAY (corners));
    fail_unless_equals_int (gst_value_array_get_size (corners), 8);
    GstStructure *oid = gst_video_region_of_interest_meta_get_param (roi,
        "object_id");
    gint oid_id;
    fail_unless (oid != NULL && gst_structure_get_int (oid, "id", &oid_id));
    fail_unless_equals_int (oid_id, 1);
    float iou = box_iou (meta_box (roi), ct_box_clip (scene_truth (s, 0, f), W,
            H));
    worst = fminf (worst, iou);
    /* Pixels pass untouched. */
    GstMapInfo after;
    gst_buffer_map (out, &after, GST_MAP_READ);
    fail_unless_equals_int (after.size, size);
    fail_unless (memcmp (after.data, copy, size) == 0);
    gst_buffer_unmap (out, &after);
    g_free (copy);
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  GST_INFO ("worst IoU over 60 frames: %.3f", worst);
  fail_unless (worst >= 0.7f, "worst IoU %f", worst);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

typedef struct
{
  GstElement *element;
  gint frame;           /* frames pushed so far, atomic */
  ct_box box;           /* where to add */
  guint added;
  gboolean removed, removed_twice;
} remote;

static void
wait_for (remote * r, gint frame)
{
  while (g_atomic_int_get (&r->frame) < frame)
    g_usleep (1000);
}

static gpointer
remote_control (gpointer data)
{
  remote *r = data;
  wait_for (r, 5);
  g_signal_emit_by_name (r->element, "add-target", (gdouble) r->box.x,
      (gdouble) r->box.y, (gdouble) r->box.w, (gdouble) r->box.h, &r->added);
  wait_for (r, 25);
  g_signal_emit_by_name (r->element, "remove-target", r->added, &r->removed);
  g_signal_emit_by_name (r->element, "remove-target", r->added,
      &r->removed_twice);
  return NULL;
}

GST_START_TEST (test_add_remove_from_thread)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = gst_harness_new ("cornertrack");
  set_caps (h, GST_VIDEO_FORMAT_RGB, W, H);
  /* The object barely moves in 5 frames: its first box serves. */
  remote r = { h->element, 0, scene_truth (s, 0, 5), 0, FALSE, FALSE };
  GThread *thread = g_thread_new ("remote", remote_control, &r);
  int with_meta = 0, last_with_meta = -1;
  for (int f = 0; f < 40; f++) {
    GstBuffer *out = gst_harness_push_and_pull (h,
        scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H));
    g_atomic_int_set (&r.frame, f + 1);
    GList *metas = track_metas (out);
    if (metas != NULL) {
      with_meta++;
      last_with_meta = f;
      fail_unless_equals_int (((GstVideoRegionOfInterestMeta *)
              metas->data)->id, 1);
    }
    g_list_free (metas);
    gst_buffer_unref (out);
    /* Give the other thread its turn at the two moments it waits for. */
    if (f == 5 || f == 25)
      while (g_atomic_int_get (&r.frame) == f + 1
          && (f == 5 ? r.added == 0 : !r.removed))
        g_usleep (1000);
  }
  g_thread_join (thread);
  fail_unless_equals_int (r.added, 1);
  fail_unless (r.removed);
  fail_unless (!r.removed_twice);
  fail_unless (with_meta >= 15, "meta on %d buffers", with_meta);
  fail_unless (last_with_meta <= 26, "meta until frame %d", last_with_meta);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

GST_START_TEST (test_messages)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = tracker_harness (s, GST_VIDEO_FORMAT_RGB,
      "post-messages=true");
  GstBus *bus = gst_bus_new ();
  gst_element_set_bus (h->element, bus);
  for (int f = 0; f < 5; f++)
    gst_buffer_unref (gst_harness_push_and_pull (h,
            scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H)));
  for (int f = 0; f < 5; f++) {
    GstMessage *msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ELEMENT);
    fail_unless (msg != NULL, "no message for frame %d", f);
    const GstStructure *st = gst_message_get_structure (msg);
    fail_unless (gst_structure_has_name (st, "cornertrack"));
    guint64 ts, stream_time, running_time, duration;
    fail_unless (gst_structure_get_uint64 (st, "timestamp", &ts));
    fail_unless (gst_structure_get_uint64 (st, "stream-time", &stream_time));
    fail_unless (gst_structure_get_uint64 (st, "running-time",
            &running_time));
    fail_unless (gst_structure_get_uint64 (st, "duration", &duration));
    fail_unless_equals_uint64 (ts, f * FRAME_NS);
    fail_unless_equals_uint64 (stream_time, f * FRAME_NS);
    fail_unless_equals_uint64 (running_time, f * FRAME_NS);
    fail_unless_equals_uint64 (duration, FRAME_NS);
    const GValue *tracks = gst_structure_get_value (st, "tracks");
    fail_unless (tracks != NULL && GST_VALUE_HOLDS_ARRAY (tracks));
    fail_unless_equals_int (gst_value_array_get_size (tracks), 1);
    const GstStructure *t =
        gst_value_get_structure (gst_value_array_get_value (tracks, 0));
    guint id, x, y, w, hh;
    gdouble conf;
    fail_unless (gst_structure_get (t, "id", G_TYPE_UINT, &id, "x",
            G_TYPE_UINT, &x, "y", G_TYPE_UINT, &y, "w", G_TYPE_UINT, &w,
            "h", G_TYPE_UINT, &hh, "confidence", G_TYPE_DOUBLE, &conf, NULL));
    fail_unless_equals_int (id, 1);
    fail_unless (gst_structure_has_field_typed (t, "state", G_TYPE_STRING));
    ct_box got = { x, y, w, hh };
    fail_unless (box_iou (got, scene_truth (s, 0, f)) >= 0.7f);
    gst_message_unref (msg);
  }
  gst_element_set_bus (h->element, NULL);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

/* The box centres of 30 frames in one format. */
static void
run_format (GstVideoFormat format, ct_box * boxes, int n)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = tracker_harness (s, format, NULL);
  for (int f = 0; f < n; f++) {
    GstBuffer *out = gst_harness_push_and_pull (h,
        scene_buffer (s, f, format, W, H));
    GList *metas = track_metas (out);
    fail_unless (metas != NULL, "%s: no track at frame %d",
        gst_video_format_to_string (format), f);
    boxes[f] = meta_box (metas->data);
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  scene_free (s);
}

GST_START_TEST (test_formats_agree)
{
  static const GstVideoFormat formats[] = {
    GST_VIDEO_FORMAT_BGR, GST_VIDEO_FORMAT_RGBx, GST_VIDEO_FORMAT_BGRx,
    GST_VIDEO_FORMAT_xRGB, GST_VIDEO_FORMAT_xBGR, GST_VIDEO_FORMAT_RGBA,
    GST_VIDEO_FORMAT_BGRA, GST_VIDEO_FORMAT_ARGB, GST_VIDEO_FORMAT_ABGR,
    GST_VIDEO_FORMAT_I420, GST_VIDEO_FORMAT_NV12, GST_VIDEO_FORMAT_YUY2,
  };
  enum { N = 30 };
  ct_box ref[N], got[N];
  run_format (GST_VIDEO_FORMAT_RGB, ref, N);
  for (guint k = 0; k < G_N_ELEMENTS (formats); k++) {
    run_format (formats[k], got, N);
    float worst = 0;
    for (int f = 0; f < N; f++)
      worst = fmaxf (worst, box_centre_error (ref[f], got[f]));
    /* Packed formats carry the same pixels and must give the same tracks;
     * 4:2:0 and 4:2:2 formats carry chroma at half resolution, so the
     * colours at the object's rim differ, and the colour search follows the
     * colours. */
    gboolean subsampled = formats[k] == GST_VIDEO_FORMAT_I420
        || formats[k] == GST_VIDEO_FORMAT_NV12
        || formats[k] == GST_VIDEO_FORMAT_YUY2;
    float tolerance = subsampled ? 3.0f : 0.01f;
    GST_INFO ("%s: largest centre difference from RGB %.2f px",
        gst_video_format_to_string (formats[k]), worst);
    fail_unless (worst <= tolerance, "%s differs from RGB by %.2f px",
        gst_video_format_to_string (formats[k]), worst);
  }
}

GST_END_TEST;

GST_START_TEST (test_resolution_change)
{
  /* The same motion at twice the size from frame 20: the target is scaled
   * with the frame and followed on. */
  scene *small = one_object (W, H, 1.0f), *big = one_object (2 * W, 2 * H,
      2.0f);
  GstHarness *h = tracker_harness (small, GST_VIDEO_FORMAT_RGB, NULL);
  ct_box last = { 0, 0, 0, 0 };
  for (int f = 0; f < 40; f++) {
    gboolean is_big = f >= 20;
    if (f == 20)
      set_caps (h, GST_VIDEO_FORMAT_RGB, 2 * W, 2 * H);
    GstBuffer *out = gst_harness_push_and_pull (h,
        scene_buffer (is_big ? big : small, f, GST_VIDEO_FORMAT_RGB,
            is_big ? 2 * W : W, is_big ? 2 * H : H));
    GList *metas = track_metas (out);
    fail_unless_equals_int (g_list_length (metas), 1);
    ct_box b = meta_box (metas->data);
    if (f == 20) {
      /* Scaled from the last small box. */
      fail_unless (fabsf (b.w - 2 * last.w) <= 2.0f, "w %f after %f", b.w,
          last.w);
      fail_unless (fabsf (b.x - 2 * last.x) <= 2.0f);
    }
    float iou = box_iou (b, scene_truth (is_big ? big : small, 0, f));
    fail_unless (iou >= 0.6f, "IoU %f at frame %d", iou, f);
    last = b;
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  scene_free (small);
  scene_free (big);
}

GST_END_TEST;

GST_START_TEST (test_flush_starts_afresh)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = tracker_harness (s, GST_VIDEO_FORMAT_RGB, NULL);
  ct_box last = { 0, 0, 0, 0 };
  for (int f = 0; f < 10; f++) {
    GstBuffer *out = gst_harness_push_and_pull (h,
        scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H));
    GList *metas = track_metas (out);
    last = meta_box (metas->data);
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  fail_unless (gst_harness_push_event (h, gst_event_new_flush_start ()));
  fail_unless (gst_harness_push_event (h, gst_event_new_flush_stop (TRUE)));
  GstSegment seg;
  gst_segment_init (&seg, GST_FORMAT_TIME);
  fail_unless (gst_harness_push_event (h, gst_event_new_segment (&seg)));
  /* After the jump the object is 30 frames on. Tracking across the jump
   * would move the box; starting afresh re-initialises it in its last box. */
  GstBuffer *out = gst_harness_push_and_pull (h,
      scene_buffer (s, 40, GST_VIDEO_FORMAT_RGB, W, H));
  GList *metas = track_metas (out);
  fail_unless_equals_int (g_list_length (metas), 1);
  ct_box b = meta_box (metas->data);
  fail_unless (box_iou (b, last) >= 0.95f, "box moved across the flush");
  g_list_free (metas);
  gst_buffer_unref (out);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

static gchar *
start_error (const gchar * targets)
{
  GstElement *e = gst_element_factory_make ("cornertrack", NULL);
  g_object_set (e, "targets", targets, NULL);
  GstBus *bus = gst_bus_new ();
  gst_element_set_bus (e, bus);
  GstStateChangeReturn ret = gst_element_set_state (e, GST_STATE_PAUSED);
  gchar *text = NULL;
  GstMessage *msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ERROR);
  if (msg != NULL) {
    GError *err = NULL;
    gst_message_parse_error (msg, &err, NULL);
    text = g_strdup (err->message);
    g_error_free (err);
    gst_message_unref (msg);
  }
  if (text != NULL)
    fail_unless_equals_int (ret, GST_STATE_CHANGE_FAILURE);
  gst_element_set_state (e, GST_STATE_NULL);
  gst_element_set_bus (e, NULL);
  gst_object_unref (bus);
  gst_object_unref (e);
  return text;
}

GST_START_TEST (test_bad_targets)
{
  gchar *text = start_error ("garbage");
  fail_unless (text != NULL && strstr (text, "targets") != NULL, "%s", text);
  fail_unless (strstr (text, "garbage") != NULL, "%s", text);
  g_free (text);
  text = start_error ("10,10,0,5");
  fail_unless (text != NULL && strstr (text, "1 px") != NULL, "%s", text);
  g_free (text);
  /* Under a pixel, and past what a float holds, fail the start too. */
  text = start_error ("0.4,0.4,0.4,0.4");
  fail_unless (text != NULL && strstr (text, "1 px") != NULL, "%s", text);
  g_free (text);
  text = start_error ("0,0,1e39,1e39");
  fail_unless (text != NULL && strstr (text, "x,y,w,h") != NULL, "%s", text);
  g_free (text);
  text = start_error ("10,10,20,20;30,30,40");
  fail_unless (text != NULL && strstr (text, "target 2") != NULL, "%s", text);
  g_free (text);
  /* A good string starts, and so does a trailing ';'. */
  fail_unless (start_error ("10,10,20,20; 30.5, 30, 40, 12;") == NULL);
}

GST_END_TEST;

GST_START_TEST (test_box_outside_frame_warns)
{
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = gst_harness_new_parse ("cornertrack name=ct "
      "targets=\"1000,1000,20,20\"");
  GstBus *bus = gst_bus_new ();
  gst_element_set_bus (h->element, bus);
  set_caps (h, GST_VIDEO_FORMAT_RGB, W, H);
  GstBuffer *out = gst_harness_push_and_pull (h,
      scene_buffer (s, 0, GST_VIDEO_FORMAT_RGB, W, H));
  fail_unless (track_metas (out) == NULL);
  gst_buffer_unref (out);
  GstMessage *msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL);
  GError *err = NULL;
  gst_message_parse_warning (msg, &err, NULL);
  fail_unless (strstr (err->message, "outside") != NULL, "%s", err->message);
  g_error_free (err);
  gst_message_unref (msg);
  /* So is an add-target box with no area, and it returns 0. */
  guint id = 7;
  g_signal_emit_by_name (tracker_of (h), "add-target", 10.0, 10.0, 0.0, 5.0,
      &id);
  fail_unless_equals_int (id, 0);
  gst_element_set_bus (h->element, NULL);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

static void
add_roi (GstBuffer * buf, const gchar * type, ct_box b)
{
  gst_buffer_add_video_region_of_interest_meta (buf, type, (guint) b.x,
      (guint) b.y, (guint) b.w, (guint) b.h);
}

GST_START_TEST (test_init_from_meta)
{
  /* Three objects; the first is started by the targets property, the other
   * two are announced upstream as "face" every frame, and a fourth ROI of
   * another type must be ignored. */
  scene_object objs[3] = {
    { 70, 80, 1.0f, 0.0f, 50, 40, 1.0f, 0.0f, 41 },
    { 250, 80, -1.0f, 0.0f, 50, 40, 1.0f, 0.0f, 42 },
    { 170, 210, 0.5f, 0.0f, 50, 40, 1.0f, 0.0f, 43 },
  };
  scene *s = scene_of (W, H, 8, objs, 3);
  ct_box start = scene_truth (s, 0, 0);
  gchar *t = targets_for (&start);
  gchar *launch = g_strdup_printf ("cornertrack init-from-meta=face "
      "probation=1 %s", t);
  GstHarness *h = gst_harness_new_parse (launch);
  g_free (launch);
  g_free (t);
  set_caps (h, GST_VIDEO_FORMAT_RGB, W, H);
  GHashTable *ids = g_hash_table_new (NULL, NULL);
  for (int f = 0; f < 10; f++) {
    GstBuffer *in = scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H);
    for (int i = 0; i < 3; i++)
      add_roi (in, "face", scene_truth (s, i, f));
    ct_box other = { 10, 250, 30, 30 };
    add_roi (in, "other", other);
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GList *metas = track_metas (out);
    fail_unless_equals_int (g_list_length (metas), 3);
    for (GList * l = metas; l; l = l->next)
      g_hash_table_add (ids, GINT_TO_POINTER (((GstVideoRegionOfInterestMeta
                      *) l->data)->id));
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  /* One track for each object over all ten frames: none started twice. */
  fail_unless_equals_int (g_hash_table_size (ids), 3);
  g_hash_table_unref (ids);
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

GST_START_TEST (test_detections_probation)
{
  /* detections=motion with probation 3: an object detected on every frame
   * is published from the third frame on, with one id; frames that carry
   * no meta are tracked only and keep it. */
  scene *s = one_object (W, H, 1.0f);
  GstHarness *h = gst_harness_new_parse ("cornertrack detections=motion "
      "probation=3");
  set_caps (h, GST_VIDEO_FORMAT_RGB, W, H);
  guint id = 0;
  for (int f = 0; f < 12; f++) {
    GstBuffer *in = scene_buffer (s, f, GST_VIDEO_FORMAT_RGB, W, H);
    if (f < 6)
      add_roi (in, "motion", scene_truth (s, 0, f));
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GList *metas = track_metas (out);
    fail_unless_equals_int (g_list_length (metas), f >= 2 ? 1 : 0);
    if (metas != NULL) {
      GstVideoRegionOfInterestMeta *m = metas->data;
      if (id == 0)
        id = m->id;
      fail_unless_equals_int (m->id, id);
    }
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  scene_free (s);
}

GST_END_TEST;

GST_START_TEST (test_overlay_draws)
{
  scene *s = one_object (W, H, 1.0f);
  ct_box b = scene_truth (s, 0, 0);
  gchar *t = targets_for (&b);
  /* Without corners and trail, only the outline and the id are drawn. */
  gchar *launch = g_strdup_printf ("cornertrack %s ! cornertrackoverlay "
      "draw-corners=false trail-length=0", t);
  g_free (t);
  static const GstVideoFormat formats[] = { GST_VIDEO_FORMAT_RGB,
    GST_VIDEO_FORMAT_BGRx, GST_VIDEO_FORMAT_I420, GST_VIDEO_FORMAT_NV12,
    GST_VIDEO_FORMAT_GRAY8
  };
  for (guint k = 0; k < G_N_ELEMENTS (formats); k++) {
    GstHarness *h = gst_harness_new_parse (launch);
    set_caps (h, formats[k], W, H);
    GstBuffer *in = scene_buffer (s, 0, formats[k], W, H);
    GstBuffer *ref = gst_buffer_copy_deep (in);
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GList *metas = track_metas (out);
    fail_unless (metas != NULL);
    GstVideoRegionOfInterestMeta *roi = metas->data;
    GstVideoInfo info;
    gst_video_info_set_format (&info, formats[k], W, H);
    GstVideoFrame a, c;
    gst_video_frame_map (&a, &info, ref, GST_MAP_READ);
    gst_video_frame_map (&c, &info, out, GST_MAP_READ);
    /* The box's top edge changed, a row well inside it did not. */
    const guint8 *pa = GST_VIDEO_FRAME_PLANE_DATA (&a, 0);
    const guint8 *pc = GST_VIDEO_FRAME_PLANE_DATA (&c, 0);
    gint stride = GST_VIDEO_FRAME_PLANE_STRIDE (&a, 0);
    gint ps = GST_VIDEO_FRAME_COMP_PSTRIDE (&a, 0);
    int changed = 0, inside_changed = 0;
    for (guint x = roi->x + 10; x < roi->x + roi->w - 10; x++) {
      changed += pa[roi->y * stride + x * ps] != pc[roi->y * stride + x * ps];
      guint y = roi->y + roi->h / 2;
      inside_changed += memcmp (pa + y * stride + x * ps,
          pc + y * stride + x * ps, ps) != 0 && abs ((int) x - (int)
          (roi->x + roi->w / 2)) > 4;
    }
    fail_unless (changed > (int) (roi->w - 20) / 2, "%s: edge not drawn",
        gst_video_format_to_string (formats[k]));
    fail_unless (inside_changed <= 4, "%s: drew inside the box",
        gst_video_format_to_string (formats[k]));
    gst_video_frame_unmap (&a);
    gst_video_frame_unmap (&c);
    g_list_free (metas);
    gst_buffer_unref (out);
    gst_buffer_unref (ref);
    gst_harness_teardown (h);
  }
  g_free (launch);
  scene_free (s);
}

GST_END_TEST;

GST_START_TEST (test_unsupported_format)
{
  GstHarness *h = gst_harness_new ("cornertrack");
  gst_harness_set_src_caps_str (h,
      "video/x-raw,format=UYVY,width=64,height=64,framerate=25/1");
  GstBuffer *buf = gst_buffer_new_allocate (NULL, 64 * 64, NULL);
  fail_unless_equals_int (gst_harness_push (h, buf), GST_FLOW_NOT_NEGOTIATED);
  gst_harness_teardown (h);
}

GST_END_TEST;

GST_START_TEST (test_overlay_roi_type)
{
  /* roi-type=object draws cornertrack's tracks, not the motion meta of a
   * detector; the default draws both. */
  scene *s = one_object (W, H, 1.0f);
  ct_box b = { 40, 40, 60, 50 };
  for (int filtered = 0; filtered < 2; filtered++) {
    GstHarness *h = gst_harness_new_parse (filtered
        ? "cornertrackoverlay roi-type=object" : "cornertrackoverlay");
    set_caps (h, GST_VIDEO_FORMAT_RGB, W, H);
    GstBuffer *in = scene_buffer (s, 0, GST_VIDEO_FORMAT_RGB, W, H);
    add_roi (in, "motion", b);
    GstBuffer *ref = gst_buffer_copy_deep (in);
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GstMapInfo a, c;
    gst_buffer_map (ref, &a, GST_MAP_READ);
    gst_buffer_map (out, &c, GST_MAP_READ);
    gboolean same = a.size == c.size && memcmp (a.data, c.data, a.size) == 0;
    gst_buffer_unmap (ref, &a);
    gst_buffer_unmap (out, &c);
    fail_unless (same == filtered, "roi-type %s: drawn %d",
        filtered ? "object" : "(all)", !same);
    gst_buffer_unref (out);
    gst_buffer_unref (ref);
    gst_harness_teardown (h);
  }
  scene_free (s);
}

GST_END_TEST;

GST_START_TEST (test_properties)
{
  /* Defaults are the library's, and every tracker property lands in its
   * own field: set distinct values and read them back. */
  GstElement *e = gst_element_factory_make ("cornertrack", NULL);
  ct_params def;
  ct_params_init (&def);
  gint n_corners, max_features;
  gdouble alpha;
  gboolean correction;
  g_object_get (e, "n-corners", &n_corners, "alpha", &alpha,
      "max-features", &max_features, "proposal-correction", &correction,
      NULL);
  fail_unless_equals_int (n_corners, def.n_corners);
  fail_unless_equals_float (alpha, def.alpha);
  fail_unless_equals_int (max_features, def.klt.max_features);
  fail_unless_equals_int (correction, def.proposal_correction);
  static const gchar *ints[] = { "n-corners", "n-particles", "tra",
    "max-targets", "lost-timeout", "max-features", "n-threads"
  };
  static const gchar *doubles[] = { "alpha", "sigma", "patch-radius",
    "resample-threshold"
  };
  static const gdouble values[] = { 0.25, 0.5, 2.0, 3.0 };
  for (guint i = 0; i < G_N_ELEMENTS (ints); i++)
    g_object_set (e, ints[i], (gint) (3 + i), NULL);
  for (guint i = 0; i < G_N_ELEMENTS (doubles); i++)
    g_object_set (e, doubles[i], values[i], NULL);
  g_object_set (e, "proposal-correction", TRUE, "camera-motion", TRUE,
      "keypoint-recovery", !def.keypoint_recovery, NULL);
  for (guint i = 0; i < G_N_ELEMENTS (ints); i++) {
    gint v;
    g_object_get (e, ints[i], &v, NULL);
    fail_unless_equals_int (v, 3 + i);
  }
  for (guint i = 0; i < G_N_ELEMENTS (doubles); i++) {
    gdouble v;
    g_object_get (e, doubles[i], &v, NULL);
    fail_unless_equals_float (v, values[i]);
  }
  gboolean camera, recovery;
  g_object_get (e, "proposal-correction", &correction, "camera-motion",
      &camera, "keypoint-recovery", &recovery, NULL);
  fail_unless (correction);
  fail_unless (camera);
  fail_unless_equals_int (recovery, !def.keypoint_recovery);
  /* n-threads: 0 for the cores, up to the library's limit. */
  GParamSpecInt *threads = G_PARAM_SPEC_INT (g_object_class_find_property
      (G_OBJECT_GET_CLASS (e), "n-threads"));
  fail_unless_equals_int (threads->minimum, 0);
  fail_unless_equals_int (threads->maximum, CT_MAX_THREADS);
  fail_unless_equals_int (threads->default_value, def.n_threads);
  gst_object_unref (e);
}

GST_END_TEST;

GST_START_TEST (test_property_ranges)
{
  /* Every tracker field the element exposes offers the library's range and
   * refuses a value past either end; the detection ones are all there. */
  GstElement *e = gst_element_factory_make ("cornertrack", NULL);
  GObjectClass *k = G_OBJECT_GET_CLASS (e);
  static const gchar *required[] = { "probation", "detection-iou",
    "detection-gain", "reid-timeout", "auto-init", "model-update",
    "colour-model", "perspective"
  };
  for (guint i = 0; i < G_N_ELEMENTS (required); i++)
    fail_unless (g_object_class_find_property (k, required[i]) != NULL,
        "no %s", required[i]);
  int n;
  const ct_param_range *r = ct_params_ranges (&n);
  int exposed = 0;
  for (int i = 0; i < n; i++) {
    const gchar *field = g_str_has_prefix (r[i].name, "klt.")
        ? r[i].name + 4 : r[i].name;
    gchar *name = g_strdelimit (g_strdup (field), "_", '-');
    GParamSpec *ps = g_object_class_find_property (k, name);
    if (ps != NULL && (ps->value_type == G_TYPE_INT
            || ps->value_type == G_TYPE_DOUBLE)) {
      exposed++;
      gdouble lo, hi;
      if (ps->value_type == G_TYPE_INT) {
        lo = G_PARAM_SPEC_INT (ps)->minimum;
        hi = G_PARAM_SPEC_INT (ps)->maximum;
      } else {
        lo = G_PARAM_SPEC_DOUBLE (ps)->minimum;
        hi = G_PARAM_SPEC_DOUBLE (ps)->maximum;
      }
      fail_unless (lo == r[i].min && hi == r[i].max, "%s: [%g, %g], not "
          "[%g, %g]", name, lo, hi, r[i].min, r[i].max);
      gdouble step = ps->value_type == G_TYPE_INT ? 1.0 : 1e-3;
      for (int end = 0; end < 2; end++) {
        GValue v = G_VALUE_INIT;
        g_value_init (&v, ps->value_type);
        gdouble bad = end ? hi + step : lo - step;
        if (ps->value_type == G_TYPE_INT)
          g_value_set_int (&v, (gint) bad);
        else
          g_value_set_double (&v, bad);
        fail_unless (g_param_value_validate (ps, &v), "%s=%g accepted",
            name, bad);
        g_value_unset (&v);
      }
    }
    g_free (name);
  }
  fail_unless (exposed >= 15, "only %d tracker properties", exposed);
  /* These enums default as the library does, take their last value by its
   * nick, and refuse the value past it. */
  ct_params def;
  ct_params_init (&def);
  static const struct {
    const gchar *name, *nick;
    gint last, def;
  } enums[] = {
    {"auto-init", "motion", CT_AUTO_INIT_MOTION, CT_AUTO_INIT_OFF},
    {"colour-model", "both", CT_COLOUR_MODEL_BOTH, CT_COLOUR_MODEL_BOTH},
  };
  fail_unless_equals_int (def.auto_init, enums[0].def);
  fail_unless_equals_int (def.colour_model, enums[1].def);
  for (guint i = 0; i < G_N_ELEMENTS (enums); i++) {
    GParamSpec *ps = g_object_class_find_property (k, enums[i].name);
    fail_unless_equals_int (G_PARAM_SPEC_ENUM (ps)->default_value,
        enums[i].def);
    GValue v = G_VALUE_INIT;
    g_value_init (&v, ps->value_type);
    g_value_set_enum (&v, enums[i].last);
    fail_if (g_param_value_validate (ps, &v));
    g_value_set_enum (&v, enums[i].last + 1);
    fail_unless (g_param_value_validate (ps, &v), "%s=%d accepted",
        enums[i].name, enums[i].last + 1);
    g_value_unset (&v);
    gint mode;
    gst_util_set_object_arg (G_OBJECT (e), enums[i].name, enums[i].nick);
    g_object_get (e, enums[i].name, &mode, NULL);
    fail_unless_equals_int (mode, enums[i].last);
  }
  /* A boolean defaults as the library does, and is set by its word. */
  GParamSpec *ps = g_object_class_find_property (k, "perspective");
  fail_unless_equals_int (G_PARAM_SPEC_BOOLEAN (ps)->default_value,
      def.perspective);
  gboolean on;
  gst_util_set_object_arg (G_OBJECT (e), "perspective", "false");
  g_object_get (e, "perspective", &on, NULL);
  fail_if (on);
  gst_object_unref (e);
}

GST_END_TEST;

static Suite *
cornertrack_suite (void)
{
  Suite *s = suite_create ("cornertrack");
  TCase *tc = tcase_create ("element");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_meta_on_every_buffer);
  tcase_add_test (tc, test_add_remove_from_thread);
  tcase_add_test (tc, test_messages);
  tcase_add_test (tc, test_formats_agree);
  tcase_add_test (tc, test_resolution_change);
  tcase_add_test (tc, test_flush_starts_afresh);
  tcase_add_test (tc, test_bad_targets);
  tcase_add_test (tc, test_box_outside_frame_warns);
  tcase_add_test (tc, test_init_from_meta);
  tcase_add_test (tc, test_detections_probation);
  tcase_add_test (tc, test_overlay_draws);
  tcase_add_test (tc, test_overlay_roi_type);
  tcase_add_test (tc, test_unsupported_format);
  tcase_add_test (tc, test_properties);
  tcase_add_test (tc, test_property_ranges);
  suite_add_tcase (s, tc);
  return s;
}

GST_CHECK_MAIN (cornertrack);
