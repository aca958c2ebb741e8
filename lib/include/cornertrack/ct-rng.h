/* cornertrack: the caller-owned random number generator.
 *
 * Every random draw of the tracker goes through one of these, so that the same
 * seed on the same frames gives the same tracks. The generator is
 * xoshiro256** seeded through splitmix64; the struct is public so that it can
 * live on the caller's stack. It is not thread-safe: one per thread. */
#ifndef CT_RNG_H
#define CT_RNG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint64_t s[4];
  double spare;   /* second Gaussian of the last polar-method pair */
  int has_spare;
} ct_rng;

void ct_rng_seed (ct_rng *rng, uint64_t seed);
uint64_t ct_rng_next (ct_rng *rng);
/* Uniform in [0, 1), 53 random bits. */
double ct_rng_uniform (ct_rng *rng);
/* Uniform integer in [0, n); n > 0. Unbiased (rejection). */
uint32_t ct_rng_below (ct_rng *rng, uint32_t n);
/* Standard normal, Marsaglia's polar method. */
double ct_rng_gaussian (ct_rng *rng);
/* Seeds rng with stream `stream` of `key`: distinct streams of one key are
 * as independent as distinct seeds, whatever order they are drawn in. */
void ct_rng_derive (ct_rng *rng, uint64_t key, uint64_t stream);

#ifdef __cplusplus
}
#endif
#endif
