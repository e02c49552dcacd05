/*
 * test_splitmix64.c - the shared splitmix64 against published values: the
 * Rosetta Code task "Pseudo-random numbers/Splitmix64" (seed 1234567, first
 * five outputs; seed 987654321, 100000 doubles counted in five buckets),
 * checked there against Vigna's reference splitmix64.c.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>

#include <cmocka.h>

#include "common/splitmix64.h"

static void test_first_outputs_of_seed_1234567(void **state)
{
	uint64_t s = 1234567;

	(void)state;
	assert_true(splitmix64_next(&s) == UINT64_C(6457827717110365317));
	assert_true(splitmix64_next(&s) == UINT64_C(3203168211198807973));
	assert_true(splitmix64_next(&s) == UINT64_C(9817491932198370423));
	assert_true(splitmix64_next(&s) == UINT64_C(4593380528125082431));
	assert_true(splitmix64_next(&s) == UINT64_C(16408922859458223821));
}

/* The state advances by the golden-ratio increment, output or not. */
static void test_state_steps_by_golden_ratio(void **state)
{
	uint64_t s = 1234567;

	(void)state;
	(void)splitmix64_next(&s);
	assert_true(s == UINT64_C(1234567) + UINT64_C(0x9e3779b97f4a7c15));
	assert_true(splitmix64_mix(s) == UINT64_C(6457827717110365317));
}

static void test_unit_buckets_of_seed_987654321(void **state)
{
	static const int expected[5] = { 20027, 19892, 20073, 19978, 20030 };
	int count[5] = { 0 };
	uint64_t s = 987654321;
	int i;

	(void)state;
	for (i = 0; i < 100000; i++) {
		double u = splitmix64_unit(splitmix64_next(&s));

		assert_true(u >= 0.0 && u < 1.0);
		count[(int)(u * 5.0)]++;
	}
	for (i = 0; i < 5; i++)
		assert_int_equal(count[i], expected[i]);
}

/* The top 53 bits, exactly: all ones is the largest double below 1. */
static void test_unit_ends(void **state)
{
	(void)state;
	assert_true(splitmix64_unit(0) == 0.0);
	assert_true(splitmix64_unit(UINT64_MAX) == 1.0 - 0x1.0p-53);
	assert_true(splitmix64_unit(UINT64_C(1) << 63) == 0.5);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_first_outputs_of_seed_1234567),
		cmocka_unit_test(test_state_steps_by_golden_ratio),
		cmocka_unit_test(test_unit_buckets_of_seed_987654321),
		cmocka_unit_test(test_unit_ends),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
