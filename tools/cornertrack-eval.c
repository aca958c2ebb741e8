/* cornertrack-eval: runs the cornertrack element over a video or an image
 * sequence, starting targets from a ground-truth file, and writes the tracks
 * in MOTChallenge rows.
 *
 *   cornertrack-eval --input PATH --init INIT.txt --output TRACKS.txt
 *       [--from N] [--to N] [--prop NAME=VALUE ...] [--video OUT.avi]
 *
 * Without --init, the tracks start by themselves: from cornertrackdetect
 * with --detect, or from moving features with --prop auto-init=motion;
 * every frame from the first is then tracked, and --from only limits the
 * rows written.
 *
 * PATH is anything decodebin plays, or, when no file has that name, an
 * image pattern such as img/%04d.jpg (first index 1, or --from). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gst/gst.h>
#include <gst/video/video.h>

#include "ct-box.h"
#include "ct-eval-init.h"

typedef struct
{
  GstElement *pipeline, *tracker, *detector;
  GArray *init;        /* ct_eval_init, by frame */
  guint next_init;
  GHashTable *ids;     /* track id -> the init file's id (any, 0 too) */
  gboolean automatic;  /* the tracks start by themselves (--detect or
                        * auto-init): they keep their own ids, and frames
                        * before --from are tracked too */
  int from, to;
  int frame;           /* 1-based index of the frame at the tracker's sink */
  int width, height;
  int written;
  gboolean keep_lost, failed, write_failed;
  FILE *out;
  GMainLoop *loop;
} eval;

static void
fail (eval * ev, const char *fmt, ...) G_GNUC_PRINTF (2, 3);

/* True when props start targets by themselves: an auto-init other than
 * off. */
static gboolean
auto_init_set (gchar ** props)
{
  for (gchar ** p = props; p != NULL && *p != NULL; p++)
    if (g_str_has_prefix (*p, "auto-init=")
        && g_strcmp0 (*p + strlen ("auto-init="), "off") != 0
        && g_strcmp0 (*p + strlen ("auto-init="), "0") != 0)
      return TRUE;
  return FALSE;
}

static void
fail (eval * ev, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  fprintf (stderr, "cornertrack-eval: ");
  vfprintf (stderr, fmt, ap);
  fprintf (stderr, "\n");
  va_end (ap);
  ev->failed = TRUE;
  g_main_loop_quit (ev->loop);
}

static gboolean
caps_size (GstPad * pad, int *width, int *height)
{
  GstCaps *caps = gst_pad_get_current_caps (pad);
  GstVideoInfo info;
  gboolean ok = caps != NULL && gst_video_info_from_caps (&info, caps);
  if (caps != NULL)
    gst_caps_unref (caps);
  if (ok) {
    *width = GST_VIDEO_INFO_WIDTH (&info);
    *height = GST_VIDEO_INFO_HEIGHT (&info);
  }
  return ok;
}

/* Before the tracker sees a frame: count it, drop it before --from, end the
 * stream after --to, and start the targets whose first row is this frame. */
static GstPadProbeReturn
on_sink_buffer (GstPad * pad, GstPadProbeInfo * info, gpointer data)
{
  eval *ev = data;
  ev->frame++;
  if (ev->frame < ev->from && !ev->automatic)
    return GST_PAD_PROBE_DROP;
  if (ev->to > 0 && ev->frame > ev->to) {
    if (ev->frame == ev->to + 1)
      gst_element_post_message (ev->pipeline,
          gst_message_new_application (NULL,
              gst_structure_new_empty ("cornertrack-eval-done")));
    return GST_PAD_PROBE_DROP;
  }
  if (ev->width == 0 && !caps_size (pad, &ev->width, &ev->height)) {
    fail (ev, "no video caps at frame %d", ev->frame);
    return GST_PAD_PROBE_DROP;
  }
  while (ev->next_init < ev->init->len) {
    const ct_eval_init *row = &g_array_index (ev->init, ct_eval_init,
        ev->next_init);
    if (row->frame > ev->frame)
      break;
    ev->next_init++;
    const ct_box *b = &row->box;
    if (!ct_box_in_frame (b, ev->width, ev->height)) {
      fail (ev, "id %u at frame %d: box %g,%g,%g,%g (1-based) lies outside "
          "the %dx%d frame", row->id, row->frame, b->x + 1, b->y + 1, b->w,
          b->h, ev->width, ev->height);
      return GST_PAD_PROBE_DROP;
    }
    guint id = 0;
    g_signal_emit_by_name (ev->tracker, "add-target", (gdouble) b->x,
        (gdouble) b->y, (gdouble) b->w, (gdouble) b->h, &id);
    if (id == 0) {
      fail (ev, "the tracker refused id %u at frame %d", row->id,
          row->frame);
      return GST_PAD_PROBE_DROP;
    }
    g_hash_table_insert (ev->ids, GUINT_TO_POINTER (id),
        GUINT_TO_POINTER (row->id));
  }
  return GST_PAD_PROBE_OK;
}

/* After the tracker: one MOT row per live track. */
static GstPadProbeReturn
on_src_buffer (GstPad * pad, GstPadProbeInfo * info, gpointer data)
{
  eval *ev = data;
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER (info);
  gpointer state = NULL;
  GstMeta *m;
  if (ev->frame < ev->from)
    return GST_PAD_PROBE_OK;
  while ((m = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) m;
    GstStructure *p = gst_video_region_of_interest_meta_get_param (roi,
        "cornertrack");
    if (p == NULL)
      continue;
    const gchar *st = gst_structure_get_string (p, "state");
    if (!ev->keep_lost && g_strcmp0 (st, "lost") == 0)
      continue;
    /* Not found clears gt: tracks the tool did not start keep their id. */
    gpointer gt;
    if (!g_hash_table_lookup_extended (ev->ids, GINT_TO_POINTER (roi->id),
            NULL, &gt)) {
      if (!ev->automatic)
        continue;
      gt = GINT_TO_POINTER (roi->id);
    }
    gdouble conf = 0;
    gst_structure_get_double (p, "confidence", &conf);
    if (fprintf (ev->out, "%d,%u,%u,%u,%u,%u,%.3f,-1,-1,-1\n", ev->frame,
            GPOINTER_TO_UINT (gt), roi->x + 1, roi->y + 1, roi->w, roi->h,
            conf) < 0)
      ev->write_failed = TRUE;
    ev->written++;
  }
  return GST_PAD_PROBE_OK;
}

static gboolean
on_message (GstBus * bus, GstMessage * msg, gpointer data)
{
  eval *ev = data;
  switch (GST_MESSAGE_TYPE (msg)) {
    case GST_MESSAGE_ERROR:{
      GError *err = NULL;
      gchar *dbg = NULL;
      gst_message_parse_error (msg, &err, &dbg);
      fail (ev, "%s (%s)", err->message, GST_OBJECT_NAME (msg->src));
      g_error_free (err);
      g_free (dbg);
      break;
    }
    case GST_MESSAGE_WARNING:{
      GError *err = NULL;
      gst_message_parse_warning (msg, &err, NULL);
      fprintf (stderr, "cornertrack-eval: warning: %s\n", err->message);
      g_error_free (err);
      break;
    }
    case GST_MESSAGE_APPLICATION:
    case GST_MESSAGE_EOS:
      g_main_loop_quit (ev->loop);
      break;
    default:
      break;
  }
  return TRUE;
}

/* True when text is an image pattern multifilesrc can expand: one %d
 * conversion (flags 0 or -, a width of two digits at most) and %% for a
 * literal %. Anything else would reach printf as a format. */
static gboolean
valid_pattern (const gchar * text)
{
  int conversions = 0;
  for (const gchar * p = text; *p; p++) {
    if (*p != '%')
      continue;
    if (p[1] == '%') {
      p++;
      continue;
    }
    p++;
    if (*p == '0' || *p == '-')
      p++;
    for (int digits = 0; g_ascii_isdigit (*p); p++)
      if (++digits > 2)
        return FALSE;
    if (*p != 'd')
      return FALSE;
    conversions++;
  }
  return conversions == 1;
}

static GstElement *
make (const gchar * factory, GError ** error)
{
  GstElement *e = gst_element_factory_make (factory, NULL);
  if (e == NULL)
    g_set_error (error, GST_CORE_ERROR, GST_CORE_ERROR_MISSING_PLUGIN,
        "no element %s%s", factory, g_str_has_prefix (factory, "cornertrack")
        ? " (is the cornertrack plugin on GST_PLUGIN_PATH?)"
        : " (is its GStreamer plugin installed?)");
  return e;
}

/* Adds factory to bin and links it after prev; NULL on failure. */
static GstElement *
append (GstBin * bin, GstElement * prev, const gchar * factory,
    GError ** error)
{
  GstElement *e = make (factory, error);
  if (e == NULL)
    return NULL;
  gst_bin_add (bin, e);
  if (!gst_element_link (prev, e)) {
    g_set_error (error, GST_CORE_ERROR, GST_CORE_ERROR_NEGOTIATION,
        "could not link %s after %s", factory, GST_OBJECT_NAME (prev));
    return NULL;
  }
  return e;
}

/* The number of colour components of a JPEG file, from its first
 * start-of-frame marker; 0 when it cannot be read. */
static int
jpeg_components (const gchar * path)
{
  gchar *data = NULL;
  gsize len = 0;
  int n = 0;
  if (!g_file_get_contents (path, &data, &len, NULL))
    return 0;
  const guint8 *d = (const guint8 *) data;
  for (gsize i = 2; i + 9 < len && d[i] == 0xFF;) {
    guint8 marker = d[i + 1];
    gsize seg = ((gsize) d[i + 2] << 8) | d[i + 3];
    /* SOF0..SOF15 but DHT (C4), JPG (C8) and DAC (CC). */
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8
        && marker != 0xCC) {
      n = d[i + 9];
      break;
    }
    i += 2 + seg;
  }
  g_free (data);
  return n;
}

/* The source for a file, or for an image pattern from index first: a
 * filesrc for decodebin, or a multifilesrc. GStreamer 1.22's jpegdec fails
 * on one-component (grayscale) JPEGs ("Decode error #23"), so those go to
 * libav's decoder, which gives GRAY8. Adds the elements to bin and returns
 * the last; *decoded tells whether it gives raw video already. */
static GstElement *
add_source (GstBin * bin, const gchar * input, int first, gboolean * decoded,
    GError ** error)
{
  *decoded = FALSE;
  if (g_file_test (input, G_FILE_TEST_IS_REGULAR)) {
    GstElement *src = make ("filesrc", error);
    if (src == NULL)
      return NULL;
    g_object_set (src, "location", input, NULL);
    gst_bin_add (bin, src);
    return src;
  }
  if (!valid_pattern (input)) {
    g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_NOENT,
        "no such file: %s (nor an image pattern with one %%d)", input);
    return NULL;
  }
  gchar *path = g_strdup_printf (input, first);
  gboolean exists = g_file_test (path, G_FILE_TEST_IS_REGULAR);
  gboolean png = g_str_has_suffix (input, ".png");
  gboolean gray_jpeg = exists && !png && jpeg_components (path) == 1;
  g_free (path);
  if (!exists) {
    g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_NOENT,
        "no image %s for index %d", input, first);
    return NULL;
  }
  GstElement *src = make ("multifilesrc", error);
  if (src == NULL)
    return NULL;
  GstCaps *caps = gst_caps_new_simple (png ? "image/png" : "image/jpeg",
      "framerate", GST_TYPE_FRACTION, 30, 1, NULL);
  g_object_set (src, "location", input, "index", first, "caps", caps, NULL);
  gst_caps_unref (caps);
  gst_bin_add (bin, src);
  if (!gray_jpeg)
    return src;
  *decoded = TRUE;
  return append (bin, src, "avdec_mjpeg", error);
}

static void
on_decoded_pad (GstElement * decodebin, GstPad * pad, gpointer convert)
{
  GstPad *sink = gst_element_get_static_pad (convert, "sink");
  if (!gst_pad_is_linked (sink))
    gst_pad_link (pad, sink);
  gst_object_unref (sink);
}

/* The elements after cornertrack: the annotated video, or a fakesink. */
static gboolean
add_sink (GstBin * bin, GstElement * tracker, const gchar * video,
    GError ** error)
{
  if (video == NULL) {
    GstElement *sink = append (bin, tracker, "fakesink", error);
    if (sink != NULL)
      g_object_set (sink, "sync", FALSE, NULL);
    return sink != NULL;
  }
  GstElement *e = append (bin, tracker, "cornertrackoverlay", error);
  /* The tracks, not the detections they came from. */
  if (e != NULL)
    g_object_bind_property (tracker, "roi-type", e, "roi-type",
        G_BINDING_SYNC_CREATE);
  e = e ? append (bin, e, "videoconvert", error) : NULL;
  GstElement *enc = e ? append (bin, e, "avenc_msmpeg4", error) : NULL;
  if (enc != NULL) {
    gst_util_set_object_arg (G_OBJECT (enc), "pass", "quant");
    g_object_set (enc, "quantizer", 3.0f, NULL);
  }
  e = enc ? append (bin, enc, "avimux", error) : NULL;
  e = e ? append (bin, e, "filesink", error) : NULL;
  if (e != NULL)
    g_object_set (e, "location", video, NULL);
  return e != NULL;
}

/* source ! decodebin (or the decoder add_source chose) ! videoconvert !
 * queue ! [cornertrackdetect ! queue !] cornertrack ! sink, built from
 * objects so that no path is ever parsed as a pipeline description. */
static gboolean
build_pipeline (eval * ev, const gchar * input, int first,
    gboolean detect, const gchar * video, GError ** error)
{
  ev->pipeline = gst_pipeline_new ("cornertrack-eval");
  GstBin *bin = GST_BIN (ev->pipeline);
  gboolean decoded;
  GstElement *src = add_source (bin, input, first, &decoded, error);
  if (src == NULL)
    return FALSE;
  GstElement *convert;
  if (decoded) {
    convert = append (bin, src, "videoconvert", error);
    if (convert == NULL)
      return FALSE;
  } else {
    GstElement *decode = make ("decodebin", error);
    convert = decode ? make ("videoconvert", error) : NULL;
    if (convert == NULL) {
      if (decode != NULL)
        gst_object_unref (decode);
      return FALSE;
    }
    gst_bin_add_many (bin, decode, convert, NULL);
    gst_element_link (src, decode);
    g_signal_connect (decode, "pad-added", G_CALLBACK (on_decoded_pad),
        convert);
  }
  /* A queue before each stage gives it a thread of its own: decoding, the
   * detector and the tracker then overlap, as in a pipeline written with
   * queues by hand. The queues never drop (not leaky). */
  GstElement *last = append (bin, convert, "queue", error);
  if (last == NULL)
    return FALSE;
  if (detect) {
    ev->detector = make ("cornertrackdetect", error);
    if (ev->detector == NULL)
      return FALSE;
    gst_bin_add (bin, gst_object_ref (ev->detector));
    gst_element_link (last, ev->detector);
    last = append (bin, ev->detector, "queue", error);
    if (last == NULL)
      return FALSE;
  }
  ev->tracker = make ("cornertrack", error);
  if (ev->tracker == NULL)
    return FALSE;
  /* The eval keeps its own reference, as gst_bin_get_by_name would. */
  gst_bin_add (bin, gst_object_ref (ev->tracker));
  gst_element_link (last, ev->tracker);
  if (detect)
    g_object_set (ev->tracker, "detections", "motion", NULL);
  return add_sink (bin, ev->tracker, video, error);
}

/* Sets a writable property from text; FALSE for an unknown property or a
 * value that does not parse or lies outside the property's range, which
 * g_object_set would only warn about. */
static gboolean
set_property (GstElement * element, const gchar * name, const gchar * text)
{
  GParamSpec *pspec =
      g_object_class_find_property (G_OBJECT_GET_CLASS (element), name);
  if (pspec == NULL || !(pspec->flags & G_PARAM_WRITABLE))
    return FALSE;
  GValue v = G_VALUE_INIT;
  g_value_init (&v, G_PARAM_SPEC_VALUE_TYPE (pspec));
  gboolean ok = gst_value_deserialize (&v, text)
      && !g_param_value_validate (pspec, &v);
  if (ok)
    g_object_set_property (G_OBJECT (element), name, &v);
  g_value_unset (&v);
  return ok;
}

static gboolean
set_properties (GstElement * element, gchar ** props, const gchar * option)
{
  for (int i = 0; props != NULL && props[i] != NULL; i++) {
    gchar **kv = g_strsplit (props[i], "=", 2);
    gboolean ok = kv[1] != NULL && set_property (element, kv[0], kv[1]);
    g_strfreev (kv);
    if (!ok) {
      fprintf (stderr, "cornertrack-eval: %s %s: no such %s property, no "
          "value, or a value outside its range\n", option, props[i],
          GST_OBJECT_NAME (gst_element_get_factory (element)));
      return FALSE;
    }
  }
  return TRUE;
}

/* Runs the pipeline to the end of the frames; the bus watch reports. */
static gdouble
run_pipeline (eval * ev)
{
  ev->ids = g_hash_table_new (NULL, NULL);
  ev->loop = g_main_loop_new (NULL, FALSE);
  GstPad *sinkpad = gst_element_get_static_pad (ev->tracker, "sink");
  GstPad *srcpad = gst_element_get_static_pad (ev->tracker, "src");
  gst_pad_add_probe (sinkpad, GST_PAD_PROBE_TYPE_BUFFER, on_sink_buffer, ev,
      NULL);
  gst_pad_add_probe (srcpad, GST_PAD_PROBE_TYPE_BUFFER, on_src_buffer, ev,
      NULL);
  gst_object_unref (sinkpad);
  gst_object_unref (srcpad);
  GstBus *bus = gst_element_get_bus (ev->pipeline);
  gst_bus_add_watch (bus, on_message, ev);

  gint64 t0 = g_get_monotonic_time ();
  /* A failed start has posted its reason: the loop hears it first. */
  if (gst_element_set_state (ev->pipeline, GST_STATE_PLAYING)
      == GST_STATE_CHANGE_FAILURE) {
    GstMessage *m = gst_bus_pop_filtered (bus, GST_MESSAGE_ERROR);
    if (m != NULL) {
      on_message (bus, m, ev);
      gst_message_unref (m);
    } else {
      fail (ev, "the pipeline would not start");
    }
  }
  if (!ev->failed)
    g_main_loop_run (ev->loop);
  gdouble seconds = (g_get_monotonic_time () - t0) / 1e6;
  gst_bus_remove_watch (bus);
  gst_object_unref (bus);
  return seconds;
}

/* Prints the speed and returns the exit status: 0 when frames were tracked
 * and every row was written. */
static int
report (eval * ev, const gchar * output, gdouble seconds, gboolean quiet)
{
  GstStructure *stats = NULL, *detect_stats = NULL;
  g_object_get (ev->tracker, "stats", &stats, NULL);
  if (ev->detector != NULL)
    g_object_get (ev->detector, "stats", &detect_stats, NULL);
  gst_element_set_state (ev->pipeline, GST_STATE_NULL);
  if (fclose (ev->out) != 0)
    ev->write_failed = TRUE;
  ev->out = NULL;

  guint64 frames = 0, busy = 0, klt = 0, filter = 0, detect = 0;
  if (stats != NULL) {
    gst_structure_get_uint64 (stats, "frames", &frames);
    gst_structure_get_uint64 (stats, "process-time", &busy);
    gst_structure_get_uint64 (stats, "klt-time", &klt);
    gst_structure_get_uint64 (stats, "filter-time", &filter);
    gst_structure_free (stats);
  }
  if (detect_stats != NULL) {
    gst_structure_get_uint64 (detect_stats, "process-time", &detect);
    gst_structure_free (detect_stats);
  }
  if (ev->failed)
    return 1;
  if (ev->write_failed) {
    fprintf (stderr, "cornertrack-eval: could not write %s\n", output);
    return 1;
  }
  if (!quiet)
    printf ("frames %" G_GUINT64_FORMAT ", seconds %.2f, pipeline %.1f fps, "
        "element %.1f fps (KLT %.2f ms, filter %.2f ms a frame), %d rows in "
        "%s\n", frames, seconds, frames / seconds,
        busy > 0 ? frames / (busy / 1e9) : 0.0,
        frames ? klt / 1e6 / frames : 0.0,
        frames ? filter / 1e6 / frames : 0.0, ev->written, output);
  /* The two elements' own time, decoding left out, as the peers of the
   * protocol "no initial boxes" are timed. */
  if (!quiet && ev->detector != NULL && frames > 0)
    printf ("detection and tracking %.1f fps (detector %.2f ms, tracker "
        "%.2f ms a frame)\n", busy + detect > 0 ? frames / ((busy + detect)
            / 1e9) : 0.0, detect / 1e6 / frames, busy / 1e6 / frames);
  if (frames == 0) {
    fprintf (stderr, "cornertrack-eval: no frame was tracked\n");
    return 1;
  }
  return 0;
}

int
main (int argc, char **argv)
{
  gchar *input = NULL, *init_path = NULL, *output = NULL, *video = NULL;
  gchar **props = NULL, **detect_props = NULL;
  gint from = 1, to = 0;
  gboolean keep_lost = FALSE, quiet = FALSE, detect = FALSE;
  GOptionEntry entries[] = {
    {"input", 'i', 0, G_OPTION_ARG_FILENAME, &input,
        "Video file, or image pattern such as img/%04d.jpg", "PATH"},
    {"init", 0, 0, G_OPTION_ARG_FILENAME, &init_path,
        "Initial boxes: MOTChallenge rows or an OTB x,y,w,h file", "FILE"},
    {"output", 'o', 0, G_OPTION_ARG_FILENAME, &output,
        "Tracks as MOTChallenge rows", "FILE"},
    {"from", 0, 0, G_OPTION_ARG_INT, &from, "First frame (1-based)", "N"},
    {"to", 0, 0, G_OPTION_ARG_INT, &to, "Last frame (default: all)", "N"},
    {"prop", 'p', 0, G_OPTION_ARG_STRING_ARRAY, &props,
        "A cornertrack property, e.g. --prop n-particles=100", "NAME=VALUE"},
    {"video", 0, 0, G_OPTION_ARG_FILENAME, &video,
        "Also write the annotated video (MS-MPEG4 in AVI)", "FILE"},
    {"detect", 0, 0, G_OPTION_ARG_NONE, &detect,
          "Start and correct tracks from cornertrackdetect (static camera); "
          "--init is then optional", NULL},
    {"detect-prop", 0, 0, G_OPTION_ARG_STRING_ARRAY, &detect_props,
        "A cornertrackdetect property, e.g. --detect-prop min-area=200",
        "NAME=VALUE"},
    {"keep-lost", 0, 0, G_OPTION_ARG_NONE, &keep_lost,
        "Also write rows for tracks in the lost state", NULL},
    {"quiet", 'q', 0, G_OPTION_ARG_NONE, &quiet, "Print only errors", NULL},
    {NULL}
  };
  GOptionContext *ctx = g_option_context_new ("- track with cornertrack");
  g_option_context_add_main_entries (ctx, entries, NULL);
  g_option_context_add_group (ctx, gst_init_get_option_group ());
  GError *err = NULL;
  eval ev = { 0 };
  int rc = 2;
  gboolean parsed = g_option_context_parse (ctx, &argc, &argv, &err);
  g_option_context_free (ctx);
  if (!parsed) {
    fprintf (stderr, "cornertrack-eval: %s\n", err->message);
    goto out;
  }
  gboolean automatic = detect || auto_init_set (props);
  if (input == NULL || output == NULL || (init_path == NULL && !automatic)) {
    fprintf (stderr, "cornertrack-eval: --input, --output and --init (or "
        "--detect, or --prop auto-init=motion) are required (see --help)\n");
    goto out;
  }
  if (detect_props != NULL && !detect) {
    fprintf (stderr, "cornertrack-eval: --detect-prop needs --detect\n");
    goto out;
  }
  if (from < 1 || (to > 0 && to < from)) {
    fprintf (stderr, "cornertrack-eval: bad frame range %d..%d\n", from, to);
    goto out;
  }

  ev.from = from;
  ev.to = to;
  ev.keep_lost = keep_lost;
  ev.automatic = automatic;
  ev.init = init_path != NULL ? ct_eval_read_init (init_path, from, to, &err)
      : g_array_new (FALSE, FALSE, sizeof (ct_eval_init));
  if (ev.init == NULL) {
    fprintf (stderr, "cornertrack-eval: %s\n", err->message);
    goto out;
  }
  if (!build_pipeline (&ev, input, automatic ? 1 : from, detect, video,
          &err)) {
    fprintf (stderr, "cornertrack-eval: %s\n", err->message);
    rc = 1;
    goto out;
  }
  /* An image sequence starts at --from already (at 1 when automatic). */
  if (!g_file_test (input, G_FILE_TEST_IS_REGULAR) && !automatic)
    ev.frame = from - 1;
  if (!set_properties (ev.tracker, props, "--prop")
      || (ev.detector && !set_properties (ev.detector, detect_props,
              "--detect-prop")))
    goto out;
  ev.out = fopen (output, "w");
  if (ev.out == NULL) {
    fprintf (stderr, "cornertrack-eval: cannot write %s\n", output);
    rc = 1;
    goto out;
  }
  gdouble seconds = run_pipeline (&ev);
  rc = report (&ev, output, seconds, quiet);

out:
  if (ev.out != NULL)
    fclose (ev.out);
  if (ev.pipeline != NULL)
    gst_element_set_state (ev.pipeline, GST_STATE_NULL);
  if (ev.tracker != NULL)
    gst_object_unref (ev.tracker);
  if (ev.detector != NULL)
    gst_object_unref (ev.detector);
  if (ev.pipeline != NULL)
    gst_object_unref (ev.pipeline);
  if (ev.loop != NULL)
    g_main_loop_unref (ev.loop);
  if (ev.ids != NULL)
    g_hash_table_destroy (ev.ids);
  if (ev.init != NULL)
    g_array_free (ev.init, TRUE);
  g_clear_error (&err);
  g_strfreev (props);
  g_strfreev (detect_props);
  g_free (input);
  g_free (init_path);
  g_free (output);
  g_free (video);
  return rc;
}
