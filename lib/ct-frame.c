/* Frame views: validation, luma, and the colour bin map of eq. 3.
 *
 * YUV frames are histogrammed in RGB too: each pixel is converted with BT.601
 * before binning, so the colour model is the paper's RGB 8x8x8 whatever the
 * input format, and a frame gives the same tracks as RGB or as I420. */
#include "ct-private.h"

#include <math.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "ct-error-private.h"

static int
clamp255 (int v)
{
  return v < 0 ? 0 : v > 255 ? 255 : v;
}

/* 16.16 fixed point of the BT.601 limited-range matrix: a channel is
 * (luma_term (y) + its chroma term) >> 16, clamped. The chroma terms are
 * those of one U, V sample, which two pixels of a row share. */
typedef struct {
  int r, g, b;
} chroma_terms;

static inline int
luma_term (int y)
{
  return (y - 16) * 76309;
}

static inline chroma_terms
chroma_of (int u, int v)
{
  int d = u - 128, e = v - 128;
  chroma_terms t = { 104597 * e + 32768, -25675 * d - 53279 * e + 32768,
    132201 * d + 32768 };
  return t;
}

static inline void
put_rgb (uint8_t *out, int y, chroma_terms t)
{
  int c = luma_term (y);
  out[0] = (uint8_t) clamp255 ((c + t.r) >> 16);
  out[1] = (uint8_t) clamp255 ((c + t.g) >> 16);
  out[2] = (uint8_t) clamp255 ((c + t.b) >> 16);
}

void
ct_yuv_to_rgb (int y, int u, int v, int rgb[3])
{
  uint8_t o[3];
  put_rgb (o, y, chroma_of (u, v));
  rgb[0] = o[0];
  rgb[1] = o[1];
  rgb[2] = o[2];
}

/* One row of an I420, NV12 or YUY2 frame: its luma at y[x * ystep], and
 * its chroma samples, U at u[(x / 2) * step] and V at v[(x / 2) * step].
 * Only I420 and NV12 have a luma plane (ystep 1), which the vector paths
 * take. */
typedef struct {
  const uint8_t *y, *u, *v;
  int step, ystep;
} yuv_row;

static yuv_row
yuv_row_at (const ct_frame *f, int y)
{
  yuv_row r;
  r.y = f->planes[0] + (size_t) y * f->strides[0];
  r.ystep = 1;
  if (f->format == CT_FORMAT_YUY2) {
    /* Y0 U Y1 V: a pair's chroma in its own row. */
    r.u = r.y + 1;
    r.v = r.y + 3;
    r.step = 4;
    r.ystep = 2;
  } else if (f->format == CT_FORMAT_I420) {
    r.u = f->planes[1] + (size_t) (y / 2) * f->strides[1];
    r.v = f->planes[2] + (size_t) (y / 2) * f->strides[2];
    r.step = 1;
  } else {
    r.u = f->planes[1] + (size_t) (y / 2) * f->strides[1];
    r.v = r.u + 1;
    r.step = 2;
  }
  return r;
}

static inline int
luma_at (const yuv_row *r, int x)
{
  return r->y[x * r->ystep];
}

static inline chroma_terms
chroma_at (const yuv_row *r, int x)
{
  return chroma_of (r->u[(x / 2) * r->step], r->v[(x / 2) * r->step]);
}

/* Inline for ct_frame_to_gray's loop: a call per pixel to the exported
 * ct_rgb_to_yuv, through the PLT and with chroma it drops, cost 1.7 ms a
 * 768x576 frame (tests/bench-frame.cpp). Channels of 0..255 keep the sum
 * non-negative, so the shift is the division by 256. */
static inline uint8_t
luma_of (unsigned r, unsigned g, unsigned b)
{
  return (uint8_t) (((66u * r + 129u * g + 25u * b + 128u) >> 8) + 16u);
}

void
ct_rgb_to_yuv (int r, int g, int b, uint8_t yuv[3])
{
  yuv[0] = luma_of (r, g, b);
  yuv[1] = (uint8_t) ((-38 * r - 74 * g + 112 * b + 128) / 256 + 128);
  yuv[2] = (uint8_t) ((112 * r - 94 * g - 18 * b + 128) / 256 + 128);
}

/* Byte offsets of R, G, B within a packed pixel, and its size. */
static bool
packed_layout (ct_format f, int *r, int *g, int *b, int *bpp)
{
  switch (f) {
    case CT_FORMAT_RGB: *r = 0; *g = 1; *b = 2; *bpp = 3; return true;
    case CT_FORMAT_BGR: *r = 2; *g = 1; *b = 0; *bpp = 3; return true;
    case CT_FORMAT_RGBX:
    case CT_FORMAT_RGBA: *r = 0; *g = 1; *b = 2; *bpp = 4; return true;
    case CT_FORMAT_BGRX:
    case CT_FORMAT_BGRA: *r = 2; *g = 1; *b = 0; *bpp = 4; return true;
    case CT_FORMAT_XRGB:
    case CT_FORMAT_ARGB: *r = 1; *g = 2; *b = 3; *bpp = 4; return true;
    case CT_FORMAT_XBGR:
    case CT_FORMAT_ABGR: *r = 3; *g = 2; *b = 1; *bpp = 4; return true;
    case CT_FORMAT_I420:
    case CT_FORMAT_NV12:
    case CT_FORMAT_GRAY8:
    case CT_FORMAT_YUY2: break;
  }
  return false;
}

ct_status
ct_frame_validate (const ct_frame *f, ct_error *err)
{
  if (f == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "frame: NULL");
  if (f->width < 8 || f->height < 8 || f->width > 32768 || f->height > 32768)
    return ct_error_set (err, CT_ERR_INVALID,
        "frame: size %dx%d not in 8..32768", f->width, f->height);
  int r, g, b, bpp;
  if (packed_layout (f->format, &r, &g, &b, &bpp)) {
    if (f->planes[0] == NULL || f->strides[0] < f->width * bpp)
      return ct_error_set (err, CT_ERR_INVALID,
          "frame: packed plane missing or stride %d < %d", f->strides[0],
          f->width * bpp);
    return CT_OK;
  }
  int cw = (f->width + 1) / 2;
  if (f->format == CT_FORMAT_GRAY8) {
    if (f->planes[0] == NULL || f->strides[0] < f->width)
      return ct_error_set (err, CT_ERR_INVALID,
          "frame: GRAY8 plane missing or stride %d < %d", f->strides[0],
          f->width);
    return CT_OK;
  }
  if (f->format == CT_FORMAT_I420) {
    if (!f->planes[0] || !f->planes[1] || !f->planes[2]
        || f->strides[0] < f->width || f->strides[1] < cw
        || f->strides[2] < cw)
      return ct_error_set (err, CT_ERR_INVALID,
          "frame: I420 plane missing or stride too small");
    return CT_OK;
  }
  if (f->format == CT_FORMAT_NV12) {
    if (!f->planes[0] || !f->planes[1] || f->strides[0] < f->width
        || f->strides[1] < 2 * cw)
      return ct_error_set (err, CT_ERR_INVALID,
          "frame: NV12 plane missing or stride too small");
    return CT_OK;
  }
  if (f->format == CT_FORMAT_YUY2) {
    /* An odd width's last pixel still has its pair's chroma. */
    if (!f->planes[0] || f->strides[0] < 4 * cw)
      return ct_error_set (err, CT_ERR_INVALID,
          "frame: YUY2 plane missing or stride %d < %d", f->strides[0],
          4 * cw);
    return CT_OK;
  }
  return ct_error_set (err, CT_ERR_INVALID, "frame: unknown format %d",
      (int) f->format);
}

/* n pixels (even) of a YUV row from an even x, their chroma samples step
 * bytes apart, into one plane a channel: put_rgb's arithmetic. n and step
 * are constants at every call: GCC vectorises a loop of a count it knows
 * at -O2, and leaves a loop of any count scalar. The arithmetic is spelled
 * out: through a helper's pointers GCC left the I420 loop scalar (1.35
 * against 0.90 ms a 768x576 frame). */
static inline void
yuv_planes (const yuv_row *yr, int x, int n, int step, uint8_t *restrict r,
    uint8_t *restrict g, uint8_t *restrict b)
{
  const uint8_t *restrict y = yr->y + x;
  const uint8_t *restrict u = yr->u + (x / 2) * step;
  const uint8_t *restrict v = yr->v + (x / 2) * step;
  for (int i = 0; i < n / 2; i++) {
    chroma_terms t = chroma_of (u[i * step], v[i * step]);
    int c0 = luma_term (y[2 * i]), c1 = luma_term (y[2 * i + 1]);
    r[2 * i] = (uint8_t) clamp255 ((c0 + t.r) >> 16);
    g[2 * i] = (uint8_t) clamp255 ((c0 + t.g) >> 16);
    b[2 * i] = (uint8_t) clamp255 ((c0 + t.b) >> 16);
    r[2 * i + 1] = (uint8_t) clamp255 ((c1 + t.r) >> 16);
    g[2 * i + 1] = (uint8_t) clamp255 ((c1 + t.g) >> 16);
    b[2 * i + 1] = (uint8_t) clamp255 ((c1 + t.b) >> 16);
  }
}

/* The detector's blocks: 32 pixels, the size whose planes fill 16-byte
 * vectors (16 pairs), where 16 pixels leave them half full and ran at half
 * the speed. */
#define RGB_BLOCK 32

/* The whole blocks of a YUV row from an even x to x1 as packed R, G, B
 * bytes; returns where they end. The caller picks step outside the loop:
 * with the choice inside it, GCC vectorised the I420 blocks only, and NV12
 * ran at 1.69 against 0.90 ms a 768x576 frame. */
static inline int
rgb_blocks (const yuv_row *yr, int x, int x1, int step, uint8_t *out)
{
  uint8_t r[RGB_BLOCK], g[RGB_BLOCK], b[RGB_BLOCK];
  for (; x + RGB_BLOCK <= x1; x += RGB_BLOCK, out += 3 * RGB_BLOCK) {
    yuv_planes (yr, x, RGB_BLOCK, step, r, g, b);
    for (int i = 0; i < RGB_BLOCK; i++) {
      out[3 * i] = r[i];
      out[3 * i + 1] = g[i];
      out[3 * i + 2] = b[i];
    }
  }
  return x;
}

/* One row's pixels in [x0, x1) as packed R, G, B bytes, out[0] for x0,
 * the format dispatched once a row: YUV through BT.601, GRAY8 as grey. */
static void
row_rgb (const ct_frame *f, int y, int x0, int x1, uint8_t *out)
{
  int r, g, b, bpp;
  const uint8_t *row = f->planes[0] + (size_t) y * f->strides[0];
  if (packed_layout (f->format, &r, &g, &b, &bpp)) {
    const uint8_t *p = row + (size_t) x0 * bpp;
    for (int x = x0; x < x1; x++, p += bpp, out += 3) {
      out[0] = p[r];
      out[1] = p[g];
      out[2] = p[b];
    }
    return;
  }
  if (f->format == CT_FORMAT_GRAY8) {
    for (int x = x0; x < x1; x++, out += 3)
      out[0] = out[1] = out[2] = row[x];
    return;
  }
  /* The detector converts whole frames, two pixels to a chroma sample:
   * blocks, then a loop over the pairs left, with no test in it. */
  yuv_row yr = yuv_row_at (f, y);
  int x = x0;
  if (x & 1) {
    put_rgb (out, luma_at (&yr, x), chroma_at (&yr, x));
    out += 3;
    x++;
  }
  int end = yr.ystep != 1 ? x : yr.step == 1 ? rgb_blocks (&yr, x, x1, 1, out)
      : rgb_blocks (&yr, x, x1, 2, out);
  out += 3 * (end - x);
  x = end;
  for (; x + 1 < x1; x += 2, out += 6) {
    chroma_terms t = chroma_at (&yr, x);
    put_rgb (out, luma_at (&yr, x), t);
    put_rgb (out + 3, luma_at (&yr, x + 1), t);
  }
  if (x < x1)
    put_rgb (out, luma_at (&yr, x), chroma_at (&yr, x));
}

/* The 3-bit level of one channel from its 16.16 value, as clamp255 and
 * ct_rgb_bin would give it. */
static inline int
level3 (int fixed)
{
  int v = fixed >> 16;
  return v < 0 ? 0 : v > 255 ? 7 : v >> 5;
}

/* The bin of a pixel of luma term c and chroma terms t. */
static inline uint16_t
yuv_bin (int c, chroma_terms t)
{
  return (uint16_t) ((level3 (c + t.r) << 6) | (level3 (c + t.g) << 3)
      | level3 (c + t.b));
}

/* fill_row for I420, NV12 and YUY2: ct_yuv_to_rgb's arithmetic straight into
 * bins, with no packed RGB row between, since on 1080p video the
 * conversion was a fifth of the frame's time; a whole block of the map
 * through yuv_planes' vectors. */
static void
fill_row_yuv (const ct_frame *f, int y, int x0, int x1, uint16_t *out)
{
  yuv_row yr = yuv_row_at (f, y);
  if (x1 - x0 == CT_BINMAP_BLOCK && (x0 & 1) == 0 && yr.ystep == 1) {
    uint8_t r[CT_BINMAP_BLOCK], g[CT_BINMAP_BLOCK], b[CT_BINMAP_BLOCK];
    if (yr.step == 1)
      yuv_planes (&yr, x0, CT_BINMAP_BLOCK, 1, r, g, b);
    else
      yuv_planes (&yr, x0, CT_BINMAP_BLOCK, 2, r, g, b);
    for (int i = 0; i < CT_BINMAP_BLOCK; i++)
      out[x0 + i] = ct_rgb_bin (r[i], g[i], b[i]);
    return;
  }
  chroma_terms t = { 0, 0, 0 };
  for (int x = x0; x < x1; x++) {
    if (x == x0 || (x & 1) == 0)
      t = chroma_at (&yr, x);
    out[x] = yuv_bin (luma_term (luma_at (&yr, x)), t);
  }
}

/* One block row's bins in [x0, x1), at most CT_BINMAP_BLOCK pixels. */
static void
fill_row (const ct_frame *f, int y, int x0, int x1, uint16_t *out)
{
  if (f->format == CT_FORMAT_I420 || f->format == CT_FORMAT_NV12
      || f->format == CT_FORMAT_YUY2) {
    fill_row_yuv (f, y, x0, x1, out);
    return;
  }
  int r, g, b, bpp;
  if (packed_layout (f->format, &r, &g, &b, &bpp)) {
    /* Straight from the frame's bytes: the copy through row_rgb cost as
     * much as the bins (bench-tracker's scenes are RGB). */
    const uint8_t *p = f->planes[0] + (size_t) y * f->strides[0]
        + (size_t) x0 * bpp;
    for (int x = x0; x < x1; x++, p += bpp)
      out[x] = ct_rgb_bin (p[r], p[g], p[b]);
    return;
  }
  uint8_t rgb[3 * CT_BINMAP_BLOCK];
  row_rgb (f, y, x0, x1, rgb);
  for (int x = x0; x < x1; x++) {
    const uint8_t *p = rgb + 3 * (x - x0);
    out[x] = ct_rgb_bin (p[0], p[1], p[2]);
  }
}

static int
blocks_across (int n)
{
  return (n + CT_BINMAP_BLOCK - 1) / CT_BINMAP_BLOCK;
}

bool
ct_binmap_resize (ct_binmap *map, int width, int height)
{
  size_t nb = (size_t) blocks_across (width) * blocks_across (height);
  uint16_t *bins = malloc ((size_t) width * height * sizeof *bins);
  _Atomic uint32_t *stamp = calloc (nb, sizeof *stamp);
  if (bins == NULL || stamp == NULL) {
    free (bins);
    free (stamp);
    return false;
  }
  ct_binmap_release (map);
  map->bins = bins;
  map->stamp = stamp;
  map->width = width;
  map->height = height;
  map->frame = 1;
  return true;
}

void
ct_binmap_release (ct_binmap *map)
{
  free (map->bins);
  free (map->stamp);
  memset (map, 0, sizeof *map);
}

void
ct_binmap_new_frame (ct_binmap *map)
{
  if (++map->frame == CT_BINMAP_FILLING) {
    /* After 2^31 frames the stamps would be taken for current ones. No
     * thread fills between frames, so a plain reset is safe. */
    size_t nb = (size_t) blocks_across (map->width)
        * blocks_across (map->height);
    for (size_t i = 0; i < nb; i++)
      atomic_store_explicit (&map->stamp[i], 0, memory_order_relaxed);
    map->frame = 1;
  }
}

/* Claims block st for this frame; false when it is filled already. A block
 * another thread is filling is waited for, so that on return the bins are
 * either this thread's to fill or complete. */
static bool
claim_block (_Atomic uint32_t *st, uint32_t frame)
{
  uint32_t seen = atomic_load_explicit (st, memory_order_acquire);
  for (;;) {
    if (seen == frame)
      return false;
    if (seen == (frame | CT_BINMAP_FILLING)) {
      sched_yield ();
      seen = atomic_load_explicit (st, memory_order_acquire);
      continue;
    }
    if (atomic_compare_exchange_weak_explicit (st, &seen,
            frame | CT_BINMAP_FILLING, memory_order_acquire,
            memory_order_acquire))
      return true;
  }
}

void
ct_binmap_fill (ct_binmap *map, const ct_frame *f, int x0, int y0, int x1,
    int y1)
{
  if (x0 < 0) x0 = 0;
  if (y0 < 0) y0 = 0;
  if (x1 > map->width) x1 = map->width;
  if (y1 > map->height) y1 = map->height;
  if (x0 >= x1 || y0 >= y1 || map->stamp == NULL)
    return;
  int across = blocks_across (map->width);
  for (int by = y0 / CT_BINMAP_BLOCK; by <= (y1 - 1) / CT_BINMAP_BLOCK; by++)
    for (int bx = x0 / CT_BINMAP_BLOCK; bx <= (x1 - 1) / CT_BINMAP_BLOCK;
        bx++) {
      _Atomic uint32_t *st = &map->stamp[(size_t) by * across + bx];
      if (!claim_block (st, map->frame))
        continue;
      int px0 = bx * CT_BINMAP_BLOCK, py0 = by * CT_BINMAP_BLOCK;
      int px1 = px0 + CT_BINMAP_BLOCK, py1 = py0 + CT_BINMAP_BLOCK;
      if (px1 > map->width) px1 = map->width;
      if (py1 > map->height) py1 = map->height;
      for (int y = py0; y < py1; y++)
        fill_row (f, y, px0, px1, map->bins + (size_t) y * map->width);
      atomic_store_explicit (st, map->frame, memory_order_release);
    }
}

/* floor (v) + offset as an int, for v clamped to [-1, limit + 1] first so
 * that no box, however large or far, overflows the cast. */
static int
clamped_edge (float v, int limit, bool up, int offset)
{
  /* fmaxf takes -1 over a NaN too. */
  float c = fminf (fmaxf (v, -1.0f), (float) limit + 1.0f);
  return (int) (up ? ceilf (c) : floorf (c)) + offset;
}

void
ct_binmap_fill_box (ct_binmap *map, const ct_frame *f, ct_box b)
{
  ct_binmap_fill (map, f, clamped_edge (b.x, map->width, false, -1),
      clamped_edge (b.y, map->height, false, -1),
      clamped_edge (b.x + b.w, map->width, true, 2),
      clamped_edge (b.y + b.h, map->height, true, 2));
}

bool
ct_frame_gray_view (const ct_frame *f, ct_gray_view *out)
{
  if (f->format != CT_FORMAT_I420 && f->format != CT_FORMAT_NV12
      && f->format != CT_FORMAT_GRAY8)
    return false;
  ct_gray_view g = { f->planes[0], f->width, f->height, f->strides[0] };
  *out = g;
  return true;
}

/* Called with constants: a loop of its own for each layout, with fixed
 * offsets and step (0.45 ms a 768x576 RGB frame against 0.62 with them
 * read from variables). */
static inline __attribute__ ((always_inline)) void
gray_pixels (const uint8_t *in, uint8_t *out, int width, int r, int g,
    int b, int bpp)
{
  for (int x = 0; x < width; x++, in += bpp)
    out[x] = luma_of (in[r], in[g], in[b]);
}

#ifdef __SSE2__
/* luma_of of four 4-byte pixels, in 32-bit lanes: each byte weighed by its
 * channel's coefficient in w (0 for the padding), then each pixel's two
 * pairs added. The same integers as luma_of, so the same bytes. */
static inline __m128i
luma_of_four (const uint8_t *in, __m128i w)
{
  __m128i v = _mm_loadu_si128 ((const __m128i *) in);
  __m128i zero = _mm_setzero_si128 ();
  __m128 lo = _mm_castsi128_ps (_mm_madd_epi16 (_mm_unpacklo_epi8 (v, zero),
          w));
  __m128 hi = _mm_castsi128_ps (_mm_madd_epi16 (_mm_unpackhi_epi8 (v, zero),
          w));
  __m128i sum = _mm_add_epi32 (
      _mm_castps_si128 (_mm_shuffle_ps (lo, hi, _MM_SHUFFLE (2, 0, 2, 0))),
      _mm_castps_si128 (_mm_shuffle_ps (lo, hi, _MM_SHUFFLE (3, 1, 3, 1))));
  sum = _mm_srli_epi32 (_mm_add_epi32 (sum, _mm_set1_epi32 (128)), 8);
  return _mm_add_epi32 (sum, _mm_set1_epi32 (16));
}

/* The 4-byte layouts 16 pixels a step (0.10 ms a 768x576 BGRx frame
 * against 0.45 a pixel at a time); returns the pixels done, the rest of
 * the row being gray_pixels'. */
static int
gray_four_bytes (const uint8_t *in, uint8_t *out, int width, int r, int g,
    int b)
{
  int16_t c[4] = { 0, 0, 0, 0 };
  c[r] = 66;
  c[g] = 129;
  c[b] = 25;
  __m128i w = _mm_setr_epi16 (c[0], c[1], c[2], c[3], c[0], c[1], c[2],
      c[3]);
  int x = 0;
  for (; x + 16 <= width; x += 16, in += 64) {
    __m128i a = _mm_packs_epi32 (luma_of_four (in, w),
        luma_of_four (in + 16, w));
    __m128i z = _mm_packs_epi32 (luma_of_four (in + 32, w),
        luma_of_four (in + 48, w));
    _mm_storeu_si128 ((__m128i *) (out + x), _mm_packus_epi16 (a, z));
  }
  return x;
}
#endif

static void
gray_row (const uint8_t *in, uint8_t *out, int width, int r, int g, int b,
    int bpp)
{
  if (bpp == 3 && r == 0)
    gray_pixels (in, out, width, 0, 1, 2, 3);
  else if (bpp == 3)
    gray_pixels (in, out, width, 2, 1, 0, 3);
  else {
    int x = 0;
#ifdef __SSE2__
    x = gray_four_bytes (in, out, width, r, g, b);
#endif
    gray_pixels (in + 4 * x, out + x, width - x, r, g, b, 4);
  }
}

ct_status
ct_frame_to_gray (const ct_frame *f, uint8_t *dst, int dst_stride,
    ct_error *err)
{
  ct_status st = ct_frame_validate (f, err);
  if (st != CT_OK)
    return st;
  if (dst == NULL || dst_stride < f->width)
    return ct_error_set (err, CT_ERR_INVALID,
        "gray: no destination or stride %d < width %d", dst_stride, f->width);
  int r, g, b, bpp;
  bool packed = packed_layout (f->format, &r, &g, &b, &bpp);
  for (int y = 0; y < f->height; y++) {
    uint8_t *out = dst + (size_t) y * dst_stride;
    const uint8_t *in = f->planes[0] + (size_t) y * f->strides[0];
    if (f->format == CT_FORMAT_YUY2) {
      for (int x = 0; x < f->width; x++)
        out[x] = in[2 * x];
      continue;
    }
    if (!packed) {
      for (int x = 0; x < f->width; x++)
        out[x] = in[x];
      continue;
    }
    gray_row (in, out, f->width, r, g, b, bpp);
  }
  return CT_OK;
}

ct_status
ct_frame_to_rgb (const ct_frame *f, uint8_t *dst, int dst_stride,
    ct_error *err)
{
  ct_status st = ct_frame_validate (f, err);
  if (st != CT_OK)
    return st;
  if (dst == NULL || dst_stride < 3 * f->width)
    return ct_error_set (err, CT_ERR_INVALID,
        "rgb: no destination or stride %d < 3 x width %d", dst_stride,
        f->width);
  for (int y = 0; y < f->height; y++)
    row_rgb (f, y, 0, f->width, dst + (size_t) y * dst_stride);
  return CT_OK;
}
