/* The `targets` property's parser. */
#include "gstcornertrackboxes.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include <gst/gst.h>

static gboolean
parse_number (const gchar ** p, gfloat * out)
{
  gchar *end;
  while (g_ascii_isspace (**p))
    (*p)++;
  errno = 0;
  gdouble v = g_ascii_strtod (*p, &end);
  if (end == *p || errno != 0 || !isfinite (v))
    return FALSE;
  *out = (gfloat) v;
  *p = end;
  while (g_ascii_isspace (**p))
    (*p)++;
  return TRUE;
}

GArray *
gst_corner_track_parse_boxes (const gchar * text, GError ** error)
{
  GArray *boxes = g_array_new (FALSE, FALSE, sizeof (ct_box));
  if (text == NULL)
    return boxes;
  gchar **items = g_strsplit (text, ";", -1);
  for (guint i = 0; items[i] != NULL; i++) {
    const gchar *p = items[i];
    gchar *stripped = g_strstrip (g_strdup (p));
    gboolean empty = stripped[0] == '\0';
    g_free (stripped);
    /* A trailing ';' or an empty string is no box. */
    if (empty && (items[i + 1] == NULL || i == 0))
      continue;
    gfloat v[4];
    gboolean ok = TRUE;
    for (int k = 0; k < 4 && ok; k++) {
      ok = parse_number (&p, &v[k]);
      if (ok && k < 3)
        ok = *p++ == ',';
    }
    ok = ok && *p == '\0';
    /* A value past a float's range became infinite: not a valid box. */
    ct_box b = { 0, 0, 0, 0 };
    if (ok) {
      ct_box parsed = { v[0], v[1], v[2], v[3] };
      b = parsed;
    }
    if (!ok || !ct_box_valid (&b)) {
      g_set_error (error, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_SETTINGS,
          "target %u \"%s\": %s", i + 1, items[i], ok
          ? "expected x,y,w,h with width and height 1 px at least and every "
          "value within +-2^24 px"
          : "expected x,y,w,h (pixels, boxes separated by ';')");
      g_strfreev (items);
      g_array_free (boxes, TRUE);
      return NULL;
    }
    g_array_append_val (boxes, b);
  }
  g_strfreev (items);
  return boxes;
}
