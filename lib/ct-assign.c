/* The Hungarian method with row and column potentials: each row is added in
 * turn and an augmenting path of reduced cost zero found by a Dijkstra-like
 * scan of the columns, O(rows^2 cols) in all. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "ct-assign.h"

bool
ct_assign_scratch_alloc (ct_assign_scratch *s, int n)
{
  size_t k = (size_t) n + 1;
  s->n = n;
  s->u = calloc (k, sizeof *s->u);
  s->v = calloc (k, sizeof *s->v);
  s->minv = calloc (k, sizeof *s->minv);
  s->p = calloc (k, sizeof *s->p);
  s->way = calloc (k, sizeof *s->way);
  s->used = calloc (k, sizeof *s->used);
  return s->u && s->v && s->minv && s->p && s->way && s->used;
}

void
ct_assign_scratch_release (ct_assign_scratch *s)
{
  free (s->u);
  free (s->v);
  free (s->minv);
  free (s->p);
  free (s->way);
  free (s->used);
  memset (s, 0, sizeof *s);
}

void
ct_assign (const double *cost, int rows, int cols, ct_assign_scratch *s,
    int *out)
{
  /* 1-based as in the method's usual statement; p[j] is column j's row,
   * column 0 the row being added. */
  double *u = s->u, *v = s->v, *minv = s->minv;
  int *p = s->p, *way = s->way;
  for (int j = 0; j <= cols; j++) {
    v[j] = 0.0;
    p[j] = 0;
  }
  for (int i = 0; i <= rows; i++)
    u[i] = 0.0;
  for (int i = 1; i <= rows; i++) {
    p[0] = i;
    int j0 = 0;
    for (int j = 0; j <= cols; j++) {
      minv[j] = INFINITY;
      s->used[j] = 0;
    }
    do {
      s->used[j0] = 1;
      int i0 = p[j0], j1 = 0;
      double delta = INFINITY;
      for (int j = 1; j <= cols; j++) {
        if (s->used[j])
          continue;
        double cur = cost[(size_t) (i0 - 1) * cols + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; j++) {
        if (s->used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= cols; j++)
    if (p[j] != 0)
      out[p[j] - 1] = j - 1;
}
