/* cornertrack-eval: runs the cornertrack element over a video or an image
 * sequence, starting targets from a ground-truth file, and writes the tracks
 * in MOTChallenge rows.
 *
 *   cornertrack-eval --input PATH --init INIT.txt --output TRACKS.txt
 *       [--from N] [--to N] [--prop NAME=VALUE ...] [--video OUT.avi]
 *
 * PATH is anything decodebin plays, or an image pattern such as
 * img/%04d.jpg (first index 1, or --from). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gst/gst.h>
#include <gst/video/video.h>

#include "ct-eval-init.h"

typedef struct
{
  GstElement *pipeline, *tracker;
  GArray *init;        /* ct_eval_init, by frame */
  guint next_init;
  GHashTable *ids;     /* track id -> the init file's id */
  int from, to;
  int frame;           /* 1-based index of the frame at the tracker's sink */
  int width, height;
  int written;
  gboolean keep_lost, failed;
  FILE *out;
  GMainLoop *loop;
} eval;

static void
fail (eval * ev, const char *fmt, ...) G_GNUC_PRINTF (2, 3);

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
  if (ev->frame < ev->from)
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
    if (b->x >= ev->width || b->y >= ev->height || b->x + b->w <= 0
        || b->y + b->h <= 0) {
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
    gpointer gt = g_hash_table_lookup (ev->ids, GINT_TO_POINTER (roi->id));
    if (gt == NULL)
      continue;
    gdouble conf = 0;
    gst_structure_get_double (p, "confidence", &conf);
    fprintf (ev->out, "%d,%u,%u,%u,%u,%u,%.3f,-1,-1,-1\n", ev->frame,
        GPOINTER_TO_UINT (gt), roi->x + 1, roi->y + 1, roi->w, roi->h, conf);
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

/* The source part of the pipeline for a file or an image pattern. */
static gchar *
source_description (const gchar * input, int from, GError ** error)
{
  gchar *quoted = g_strescape (input, NULL);
  gchar *desc;
  if (strchr (input, '%') != NULL) {
    gchar *first = g_strdup_printf (input, from > 1 ? from : 1);
    gboolean exists = g_file_test (first, G_FILE_TEST_IS_REGULAR);
    g_free (first);
    if (!exists) {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_NOENT,
          "no image %s for index %d", input, from > 1 ? from : 1);
      g_free (quoted);
      return NULL;
    }
    const gchar *caps = g_str_has_suffix (input, ".png") ? "image/png"
        : "image/jpeg";
    desc = g_strdup_printf ("multifilesrc location=\"%s\" index=%d "
        "caps=\"%s,framerate=30/1\" ! decodebin", quoted,
        from > 1 ? from : 1, caps);
  } else {
    if (!g_file_test (input, G_FILE_TEST_IS_REGULAR)) {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_NOENT,
          "no such file: %s", input);
      g_free (quoted);
      return NULL;
    }
    desc = g_strdup_printf ("filesrc location=\"%s\" ! decodebin", quoted);
  }
  g_free (quoted);
  return desc;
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

int
main (int argc, char **argv)
{
  gchar *input = NULL, *init_path = NULL, *output = NULL, *video = NULL;
  gchar **props = NULL;
  gint from = 1, to = 0;
  gboolean keep_lost = FALSE, quiet = FALSE;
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
  if (input == NULL || init_path == NULL || output == NULL) {
    fprintf (stderr, "cornertrack-eval: --input, --init and --output are "
        "required (see --help)\n");
    goto out;
  }
  if (from < 1 || (to > 0 && to < from)) {
    fprintf (stderr, "cornertrack-eval: bad frame range %d..%d\n", from, to);
    goto out;
  }

  ev.from = from;
  ev.to = to;
  ev.keep_lost = keep_lost;
  ev.init = ct_eval_read_init (init_path, from, to, &err);
  if (ev.init == NULL) {
    fprintf (stderr, "cornertrack-eval: %s\n", err->message);
    goto out;
  }
  gchar *src = source_description (input, from, &err);
  if (src == NULL) {
    fprintf (stderr, "cornertrack-eval: %s\n", err->message);
    goto out;
  }
  /* An image sequence starts at --from already. */
  if (strchr (input, '%') != NULL) {
    ev.frame = from - 1;
    ev.from = from;
  }
  gchar *sink = video != NULL
      ? g_strdup_printf ("cornertrackoverlay ! videoconvert ! "
      "avenc_msmpeg4 pass=quant quantizer=3 ! avimux ! filesink "
      "location=\"%s\"", video)
      : g_strdup ("fakesink sync=false");
  gchar *desc = g_strdup_printf ("%s ! videoconvert ! cornertrack name=ct ! "
      "%s", src, sink);
  g_free (src);
  g_free (sink);
  ev.pipeline = gst_parse_launch (desc, &err);
  g_free (desc);
  /* A missing element still gives a partial pipeline, with an error. */
  if (ev.pipeline == NULL || err != NULL) {
    fprintf (stderr, "cornertrack-eval: %s%s\n", err ? err->message : "",
        err && g_error_matches (err, GST_PARSE_ERROR,
            GST_PARSE_ERROR_NO_SUCH_ELEMENT)
        ? " (is the cornertrack plugin on GST_PLUGIN_PATH?)" : "");
    rc = 1;
    goto out;
  }
  ev.tracker = gst_bin_get_by_name (GST_BIN (ev.pipeline), "ct");
  for (int i = 0; props != NULL && props[i] != NULL; i++) {
    gchar **kv = g_strsplit (props[i], "=", 2);
    gboolean ok = kv[1] != NULL && set_property (ev.tracker, kv[0], kv[1]);
    g_strfreev (kv);
    if (!ok) {
      fprintf (stderr, "cornertrack-eval: --prop %s: no such cornertrack "
          "property, no value, or a value outside its range\n", props[i]);
      goto out;
    }
  }
  ev.out = fopen (output, "w");
  if (ev.out == NULL) {
    fprintf (stderr, "cornertrack-eval: cannot write %s\n", output);
    rc = 1;
    goto out;
  }
  ev.ids = g_hash_table_new (NULL, NULL);
  ev.loop = g_main_loop_new (NULL, FALSE);
  GstPad *sinkpad = gst_element_get_static_pad (ev.tracker, "sink");
  GstPad *srcpad = gst_element_get_static_pad (ev.tracker, "src");
  gst_pad_add_probe (sinkpad, GST_PAD_PROBE_TYPE_BUFFER, on_sink_buffer, &ev,
      NULL);
  gst_pad_add_probe (srcpad, GST_PAD_PROBE_TYPE_BUFFER, on_src_buffer, &ev,
      NULL);
  gst_object_unref (sinkpad);
  gst_object_unref (srcpad);
  GstBus *bus = gst_element_get_bus (ev.pipeline);
  gst_bus_add_watch (bus, on_message, &ev);

  gint64 t0 = g_get_monotonic_time ();
  if (gst_element_set_state (ev.pipeline, GST_STATE_PLAYING)
      == GST_STATE_CHANGE_FAILURE && !ev.failed)
    fail (&ev, "the pipeline would not start");
  if (!ev.failed)
    g_main_loop_run (ev.loop);
  gdouble seconds = (g_get_monotonic_time () - t0) / 1e6;

  GstStructure *stats = NULL;
  g_object_get (ev.tracker, "stats", &stats, NULL);
  gst_element_set_state (ev.pipeline, GST_STATE_NULL);
  fclose (ev.out);

  guint64 frames = 0, busy = 0, klt = 0, filter = 0;
  if (stats != NULL) {
    gst_structure_get_uint64 (stats, "frames", &frames);
    gst_structure_get_uint64 (stats, "process-time", &busy);
    gst_structure_get_uint64 (stats, "klt-time", &klt);
    gst_structure_get_uint64 (stats, "filter-time", &filter);
    gst_structure_free (stats);
  }
  if (!quiet && !ev.failed) {
    printf ("frames %" G_GUINT64_FORMAT ", seconds %.2f, pipeline %.1f fps, "
        "element %.1f fps (KLT %.2f ms, filter %.2f ms a frame), %d rows in "
        "%s\n", frames, seconds, frames / seconds,
        busy > 0 ? frames / (busy / 1e9) : 0.0,
        frames ? klt / 1e6 / frames : 0.0,
        frames ? filter / 1e6 / frames : 0.0, ev.written, output);
  }
  rc = ev.failed ? 1 : 0;
  if (!ev.failed && frames == 0) {
    fprintf (stderr, "cornertrack-eval: no frame was tracked\n");
    rc = 1;
  }
  gst_bus_remove_watch (bus);
  gst_object_unref (bus);

out:
  if (ev.tracker != NULL)
    gst_object_unref (ev.tracker);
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
  g_free (input);
  g_free (init_path);
  g_free (output);
  g_free (video);
  return rc;
}
