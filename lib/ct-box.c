/* Box geometry: the public rules of ct-box.h, and the core's own helpers on
 * boxes and point sets (containment, growth, bounds, the median). A leaf:
 * it depends on nothing else of the core. */
#include "ct-private.h"

#include <math.h>

bool
ct_box_valid (const ct_box *b)
{
  /* Written so that NaN fails every test. */
  return b != NULL && fabsf (b->x) <= CT_BOX_LIMIT
      && fabsf (b->y) <= CT_BOX_LIMIT && b->w >= 1.0f && b->h >= 1.0f
      && b->w <= CT_BOX_LIMIT && b->h <= CT_BOX_LIMIT;
}

static float
intersection (ct_box a, ct_box b)
{
  float x0 = fmaxf (a.x, b.x), y0 = fmaxf (a.y, b.y);
  float x1 = fminf (a.x + a.w, b.x + b.w), y1 = fminf (a.y + a.h, b.y + b.h);
  return fmaxf (x1 - x0, 0.0f) * fmaxf (y1 - y0, 0.0f);
}

float
ct_box_iou (ct_box a, ct_box b)
{
  float inter = intersection (a, b);
  float uni = a.w * a.h + b.w * b.h - inter;
  return uni > 0.0f ? inter / uni : 0.0f;
}

float
ct_box_covered (ct_box a, ct_box b)
{
  float area = a.w * a.h;
  return area > 0.0f ? intersection (a, b) / area : 0.0f;
}

bool
ct_box_in_frame (const ct_box *b, int width, int height)
{
  return b->x < width && b->y < height && b->x + b->w > 0
      && b->y + b->h > 0;
}

ct_box
ct_box_clip (ct_box b, int width, int height)
{
  float x0 = fmaxf (b.x, 0.0f), y0 = fmaxf (b.y, 0.0f);
  float x1 = fminf (b.x + b.w, (float) width);
  float y1 = fminf (b.y + b.h, (float) height);
  ct_box c = { x0, y0, fmaxf (x1 - x0, 0.0f), fmaxf (y1 - y0, 0.0f) };
  return c;
}

bool
ct_box_to_rect (const ct_box *b, int width, int height, ct_rect *out)
{
  /* Clipped in double before the cast: a box of any float size gives a
   * rect inside the frame. */
  double x0 = fmax (floor (b->x + 0.5), 0.0);
  double y0 = fmax (floor (b->y + 0.5), 0.0);
  double x1 = fmin (floor (b->x + b->w + 0.5), width);
  double y1 = fmin (floor (b->y + b->h + 0.5), height);
  if (!(x1 > x0 && y1 > y0))
    return false;
  out->x = (int) x0;
  out->y = (int) y0;
  out->w = (int) (x1 - x0);
  out->h = (int) (y1 - y0);
  return true;
}

ct_box
ct_box_grow (ct_box b, float margin)
{
  ct_box g = { b.x - margin, b.y - margin, b.w + 2 * margin,
    b.h + 2 * margin };
  return g;
}

ct_box
ct_box_bounds (const ct_pt *pts, size_t n, float margin)
{
  return ct_box_bounds_every (pts, n, 1, margin);
}

ct_box
ct_box_bounds_every (const ct_pt *pts, size_t n, size_t stride, float margin)
{
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  /* Comparisons, not fminf and fmaxf, which GCC leaves as calls into libm
   * for their NaN rule; a NaN point is skipped either way. */
  for (size_t i = 0; i < n * stride; i += stride) {
    float x = pts[i].x, y = pts[i].y;
    x0 = x < x0 ? x : x0;
    y0 = y < y0 ? y : y0;
    x1 = x > x1 ? x : x1;
    y1 = y > y1 ? y : y1;
  }
  ct_box b = { x0 - margin, y0 - margin, x1 - x0 + 2 * margin,
    y1 - y0 + 2 * margin };
  return b;
}

float
ct_box_visible_fraction (ct_box b, int width, int height)
{
  if (b.w <= 0 || b.h <= 0)
    return 0.0f;
  ct_box c = ct_box_clip (b, width, height);
  return (c.w * c.h) / (b.w * b.h);
}

bool
ct_box_centre_inside (ct_box b, int width, int height)
{
  ct_pt c = ct_box_centre (b);
  return !(c.x < 0 || c.y < 0 || c.x >= width || c.y >= height);
}

/* The k-th smallest of v[0..n), by Hoare's selection (Wirth's form): every
 * element before k ends no greater, every one after no smaller. Linear on
 * average, where a sort is quadratic: the camera's median runs over every
 * tracked feature of the frame. */
static float
select_kth (float *v, int n, int k)
{
  int lo = 0, hi = n - 1;
  while (lo < hi) {
    float pivot = v[lo + (hi - lo) / 2];
    int i = lo, j = hi;
    while (i <= j) {
      while (v[i] < pivot)
        i++;
      while (pivot < v[j])
        j--;
      if (i <= j) {
        float t = v[i];
        v[i++] = v[j];
        v[j--] = t;
      }
    }
    if (k <= j)
      hi = j;
    else if (k >= i)
      lo = i;
    else
      break;
  }
  return v[k];
}

float
ct_median (float *v, int n)
{
  float upper = select_kth (v, n, n / 2);
  if (n % 2)
    return upper;
  /* The lower middle is the largest of what the selection left below. */
  float lower = v[0];
  for (int i = 1; i < n / 2; i++)
    lower = v[i] > lower ? v[i] : lower;
  return 0.5f * (lower + upper);
}

bool
ct_box_inside (ct_box b, int width, int height)
{
  return b.x >= 0 && b.y >= 0 && b.x + b.w <= width && b.y + b.h <= height;
}
