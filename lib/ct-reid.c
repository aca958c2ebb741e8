/* Re-identification: a lost track's last box, motion and colour model,
 * kept for a while, and the test a fresh track must pass to take its id:
 * its colour (the Bhattacharyya coefficient of the box models, as the
 * colour search compares a box with its target) inside the region its last
 * motion makes plausible, as DeepSORT gates appearance by motion. */
#include "ct-reid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

bool
ct_gallery_alloc (ct_gallery *g, int size)
{
  g->size = size;
  g->entries = calloc ((size_t) size, sizeof *g->entries);
  if (g->entries == NULL)
    return false;
  for (int i = 0; i < size; i++) {
    g->entries[i].model = calloc (CT_HIST_BINS, sizeof (float));
    if (g->entries[i].model == NULL)
      return false;
  }
  return true;
}

void
ct_gallery_release (ct_gallery *g)
{
  for (int i = 0; g->entries != NULL && i < g->size; i++)
    free (g->entries[i].model);
  free (g->entries);
  memset (g, 0, sizeof *g);
}

void
ct_gallery_clear (ct_gallery *g)
{
  for (int i = 0; i < g->size; i++)
    g->entries[i].id = 0;
}

void
ct_gallery_add (ct_gallery *g, const ct_target *tg)
{
  ct_reid_entry *slot = NULL;
  for (int i = 0; i < g->size; i++) {
    ct_reid_entry *e = &g->entries[i];
    if (e->id == 0) {
      slot = e;
      break;
    }
    if (slot == NULL || e->gap > slot->gap)
      slot = e;
  }
  if (slot == NULL)
    return;
  slot->id = tg->id;
  slot->box = tg->seen_box;
  slot->vx = tg->seen_vx;
  slot->vy = tg->seen_vy;
  slot->gap = tg->unseen;
  memcpy (slot->model, tg->model, CT_HIST_BINS * sizeof (float));
}

void
ct_gallery_age (ct_gallery *g, int timeout)
{
  for (int i = 0; i < g->size; i++) {
    ct_reid_entry *e = &g->entries[i];
    if (e->id != 0 && ++e->gap > timeout)
      e->id = 0;
  }
}

double
ct_reid_score (const ct_target *fresh, const float *model, ct_box box,
    float vx, float vy, int gap)
{
  ct_pt c = ct_box_centre (box), f = ct_box_centre (fresh->box);
  float px = c.x + vx * gap, py = c.y + vy * gap;
  float reach = hypotf (box.w, box.h) + hypotf (vx, vy) * gap;
  if (hypotf (f.x - px, f.y - py) > reach)
    return -1.0;
  return ct_bhattacharyya (fresh->model, model);
}

int
ct_gallery_match (const ct_gallery *g, const ct_target *fresh,
    double min_score, double *score)
{
  int best = -1;
  *score = min_score;
  for (int i = 0; i < g->size; i++) {
    const ct_reid_entry *e = &g->entries[i];
    if (e->id == 0)
      continue;
    double s = ct_reid_score (fresh, e->model, e->box, e->vx, e->vy, e->gap);
    if (s >= *score) {
      *score = s;
      best = i;
    }
  }
  return best;
}

void
ct_remember_seen (ct_target *targets, int n_slots)
{
  for (int i = 0; i < n_slots; i++) {
    ct_target *tg = &targets[i];
    if (tg->phase != CT_TARGET_ACTIVE)
      continue;
    if (tg->state == CT_TRACK_TRACKING && !ct_target_missed (tg)) {
      /* The published box's own motion, which a detection's correction
       * moves too, halved each frame to damp the detector's noise. */
      float k = 1.0f / (float) (tg->unseen + 1);
      ct_pt now = ct_box_centre (tg->box), seen = ct_box_centre (tg->seen_box);
      float dx = now.x - seen.x, dy = now.y - seen.y;
      tg->seen_vx = 0.5f * tg->seen_vx + 0.5f * k * dx;
      tg->seen_vy = 0.5f * tg->seen_vy + 0.5f * k * dy;
      tg->seen_box = tg->box;
      tg->unseen = 0;
    } else {
      tg->unseen++;
    }
  }
}

void
ct_reidentify (ct_target *targets, int n_slots, ct_gallery *g,
    const ct_params *p)
{
  for (int i = 0; i < n_slots; i++) {
    ct_target *tg = &targets[i];
    if (tg->phase != CT_TARGET_ACTIVE || !tg->reid_pending)
      continue;
    tg->reid_pending = false;
    if (p->reid_timeout == 0)
      continue;
    double score;
    int e = ct_gallery_match (g, tg, p->colour_hold, &score);
    ct_target *live = NULL;
    for (int j = 0; j < n_slots; j++) {
      ct_target *o = &targets[j];
      if (o == tg || o->phase != CT_TARGET_ACTIVE || o->tentative
          || o->reid_pending || !ct_target_missed (o))
        continue;
      double s = ct_reid_score (tg, o->model, o->seen_box, o->seen_vx,
          o->seen_vy, o->unseen);
      if (s >= score) {
        score = s;
        live = o;
      }
    }
    if (live != NULL) {
      tg->id = live->id;
      live->phase = CT_TARGET_FREE;
    } else if (e >= 0) {
      tg->id = g->entries[e].id;
      g->entries[e].id = 0;
    }
  }
}
