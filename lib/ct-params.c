/* The tracker's parameters: the defaults (documented beside each field in
 * ct-params.h) and the one table of their ranges, which validation and the
 * element's property specs both read. */
#include "ct-params.h"

#include <limits.h>
#include <stddef.h>
#include <string.h>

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
  p->camera_motion = 0;
  p->keypoint_recovery = 1;
  p->resample_threshold = 2.0;
  p->window_margin = 4.0;
  p->proposal_correction = 0;
  p->estimate = CT_ESTIMATE_MMSE;
  p->colour_search = CT_COLOUR_SEARCH_ALWAYS;
  p->colour_model = CT_COLOUR_MODEL_BOTH;
  p->colour_hold = 0.6;
  p->model_update = 0.01;
  p->scale_gain = 0.25;
  p->perspective = 1;
  p->duplicate_iou = 0.2;
  p->max_targets = 64;
  p->lost_fraction = 0.25;
  p->lost_timeout = 25;
  p->confident_threshold = 0.4;
  p->region_margin = 16.0;
  p->n_threads = 0;
  p->probation = 3;
  p->detection_iou = 0.3;
  p->detection_gain = 0.5;
  p->reid_timeout = 50;
  p->auto_init = CT_AUTO_INIT_OFF;
  ct_klt_params_init (&p->klt);
}

/* Enums are read and written as int. */
_Static_assert (sizeof (ct_estimate) == sizeof (int), "enum as int");
_Static_assert (sizeof (ct_colour_search) == sizeof (int), "enum as int");
_Static_assert (sizeof (ct_colour_model) == sizeof (int), "enum as int");
_Static_assert (sizeof (ct_auto_init) == sizeof (int), "enum as int");

#define INT_FIELD(f, lo, hi) \
  { #f, offsetof (ct_params, f), CT_PARAM_INT, lo, hi }
#define DOUBLE_FIELD(f, lo, hi) \
  { #f, offsetof (ct_params, f), CT_PARAM_DOUBLE, lo, hi }

static const ct_param_range ranges[] = {
  INT_FIELD (n_corners, 1, CT_MAX_CORNERS),
  INT_FIELD (n_particles, 1, 4096),
  DOUBLE_FIELD (alpha, 0.0, 1.0),
  DOUBLE_FIELD (sigma, 1e-3, 50.0),
  INT_FIELD (tra, 1, 1000),
  DOUBLE_FIELD (patch_radius, 1.0, 64.0),
  DOUBLE_FIELD (shape_scale, 1e-3, 50.0),
  DOUBLE_FIELD (reassoc_radius, 1e-3, 100.0),
  DOUBLE_FIELD (reassoc_motion, 1e-3, 100.0),
  DOUBLE_FIELD (motion_ratio, 0.0, 1.0),
  INT_FIELD (figure_ground, 0, 1),
  INT_FIELD (camera_motion, 0, 1),
  INT_FIELD (keypoint_recovery, 0, 1),
  DOUBLE_FIELD (resample_threshold, 0.0, 1000.0),
  DOUBLE_FIELD (window_margin, 0.0, 100.0),
  INT_FIELD (proposal_correction, 0, 1),
  INT_FIELD (estimate, CT_ESTIMATE_MMSE, CT_ESTIMATE_MAP),
  INT_FIELD (colour_search, CT_COLOUR_SEARCH_OFF, CT_COLOUR_SEARCH_ALWAYS),
  INT_FIELD (colour_model, CT_COLOUR_MODEL_BACKGROUND,
      CT_COLOUR_MODEL_BOTH),
  DOUBLE_FIELD (colour_hold, 0.0, 1.0),
  DOUBLE_FIELD (model_update, 0.0, 1.0),
  DOUBLE_FIELD (scale_gain, 0.0, 1.0),
  INT_FIELD (perspective, 0, 1),
  DOUBLE_FIELD (duplicate_iou, 1e-6, 1.0),
  INT_FIELD (max_targets, 1, 1024),
  DOUBLE_FIELD (lost_fraction, 0.0, 1.0),
  INT_FIELD (lost_timeout, 0, 100000),
  DOUBLE_FIELD (confident_threshold, 0.0, 1.0),
  DOUBLE_FIELD (region_margin, 0.0, 1000.0),
  INT_FIELD (n_threads, 0, CT_MAX_THREADS),
  INT_FIELD (probation, 1, 1000),
  DOUBLE_FIELD (detection_iou, 1e-6, 1.0),
  DOUBLE_FIELD (detection_gain, 0.0, 1.0),
  INT_FIELD (reid_timeout, 0, 100000),
  INT_FIELD (auto_init, CT_AUTO_INIT_OFF, CT_AUTO_INIT_MOTION),
  INT_FIELD (klt.max_features, CT_KLT_MAX_FEATURES_MIN,
      CT_KLT_MAX_FEATURES_MAX),
};

const ct_param_range *
ct_params_ranges (int *n)
{
  *n = (int) (sizeof ranges / sizeof ranges[0]);
  return ranges;
}

const ct_param_range *
ct_params_find_range (const char *name)
{
  for (size_t i = 0; name != NULL && i < sizeof ranges / sizeof ranges[0];
      i++)
    if (strcmp (ranges[i].name, name) == 0)
      return &ranges[i];
  return NULL;
}

double
ct_params_get (const ct_params *p, const ct_param_range *r)
{
  const char *field = (const char *) p + r->offset;
  return r->type == CT_PARAM_INT ? *(const int *) field
      : *(const double *) field;
}

void
ct_params_set (ct_params *p, const ct_param_range *r, double value)
{
  char *field = (char *) p + r->offset;
  /* Clamped to int before the cast, NaN to INT_MIN: a value out of the
   * field's range stays out of it, for ct_params_validate to name. */
  if (r->type == CT_PARAM_INT)
    *(int *) field = value >= INT_MAX ? INT_MAX
        : value > INT_MIN ? (int) value : INT_MIN;
  else
    *(double *) field = value;
}

ct_status
ct_params_validate (const ct_params *p, ct_error *err)
{
  if (p == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "params: NULL");
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
    double v = ct_params_get (p, &ranges[i]);
    if (!(v >= ranges[i].min && v <= ranges[i].max))
      return ct_error_set (err, CT_ERR_INVALID,
          "params: %s = %g is not in [%g, %g]", ranges[i].name, v,
          ranges[i].min, ranges[i].max);
  }
  return ct_klt_params_validate (&p->klt, err);
}
