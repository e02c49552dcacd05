/*
 * splitmix64.h - the simulator's one splitmix64 (Steele, Lea and Flood,
 * "Fast splittable pseudorandom number generators", OOPSLA 2014; the
 * constants of Vigna's public-domain splitmix64.c). Used for sensor noise
 * (sil/world), robot placement and fault draws (sil/scenario) and the
 * robots' seeds (sil/run). Header only, so every part can use it without
 * a new library; integer arithmetic only, so one seed gives one stream on
 * every machine.
 */
#ifndef SIL_COMMON_SPLITMIX64_H
#define SIL_COMMON_SPLITMIX64_H

#include <stdint.h>

/*
 * splitmix64_mix - splitmix64's output function: a bijective mix of z.
 * Pure; no state, cannot fail.
 */
static inline uint64_t splitmix64_mix(uint64_t z)
{
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/*
 * splitmix64_next - advance *state by the golden-ratio increment and return
 * the next 64 uniform bits. The caller owns *state (any value is a valid
 * seed; the period is 2^64). Cannot fail.
 */
static inline uint64_t splitmix64_next(uint64_t *state)
{
	*state += UINT64_C(0x9e3779b97f4a7c15);
	return splitmix64_mix(*state);
}

/*
 * splitmix64_unit - a double in [0, 1) from the top 53 bits of bits, which
 * fill a double's mantissa exactly (no rounding, same on every machine).
 */
static inline double splitmix64_unit(uint64_t bits)
{
	return (double)(bits >> 11) * 0x1.0p-53;
}

#endif /* SIL_COMMON_SPLITMIX64_H */
