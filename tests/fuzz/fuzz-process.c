/* Fuzz target: the tracker on frames and boxes made from the input. The
 * first bytes choose the size, format and parameters, the next ones boxes
 * (any float, NaN and huge ones included) and actions, the rest fills the
 * pixels; every call must return a status, and tracks stay finite. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cornertrack.h"
#include "fuzz.h"

typedef struct {
  const uint8_t *p;
  size_t n;
} reader;

static uint32_t
take (reader *r, int bytes)
{
  uint32_t v = 0;
  for (int i = 0; i < bytes; i++) {
    v = v << 8 | (r->n ? *r->p : 0);
    if (r->n) {
      r->p++;
      r->n--;
    }
  }
  return v;
}

/* A box coordinate: usually a pixel position, sometimes any float. */
static float
coordinate (reader *r)
{
  uint32_t v = take (r, 4);
  if ((v & 7) == 0) {
    float f;
    memcpy (&f, &v, sizeof f);
    return f;
  }
  return (float) ((int32_t) (v >> 3) % 400);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  reader r = { data, size };
  static const ct_format formats[] = { CT_FORMAT_RGB, CT_FORMAT_BGRX,
    CT_FORMAT_I420, CT_FORMAT_NV12, CT_FORMAT_GRAY8, CT_FORMAT_YUY2 };
  int width = 8 + (int) (take (&r, 1) % 120);
  int height = 8 + (int) (take (&r, 1) % 90);
  ct_format format = formats[take (&r, 1) % 6];
  ct_params p;
  ct_params_init (&p);
  p.n_particles = 1 + (int) (take (&r, 1) % 40);
  p.n_corners = 1 + (int) (take (&r, 1) % 12);
  p.colour_search = (ct_colour_search) (take (&r, 1) % 3);
  p.colour_model = (ct_colour_model) (take (&r, 1) % 3);
  p.max_targets = 8;
  p.klt.max_features = 60;
  ct_rng rng;
  ct_rng_seed (&rng, take (&r, 2));
  ct_tracker *t;
  if (ct_tracker_new (&p, &rng, &t, NULL) != CT_OK)
    abort ();

  size_t plane = (size_t) width * height;
  uint8_t *pixels = malloc (plane * 4);
  uint8_t *gray = malloc (plane);
  int frames = 1 + (int) (take (&r, 1) % 6);
  for (int f = 0; f < frames; f++) {
    int actions = (int) (take (&r, 1) % 4);
    for (int a = 0; a < actions; a++) {
      uint32_t kind = take (&r, 1) % 8;
      if (kind == 0) {
        ct_tracker_remove_target (t, take (&r, 1) % 10, NULL);
      } else if (kind == 1) {
        ct_tracker_restart (t);
      } else if (kind == 2) {
        ct_tracker_rescale (t, 0.5 + (take (&r, 1) % 8) / 4.0, 1.0, NULL);
      } else {
        ct_box b = { coordinate (&r), coordinate (&r), coordinate (&r),
          coordinate (&r) };
        ct_tracker_add_target (t, &b, 0, NULL, NULL);
      }
    }
    for (size_t k = 0; k < plane * 4; k++)
      pixels[k] = r.n ? (uint8_t) take (&r, 1) : (uint8_t) (k * 31 + f * 7);
    ct_frame fr = { format, width, height, { pixels, NULL, NULL },
      { width * 4, 0, 0 } };
    int cw = (width + 1) / 2;
    if (format == CT_FORMAT_I420) {
      fr.planes[1] = pixels + plane;
      fr.planes[2] = pixels + 2 * plane;
      fr.strides[0] = width;
      fr.strides[1] = fr.strides[2] = cw;
    } else if (format == CT_FORMAT_NV12) {
      fr.planes[1] = pixels + plane;
      fr.strides[0] = width;
      fr.strides[1] = 2 * cw;
    } else if (format == CT_FORMAT_GRAY8) {
      fr.strides[0] = width;
    }
    ct_gray_view g;
    if (!ct_frame_gray_view (&fr, &g)) {
      if (ct_frame_to_gray (&fr, gray, width, NULL) != CT_OK)
        abort ();
      ct_gray_view packed = { gray, width, height, width };
      g = packed;
    }
    if (ct_tracker_process (t, &fr, &g, NULL) != CT_OK)
      abort ();
    int n;
    const ct_track *tracks = ct_tracker_get_tracks (t, &n);
    for (int k = 0; k < n; k++) {
      ct_rect rect;
      if (!isfinite (tracks[k].box.x) || !isfinite (tracks[k].box.w))
        abort ();
      ct_box_to_rect (&tracks[k].box, width, height, &rect);
    }
  }
  free (pixels);
  free (gray);
  ct_tracker_free (t);
  return 0;
}
