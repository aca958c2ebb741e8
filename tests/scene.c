#include "scene.h"

#include "ct-private.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OBJECTS 64

struct scene {
  int width, height;
  uint64_t seed;
  float shake;
  scene_object obj[MAX_OBJECTS];
  int n_obj;
  uint8_t *rgb, *gray;
};

static uint32_t
hash3 (uint32_t seed, int32_t i, int32_t j)
{
  uint32_t h = seed * 0x9e3779b1u ^ (uint32_t) i * 0x85ebca77u
      ^ (uint32_t) j * 0xc2b2ae3du;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return h;
}

static float
lattice (uint32_t seed, int32_t i, int32_t j)
{
  return (float) (hash3 (seed, i, j) >> 8) / 16777216.0f;
}

static float
smooth (float t)
{
  return t * t * (3.0f - 2.0f * t);
}

float
scene_noise (uint32_t seed, float u, float v, float cell)
{
  float fu = u / cell, fv = v / cell;
  float iu = floorf (fu), iv = floorf (fv);
  float tu = smooth (fu - iu), tv = smooth (fv - iv);
  int32_t i = (int32_t) iu, j = (int32_t) iv;
  float a = lattice (seed, i, j), b = lattice (seed, i + 1, j);
  float c = lattice (seed, i, j + 1), d = lattice (seed, i + 1, j + 1);
  return (a + (b - a) * tu) + ((c + (d - c) * tu) - (a + (b - a) * tu)) * tv;
}

scene *
scene_new (int width, int height, uint64_t seed)
{
  scene *s = calloc (1, sizeof *s);
  s->width = width;
  s->height = height;
  s->seed = seed;
  s->rgb = calloc ((size_t) width * height * 3, 1);
  s->gray = calloc ((size_t) width * height, 1);
  return s;
}

scene *
scene_of (int width, int height, uint64_t seed, const scene_object *objects,
    int n)
{
  scene *s = scene_new (width, height, seed);
  for (int i = 0; i < n; i++)
    scene_add_object (s, &objects[i]);
  return s;
}

void
scene_free (scene *s)
{
  if (s == NULL)
    return;
  free (s->rgb);
  free (s->gray);
  free (s);
}

int
scene_add_object (scene *s, const scene_object *o)
{
  s->obj[s->n_obj] = *o;
  return s->n_obj++;
}

void
scene_set_shake (scene *s, float amplitude)
{
  s->shake = amplitude;
}

static void
shake_at (const scene *s, int f, float *dx, float *dy)
{
  *dx = *dy = 0.0f;
  if (s->shake <= 0.0f || f == 0)
    return;
  uint32_t seed = (uint32_t) (s->seed ^ (s->seed >> 32));
  *dx = (lattice (seed ^ 0x5151u, f, 1) * 2.0f - 1.0f) * s->shake;
  *dy = (lattice (seed ^ 0x5151u, f, 2) * 2.0f - 1.0f) * s->shake;
}

typedef struct {
  float cx, cy, scale, c, sn;
} pose;

static pose
pose_at (const scene *s, int i, int f)
{
  const scene_object *o = &s->obj[i];
  float dx, dy;
  shake_at (s, f, &dx, &dy);
  float a = o->rot_rate * f;
  pose p = { o->x0 + o->vx * f + dx, o->y0 + o->vy * f + dy,
    powf (o->scale_rate, (float) f), cosf (a), sinf (a) };
  return p;
}

ct_box
scene_truth (const scene *s, int i, int f)
{
  pose p = pose_at (s, i, f);
  const scene_object *o = &s->obj[i];
  float w = (fabsf (o->w * p.c) + fabsf (o->h * p.sn)) * p.scale;
  float h = (fabsf (o->w * p.sn) + fabsf (o->h * p.c)) * p.scale;
  ct_box b = { p.cx - w / 2, p.cy - h / 2, w, h };
  return b;
}

static void
textured (uint32_t seed, float u, float v, bool object, uint8_t rgb[3])
{
  for (int ch = 0; ch < 3; ch++) {
    uint32_t sd = seed * 3u + (uint32_t) ch + 1u;
    float n = 0.65f * scene_noise (sd, u, v, 7.0f)
        + 0.35f * scene_noise (sd ^ 0xabcdu, u, v, 3.0f);
    float val = object ? 40.0f + 200.0f * n : 70.0f + 120.0f * n;
    rgb[ch] = (uint8_t) (val + 0.5f);
  }
  if (!object) {
    /* A muted background: channels pulled towards their mean. */
    int m = (rgb[0] + rgb[1] + rgb[2]) / 3;
    for (int ch = 0; ch < 3; ch++)
      rgb[ch] = (uint8_t) ((rgb[ch] + 2 * m) / 3);
  }
}

void
scene_render (scene *s, int f)
{
  pose poses[MAX_OBJECTS];
  for (int i = 0; i < s->n_obj; i++)
    poses[i] = pose_at (s, i, f);
  float sx, sy;
  shake_at (s, f, &sx, &sy);
  uint32_t bg = (uint32_t) s->seed;
  for (int y = 0; y < s->height; y++) {
    for (int x = 0; x < s->width; x++) {
      uint8_t *px = s->rgb + ((size_t) y * s->width + x) * 3;
      int top = -1;
      float tu = 0, tv = 0;
      for (int i = s->n_obj - 1; i >= 0 && top < 0; i--) {
        const pose *p = &poses[i];
        float rx = x - p->cx, ry = y - p->cy;
        float u = (p->c * rx + p->sn * ry) / p->scale;
        float v = (-p->sn * rx + p->c * ry) / p->scale;
        if (fabsf (u) <= s->obj[i].w / 2 && fabsf (v) <= s->obj[i].h / 2) {
          top = i;
          tu = u;
          tv = v;
        }
      }
      if (top >= 0)
        textured (s->obj[top].texture, tu, tv, true, px);
      else
        textured (bg, x - sx, y - sy, false, px);
    }
  }
  ct_frame fr = scene_frame (s);
  ct_frame_to_gray (&fr, s->gray, s->width, NULL);
}

ct_frame
scene_frame (const scene *s)
{
  ct_frame fr = { CT_FORMAT_RGB, s->width, s->height, { s->rgb, NULL, NULL },
    { s->width * 3, 0, 0 } };
  return fr;
}

ct_gray_view
scene_gray (const scene *s)
{
  ct_gray_view g = { s->gray, s->width, s->height, s->width };
  return g;
}

float
box_iou (ct_box a, ct_box b)
{
  return ct_box_iou (a, b);
}

float
box_centre_error (ct_box a, ct_box b)
{
  return hypotf (a.x + a.w / 2 - b.x - b.w / 2, a.y + a.h / 2 - b.y - b.h / 2);
}

int
ct_box_inside_any (const ct_box *boxes, int n, float x, float y)
{
  for (int i = 0; i < n; i++)
    if (x >= boxes[i].x && y >= boxes[i].y && x <= boxes[i].x + boxes[i].w
        && y <= boxes[i].y + boxes[i].h)
      return 1;
  return 0;
}

int
scene_n_objects (const scene *s)
{
  return s->n_obj;
}

int
scene_run (scene *s, const ct_params *p, uint64_t seed, int n_frames,
    scene_result *out, double *klt_ms, double *filter_ms)
{
  ct_rng rng;
  ct_rng_seed (&rng, seed);
  ct_tracker *t = NULL;
  ct_error err;
  if (ct_tracker_new (p, &rng, &t, &err) != CT_OK) {
    fprintf (stderr, "scene_run: %s\n", err.message);
    return -1;
  }
  double sum_klt = 0, sum_filter = 0;
  double sums[MAX_OBJECTS] = { 0 };
  for (int i = 0; i < s->n_obj; i++) {
    ct_box b = scene_truth (s, i, 0);
    memset (&out[i], 0, sizeof out[i]);
    out[i].dropped_at = out[i].first_lost = -1;
    if (ct_tracker_add_target (t, &b, 0, &out[i].id, &err) != CT_OK) {
      fprintf (stderr, "scene_run: %s\n", err.message);
      ct_tracker_free (t);
      return -1;
    }
  }
  for (int f = 0; f < n_frames; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    if (ct_tracker_process (t, &fr, &g, &err) != CT_OK) {
      fprintf (stderr, "scene_run: frame %d: %s\n", f, err.message);
      ct_tracker_free (t);
      return -1;
    }
    ct_timing tm = ct_tracker_get_timing (t);
    sum_klt += tm.klt_ms;
    sum_filter += tm.filter_ms;
    int n_tracks, n_dropped;
    const ct_track *tr = ct_tracker_get_tracks (t, &n_tracks);
    const uint32_t *dropped = ct_tracker_get_dropped (t, &n_dropped);
    for (int i = 0; i < s->n_obj; i++) {
      ct_box truth = scene_truth (s, i, f);
      float nearest = INFINITY;
      uint32_t nearest_id = 0;
      for (int k = 0; k < n_tracks; k++) {
        float e = box_centre_error (tr[k].box, truth);
        if (e < nearest) {
          nearest = e;
          nearest_id = tr[k].id;
        }
        if (tr[k].id != out[i].id)
          continue;
        out[i].frames_listed++;
        sums[i] += e;
        out[i].final_error = e;
        out[i].final_iou = box_iou (tr[k].box, truth);
        out[i].final_state = tr[k].state;
        if (tr[k].state == CT_TRACK_LOST && out[i].first_lost < 0)
          out[i].first_lost = f;
      }
      if (nearest_id != 0 && nearest_id != out[i].id && nearest < 20.0f)
        out[i].id_switches++;
      for (int k = 0; k < n_dropped; k++)
        if (dropped[k] == out[i].id)
          out[i].dropped_at = f;
    }
  }
  for (int i = 0; i < s->n_obj; i++)
    out[i].mean_error = out[i].frames_listed > 0
        ? sums[i] / out[i].frames_listed : INFINITY;
  if (klt_ms != NULL)
    *klt_ms = sum_klt;
  if (filter_ms != NULL)
    *filter_ms = sum_filter;
  ct_tracker_free (t);
  return 0;
}

scene *
scene_single (float vx, float vy, float scale_rate, float rot_rate,
    float shake)
{
  scene *s = scene_new (352, 288, 7);
  scene_object o = { 90, 140, vx, vy, 60, 50, scale_rate, rot_rate, 11 };
  if (scale_rate != 1.0f || rot_rate != 0.0f) {
    o.x0 = 176;
    o.y0 = 144;
  }
  scene_add_object (s, &o);
  scene_set_shake (s, shake);
  return s;
}

scene *
scene_crossing (void)
{
  scene_object o[2] = {
    { 76, 130, 1.5f, 0.0f, 60, 50, 1.0f, 0.0f, 21 },
    { 276, 155, -1.5f, 0.0f, 60, 50, 1.0f, 0.0f, 22 } };
  return scene_of (352, 288, 9, o, 2);
}
