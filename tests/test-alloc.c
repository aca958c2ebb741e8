/* No heap allocation of our own per frame in steady state: the core and the
 * KLT shim are linked with malloc, calloc, realloc and operator new wrapped,
 * and the wrappers count while a frame is processed. OpenCV's own
 * allocations happen inside its shared libraries and are not ours. */
#include <stddef.h>

#include "ct-check.h"
#include "scene.h"

static int counting, count;

void *__real_malloc (size_t n);
void *__real_calloc (size_t n, size_t m);
void *__real_realloc (void *p, size_t n);
void *__real__Znwm (size_t n);
void *__wrap_malloc (size_t n);
void *__wrap_calloc (size_t n, size_t m);
void *__wrap_realloc (void *p, size_t n);
void *__wrap__Znwm (size_t n);

void *
__wrap_malloc (size_t n)
{
  count += counting;
  return __real_malloc (n);
}

void *
__wrap_calloc (size_t n, size_t m)
{
  count += counting;
  return __real_calloc (n, m);
}

void *
__wrap_realloc (void *p, size_t n)
{
  count += counting;
  return __real_realloc (p, n);
}

void *
__wrap__Znwm (size_t n)
{
  count += counting;
  return __real__Znwm (n);
}

START_TEST (test_steady_state_allocates_nothing)
{
  scene_object o[2] = {
    { 90, 140, 1.5f, 0.3f, 60, 50, 1.0f, 0.0f, 11 },
    { 250, 120, -1.0f, 0.5f, 50, 40, 1.0f, 0.0f, 12 } };
  scene *s = scene_of (352, 288, 5, o, 2);
  ct_params p;
  ct_params_init (&p);
  ct_rng rng;
  ct_rng_seed (&rng, 1);
  ct_tracker *t;
  counting = 1;
  ck_assert_int_eq (ct_tracker_new (&p, &rng, &t, NULL), CT_OK);
  counting = 0;
  /* The wrappers see what the tracker allocates: this test can fail. */
  ck_assert_int_gt (count, 0);
  for (int i = 0; i < 2; i++) {
    ct_box box = scene_truth (s, i, 0);
    ck_assert_int_eq (ct_tracker_add_target (t, &box, 0, NULL, NULL), CT_OK);
  }
  int steady = 0;
  for (int f = 0; f < 60; f++) {
    scene_render (s, f);
    ct_frame fr = scene_frame (s);
    ct_gray_view g = scene_gray (s);
    count = 0;
    counting = f >= 10;
    ct_status st = ct_tracker_process (t, &fr, &g, NULL);
    counting = 0;
    /* Asserting allocates inside Check: only after counting stops. */
    ck_assert_int_eq (st, CT_OK);
    steady += count;
  }
  ck_assert_int_eq (steady, 0);
  int n;
  ct_tracker_get_tracks (t, &n);
  ck_assert_int_eq (n, 2);
  ct_tracker_free (t);
  scene_free (s);
}
END_TEST

static Suite *
alloc_suite (void)
{
  Suite *s = suite_create ("alloc");
  TCase *tc = tcase_create ("steady");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, test_steady_state_allocates_nothing);
  suite_add_tcase (s, tc);
  return s;
}

CT_CHECK_MAIN (alloc_suite)
