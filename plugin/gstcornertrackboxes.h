/* The `targets` property's syntax: boxes "x,y,w,h" in pixels, separated by
 * ';', for example "120,80,40,90;300,60,35,80". */
#ifndef GST_CORNER_TRACK_BOXES_H
#define GST_CORNER_TRACK_BOXES_H

#include <glib.h>

#include "ct-box.h"

G_BEGIN_DECLS

/* Parses text into an array of ct_box; NULL or "" gives an empty array. On a
 * syntax error, a number beyond CT_BOX_LIMIT, or a box under 1 px wide or
 * high, returns NULL and sets error with the offending box's position and
 * text. */
GArray *gst_corner_track_parse_boxes (const gchar * text, GError ** error);

G_END_DECLS

#endif
