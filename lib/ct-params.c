#include "ct-params.h"

#include <stddef.h>

#include "ct-error-private.h"

void
ct_params_init (ct_params *p)
{
  p->n_corners = 8;
  p->n_particles = 160;
  p->alpha = 0.2;
  p->sigma = 1.0;
  p->tra = 5;
  p->patch_radius = 6.0;
  p->shape_scale = 1.0;
  p->reassoc_radius = 8.0;
  p->reassoc_motion = 0.75;
  p->motion_ratio = 0.35;
  p->figure_ground = 1;
  p->resample_threshold = 2.0;
  p->window_margin = 4.0;
  p->proposal_correction = 0;
  p->estimate = CT_ESTIMATE_MMSE;
  p->colour_search = CT_COLOUR_SEARCH_ALWAYS;
  p->colour_hold = 0.6;
  p->scale_gain = 0.25;
  p->duplicate_iou = 0.4;
  p->max_targets = 64;
  p->lost_fraction = 0.25;
  p->lost_timeout = 25;
  p->confident_threshold = 0.4;
  p->region_margin = 16.0;
  ct_klt_params_init (&p->klt);
}

static int
in_range (double v, double lo, double hi)
{
  return v >= lo && v <= hi;
}

#define CHECK_RANGE(field, lo, hi)                                          \
  do {                                                                      \
    if (!in_range ((double) p->field, lo, hi))                              \
      return ct_error_set (err, CT_ERR_INVALID,                             \
          "params: " #field " = %g is not in [%g, %g]", (double) p->field,  \
          (double) (lo), (double) (hi));                                    \
  } while (0)

ct_status
ct_params_validate (const ct_params *p, ct_error *err)
{
  if (p == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "params: NULL");
  CHECK_RANGE (n_corners, 1, 32);
  CHECK_RANGE (n_particles, 1, 4096);
  CHECK_RANGE (alpha, 0.0, 1.0);
  CHECK_RANGE (sigma, 1e-3, 50.0);
  CHECK_RANGE (tra, 1, 1000);
  CHECK_RANGE (patch_radius, 1.0, 64.0);
  CHECK_RANGE (shape_scale, 1e-3, 50.0);
  CHECK_RANGE (reassoc_radius, 1e-3, 100.0);
  CHECK_RANGE (reassoc_motion, 1e-3, 100.0);
  CHECK_RANGE (motion_ratio, 0.0, 1.0);
  CHECK_RANGE (figure_ground, 0, 1);
  CHECK_RANGE (resample_threshold, 0.0, 1000.0);
  CHECK_RANGE (window_margin, 0.0, 100.0);
  CHECK_RANGE (proposal_correction, 0, 1);
  CHECK_RANGE (estimate, CT_ESTIMATE_MMSE, CT_ESTIMATE_MAP);
  CHECK_RANGE (colour_search, CT_COLOUR_SEARCH_OFF, CT_COLOUR_SEARCH_ALWAYS);
  CHECK_RANGE (colour_hold, 0.0, 1.0);
  CHECK_RANGE (scale_gain, 0.0, 1.0);
  CHECK_RANGE (duplicate_iou, 1e-6, 1.0);
  CHECK_RANGE (max_targets, 1, 1024);
  CHECK_RANGE (lost_fraction, 0.0, 1.0);
  CHECK_RANGE (lost_timeout, 0, 100000);
  CHECK_RANGE (confident_threshold, 0.0, 1.0);
  CHECK_RANGE (region_margin, 0.0, 1000.0);
  return ct_klt_params_validate (&p->klt, err);
}
