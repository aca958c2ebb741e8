/* Eq. 9 for every particle of a target at once: each corner's patch is read
 * once for each cell (CT_CELLS_PER_PX) its particles land in,
 * not once for each particle. A corner's particles crowd a few pixels, and
 * eq. 3 over a patch is most of a particle's cost. */
#include "ct-private.h"

#include <math.h>
#include <stdlib.h>

/* Past this (in cells), a patch lies wholly outside any frame the tracker
 * takes, and every such centre (a NaN's too) shares one cell that weighs
 * 0. */
#define CELL_FAR 1.0e6f

static int
cell_coordinate (float v)
{
  float r = floorf (v * CT_CELLS_PER_PX + 0.5f);
  return r > -CELL_FAR && r < CELL_FAR ? (int) r : (int) -CELL_FAR;
}

bool
ct_colour_cells_alloc (ct_colour_cells *c, int n_particles, int n_corners)
{
  size_t cap = 1, np = (size_t) n_particles;
  while (cap < 2 * np)
    cap *= 2;
  /* One block, its arrays in order of alignment: doubles, the keys, the
   * centres' floats, ints, then the marks. */
  size_t doubles = 2 * np * sizeof (double), keys = cap * sizeof (uint64_t);
  size_t centres = np * sizeof (ct_pt), ints = (3 * np + cap) * sizeof (int);
  uint8_t *at = c->block = malloc (doubles + keys + centres + ints
      + np * (size_t) n_corners * sizeof (bool));
  if (at == NULL)
    return false;
  c->colour = (double *) at;
  c->coef = c->colour + np;
  c->keys = (uint64_t *) (at + doubles);
  c->centres = (ct_pt *) (at + doubles + keys);
  c->n_visible = (int *) (at + doubles + keys + centres);
  c->slots = c->n_visible + np;
  c->cell_of = c->slots + np;
  c->cell_of_slot = c->cell_of + np;
  c->visible = (bool *) (at + doubles + keys + centres + ints);
  c->mask = (int) cap - 1;
  for (size_t s = 0; s < cap; s++)
    c->keys[s] = CT_CELL_EMPTY;
  return true;
}

void
ct_colour_cells_release (ct_colour_cells *c)
{
  free (c->block);
  c->block = NULL;
}

/* The cell (x, y), in cells: its index into c->centres, added there if
 * new. */
static int
cell_at (ct_colour_cells *c, int x, int y, int *n_cells)
{
  uint64_t key = (uint64_t) (uint32_t) x << 32 | (uint32_t) y;
  uint32_t s = ((uint32_t) x * 0x9E3779B1u ^ (uint32_t) y * 0x85EBCA77u)
      & (uint32_t) c->mask;
  while (c->keys[s] != key) {
    if (c->keys[s] == CT_CELL_EMPTY) {
      int k = (*n_cells)++;
      c->keys[s] = key;
      c->cell_of_slot[s] = k;
      c->slots[k] = s;
      c->centres[k].x = (float) x / CT_CELLS_PER_PX;
      c->centres[k].y = (float) y / CT_CELLS_PER_PX;
      return k;
    }
    s = (s + 1) & (uint32_t) c->mask;
  }
  return c->cell_of_slot[s];
}

void
ct_particles_colour (const ct_binmap *map, const ct_pt *particles, int np,
    int n, float h, const float *sqrt_refs, ct_colour_cells *c,
    ct_hist_scratch *scratch)
{
  const bool *visible = c->visible;
  double *colour = c->colour;
  int *n_visible = c->n_visible;
  for (int m = 0; m < np; m++) {
    colour[m] = 0.0;
    n_visible[m] = 0;
  }
  for (int i = 0; i < n; i++) {
    int n_cells = 0;
    for (int m = 0; m < np; m++) {
      size_t mi = (size_t) m * n + i;
      if (visible[mi])
        c->cell_of[m] = cell_at (c, cell_coordinate (particles[mi].x),
            cell_coordinate (particles[mi].y), &n_cells);
    }
    ct_patch_coefficients (map, c->centres, n_cells, h,
        sqrt_refs + (size_t) i * CT_HIST_BINS, scratch, c->coef);
    for (int k = 0; k < n_cells; k++)
      c->keys[c->slots[k]] = CT_CELL_EMPTY;
    /* Each particle's sum in the corners' order, as ct_colour_likelihood
     * adds one particle's. */
    for (int m = 0; m < np; m++)
      if (visible[(size_t) m * n + i]) {
        colour[m] += c->coef[c->cell_of[m]];
        n_visible[m]++;
      }
  }
  for (int m = 0; m < np; m++)
    if (n_visible[m] > 0)
      colour[m] /= n_visible[m];
}
