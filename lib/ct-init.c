/* Initialisation by zones of the first box (sec. 4.3): the box is cut into n
 * zones that hold equal numbers of the detected corners, and one corner is
 * drawn at random in each, so that the state spreads over the object. */
#include "ct-private.h"

/* Insertion sort of index[lo, hi) by one coordinate: zones are small. */
static void
sort_by (const ct_pt *pts, int *index, int count, bool by_x)
{
  for (int i = 1; i < count; i++) {
    int v = index[i];
    float key = by_x ? pts[v].x : pts[v].y;
    int j = i - 1;
    while (j >= 0 && (by_x ? pts[index[j]].x : pts[index[j]].y) > key) {
      index[j + 1] = index[j];
      j--;
    }
    index[j + 1] = v;
  }
}

static void
split (const ct_pt *pts, int *index, int count, ct_box box, int n,
    ct_rng *rng, ct_pt *out, int *out_index)
{
  if (n == 1) {
    if (count > 0) {
      int pick = index[ct_rng_below (rng, (uint32_t) count)];
      out[0] = pts[pick];
      out_index[0] = pick;
    } else {
      out[0] = ct_box_centre (box);
      out_index[0] = -1;
    }
    return;
  }
  int n1 = n / 2, n2 = n - n1;
  bool by_x = box.w >= box.h;
  sort_by (pts, index, count, by_x);
  /* Equal counts: the first zone takes the first n1/n of the sorted points. */
  int k = (count * n1 + n / 2) / n;
  float lo = by_x ? box.x : box.y, len = by_x ? box.w : box.h;
  float cut = lo + len * (float) n1 / (float) n;
  if (count > 0 && k > 0 && k < count) {
    const ct_pt *a = &pts[index[k - 1]], *b = &pts[index[k]];
    cut = by_x ? (a->x + b->x) / 2 : (a->y + b->y) / 2;
  }
  ct_box b1 = box, b2 = box;
  if (by_x) {
    b1.w = cut - box.x;
    b2.x = cut;
    b2.w = box.x + box.w - cut;
  } else {
    b1.h = cut - box.y;
    b2.y = cut;
    b2.h = box.y + box.h - cut;
  }
  split (pts, index, k, b1, n1, rng, out, out_index);
  split (pts, index + k, count - k, b2, n2, rng, out + n1, out_index + n1);
}

void
ct_init_zones (const ct_pt *points, int *index, int n_points, ct_box box,
    int n, ct_rng *rng, ct_pt *out, int *out_index)
{
  for (int i = 0; i < n_points; i++)
    index[i] = i;
  split (points, index, n_points, box, n, rng, out, out_index);
}
