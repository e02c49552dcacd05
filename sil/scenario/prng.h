/*
 * prng.h - the small deterministic generator behind robot placement and
 * fault draws (internal to sil/scenario): sil/common/splitmix64.h. Same
 * seed, same stream, on every machine: integer arithmetic only, and doubles
 * made from 53 exact bits.
 */
#ifndef SIL_SCENARIO_PRNG_H
#define SIL_SCENARIO_PRNG_H

#include <stdint.h>

#include "common/splitmix64.h"

struct scenario_prng {
	uint64_t state;
};

static inline uint64_t scenario_prng_next(struct scenario_prng *p)
{
	return splitmix64_next(&p->state);
}

/* Uniform in [lo, hi). */
static inline double scenario_prng_uniform(struct scenario_prng *p, double lo,
					   double hi)
{
	double unit = splitmix64_unit(scenario_prng_next(p));

	return lo + (hi - lo) * unit;
}

#endif /* SIL_SCENARIO_PRNG_H */
