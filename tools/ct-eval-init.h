/* The initial boxes cornertrack-eval starts targets from. */
#ifndef CT_EVAL_INIT_H
#define CT_EVAL_INIT_H

#include <glib.h>

#include "ct-box.h"

typedef struct
{
  int frame;      /* 1-based frame at which the target starts */
  guint id;       /* the id the file gives it */
  ct_box box;     /* 0-based pixels */
} ct_eval_init;

/* Reads MOTChallenge rows "frame,id,x,y,w,h,..." (1-based frames and
 * pixels): each id starts at its first row inside [from, to] (to <= 0: no
 * end), later rows ignored. Or an OTB file, "x,y,w,h" a line: its first line
 * starts id 1 at frame max (1, from). Returns ct_eval_init sorted by frame,
 * or NULL with error naming the file and line of a malformed row, an id
 * repeated within a frame or a box without area. */
GArray *ct_eval_read_init (const char *path, int from, int to,
    GError ** error);

#endif
