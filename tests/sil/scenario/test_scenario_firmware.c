/*
 * test_scenario_firmware.c - the firmware: section of a scenario, the
 * --preset and --set options on the same parameters, and the thesis
 * preset. Expected values and positions are written out here.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "scenario/scenario.h"
#include "scenario_fixture.h"

#define BASE \
	"arena: {width: 4, height: 4}\n" \
	"home: {position: [0.5, 0.5]}\n" \
	"object: {position: [3, 3]}\n" \
	"robots: {count: 2, start_area: {min: [1, 1], max: [2, 2]}}\n"

static void test_without_section_defaults(void **state)
{
	struct scenario *sc = fixture_load("fw_none", BASE);

	(void)state;
	assert_string_equal(sc->firmware.preset, "default");
	assert_int_equal(sc->firmware.params.cruise_pwm, 440);
	assert_int_equal(sc->firmware.params.abandon_on_any_robot, 0);
	assert_true(sc->firmware.params.guide_spacing_m == 5.5f);
	scenario_free(sc);
}

static void test_section_sets_fields(void **state)
{
	struct scenario *sc = fixture_load(
		"fw_fields", BASE
		"firmware:\n"
		"  abandon_on_any_robot: 1\n"
		"  guide_spacing_m: 3.0\n"
		"  cruise_pwm: 300\n"
		"  braitenberg_weights: [[1, 2], [3, 4], [5, 6], [7, 8],\n"
		"    [9, 10], [11, 12], [13, 14], [15, 16], [17, -18.5]]\n");

	(void)state;
	assert_int_equal(sc->firmware.params.abandon_on_any_robot, 1);
	assert_true(sc->firmware.params.guide_spacing_m == 3.0f);
	assert_int_equal(sc->firmware.params.cruise_pwm, 300);
	assert_true(sc->firmware.params.braitenberg_weights[0][0] == 1.0f);
	assert_true(sc->firmware.params.braitenberg_weights[0][1] == 2.0f);
	assert_true(sc->firmware.params.braitenberg_weights[8][1] == -18.5f);
	/* Untouched fields keep the defaults. */
	assert_int_equal(sc->firmware.params.push_pwm, 440);
	assert_string_equal(sc->firmware.preset, "default");
	scenario_free(sc);
}

static void test_thesis_preset(void **state)
{
	struct scenario *sc = fixture_load("fw_thesis",
					   BASE "firmware: {preset: thesis}\n");
	const struct fw_params *p = &sc->firmware.params;

	(void)state;
	assert_string_equal(sc->firmware.preset, "thesis");
	assert_int_equal(p->abandon_on_any_robot, 1);
	assert_true(p->corridor_centre_rad == 0.0f);
	assert_true(p->follow_share == 0.0f);
	assert_true(p->walk_room_bias == 0.0f);
	assert_true(p->search_timeout_s == 0.0f);
	assert_true(p->explore_goal_timeout_s == 0.0f);
	assert_int_equal(p->join_when_goal_near, 0);
	assert_true(p->guide_wall_clearance_m == 0.0f);
	/* Issue #10's additions are off, each as the thesis has it. */
	assert_int_equal(p->goal_beside_hidden, 0);
	assert_true(p->check_backoff_s == 0.0f);
	assert_int_equal(p->circle_to_goal, 0);
	assert_int_equal(p->face_first, 0);
	assert_true(p->search_turn_s == 0.0f);
	assert_true(p->abandon_wait_s == 0.0f);
	assert_int_equal(p->keep_goal, 0);
	assert_true(p->rest_s == 0.0f);
	assert_true(p->trail_repair_s == 0.0f);
	assert_true(p->push_wall_m == 0.0f);
	assert_true(p->seek_follow_share == 0.0f);
	assert_true(p->check_unsure_robot_m == 0.0f);
	assert_true(p->lead_s == 0.0f);
	assert_true(p->guide_stall_s == 0.0f);
	/* What the thesis gives no number for stays ours. */
	assert_int_equal(p->cruise_pwm, 440);
	assert_true(p->braitenberg_weights[2][0] == -70000.0f);
	scenario_free(sc);
}

static void test_preset_then_fields_in_any_order(void **state)
{
	struct scenario *sc = fixture_load("fw_order", BASE
					   "firmware:\n"
					   "  abandon_on_any_robot: 0\n"
					   "  preset: thesis\n");

	(void)state;
	/* The field wins over the preset, wherever the preset stands. */
	assert_int_equal(sc->firmware.params.abandon_on_any_robot, 0);
	assert_true(sc->firmware.params.follow_share == 0.0f);
	scenario_free(sc);
}

static void test_bad_sections(void **state)
{
	(void)state;
	fixture_expect_error("fw_unknown",
			     BASE "firmware:\n  guide_spacin: 2\n", 6, 3,
			     "unknown firmware parameter 'guide_spacin' (did you "
			     "mean 'guide_spacing_m'?)");
	fixture_expect_error("fw_quoted",
			     BASE "firmware:\n  guide_spacing_m: '3'\n", 6, 20,
			     "firmware.guide_spacing_m: expected a number");
	fixture_expect_error(
		"fw_fraction", BASE "firmware:\n  abandon_on_any_robot: 0.5\n",
		6, 25,
		"firmware.abandon_on_any_robot: expected a whole number");
	fixture_expect_error("fw_range", BASE "firmware:\n  cruise_pwm: 1001\n",
			     6, 15,
			     "firmware.cruise_pwm must be >= 0 and <= 1000, not "
			     "1001");
	fixture_expect_error("fw_switch",
			     BASE "firmware:\n  abandon_on_any_robot: 2\n", 6,
			     25, "must be >= 0 and <= 1");
	fixture_expect_error("fw_negative",
			     BASE "firmware:\n  guide_spacing_m: -1\n", 6, 20,
			     "firmware.guide_spacing_m must be > 0");
	fixture_expect_error("fw_preset", BASE "firmware:\n  preset: thesiss\n",
			     6, 11,
			     "unknown preset 'thesiss'; known: default, thesis");
	fixture_expect_error("fw_list", BASE "firmware: [1, 2]\n", 5, 11,
			     "firmware: expected a mapping");
	fixture_expect_error("fw_rows",
			     BASE
			     "firmware:\n  braitenberg_weights: [[1, 2]]\n",
			     6, 24, "expected 9 rows (IR1..IR9)");
	fixture_expect_error(
		"fw_cols",
		BASE "firmware:\n  braitenberg_weights: [[1, 2], [1], [1, 2],"
		     " [1, 2], [1, 2], [1, 2], [1, 2], [1, 2], [1, 2]]\n",
		6, 33, "braitenberg_weights[1]: expected [motor 1, motor 2]");
	fixture_expect_error("fw_weight",
			     BASE
			     "firmware:\n  braitenberg_weights: [[1, 2], [1, x], "
			     "[1, 2], [1, 2], [1, 2], [1, 2], [1, 2], [1, 2], "
			     "[1, 2]]\n",
			     6, 37,
			     "braitenberg_weights[1][1]: expected a number");
	fixture_expect_error("fw_twice",
			     BASE
			     "firmware:\n  cruise_pwm: 1\n  cruise_pwm: 2\n",
			     7, 3, "duplicate key 'cruise_pwm'");
}

static void test_set_option(void **state)
{
	struct scenario *sc = fixture_load("fw_set", BASE
					   "firmware: {cruise_pwm: 300}\n");
	struct scenario_error err;
	char msg[1024];

	(void)state;
	assert_int_equal(scenario_firmware_set(sc, "guide_spacing_m=2.5", &err),
			 0);
	assert_true(sc->firmware.params.guide_spacing_m == 2.5f);
	assert_int_equal(scenario_firmware_set(sc, "cruise_pwm=350", &err), 0);
	assert_int_equal(sc->firmware.params.cruise_pwm, 350);
	assert_int_equal(
		scenario_firmware_set(
			sc,
			"braitenberg_weights=[[0,1],[0,1],[0,1],[0,1],[0,1],"
			"[0,1],[0,1],[0,1],[0,7]]",
			&err),
		0);
	assert_true(sc->firmware.params.braitenberg_weights[8][1] == 7.0f);

	assert_int_equal(scenario_firmware_set(sc, "cruise_pwm=2000", &err),
			 -1);
	scenario_error_format(&err, msg, sizeof(msg));
	assert_string_equal(msg, "--set cruise_pwm=2000: firmware.cruise_pwm "
				 "must be >= 0 and <= 1000, not 2000");
	assert_int_equal(sc->firmware.params.cruise_pwm, 350); /* unchanged */
	assert_int_equal(scenario_firmware_set(sc, "nosuch=1", &err), -1);
	assert_non_null(strstr(err.message, "unknown firmware parameter "
					    "'nosuch'"));
	assert_int_equal(scenario_firmware_set(sc, "cruise_pwm", &err), -1);
	assert_non_null(strstr(err.message, "expected NAME=VALUE"));
	assert_int_equal(scenario_firmware_set(sc, "cruise_pwm=[1", &err), -1);
	assert_int_equal(err.line, 0);
	scenario_free(sc);
}

static void test_preset_option_keeps_given_fields(void **state)
{
	struct scenario *sc = fixture_load("fw_opt", BASE
					   "firmware: {follow_share: 0.25}\n");
	struct scenario_error err;

	(void)state;
	assert_int_equal(scenario_firmware_set(sc, "cruise_pwm=200", &err), 0);
	assert_int_equal(scenario_firmware_preset(sc, "thesis", &err), 0);
	assert_string_equal(sc->firmware.preset, "thesis");
	assert_int_equal(sc->firmware.params.abandon_on_any_robot, 1);
	assert_true(sc->firmware.params.follow_share == 0.25f);
	assert_int_equal(sc->firmware.params.cruise_pwm, 200);
	assert_int_equal(scenario_firmware_preset(sc, "ours", &err), -1);
	assert_non_null(strstr(err.message, "unknown preset 'ours'"));
	assert_string_equal(sc->firmware.preset, "thesis");
	scenario_free(sc);
}

/* Each row's name is the field at its offset: a value put through the
 * table lands in the field of that name. */
static void test_table_rows_match_fields(void **state)
{
	struct fw_params p = fw_params_default();
	const struct fw_param_desc *d;

	(void)state;
	d = fw_param_find("guide_join_m");
	assert_non_null(d);
	fw_param_put(&p, d, 0, 1.75);
	assert_true(p.guide_join_m == 1.75f);
	d = fw_param_find("ir_contact");
	fw_param_put(&p, d, 0, 1234);
	assert_int_equal(p.ir_contact, 1234);
	d = fw_param_find("braitenberg_weights");
	assert_int_equal(fw_param_elements(d), 18);
	fw_param_put(&p, d, 5, -3);
	assert_true(p.braitenberg_weights[2][1] == -3.0f);
	assert_null(fw_param_find("nosuch"));
}

static size_t bytes_of(const struct fw_param_desc *d)
{
	switch (d->type) {
	case FW_PARAM_INT16:
	case FW_PARAM_UINT16:
		return 2;
	case FW_PARAM_UINT8:
		return 1;
	case FW_PARAM_FLOAT:
		return 4;
	default:
		return 4 * 18;
	}
}

/* The rows cover struct fw_params end to end: between two fields (by
 * offset) only padding, less than a float; a field missing from the
 * table leaves a gap of at least its 4 bytes (2 for the PWM). */
static void test_table_covers_the_struct(void **state)
{
	size_t covered_to = 0, i, n = 0;

	(void)state;
	while (n < fw_param_count) {
		const struct fw_param_desc *next = NULL;

		for (i = 0; i < fw_param_count; i++)
			if (fw_param_table[i].offset >= covered_to &&
			    (!next || fw_param_table[i].offset < next->offset))
				next = &fw_param_table[i];
		assert_non_null(next);
		if (next->offset - covered_to >=
		    (bytes_of(next) < 4 ? bytes_of(next) : 4))
			fail_msg("a field before %s is not in the table",
				 next->name);
		covered_to = next->offset + bytes_of(next);
		n++;
	}
	assert_true(sizeof(struct fw_params) - covered_to < 4);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_without_section_defaults),
		cmocka_unit_test(test_section_sets_fields),
		cmocka_unit_test(test_thesis_preset),
		cmocka_unit_test(test_preset_then_fields_in_any_order),
		cmocka_unit_test(test_bad_sections),
		cmocka_unit_test(test_set_option),
		cmocka_unit_test(test_preset_option_keeps_given_fields),
		cmocka_unit_test(test_table_rows_match_fields),
		cmocka_unit_test(test_table_covers_the_struct),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
