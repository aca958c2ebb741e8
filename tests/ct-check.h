/* The main() every Check test program shares. */
#ifndef CT_CHECK_H
#define CT_CHECK_H

#include <check.h>
#include <stdio.h>

#define CT_CHECK_MAIN(make_suite)                                   \
  int                                                               \
  main (void)                                                       \
  {                                                                 \
    setvbuf (stdout, NULL, _IONBF, 0);                              \
    SRunner *sr = srunner_create (make_suite ());                   \
    srunner_run_all (sr, CK_NORMAL);                                \
    int failed = srunner_ntests_failed (sr);                        \
    srunner_free (sr);                                              \
    return failed == 0 ? 0 : 1;                                     \
  }

/* qsort's comparison of floats, for tests that check an order. */
static inline int
ct_check_cmp_float (const void *a, const void *b)
{
  float x = *(const float *) a, y = *(const float *) b;
  return (x > y) - (x < y);
}

#endif
