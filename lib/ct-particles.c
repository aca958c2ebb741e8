/* The particle step of one target: draws from the mixed proposal, weighs
 * by eq. 1 with the likelihood of eq. 10 over the visible corners, and
 * estimates, resampling when the estimate spreads (sec. 4.3). */
#include "ct-private.h"

#include <math.h>
#include <string.h>

void
ct_particles_reset_weights (ct_target *tg, int n_particles)
{
  for (int m = 0; m < n_particles; m++) {
    tg->logw[m] = -log ((double) n_particles);
    tg->w[m] = 1.0 / n_particles;
  }
}

static void
swap_particles (ct_target *tg)
{
  ct_pt *t = tg->particles;
  tg->particles = tg->spare;
  tg->spare = t;
}

/* The bin map's blocks under b grown by h; nothing for an empty or NaN b. */
static void
fill_bins_in (const ct_observation *obs, ct_box b, float h)
{
  b = ct_box_grow (b, h);
  if (b.w >= 0 && b.h >= 0)
    ct_binmap_fill_box (obs->map, obs->frame, b);
}

void
ct_fill_bins_around (const ct_observation *obs, const ct_pt *pts, size_t n,
    float h)
{
  fill_bins_in (obs, ct_box_bounds (pts, n, 0.0f), h);
}

/* The prior's window (sec. 4.2): the largest displacement any corner's
 * proposal makes, plus a margin for the proposal's own spread. */
static double
prior_window (const ct_target *tg, const ct_params *p)
{
  double window = 0.0;
  for (int i = 0; i < p->n_corners; i++)
    if (!ct_proposal_jumps (&tg->proposal[i]))
      window = fmax (window, hypot (tg->proposal[i].mx,
              tg->proposal[i].my));
  return window + p->window_margin * p->sigma;
}

/* Draws every particle into tg->spare, and with proposal_correction its
 * log q into tg->logq. */
static void
propose (ct_target *tg, const ct_params *p, ct_rng *rng)
{
  int n = p->n_corners;
  for (int m = 0; m < p->n_particles; m++) {
    double lq = 0.0;
    for (int i = 0; i < n; i++)
      ct_proposal_draw (&tg->proposal[i], tg->particles[(size_t) m * n + i],
          rng, &tg->spare[(size_t) m * n + i],
          p->proposal_correction ? &lq : NULL);
    tg->logq[m] = lq;
  }
}

/* The observed corners z_k(j) that can matter to this target's shape
 * likelihood: live features within reach of its particles. */
static int
gather_observed (const ct_observation *obs, ct_step_ctx *ctx, ct_box reach)
{
  int count = 0;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (ct_feature_live (f) && ct_box_contains (&reach, f->x, f->y)) {
      ctx->near[count].x = f->x;
      ctx->near[count].y = f->y;
      count++;
    }
  }
  return count;
}

/* Eq. 1 in the log domain for every drawn particle of tg->spare. */
static void
weigh (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx,
    double window)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  float h = (float) p->patch_radius;
  size_t total = (size_t) np * n;
  /* One pass over the particles for both boxes they need. */
  ct_box spread = ct_box_bounds (tg->spare, total, 0.0f);
  int n_z = gather_observed (obs, ctx, ct_box_grow (spread,
          (float) (CT_SHAPE_REACH * p->shape_scale)));
  ct_shape_sums (tg->spare, p->n_particles, n, ctx->near, n_z,
      p->shape_scale, ctx->near_corner, ctx->shape_s);
  fill_bins_in (obs, spread, h);

  ct_colour_cells *cells = ctx->cells;
  int n_near = ct_occluders_reaching (ctx, spread);
  for (size_t k = 0; k < total; k++)
    cells->visible[k] = !ct_in_boxes (ctx->occluders, n_near, tg->spare[k].x,
        tg->spare[k].y);
  ct_particles_colour (obs->map, tg->spare, np, n, h, tg->ref, cells,
      ctx->hist);

  bool any_inside = false;
  for (int m = 0; m < np; m++) {
    const ct_pt *prev = tg->particles + (size_t) m * n;
    const ct_pt *cur = tg->spare + (size_t) m * n;
    /* With every corner hidden nothing is observed: the likelihood is flat. */
    double lik = 1.0;
    if (cells->n_visible[m] > 0) {
      double shape = ct_shape_likelihood_of (ctx->shape_s + (size_t) m * n,
          cells->visible + (size_t) m * n, n);
      lik = ct_mixed_likelihood (p->alpha, shape, cells->colour[m]);
    }
    double lw = tg->logw[m] + log (lik);
    if (p->proposal_correction)
      lw -= tg->logq[m];
    tg->logw_free[m] = lw;
    bool inside = ct_prior_inside (prev, cur, tg->proposal, n, window);
    any_inside |= inside;
    tg->logw[m] = inside ? lw : -INFINITY;
  }
  if (!any_inside)
    memcpy (tg->logw, tg->logw_free, (size_t) np * sizeof *tg->logw);
}

static void
resample (ct_target *tg, const ct_params *p, ct_rng *rng)
{
  int n = p->n_corners, np = p->n_particles;
  ct_systematic_resample (tg->w, np, rng, tg->index);
  for (int m = 0; m < np; m++)
    memcpy (tg->spare + (size_t) m * n,
        tg->particles + (size_t) tg->index[m] * n, (size_t) n * sizeof (ct_pt));
  swap_particles (tg);
  ct_particles_reset_weights (tg, np);
  tg->resamples++;
}

void
ct_particles_step (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  double window = prior_window (tg, p);
  propose (tg, p, ctx->rng);
  weigh (tg, obs, ctx, window);
  swap_particles (tg);

  ct_normalise_weights (tg->logw, tg->w, np);
  ct_estimate_state (tg->particles, tg->w, np, n, p->estimate, tg->est);
  if (ct_estimate_spread (tg->particles, tg->w, np, n, tg->est)
      > p->resample_threshold)
    resample (tg, p, ctx->rng);
  else
    for (int m = 0; m < np; m++)
      tg->logw[m] = log (tg->w[m]);
}
