/* Reading the initial boxes of cornertrack-eval: MOTChallenge rows or an OTB
 * ground truth file. */
#include "ct-eval-init.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Splits a line on commas, tabs or spaces into at most max numbers. */
static int
parse_numbers (const char *line, double *v, int max, gboolean * bad)
{
  int n = 0;
  const char *p = line;
  *bad = FALSE;
  while (*p != '\0' && *p != '\n' && *p != '\r') {
    while (*p == ' ' || *p == '\t' || *p == ',')
      p++;
    if (*p == '\0' || *p == '\n' || *p == '\r')
      break;
    char *end;
    errno = 0;
    double x = g_ascii_strtod (p, &end);
    if (end == p || errno != 0 || !isfinite (x)) {
      *bad = TRUE;
      return n;
    }
    if (n < max)
      v[n] = x;
    n++;
    p = end;
    if (*p != '\0' && *p != ' ' && *p != '\t' && *p != ',' && *p != '\n'
        && *p != '\r') {
      *bad = TRUE;
      return n;
    }
  }
  return n;
}

static gint
by_frame (gconstpointer a, gconstpointer b)
{
  const ct_eval_init *x = a, *y = b;
  return x->frame != y->frame ? x->frame - y->frame : (int) x->id - (int) y->id;
}

GArray *
ct_eval_read_init (const char *path, int from, int to, GError ** error)
{
  gchar *text = NULL;
  if (!g_file_get_contents (path, &text, NULL, error))
    return NULL;
  GArray *out = g_array_new (FALSE, FALSE, sizeof (ct_eval_init));
  GHashTable *seen = g_hash_table_new_full (g_int64_hash, g_int64_equal,
      g_free, NULL);
  GHashTable *started = g_hash_table_new (NULL, NULL);
  gchar **lines = g_strsplit (text, "\n", -1);
  g_free (text);
  gboolean otb = FALSE, decided = FALSE;
  int otb_line = 0;
  for (int i = 0; lines[i] != NULL; i++) {
    gchar *line = g_strstrip (lines[i]);
    if (line[0] == '\0' || line[0] == '#')
      continue;
    double v[10];
    gboolean bad;
    int n = parse_numbers (line, v, 10, &bad);
    if (!decided) {
      /* Four numbers a line: OTB; six or more: MOTChallenge. */
      otb = n == 4;
      decided = TRUE;
    }
    if (bad || (otb && n != 4) || (!otb && n < 6)) {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_INVAL,
          "%s:%d: expected %s, got \"%s\"", path, i + 1,
          otb ? "x,y,w,h" : "frame,id,x,y,w,h[,...]", line);
      goto fail;
    }
    ct_eval_init row;
    if (otb) {
      /* Line k is frame k; only the first counts, at frame max (1, from). */
      if (otb_line++ > 0)
        continue;
      row.frame = from > 1 ? from : 1;
      row.id = 1;
      row.box.x = (float) (v[0] - 1);
      row.box.y = (float) (v[1] - 1);
      row.box.w = (float) v[2];
      row.box.h = (float) v[3];
    } else {
      /* Checked before the casts: a value past the type is no frame. */
      if (!(v[0] >= 1 && v[0] <= G_MAXINT && v[1] >= 0 && v[1] <= G_MAXUINT32)
          || v[0] != floor (v[0]) || v[1] != floor (v[1])) {
        g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_INVAL,
            "%s:%d: frame and id must be whole numbers, frame in 1..%d and "
            "id in 0..%u", path, i + 1, G_MAXINT, G_MAXUINT32);
        goto fail;
      }
      row.frame = (int) v[0];
      row.id = (guint) v[1];
      row.box.x = (float) (v[2] - 1);
      row.box.y = (float) (v[3] - 1);
      row.box.w = (float) v[4];
      row.box.h = (float) v[5];
      gint64 key = ((gint64) row.frame << 32) | row.id;
      if (g_hash_table_contains (seen, &key)) {
        g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_INVAL,
            "%s:%d: id %u appears twice in frame %d", path, i + 1, row.id,
            row.frame);
        goto fail;
      }
      gint64 *k = g_new (gint64, 1);
      *k = key;
      g_hash_table_add (seen, k);
      if (row.frame < from || (to > 0 && row.frame > to)
          || g_hash_table_contains (started, GUINT_TO_POINTER (row.id)))
        continue;
    }
    /* The tracker's own rule; a value past a float's range became
     * infinite and fails it too. */
    if (!ct_box_valid (&row.box)) {
      g_set_error (error, G_FILE_ERROR, G_FILE_ERROR_INVAL,
          "%s:%d: the box has no area of 1x1 px at least, or lies beyond "
          "+-2^24 px", path, i + 1);
      goto fail;
    }
    g_hash_table_add (started, GUINT_TO_POINTER (row.id));
    g_array_append_val (out, row);
  }
  g_strfreev (lines);
  g_hash_table_destroy (started);
  g_hash_table_destroy (seen);
  g_array_sort (out, by_frame);
  return out;

fail:
  g_strfreev (lines);
  g_hash_table_destroy (started);
  g_hash_table_destroy (seen);
  g_array_free (out, TRUE);
  return NULL;
}
