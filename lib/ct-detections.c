/* Detections from a detector, matched to the live targets: the optimal
 * assignment on the IoU of their boxes, SORT's gate, a gain towards the
 * detection, probation for the tracks detections start, and loss for those
 * no detection confirms any more. */
#include "ct-detections.h"

#include <stdlib.h>
#include <string.h>

bool
ct_match_scratch_alloc (ct_match_scratch *s, int max_targets)
{
  int k = 2 * max_targets;
  memset (s, 0, sizeof *s);
  s->size = k;
  s->cost = calloc ((size_t) k * k, sizeof *s->cost);
  s->rows = calloc ((size_t) k, sizeof *s->rows);
  s->match = calloc ((size_t) k, sizeof *s->match);
  s->taken = calloc ((size_t) k, sizeof *s->taken);
  return s->cost && s->rows && s->match && s->taken
      && ct_assign_scratch_alloc (&s->assign, k);
}

void
ct_match_scratch_release (ct_match_scratch *s)
{
  free (s->cost);
  free (s->rows);
  free (s->match);
  free (s->taken);
  ct_assign_scratch_release (&s->assign);
  memset (s, 0, sizeof *s);
}

/* Where the target's box should be in this frame, before its step. */
static ct_box
predicted (const ct_target *tg)
{
  ct_box b = tg->box;
  if (tg->phase == CT_TARGET_ACTIVE) {
    b.x += tg->box_vx;
    b.y += tg->box_vy;
  }
  return b;
}

/* The MOT measures' IoU for a track on its object: below it the corners
 * are drawn again inside the detection. */
#define CT_REDRAW_IOU 0.5f

/* A detection whose area lies at least this much inside a track's box is a
 * part of what the track follows (a walker split at the waist), not a new
 * object; and a track that lies this much inside a detection is a part of
 * what the detection shows. */
#define CT_PART_OF 0.5f

static void
confirm (ct_target *tg, const ct_params *p, ct_box det, float iou)
{
  tg->hits++;
  tg->misses = 0;
  if (tg->tentative && tg->hits >= p->probation) {
    tg->tentative = false;
    tg->reid_pending = true;
  }
  /* Inside a blob that can hold two of it, a listed track is one of a group
   * the detector merged: seen, and left where its corners put it. */
  if (iou < CT_REDRAW_IOU && !tg->tentative
      && ct_box_covered (tg->box, det) >= CT_PART_OF
      && det.w * det.h > 2 * tg->box.w * tg->box.h)
    return;
  if (iou < CT_REDRAW_IOU) {
    tg->box = det;
    tg->phase = CT_TARGET_PENDING;
    return;
  }
  float g = (float) p->detection_gain;
  tg->box.x += g * (det.x - tg->box.x);
  tg->box.y += g * (det.y - tg->box.y);
  tg->box.w += g * (det.w - tg->box.w);
  tg->box.h += g * (det.h - tg->box.h);
}

int
ct_match_detections (ct_target *targets, int n_slots, const ct_params *p,
    const ct_box *dets, int n_dets, bool start_only, ct_match_scratch *s,
    int *lapsed, int *n_lapsed)
{
  *n_lapsed = 0;
  int rows = 0;
  for (int i = 0; i < n_slots; i++)
    if (targets[i].phase != CT_TARGET_FREE && rows < s->size / 2
        && (targets[i].tentative || !start_only))
      s->rows[rows++] = i;
  if (n_dets > s->size / 2)
    n_dets = s->size / 2;
  int k = rows > n_dets ? rows : n_dets;
  /* Padding costs 1, an IoU of 0: never better than a gated pair. */
  for (int r = 0; r < k; r++) {
    ct_box none = { 0, 0, 0, 0 };
    ct_box b = r < rows ? predicted (&targets[s->rows[r]]) : none;
    for (int c = 0; c < k; c++)
      s->cost[(size_t) r * k + c] = r < rows && c < n_dets
          ? 1.0 - ct_box_iou (b, dets[c]) : 1.0;
  }
  for (int c = 0; c < k; c++)
    s->taken[c] = false;
  if (k > 0)
    ct_assign (s->cost, k, k, &s->assign, s->match);
  for (int r = 0; r < rows; r++) {
    ct_target *tg = &targets[s->rows[r]];
    int c = s->match[r];
    /* Exact: the cost is 1 less a float, in double. */
    float iou = c < n_dets ? (float) (1.0 - s->cost[(size_t) r * k + c])
        : 0.0f;
    if (c < n_dets && iou >= p->detection_iou) {
      s->taken[c] = true;
      confirm (tg, p, dets[c], iou);
      continue;
    }
    tg->misses++;
    /* A tentative track that a detection frame misses was noise; a
     * confirmed one goes after lost_timeout such frames. */
    if (tg->tentative) {
      tg->phase = CT_TARGET_FREE;
    } else if (tg->misses > p->lost_timeout) {
      lapsed[(*n_lapsed)++] = s->rows[r];
    }
  }
  /* The unmatched detections, first ones first, to the front, but for the
   * parts of a track that stays. */
  int fresh = 0;
  for (int c = 0; c < n_dets; c++) {
    bool skip = s->taken[c];
    for (int i = 0; i < n_slots && !skip; i++) {
      const ct_target *tg = &targets[i];
      skip = tg->phase != CT_TARGET_FREE && tg->misses <= p->lost_timeout
          && ct_box_covered (dets[c], predicted (tg)) >= CT_PART_OF;
    }
    if (!skip)
      s->match[fresh++] = c;
  }
  return fresh;
}
