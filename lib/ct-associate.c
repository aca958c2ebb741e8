/* Association: which branch of eq. 5 each corner takes this frame. The
 * target's motion comes first (its followed corners, figure over ground),
 * then each corner is followed by KLT, coasts (AR2, or occluded), or is
 * re-associated to a feature that moves like the target. */
#include "ct-private.h"

#include <math.h>

double
ct_alike_tolerance (const ct_params *p, double speed)
{
  return fmax (p->reassoc_motion, p->motion_ratio * speed);
}

bool
ct_feature_live (const ct_klt_feature *f)
{
  return f->status == CT_FEATURE_TRACKED || f->status == CT_FEATURE_NEW;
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
ct_in_boxes (const ct_box *boxes, int n, float x, float y)
{
  for (int i = 0; i < n; i++)
    if (ct_box_contains (&boxes[i], x, y))
      return true;
  return false;
}

bool
ct_in_occlusion (const ct_step_ctx *ctx, float x, float y)
{
  return ct_in_boxes (ctx->occluders, ctx->n_occluders, x, y);
}

bool
ct_beside_another (const ct_step_ctx *ctx, ct_box b, float margin)
{
  ct_box ring = ct_box_grow (b, margin);
  for (int k = 0; k < ctx->n_occluders; k++)
    if (ct_box_iou (ring, ctx->occluders[k]) > 0.0f)
      return true;
  return false;
}

int
ct_occluders_reaching (ct_step_ctx *ctx, ct_box region)
{
  /* Slack of a pixel and more than the rounding of a far edge, which is
   * a sum of floats; a NaN edge fails every comparison and keeps the
   * box. */
  float x1 = region.x + region.w, y1 = region.y + region.h;
  float sx = 1.0f + 1e-5f * (fabsf (region.x) + fabsf (x1));
  float sy = 1.0f + 1e-5f * (fabsf (region.y) + fabsf (y1));
  float x0 = region.x - sx, y0 = region.y - sy;
  x1 += sx;
  y1 += sy;
  int n = 0;
  for (int i = 0; i < ctx->n_occluders; i++) {
    ct_box b = ctx->occluders[i];
    if (b.x > x1 || b.y > y1 || b.x + b.w < x0 || b.y + b.h < y0)
      continue;
    ctx->occluders[i] = ctx->occluders[n];
    ctx->occluders[n++] = b;
  }
  return n;
}

/* A feature is free for a corner when no other corner, of this target or of
 * another, follows it already. */
bool
ct_feature_taken (const ct_target *tg, int n, const ct_step_ctx *ctx,
    uint32_t id)
{
  for (int i = 0; i < n; i++)
    if (tg->assoc[i].feature == id)
      return true;
  for (int i = 0; i < ctx->n_taken; i++)
    if (ctx->taken[i] == id)
      return true;
  return false;
}

/* The target's motion this frame and how it was measured. */
typedef struct {
  double vx, vy;
  int followed;   /* corners whose feature KLT tracked, outside occlusions */
  double tol2;    /* squared motion difference that still counts as alike */
} motion;

/* Whether the ring between a target's box and the box grown by
 * region_margin, outside every other target, holds three tracked features
 * or more: background seen around the target, for the figure/ground test
 * to set its corners against. */
static bool
background_around (const ct_target *tg, const ct_observation *obs,
    const ct_step_ctx *ctx)
{
  ct_box outer = ct_box_grow (tg->box, (float) ctx->p->region_margin);
  int n = 0;
  for (int j = 0; j < obs->n_feats && n < 3; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (f->status == CT_FEATURE_TRACKED && ct_box_contains (&outer, f->x, f->y)
        && !ct_box_contains (&tg->box, f->x, f->y)
        && !ct_in_occlusion (ctx, f->x, f->y))
      n++;
  }
  return n >= 3;
}

/* The median KLT motion of the followed corners; with figure over ground,
 * of those among them that move unlike the background, when they are two
 * or more and a quarter of the followed at least; the box's last motion
 * when none is followed. The background's motion is the image's dominant
 * one, not the ring's median: on PETS 31% of the rings' medians moved by
 * more than reassoc_motion under a still camera, likely a trailing box's
 * own target seen in its ring (docs/parameters.md, "Figure and ground
 * against the image's dominant motion"). */
static motion
target_motion (const ct_target *tg, const ct_observation *obs,
    const ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  float mdx[32], mdy[32];
  motion m = { 0.0, 0.0, 0, 0.0 };
  for (int i = 0; i < p->n_corners; i++) {
    const ct_corner_assoc *a = &tg->assoc[i];
    const ct_klt_feature *f = a->feature ? ct_find_feature (obs, a->feature)
        : NULL;
    if (f && f->status == CT_FEATURE_TRACKED
        && !ct_in_occlusion (ctx, tg->est[i].x, tg->est[i].y)) {
      mdx[m.followed] = f->dx;
      mdy[m.followed] = f->dy;
      m.followed++;
    }
  }
  /* Split on the pairs before any median reorders them. */
  float fdx[32], fdy[32];
  int moving = 0;
  if (p->figure_ground && m.followed >= 2
      && background_around (tg, obs, ctx)) {
    double still2 = p->reassoc_motion * p->reassoc_motion;
    for (int k = 0; k < m.followed; k++) {
      double ex = mdx[k] - obs->dominant.x, ey = mdy[k] - obs->dominant.y;
      if (ex * ex + ey * ey > still2) {
        fdx[moving] = mdx[k];
        fdy[moving++] = mdy[k];
      }
    }
  }
  if (moving >= 2 && 4 * moving >= m.followed) {
    m.vx = ct_median (fdx, moving);
    m.vy = ct_median (fdy, moving);
  } else if (m.followed > 0) {
    m.vx = ct_median (mdx, m.followed);
    m.vy = ct_median (mdy, m.followed);
  } else {
    m.vx = tg->box_vx + obs->camera.x;
    m.vy = tg->box_vy + obs->camera.y;
  }
  double tol = ct_alike_tolerance (p, hypot (m.vx, m.vy));
  m.tol2 = tol * tol;
  return m;
}

static bool
moves_like (const ct_klt_feature *f, const motion *m)
{
  double ex = f->dx - m->vx, ey = f->dy - m->vy;
  return ex * ex + ey * ey <= m->tol2;
}

/* Whether the target moves, relative to the camera, no faster than the
 * figure/ground test's still motion. */
static bool
still (const motion *m, const ct_observation *obs, const ct_params *p)
{
  double ex = m->vx - obs->camera.x, ey = m->vy - obs->camera.y;
  return ex * ex + ey * ey <= p->reassoc_motion * p->reassoc_motion;
}

/* Re-association (eq. 5, third branch): a tracked feature near where the
 * corner should be and moving like the target. */
static const ct_klt_feature *
find_similar (const ct_target *tg, int n, const ct_observation *obs,
    const ct_step_ctx *ctx, ct_pt predicted, const motion *m)
{
  double r = ctx->p->reassoc_radius * ctx->p->sigma, best = r * r;
  const ct_klt_feature *pick = NULL;
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (f->status != CT_FEATURE_TRACKED)
      continue;
    double dx = f->x - predicted.x, dy = f->y - predicted.y;
    double d2 = dx * dx + dy * dy;
    if (d2 > best || !moves_like (f, m))
      continue;
    if (ct_in_occlusion (ctx, f->x, f->y)
        || ct_feature_taken (tg, n, ctx, f->id))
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
    const ct_step_ctx *ctx, const motion *m)
{
  double best = -1.0;
  const ct_klt_feature *pick = NULL;
  /* A tracked feature that moves unlike the target belongs to something
   * else in the box. A new one has no motion yet, so it can serve only a
   * target that is still: in a moving target's box, new features are
   * mostly the background it uncovers, and a box whose corners all take
   * them stops on that background (a walker leaving the view). */
  bool new_ones = still (m, obs, ctx->p);
  for (int j = 0; j < obs->n_feats; j++) {
    const ct_klt_feature *f = &obs->feats[j];
    if (!ct_feature_live (f) || !ct_box_contains (&tg->box, f->x, f->y))
      continue;
    bool alike = f->status == CT_FEATURE_TRACKED ? moves_like (f, m)
        : new_ones;
    if (!alike)
      continue;
    if (ct_in_occlusion (ctx, f->x, f->y)
        || ct_feature_taken (tg, n, ctx, f->id))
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

static void
set_proposal (ct_corner_proposal *pr, ct_corner_mode mode, float mx,
    float my, float var)
{
  pr->mode = mode;
  pr->mx = mx;
  pr->my = my;
  pr->var = var;
}

/* Corner i has no feature to follow this frame: it coasts on its last
 * motion (AR2) or, lost for Tra frames or more, takes a new feature. */
static void
coast_or_reassociate (ct_target *tg, int i, const ct_observation *obs,
    const ct_step_ctx *ctx, const motion *m, bool off_frame)
{
  const ct_params *p = ctx->p;
  int n = p->n_corners;
  float var = (float) (p->sigma * p->sigma);
  ct_corner_assoc *a = &tg->assoc[i];
  a->feature = 0;
  a->lost_frames++;
  /* A corner lost before it was ever followed has no last motion of its
   * own (the paper's v is undefined): it takes the target's. */
  if (!a->has_motion) {
    a->vx = (float) m->vx - obs->camera.x;
    a->vy = (float) m->vy - obs->camera.y;
  }
  const ct_klt_feature *s = NULL;
  if (a->lost_frames >= p->tra && !off_frame) {
    ct_pt predicted = { tg->est[i].x + (float) m->vx,
      tg->est[i].y + (float) m->vy };
    s = find_similar (tg, n, obs, ctx, predicted, m);
    if (s == NULL && a->lost_frames >= 2 * p->tra)
      s = find_in_box (tg, n, i, obs, ctx, m);
  }
  if (s != NULL) {
    a->feature = s->id;
    a->lost_frames = 0;
    a->vx = s->dx - obs->camera.x;
    a->vy = s->dy - obs->camera.y;
    a->has_motion = s->status == CT_FEATURE_TRACKED;
    set_proposal (&tg->proposal[i], CT_MODE_REASSOCIATED, s->x, s->y, var);
  } else {
    /* Its own last motion, and the camera's of this frame. */
    set_proposal (&tg->proposal[i], CT_MODE_AR2, a->vx + obs->camera.x,
        a->vy + obs->camera.y, 2 * var);
  }
}

void
ct_target_choose_proposals (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  float var = (float) (p->sigma * p->sigma);
  motion m = target_motion (tg, obs, ctx);
  /* A target whose box centre has left the image re-associates nothing: the
   * features left in its box belong to the background it left. */
  bool off_frame = !ct_box_centre_inside (tg->box, obs->width, obs->height);

  for (int i = 0; i < p->n_corners; i++) {
    ct_corner_assoc *a = &tg->assoc[i];
    const ct_klt_feature *f = a->feature ? ct_find_feature (obs, a->feature)
        : NULL;
    if (ct_in_occlusion (ctx, tg->est[i].x, tg->est[i].y)) {
      /* Eq. 5, second branch, x_{k-1}(i) in O: the feature there may belong
       * to the occluder, so the association is dropped and the corner keeps
       * its last motion. */
      a->feature = 0;
      a->lost_frames++;
      set_proposal (&tg->proposal[i], CT_MODE_OCCLUDED,
          a->vx + obs->camera.x, a->vy + obs->camera.y, 2 * var);
      continue;
    }
    /* A feature that moves unlike the rest of the target (three or more
     * followed) is a distractor, such as background seen at the rim: a
     * KLT failure for eq. 5. */
    bool agrees = f && (m.followed < 3 || moves_like (f, &m));
    if (f && f->status == CT_FEATURE_TRACKED && agrees) {
      a->vx = f->dx - obs->camera.x;
      a->vy = f->dy - obs->camera.y;
      a->has_motion = true;
      a->lost_frames = 0;
      set_proposal (&tg->proposal[i], CT_MODE_KLT, f->dx, f->dy, var);
      continue;
    }
    coast_or_reassociate (tg, i, obs, ctx, &m, off_frame);
  }
}
