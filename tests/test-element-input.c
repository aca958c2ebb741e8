/* The cornertrack element against hostile input (issue 10's reproducers):
 * boxes it cannot take, bus handlers that call back into it, floods of
 * boxes, settings changed while it runs, caps it cannot take, one-channel
 * video, and foreign meta for the overlay. */
#include <math.h>
#include <string.h>

#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include "scene.h"

#define W 160
#define H 120

static GstElement *
tracker_of (GstHarness * h)
{
  GstElement *e = gst_bin_get_by_name (GST_BIN (h->element), "ct");
  gst_object_unref (e);         /* the bin keeps it alive */
  return e;
}

static void
set_caps (GstHarness * h, const gchar * format, int width, int height)
{
  gchar *caps = g_strdup_printf ("video/x-raw,format=%s,width=%d,height=%d,"
      "framerate=25/1", format, width, height);
  gst_harness_set_src_caps_str (h, caps);
  g_free (caps);
}

/* A textured gray frame: KLT finds corners in it. */
static GstBuffer *
gray_buffer (int width, int height, int bpp, int shift)
{
  GstBuffer *buf = gst_buffer_new_allocate (NULL, (gsize) width * height * bpp,
      NULL);
  GstMapInfo map;
  gst_buffer_map (buf, &map, GST_MAP_WRITE);
  for (int y = 0; y < height; y++)
    for (int x = 0; x < width; x++) {
      guint8 v = (((x + shift) / 8 + y / 8) % 2) ? 200 : 40;
      memset (map.data + ((gsize) y * width + x) * bpp, v, bpp);
    }
  gst_buffer_unmap (buf, &map);
  return buf;
}

static gint
count_tracks (GstBuffer * buf)
{
  gint n = 0;
  gpointer state = NULL;
  while (gst_buffer_iterate_meta_filtered (buf, &state,
          GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE) != NULL)
    n++;
  return n;
}

/* The warnings on bus, their texts joined. */
static gchar *
warnings (GstBus * bus, gint * count)
{
  GString *all = g_string_new (NULL);
  GstMessage *msg;
  *count = 0;
  while ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_WARNING)) != NULL) {
    GError *err = NULL;
    gst_message_parse_warning (msg, &err, NULL);
    g_string_append_printf (all, "%s\n", err->message);
    (*count)++;
    g_error_free (err);
    gst_message_unref (msg);
  }
  return g_string_free (all, FALSE);
}

static GstHarness *
harness_with_bus (const gchar * launch, GstBus ** bus)
{
  GstHarness *h = gst_harness_new_parse (launch);
  *bus = gst_bus_new ();
  gst_element_set_bus (h->element, *bus);
  return h;
}

static void
teardown (GstHarness * h, GstBus * bus)
{
  gst_element_set_bus (h->element, NULL);
  gst_object_unref (bus);
  gst_harness_teardown (h);
}

static GstBusSyncReply
read_stats_on_warning (GstBus * bus, GstMessage * msg, gpointer data)
{
  if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_WARNING) {
    GstStructure *stats = NULL;
    g_object_get (GST_MESSAGE_SRC (msg), "stats", &stats, NULL);
    if (stats != NULL) {
      g_atomic_int_inc ((gint *) data);
      gst_structure_free (stats);
    }
  }
  return GST_BUS_PASS;
}

GST_START_TEST (test_bus_handler_may_call_back)
{
  /* Reading stats from a sync handler of cornertrack's own warning used to
   * deadlock: the warning was posted under the element's lock. */
  GstBus *bus;
  GstHarness *h = harness_with_bus ("cornertrack name=ct "
      "targets=\"1000,1000,10,10\"", &bus);
  gint seen = 0;
  gst_bus_set_sync_handler (bus, read_stats_on_warning, &seen, NULL);
  set_caps (h, "GRAY8", W, H);
  GstBuffer *out = gst_harness_push_and_pull (h, gray_buffer (W, H, 1, 0));
  gst_buffer_unref (out);
  guint id = 1;
  g_signal_emit_by_name (tracker_of (h), "add-target", 500.0, 10.0, 10.0,
      10.0, &id);
  fail_unless_equals_int (id, 0);
  fail_unless (g_atomic_int_get (&seen) >= 2, "handler ran %d times", seen);
  gst_bus_set_sync_handler (bus, NULL, NULL, NULL);
  teardown (h, bus);
}

GST_END_TEST;

GST_START_TEST (test_boxes_before_caps)
{
  /* In PAUSED before any caps the frame is unknown: a box the library
   * cannot hold is refused at once, one outside the frame when caps
   * arrive. Neither crashes or is published. */
  GstBus *bus;
  GstHarness *h = harness_with_bus ("cornertrack name=ct", &bus);
  GstElement *ct = tracker_of (h);
  gst_element_set_state (h->element, GST_STATE_PAUSED);
  guint far = 1, outside = 0, inside = 0;
  g_signal_emit_by_name (ct, "add-target", 3e9, 10.0, 10.0, 10.0, &far);
  g_signal_emit_by_name (ct, "add-target", 1000.0, 10.0, 10.0, 10.0,
      &outside);
  g_signal_emit_by_name (ct, "add-target", 40.0, 30.0, 30.0, 30.0, &inside);
  fail_unless_equals_int (far, 0);
  fail_unless (outside != 0 && inside != 0);
  gint n;
  gchar *text = warnings (bus, &n);
  fail_unless (n == 1 && strstr (text, "2^24") != NULL, "%s", text);
  g_free (text);
  set_caps (h, "GRAY8", W, H);
  GstBuffer *out = gst_harness_push_and_pull (h, gray_buffer (W, H, 1, 0));
  fail_unless_equals_int (count_tracks (out), 1);
  gst_buffer_unref (out);
  text = warnings (bus, &n);
  fail_unless (n == 1 && strstr (text, "outside the 160x120") != NULL, "%s",
      text);
  g_free (text);
  teardown (h, bus);
}

GST_END_TEST;

GST_START_TEST (test_one_warning_for_many_boxes)
{
  GString *t = g_string_new ("targets=\"");
  for (int i = 0; i < 5000; i++)
    g_string_append_printf (t, "%d,5000,10,10;", i);
  g_string_append (t, "\"");
  gchar *launch = g_strdup_printf ("cornertrack name=ct %s", t->str);
  g_string_free (t, TRUE);
  GstBus *bus;
  GstHarness *h = harness_with_bus (launch, &bus);
  g_free (launch);
  set_caps (h, "GRAY8", W, H);
  gst_buffer_unref (gst_harness_push_and_pull (h, gray_buffer (W, H, 1, 0)));
  gint n;
  gchar *text = warnings (bus, &n);
  fail_unless (n == 1 && strstr (text, "5000 target boxes") != NULL, "%s",
      text);
  g_free (text);
  teardown (h, bus);
}

GST_END_TEST;

GST_START_TEST (test_one_warning_a_frame_for_many_metas)
{
  /* 1000 upstream boxes, room for 64 tracks: one summary a frame. */
  GstBus *bus;
  GstHarness *h = harness_with_bus ("cornertrack name=ct "
      "init-from-meta=motion", &bus);
  set_caps (h, "GRAY8", W, H);
  for (int f = 0; f < 2; f++) {
    GstBuffer *in = gray_buffer (W, H, 1, f);
    for (int i = 0; i < 1000; i++)
      gst_buffer_add_video_region_of_interest_meta (in, "motion",
          (i * 7) % (W - 4), (i * 13) % (H - 4), 2, 2);
    gst_buffer_unref (gst_harness_push_and_pull (h, in));
    gint n;
    gchar *text = warnings (bus, &n);
    fail_unless_equals_int (n, 1);
    fail_unless (strstr (text, "target boxes ignored") != NULL, "%s", text);
    g_free (text);
  }
  teardown (h, bus);
}

GST_END_TEST;

GST_START_TEST (test_start_only_properties_refused_while_running)
{
  GstBus *bus;
  GstHarness *h = harness_with_bus ("cornertrack name=ct", &bus);
  GstElement *ct = tracker_of (h);
  set_caps (h, "GRAY8", W, H);
  gst_buffer_unref (gst_harness_push_and_pull (h, gray_buffer (W, H, 1, 0)));
  gint before, after;
  g_object_get (ct, "n-particles", &before, NULL);
  g_object_set (ct, "n-particles", before + 1, NULL);
  g_object_get (ct, "n-particles", &after, NULL);
  fail_unless_equals_int (after, before);
  gint n;
  gchar *text = warnings (bus, &n);
  fail_unless (n == 1 && strstr (text, "n-particles") != NULL, "%s", text);
  g_free (text);
  /* Properties that apply at once still do. */
  g_object_set (ct, "roi-type", "person", NULL);
  gchar *type = NULL;
  g_object_get (ct, "roi-type", &type, NULL);
  fail_unless_equals_string (type, "person");
  g_free (type);
  teardown (h, bus);
}

GST_END_TEST;

GST_START_TEST (test_frames_too_wide_are_refused_by_caps)
{
  GstHarness *h = gst_harness_new ("cornertrack");
  GstCaps *wide = gst_caps_from_string ("video/x-raw,format=GRAY8,"
      "width=40000,height=8,framerate=25/1");
  GstCaps *ok = gst_caps_from_string ("video/x-raw,format=GRAY8,"
      "width=32768,height=8,framerate=25/1");
  GstPad *sink = gst_element_get_static_pad (h->element, "sink");
  fail_if (gst_pad_query_accept_caps (sink, wide));
  fail_unless (gst_pad_query_accept_caps (sink, ok));
  gst_object_unref (sink);
  gst_caps_unref (wide);
  gst_caps_unref (ok);
  gst_harness_teardown (h);
}

GST_END_TEST;

/* The centre of the single track after n frames of a checkerboard moving
 * 1 px a frame, in format (GRAY8 or the same gray as RGB). */
static gfloat
moving_centre (const gchar * format, int bpp, int n)
{
  GstHarness *h = gst_harness_new_parse ("cornertrack name=ct "
      "targets=\"40,30,48,48\"");
  set_caps (h, format, W, H);
  gfloat cx = -1;
  for (int f = 0; f < n; f++) {
    GstBuffer *out = gst_harness_push_and_pull (h,
        gray_buffer (W, H, bpp, f));
    gpointer state = NULL;
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *)
        gst_buffer_iterate_meta_filtered (out, &state,
        GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE);
    fail_unless (roi != NULL, "%s: no track at frame %d", format, f);
    cx = roi->x + roi->w / 2.0f;
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  return cx;
}

GST_START_TEST (test_gray8_tracks)
{
  /* The pattern moves left 1 px a frame: after 20 frames the box centre,
   * 64 at the start, is near 45, in GRAY8 as in RGB. */
  gfloat gray = moving_centre ("GRAY8", 1, 21);
  gfloat rgb = moving_centre ("RGB", 3, 21);
  GST_INFO ("centre after 20 frames: GRAY8 %.2f, RGB %.2f", gray, rgb);
  fail_unless (fabsf (gray - 44.0f) <= 2.0f, "GRAY8 centre %.2f", gray);
  fail_unless (fabsf (rgb - 44.0f) <= 2.0f, "RGB centre %.2f", rgb);
}

GST_END_TEST;

GST_START_TEST (test_overlay_clips_foreign_boxes)
{
  /* A box 2^31 - 1 wide from another element: drawn clipped, at once. */
  GstHarness *h = gst_harness_new ("cornertrackoverlay");
  set_caps (h, "GRAY8", 64, 48);
  for (int f = 0; f < 3; f++) {
    GstBuffer *in = gst_buffer_new_allocate (NULL, 64 * 48, NULL);
    gst_buffer_memset (in, 0, 0, 64 * 48);
    GstVideoRegionOfInterestMeta *roi =
        gst_buffer_add_video_region_of_interest_meta (in, "other", 10, 5,
        G_MAXINT, G_MAXINT);
    roi->id = 3;
    GstBuffer *out = gst_harness_push_and_pull (h, in);
    GstMapInfo map;
    gst_buffer_map (out, &map, GST_MAP_READ);
    /* The left edge is drawn; left of it nothing is. */
    fail_unless (map.data[20 * 64 + 10] != 0);
    fail_unless (map.data[20 * 64 + 5] == 0);
    gst_buffer_unmap (out, &map);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
}

GST_END_TEST;

static Suite *
input_suite (void)
{
  Suite *s = suite_create ("cornertrack-input");
  TCase *tc = tcase_create ("hostile");
  tcase_set_timeout (tc, 120);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_bus_handler_may_call_back);
  tcase_add_test (tc, test_boxes_before_caps);
  tcase_add_test (tc, test_one_warning_for_many_boxes);
  tcase_add_test (tc, test_one_warning_a_frame_for_many_metas);
  tcase_add_test (tc, test_start_only_properties_refused_while_running);
  tcase_add_test (tc, test_frames_too_wide_are_refused_by_caps);
  tcase_add_test (tc, test_gray8_tracks);
  tcase_add_test (tc, test_overlay_clips_foreign_boxes);
  return s;
}

GST_CHECK_MAIN (input);
