/* A sort for the core's small arrays (a target's corners, the tracks): in
 * place and without allocation, which qsort does not promise, so that a
 * frame allocates nothing. Internal. */
#ifndef CT_SORT_H
#define CT_SORT_H

#include <stdbool.h>
#include <stddef.h>

/* Stable insertion sort of n elements of size bytes by less (a, b). */
void ct_sort (void *base, size_t n, size_t size,
    bool (*less) (const void *a, const void *b));

#endif
