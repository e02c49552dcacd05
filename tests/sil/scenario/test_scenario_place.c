/*
 * test_scenario_place.c - robot placement is deterministic from the seed
 * and collision-free; explicit poses are kept; scenario_set_robot_count()
 * follows its contract; scenario_new(), defaults and error formatting.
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

/* An arena with a wall, a block, Home and the object all reaching into
 * the start area, so placement has something to avoid. */
static const char crowded_yaml[] =
	"name: crowded\n"
	"arena: {width: 3, height: 3}\n"
	"walls: [{from: [1.5, 0.5], to: [1.5, 2.5], thickness: 0.1}]\n"
	"blocks: [{min: [0.4, 2.2], max: [1.0, 2.6]}]\n"
	"home: {position: [0.8, 1.5]}\n"
	"object: {position: [2.2, 1.5]}\n"
	"robots: {count: 30, start_area: {min: [0.1, 0.1], max: [2.9, 2.9]}}\n";

static struct scenario *place(const char *name, const char *yaml, uint32_t seed)
{
	struct scenario *sc = fixture_load(name, yaml);
	struct scenario_error err;
	char msg[1024];

	if (scenario_place_robots(sc, seed, &err))
		fail_msg("%s", scenario_error_format(&err, msg, sizeof(msg)));
	return sc;
}

static int same_poses(const struct scenario *a, const struct scenario *b,
		      size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (memcmp(&a->robots.poses[i].x, &b->robots.poses[i].x,
			   sizeof(double)) ||
		    memcmp(&a->robots.poses[i].y, &b->robots.poses[i].y,
			   sizeof(double)) ||
		    memcmp(&a->robots.poses[i].yaw, &b->robots.poses[i].yaw,
			   sizeof(double)))
			return 0;
	return 1;
}

static void test_same_seed_same_poses(void **state)
{
	struct scenario *a = place("det-a", crowded_yaml, 42);
	struct scenario *b = place("det-b", crowded_yaml, 42);
	struct scenario_error err;

	(void)state;
	assert_true(same_poses(a, b, 30));
	/* Placing again with the seed reproduces the poses bit for bit. */
	assert_int_equal(scenario_place_robots(b, 42, &err), 0);
	assert_true(same_poses(a, b, 30));
	scenario_free(a);
	scenario_free(b);
}

static void test_different_seed_different_poses(void **state)
{
	struct scenario *a = place("seed-a", crowded_yaml, 1);
	struct scenario *b = place("seed-b", crowded_yaml, 2);
	size_t i, moved = 0;

	(void)state;
	for (i = 0; i < 30; i++)
		if (a->robots.poses[i].x != b->robots.poses[i].x ||
		    a->robots.poses[i].y != b->robots.poses[i].y)
			moved++;
	assert_int_equal(moved, 30);
	scenario_free(a);
	scenario_free(b);
}

static void test_placement_is_clear(void **state)
{
	struct scenario_error err;
	struct scenario *sc = fixture_load("clear", crowded_yaml);
	uint32_t seed;
	double yaw_sum = 0.0;
	size_t i;

	(void)state;
	for (seed = 0; seed < 40; seed++) {
		assert_int_equal(scenario_place_robots(sc, seed, &err), 0);
		fixture_assert_in_start_area(sc);
		fixture_assert_clear(sc, SCENARIO_PLACE_CLEARANCE_M - 1e-9);
		assert_int_equal(scenario_validate(sc, &err), 0);
		for (i = 0; i < sc->robots.count; i++)
			yaw_sum += sc->robots.poses[i].yaw;
	}
	/* Headings spread over the circle: their mean is near 0. */
	assert_true(fabs(yaw_sum / (40.0 * 30.0)) < 0.3);
	scenario_free(sc);
}

static void test_placement_prefix_is_stable(void **state)
{
	struct scenario *many = place("prefix-many", crowded_yaml, 9);
	struct scenario *few = fixture_load("prefix-few", crowded_yaml);
	struct scenario_error err;

	(void)state;
	assert_int_equal(scenario_set_robot_count(few, 10, &err), 0);
	assert_int_equal(scenario_place_robots(few, 9, &err), 0);
	assert_true(same_poses(many, few, 10));
	scenario_free(many);
	scenario_free(few);
}

static void test_explicit_poses_kept(void **state)
{
	struct scenario *sc =
		fixture_load("explicit",
			     "arena: {width: 4, height: 4}\n"
			     "home: {position: [0.5, 0.5]}\n"
			     "object: {position: [3, 3]}\n"
			     "robots:\n"
			     "  poses:\n"
			     "    - {position: [1, 1], heading: 90}\n"
			     "    - {position: [1.5, 1], heading: 270}\n"
			     "    - {position: [2, 1]}\n");
	struct scenario_error err;

	(void)state;
	assert_true(sc->robots.explicit_poses);
	assert_int_equal(sc->robots.count, 3);
	assert_true(fabs(sc->robots.poses[0].yaw - FIXTURE_PI / 2) < 1e-12);
	assert_true(fabs(sc->robots.poses[1].yaw + FIXTURE_PI / 2) < 1e-12);
	assert_true(sc->robots.poses[2].yaw == 0.0);
	assert_int_equal(sc->robots.poses[1].src.line, 7);
	assert_int_equal(sc->robots.poses[1].src.column, 7);
	assert_int_equal(scenario_place_robots(sc, 77, &err), 0);
	assert_true(sc->robots.poses[1].x == 1.5 && sc->robots.poses[1].y == 1);

	/* --robots may drop poses, never invent them. */
	assert_int_equal(scenario_set_robot_count(sc, 4, &err), -1);
	assert_non_null(strstr(err.message, "only 3 explicit poses"));
	assert_int_equal(sc->robots.count, 3);
	assert_int_equal(scenario_set_robot_count(sc, 2, &err), 0);
	assert_int_equal(sc->robots.count, 2);
	assert_true(sc->robots.poses[1].x == 1.5);
	assert_int_equal(scenario_validate(sc, &err), 0);
	scenario_free(sc);
}

static void test_set_robot_count(void **state)
{
	struct scenario *sc = place("count", crowded_yaml, 3);
	struct scenario_error err;
	char want[600], got[1100];

	(void)state;
	assert_int_equal(scenario_set_robot_count(sc, 0, &err), -1);
	assert_int_equal(err.line, 0);
	assert_non_null(strstr(err.message, "must be 1 to 4096, not 0"));
	assert_int_equal(scenario_set_robot_count(sc, SCENARIO_MAX_ROBOTS + 1,
						  &err),
			 -1);
	/* More than the start area can hold: named with its line. */
	assert_int_equal(scenario_set_robot_count(sc, 1000, &err), -1);
	assert_int_equal(err.line, 7);
	assert_int_equal(err.column, 21);
	assert_non_null(strstr(err.message, "1000 robots asked for, but "
					    "robots.start_area holds at most"));
	snprintf(want, sizeof(want), "%s:7:21: 1000 robots", err.file);
	assert_non_null(
		strstr(scenario_error_format(&err, got, sizeof(got)), want));
	/* Failures leave the scenario as it was. */
	assert_int_equal(sc->robots.count, 30);
	assert_non_null(sc->robots.poses);

	assert_int_equal(scenario_set_robot_count(sc, 5, &err), 0);
	assert_int_equal(sc->robots.count, 5);
	assert_null(sc->robots.poses); /* to be placed again */
	assert_int_equal(scenario_place_robots(sc, 3, &err), 0);
	fixture_assert_clear(sc, SCENARIO_PLACE_CLEARANCE_M - 1e-9);
	scenario_free(sc);
}

static void test_defaults(void **state)
{
	struct scenario *sc = fixture_load(
		"defaults",
		"arena: {width: 5, height: 6}\n"
		"walls: [{from: [2, 0], to: [2, 3]}]\n"
		"blocks: [{min: [4, 4], max: [5, 5]}]\n"
		"home: {position: [0.5, 0.5]}\n"
		"object: {position: [3, 3]}\n"
		"robots: {count: 1, start_area: {min: [0, 1], max: [1, 2]}}\n");

	(void)state;
	assert_string_equal(sc->name, "defaults");
	assert_non_null(strstr(sc->path, "/defaults.yaml"));
	assert_true(sc->arena.wall_height == 0.2);
	assert_true(sc->arena.wall_thickness == 0.05);
	assert_true(sc->walls[0].thickness == 0.05);
	assert_true(sc->walls[0].height == 0.2);
	assert_true(sc->blocks[0].height == 0.2);
	assert_true(sc->home.radius == 0.25 && sc->home.height == 0.1);
	assert_true(sc->object.radius == 0.225 && sc->object.height == 0.2);
	assert_true(sc->object.mass == 2.0 && sc->object.friction == 0.4);
	assert_true(sc->sensors.ir_noise == 0.05);
	assert_true(sc->sensors.sonar_noise_cm == 1.0);
	assert_int_equal(sc->sensors.camera.width_px, 128);
	assert_true(fabs(sc->sensors.camera.fov_rad - FIXTURE_PI / 3) < 1e-12);
	assert_true(sc->sensors.camera.frame_rate_hz == 10.0);
	assert_true(sc->sensors.camera.range_m == 6.0);
	assert_true(sc->sim.physics_step_s == 0.01);
	assert_true(sc->sim.time_limit_s == 3600.0);
	assert_int_equal(sc->sim.seed, 1);
	assert_int_equal(sc->home.src.line, 4);
	assert_int_equal(sc->home.src.column, 18);
	assert_int_equal(sc->walls[0].src.line, 2);
	assert_int_equal(sc->walls[0].src.column, 9);
	scenario_free(sc);
}

static void test_values_read(void **state)
{
	struct scenario *sc = fixture_load(
		"values",
		"name: \"values test\"\n"
		"arena:\n"
		"  width: 6\n"
		"  height: 5\n"
		"  wall_height: 0.3\n"
		"  wall_thickness: 0.1\n"
		"home: {position: [1, 4], radius: 0.3, height: 0.05}\n"
		"object: {position: [5, 1], radius: 0.3, height: 0.25, "
		"mass: 1.5, friction: 0.6}\n"
		"robots: {count: 4, start_area: {min: [0.2, 2], max: [2, 3.5]}}\n"
		"sensors:\n"
		"  ir_noise: 0.1\n"
		"  sonar_noise_cm: 2.5\n"
		"  camera: {width_px: 128, fov_deg: 90, frame_rate_hz: 20, "
		"range_m: 4}\n"
		"sim: {physics_step_s: 0.005, time_limit_s: 60.5, seed: "
		"4294967295}\n");

	(void)state;
	assert_string_equal(sc->name, "values test");
	assert_true(sc->arena.width == 6 && sc->arena.height == 5);
	assert_true(sc->arena.wall_height == 0.3);
	assert_true(sc->arena.wall_thickness == 0.1);
	assert_true(sc->home.x == 1 && sc->home.y == 4);
	assert_true(sc->home.radius == 0.3 && sc->home.height == 0.05);
	assert_true(sc->object.mass == 1.5 && sc->object.friction == 0.6);
	assert_int_equal(sc->robots.count, 4);
	assert_int_equal(sc->robots.count_src.line, 9);
	assert_int_equal(sc->robots.count_src.column, 17);
	assert_true(sc->robots.start_area.x0 == 0.2);
	assert_true(sc->robots.start_area.y1 == 3.5);
	assert_true(sc->sensors.ir_noise == 0.1);
	assert_true(sc->sensors.sonar_noise_cm == 2.5);
	assert_int_equal(sc->sensors.camera.width_px, 128);
	assert_true(fabs(sc->sensors.camera.fov_rad - FIXTURE_PI / 2) < 1e-12);
	assert_true(sc->sensors.camera.frame_rate_hz == 20);
	assert_true(sc->sensors.camera.range_m == 4);
	assert_true(sc->sim.physics_step_s == 0.005);
	assert_true(sc->sim.time_limit_s == 60.5);
	assert_true(sc->sim.seed == UINT32_MAX);
	scenario_free(sc);
}

static void test_json_style_file(void **state)
{
	struct scenario *sc = fixture_load(
		"json", "{\"arena\": {\"width\": 4, \"height\": 4},\n"
			" \"home\": {\"position\": [0.5, 0.5]},\n"
			" \"object\": {\"position\": [3, 3], \"mass\": 1.25},\n"
			" \"robots\": {\"poses\": [{\"position\": [2, 2], "
			"\"heading\": -90}]}}\n");

	(void)state;
	assert_true(sc->object.mass == 1.25);
	assert_int_equal(sc->robots.count, 1);
	assert_int_equal(sc->robots.count_src.line, 4);
	assert_true(fabs(sc->robots.poses[0].yaw + FIXTURE_PI / 2) < 1e-12);
	scenario_free(sc);
}

static void test_scenario_made_in_code(void **state)
{
	struct scenario *sc = scenario_new();
	struct scenario_error err;
	char msg[512];

	(void)state;
	assert_non_null(sc);
	assert_int_equal(sc->robots.count, 0);
	assert_int_equal(scenario_validate(sc, &err), -1);
	assert_non_null(strstr(err.message, "robots.count must be >= 1"));
	assert_string_equal(scenario_error_format(&err, msg, sizeof(msg)),
			    "(scenario): robots.count must be >= 1 and <= 4096, "
			    "not 0");

	sc->robots.count = 3;
	sc->robots.start_area.x0 = 1.5;
	sc->robots.start_area.y0 = 0.2;
	sc->robots.start_area.x1 = 2.5;
	sc->robots.start_area.y1 = 1.2;
	assert_int_equal(scenario_validate(sc, &err), 0);
	assert_int_equal(scenario_place_robots(sc, 1, &err), 0);
	fixture_assert_clear(sc, SCENARIO_PLACE_CLEARANCE_M - 1e-9);

	sc->object.mass = -2;
	assert_int_equal(scenario_validate(sc, &err), -1);
	assert_non_null(strstr(err.message, "object.mass must be > 0"));
	sc->object.mass = 2;
	sc->robots.poses[1] = sc->robots.poses[0];
	assert_int_equal(scenario_validate(sc, &err), -1);
	assert_non_null(strstr(err.message, "placed robot[1]"));
	scenario_free(sc);
	scenario_free(NULL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_same_seed_same_poses),
		cmocka_unit_test(test_different_seed_different_poses),
		cmocka_unit_test(test_placement_is_clear),
		cmocka_unit_test(test_placement_prefix_is_stable),
		cmocka_unit_test(test_explicit_poses_kept),
		cmocka_unit_test(test_set_robot_count),
		cmocka_unit_test(test_defaults),
		cmocka_unit_test(test_values_read),
		cmocka_unit_test(test_json_style_file),
		cmocka_unit_test(test_scenario_made_in_code),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
