/* Optimal assignment (the Hungarian method, Kuhn 1955, in the O(n^3) form
 * with potentials), for matching detections to tracks. */
#ifndef CT_ASSIGN_H
#define CT_ASSIGN_H

#include <stdbool.h>

/* Scratch for matrices up to n x n. */
typedef struct {
  int n;
  double *u, *v, *minv;
  int *p, *way;
  char *used;
} ct_assign_scratch;

/* false when out of memory. */
bool ct_assign_scratch_alloc (ct_assign_scratch *s, int n);
void ct_assign_scratch_release (ct_assign_scratch *s);

/* Assigns each of the rows of the rows x cols matrix cost (row-major,
 * rows <= cols <= s->n) a distinct column minimising the total cost; row r
 * gets column out[r]. */
void ct_assign (const double *cost, int rows, int cols,
    ct_assign_scratch *s, int *out);

#endif
