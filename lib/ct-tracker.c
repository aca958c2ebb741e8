/* The multi-target tracker: one KLT pass per frame shared by every target,
 * occlusion areas from the other targets' boxes, ids, loss and dropping.
 *
 * A frame runs in three parts. What couples the targets runs first, in slot
 * order: starting pending targets and choosing each corner's branch of eq.
 * 5, where a corner may not take a feature another target holds. The
 * particle filters, the boxes and their colour searches then run in
 * parallel: each reads only its own target, the frame, and the boxes every
 * target had before the frame. Duplicates and dropping run last. */
#include "ct-private.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ct-autoinit.h"
#include "ct-detections.h"
#include "ct-error-private.h"
#include "ct-pool.h"
#include "ct-reid.h"
#include "ct-sort.h"

/* One thread's scratch for the target steps it runs. */
typedef struct {
  ct_step_ctx ctx;
  ct_box *occluders;
  uint32_t *taken;
  ct_pt *near, *near_corner;
  double *shape_s;
  int *near_index, *zone_index;
  ct_hist_scratch hist[3];
  ct_colour_cells cells;
  float box_scratch[2 * CT_HIST_BINS];
} ct_worker;

struct ct_tracker {
  ct_params p;
  uint64_t stream_key;  /* each target's random stream derives from it */
  ct_klt *klt;
  ct_target *targets;   /* max_targets slots, allocated once */
  uint32_t next_id;
  ct_binmap map;

  ct_track *tracks;
  int n_tracks;
  uint32_t *dropped;
  int n_dropped;
  ct_timing timing;

  ct_pool *pool;
  ct_worker *workers;   /* one per pool thread */
  int n_workers;

  /* Per-frame scratch, sized at creation. */
  ct_klt_region *regions;
  ct_box *boxes;        /* every slot's box before this frame's step */
  int *stepped;         /* the slots stepped in parallel this frame */
  float *motion_scratch; /* 4 * max_features: ct_camera_motion's */
  ct_match_scratch match;
  int *lapsed;          /* slots the detections drop this frame */
  int n_ignored, first_ignored; /* the last frame's detections not taken */
  ct_gallery gallery;   /* the lost tracks, for re-identification */
  ct_autoinit *autoinit; /* the detector-free start, or NULL when off */

  ct_orb *orb;          /* keypoint_recovery's, or NULL when off */
  ct_recover_scratch recover;
  int search_from;      /* the slot the next lost target is sought from */
  ct_ground ground;     /* the first boxes, for the published boxes' size */
};

static double
now_ms (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static bool
worker_alloc (ct_worker *w, const ct_params *p)
{
  size_t nt = (size_t) p->max_targets, nf = 2 * (size_t) p->klt.max_features;
  w->occluders = calloc (nt, sizeof *w->occluders);
  w->taken = calloc (nt * (size_t) p->n_corners, sizeof *w->taken);
  w->near = calloc (nf, sizeof *w->near);
  w->near_corner = calloc (nf, sizeof *w->near_corner);
  w->shape_s = calloc ((size_t) p->n_particles * (size_t) p->n_corners,
      sizeof *w->shape_s);
  w->near_index = calloc (nf, sizeof *w->near_index);
  w->zone_index = calloc (nf, sizeof *w->zone_index);
  bool cells = ct_colour_cells_alloc (&w->cells, p->n_particles,
      p->n_corners);
  ct_step_ctx ctx = { p, NULL, w->occluders, 0, w->taken, 0, w->near,
    w->near_index, w->zone_index, w->hist, &w->cells, w->box_scratch,
    w->near_corner, w->shape_s };
  w->ctx = ctx;
  return cells && w->occluders && w->taken && w->near && w->near_corner
      && w->shape_s && w->near_index && w->zone_index;
}

static void
worker_release (ct_worker *w)
{
  free (w->occluders);
  free (w->taken);
  free (w->near);
  free (w->near_corner);
  free (w->shape_s);
  free (w->near_index);
  free (w->zone_index);
  ct_colour_cells_release (&w->cells);
}

/* The pool's size for p: n_threads, or the cores for 0, and never more
 * threads than targets. */
static int
pool_threads (const ct_params *p)
{
  int n = p->n_threads > 0 ? p->n_threads : ct_pool_cores ();
  if (n > CT_MAX_THREADS)
    n = CT_MAX_THREADS;
  return n < p->max_targets ? n : p->max_targets;
}

ct_status
ct_tracker_new (const ct_params *p, ct_rng *rng, ct_tracker **out,
    ct_error *err)
{
  if (out == NULL || rng == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "tracker: NULL out or rng");
  *out = NULL;
  ct_status st = ct_params_validate (p, err);
  if (st != CT_OK)
    return st;
  ct_tracker *t = calloc (1, sizeof *t);
  if (t == NULL)
    return ct_error_set (err, CT_ERR_NOMEM, "tracker: out of memory");
  t->p = *p;
  t->stream_key = ct_rng_next (rng);
  t->next_id = 1;
  st = ct_klt_new (&p->klt, &t->klt, err);
  if (st != CT_OK) {
    free (t);
    return st;
  }
  size_t nt = (size_t) p->max_targets;
  t->targets = calloc (nt, sizeof *t->targets);
  t->tracks = calloc (nt, sizeof *t->tracks);
  t->dropped = calloc (nt, sizeof *t->dropped);
  t->regions = calloc (nt, sizeof *t->regions);
  t->boxes = calloc (nt, sizeof *t->boxes);
  t->stepped = calloc (nt, sizeof *t->stepped);
  t->motion_scratch = calloc (4 * (size_t) p->klt.max_features,
      sizeof *t->motion_scratch);
  t->lapsed = calloc (nt, sizeof *t->lapsed);

  t->pool = ct_pool_new (pool_threads (p));
  bool ok = t->targets && t->tracks && t->dropped && t->regions && t->boxes
      && t->stepped && t->motion_scratch && t->lapsed && t->pool
      && ct_match_scratch_alloc (&t->match, p->max_targets)
      && ct_gallery_alloc (&t->gallery, p->max_targets);
  if (ok) {
    int nw = ct_pool_size (t->pool);
    t->workers = calloc ((size_t) nw, sizeof *t->workers);
    ok = t->workers != NULL;
    for (int w = 0; ok && w < nw; w++, t->n_workers++)
      ok = worker_alloc (&t->workers[w], &t->p);
  }
  for (size_t i = 0; ok && i < nt; i++)
    ok = ct_target_alloc (&t->targets[i], p);
  if (ok && p->keypoint_recovery)
    ok = ct_recover_scratch_alloc (&t->recover);
  if (!ok) {
    ct_tracker_free (t);
    return ct_error_set (err, CT_ERR_NOMEM, "tracker: out of memory");
  }
  if (p->keypoint_recovery) {
    st = ct_orb_new (CT_RECOVER_KEYPOINTS, &t->orb, err);
    if (st != CT_OK) {
      ct_tracker_free (t);
      return st;
    }
  }
  if (p->auto_init == CT_AUTO_INIT_MOTION) {
    st = ct_autoinit_new (p, &t->autoinit, err);
    if (st != CT_OK) {
      ct_tracker_free (t);
      return st;
    }
  }
  *out = t;
  return CT_OK;
}

void
ct_tracker_free (ct_tracker *t)
{
  if (t == NULL)
    return;
  if (t->targets != NULL)
    for (int i = 0; i < t->p.max_targets; i++)
      ct_target_release (&t->targets[i]);
  ct_klt_free (t->klt);
  ct_autoinit_free (t->autoinit);
  ct_orb_free (t->orb);
  ct_recover_scratch_release (&t->recover);
  ct_pool_free (t->pool);
  for (int w = 0; w < t->n_workers; w++)
    worker_release (&t->workers[w]);
  free (t->workers);
  free (t->targets);
  free (t->tracks);
  free (t->dropped);
  free (t->regions);
  free (t->boxes);
  free (t->stepped);
  free (t->motion_scratch);
  free (t->lapsed);
  ct_match_scratch_release (&t->match);
  ct_gallery_release (&t->gallery);

  ct_binmap_release (&t->map);
  free (t);
}

static ct_target *
find_target (ct_tracker *t, uint32_t id)
{
  for (int i = 0; i < t->p.max_targets; i++)
    if (t->targets[i].phase != CT_TARGET_FREE && t->targets[i].id == id)
      return &t->targets[i];
  return NULL;
}

ct_status
ct_tracker_add_target (ct_tracker *t, const ct_box *box,
    uint32_t requested_id, uint32_t *out_id, ct_error *err)
{
  if (t == NULL || box == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "add: NULL tracker or box");
  if (!ct_box_valid (box))
    return ct_error_set (err, CT_ERR_INVALID,
        "add: box %gx%g at (%g, %g) is not at least 1x1 px within +-2^24 px",
        box->w, box->h, box->x, box->y);
  if (requested_id != 0 && find_target (t, requested_id) != NULL)
    return ct_error_set (err, CT_ERR_INVALID, "add: id %u is in use",
        requested_id);
  if (requested_id == 0 && t->next_id == UINT32_MAX)
    return ct_error_set (err, CT_ERR_FULL, "add: ids exhausted");
  ct_target *tg = NULL;
  for (int i = 0; i < t->p.max_targets && tg == NULL; i++)
    if (t->targets[i].phase == CT_TARGET_FREE)
      tg = &t->targets[i];
  if (tg == NULL)
    return ct_error_set (err, CT_ERR_FULL, "add: %d targets already",
        t->p.max_targets);
  uint32_t id = requested_id != 0 ? requested_id : t->next_id;
  /* The caller's id is not given back to a new track as well. */
  for (int i = 0; i < t->gallery.size; i++)
    if (t->gallery.entries[i].id == id)
      t->gallery.entries[i].id = 0;
  if (id >= t->next_id)
    t->next_id = id == UINT32_MAX ? UINT32_MAX : id + 1;
  tg->id = id;
  ct_rng_derive (&tg->rng, t->stream_key, id);
  tg->box = *box;
  tg->phase = CT_TARGET_PENDING;
  tg->age = tg->since_confident = tg->lost_streak = tg->resamples = 0;
  tg->duplicate = false;
  tg->duplicate_streak = 0;
  tg->tentative = false;
  tg->keys.built = false;
  tg->hits = tg->misses = 0;
  tg->reid_pending = false;
  tg->seen_box = *box;
  tg->first = *box;
  tg->grounded = false;
  tg->seen_vx = tg->seen_vy = 0.0f;
  tg->unseen = 0;
  tg->confidence = 0.0f;
  tg->state = CT_TRACK_TRACKING;
  if (out_id != NULL)
    *out_id = id;
  return CT_OK;
}

/* Two boxes on one object: the one whose colour matches its own model less
 * has lost its target to the other. */
static void
suppress_duplicates (ct_tracker *t)
{
  int nt = t->p.max_targets;
  for (int i = 0; i < nt; i++)
    t->targets[i].duplicate = false;
  for (int i = 0; i < nt; i++) {
    ct_target *a = &t->targets[i];
    if (a->phase != CT_TARGET_ACTIVE || a->state == CT_TRACK_LOST)
      continue;
    for (int j = i + 1; j < nt; j++) {
      ct_target *b = &t->targets[j];
      if (b->phase != CT_TARGET_ACTIVE || b->state == CT_TRACK_LOST
          || ct_box_iou (a->box, b->box) <= t->p.duplicate_iou)
        continue;
      double ra = a->box_rho >= 0 ? a->box_rho : a->confidence;
      double rb = b->box_rho >= 0 ? b->box_rho : b->confidence;
      ct_target *loser = ra < rb || (ra == rb && a->age < b->age) ? a : b;
      loser->duplicate = true;
    }
  }
  for (int i = 0; i < nt; i++) {
    ct_target *tg = &t->targets[i];
    tg->duplicate_streak = tg->duplicate ? tg->duplicate_streak + 1 : 0;
    if (tg->duplicate) {
      tg->state = CT_TRACK_LOST;
      tg->lost_streak = tg->duplicate_streak;
    }
  }
}

/* Ends a listed target: its id is reported dropped, and its last box and
 * colour are kept for re-identification. */
static void
drop (ct_tracker *t, ct_target *tg)
{
  if (t->p.reid_timeout > 0 && !tg->tentative)
    ct_gallery_add (&t->gallery, tg);
  tg->phase = CT_TARGET_FREE;
  t->dropped[t->n_dropped++] = tg->id;
}

static bool
id_less (const void *a, const void *b)
{
  return ((const ct_track *) a)->id < ((const ct_track *) b)->id;
}

static void
publish (ct_tracker *t)
{
  int n = 0;
  for (int i = 0; i < t->p.max_targets; i++) {
    const ct_target *tg = &t->targets[i];
    if (tg->phase != CT_TARGET_ACTIVE || tg->tentative)
      continue;
    ct_track_state state = ct_target_missed (tg) ? CT_TRACK_LOST : tg->state;
    /* A detection measures the box's size; without one the box keeps the
     * first box's size but for its corners' damped scale, and the ground
     * plane, where there is one, knows the size better. Only the
     * published box: a box sized so inside the tracker held its walkers
     * worse (docs/parameters.md, "Both models by default, and the ground
     * plane"). */
    ct_box box = t->p.perspective && tg->hits == 0
        ? ct_ground_box (&t->ground, tg->box, tg->first) : tg->box;
    ct_track tr = { tg->id, box, t->p.n_corners, tg->published,
      tg->confidence, state, tg->age, tg->since_confident };
    t->tracks[n++] = tr;
  }
  ct_sort (t->tracks, (size_t) n, sizeof *t->tracks, id_less);
  t->n_tracks = n;
}

ct_status
ct_tracker_remove_target (ct_tracker *t, uint32_t id, ct_error *err)
{
  ct_target *tg = t ? find_target (t, id) : NULL;
  if (tg == NULL)
    return ct_error_set (err, CT_ERR_NOT_FOUND, "remove: no target %u", id);
  tg->phase = CT_TARGET_FREE;
  publish (t);
  return CT_OK;
}

void
ct_tracker_reset (ct_tracker *t)
{
  if (t == NULL)
    return;
  for (int i = 0; i < t->p.max_targets; i++)
    t->targets[i].phase = CT_TARGET_FREE;
  ct_gallery_clear (&t->gallery);
  ct_ground_reset (&t->ground);
  ct_klt_reset (t->klt);
  if (t->autoinit != NULL)
    ct_autoinit_reset (t->autoinit);
  t->n_tracks = t->n_dropped = 0;
}

void
ct_tracker_restart (ct_tracker *t)
{
  if (t == NULL)
    return;
  ct_klt_reset (t->klt);
  if (t->autoinit != NULL)
    ct_autoinit_reset (t->autoinit);
  /* A model's offsets are in the pixels it was taken in: each target takes
   * one again on its new start. */
  for (int i = 0; i < t->p.max_targets; i++)
    if (t->targets[i].phase == CT_TARGET_ACTIVE) {
      t->targets[i].phase = CT_TARGET_PENDING;
      t->targets[i].keys.built = false;
    }
}

static void
scale_box (ct_box *b, double sx, double sy)
{
  b->x = (float) (b->x * sx);
  b->y = (float) (b->y * sy);
  b->w = (float) (b->w * sx);
  b->h = (float) (b->h * sy);
}

ct_status
ct_tracker_rescale (ct_tracker *t, double sx, double sy, ct_error *err)
{
  if (t == NULL || !(sx > 0 && sy > 0 && isfinite (sx) && isfinite (sy)))
    return ct_error_set (err, CT_ERR_INVALID, "rescale: bad factors");
  for (int i = 0; i < t->p.max_targets; i++) {
    ct_target *tg = &t->targets[i];
    scale_box (&tg->box, sx, sy);
    scale_box (&tg->first, sx, sy);
    /* Offered again in the new pixels on its new start. */
    tg->grounded = false;
  }
  ct_ground_reset (&t->ground);
  /* Features do not survive a resolution change: each target starts again
   * inside its scaled box. */
  ct_tracker_restart (t);
  publish (t);
  return CT_OK;
}

int
ct_tracker_n_targets (const ct_tracker *t)
{
  int n = 0;
  for (int i = 0; t != NULL && i < t->p.max_targets; i++)
    n += t->targets[i].phase != CT_TARGET_FREE;
  return n;
}

const ct_track *
ct_tracker_get_tracks (const ct_tracker *t, int *n_tracks)
{
  if (n_tracks != NULL)
    *n_tracks = t ? t->n_tracks : 0;
  return t ? t->tracks : NULL;
}

const uint32_t *
ct_tracker_get_dropped (const ct_tracker *t, int *n_dropped)
{
  if (n_dropped != NULL)
    *n_dropped = t ? t->n_dropped : 0;
  return t ? t->dropped : NULL;
}

int
ct_tracker_ignored_detections (const ct_tracker *t, int *first)
{
  if (first != NULL)
    *first = t && t->n_ignored > 0 ? t->first_ignored : -1;
  return t ? t->n_ignored : 0;
}

ct_timing
ct_tracker_get_timing (const ct_tracker *t)
{
  ct_timing none = { 0, 0 };
  return t ? t->timing : none;
}

static ct_status
ensure_map (ct_tracker *t, int width, int height, ct_error *err)
{
  if (t->map.width == width && t->map.height == height) {
    ct_binmap_new_frame (&t->map);
    return CT_OK;
  }
  if (!ct_binmap_resize (&t->map, width, height))
    return ct_error_set (err, CT_ERR_NOMEM, "tracker: no memory for %dx%d",
        width, height);
  return CT_OK;
}

/* Slot self's view of the others into w's context: their boxes before this
 * frame (the occlusion areas), and with held, the features their corners
 * hold now. */
static ct_step_ctx *
context_for (ct_tracker *t, int self, ct_worker *w, bool held)
{
  ct_step_ctx *ctx = &w->ctx;
  ctx->n_occluders = 0;
  ctx->n_taken = 0;
  ctx->rng = &t->targets[self].rng;
  for (int i = 0; i < t->p.max_targets; i++) {
    const ct_target *o = &t->targets[i];
    if (i == self || o->phase != CT_TARGET_ACTIVE)
      continue;
    w->occluders[ctx->n_occluders++] = t->boxes[i];
    for (int c = 0; held && c < t->p.n_corners; c++)
      if (o->assoc[c].feature != 0)
        w->taken[ctx->n_taken++] = o->assoc[c].feature;
  }
  return ctx;
}

typedef struct {
  ct_tracker *t;
  const ct_observation *obs;
} frame_job;

/* The parallel part of a frame for one target (ct_pool_fn). */
static void
step_target (void *data, int item, int worker)
{
  const frame_job *job = data;
  ct_tracker *t = job->t;
  int slot = t->stepped[item];
  double t0 = now_ms ();
  ct_step_ctx *ctx = context_for (t, slot, &t->workers[worker], false);
  ct_target_step (&t->targets[slot], job->obs, ctx);
  t->targets[slot].step_ms = now_ms () - t0;
}

/* The steps in the order the pool takes them: the dearest last frame
 * first, so that the last to finish is a cheap one and no thread waits long
 * on another (Graham's longest-processing-time rule). The tracks do not
 * depend on the order. */
static void
order_by_cost (ct_tracker *t, int n)
{
  for (int i = 1; i < n; i++) {
    int slot = t->stepped[i], j = i;
    double cost = t->targets[slot].step_ms;
    for (; j > 0 && t->targets[t->stepped[j - 1]].step_ms < cost; j--)
      t->stepped[j] = t->stepped[j - 1];
    t->stepped[j] = slot;
  }
}

/* The coupled part of a frame, in slot order: starts pending targets and
 * chooses the others' proposals; lists in t->stepped the targets to step. */
static int
start_and_choose (ct_tracker *t, const ct_observation *obs)
{
  int n = 0;
  for (int i = 0; i < t->p.max_targets; i++) {
    ct_target *tg = &t->targets[i];
    if (tg->phase == CT_TARGET_FREE)
      continue;
    ct_step_ctx *ctx = context_for (t, i, &t->workers[0], true);
    if (tg->phase == CT_TARGET_PENDING) {
      if (!tg->grounded)
        ct_ground_add (&t->ground, tg->first, obs->width, obs->height);
      tg->grounded = true;
      ct_target_init (tg, obs, ctx);
      if (tg->box.w <= 0 || tg->box.h <= 0) {
        /* The whole initial box lies outside the frame. */
        tg->phase = CT_TARGET_FREE;
        t->dropped[t->n_dropped++] = tg->id;
      }
      continue;
    }
    ct_target_choose_proposals (tg, obs, ctx);
    t->stepped[n++] = i;
  }
  return n;
}

static ct_status
check_frame (const ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, ct_error *err)
{
  if (t == NULL || gray == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "process: NULL argument");
  ct_status st = ct_frame_validate (colour, err);
  if (st != CT_OK)
    return st;
  if (gray->width != colour->width || gray->height != colour->height)
    return ct_error_set (err, CT_ERR_INVALID,
        "process: gray %dx%d does not match colour %dx%d", gray->width,
        gray->height, colour->width, colour->height);
  return CT_OK;
}

static ct_status process_frame (ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, ct_error *err);

ct_status
ct_tracker_process (ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, ct_error *err)
{
  return ct_tracker_process_detections (t, colour, gray, NULL, -1, err);
}

/* Matches dets to the targets (ct_match_detections) and starts a tentative
 * target from each that starts one. The caller's detections (not
 * start_only) that find no room are counted for it to report. */
static void
apply_detections (ct_tracker *t, const ct_box *dets, int n_dets,
    bool start_only)
{
  int n_lapsed;
  int fresh = ct_match_detections (t->targets, t->p.max_targets, &t->p, dets,
      n_dets, start_only, &t->match, t->lapsed, &n_lapsed);
  for (int i = 0; i < n_lapsed; i++)
    drop (t, &t->targets[t->lapsed[i]]);
  int k = 0;
  for (; k < fresh; k++) {
    uint32_t id;
    if (ct_tracker_add_target (t, &dets[t->match.match[k]], 0, &id, NULL)
        != CT_OK)
      break;
    ct_target *tg = find_target (t, id);
    tg->tentative = t->p.probation > 1;
    tg->reid_pending = !tg->tentative;
    tg->hits = 1;
  }
  if (start_only)
    return;
  /* A full tracker starts no more, and reads max_targets detections at
   * most. */
  int read = n_dets < t->p.max_targets ? n_dets : t->p.max_targets;
  t->n_ignored = (fresh - k) + (n_dets - read);
  t->first_ignored = k < fresh ? t->match.match[k] : read;
}

ct_status
ct_tracker_process_detections (ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, const ct_box *detections, int n_detections,
    ct_error *err)
{
  ct_status st = check_frame (t, colour, gray, err);
  if (st != CT_OK)
    return st;
  if (n_detections > 0 && detections == NULL)
    return ct_error_set (err, CT_ERR_INVALID,
        "process: %d detections and no array", n_detections);
  for (int i = 0; i < n_detections; i++)
    if (!ct_box_valid (&detections[i]))
      return ct_error_set (err, CT_ERR_INVALID,
          "process: detection %d is %gx%g at (%g, %g), not at least 1x1 px "
          "within +-2^24 px", i, detections[i].w, detections[i].h,
          detections[i].x, detections[i].y);
  t->n_dropped = 0;
  t->n_ignored = 0;
  ct_gallery_age (&t->gallery, t->p.reid_timeout);
  if (n_detections >= 0) {
    apply_detections (t, detections, n_detections, false);
  } else if (t->autoinit != NULL) {
    const ct_box *found;
    int n_found;
    st = ct_autoinit_search (t->autoinit, gray, &found, &n_found, err);
    if (st != CT_OK)
      return st;
    if (n_found >= 0)
      apply_detections (t, found, n_found, true);
  }
  return process_frame (t, colour, gray, err);
}

/* keypoint_recovery (ct-keymodel.h). A target takes its keypoint model on
 * its first frame as a listed track: a detection's tentative track only
 * once confirmed, as most are never confirmed. One lost target is then
 * sought a frame, in turn from the slot after the last one sought: ORB is
 * dear (about 9 ms over a whole 768x576 frame, more than the KLT pass), so
 * the search costs one window a frame however many targets are lost. A
 * lost box beside another target (ct_beside_another, the colour search's
 * test) is not sought: it is hidden by that target or has slid onto it,
 * and on PETS and ADL-Rundle-6, where 60-70% of the search's time went to
 * such boxes, no search found its target (docs/parameters.md, "Not beside
 * another target"). Runs after the parallel steps, as it reads every
 * target. */
static ct_status
recover (ct_tracker *t, const ct_observation *obs, const ct_gray_view *gray,
    ct_error *err)
{
  const ct_keypoint *kps;
  int n;
  ct_status st;
  for (int i = 0; i < t->p.max_targets; i++) {
    ct_target *tg = &t->targets[i];
    if (tg->phase != CT_TARGET_ACTIVE || tg->tentative || tg->keys.built)
      continue;
    st = ct_orb_detect (t->orb, gray, ct_keymodel_window (tg->box), &kps,
        &n, err);
    if (st != CT_OK)
      return st;
    ct_keymodel_build (&tg->keys, kps, n, tg->box);
  }
  int nt = t->p.max_targets;
  for (int k = 0; k < nt; k++) {
    int i = (t->search_from + k) % nt;
    ct_target *tg = &t->targets[i];
    /* The search serves the tracks the tracker alone holds; a missed one
     * comes back by a detection, then re-identification. */
    if (tg->phase != CT_TARGET_ACTIVE || tg->state != CT_TRACK_LOST
        || tg->keys.n_fg < 2 || ct_target_missed (tg))
      continue;
    ct_step_ctx *ctx = context_for (t, i, &t->workers[0], true);
    if (ct_beside_another (ctx, tg->box, (float) t->p.region_margin))
      continue;
    st = ct_orb_detect (t->orb, gray, ct_recover_window (tg), &kps, &n, err);
    if (st != CT_OK)
      return st;
    ct_target_recover (tg, obs, ctx, kps, n, &t->recover, t->targets, nt);
    t->search_from = (i + 1) % nt;
    break;
  }
  return CT_OK;
}

/* One frame after its checks: the KLT pass, the targets' steps, duplicates
 * and dropping. */
static ct_status
process_frame (ct_tracker *t, const ct_frame *colour,
    const ct_gray_view *gray, ct_error *err)
{
  ct_status st;
  t->timing.klt_ms = t->timing.filter_ms = 0.0;

  int n_regions = 0;
  float margin = (float) t->p.region_margin;
  for (int i = 0; i < t->p.max_targets; i++) {
    const ct_target *tg = &t->targets[i];
    t->boxes[i] = tg->box;
    if (tg->phase == CT_TARGET_FREE)
      continue;
    /* A box the colour search reads on a grid holds, at half the
     * resolution, more corners than its share of the budget: its new ones
     * are sought on level 1, for a quarter of the cost. */
    t->regions[n_regions++] = (ct_klt_region) {
      ct_box_grow (tg->box, margin), ct_box_grid_step (tg->box) > 1 };
  }
  if (n_regions == 0) {
    /* Nothing to follow: the next target starts from a fresh detection. */
    ct_klt_reset (t->klt);
    t->n_tracks = 0;
    return CT_OK;
  }
  st = ensure_map (t, colour->width, colour->height, err);
  if (st != CT_OK)
    return st;

  double t0 = now_ms ();
  st = ct_klt_process (t->klt, gray, t->regions, n_regions, err);
  if (st != CT_OK)
    return st;
  double t1 = now_ms ();

  ct_observation obs = { NULL, 0, colour, &t->map, colour->width,
    colour->height, { 0.0f, 0.0f }, { 0.0f, 0.0f } };
  obs.feats = ct_klt_features (t->klt, &obs.n_feats);
  if (t->p.camera_motion || t->p.figure_ground) {
    ct_pt dominant;
    st = ct_camera_motion (t->klt, t->motion_scratch, &dominant, err);
    if (st != CT_OK)
      return st;
    if (t->p.camera_motion)
      obs.camera = dominant;
    if (t->p.figure_ground)
      obs.dominant = dominant;
  }
  int n_stepped = start_and_choose (t, &obs);
  if (ct_pool_size (t->pool) > 1)
    order_by_cost (t, n_stepped);
  frame_job job = { t, &obs };
  ct_pool_run (t->pool, n_stepped, step_target, &job);
  if (t->orb != NULL && (st = recover (t, &obs, gray, err)) != CT_OK)
    return st;
  suppress_duplicates (t);
  /* A long-lost target is dropped so that it cannot come back on another
   * target's object. A target alone in the tracker has none to come back
   * on: it is kept, reported lost with its box, and the keypoint search
   * can find it again (docs/parameters.md, "Keeping a lost target instead
   * of dropping it"). */
  bool alone = ct_tracker_n_targets (t) == 1;
  for (int i = 0; i < t->p.max_targets && !alone; i++) {
    ct_target *tg = &t->targets[i];
    if (tg->phase == CT_TARGET_ACTIVE && tg->state == CT_TRACK_LOST
        && tg->lost_streak > t->p.lost_timeout)
      drop (t, tg);
  }
  ct_remember_seen (t->targets, t->p.max_targets);
  ct_reidentify (t->targets, t->p.max_targets, &t->gallery, &t->p);
  publish (t);
  t->timing.klt_ms = t1 - t0;
  t->timing.filter_ms = now_ms () - t1;
  return CT_OK;
}
