/* xoshiro256** with splitmix64 seeding, and the uniform, bounded and
 * Gaussian draws the tracker makes from it. */
#include "ct-rng.h"

#include <math.h>

static uint64_t
rotl (uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}

/* splitmix64's output function: a bijection that scatters nearby inputs. */
static uint64_t
mix (uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

void
ct_rng_seed (ct_rng *rng, uint64_t seed)
{
  uint64_t z = seed;
  for (int i = 0; i < 4; i++) {
    z += 0x9e3779b97f4a7c15ULL;
    rng->s[i] = mix (z);
  }
  rng->spare = 0.0;
  rng->has_spare = 0;
}

void
ct_rng_derive (ct_rng *rng, uint64_t key, uint64_t stream)
{
  /* Hashing the stream first keeps two streams' seeds from differing by a
   * multiple of splitmix's increment, which would overlap their states. */
  ct_rng_seed (rng, key ^ mix (stream + 0x9e3779b97f4a7c15ULL));
}

uint64_t
ct_rng_next (ct_rng *rng)
{
  uint64_t *s = rng->s;
  uint64_t result = rotl (s[1] * 5, 7) * 9;
  uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl (s[3], 45);
  return result;
}

double
ct_rng_uniform (ct_rng *rng)
{
  return (double) (ct_rng_next (rng) >> 11) * 0x1.0p-53;
}

uint32_t
ct_rng_below (ct_rng *rng, uint32_t n)
{
  uint32_t limit = (uint32_t) (0x100000000ULL - (0x100000000ULL % n)) ;
  for (;;) {
    uint32_t r = (uint32_t) (ct_rng_next (rng) >> 32);
    if (limit == 0 || r < limit)
      return r % n;
  }
}

double
ct_rng_gaussian (ct_rng *rng)
{
  if (rng->has_spare) {
    rng->has_spare = 0;
    return rng->spare;
  }
  double u, v, s;
  do {
    u = 2.0 * ct_rng_uniform (rng) - 1.0;
    v = 2.0 * ct_rng_uniform (rng) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  double f = sqrt (-2.0 * log (s) / s);
  rng->spare = v * f;
  rng->has_spare = 1;
  return u * f;
}
