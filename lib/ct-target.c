/* One target: its slot's memory, its start by zones of the first box (sec.
 * 4.3), and the order of a frame's step: association (ct-associate.c), the
 * particle filter (ct-particles.c), the box (ct-follow.c) and its colour
 * search (ct-colour-search.c), then the colour reference and the track
 * state. */
#include "ct-private.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

bool
ct_target_alloc (ct_target *tg, const ct_params *p)
{
  size_t np = (size_t) p->n_particles, n = (size_t) p->n_corners;
  memset (tg, 0, sizeof *tg);
  tg->particles = calloc (np * n, sizeof *tg->particles);
  tg->spare = calloc (np * n, sizeof *tg->spare);
  tg->logw = calloc (np, sizeof *tg->logw);
  tg->w = calloc (np, sizeof *tg->w);
  tg->logw_free = calloc (np, sizeof *tg->logw_free);
  tg->logq = calloc (np, sizeof *tg->logq);
  tg->index = calloc (np > n ? np : n, sizeof *tg->index);
  tg->est = calloc (n, sizeof *tg->est);
  tg->prev = calloc (n, sizeof *tg->prev);
  tg->assoc = calloc (n, sizeof *tg->assoc);
  tg->proposal = calloc (n, sizeof *tg->proposal);
  tg->published = calloc (n, sizeof *tg->published);
  tg->visible = calloc (n, sizeof *tg->visible);
  tg->followed = calloc (n, sizeof *tg->followed);
  tg->ref = calloc (n * CT_HIST_BINS, sizeof *tg->ref);
  tg->model = calloc (CT_HIST_BINS, sizeof *tg->model);
  bool both = p->colour_model == CT_COLOUR_MODEL_BOTH;
  tg->surround = both ? calloc (CT_HIST_BINS, sizeof *tg->surround) : NULL;
  if (p->keypoint_recovery && !ct_keymodel_alloc (&tg->keys))
    return false;
  return tg->particles && tg->spare && tg->logw && tg->w && tg->logw_free
      && tg->logq && tg->index && tg->est && tg->prev && tg->assoc
      && tg->proposal && tg->published && tg->visible && tg->followed
      && tg->ref && tg->model && (tg->surround || !both);
}

void
ct_target_release (ct_target *tg)
{
  free (tg->particles);
  free (tg->spare);
  free (tg->logw);
  free (tg->w);
  free (tg->logw_free);
  free (tg->logq);
  free (tg->index);
  free (tg->est);
  free (tg->prev);
  free (tg->assoc);
  free (tg->proposal);
  free (tg->published);
  free (tg->visible);
  free (tg->followed);
  free (tg->ref);
  free (tg->model);
  free (tg->surround);
  ct_keymodel_release (&tg->keys);
  memset (tg, 0, sizeof *tg);
}

void
ct_target_publish_corners (ct_target *tg, int n)
{
  for (int i = 0; i < n; i++) {
    tg->published[i].x = tg->est[i].x;
    tg->published[i].y = tg->est[i].y;
    tg->published[i].mode = tg->proposal[i].mode;
  }
}

/* The colour reference H*_k: each corner's patch histogram at the estimate.
 * An occluded corner keeps its last one: its patch shows the occluder. */
static void
update_reference (ct_target *tg, const ct_observation *obs, int n, float h)
{
  for (int i = 0; i < n; i++)
    if (tg->phase != CT_TARGET_ACTIVE
        || tg->proposal[i].mode != CT_MODE_OCCLUDED) {
      float *ref = tg->ref + (size_t) i * CT_HIST_BINS;
      ct_patch_histogram (obs->map, tg->est[i].x, tg->est[i].y, h, ref);
      ct_hist_sqrt (ref);
    }
}

/* The corners drawn from the box less half a KLT window (at most 15% of a
 * side): a feature on the rim has a window that straddles the background
 * and is tracked with it. Returns the features there in ctx->near. */
static int
gather_start_features (const ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box box, ct_box *inner)
{
  float half = ctx->p->klt.window_size / 2.0f;
  float ix = fminf (half, 0.15f * box.w), iy = fminf (half, 0.15f * box.h);
  ct_box in = { box.x + ix, box.y + iy, box.w - 2 * ix, box.h - 2 * iy };
  int count = 0;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (!ct_feature_live (f) || !ct_box_contains (&in, f->x, f->y)
        || ct_feature_taken (tg, 0, ctx, f->id))
      continue;
    ctx->near[count].x = f->x;
    ctx->near[count].y = f->y;
    ctx->near_index[count++] = j;
  }
  *inner = in;
  return count;
}

void
ct_target_start_at (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box box)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  ct_box inner;
  int count = gather_start_features (tg, obs, ctx, box, &inner);
  ct_init_zones (ctx->near, ctx->zone_index, count, inner, n, ctx->rng,
      tg->est, tg->index);

  int anchored = 0;
  for (int i = 0; i < n; i++) {
    memset (&tg->assoc[i], 0, sizeof tg->assoc[i]);
    memset (&tg->proposal[i], 0, sizeof tg->proposal[i]);
    if (tg->index[i] >= 0) {
      tg->assoc[i].feature = obs->feats[ctx->near_index[tg->index[i]]].id;
      tg->proposal[i].mode = CT_MODE_KLT;
      anchored++;
    } else {
      /* No feature in this zone: the corner searches for one at once. */
      tg->assoc[i].lost_frames = p->tra;
      tg->proposal[i].mode = CT_MODE_AR2;
    }
  }

  /* The Gaussian prior of sec. 4.3, centred on the chosen corners. */
  for (int m = 0; m < np; m++) {
    for (int i = 0; i < n; i++) {
      ct_pt *x = &tg->particles[(size_t) m * n + i];
      x->x = tg->est[i].x + (float) (ct_rng_gaussian (ctx->rng) * p->sigma);
      x->y = tg->est[i].y + (float) (ct_rng_gaussian (ctx->rng) * p->sigma);
    }
  }
  ct_particles_reset_weights (tg, np);

  float h = (float) p->patch_radius;
  ct_fill_bins_around (obs, tg->est, (size_t) n, h);
  update_reference (tg, obs, n, h);
  ct_target_publish_corners (tg, n);

  tg->box = box;
  tg->box_vx = tg->box_vy = 0.0f;
  tg->confidence = (float) anchored / n;
  tg->state = CT_TRACK_TRACKING;
  tg->lost_streak = 0;
}

void
ct_target_init (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx)
{
  ct_box box = ct_box_clip (tg->box, obs->width, obs->height);
  ct_target_start_at (tg, obs, ctx, box);

  float m = (float) ctx->p->region_margin;
  ct_binmap_fill_box (obs->map, obs->frame, ct_box_grow (box, m));
  ct_box_models (obs->map, box, m, ctx->p->colour_model, tg->model,
      tg->surround, ctx->box_scratch);
  ct_target_measure_search_offset (tg, obs, ctx, tg->first);
  tg->box_rho = -1.0;
  tg->phase = CT_TARGET_ACTIVE;
}

static void
update_state (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx,
    double colour)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, anchored = 0, occluded = 0;
  for (int i = 0; i < n; i++) {
    ct_corner_mode mode = tg->proposal[i].mode;
    anchored += mode == CT_MODE_KLT || mode == CT_MODE_REASSOCIATED;
    occluded += mode == CT_MODE_OCCLUDED;
  }
  ct_target_publish_corners (tg, n);
  int visible = n - occluded;
  tg->confidence = visible > 0
      ? (float) ((double) anchored / n * fmax (colour, 0.0)) : 0.0f;

  bool outside = !ct_box_centre_inside (tg->box, obs->width, obs->height)
      || ct_box_visible_fraction (tg->box, obs->width, obs->height)
      < CT_BOX_VISIBLE_MIN;
  if (outside)
    tg->state = CT_TRACK_LOST;
  else if (2 * occluded >= n)
    tg->state = CT_TRACK_OCCLUDED;
  else if (anchored < p->lost_fraction * visible
      && !(tg->box_rho >= p->colour_hold))
    tg->state = CT_TRACK_LOST;
  else
    tg->state = CT_TRACK_TRACKING;
  tg->lost_streak = tg->state == CT_TRACK_LOST ? tg->lost_streak + 1 : 0;
  tg->age++;
  tg->since_confident = tg->confidence >= p->confident_threshold
      ? 0 : tg->since_confident + 1;
}

void
ct_target_step (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners;
  float h = (float) p->patch_radius;

  memcpy (tg->prev, tg->est, (size_t) n * sizeof *tg->prev);
  ct_particles_step (tg, obs, ctx);

  /* The corners' references are taken where their own filter put them,
   * before the colour search moves them: taken after, they adopt whatever
   * the search settled on, and the corners can no longer pull a box back
   * from a wrong match. */
  ct_fill_bins_around (obs, tg->est, (size_t) n, h);
  for (int i = 0; i < n; i++)
    tg->visible[i] = tg->proposal[i].mode != CT_MODE_OCCLUDED;
  double colour = ct_colour_likelihood (obs->map, tg->est, tg->visible, n, h,
      tg->ref, ctx->hist, NULL);
  update_reference (tg, obs, n, h);

  ct_box last = tg->box;
  int followed = ct_target_follow_box (tg, p, obs->camera);
  ct_target_search_box (tg, obs, ctx, last, followed);
  update_state (tg, obs, ctx, colour);
  ct_target_update_model (tg, obs, ctx);
}
