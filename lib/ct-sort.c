/* Insertion sort by adjacent swaps: stable, allocation-free, and quadratic,
 * which the core's arrays (at most a few hundred elements) afford. */
#include "ct-sort.h"

static void
swap_bytes (unsigned char *a, unsigned char *b, size_t size)
{
  for (size_t k = 0; k < size; k++) {
    unsigned char t = a[k];
    a[k] = b[k];
    b[k] = t;
  }
}

void
ct_sort (void *base, size_t n, size_t size,
    bool (*less) (const void *a, const void *b))
{
  unsigned char *a = base;
  for (size_t i = 1; i < n; i++)
    for (size_t j = i; j > 0 && less (a + j * size, a + (j - 1) * size); j--)
      swap_bytes (a + j * size, a + (j - 1) * size, size);
}
