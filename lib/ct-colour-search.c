/* The box-level colour search (ct_params.colour_search): mean shift
 * (ct-meanshift.c) from where the corners put the box; on a better colour
 * match the box, the corners and their particles move by the same shift.
 * Not in the paper; docs/parameters.md measures it. */
#include "ct-private.h"

#include <math.h>

static void
shift_target (ct_target *tg, const ct_params *p, float dx, float dy)
{
  int n = p->n_corners;
  for (int i = 0; i < n; i++) {
    tg->est[i].x += dx;
    tg->est[i].y += dy;
  }
  for (size_t k = 0; k < (size_t) p->n_particles * n; k++) {
    tg->particles[k].x += dx;
    tg->particles[k].y += dy;
  }
}

/* colour_model both: whether the object-surround model matches s no worse
 * than b, from their normalised histograms (hist_s NULL: s is read again).
 * The background model keeps the box off background seen inside it, the
 * surround model off a look-alike that lacks the target's rarer colours; a
 * shift the one wants and the other does not refuse is rarely either
 * mistake (docs/parameters.md, "Both models"). True without that model. */
static bool
surround_allows (const ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, const float *hist_b, ct_box s, const float *hist_s)
{
  if (tg->surround == NULL)
    return true;
  double there;
  if (hist_s != NULL) {
    there = ct_bhattacharyya (hist_s, tg->surround);
  } else {
    ct_binmap_fill_box (obs->map, obs->frame, s);
    there = ct_box_similarity (obs->map, s, tg->surround, ctx->box_scratch);
  }
  return there >= ct_bhattacharyya (hist_b, tg->surround);
}

/* Whether motion (dx, dy) lies within tol of (rx, ry). */
static bool
within (double dx, double dy, double rx, double ry, double tol)
{
  double ex = dx - rx, ey = dy - ry;
  return ex * ex + ey * ey <= tol * tol;
}

/* Whether the box moved from b to to still holds half or more of the
 * target's own corners: those KLT followed this frame inside b that move
 * unlike the image's dominant motion and like the box, by the
 * re-association's tolerance. A corner already outside b says nothing
 * against the shift, nor does one that moves with the background (a
 * ball's corners left on the wall behind it; the ground's under a panning
 * camera, whose parallax moves it by more than reassoc_motion: bag lost
 * 0.028 with that alone), nor one that moves unlike the box (a walker's
 * corners passed to the walker who crosses him: PETS lost 0.020 MOTA
 * without that test). True when no corner counts. */
static bool
keeps_its_corners (const ct_target *tg, const ct_observation *obs,
    const ct_params *p, ct_box b, ct_box to)
{
  double still = ct_alike_tolerance (p,
      hypot (obs->dominant.x, obs->dominant.y));
  double with_box = ct_alike_tolerance (p, hypot (tg->box_vx, tg->box_vy));
  int own = 0, kept = 0;
  for (int i = 0; i < p->n_corners; i++) {
    ct_pt c = tg->est[i];
    const ct_corner_assoc *a = &tg->assoc[i];
    if (!tg->followed[i] || !ct_box_contains (&b, c.x, c.y)
        || within (a->vx + obs->camera.x, a->vy + obs->camera.y,
            obs->dominant.x, obs->dominant.y, still)
        || !within (a->vx, a->vy, tg->box_vx, tg->box_vy, with_box))
      continue;
    own++;
    kept += ct_box_contains (&to, c.x, c.y);
  }
  return 2 * kept >= own;
}

/* b moved by sign times offset, in b's own width and height. */
static ct_box
offset_box (ct_box b, ct_pt offset, float sign)
{
  b.x += sign * offset.x * b.w;
  b.y += sign * offset.y * b.h;
  return b;
}

/* Mean shift from start moved by off (offset_box), over its part inside
 * the image: mean shift sees only the pixels inside, and the kernel of a
 * box across the image's edge pulls it back in over them, so a target
 * leaving the frame would stay at its edge. Returns where the whole box
 * goes, moved by its part's shift, less off; *part is where the part went,
 * and the rest is ct_mean_shift's. */
static ct_box
search_from (const ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box start, ct_pt off, float reach,
    double *rho_start, double *rho, float *start_hist, ct_box *part)
{
  start = offset_box (start, off, 1.0f);
  bool clipped = !ct_box_inside (start, obs->width, obs->height);
  ct_box b = clipped ? ct_box_clip (start, obs->width, obs->height) : start;
  *part = ct_mean_shift (obs->map, obs->frame, b, tg->model,
      CT_MEAN_SHIFT_STEPS, reach, ctx->box_scratch, rho_start, rho,
      start_hist);
  if (clipped) {
    start.x += part->x - b.x;
    start.y += part->y - b.y;
  } else {
    start = *part;
  }
  return offset_box (start, off, -1.0f);
}

void
ct_target_measure_search_offset (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box whole)
{
  ct_box b = tg->box;
  tg->search_offset.x = tg->search_offset.y = 0.0f;
  /* A box the frame's edge cuts shows part of its target (a walker
   * coming in), and the search's fixed point on it is that part's. */
  if (ctx->p->colour_search == CT_COLOUR_SEARCH_OFF
      || !ct_box_inside (whole, obs->width, obs->height))
    return;
  double rho0, rho;
  ct_pt none = { 0.0f, 0.0f };
  ct_box part, to = search_from (tg, obs, ctx, b, none, fmaxf (b.w, b.h),
      &rho0, &rho, NULL, &part);
  tg->search_offset.x = (to.x - b.x) / b.w;
  tg->search_offset.y = (to.y - b.y) / b.h;
}

void
ct_target_search_box (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box last, int followed)
{
  const ct_params *p = ctx->p;
  ct_box b = tg->box;
  int w = obs->width, h = obs->height;
  ct_pt before = tg->proposed;
  tg->box_rho = -1.0;
  tg->proposed.x = tg->proposed.y = 0.0f;
  if (p->colour_search == CT_COLOUR_SEARCH_OFF
      || (p->colour_search == CT_COLOUR_SEARCH_LOST
          && followed >= CT_SEARCH_HELD)
      || ct_box_visible_fraction (b, w, h) < CT_BOX_VISIBLE_MIN)
    return;
  /* Both starts may move as far as the box's part in view is long. */
  ct_box in_view = ct_box_inside (b, w, h) ? b : ct_box_clip (b, w, h);
  float reach = fmaxf (in_view.w, in_view.h);
  double rho0, rho;
  /* The box's histogram, and the result's in box_scratch, are kept for the
   * surround model's verdict below: the search has read both. */
  float *hist_b = ctx->box_scratch + CT_HIST_BINS;
  const float *hist_s = ctx->box_scratch;
  ct_box s;
  bool held = followed >= CT_SEARCH_HELD;
  bool beside = !held
      && ct_beside_another (ctx, in_view, (float) p->region_margin);
  /* Where the search alone moves the box, its fixed point's offset from
   * the target (ct_target_measure_search_offset) is taken out: the search
   * starts from the box moved by it and the box goes to where it settles
   * less it. Against followed corners or beside another target, where
   * the first frame's offset of a small walker does not hold (PETS), the
   * search runs from the box itself (docs/parameters.md). */
  ct_pt off = held || beside ? (ct_pt) { 0.0f, 0.0f } : tg->search_offset;
  ct_box to = search_from (tg, obs, ctx, b, off, reach, &rho0, &rho, hist_b,
      &s);
  tg->box_rho = rho0;
  /* A poor match where the box coasted, on a velocity its target may no
   * longer have (a bounce, a turn): mean shift's basin is about the box's
   * size, so the search also starts from where the target was, the
   * zero-motion hypothesis, and keeps the better match. Searched by its
   * part in view too when it was across the edge, it lost PETS 0.002 MOTA
   * for deer's 0.003 (24 seeds; docs/parameters.md). */
  if (rho < p->colour_hold && ct_box_inside (last, w, h)
      && (last.x != in_view.x || last.y != in_view.y)) {
    double rho_last0, rho_last;
    ct_box t_part;
    ct_box t = search_from (tg, obs, ctx, last, off, reach, &rho_last0,
        &rho_last, NULL, &t_part);
    if (rho_last > rho) {
      to = t;
      s = t_part;
      rho = rho_last;
    } else {
      hist_s = NULL;
    }
  }
  if (!(rho > rho0 + CT_SEARCH_GAIN_MARGIN))
    return;
  float dx = to.x - b.x, dy = to.y - b.y;
  tg->proposed.x = dx;
  tg->proposed.y = dy;
  /* Against corners that KLT follows, one frame's pull is not enough: in a
   * weak basin (a target that shares its colours with what surrounds it)
   * the search's gains are noise, each shift carries the corners off their
   * features, and KLT keeps them there. A box the corners let drift off its
   * target is pulled back the same way frame after frame. */
  if (held && before.x * dx + before.y * dy <= 0.0f)
    return;
  /* Nor may it carry the box off most of the target's own followed
   * corners: a look-alike a box's height away pulls frame after frame as
   * steadily as the target does (the dark wall above subway's walker, a
   * 38 px jump), and the corners on the walker are what tell them apart. */
  if (held && !keeps_its_corners (tg, obs, p, b, to))
    return;
  /* Whatever holds the box, the likeliest look-alike beside another
   * target is that target: there too the surround model must allow the
   * shift. A box alone, that only its colour moves (a bag, a ball whose
   * corners blur), is moved by the background model's search alone. */
  if ((held || beside) && !surround_allows (tg, obs, ctx, hist_b, s, hist_s))
    return;
  /* The shift stays out of the box's velocity, which remains the corners'
   * measured motion: fed back, each correction was taken for motion and the
   * box overshot. */
  tg->box_rho = rho;
  tg->box = to;
  shift_target (tg, p, dx, dy);
}

static void
blend (float *model, const float *cur, float a)
{
  for (int u = 0; u < CT_HIST_BINS; u++)
    model[u] = (1.0f - a) * model[u] + a * cur[u];
}

void
ct_target_update_model (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx)
{
  const ct_params *p = ctx->p;
  float a = (float) p->model_update, m = (float) p->region_margin;
  ct_box ring = ct_box_grow (tg->box, m);
  /* Only a box that holds its target teaches the model: a lost one, or a
   * match under colour_hold, would teach it the background. */
  if (a <= 0.0f || tg->state != CT_TRACK_TRACKING
      || !(tg->box_rho >= p->colour_hold)
      || !ct_box_inside (ring, obs->width, obs->height))
    return;
  float *cur = ctx->box_scratch + CT_HIST_BINS, cur_surround[CT_HIST_BINS];
  ct_binmap_fill_box (obs->map, obs->frame, ring);
  ct_box_models (obs->map, tg->box, m, p->colour_model, cur,
      tg->surround != NULL ? cur_surround : NULL, ctx->box_scratch);
  blend (tg->model, cur, a);
  if (tg->surround != NULL)
    blend (tg->surround, cur_surround, a);
}
