/* The keypoint model of a target and its consensus of votes
 * (ct-keymodel.h). Plain C: the descriptors are compared by popcount. */
#include "ct-keymodel.h"

#include "ct-private.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Pairs the scale's median is taken over at most. */
#define MAX_PAIRS 4096

bool
ct_keymodel_alloc (ct_keymodel *m)
{
  m->kps = calloc (CT_RECOVER_KEYPOINTS, sizeof *m->kps);
  m->ox = calloc (CT_RECOVER_KEYPOINTS, sizeof *m->ox);
  m->oy = calloc (CT_RECOVER_KEYPOINTS, sizeof *m->oy);
  m->n_fg = m->n = 0;
  return m->kps && m->ox && m->oy;
}

void
ct_keymodel_release (ct_keymodel *m)
{
  free (m->kps);
  free (m->ox);
  free (m->oy);
  memset (m, 0, sizeof *m);
}

bool
ct_recover_scratch_alloc (ct_recover_scratch *s)
{
  size_t k = CT_RECOVER_KEYPOINTS;
  s->match = calloc (k, sizeof *s->match);
  s->dist = calloc (k, sizeof *s->dist);
  s->px = calloc (k, sizeof *s->px);
  s->py = calloc (k, sizeof *s->py);
  s->vx = calloc (k, sizeof *s->vx);
  s->vy = calloc (k, sizeof *s->vy);
  s->ratios = calloc (MAX_PAIRS, sizeof *s->ratios);
  return s->match && s->dist && s->px && s->py && s->vx && s->vy
      && s->ratios;
}

void
ct_recover_scratch_release (ct_recover_scratch *s)
{
  free (s->match);
  free (s->dist);
  free (s->px);
  free (s->py);
  free (s->vx);
  free (s->vy);
  free (s->ratios);
  memset (s, 0, sizeof *s);
}

void
ct_keymodel_build (ct_keymodel *m, const ct_keypoint *kps, int n, ct_box box)
{
  if (n > CT_RECOVER_KEYPOINTS)
    n = CT_RECOVER_KEYPOINTS;
  ct_pt c = ct_box_centre (box);
  int fg = 0;
  for (int j = 0; j < n; j++)
    if (ct_box_contains (&box, kps[j].x, kps[j].y)) {
      m->kps[fg] = kps[j];
      m->ox[fg] = kps[j].x - c.x;
      m->oy[fg++] = kps[j].y - c.y;
    }
  int k = fg;
  for (int j = 0; j < n; j++)
    if (!ct_box_contains (&box, kps[j].x, kps[j].y))
      m->kps[k++] = kps[j];
  m->n_fg = fg;
  m->n = k;
  m->built = true;
}

static int
hamming (const uint8_t *a, const uint8_t *b)
{
  int d = 0;
  for (int i = 0; i < CT_ORB_BYTES; i += 8) {
    uint64_t x, y;
    memcpy (&x, a + i, 8);
    memcpy (&y, b + i, 8);
    d += __builtin_popcountll (x ^ y);
  }
  return d;
}

/* Without it GCC builds for x86-64's baseline, which has no popcount
 * instruction, and every word of every pair went through libgcc's
 * __popcountdi2 (1.5% of the automatic pipeline on PETS); the loader picks
 * the clone the CPU runs. */
#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute (target_clones)
#define CT_POPCOUNT_CLONES __attribute__ ((target_clones ("popcnt", "default")))
#endif
#endif
#ifndef CT_POPCOUNT_CLONES
#define CT_POPCOUNT_CLONES
#endif

/* Each frame keypoint's nearest model keypoint, kept when it is of the box
 * and passes CMT's two tests; a model keypoint keeps its closest frame
 * keypoint. Returns the matches, their positions in s->px, s->py and their
 * model indices in s->match[0..]. */
CT_POPCOUNT_CLONES static int
match (const ct_keymodel *m, const ct_keypoint *kps, int n,
    ct_recover_scratch *s)
{
  for (int i = 0; i < m->n_fg; i++)
    s->match[i] = -1;
  for (int j = 0; j < n; j++) {
    int d1 = CT_ORB_BYTES * 8 + 1, d2 = d1, best = -1;
    for (int i = 0; i < m->n; i++) {
      int d = hamming (kps[j].d, m->kps[i].d);
      if (d < d1) {
        d2 = d1;
        d1 = d;
        best = i;
      } else if (d < d2) {
        d2 = d;
      }
    }
    if (best < 0 || best >= m->n_fg || d1 > CT_RECOVER_MAX_BITS
        || !((float) d1 < CT_RECOVER_RATIO * (float) d2))
      continue;
    if (s->match[best] < 0 || d1 < s->dist[best]) {
      s->match[best] = j;
      s->dist[best] = d1;
    }
  }
  /* Compacted in model order: the first of equal consensuses is then the
   * model's, whatever order ORB lists the frame's keypoints in. */
  int k = 0;
  for (int i = 0; i < m->n_fg; i++)
    if (s->match[i] >= 0) {
      const ct_keypoint *f = &kps[s->match[i]];
      s->px[k] = f->x;
      s->py[k] = f->y;
      s->match[k++] = i;
    }
  return k;
}

/* The median ratio of the matches' pairwise distances to the model's. */
static float
scale_of (const ct_keymodel *m, ct_recover_scratch *s, int k)
{
  int n = 0;
  for (int a = 0; a < k && n < MAX_PAIRS; a++)
    for (int b = a + 1; b < k && n < MAX_PAIRS; b++) {
      int ia = s->match[a], ib = s->match[b];
      float dm = hypotf (m->ox[ia] - m->ox[ib], m->oy[ia] - m->oy[ib]);
      if (dm < 1.0f)
        continue;
      s->ratios[n++] = hypotf (s->px[a] - s->px[b], s->py[a] - s->py[b]) / dm;
    }
  return n > 0 ? ct_median (s->ratios, n) : 1.0f;
}

bool
ct_keymodel_locate (const ct_keymodel *m, const ct_keypoint *kps, int n,
    ct_recover_scratch *s, float *cx, float *cy, int *votes)
{
  *votes = 0;
  if (m->n_fg < 2)
    return false;
  if (n > CT_RECOVER_KEYPOINTS)
    n = CT_RECOVER_KEYPOINTS;
  int k = match (m, kps, n, s);
  if (k < 2)
    return false;
  float scale = scale_of (m, s, k);
  for (int a = 0; a < k; a++) {
    int i = s->match[a];
    s->vx[a] = s->px[a] - scale * m->ox[i];
    s->vy[a] = s->py[a] - scale * m->oy[i];
  }
  /* The vote with the most others near it; the first among equals. */
  float r2 = CT_RECOVER_CLUSTER * CT_RECOVER_CLUSTER;
  int best = 0, best_count = 0;
  for (int a = 0; a < k; a++) {
    int c = 0;
    for (int b = 0; b < k; b++) {
      float ex = s->vx[a] - s->vx[b], ey = s->vy[a] - s->vy[b];
      c += ex * ex + ey * ey <= r2;
    }
    if (c > best_count) {
      best_count = c;
      best = a;
    }
  }
  if (best_count < 2 || 10 * best_count <= m->n_fg)
    return false;
  double sx = 0.0, sy = 0.0;
  for (int b = 0; b < k; b++) {
    float ex = s->vx[best] - s->vx[b], ey = s->vy[best] - s->vy[b];
    if (ex * ex + ey * ey <= r2) {
      sx += s->vx[b];
      sy += s->vy[b];
    }
  }
  *cx = (float) (sx / best_count);
  *cy = (float) (sy / best_count);
  *votes = best_count;
  return true;
}

ct_box
ct_keymodel_window (ct_box box)
{
  return ct_box_grow (box, fmaxf (box.w, box.h));
}
