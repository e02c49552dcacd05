/*
 * fw_rng.c - per-robot xorshift32 (Marsaglia 2003): tiny, no global state.
 */
#include "fw_params.h"

void fw_rng_seed(struct fw_rng *rng, uint32_t seed)
{
	/* Scramble so neighbouring seeds diverge at once; never zero. */
	uint32_t s = seed * 2654435761u + 0x9e3779b9u;

	s ^= s >> 16;
	rng->state = s ? s : 0x6d2b79f5u;
}

uint32_t fw_rng_next(struct fw_rng *rng)
{
	uint32_t x = rng->state;

	x ^= x << 13;
	x ^= x >> 17;
	x ^= x << 5;
	rng->state = x;
	return x;
}

float fw_rng_range(struct fw_rng *rng, float lo, float hi)
{
	/* 24 random bits: exact in a float, so the result stays below hi. */
	float u = (float)(fw_rng_next(rng) >> 8) / 16777216.0f;

	return lo + (hi - lo) * u;
}

int8_t fw_rng_sign(struct fw_rng *rng)
{
	return (fw_rng_next(rng) & 1u) ? 1 : -1;
}
