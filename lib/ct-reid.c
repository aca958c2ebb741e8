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
  float px = box.x + box.w / 2 + vx * gap, py = box.y + box.h / 2 + vy * gap;
  float fx = fresh->box.x + fresh->box.w / 2;
  float fy = fresh->box.y + fresh->box.h / 2;
  float reach = hypotf (box.w, box.h) + hypotf (vx, vy) * gap;
  if (hypotf (fx - px, fy - py) > reach)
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
