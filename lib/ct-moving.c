/* The extent of a moving object: the double difference of three frames
 * (Kameda and Minoh, 1996) with the camera's motion taken out. The middle
 * frame's pixels that changed both from the frame before and to the frame
 * after are the object there, without the ghost a single difference leaves
 * where it was. A pixel's difference is the noise, plus the gradient times
 * any misregistration: so a pixel changed when its difference exceeds the
 * pair's noise plus `tolerance` px of motion on its gradient, the
 * allowance the features themselves get. */
#include "ct-moving.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void
ct_moving_release (ct_moving *m)
{
  free (m->older);
  free (m->mid);
  free (m->hist);
  free (m->cell_block);
  memset (m, 0, sizeof *m);
}

void
ct_moving_reset (ct_moving *m)
{
  m->n_kept = 0;
}

/* A plane of w x h at (sx, sy), bilinear; false outside it. */
static inline bool
sample (const uint8_t *plane, size_t stride, int w, int h, float sx, float sy,
    float *v)
{
  if (!(sx >= 0.0f && sy >= 0.0f && sx <= (float) (w - 1)
          && sy <= (float) (h - 1)))
    return false;
  int x0 = (int) sx, y0 = (int) sy;
  int x1 = x0 + (x0 < w - 1), y1 = y0 + (y0 < h - 1);
  float fx = sx - (float) x0, fy = sy - (float) y0;
  const uint8_t *r0 = plane + (size_t) y0 * stride;
  const uint8_t *r1 = plane + (size_t) y1 * stride;
  float top = r0[x0] + fx * (float) (r0[x1] - r0[x0]);
  float bottom = r1[x0] + fx * (float) (r1[x1] - r1[x0]);
  *v = top + fy * (bottom - top);
  return true;
}

/* The older frame where the camera had pixel (x, y) of mid. */
static inline bool
older_at (const ct_moving *m, int x, int y, float *v)
{
  return sample (m->older, (size_t) m->width, m->width, m->height,
      (float) x - m->cam_mid.x, (float) y - m->cam_mid.y, v);
}

/* The current frame where the camera took pixel (x, y) of mid. */
static inline bool
cur_at (const ct_moving *m, const ct_gray_view *cur, ct_pt cam, int x, int y,
    float *v)
{
  return sample (cur->data, (size_t) cur->stride, m->width, m->height,
      (float) x + cam.x, (float) y + cam.y, v);
}

static inline float
mid_at (const ct_moving *m, int x, int y)
{
  return (float) m->mid[(size_t) y * m->width + x];
}

/* Every 4th pixel of every 4th row is enough for a quantile of a frame. */
enum { NOISE_STEP = 4 };

/* 3 sigmas of the differences of cur from mid, from their 90th
 * percentile: a half-normal's is 1.645 sigmas, and it holds while nine
 * tenths of the frame are still, where the median of a compressed video's
 * differences is often 0. One grey level at least, the pixels' rounding;
 * -1 when no pixel compares. */
static float
pair_noise (ct_moving *m, const ct_gray_view *cur, ct_pt cam)
{
  memset (m->hist, 0, 256 * sizeof *m->hist);
  int n = 0;
  for (int y = 0; y < m->height; y += NOISE_STEP)
    for (int x = 0; x < m->width; x += NOISE_STEP) {
      float v;
      if (!cur_at (m, cur, cam, x, y, &v))
        continue;
      int d = (int) lroundf (fabsf (mid_at (m, x, y) - v));
      m->hist[d > 255 ? 255 : d]++;
      n++;
    }
  if (n == 0)
    return -1.0f;
  int rank = (int) (0.9 * n), q = 0;
  for (int seen = m->hist[0]; q < 255 && seen <= rank;)
    seen += m->hist[++q];
  return fmaxf (3.0f * (float) q / 1.645f, 1.0f);
}

bool
ct_moving_begin (ct_moving *m, const ct_gray_view *cur, ct_pt cam)
{
  /* Each pair's noise is measured once, when its later frame is cur:
   * ct_moving_keep hands it on as the older pair's. */
  m->noise_new = -1.0f;
  if (m->n_kept < 1 || cur->width != m->width || cur->height != m->height)
    return false;
  if (m->hist == NULL && (m->hist = calloc (256, sizeof *m->hist)) == NULL)
    return false;
  m->noise_new = pair_noise (m, cur, cam);
  return m->n_kept == 2 && m->noise_old > 0.0f && m->noise_new > 0.0f;
}

static bool
ensure_cells (ct_moving *m, int cells)
{
  if (cells <= m->capacity)
    return true;
  /* One block: five int arrays, then the marks. */
  size_t ints = 5 * (size_t) cells * sizeof (int);
  void *block = realloc (m->cell_block, ints + (size_t) cells);
  if (block == NULL)
    return false;
  int *at = m->cell_block = block;
  m->lo_x = at;
  m->lo_y = at + cells;
  m->hi_x = at + 2 * cells;
  m->hi_y = at + 3 * cells;
  m->stack = at + 4 * cells;
  m->seen = (uint8_t *) block + ints;
  m->capacity = cells;
  return true;
}

/* Whether pixel (x, y) of mid, not on the frame's rim, changed unlike the
 * camera from the older frame and to cur. */
static inline bool
changed (const ct_moving *m, const ct_gray_view *cur, ct_pt cam, int x, int y,
    float tolerance)
{
  float before, after;
  if (!older_at (m, x, y, &before) || !cur_at (m, cur, cam, x, y, &after))
    return false;
  float gx = 0.5f * (mid_at (m, x + 1, y) - mid_at (m, x - 1, y));
  float gy = 0.5f * (mid_at (m, x, y + 1) - mid_at (m, x, y - 1));
  float v = mid_at (m, x, y), slack = tolerance * sqrtf (gx * gx + gy * gy);
  return fabsf (v - before) > m->noise_old + slack
      && fabsf (after - v) > m->noise_new + slack;
}

/* Marks in the cells of the window [x0, x1) x [y0, y1) the bounds of
 * their changed pixels. */
static void
mark_cells (ct_moving *m, const ct_gray_view *cur, ct_pt cam,
    float tolerance, int x0, int y0, int x1, int y1, int side)
{
  int cells = m->cols * m->rows;
  for (int c = 0; c < cells; c++) {
    m->lo_x[c] = m->lo_y[c] = INT_MAX;
    m->hi_x[c] = m->hi_y[c] = -1;
    m->seen[c] = 0;
  }
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++) {
      if (!changed (m, cur, cam, x, y, tolerance))
        continue;
      int c = ((y - y0) / side) * m->cols + (x - x0) / side;
      if (x < m->lo_x[c]) m->lo_x[c] = x;
      if (x > m->hi_x[c]) m->hi_x[c] = x;
      if (y < m->lo_y[c]) m->lo_y[c] = y;
      if (y > m->hi_y[c]) m->hi_y[c] = y;
    }
}

/* Pushes cell k when it holds changed pixels and is not yet seen. */
static inline void
push (ct_moving *m, int k, int *top)
{
  if (m->seen[k] || m->hi_x[k] < 0)
    return;
  m->seen[k] = 1;
  m->stack[(*top)++] = k;
}

ct_box
ct_moving_extent (ct_moving *m, const ct_gray_view *cur, ct_pt cam,
    ct_box seed, ct_pt motion, float tolerance, float link)
{
  ct_box at = { seed.x - motion.x, seed.y - motion.y, seed.w, seed.h };
  /* Within the frame less its rim, where the gradient has both
   * neighbours. */
  int x0 = (int) floorf (at.x - at.w), y0 = (int) floorf (at.y - at.h);
  int x1 = (int) ceilf (at.x + 2.0f * at.w);
  int y1 = (int) ceilf (at.y + 2.0f * at.h);
  if (x0 < 1) x0 = 1;
  if (y0 < 1) y0 = 1;
  if (x1 > m->width - 1) x1 = m->width - 1;
  if (y1 > m->height - 1) y1 = m->height - 1;
  int side = (int) lroundf (link / 2.0f);
  if (side < 1)
    side = 1;
  if (x1 <= x0 || y1 <= y0)
    return seed;
  m->cols = (x1 - x0 + side - 1) / side;
  m->rows = (y1 - y0 + side - 1) / side;
  if (!ensure_cells (m, m->cols * m->rows))
    return seed;
  mark_cells (m, cur, cam, tolerance, x0, y0, x1, y1, side);

  /* The flood starts from the cells the box covers. */
  int top = 0;
  for (int r = 0; r < m->rows; r++)
    for (int c = 0; c < m->cols; c++) {
      float cx0 = (float) (x0 + c * side), cy0 = (float) (y0 + r * side);
      if (cx0 + side > at.x && cx0 < at.x + at.w && cy0 + side > at.y
          && cy0 < at.y + at.h)
        push (m, r * m->cols + c, &top);
    }
  int lx = INT_MAX, ly = INT_MAX, hx = -1, hy = -1;
  while (top > 0) {
    int k = m->stack[--top], r = k / m->cols, c = k % m->cols;
    lx = m->lo_x[k] < lx ? m->lo_x[k] : lx;
    ly = m->lo_y[k] < ly ? m->lo_y[k] : ly;
    hx = m->hi_x[k] > hx ? m->hi_x[k] : hx;
    hy = m->hi_y[k] > hy ? m->hi_y[k] : hy;
    for (int rr = r - 1; rr <= r + 1; rr++)
      for (int cc = c - 1; cc <= c + 1; cc++)
        if (rr >= 0 && cc >= 0 && rr < m->rows && cc < m->cols)
          push (m, rr * m->cols + cc, &top);
  }
  if (hx < 0)
    return seed;
  float bx0 = fminf (seed.x, (float) lx + motion.x);
  float by0 = fminf (seed.y, (float) ly + motion.y);
  float bx1 = fmaxf (seed.x + seed.w, (float) hx + 1.0f + motion.x);
  float by1 = fmaxf (seed.y + seed.h, (float) hy + 1.0f + motion.y);
  ct_box b = { bx0, by0, bx1 - bx0, by1 - by0 };
  return b;
}

bool
ct_moving_keep (ct_moving *m, const ct_gray_view *cur, ct_pt cam)
{
  size_t size = (size_t) cur->width * cur->height;
  if (cur->width != m->width || cur->height != m->height
      || m->older == NULL || m->mid == NULL) {
    free (m->older);
    free (m->mid);
    m->older = malloc (size);
    m->mid = malloc (size);
    m->width = cur->width;
    m->height = cur->height;
    m->n_kept = 0;
    if (m->older == NULL || m->mid == NULL)
      return false;
  }
  uint8_t *swap = m->older;
  m->older = m->mid;
  m->mid = swap;
  for (int y = 0; y < cur->height; y++)
    memcpy (m->mid + (size_t) y * cur->width,
        cur->data + (size_t) y * cur->stride, (size_t) cur->width);
  m->cam_mid = cam;
  m->noise_old = m->noise_new;
  m->noise_new = -1.0f;
  m->n_kept = m->n_kept < 2 ? m->n_kept + 1 : 2;
  return true;
}
