/* Tracks objects in a video file and prints every track of every frame, the
 * way a recorder would: a pipeline with a bus watch, and a pad probe that
 * reads the region-of-interest meta cornertrack attaches.
 *
 *   track-file VIDEO "x,y,w,h[;x,y,w,h...]" [MAX_FRAMES]
 */
#include <stdio.h>
#include <stdlib.h>

#include <gst/gst.h>
#include <gst/video/video.h>

typedef struct
{
  GstElement *pipeline;
  guint frame;
  gint max_frames;
} job;

static GstPadProbeReturn
print_tracks (GstPad * pad, GstPadProbeInfo * info, gpointer data)
{
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER (info);
  job *j = data;
  if (j->max_frames > 0 && j->frame > (guint) j->max_frames)
    return GST_PAD_PROBE_DROP;
  guint *frame = &j->frame;
  gpointer state = NULL;
  GstMeta *m;
  while ((m = gst_buffer_iterate_meta_filtered (buf, &state,
              GST_VIDEO_REGION_OF_INTEREST_META_API_TYPE)) != NULL) {
    GstVideoRegionOfInterestMeta *roi = (GstVideoRegionOfInterestMeta *) m;
    GstStructure *s = gst_video_region_of_interest_meta_get_param (roi,
        "cornertrack");
    const gchar *state_name = s ? gst_structure_get_string (s, "state") : "?";
    gdouble confidence = 0;
    if (s != NULL)
      gst_structure_get_double (s, "confidence", &confidence);
    g_print ("frame %u %" GST_TIME_FORMAT " track %d %s box %u,%u %ux%u "
        "confidence %.2f\n", *frame, GST_TIME_ARGS (GST_BUFFER_PTS (buf)),
        roi->id, state_name, roi->x, roi->y, roi->w, roi->h, confidence);
  }
  if (j->max_frames > 0 && (*frame)++ == (guint) j->max_frames)
    gst_element_post_message (j->pipeline, gst_message_new_application (NULL,
            gst_structure_new_empty ("done")));
  else if (j->max_frames <= 0)
    (*frame)++;
  return GST_PAD_PROBE_OK;
}

static void
on_dropped (GstElement * tracker, guint id, gpointer data)
{
  g_print ("track %u dropped\n", id);
}

static gboolean
on_message (GstBus * bus, GstMessage * msg, gpointer data)
{
  GMainLoop *loop = data;
  if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ERROR) {
    GError *err;
    gst_message_parse_error (msg, &err, NULL);
    g_printerr ("error: %s\n", err->message);
    g_error_free (err);
    g_main_loop_quit (loop);
  } else if (GST_MESSAGE_TYPE (msg) == GST_MESSAGE_EOS
      || GST_MESSAGE_TYPE (msg) == GST_MESSAGE_APPLICATION) {
    g_main_loop_quit (loop);
  }
  return TRUE;
}

int
main (int argc, char **argv)
{
  gst_init (&argc, &argv);
  if (argc < 3) {
    g_printerr ("usage: %s VIDEO \"x,y,w,h[;...]\" [MAX_FRAMES]\n", argv[0]);
    return 2;
  }
  gint max_frames = argc > 3 ? atoi (argv[3]) : -1;
  gchar *location = g_strescape (argv[1], NULL);
  gchar *desc = g_strdup_printf ("filesrc location=\"%s\" ! decodebin ! "
      "videoconvert ! cornertrack name=tracker ! fakesink sync=false",
      location);
  GError *err = NULL;
  GstElement *pipeline = gst_parse_launch (desc, &err);
  g_free (desc);
  g_free (location);
  /* A missing element still gives a partial pipeline, with an error. */
  if (pipeline == NULL || err != NULL) {
    g_printerr ("error: %s\n", err ? err->message : "no pipeline");
    return 1;
  }
  GstElement *tracker = gst_bin_get_by_name (GST_BIN (pipeline), "tracker");
  g_object_set (tracker, "targets", argv[2], NULL);
  g_signal_connect (tracker, "target-dropped", G_CALLBACK (on_dropped), NULL);
  job j = { pipeline, 1, max_frames };
  GstPad *src = gst_element_get_static_pad (tracker, "src");
  gst_pad_add_probe (src, GST_PAD_PROBE_TYPE_BUFFER, print_tracks, &j, NULL);
  gst_object_unref (src);

  GMainLoop *loop = g_main_loop_new (NULL, FALSE);
  GstBus *bus = gst_element_get_bus (pipeline);
  gst_bus_add_watch (bus, on_message, loop);
  gst_element_set_state (pipeline, GST_STATE_PLAYING);
  g_main_loop_run (loop);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_bus_remove_watch (bus);
  gst_object_unref (bus);
  gst_object_unref (tracker);
  gst_object_unref (pipeline);
  g_main_loop_unref (loop);
  return j.frame > 1 ? 0 : 1;
}
