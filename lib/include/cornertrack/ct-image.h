/* cornertrack: borrowed image views and boxes, the types every layer shares.
 *
 * A view never owns its pixels: the caller keeps them alive and unchanged for
 * the duration of the call it passes them to, and no call keeps a pointer to
 * them afterwards. */
#ifndef CT_IMAGE_H
#define CT_IMAGE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One 8-bit plane; stride is in bytes and may exceed width. */
typedef struct {
  const uint8_t *data;
  int width;
  int height;
  int stride;
} ct_gray_view;

/* Pixel layouts the colour model reads. Packed formats name their bytes in
 * memory order; X is a padding byte. I420 is planar Y, U, V with 2x2
 * subsampled chroma; NV12 is Y then interleaved UV, likewise subsampled.
 * GRAY8 is one luma plane, for cameras without colour: its pixels are
 * histogrammed as the grey RGB (Y, Y, Y). YUY2 is packed Y0 U Y1 V, a
 * chroma sample to two pixels of a row, as webcams send it. */
typedef enum {
  CT_FORMAT_RGB,
  CT_FORMAT_BGR,
  CT_FORMAT_RGBX,
  CT_FORMAT_BGRX,
  CT_FORMAT_XRGB,
  CT_FORMAT_XBGR,
  CT_FORMAT_RGBA,
  CT_FORMAT_BGRA,
  CT_FORMAT_ARGB,
  CT_FORMAT_ABGR,
  CT_FORMAT_I420,
  CT_FORMAT_NV12,
  CT_FORMAT_GRAY8,
  CT_FORMAT_YUY2
} ct_format;

/* A colour frame: planes[0..n) with their strides. Packed formats use plane 0;
 * I420 uses Y, U, V; NV12 uses Y, UV; GRAY8 and YUY2 plane 0. */
typedef struct {
  ct_format format;
  int width;
  int height;
  const uint8_t *planes[3];
  int strides[3];
} ct_frame;

/* An axis-aligned box in pixels: (x, y) is the top-left corner. */
typedef struct {
  float x, y, w, h;
} ct_box;

#ifdef __cplusplus
}
#endif
#endif
