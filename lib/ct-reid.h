/* Re-identification (ct-reid.c): what a listed track leaves behind when it
 * is lost, so that a new track on the same object takes its id back. */
#ifndef CT_REID_H
#define CT_REID_H

#include "ct-private.h"

/* A track as re-identification remembers it. */
typedef struct {
  uint32_t id;      /* 0: the entry is free */
  ct_box box;       /* its box when last seen */
  float vx, vy;     /* its motion then, px per frame */
  int gap;          /* frames since it was last seen */
  float *model;     /* CT_HIST_BINS: its box's colour (ct_box_model) */
} ct_reid_entry;

/* The tracks lost in the last reid_timeout frames, at most size of them;
 * when full, a new one replaces the longest lost. */
typedef struct {
  ct_reid_entry *entries;
  int size;
} ct_gallery;

bool ct_gallery_alloc (ct_gallery *g, int size);
void ct_gallery_release (ct_gallery *g);

/* Forgets every entry. */
void ct_gallery_clear (ct_gallery *g);

/* Remembers tg as it was last seen (seen_box, seen_vx, seen_vy, unseen). */
void ct_gallery_add (ct_gallery *g, const ct_target *tg);

/* One frame more for every entry; those lost longer than timeout go. */
void ct_gallery_age (ct_gallery *g, int timeout);

/* How well a fresh track fits a lost one: the Bhattacharyya coefficient of
 * their colour models, when the fresh box's centre lies where the lost one
 * can have gone in gap frames (its centre moved by its last motion, within
 * its diagonal plus the distance its speed covers); -1 otherwise. */
double ct_reid_score (const ct_target *fresh, const float *model, ct_box box,
    float vx, float vy, int gap);

/* The entry that fits fresh best with a score of at least min_score, or
 * -1. */
int ct_gallery_match (const ct_gallery *g, const ct_target *fresh,
    double min_score, double *score);

/* Where each active target of targets[0..n_slots) was last seen (its
 * seen_box, seen_vx, seen_vy and unseen): called once a frame, after the
 * steps. */
void ct_remember_seen (ct_target *targets, int n_slots);

/* Gives each target confirmed in this frame (reid_pending) the id of the
 * lost track it fits best with a score of at least p->colour_hold, if any:
 * an entry of g, or a listed target that the last detection frame missed,
 * which is freed here as its id goes on. Nothing with reid_timeout 0. */
void ct_reidentify (ct_target *targets, int n_slots, ct_gallery *g,
    const ct_params *p);

#endif
