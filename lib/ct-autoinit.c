/* The detector-free start the paper suggests (sec. 4.3): the features of
 * the whole frame, followed by a KLT context of their own every few frames,
 * are grouped where they move together and unlike the camera. The camera's
 * motion is the image's dominant one (ct_camera_motion); two moving
 * features belong together when their LK windows overlap and their motions
 * agree, and the groups are the connected components of that relation.
 * A group holds the part of its object that moves rigidly (a walker's upper
 * body), so its box then grows over the pixels that changed with it
 * (ct-moving.h). */
#include "ct-autoinit.h"

#include <math.h>
#include <stdlib.h>

#include "ct-error-private.h"
#include "ct-moving.h"

struct ct_autoinit {
  ct_klt *klt;
  int countdown;      /* frames until the next search */
  int min_features;   /* in a cluster */
  float link;         /* px between linked features */
  float tolerance;    /* px of motion over the interval, against noise */
  float ratio;        /* and the share of the motion limbs differ by */
  int max_boxes;
  ct_box *boxes;
  int *parent, *size; /* union-find over the features */
  int *moving;        /* indices of the features that moved */
  float *scratch;     /* ct_camera_motion's */
  ct_pt *lo, *hi;     /* per root: its features' bounds */
  ct_pt *motion;      /* per root: its features' summed motion */
  int capacity;       /* features the arrays hold: all a frame reports */
  ct_moving moving_px; /* the groups' objects, from the frames' change */
};

ct_status
ct_autoinit_new (const ct_params *p, ct_autoinit **out, ct_error *err)
{
  *out = NULL;
  ct_autoinit *a = calloc (1, sizeof *a);
  if (a == NULL)
    return ct_error_set (err, CT_ERR_NOMEM, "auto-init: out of memory");
  ct_status st = ct_klt_new (&p->klt, &a->klt, err);
  if (st != CT_OK) {
    free (a);
    return st;
  }
  /* A cluster holds enough features to seat half of a target's corners. */
  a->min_features = p->n_corners > 2 ? p->n_corners / 2 : 1;
  a->link = (float) p->klt.window_size;
  /* Two features' localisation errors, each within the forward-backward
   * threshold, over the interval. */
  a->tolerance = (float) (2.0 * p->klt.fb_threshold);
  a->ratio = (float) p->motion_ratio;
  a->max_boxes = p->max_targets;
  /* The live features and those lost in the frame, as the tracker's. */
  int n = 2 * p->klt.max_features;
  a->capacity = n;
  a->boxes = calloc ((size_t) a->max_boxes, sizeof *a->boxes);
  a->parent = calloc ((size_t) n, sizeof *a->parent);
  a->size = calloc ((size_t) n, sizeof *a->size);
  a->moving = calloc ((size_t) n, sizeof *a->moving);
  a->scratch = calloc (2 * (size_t) n, sizeof *a->scratch);
  a->lo = calloc ((size_t) n, sizeof *a->lo);
  a->hi = calloc ((size_t) n, sizeof *a->hi);
  a->motion = calloc ((size_t) n, sizeof *a->motion);
  if (!a->boxes || !a->parent || !a->size || !a->moving || !a->scratch
      || !a->lo || !a->hi || !a->motion) {
    ct_autoinit_free (a);
    return ct_error_set (err, CT_ERR_NOMEM, "auto-init: out of memory");
  }
  *out = a;
  return CT_OK;
}

void
ct_autoinit_free (ct_autoinit *a)
{
  if (a == NULL)
    return;
  ct_klt_free (a->klt);
  ct_moving_release (&a->moving_px);
  free (a->boxes);
  free (a->parent);
  free (a->size);
  free (a->moving);
  free (a->scratch);
  free (a->lo);
  free (a->hi);
  free (a->motion);
  free (a);
}

void
ct_autoinit_reset (ct_autoinit *a)
{
  ct_klt_reset (a->klt);
  ct_moving_reset (&a->moving_px);
  a->countdown = 0;
}

static int
root (int *parent, int i)
{
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

static void
join (ct_autoinit *a, int i, int j)
{
  i = root (a->parent, i);
  j = root (a->parent, j);
  if (i == j)
    return;
  if (a->size[i] < a->size[j]) {
    int k = i;
    i = j;
    j = k;
  }
  a->parent[j] = i;
  a->size[i] += a->size[j];
}

ct_status
ct_autoinit_search (ct_autoinit *a, const ct_gray_view *gray,
    const ct_box **boxes, int *n_boxes, ct_error *err)
{
  *boxes = a->boxes;
  *n_boxes = -1;
  if (a->countdown-- > 0)
    return CT_OK;
  a->countdown = CT_AUTOINIT_EVERY - 1;
  ct_pt cam;
  ct_status st = ct_klt_process (a->klt, gray, NULL, 0, err);
  if (st == CT_OK)
    st = ct_camera_motion (a->klt, a->scratch, &cam, err);
  if (st != CT_OK)
    return st;
  int n_feats;
  const ct_klt_feature *f = ct_klt_features (a->klt, &n_feats);

  int n = 0;
  for (int i = 0; i < n_feats; i++)
    if (f[i].status == CT_FEATURE_TRACKED
        && hypotf (f[i].dx - cam.x, f[i].dy - cam.y) > a->tolerance)
      a->moving[n++] = i;
  for (int k = 0; k < n; k++) {
    a->parent[k] = k;
    a->size[k] = 1;
  }
  float link2 = a->link * a->link;
  for (int k = 0; k < n; k++) {
    const ct_klt_feature *p = &f[a->moving[k]];
    float speed = hypotf (p->dx - cam.x, p->dy - cam.y);
    for (int l = k + 1; l < n; l++) {
      const ct_klt_feature *q = &f[a->moving[l]];
      float ex = p->x - q->x, ey = p->y - q->y;
      if (ex * ex + ey * ey > link2)
        continue;
      /* The faster one's share, as the tracker's motion test. */
      float s = fmaxf (speed, hypotf (q->dx - cam.x, q->dy - cam.y));
      float tol = fmaxf (a->tolerance, a->ratio * s);
      if (hypotf (p->dx - q->dx, p->dy - q->dy) <= tol)
        join (a, k, l);
    }
  }
  for (int k = 0; k < n; k++) {
    int r = root (a->parent, k);
    const ct_klt_feature *p = &f[a->moving[k]];
    if (r == k) {
      a->lo[r].x = a->hi[r].x = p->x;
      a->lo[r].y = a->hi[r].y = p->y;
      a->motion[r].x = a->motion[r].y = 0.0f;
    }
  }
  for (int k = 0; k < n; k++) {
    int r = root (a->parent, k);
    const ct_klt_feature *p = &f[a->moving[k]];
    a->lo[r].x = fminf (a->lo[r].x, p->x);
    a->lo[r].y = fminf (a->lo[r].y, p->y);
    a->hi[r].x = fmaxf (a->hi[r].x, p->x);
    a->hi[r].y = fmaxf (a->hi[r].y, p->y);
    a->motion[r].x += p->dx;
    a->motion[r].y += p->dy;
  }
  /* Each feature is the centre of its window: the object reaches half a
   * window past the outermost ones. */
  float m = a->link / 2;
  bool extent = ct_moving_begin (&a->moving_px, gray, cam);
  *n_boxes = 0;
  for (int k = 0; k < n && *n_boxes < a->max_boxes; k++) {
    if (root (a->parent, k) != k || a->size[k] < a->min_features)
      continue;
    ct_box b = { a->lo[k].x - m, a->lo[k].y - m,
      a->hi[k].x - a->lo[k].x + 2 * m, a->hi[k].y - a->lo[k].y + 2 * m };
    if (extent) {
      ct_pt v = { a->motion[k].x / a->size[k], a->motion[k].y / a->size[k] };
      b = ct_moving_extent (&a->moving_px, gray, cam, b, v, a->tolerance,
          a->link);
    }
    a->boxes[(*n_boxes)++] = ct_box_clip (b, gray->width, gray->height);
  }
  if (!ct_moving_keep (&a->moving_px, gray, cam))
    return ct_error_set (err, CT_ERR_NOMEM, "auto-init: out of memory");
  return CT_OK;
}
