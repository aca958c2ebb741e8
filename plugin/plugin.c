/* Registers the cornertrack plugin's elements, and nothing else. */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <gst/gst.h>

#include "gstcornertrack.h"
#include "gstcornertrackdetect.h"
#include "gstcornertrackoverlay.h"

static gboolean
plugin_init (GstPlugin * plugin)
{
  gboolean ret = FALSE;
  ret |= GST_ELEMENT_REGISTER (cornertrack, plugin);
  ret |= GST_ELEMENT_REGISTER (cornertrackoverlay, plugin);
  ret |= GST_ELEMENT_REGISTER (cornertrackdetect, plugin);
  return ret;
}

GST_PLUGIN_DEFINE (GST_VERSION_MAJOR, GST_VERSION_MINOR, cornertrack,
    "Multi-target tracking with a corner-based particle filter",
    plugin_init, PACKAGE_VERSION, "LGPL", "cornertrack",
    "cornertrack")
