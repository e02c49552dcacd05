/*
 * test_scenario_errors.c - one test per class of bad scenario: each checks
 * that loading fails with no scenario returned, and the line, column and
 * wording of the error. The YAML is written out here, line by line, so the
 * expected positions can be read off the text.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario/scenario.h"
#include "scenario_fixture.h"

/* A valid scenario, one section per line; tests swap one line out. */
#define ARENA "arena: {width: 4, height: 4}\n"
#define HOME "home: {position: [0.5, 0.5]}\n"
#define OBJECT "object: {position: [3, 3]}\n"
#define ROBOTS "robots: {count: 2, start_area: {min: [1, 1], max: [2, 2]}}\n"

static void test_valid_base_loads(void **state)
{
	struct scenario *sc = fixture_load("base", ARENA HOME OBJECT ROBOTS);

	(void)state;
	assert_int_equal(sc->robots.count, 2);
	scenario_free(sc);
}

static void test_missing_file(void **state)
{
	char path[512];

	(void)state;
	snprintf(path, sizeof(path), "%s/no-such-scenario.yaml",
		 SCENARIO_TEST_TMP);
	fixture_expect_error_at_path(
		path, 0, 0, "cannot open the file: No such file or directory");
}

static void test_unreadable_file(void **state)
{
	(void)state;
	/* A directory opens but cannot be read, whoever runs the test. */
	fixture_expect_error_at_path(SCENARIO_TEST_TMP, 0, 0,
				     "cannot read the file");
}

static void test_empty_file(void **state)
{
	(void)state;
	fixture_expect_error("empty", "# nothing but a comment\n", 1, 1,
			     "holds no YAML document");
}

static void test_yaml_syntax(void **state)
{
	(void)state;
	/* An unclosed flow mapping. */
	fixture_expect_error("syntax-brace",
			     ARENA
			     "home: {position: [0.5, 0.5]\n" OBJECT ROBOTS,
			     3, 1,
			     "YAML syntax error: did not find expected ',' or '}' "
			     "(while parsing a flow mapping at line 2)");
	/* A tab where YAML allows only spaces. */
	fixture_expect_error("syntax-tab", "arena:\n\twidth: 4\n", 2, 1,
			     "YAML syntax error: found character that cannot start "
			     "any token");
	/* Bytes that are not UTF-8. */
	fixture_expect_error("syntax-utf8", ARENA "name: caf\xe9\n", 2, 10,
			     "not readable as YAML text: incomplete UTF-8 octet "
			     "sequence");
}

/* Text of n copies of c after prefix, in a buffer the caller frees. */
static char *repeated(const char *prefix, char c, size_t n)
{
	size_t p = strlen(prefix);
	char *text = malloc(p + n + 1);

	assert_non_null(text);
	memcpy(text, prefix, p);
	memset(text + p, c, n);
	text[p + n] = '\0';
	return text;
}

/* Nesting beyond 64 levels is refused where it goes too deep, before the
 * document is built (building it takes time growing with the square of
 * the depth: these files took 44 s and about two hours). */
static void test_nesting_too_deep(void **state)
{
	char *deep = repeated("arena: ", '[', 80000);
	char *mib = repeated("", '[', 1024 * 1024);
	char *ok = repeated("arena: ", '[', 63);

	(void)state;
	/* The root mapping is level 1, the 64th '[' (column 71) level 65. */
	fixture_expect_error("deep-80000", deep, 1, 71,
			     "nested more than 64 levels deep");
	fixture_expect_error("deep-1mib", mib, 1, 65,
			     "nested more than 64 levels deep");
	/* 64 levels pass the depth check; the next error is the file's. */
	fixture_expect_error("deep-64", ok, 2, 1, "YAML syntax error");
	free(deep);
	free(mib);
	free(ok);
}

static void test_more_than_one_document(void **state)
{
	(void)state;
	fixture_expect_error("two-docs",
			     ARENA HOME OBJECT ROBOTS "---\nname: b\n", 6, 1,
			     "a second YAML document");
}

static void test_not_a_mapping(void **state)
{
	(void)state;
	fixture_expect_error("root-list", "- arena\n- home\n", 1, 1,
			     "a scenario file is a mapping of sections");
}

static void test_unknown_key(void **state)
{
	(void)state;
	fixture_expect_error(
		"unknown-object",
		ARENA HOME "object: {position: [3, 3], massa: 1}\n" ROBOTS, 3,
		28,
		"unknown key 'massa' in object (did you mean 'mass'?); "
		"valid keys: position, radius, height, mass, friction");
	fixture_expect_error(
		"unknown-root", ARENA HOME OBJECT ROBOTS "colour: red\n", 5, 1,
		"unknown key 'colour' in the scenario; valid keys: name, "
		"arena, walls, blocks, home, object, robots, sensors, sim");
	fixture_expect_error("unknown-camera",
			     ARENA HOME OBJECT ROBOTS "sensors:\n"
						      "  camera:\n"
						      "    fps: 10\n",
			     7, 5,
			     "unknown key 'fps' in sensors.camera; valid keys: "
			     "width_px, fov_deg, frame_rate_hz, range_m");
	fixture_expect_error("unknown-wall",
			     ARENA "walls:\n"
				   "  - from: [1, 1]\n"
				   "    to: [2, 1]\n"
				   "    thikness: 0.1\n" HOME OBJECT ROBOTS,
			     5, 5,
			     "unknown key 'thikness' in walls[0] (did you mean "
			     "'thickness'?)");
	/* A list as a key. */
	fixture_expect_error(
		"list-key",
		"arena:\n"
		"  ? [width]\n"
		"  : 4\n" HOME OBJECT ROBOTS,
		2, 5, "keys in arena must be words, not lists or mappings");
	/* A quoted key with a line break stays a one-line message. */
	fixture_expect_error("newline-key",
			     ARENA HOME OBJECT ROBOTS "\"a\\nb\": 1\n", 5, 1,
			     "unknown key 'a?b' in the scenario");
}

static void test_duplicate_key(void **state)
{
	(void)state;
	fixture_expect_error(
		"dup-mass",
		ARENA HOME
		"object: {position: [3, 3], mass: 1, mass: 2}\n" ROBOTS,
		3, 37,
		"duplicate key 'mass' in object (first given at line 3)");
	fixture_expect_error(
		"dup-section", ARENA HOME OBJECT ROBOTS ARENA, 5, 1,
		"duplicate key 'arena' in the scenario (first given at "
		"line 1)");
}

static void test_missing_required(void **state)
{
	(void)state;
	fixture_expect_error("no-position",
			     ARENA HOME "object: {mass: 1}\n" ROBOTS, 3, 1,
			     "object: missing required key 'position'");
	fixture_expect_error("no-robots", ARENA HOME OBJECT, 1, 1,
			     "the scenario: missing required key 'robots'");
	fixture_expect_error("no-count",
			     ARENA HOME OBJECT
			     "robots: {start_area: {min: [1, 1], max: [2, 2]}}\n",
			     4, 1, "robots: missing required key 'count'");
	fixture_expect_error("no-height",
			     "arena:\n"
			     "  width: 4\n" HOME OBJECT ROBOTS,
			     1, 1, "arena: missing required key 'height'");
	fixture_expect_error(
		"no-start", ARENA HOME OBJECT "robots: {count: 2}\n", 4, 1,
		"robots: missing required key 'start_area' (or 'poses')");
}

static void test_wrong_type(void **state)
{
	(void)state;
	fixture_expect_error(
		"text-mass",
		ARENA HOME "object: {position: [3, 3], mass: heavy}\n" ROBOTS,
		3, 34,
		"object.mass: expected a number, found the text 'heavy'");
	fixture_expect_error(
		"quoted-mass",
		ARENA HOME "object: {position: [3, 3], mass: \"2\"}\n" ROBOTS,
		3, 34,
		"object.mass: expected a number, found the quoted text "
		"'2'");
	fixture_expect_error("empty-mass",
			     ARENA HOME "object:\n"
					"  position: [3, 3]\n"
					"  mass:\n" ROBOTS,
			     5, 8,
			     "object.mass: expected a number, found nothing");
	fixture_expect_error(
		"point-of-3",
		ARENA "home: {position: [0.5, 0.5, 0]}\n" OBJECT ROBOTS, 2, 18,
		"home.position: expected a point [x, y] of 2 numbers, "
		"found a list of 3");
	fixture_expect_error("point-text",
			     ARENA
			     "home: {position: [0.5, east]}\n" OBJECT ROBOTS,
			     2, 24,
			     "home.position[1]: expected a number, found the text "
			     "'east'");
	fixture_expect_error("walls-mapping",
			     ARENA
			     "walls: {from: [1, 1], to: [2, 2]}\n" HOME OBJECT
				     ROBOTS,
			     2, 8, "walls: expected a list, found a mapping");
	fixture_expect_error("arena-list", "arena: [4, 4]\n" HOME OBJECT ROBOTS,
			     1, 8,
			     "arena: expected a mapping of keys, found a list");
	fixture_expect_error("count-fraction",
			     ARENA HOME OBJECT
			     "robots: {count: 6.5, start_area: {min: [1, 1], max: "
			     "[2, 2]}}\n",
			     4, 17,
			     "robots.count: expected a whole number, found 6.5");
}

static void test_impossible_value(void **state)
{
	(void)state;
	fixture_expect_error("negative-mass",
			     ARENA HOME
			     "object: {position: [3, 3], mass: -1}\n" ROBOTS,
			     3, 34,
			     "object.mass must be > 0 and <= 1000 kg, not -1");
	fixture_expect_error("zero-radius",
			     ARENA HOME
			     "object: {position: [3, 3], radius: 0}\n" ROBOTS,
			     3, 36,
			     "object.radius must be > 0 and <= 100 m, not 0");
	fixture_expect_error("zero-robots",
			     ARENA HOME OBJECT
			     "robots: {count: 0, start_area: {min: [1, 1], max: "
			     "[2, 2]}}\n",
			     4, 17,
			     "robots.count must be >= 1 and <= 4096, not 0");
	fixture_expect_error("inf-width",
			     "arena: {width: .inf, height: 4}\n" HOME OBJECT
				     ROBOTS,
			     1, 16, "arena.width must be a finite number");
	fixture_expect_error("nan-x",
			     ARENA
			     "home: {position: [.nan, 0.5]}\n" OBJECT ROBOTS,
			     2, 19, "home.position[0] must be a finite number");
	fixture_expect_error("camera-width",
			     ARENA HOME OBJECT ROBOTS
			     "sensors: {camera: {width_px: 0}}\n",
			     5, 30,
			     "sensors.camera.width_px must be >= 1 and <= 4096 px, "
			     "not 0");
	fixture_expect_error(
		"fov-180",
		ARENA HOME OBJECT ROBOTS "sensors: {camera: {fov_deg: 180}}\n",
		5, 29,
		"sensors.camera.fov_deg must be > 0 and < 180 deg, not "
		"180");
	fixture_expect_error(
		"fov-0",
		ARENA HOME OBJECT ROBOTS "sensors: {camera: {fov_deg: 0}}\n", 5,
		29, "sensors.camera.fov_deg must be > 0 and < 180 deg, not 0");
	fixture_expect_error(
		"time-limit",
		ARENA HOME OBJECT ROBOTS "sim: {time_limit_s: 0}\n", 5, 21,
		"sim.time_limit_s must be > 0 and <= 10000000 s, not 0");
	fixture_expect_error("negative-width",
			     "arena: {width: -4, height: 4}\n" HOME OBJECT
				     ROBOTS,
			     1, 16,
			     "arena.width must be > 0 and <= 1000 m, not -4");
	/* Frames go out with the 20 Hz tick's message: 50 Hz and 15 Hz
	 * would be delivered at other rates (15 Hz as one frame in 0.35 s
	 * with 10 ms steps). */
	fixture_expect_error(
		"frame-rate",
		ARENA HOME OBJECT ROBOTS
		"sensors: {camera: {frame_rate_hz: 50}}\n"
		"sim: {physics_step_s: 0.05}\n",
		5, 11,
		"sensors.camera.frame_rate_hz (50) must divide the "
		"firmware's 20 Hz tick rate (20, 10, 5, 4, 2.5, 2, 1, ...): "
		"a frame goes out with a tick's sensor message");
	fixture_expect_error(
		"frame-rate-15",
		ARENA HOME OBJECT ROBOTS
		"sensors: {camera: {frame_rate_hz: 15}}\n",
		5, 11,
		"sensors.camera.frame_rate_hz (15) must divide the "
		"firmware's 20 Hz tick rate (20, 10, 5, 4, 2.5, 2, 1, ...): "
		"a frame goes out with a tick's sensor message");
	/* 20 ms steps would make the firmware's 50 ms tick 60 ms. */
	fixture_expect_error(
		"step-20ms",
		ARENA HOME OBJECT ROBOTS "sim: {physics_step_s: 0.02}\n", 5, 1,
		"sim.physics_step_s (0.02) must divide the firmware's 0.05 s "
		"tick into whole steps (0.05, 0.025, 0.01, 0.005, ...)");
	fixture_expect_error("seed-negative",
			     ARENA HOME OBJECT ROBOTS "sim: {seed: -1}\n", 5,
			     13,
			     "sim.seed must be >= 0 and <= 4294967295, not -1");
}

/* --physics-step: 25 ms divides the 50 ms tick, 20 ms does not (the
 * tick would become 60 ms), 0.2 s is out of range; a refused step leaves
 * the scenario's. */
static void test_physics_step_override(void **state)
{
	struct scenario *sc = fixture_load("step", ARENA HOME OBJECT ROBOTS);
	struct scenario_error err;

	(void)state;
	assert_int_equal(scenario_set_physics_step(sc, 0.025, &err), 0);
	assert_true(sc->sim.physics_step_s == 0.025);
	assert_int_equal(scenario_set_physics_step(sc, 0.02, &err), -1);
	assert_non_null(strstr(err.message, "must divide the firmware's 0.05 s "
					    "tick into whole steps"));
	assert_non_null(strstr(err.message, "not 0.02 s"));
	assert_int_equal(scenario_set_physics_step(sc, 0.2, &err), -1);
	assert_true(sc->sim.physics_step_s == 0.025);
	scenario_free(sc);
}

static void test_outside_arena(void **state)
{
	(void)state;
	fixture_expect_error(
		"home-out",
		ARENA "home: {position: [4.1, 0.5]}\n" OBJECT ROBOTS, 2, 18,
		"home at (4.1, 0.5) with radius 0.25 m does not lie inside "
		"the arena [0, 4] x [0, 4] m");
	fixture_expect_error("object-edge-out",
			     ARENA HOME "object: {position: [3.9, 3]}\n" ROBOTS,
			     3, 20,
			     "object at (3.9, 3) with radius 0.225 m does not lie "
			     "inside the arena");
	fixture_expect_error(
		"pose-out",
		ARENA HOME OBJECT
		"robots: {poses: [{position: [1, 1]}, {position: [4, 1]}]}"
		"\n",
		4, 38,
		"robots.poses[1] at (4, 1) with radius 0.064 m does not lie "
		"inside the arena");
	fixture_expect_error("wall-out",
			     ARENA
			     "walls: [{from: [1, 1], to: [5, 1]}]\n" HOME OBJECT
				     ROBOTS,
			     2, 9,
			     "walls[0]: both ends must lie inside the arena");
	fixture_expect_error("block-out",
			     ARENA
			     "blocks: [{min: [3, 0], max: [4.5, 1]}]\n" HOME
				     OBJECT ROBOTS,
			     2, 10, "blocks[0] must lie inside the arena");
	fixture_expect_error("start-area-out",
			     ARENA HOME OBJECT
			     "robots: {count: 2, start_area: {min: [3, 1], max: "
			     "[4.5, 2]}}\n",
			     4, 20,
			     "robots.start_area must lie inside the arena");
}

static void test_inside_wall_or_block(void **state)
{
	(void)state;
	fixture_expect_error("home-in-wall",
			     ARENA
			     "walls: [{from: [0, 0.6], to: [2, 0.6]}]\n" HOME
				     OBJECT ROBOTS,
			     3, 18,
			     "home at (0.5, 0.5) overlaps walls[0] "
			     "(line 2)");
	fixture_expect_error("object-in-block",
			     ARENA
			     "blocks: [{min: [2.5, 2.5], max: [4, 4]}]\n" HOME
				     OBJECT ROBOTS,
			     4, 20,
			     "object at (3, 3) overlaps blocks[0] "
			     "(line 2)");
	fixture_expect_error(
		"pose-in-wall",
		ARENA
		"walls:\n"
		"  - {from: [2, 0], to: [2, 4], thickness: 0.1}\n" HOME OBJECT
		"robots:\n"
		"  poses:\n"
		"    - {position: [1, 1], heading: 90}\n"
		"    - {position: [2.1, 1]}\n",
		9, 7, "robots.poses[1] at (2.1, 1) overlaps walls[0] (line 3)");
	fixture_expect_error("block-upside-down",
			     ARENA "blocks: [{min: [2, 2], max: [1, 3]}]\n" HOME
				     OBJECT ROBOTS,
			     2, 10,
			     "blocks[0]: min must be left of and below max");
}

static void test_overlapping_starts(void **state)
{
	(void)state;
	fixture_expect_error(
		"poses-overlap",
		ARENA HOME OBJECT
		"robots: {poses: [{position: [1, 1]}, {position: [1.1, "
		"1]}]}\n",
		4, 38,
		"robots.poses[1] at (1.1, 1) overlaps robots.poses[0] at "
		"(1, 1)");
	fixture_expect_error("pose-on-object",
			     ARENA HOME OBJECT
			     "robots: {poses: [{position: [3.25, 3]}]}\n",
			     4, 18,
			     "robots.poses[0] at (3.25, 3) overlaps the object");
	fixture_expect_error("pose-on-home",
			     ARENA HOME OBJECT
			     "robots: {poses: [{position: [0.8, 0.5]}]}\n",
			     4, 18,
			     "robots.poses[0] at (0.8, 0.5) overlaps home");
	fixture_expect_error(
		"object-on-home",
		ARENA HOME "object: {position: [0.9, 0.5]}\n" ROBOTS, 3, 20,
		"object overlaps home (line 2): it would be at Home before "
		"the run starts");
}

static void test_start_area_too_small(void **state)
{
	(void)state;
	/* 0.5 m x 0.5 m holds 3 x 3 robots at the placement spacing. */
	fixture_expect_error(
		"start-small",
		ARENA HOME OBJECT
		"robots: {count: 10, start_area: {min: [1, 1], max: "
		"[1.5, 1.5]}}\n",
		4, 21,
		"robots.start_area (0.5 x 0.5 m) is too small for 10 "
		"robots: it holds at most 9");
	fixture_expect_error("start-narrow",
			     ARENA HOME OBJECT
			     "robots: {count: 1, start_area: {min: [1, 1], max: "
			     "[1.1, 2]}}\n",
			     4, 20, "it holds at most 0");
}

static void test_start_area_blocked_at_placement(void **state)
{
	struct scenario_error err;
	struct scenario *sc;
	char path[512];

	(void)state;
	/* Big enough on paper, but a block covers most of it. */
	fixture_write(path, sizeof(path), "start-blocked",
		      ARENA
		      "blocks: [{min: [1, 1], max: [2, 1.9]}]\n" HOME OBJECT
		      "robots:\n"
		      "  count: 3\n"
		      "  start_area:\n"
		      "    min: [1, 1]\n"
		      "    max: [2, 2]\n");
	sc = scenario_load(path, &err);
	assert_non_null(sc);
	memset(&err, 0, sizeof(err));
	assert_int_equal(scenario_place_robots(sc, 1, &err), -1);
	assert_null(sc->robots.poses); /* nothing half placed */
	assert_string_equal(err.file, path);
	assert_int_equal(err.line, 7);
	assert_int_equal(err.column, 3);
	assert_non_null(strstr(err.message, "cannot place robot 1 of 3 in "
					    "robots.start_area"));
	scenario_free(sc);
}

static void test_robots_section_rules(void **state)
{
	(void)state;
	fixture_expect_error("both-kinds",
			     ARENA HOME OBJECT
			     "robots:\n"
			     "  count: 1\n"
			     "  start_area: {min: [1, 1], max: [2, 2]}\n"
			     "  poses: [{position: [1, 1]}]\n",
			     7, 3,
			     "robots: give either start_area or poses, not both");
	fixture_expect_error("count-vs-poses",
			     ARENA HOME OBJECT
			     "robots: {count: 3, poses: [{position: [1, 1]}]}\n",
			     4, 17,
			     "robots.count is 3 but robots.poses lists 1 poses");
	fixture_expect_error("no-poses",
			     ARENA HOME OBJECT "robots: {poses: []}\n", 4, 17,
			     "robots.poses must list 1 to 4096 poses, not 0");
}

static void test_name_rules(void **state)
{
	(void)state;
	fixture_expect_error(
		"long-name",
		"name: "
		"aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
		"aaaaa\n" ARENA HOME OBJECT ROBOTS,
		1, 7, "name is longer than 63 bytes");
	fixture_expect_error("list-name",
			     "name: [a]\n" ARENA HOME OBJECT ROBOTS, 1, 7,
			     "name: expected a text, found a list");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_valid_base_loads),
		cmocka_unit_test(test_missing_file),
		cmocka_unit_test(test_unreadable_file),
		cmocka_unit_test(test_empty_file),
		cmocka_unit_test(test_yaml_syntax),
		cmocka_unit_test(test_nesting_too_deep),
		cmocka_unit_test(test_more_than_one_document),
		cmocka_unit_test(test_not_a_mapping),
		cmocka_unit_test(test_unknown_key),
		cmocka_unit_test(test_duplicate_key),
		cmocka_unit_test(test_missing_required),
		cmocka_unit_test(test_wrong_type),
		cmocka_unit_test(test_impossible_value),
		cmocka_unit_test(test_physics_step_override),
		cmocka_unit_test(test_outside_arena),
		cmocka_unit_test(test_inside_wall_or_block),
		cmocka_unit_test(test_overlapping_starts),
		cmocka_unit_test(test_start_area_too_small),
		cmocka_unit_test(test_start_area_blocked_at_placement),
		cmocka_unit_test(test_robots_section_rules),
		cmocka_unit_test(test_name_rules),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
