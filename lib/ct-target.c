/* One target's particle filter: the association of its corners with KLT
 * features, the choice of the branch of eq. 5 for each corner, the weights of
 * eq. 1 with the likelihood of eq. 10, the estimate and the resampling. */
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
  tg->logq = calloc (np, sizeof *tg->logq);
  tg->index = calloc (np > n ? np : n, sizeof *tg->index);
  tg->est = calloc (n, sizeof *tg->est);
  tg->prev = calloc (n, sizeof *tg->prev);
  tg->pub = calloc (n, sizeof *tg->pub);
  tg->cs = calloc (n, sizeof *tg->cs);
  tg->prop = calloc (n, sizeof *tg->prop);
  tg->ref = calloc (n * CT_HIST_BINS, sizeof *tg->ref);
  tg->model = calloc (CT_HIST_BINS, sizeof *tg->model);
  tg->visible = calloc (n, sizeof *tg->visible);
  return tg->particles && tg->spare && tg->logw && tg->w && tg->logq
      && tg->index && tg->est && tg->prev && tg->pub && tg->cs && tg->prop
      && tg->ref && tg->model && tg->visible;
}

void
ct_target_release (ct_target *tg)
{
  free (tg->particles);
  free (tg->spare);
  free (tg->logw);
  free (tg->w);
  free (tg->logq);
  free (tg->index);
  free (tg->est);
  free (tg->prev);
  free (tg->pub);
  free (tg->cs);
  free (tg->prop);
  free (tg->ref);
  free (tg->model);
  free (tg->visible);
  memset (tg, 0, sizeof *tg);
}

const ct_klt_feature *
ct_find_feature (const ct_observation *obs, uint32_t id)
{
  int lo = 0, hi = obs->n_feats - 1;
  while (lo <= hi) {
    int mid = lo + (hi - lo) / 2;
    uint32_t v = obs->feats[mid].id;
    if (v == id)
      return &obs->feats[mid];
    if (v < id)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return NULL;
}

bool
ct_box_contains (const ct_box *b, float x, float y)
{
  return x >= b->x && y >= b->y && x <= b->x + b->w && y <= b->y + b->h;
}

float
ct_box_iou (ct_box a, ct_box b)
{
  float x0 = fmaxf (a.x, b.x), y0 = fmaxf (a.y, b.y);
  float x1 = fminf (a.x + a.w, b.x + b.w), y1 = fminf (a.y + a.h, b.y + b.h);
  float inter = fmaxf (x1 - x0, 0.0f) * fmaxf (y1 - y0, 0.0f);
  float uni = a.w * a.h + b.w * b.h - inter;
  return uni > 0.0f ? inter / uni : 0.0f;
}

bool
ct_in_occlusion (const ct_step_ctx *ctx, float x, float y)
{
  for (int i = 0; i < ctx->n_occluders; i++)
    if (ct_box_contains (&ctx->occluders[i], x, y))
      return true;
  return false;
}

static bool
is_live (const ct_klt_feature *f)
{
  return f->status == CT_FEATURE_TRACKED || f->status == CT_FEATURE_NEW;
}

/* A feature is free for a corner when no other corner, of this target or of
 * another, follows it already. */
static bool
is_taken (const ct_target *tg, int n, const ct_step_ctx *ctx, uint32_t id)
{
  for (int i = 0; i < n; i++)
    if (tg->cs[i].feature == id)
      return true;
  for (int i = 0; i < ctx->n_taken; i++)
    if (ctx->taken[i] == id)
      return true;
  return false;
}

ct_box
ct_box_follow (ct_box box, const ct_pt *prev, const ct_pt *cur,
    const bool *use, int n, float scale_gain)
{
  float ratio[32 * 31 / 2], dx[32], dy[32];
  int r = 0, k = 0;
  bool any = false;
  for (int i = 0; i < n; i++) {
    any |= use[i];
    for (int j = 0; use[i] && j < i; j++) {
      if (!use[j])
        continue;
      float d0 = hypotf (prev[i].x - prev[j].x, prev[i].y - prev[j].y);
      float d1 = hypotf (cur[i].x - cur[j].x, cur[i].y - cur[j].y);
      if (d0 > 2.0f)
        ratio[r++] = d1 / d0;
    }
  }
  /* Four corners (six pairs) at least, so that one or two distracted
   * corners cannot set the scale. */
  float scale = r >= CT_SCALE_MIN_PAIRS
      ? 1.0f + scale_gain * (ct_median (ratio, r) - 1.0f) : 1.0f;
  /* Scaling about the box centre c, a corner at p moves to
   * c + t + scale (p - c): each corner implies a translation t; the median
   * of those is the centre's motion. */
  float cx = box.x + box.w / 2, cy = box.y + box.h / 2;
  for (int i = 0; i < n; i++) {
    if (any && !use[i])
      continue;
    dx[k] = cur[i].x - cx - scale * (prev[i].x - cx);
    dy[k++] = cur[i].y - cy - scale * (prev[i].y - cy);
  }
  ct_box out;
  out.w = box.w * scale;
  out.h = box.h * scale;
  out.x = cx + ct_median (dx, k) - out.w / 2;
  out.y = cy + ct_median (dy, k) - out.h / 2;
  return out;
}

static ct_box
bounds_of (const ct_pt *pts, size_t n, float margin)
{
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    x0 = fminf (x0, pts[i].x);
    y0 = fminf (y0, pts[i].y);
    x1 = fmaxf (x1, pts[i].x);
    y1 = fmaxf (y1, pts[i].y);
  }
  ct_box b = { x0 - margin, y0 - margin, x1 - x0 + 2 * margin,
    y1 - y0 + 2 * margin };
  return b;
}

static void
fill_bins_around (const ct_observation *obs, const ct_pt *pts, size_t n_pts,
    float h)
{
  ct_box b = bounds_of (pts, n_pts, h);
  if (!(b.w >= 0 && b.h >= 0))
    return;
  ct_binmap_fill (obs->map, obs->frame, (int) floorf (b.x) - 1,
      (int) floorf (b.y) - 1, (int) ceilf (b.x + b.w) + 2,
      (int) ceilf (b.y + b.h) + 2);
}

/* The colour reference H*_k: each corner's patch histogram at the estimate.
 * An occluded corner keeps its last one: its patch shows the occluder. */
static void
update_reference (ct_target *tg, const ct_observation *obs, int n, float h)
{
  for (int i = 0; i < n; i++)
    if (tg->phase != CT_TARGET_ACTIVE || tg->cs[i].mode != CT_MODE_OCCLUDED)
      ct_patch_histogram (obs->map, tg->est[i].x, tg->est[i].y, h,
        tg->ref + (size_t) i * CT_HIST_BINS);
}

static ct_box
clip_box (ct_box b, int width, int height)
{
  float x0 = fmaxf (b.x, 0.0f), y0 = fmaxf (b.y, 0.0f);
  float x1 = fminf (b.x + b.w, (float) width);
  float y1 = fminf (b.y + b.h, (float) height);
  ct_box c = { x0, y0, fmaxf (x1 - x0, 0.0f), fmaxf (y1 - y0, 0.0f) };
  return c;
}

void
ct_target_init (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  ct_box box = clip_box (tg->box, obs->width, obs->height);
  /* Corners are drawn from the box less half a KLT window (at most 15% of a
   * side): a feature on the rim has a window that straddles the background
   * and is tracked with it. */
  float half = p->klt.window_size / 2.0f;
  float ix = fminf (half, 0.15f * box.w), iy = fminf (half, 0.15f * box.h);
  ct_box inner = { box.x + ix, box.y + iy, box.w - 2 * ix, box.h - 2 * iy };

  int count = 0;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (!is_live (f) || !ct_box_contains (&inner, f->x, f->y)
        || is_taken (tg, 0, ctx, f->id))
      continue;
    ctx->near[count].x = f->x;
    ctx->near[count].y = f->y;
    ctx->near_index[count++] = j;
  }
  ct_init_zones (ctx->near, ctx->zone_index, count, inner, n, ctx->rng,
      tg->est, tg->index);

  for (int i = 0; i < n; i++) {
    ct_corner_state *cs = &tg->cs[i];
    memset (cs, 0, sizeof *cs);
    if (tg->index[i] >= 0) {
      cs->feature = obs->feats[ctx->near_index[tg->index[i]]].id;
      cs->mode = CT_MODE_KLT;
    } else {
      /* No feature in this zone: the corner searches for one at once. */
      cs->lost_frames = p->tra;
      cs->mode = CT_MODE_AR2;
    }
  }

  /* The Gaussian prior of sec. 4.3, centred on the chosen corners. */
  for (int m = 0; m < np; m++) {
    for (int i = 0; i < n; i++) {
      ct_pt *x = &tg->particles[(size_t) m * n + i];
      x->x = tg->est[i].x + (float) (ct_rng_gaussian (ctx->rng) * p->sigma);
      x->y = tg->est[i].y + (float) (ct_rng_gaussian (ctx->rng) * p->sigma);
    }
    tg->logw[m] = -log ((double) np);
    tg->w[m] = 1.0 / np;
  }

  float h = (float) p->patch_radius;
  fill_bins_around (obs, tg->est, (size_t) n, h);
  update_reference (tg, obs, n, h);

  tg->box = box;
  tg->box_vx = tg->box_vy = 0.0f;
  float m = (float) p->region_margin;
  ct_binmap_fill (obs->map, obs->frame, (int) floorf (box.x - m) - 1,
      (int) floorf (box.y - m) - 1, (int) ceilf (box.x + box.w + m) + 2,
      (int) ceilf (box.y + box.h + m) + 2);
  ct_box_model (obs->map, box, m, tg->model, ctx->box_scratch);
  tg->box_rho = -1.0;

  int anchored = 0;
  for (int i = 0; i < n; i++) {
    anchored += tg->cs[i].feature != 0;
    tg->pub[i].x = tg->est[i].x;
    tg->pub[i].y = tg->est[i].y;
    tg->pub[i].mode = tg->cs[i].mode;
  }
  tg->confidence = (float) anchored / n;
  tg->state = CT_TRACK_TRACKING;
  tg->lost_streak = 0;
  tg->phase = CT_TARGET_ACTIVE;
}

/* Re-association (eq. 5, third branch): a tracked feature near where the
 * corner should be and moving like the target. */
static const ct_klt_feature *
find_similar (const ct_target *tg, int n, const ct_observation *obs,
    const ct_step_ctx *ctx, ct_pt predicted, float mvx, float mvy,
    double tol2)
{
  double r = ctx->p->reassoc_radius * ctx->p->sigma, best = r * r;
  const ct_klt_feature *pick = NULL;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (f->status != CT_FEATURE_TRACKED)
      continue;
    double dx = f->x - predicted.x, dy = f->y - predicted.y;
    double d2 = dx * dx + dy * dy;
    double ex = f->dx - mvx, ey = f->dy - mvy;
    if (d2 > best || ex * ex + ey * ey > tol2)
      continue;
    if (ct_in_occlusion (ctx, f->x, f->y) || is_taken (tg, n, ctx, f->id))
      continue;
    best = d2;
    pick = f;
  }
  return pick;
}

/* After a longer loss: any live feature inside the box, the one farthest from
 * the other corners, so that the state keeps covering the object. */
static const ct_klt_feature *
find_in_box (const ct_target *tg, int n, int self, const ct_observation *obs,
    const ct_step_ctx *ctx, float mvx, float mvy, double tol2)
{
  double best = -1.0;
  const ct_klt_feature *pick = NULL;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (!is_live (f) || !ct_box_contains (&tg->box, f->x, f->y))
      continue;
    /* A tracked feature that moves unlike the target belongs to something
     * else in the box; a new one has no motion yet and may serve. */
    double ex = f->dx - mvx, ey = f->dy - mvy;
    if (f->status == CT_FEATURE_TRACKED && ex * ex + ey * ey > tol2)
      continue;
    if (ct_in_occlusion (ctx, f->x, f->y) || is_taken (tg, n, ctx, f->id))
      continue;
    double nearest = INFINITY;
    for (int i = 0; i < n; i++) {
      if (i == self)
        continue;
      double dx = f->x - tg->est[i].x, dy = f->y - tg->est[i].y;
      nearest = fmin (nearest, dx * dx + dy * dy);
    }
    if (nearest > best) {
      best = nearest;
      pick = f;
    }
  }
  return pick;
}

/* The background's motion around a target: the median motion of the tracked
 * features in the ring between its box and the box grown by region_margin,
 * outside every other target. False with fewer than three such features. */
static bool
background_motion (const ct_target *tg, const ct_observation *obs,
    const ct_step_ctx *ctx, float *bx, float *by)
{
  enum { MAX_RING = 64 };
  float rx[MAX_RING], ry[MAX_RING];
  float m = (float) ctx->p->region_margin;
  ct_box outer = { tg->box.x - m, tg->box.y - m, tg->box.w + 2 * m,
    tg->box.h + 2 * m };
  int n = 0;
  for (int j = 0; j < obs->n_feats && n < MAX_RING; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (f->status != CT_FEATURE_TRACKED || !ct_box_contains (&outer, f->x, f->y)
        || ct_box_contains (&tg->box, f->x, f->y)
        || ct_in_occlusion (ctx, f->x, f->y))
      continue;
    rx[n] = f->dx;
    ry[n++] = f->dy;
  }
  if (n < 3)
    return false;
  *bx = ct_median (rx, n);
  *by = ct_median (ry, n);
  return true;
}

/* Median of v[0..n); v is reordered. */
float
ct_median (float *v, int n)
{
  for (int i = 1; i < n; i++) {
    float x = v[i];
    int j = i - 1;
    while (j >= 0 && v[j] > x) {
      v[j + 1] = v[j];
      j--;
    }
    v[j + 1] = x;
  }
  return n % 2 ? v[n / 2] : 0.5f * (v[n / 2 - 1] + v[n / 2]);
}

static void
set_proposal (ct_corner_proposal *pr, ct_case kase, float mx, float my,
    float var)
{
  pr->kase = kase;
  pr->mx = mx;
  pr->my = my;
  pr->var = var;
}

void
ct_target_choose_proposals (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners;
  float var = (float) (p->sigma * p->sigma);

  /* The target's motion: the median KLT motion of its followed corners, or
   * the box's last motion when none is followed. */
  float mdx[32], mdy[32];
  int followed = 0;
  for (int i = 0; i < n; i++) {
    const ct_corner_state *cs = &tg->cs[i];
    const ct_klt_feature *f = cs->feature ? ct_find_feature (obs, cs->feature)
        : NULL;
    if (f && f->status == CT_FEATURE_TRACKED
        && !ct_in_occlusion (ctx, tg->est[i].x, tg->est[i].y)) {
      mdx[followed] = f->dx;
      mdy[followed] = f->dy;
      followed++;
    }
  }
  /* Figure over ground: the corners that move unlike the background, when
   * there are enough of them, say how the target moves. Split on the pairs
   * before any median reorders them. */
  float fdx[32], fdy[32], bx, by;
  int moving = 0;
  if (p->figure_ground && followed >= 2
      && background_motion (tg, obs, ctx, &bx, &by)) {
    double still2 = p->reassoc_motion * p->reassoc_motion;
    for (int k = 0; k < followed; k++) {
      double ex = mdx[k] - bx, ey = mdy[k] - by;
      if (ex * ex + ey * ey > still2) {
        fdx[moving] = mdx[k];
        fdy[moving++] = mdy[k];
      }
    }
  }
  double mvx, mvy;
  if (moving >= 2 && 4 * moving >= followed) {
    mvx = ct_median (fdx, moving);
    mvy = ct_median (fdy, moving);
  } else if (followed > 0) {
    mvx = ct_median (mdx, followed);
    mvy = ct_median (mdy, followed);
  } else {
    mvx = tg->box_vx;
    mvy = tg->box_vy;
  }
  double tol = fmax (p->reassoc_motion, p->motion_ratio * hypot (mvx, mvy));
  double tol2 = tol * tol;
  /* A target whose box centre has left the image re-associates nothing: the
   * features left in its box belong to the background it left. */
  float bcx = tg->box.x + tg->box.w / 2, bcy = tg->box.y + tg->box.h / 2;
  bool off_frame = bcx < 0 || bcy < 0 || bcx >= obs->width
      || bcy >= obs->height;

  for (int i = 0; i < n; i++) {
    ct_corner_state *cs = &tg->cs[i];
    ct_corner_proposal *pr = &tg->prop[i];
    const ct_klt_feature *f = cs->feature ? ct_find_feature (obs, cs->feature)
        : NULL;
    if (ct_in_occlusion (ctx, tg->est[i].x, tg->est[i].y)) {
      /* Eq. 5, second branch, x_{k-1}(i) in O: the feature there may belong
       * to the occluder, so the association is dropped and the corner keeps
       * its last motion. */
      cs->feature = 0;
      cs->lost_frames++;
      cs->mode = CT_MODE_OCCLUDED;
      set_proposal (pr, CT_CASE_AR2, cs->vx, cs->vy, 2 * var);
      continue;
    }
    /* A feature that moves unlike the rest of the target (three or more
     * followed) is a distractor, such as background seen at the rim: a
     * KLT failure for eq. 5. */
    bool agrees = f && (followed < 3
        || (f->dx - mvx) * (f->dx - mvx) + (f->dy - mvy) * (f->dy - mvy)
        <= tol2);
    if (f && f->status == CT_FEATURE_TRACKED && agrees) {
      cs->vx = f->dx;
      cs->vy = f->dy;
      cs->has_motion = true;
      cs->lost_frames = 0;
      cs->mode = CT_MODE_KLT;
      set_proposal (pr, CT_CASE_KLT, f->dx, f->dy, var);
      continue;
    }
    cs->feature = 0;
    cs->lost_frames++;
    /* A corner lost before it was ever followed has no last motion of its
     * own (the paper's v is undefined): it takes the target's. */
    if (!cs->has_motion) {
      cs->vx = (float) mvx;
      cs->vy = (float) mvy;
    }
    const ct_klt_feature *s = NULL;
    if (cs->lost_frames >= p->tra && !off_frame) {
      ct_pt predicted = { tg->est[i].x + (float) mvx,
        tg->est[i].y + (float) mvy };
      s = find_similar (tg, n, obs, ctx, predicted, (float) mvx, (float) mvy,
          tol2);
      if (s == NULL && cs->lost_frames >= 2 * p->tra)
        s = find_in_box (tg, n, i, obs, ctx, (float) mvx, (float) mvy,
            tol2);
    }
    if (s != NULL) {
      cs->feature = s->id;
      cs->lost_frames = 0;
      cs->vx = s->dx;
      cs->vy = s->dy;
      cs->has_motion = s->status == CT_FEATURE_TRACKED;
      cs->mode = CT_MODE_REASSOCIATED;
      set_proposal (pr, CT_CASE_FEATURE, s->x, s->y, var);
    } else {
      cs->mode = CT_MODE_AR2;
      set_proposal (pr, CT_CASE_AR2, cs->vx, cs->vy, 2 * var);
    }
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
    if (is_live (f) && ct_box_contains (&reach, f->x, f->y)) {
      ctx->near[count].x = f->x;
      ctx->near[count].y = f->y;
      count++;
    }
  }
  return count;
}

/* Eq. 1 in the log domain for every drawn particle; the drawn states are in
 * tg->spare, their log q in tg->logq. */
static void
weigh (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx,
    double window)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  float h = (float) p->patch_radius;
  size_t total = (size_t) np * n;
  ct_box reach = bounds_of (tg->spare, total, (float) (5.0 * p->shape_scale));
  int n_z = gather_observed (obs, ctx, reach);
  fill_bins_around (obs, tg->spare, total, h);

  bool any_inside = false;
  for (int m = 0; m < np; m++) {
    const ct_pt *prev = tg->particles + (size_t) m * n;
    const ct_pt *cur = tg->spare + (size_t) m * n;
    for (int i = 0; i < n; i++)
      tg->visible[i] = !ct_in_occlusion (ctx, cur[i].x, cur[i].y);
    int n_vis = 0;
    double colour = ct_colour_likelihood (obs->map, cur, tg->visible, n, h,
        tg->ref, ctx->hist, &n_vis);
    /* With every corner hidden nothing is observed: the likelihood is flat. */
    double lik = 1.0;
    if (n_vis > 0) {
      double shape = ct_shape_likelihood (cur, tg->visible, n, ctx->near, n_z,
          p->shape_scale);
      lik = ct_mixed_likelihood (p->alpha, shape, colour);
    }
    double lw = tg->logw[m] + log (lik);
    if (p->proposal_correction)
      lw -= tg->logq[m];
    /* tg->w keeps the weight without the prior's window, for the case where
     * the window rejects every particle. */
    tg->w[m] = lw;
    bool inside = ct_prior_inside (prev, cur, tg->prop, n, window);
    any_inside |= inside;
    tg->logw[m] = inside ? lw : -INFINITY;
  }
  if (!any_inside)
    memcpy (tg->logw, tg->w, (size_t) np * sizeof *tg->logw);
}

static void
resample (ct_target *tg, const ct_params *p, ct_rng *rng)
{
  int n = p->n_corners, np = p->n_particles;
  ct_systematic_resample (tg->w, np, rng, tg->index);
  for (int m = 0; m < np; m++)
    memcpy (tg->spare + (size_t) m * n,
        tg->particles + (size_t) tg->index[m] * n, (size_t) n * sizeof (ct_pt));
  ct_pt *t = tg->particles;
  tg->particles = tg->spare;
  tg->spare = t;
  for (int m = 0; m < np; m++) {
    tg->w[m] = 1.0 / np;
    tg->logw[m] = -log ((double) np);
  }
  tg->resamples++;
}

static float
visible_fraction (ct_box b, int width, int height)
{
  if (b.w <= 0 || b.h <= 0)
    return 0.0f;
  ct_box c = clip_box (b, width, height);
  return (c.w * c.h) / (b.w * b.h);
}

static void
update_state (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx,
    double colour)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, anchored = 0, occluded = 0;
  for (int i = 0; i < n; i++) {
    ct_corner_mode mode = tg->cs[i].mode;
    anchored += mode == CT_MODE_KLT || mode == CT_MODE_REASSOCIATED;
    occluded += mode == CT_MODE_OCCLUDED;
    tg->pub[i].x = tg->est[i].x;
    tg->pub[i].y = tg->est[i].y;
    tg->pub[i].mode = mode;
  }
  int visible = n - occluded;
  tg->confidence = visible > 0
      ? (float) ((double) anchored / n * fmax (colour, 0.0)) : 0.0f;

  float cx = tg->box.x + tg->box.w / 2, cy = tg->box.y + tg->box.h / 2;
  bool outside = cx < 0 || cy < 0 || cx >= obs->width || cy >= obs->height
      || visible_fraction (tg->box, obs->width, obs->height) < 0.25f;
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

/* The box-level colour search (ct_params.colour_search): mean shift from
 * where the corners put the box; on a better colour match the box, the
 * corners and their particles move by the same shift. The shift stays out
 * of the box's velocity, which remains the corners' measured motion: fed
 * back, each correction was taken for motion and the box overshot (PETS
 * MOTA 0.23 with it, 0.28 without; docs/evaluation.md). */
static void
search_box (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx,
    int followed)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  ct_box b = tg->box;
  tg->box_rho = -1.0;
  if (p->colour_search == CT_COLOUR_SEARCH_OFF
      || (p->colour_search == CT_COLOUR_SEARCH_LOST && followed >= 2))
    return;
  /* Mean shift cannot see the part of a box outside the image and pulls it
   * back in: a target leaving the frame would stay at its edge. */
  if (b.x < 0 || b.y < 0 || b.x + b.w > obs->width
      || b.y + b.h > obs->height)
    return;
  float reach = fmaxf (b.w, b.h);
  ct_binmap_fill (obs->map, obs->frame, (int) floorf (b.x - reach) - 1,
      (int) floorf (b.y - reach) - 1, (int) ceilf (b.x + b.w + reach) + 2,
      (int) ceilf (b.y + b.h + reach) + 2);
  double rho0, rho;
  ct_box s = ct_mean_shift (obs->map, b, tg->model, CT_MEAN_SHIFT_STEPS,
      reach, ctx->box_scratch, &rho0, &rho);
  tg->box_rho = rho0;
  /* A shift that gains less than this is the noise of a histogram over a
   * moving box, and would take a box its corners hold well off them (0.34
   * px mean error on the synthetic scenes with the margin, 2.7 without). */
  if (!(rho > rho0 + CT_COLOUR_SEARCH_MARGIN))
    return;
  tg->box_rho = rho;
  float dx = s.x - b.x, dy = s.y - b.y;
  tg->box = s;
  for (int i = 0; i < n; i++) {
    tg->est[i].x += dx;
    tg->est[i].y += dy;
  }
  for (size_t k = 0; k < (size_t) np * n; k++) {
    tg->particles[k].x += dx;
    tg->particles[k].y += dy;
  }
}

void
ct_target_step (ct_target *tg, const ct_observation *obs, ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners, np = p->n_particles;
  float h = (float) p->patch_radius;

  memcpy (tg->prev, tg->est, (size_t) n * sizeof *tg->prev);
  ct_target_choose_proposals (tg, obs, ctx);

  /* The prior's window (sec. 4.2): the largest displacement any corner's
   * proposal makes, plus a margin for the proposal's own spread. */
  double window = 0.0;
  for (int i = 0; i < n; i++)
    if (tg->prop[i].kase != CT_CASE_FEATURE)
      window = fmax (window, hypot (tg->prop[i].mx, tg->prop[i].my));
  window += p->window_margin * p->sigma;

  for (int m = 0; m < np; m++) {
    double lq = 0.0;
    for (int i = 0; i < n; i++)
      lq += ct_proposal_draw (&tg->prop[i],
          tg->particles[(size_t) m * n + i], ctx->rng,
          &tg->spare[(size_t) m * n + i]);
    tg->logq[m] = lq;
  }
  weigh (tg, obs, ctx, window);

  ct_pt *t = tg->particles;
  tg->particles = tg->spare;
  tg->spare = t;

  ct_normalise_weights (tg->logw, tg->w, np);
  ct_estimate_state (tg->particles, tg->w, np, n, p->estimate, tg->est);
  if (ct_estimate_spread (tg->particles, tg->w, np, n, tg->est)
      > p->resample_threshold)
    resample (tg, p, ctx->rng);
  else
    for (int m = 0; m < np; m++)
      tg->logw[m] = log (tg->w[m]);

  /* The corners' references are taken where their own filter put them,
   * before the colour search moves them: taken after, they adopt whatever
   * the search settled on, and the corners can no longer pull a box back
   * from a wrong match (PETS MOTA 0.11 against 0.22, docs/evaluation.md). */
  fill_bins_around (obs, tg->est, (size_t) n, h);
  for (int i = 0; i < n; i++)
    tg->visible[i] = tg->cs[i].mode != CT_MODE_OCCLUDED;
  double colour = ct_colour_likelihood (obs->map, tg->est, tg->visible, n, h,
      tg->ref, ctx->hist, NULL);
  update_reference (tg, obs, n, h);

  /* The box follows the corners that KLT followed this frame; the others
   * are extrapolated (AR), jumped (re-associated) or hidden. */
  int followed = 0;
  for (int i = 0; i < n; i++)
    followed += tg->visible[i] = tg->cs[i].mode == CT_MODE_KLT;
  if (followed >= CT_BOX_MIN_FOLLOWED) {
    ct_box b = ct_box_follow (tg->box, tg->prev, tg->est, tg->visible, n,
        (float) p->scale_gain);
    tg->box_vx = (b.x + b.w / 2) - (tg->box.x + tg->box.w / 2);
    tg->box_vy = (b.y + b.h / 2) - (tg->box.y + tg->box.h / 2);
    tg->box = b;
  } else {
    tg->box.x += tg->box_vx;
    tg->box.y += tg->box_vy;
  }
  search_box (tg, obs, ctx, followed);
  update_state (tg, obs, ctx, colour);
}
