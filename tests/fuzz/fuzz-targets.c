/* Fuzz target: the element's `targets` parser. Every box it returns must be
 * one the library takes. */
#include <stdlib.h>
#include <string.h>

#include <gst/gst.h>

#include "fuzz.h"
#include "gstcornertrackboxes.h"

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  gchar *text = g_strndup ((const gchar *) data, size);
  GError *err = NULL;
  GArray *boxes = gst_corner_track_parse_boxes (text, &err);
  if (boxes != NULL) {
    for (guint i = 0; i < boxes->len; i++)
      if (!ct_box_valid (&g_array_index (boxes, ct_box, i)))
        abort ();
    g_array_free (boxes, TRUE);
  } else if (err == NULL) {
    abort ();
  }
  g_clear_error (&err);
  g_free (text);
  return 0;
}
