/*
 * prng.h - splitmix64, the small deterministic generator behind robot
 * placement (internal to sil/scenario). Same seed, same stream, on every
 * machine: integer arithmetic only, and doubles made from 53 exact bits.
 */
#ifndef SIL_SCENARIO_PRNG_H
#define SIL_SCENARIO_PRNG_H

#include <stdint.h>

struct scenario_prng {
	uint64_t state;
};

static inline uint64_t scenario_prng_next(struct scenario_prng *p)
{
	uint64_t z;

	p->state += UINT64_C(0x9e3779b97f4a7c15);
	z = p->state;
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* Uniform in [lo, hi). */
static inline double scenario_prng_uniform(struct scenario_prng *p, double lo,
					   double hi)
{
	double unit = (double)(scenario_prng_next(p) >> 11) * 0x1.0p-53;

	return lo + (hi - lo) * unit;
}

#endif /* SIL_SCENARIO_PRNG_H */
