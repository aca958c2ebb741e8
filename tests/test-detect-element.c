/* The cornertrackdetect element under GstHarness: a square moving over a
 * static textured background. */
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include "scene.h"

#define W 320
#define H 240
#define FRAME_NS (GST_SECOND / 25)

/* A GRAY8 frame: the background, and when size > 0 a flat square. */
static GstBuffer *
frame (int n, int x, int y, int size)
{
  GstBuffer *buf = gst_buffer_new_allocate (NULL, W * H, NULL);
  GstMapInfo map;
  gst_buffer_map (buf, &map, GST_MAP_WRITE);
  for (int v = 0; v < H; v++)
    for (int u = 0; u < W; u++) {
      gboolean in = size > 0 && u >= x && u < x + size && v >= y
          && v < y + size;
      map.data[v * W + u] = in ? 235
          : (guint8) (30.0f + 120.0f * scene_noise (5, (float) u, (float) v,
                9.0f));
    }
  gst_buffer_unmap (buf, &map);
  GST_BUFFER_PTS (buf) = n * FRAME_NS;
  GST_BUFFER_DURATION (buf) = FRAME_NS;
  return buf;
}

static GstHarness *
harness (const gchar * props)
{
  gchar *desc = g_strdup_printf ("cornertrackdetect %s", props);
  GstHarness *h = gst_harness_new_parse (desc);
  g_free (desc);
  gst_harness_set_src_caps_str (h, "video/x-raw,format=GRAY8,width=320,"
      "height=240,framerate=25/1");
  return h;
}

/* Pushes buf and returns the ROI metas of type on what comes out. */
static GList *
push (GstHarness * h, GstBuffer * buf, const gchar * type, GstBuffer ** out)
{
  fail_unless_equals_int (gst_harness_push (h, buf), GST_FLOW_OK);
  *out = gst_harness_pull (h);
  GList *metas = NULL;
  gpointer state = NULL;
  GstMeta *m;
  GQuark q = g_quark_from_string (type);
  while ((m = gst_buffer_iterate_meta_filtered (*out, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL)
    if (((GstVideoRegionOfInterestMeta *) m)->roi_type == q)
      metas = g_list_append (metas, m);
  return metas;
}

static void
learn (GstHarness * h, int frames)
{
  for (int f = 0; f < frames; f++) {
    GstBuffer *out;
    GList *metas = push (h, frame (f, 0, 0, 0), "motion", &out);
    g_list_free (metas);
    gst_buffer_unref (out);
  }
}

GST_START_TEST (test_moving_square)
{
  /* After 200 frames of the empty scene, a 40 px square moving 5 px a
   * frame carries one box, on it. */
  GstHarness *h = harness ("roi-type=moving");
  learn (h, 200);
  for (int f = 0; f < 20; f++) {
    int x = 40 + 5 * f, y = 100;
    GstBuffer *out;
    GList *metas = push (h, frame (200 + f, x, y, 40), "moving", &out);
    if (f >= 3) {
      fail_unless_equals_int (g_list_length (metas), 1);
      GstVideoRegionOfInterestMeta *m = metas->data;
      fail_unless (abs ((int) m->x - x) <= 3 && abs ((int) m->y - y) <= 3);
      fail_unless (abs ((int) m->w - 40) <= 6 && abs ((int) m->h - 40) <= 6);
    }
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
}

GST_END_TEST;

GST_START_TEST (test_static_scene)
{
  /* Once learnt, the empty scene has no object; neither has a square too
   * small for min-area. */
  GstHarness *h = harness ("min-area=500");
  learn (h, 100);
  GstBuffer *out;
  GList *metas = push (h, frame (100, 0, 0, 0), "motion", &out);
  fail_unless_equals_int (g_list_length (metas), 0);
  gst_buffer_unref (out);
  metas = push (h, frame (101, 150, 100, 20), "motion", &out);
  fail_unless_equals_int (g_list_length (metas), 0);
  gst_buffer_unref (out);
  gst_harness_teardown (h);
}

GST_END_TEST;

GST_START_TEST (test_messages)
{
  GstHarness *h = harness ("post-messages=true");
  GstBus *bus = gst_bus_new ();
  gst_element_set_bus (h->element, bus);
  learn (h, 120);
  GstBuffer *out;
  GList *metas = push (h, frame (120, 60, 60, 40), "motion", &out);
  fail_unless_equals_int (g_list_length (metas), 1);
  g_list_free (metas);
  gst_buffer_unref (out);
  GstMessage *msg, *last = NULL;
  while ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ELEMENT)) != NULL) {
    if (last)
      gst_message_unref (last);
    last = msg;
  }
  fail_unless (last != NULL);
  const GstStructure *s = gst_message_get_structure (last);
  fail_unless (gst_structure_has_name (s, "cornertrackdetect"));
  const gchar *boxes = gst_structure_get_string (s, "boxes");
  fail_unless (boxes != NULL && g_str_has_prefix (boxes, "60,60,"));
  gst_message_unref (last);
  gst_element_set_bus (h->element, NULL);
  gst_object_unref (bus);
  gst_harness_teardown (h);
}

GST_END_TEST;

GST_START_TEST (test_interval)
{
  /* interval=2: the first buffer and every second one after it carry the
   * square's box and the detector's mark; those between carry neither. */
  GstHarness *h = harness ("interval=2");
  learn (h, 120);
  for (int f = 0; f < 6; f++) {
    GstBuffer *out;
    GList *metas = push (h, frame (120 + f, 60 + 5 * f, 60, 40), "motion",
        &out);
    gboolean ran = f % 2 == 0;
    fail_unless_equals_int (g_list_length (metas), ran ? 1 : 0);
    fail_unless_equals_int (gst_buffer_get_custom_meta (out,
            "GstCornerTrackDetectorMeta") != NULL, ran);
    g_list_free (metas);
    gst_buffer_unref (out);
  }
  /* Its stats count the 126 buffers, the 63 it ran on, and their time. */
  GstStructure *stats = NULL;
  GstElement *detect = gst_harness_find_element (h, "cornertrackdetect");
  g_object_get (detect, "stats", &stats, NULL);
  gst_object_unref (detect);
  fail_unless (stats != NULL);
  guint64 frames = 0, detected = 0, busy = 0;
  fail_unless (gst_structure_get_uint64 (stats, "frames", &frames));
  fail_unless (gst_structure_get_uint64 (stats, "detected-frames",
          &detected));
  fail_unless (gst_structure_get_uint64 (stats, "process-time", &busy));
  fail_unless_equals_uint64 (frames, 126);
  fail_unless_equals_uint64 (detected, 63);
  fail_unless (busy > 0);
  gst_structure_free (stats);
  gst_harness_teardown (h);
}

GST_END_TEST;

/* The ids of the published tracks on buf (cornertrack's roi-type
 * "object"), in their order, -1 past the end. */
static gint
first_track_id (GstBuffer * buf)
{
  gpointer state = NULL;
  GstMeta *m;
  GQuark q = g_quark_from_string ("object");
  while ((m = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL)
    if (((GstVideoRegionOfInterestMeta *) m)->roi_type == q)
      return ((GstVideoRegionOfInterestMeta *) m)->id;
  return -1;
}

GST_START_TEST (test_id_survives_occlusion)
{
  /* The square crosses the scene and is hidden for 12 frames (the detector
   * finds nothing: its frames still count as detection frames, and the
   * track is dropped after lost-timeout of them). Where it comes out, the
   * new track takes its id back; without re-identification it gets a new
   * one. */
  gint ids[2][2];
  for (int reid = 0; reid < 2; reid++) {
    gchar *props = g_strdup_printf ("! cornertrack detections=motion "
        "probation=2 lost-timeout=3 reid-timeout=%d", reid ? 50 : 0);
    GstHarness *h = harness (props);
    g_free (props);
    learn (h, 100);
    for (int f = 0; f < 44; f++) {
      gboolean hidden = f >= 16 && f < 28;
      GstBuffer *out;
      GList *metas = push (h, frame (100 + f, 30 + 4 * f, 100,
              hidden ? 0 : 40), "motion", &out);
      g_list_free (metas);
      gint id = first_track_id (out);
      if (f == 15)
        ids[reid][0] = id;
      if (f == 43)
        ids[reid][1] = id;
      gst_buffer_unref (out);
    }
    gst_harness_teardown (h);
  }
  fail_unless (ids[0][0] > 0 && ids[1][0] > 0);
  fail_unless (ids[0][1] > 0 && ids[0][1] != ids[0][0],
      "a new track, a new id: %d then %d", ids[0][0], ids[0][1]);
  fail_unless_equals_int (ids[1][1], ids[1][0]);
}

GST_END_TEST;

GST_START_TEST (test_properties)
{
  /* Ranges refuse bad values; the area bounds stay in order; an empty
   * roi-type falls back to the default. */
  GstElement *e = gst_element_factory_make ("cornertrackdetect", NULL);
  GObjectClass *k = G_OBJECT_GET_CLASS (e);
  static const struct
  {
    const gchar *name;
    gdouble bad;
  } bad[] = {
    {"history", 0}, {"history", 100001}, {"var-threshold", 0},
    {"var-threshold", 20000}, {"learning-rate", 1.5},
    {"learning-rate", -2}, {"min-area", 0}, {"max-area", 0},
    {"min-fill", -0.5}, {"min-fill", 1.5}, {"downscale", 0},
    {"downscale", 9}, {"split-valley", -0.1}, {"split-valley", 1.5},
    {"stack-gap", -0.5}, {"stack-gap", 11},
    {"interval", 0}, {"interval", 1001},
  };
  for (guint i = 0; i < G_N_ELEMENTS (bad); i++) {
    GParamSpec *ps = g_object_class_find_property (k, bad[i].name);
    fail_unless (ps != NULL, "%s", bad[i].name);
    GValue v = G_VALUE_INIT;
    g_value_init (&v, ps->value_type);
    if (ps->value_type == G_TYPE_INT)
      g_value_set_int (&v, (gint) bad[i].bad);
    else if (ps->value_type == G_TYPE_UINT)
      g_value_set_uint (&v, (guint) bad[i].bad);
    else
      g_value_set_double (&v, bad[i].bad);
    fail_unless (g_param_value_validate (ps, &v), "%s=%g accepted",
        bad[i].name, bad[i].bad);
    g_value_unset (&v);
  }
  gint lo, hi;
  g_object_set (e, "min-area", 5000, "max-area", 200, NULL);
  g_object_get (e, "min-area", &lo, "max-area", &hi, NULL);
  fail_unless_equals_int (lo, 200);
  fail_unless_equals_int (hi, 200);
  gdouble rate;
  g_object_set (e, "learning-rate", -0.5, NULL);
  g_object_get (e, "learning-rate", &rate, NULL);
  fail_unless_equals_float (rate, -1.0);
  gchar *type;
  g_object_set (e, "roi-type", "", NULL);
  g_object_get (e, "roi-type", &type, NULL);
  fail_unless_equals_string (type, "motion");
  g_free (type);
  gst_object_unref (e);
}

GST_END_TEST;

GST_START_TEST (test_bad_format_is_an_error)
{
  GstHarness *h = gst_harness_new ("cornertrackdetect");
  gst_harness_set_src_caps_str (h, "video/x-raw,format=UYVY,width=320,"
      "height=240,framerate=25/1");
  GstBuffer *buf = gst_buffer_new_allocate (NULL, W * H * 2, NULL);
  fail_unless_equals_int (gst_harness_push (h, buf),
      GST_FLOW_NOT_NEGOTIATED);
  gst_harness_teardown (h);
}

GST_END_TEST;

static Suite *
detect_suite (void)
{
  Suite *s = suite_create ("cornertrackdetect");
  TCase *tc = tcase_create ("element");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, test_moving_square);
  tcase_add_test (tc, test_static_scene);
  tcase_add_test (tc, test_messages);
  tcase_add_test (tc, test_interval);
  tcase_add_test (tc, test_id_survives_occlusion);
  tcase_add_test (tc, test_properties);
  tcase_add_test (tc, test_bad_format_is_an_error);
  suite_add_tcase (s, tc);
  return s;
}

GST_CHECK_MAIN (detect);
