/* Fuzz target: cornertrack-eval's init-file reader, on the input written
 * to a file. Every row it returns must be a frame and a box the tracker
 * takes. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "ct-eval-init.h"
#include "fuzz.h"

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  static char path[64];
  if (path[0] == '\0')
    snprintf (path, sizeof path, "/tmp/ct-fuzz-init-%ld.txt", (long) getpid ());
  FILE *f = fopen (path, "wb");
  if (f == NULL)
    return 0;
  fwrite (data, 1, size, f);
  fclose (f);
  GError *err = NULL;
  GArray *rows = ct_eval_read_init (path, 1, 0, &err);
  if (rows != NULL) {
    for (guint i = 0; i < rows->len; i++) {
      const ct_eval_init *r = &g_array_index (rows, ct_eval_init, i);
      if (r->frame < 1 || !ct_box_valid (&r->box))
        abort ();
    }
    g_array_free (rows, TRUE);
  }
  g_clear_error (&err);
  unlink (path);
  return 0;
}
