/*
 * test_scenario_faults.c - the faults section: what a good one reads as,
 * each class of bad one (line, column, wording), --robots against the
 * faults, and the random deaths' schedule: deterministic per seed, distinct
 * robots, times inside the window.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario/scenario.h"
#include "scenario_fixture.h"

/* A valid scenario of 4 robots, one section per line (lines 1-4); the
 * faults start at line 5, their items at line 6. */
#define BASE \
	"arena: {width: 4, height: 4}\n" \
	"home: {position: [0.5, 0.5]}\n" \
	"object: {position: [3, 3]}\n" \
	"robots: {count: 4, start_area: {min: [1, 1], max: [2, 2]}}\n" \
	"faults:\n"

static void expect_error(const char *name, const char *faults, int line,
			 int column, const char *needle)
{
	char text[2048];

	snprintf(text, sizeof(text), "%s%s", BASE, faults);
	fixture_expect_error(name, text, line, column, needle);
}

static void test_every_kind_reads(void **state)
{
	struct scenario *sc = fixture_load(
		"faults_ok", BASE
		"  - {kind: death, robot: 1, at: 12.5}\n"
		"  - {kind: ir_stuck, robot: 2, channel: 3, value: 3000, "
		"from: 5, until: 9}\n"
		"  - {kind: sonar_silent, robot: 0}\n"
		"  - {kind: sonar_silent, robot: 0, channel: 2}\n"
		"  - {kind: camera_dark, robot: 3, from: 60}\n"
		"  - {kind: wheel_slip, robot: 0, wheel: right, factor: 0.25}\n"
		"  - {kind: random_deaths, count: 2, between: [100, 200]}\n");
	const struct scenario_fault *f;

	(void)state;
	assert_int_equal(sc->faults.count, 6);
	f = sc->faults.list;
	assert_int_equal(f[0].kind, SCENARIO_FAULT_DEATH);
	assert_int_equal(f[0].robot, 1);
	assert_true(f[0].from_s == 12.5);
	assert_true(isinf(f[0].until_s));
	assert_int_equal(f[0].src.line, 6);
	assert_int_equal(f[0].src.column, 5);
	assert_int_equal(f[1].kind, SCENARIO_FAULT_IR_STUCK);
	assert_int_equal(f[1].channel, 3);
	assert_true(f[1].value == 3000.0);
	assert_true(f[1].from_s == 5.0 && f[1].until_s == 9.0);
	assert_int_equal(f[2].kind, SCENARIO_FAULT_SONAR_SILENT);
	assert_int_equal(f[2].channel, SCENARIO_FAULT_ALL_CHANNELS);
	assert_true(f[2].from_s == 0.0 && isinf(f[2].until_s));
	assert_int_equal(f[3].channel, 2);
	assert_int_equal(f[4].kind, SCENARIO_FAULT_CAMERA_DARK);
	assert_true(f[4].from_s == 60.0);
	assert_int_equal(f[5].kind, SCENARIO_FAULT_WHEEL_SLIP);
	assert_int_equal(f[5].channel, SCENARIO_FAULT_WHEEL_RIGHT);
	assert_true(f[5].value == 0.25);
	assert_int_equal(sc->faults.random_deaths, 2);
	assert_true(sc->faults.random_from_s == 100.0);
	assert_true(sc->faults.random_until_s == 200.0);
	assert_int_equal(sc->faults.random_src.line, 12);
	scenario_free(sc);
}

static void test_unknown_kind(void **state)
{
	(void)state;
	expect_error("f_kind", "  - {kind: explode, robot: 0}\n", 6, 12,
		     "faults[0].kind must be one of death, ir_stuck, "
		     "sonar_silent, camera_dark, wheel_slip, random_deaths");
}

static void test_missing_kind(void **state)
{
	(void)state;
	expect_error("f_nokind", "  - {robot: 0, at: 3}\n", 6, 5,
		     "faults[0]: missing required key 'kind'");
}

static void test_key_of_another_kind(void **state)
{
	(void)state;
	expect_error("f_other",
		     "  - {kind: death, robot: 0, at: 3, "
		     "value: 7}\n",
		     6, 36,
		     "faults[0]: 'value' does not apply to a death fault "
		     "(its keys: kind, robot, at)");
}

static void test_missing_required_key(void **state)
{
	(void)state;
	expect_error("f_req",
		     "  - {kind: death, robot: 0}\n"
		     "  - {kind: ir_stuck, robot: 0, value: 4}\n",
		     6, 5, "faults[0]: missing required key 'at'");
	expect_error("f_req2", "  - {kind: ir_stuck, robot: 0, value: 4}\n", 6,
		     5, "faults[0]: missing required key 'channel'");
}

static void test_unknown_key(void **state)
{
	(void)state;
	expect_error("f_unknown", "  - {kind: death, robot: 0, att: 3}\n", 6,
		     29, "unknown key 'att' in faults[0] (did you mean 'at'?)");
}

static void test_values_out_of_range(void **state)
{
	(void)state;
	expect_error("f_chan",
		     "  - {kind: ir_stuck, robot: 0, channel: 9, "
		     "value: 4}\n",
		     6, 41, "faults[0].channel must be >= 0 and <= 8, not 9");
	expect_error("f_value",
		     "  - {kind: ir_stuck, robot: 0, channel: 1, "
		     "value: 5000}\n",
		     6, 51,
		     "faults[0].value must be >= 0 and <= 4095, not 5000");
	expect_error("f_sonar",
		     "  - {kind: sonar_silent, robot: 0, "
		     "channel: 5}\n",
		     6, 45, "faults[0].channel must be >= 0 and <= 4, not 5");
	expect_error("f_factor",
		     "  - {kind: wheel_slip, robot: 0, wheel: "
		     "left, factor: -0.5}\n",
		     6, 55,
		     "faults[0].factor must be >= 0 and <= 10, not -0.5");
	expect_error("f_wheel",
		     "  - {kind: wheel_slip, robot: 0, wheel: "
		     "middle, factor: 0.5}\n",
		     6, 41, "faults[0].wheel must be left or right");
	expect_error("f_at", "  - {kind: death, robot: 0, at: -1}\n", 6, 33,
		     "faults[0].at must be >= 0 and <= 10000000 s, not -1");
}

static void test_window_backwards(void **state)
{
	(void)state;
	expect_error("f_window",
		     "  - {kind: camera_dark, robot: 0, from: 10, "
		     "until: 5}\n",
		     6, 52,
		     "faults[0].until (5 s) must be later than from (10 s)");
}

static void test_robot_beyond_count(void **state)
{
	(void)state;
	expect_error("f_robot",
		     "  - {kind: death, robot: 0, at: 1}\n"
		     "  - {kind: camera_dark, robot: 4}\n",
		     7, 5,
		     "faults[1]: robot 4 does not exist: the run has 4 robots "
		     "(0 to 3)");
}

static void test_random_deaths_errors(void **state)
{
	(void)state;
	expect_error("f_rcount",
		     "  - {kind: random_deaths, count: 5, "
		     "between: [1, 2]}\n",
		     6, 5,
		     "faults: 5 random deaths, but the run has only 4 robots");
	expect_error("f_rwin",
		     "  - {kind: random_deaths, count: 1, "
		     "between: [20, 10]}\n",
		     6, 46,
		     "faults[0].between must be [a, b] with 0 <= a <= b");
	expect_error("f_rtwice",
		     "  - {kind: random_deaths, count: 1, "
		     "between: [1, 2]}\n"
		     "  - {kind: random_deaths, count: 1, between: [3, 4]}\n",
		     7, 5,
		     "faults[1]: a second random_deaths item (the first "
		     "is at line 6)");
	expect_error("f_rrobot",
		     "  - {kind: random_deaths, robot: 1, "
		     "count: 1, between: [1, 2]}\n",
		     6, 27, "'robot' does not apply to a random_deaths fault");
}

static void test_not_a_list(void **state)
{
	(void)state;
	expect_error("f_map", "  kind: death\n", 6, 3,
		     "faults: expected a list");
}

/* --robots fewer than a fault needs: refused at the fault, count kept. */
static void test_fewer_robots_than_the_faults_need(void **state)
{
	struct scenario *sc =
		fixture_load("f_fewer",
			     BASE "  - {kind: death, robot: 3, at: 1}\n");
	struct scenario_error err;

	(void)state;
	assert_int_equal(scenario_set_robot_count(sc, 3, &err), -1);
	assert_int_equal(err.line, 6);
	assert_non_null(strstr(err.message, "robot 3 does not exist: the run "
					    "has 3 robots"));
	assert_int_equal(sc->robots.count, 4);
	assert_int_equal(scenario_set_robot_count(sc, 8, &err), 0);
	scenario_free(sc);
}

static struct scenario *random_scenario(void)
{
	return fixture_load(
		"f_random", BASE
		"  - {kind: camera_dark, robot: 0, from: 1, until: 2}\n"
		"  - {kind: random_deaths, count: 3, between: [100, 200]}\n");
}

static void test_random_deaths_schedule(void **state)
{
	struct scenario *sc = random_scenario();
	struct scenario_fault *a, *b;
	size_t na, nb, i, j;

	(void)state;
	assert_int_equal(scenario_fault_schedule(sc, 7, &a, &na), 0);
	assert_int_equal(na, 4);
	/* The explicit fault first, as written. */
	assert_int_equal(a[0].kind, SCENARIO_FAULT_CAMERA_DARK);
	for (i = 1; i < na; i++) {
		assert_int_equal(a[i].kind, SCENARIO_FAULT_DEATH);
		assert_true(a[i].robot < 4);
		assert_true(a[i].from_s >= 100.0 && a[i].from_s <= 200.0);
		assert_true(isinf(a[i].until_s));
		assert_int_equal(a[i].src.line, 7);
		for (j = 1; j < i; j++)
			assert_int_not_equal(a[i].robot, a[j].robot);
	}
	/* Same seed: the same schedule, bit for bit. */
	assert_int_equal(scenario_fault_schedule(sc, 7, &b, &nb), 0);
	assert_int_equal(nb, na);
	assert_memory_equal(a, b, na * sizeof(*a));
	free(b);
	/* Another seed: other times (the robots may repeat). */
	assert_int_equal(scenario_fault_schedule(sc, 8, &b, &nb), 0);
	assert_true(a[1].from_s != b[1].from_s);
	free(a);
	free(b);
	scenario_free(sc);
}

/* Every robot dies once when all die: a permutation, over many seeds. */
static void test_all_robots_die_once(void **state)
{
	struct scenario *sc = fixture_load(
		"f_all",
		BASE "  - {kind: random_deaths, count: 4, between: [0, 0]}\n");
	struct scenario_fault *f;
	size_t n, i;
	uint32_t seed;

	(void)state;
	for (seed = 0; seed < 50; seed++) {
		int seen[4] = { 0, 0, 0, 0 };

		assert_int_equal(scenario_fault_schedule(sc, seed, &f, &n), 0);
		assert_int_equal(n, 4);
		for (i = 0; i < n; i++) {
			seen[f[i].robot]++;
			assert_true(f[i].from_s == 0.0);
		}
		assert_memory_equal(seen, ((int[]){ 1, 1, 1, 1 }),
				    sizeof(seen));
		free(f);
	}
	scenario_free(sc);
}

static void test_no_faults_no_schedule(void **state)
{
	struct scenario *sc = fixture_load(
		"f_none",
		"arena: {width: 4, height: 4}\n"
		"home: {position: [0.5, 0.5]}\n"
		"object: {position: [3, 3]}\n"
		"robots: {count: 4, start_area: {min: [1, 1], max: [2, 2]}}\n");
	struct scenario_fault *f = (struct scenario_fault *)sc;
	size_t n = 99;

	(void)state;
	assert_int_equal(scenario_fault_schedule(sc, 1, &f, &n), 0);
	assert_int_equal(n, 0);
	assert_null(f);
	scenario_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_kind_reads),
		cmocka_unit_test(test_unknown_kind),
		cmocka_unit_test(test_missing_kind),
		cmocka_unit_test(test_key_of_another_kind),
		cmocka_unit_test(test_missing_required_key),
		cmocka_unit_test(test_unknown_key),
		cmocka_unit_test(test_values_out_of_range),
		cmocka_unit_test(test_window_backwards),
		cmocka_unit_test(test_robot_beyond_count),
		cmocka_unit_test(test_random_deaths_errors),
		cmocka_unit_test(test_not_a_list),
		cmocka_unit_test(test_fewer_robots_than_the_faults_need),
		cmocka_unit_test(test_random_deaths_schedule),
		cmocka_unit_test(test_all_robots_die_once),
		cmocka_unit_test(test_no_faults_no_schedule),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
