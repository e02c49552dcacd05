/*
 * rng.c - the sensors' noise: splitmix64 for uniform bits, Box-Muller for
 * Gaussians. Pure functions of the state, so a seed fixes every number.
 */
#include <math.h>

#include "common/splitmix64.h"
#include "world.h"

void world_rng_seed(struct world_rng *rng, uint64_t seed)
{
	rng->state = seed;
}

double world_rng_uniform(struct world_rng *rng)
{
	return splitmix64_unit(splitmix64_next(&rng->state));
}

double world_rng_gaussian(struct world_rng *rng)
{
	/* 1 - u lies in (0, 1], so the logarithm is finite; the second
	 * Box-Muller value is dropped to keep the state a single word */
	double u1 = 1.0 - world_rng_uniform(rng);
	double u2 = world_rng_uniform(rng);

	return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}
