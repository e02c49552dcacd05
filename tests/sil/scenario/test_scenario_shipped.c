/*
 * test_scenario_shipped.c - the four scenarios of the thesis's chapter 5
 * in scenarios/ load, validate, place their robots and have the geometry
 * docs/scenarios.md describes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario/scenario.h"
#include "scenario_fixture.h"

static struct scenario *load_shipped(const char *file)
{
	struct scenario_error err;
	struct scenario *sc;
	char path[512], msg[1024];

	snprintf(path, sizeof(path), "%s/%s", SCENARIO_DIR, file);
	sc = scenario_load(path, &err);
	if (!sc)
		fail_msg("%s", scenario_error_format(&err, msg, sizeof(msg)));
	return sc;
}

/* Load, validate, place with two seeds: what every shipped scenario must
 * survive. Returns the scenario placed with its own seed. */
static struct scenario *load_and_place(const char *file, size_t robots,
				       double time_limit)
{
	struct scenario *sc = load_shipped(file);
	struct scenario_error err;
	char msg[1024];

	assert_int_equal(sc->robots.count, robots);
	assert_false(sc->robots.explicit_poses);
	assert_null(sc->robots.poses);
	assert_true(sc->sim.time_limit_s == time_limit);
	assert_true(sc->object.radius == 0.225);
	assert_true(sc->object.height == 0.2);
	assert_true(sc->home.radius == 0.25);
	assert_true(sc->home.height == 0.1);
	assert_int_equal(scenario_validate(sc, &err), 0);

	if (scenario_place_robots(sc, sc->sim.seed, &err))
		fail_msg("%s", scenario_error_format(&err, msg, sizeof(msg)));
	fixture_assert_in_start_area(sc);
	fixture_assert_clear(sc, SCENARIO_PLACE_CLEARANCE_M - 1e-9);
	if (scenario_validate(sc, &err))
		fail_msg("%s", scenario_error_format(&err, msg, sizeof(msg)));
	return sc;
}

/* Floor area left free: the arena less blocks and walls (none of which
 * overlap in the shipped files). */
static double free_area(const struct scenario *sc)
{
	double area = sc->arena.width * sc->arena.height;
	size_t i;

	for (i = 0; i < sc->block_count; i++)
		area -= (sc->blocks[i].x1 - sc->blocks[i].x0) *
			(sc->blocks[i].y1 - sc->blocks[i].y0);
	for (i = 0; i < sc->wall_count; i++)
		area -= sc->walls[i].thickness *
			hypot(sc->walls[i].x1 - sc->walls[i].x0,
			      sc->walls[i].y1 - sc->walls[i].y0);
	return area;
}

/* 1 when the segment a-b crosses the axis-aligned box (slab test). */
static int segment_crosses_box(double ax, double ay, double bx, double by,
			       double x0, double y0, double x1, double y1)
{
	double t0 = 0.0, t1 = 1.0, d[2] = { bx - ax, by - ay };
	double a[2] = { ax, ay }, lo[2] = { x0, y0 }, hi[2] = { x1, y1 };
	int k;

	for (k = 0; k < 2; k++) {
		double ta, tb, tmp;

		if (d[k] == 0.0) {
			if (a[k] < lo[k] || a[k] > hi[k])
				return 0;
			continue;
		}
		ta = (lo[k] - a[k]) / d[k];
		tb = (hi[k] - a[k]) / d[k];
		if (ta > tb) {
			tmp = ta;
			ta = tb;
			tb = tmp;
		}
		t0 = ta > t0 ? ta : t0;
		t1 = tb < t1 ? tb : t1;
		if (t0 > t1)
			return 0;
	}
	return 1;
}

/* An axis-aligned wall as a box. */
static void wall_box(const struct scenario_wall *w, double box[4])
{
	double h = 0.5 * w->thickness;

	box[0] = fmin(w->x0, w->x1) - (w->x0 == w->x1 ? h : 0.0);
	box[1] = fmin(w->y0, w->y1) - (w->y0 == w->y1 ? h : 0.0);
	box[2] = fmax(w->x0, w->x1) + (w->x0 == w->x1 ? h : 0.0);
	box[3] = fmax(w->y0, w->y1) + (w->y0 == w->y1 ? h : 0.0);
}

/* 1 when some wall or block lies between (x, y) and every point of the
 * object's rim sampled at 64 angles: the object is out of sight. */
static int object_hidden_from(const struct scenario *sc, double x, double y)
{
	int k;

	for (k = 0; k < 64; k++) {
		double a = 2.0 * FIXTURE_PI * k / 64.0;
		double ox = sc->object.x + sc->object.radius * cos(a);
		double oy = sc->object.y + sc->object.radius * sin(a);
		int hidden = 0;
		size_t i;

		for (i = 0; i < sc->block_count && !hidden; i++)
			hidden = segment_crosses_box(x, y, ox, oy,
						     sc->blocks[i].x0,
						     sc->blocks[i].y0,
						     sc->blocks[i].x1,
						     sc->blocks[i].y1);
		for (i = 0; i < sc->wall_count && !hidden; i++) {
			double b[4];

			wall_box(&sc->walls[i], b);
			hidden = segment_crosses_box(x, y, ox, oy, b[0], b[1],
						     b[2], b[3]);
		}
		if (!hidden)
			return 0;
	}
	return 1;
}

static void assert_object_hidden_from_robots(const struct scenario *sc)
{
	size_t i;

	for (i = 0; i < sc->robots.count; i++)
		if (!object_hidden_from(sc, sc->robots.poses[i].x,
					sc->robots.poses[i].y))
			fail_msg("robot %zu at (%g, %g) can see the object", i,
				 sc->robots.poses[i].x, sc->robots.poses[i].y);
}

static void test_exp1_open_arena(void **state)
{
	struct scenario *sc = load_and_place("exp1.yaml", 6, 3600.0);
	struct scenario_error err;

	(void)state;
	assert_string_equal(sc->name, "exp1");
	assert_true(free_area(sc) == 16.0);
	assert_int_equal(sc->wall_count + sc->block_count, 0);
	assert_true(sc->object.mass == 1.0);
	/* Object near the bottom-right corner, Home in the top-left one. */
	assert_true(sc->object.x > 3.0 && sc->object.y < 1.0);
	assert_true(sc->home.x < 1.0 && sc->home.y > 3.0);
	/* The thesis's largest group, 12 robots, fits as well. */
	assert_int_equal(scenario_set_robot_count(sc, 12, &err), 0);
	assert_int_equal(scenario_place_robots(sc, 5, &err), 0);
	fixture_assert_clear(sc, SCENARIO_PLACE_CLEARANCE_M - 1e-9);
	scenario_free(sc);
}

static void test_exp2_l_corridor(void **state)
{
	struct scenario *sc = load_and_place("exp2.yaml", 8, 3600.0);
	const struct scenario_block *b;

	(void)state;
	assert_true(sc->arena.width == 8.0 && sc->arena.height == 8.0);
	assert_int_equal(sc->block_count, 1);
	b = &sc->blocks[0];
	assert_true(b->x1 - b->x0 == 5.0 && b->y1 - b->y0 == 5.0);
	assert_true(fabs(free_area(sc) - 39.0) < 1e-9);
	assert_true(sc->arena.wall_height == 0.2 && b->height == 0.2);
	assert_true(sc->object.mass == 2.0);
	assert_false(object_hidden_from(sc, sc->object.x - 3.0, sc->object.y));
	assert_object_hidden_from_robots(sc);
	assert_true(object_hidden_from(sc, sc->home.x, sc->home.y));
	scenario_free(sc);
}

static void test_exp3_unicursal(void **state)
{
	struct scenario *sc = load_and_place("exp3.yaml", 16, 10800.0);
	size_t i;

	(void)state;
	assert_true(sc->arena.width * sc->arena.height == 96.0);
	assert_true(fabs(free_area(sc) - 86.0) < 1e-9);
	for (i = 0; i < sc->wall_count; i++)
		assert_true(sc->walls[i].height == 0.6);
	assert_true(sc->arena.wall_height == 0.6);
	assert_true(sc->object.mass == 2.0);
	assert_object_hidden_from_robots(sc);
	scenario_free(sc);
}

/* exp3 with two random deaths: the same world, and only the faults added. */
static void test_exp3_faults(void **state)
{
	struct scenario *sc = load_and_place("exp3-faults.yaml", 16, 10800.0);
	struct scenario *plain = load_and_place("exp3.yaml", 16, 10800.0);
	size_t i;

	(void)state;
	assert_int_equal(sc->wall_count, plain->wall_count);
	for (i = 0; i < sc->wall_count; i++)
		assert_memory_equal(&sc->walls[i], &plain->walls[i],
				    offsetof(struct scenario_wall, src));
	assert_true(sc->object.x == plain->object.x);
	assert_true(sc->object.y == plain->object.y);
	assert_true(sc->home.x == plain->home.x);
	assert_true(sc->home.y == plain->home.y);
	assert_true(sc->sensors.camera.range_m == 8.0);
	assert_int_equal(sc->faults.count, 0);
	assert_int_equal(sc->faults.random_deaths, 2);
	assert_true(sc->faults.random_from_s == 120.0);
	assert_true(sc->faults.random_until_s == 3600.0);
	assert_int_equal(plain->faults.random_deaths, 0);
	scenario_free(plain);
	scenario_free(sc);
}

static void test_exp4_maze(void **state)
{
	struct scenario *sc = load_and_place("exp4.yaml", 16, 10800.0);

	(void)state;
	assert_true(sc->wall_count >= 10);
	/* Home on the left, the object on the far right. */
	assert_true(sc->home.x < 1.0);
	assert_true(sc->object.x > sc->arena.width - 1.5);
	assert_object_hidden_from_robots(sc);
	scenario_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_exp1_open_arena),
		cmocka_unit_test(test_exp2_l_corridor),
		cmocka_unit_test(test_exp3_unicursal),
		cmocka_unit_test(test_exp3_faults),
		cmocka_unit_test(test_exp4_maze),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
