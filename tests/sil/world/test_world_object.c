/*
 * test_world_object.c - the object on the floor: still when untouched,
 * moved by several robots pushing by contact, hardly by one, stopped by
 * Home and walls; world_object_at_home() at the rims' touch.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define OBJ_R 0.225

static void test_still_when_untouched(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	struct world_pose p;

	(void)state;
	sc->object.x = 3.0;
	sc->object.y = 3.0;
	sc->robots.poses[0] = (struct scenario_pose){ 1.0, 1.0, 0.0, { 0, 0 } };
	w = wts_make_world(sc);
	world_set_wheels(w, 0, 400, 380); /* a robot busy elsewhere */
	wts_run(w, 5.0);
	p = world_object_pose(w);
	assert_true(p.x == 3.0 && p.y == 3.0 && p.yaw == 0.0);
	world_destroy(w);
	wts_free(sc);
}

/*
 * n robots abreast, 0.14 m apart, touching the object's west rim and
 * facing east at the given PWM; returns how far the object went east in
 * the given time.
 */
static double push(size_t n, double mass, int16_t pwm, double seconds)
{
	struct scenario *sc = wts_new(8.0, 4.0, n);
	struct world *w;
	double moved;
	size_t i;

	sc->object.x = 2.0;
	sc->object.y = 2.0;
	sc->object.mass = mass;
	sc->home.x = 7.5;
	sc->home.y = 3.5;
	for (i = 0; i < n; i++) {
		double dy = 0.14 * ((double)i - 0.5 * (double)(n - 1));
		double reach = OBJ_R + KHEPERA_RADIUS_M + 0.002;

		sc->robots.poses[i].x = 2.0 - sqrt(reach * reach - dy * dy);
		sc->robots.poses[i].y = 2.0 + dy;
		sc->robots.poses[i].yaw = 0.0;
	}
	w = wts_make_world(sc);
	for (i = 0; i < n; i++)
		world_set_wheels(w, i, pwm, pwm);
	wts_run(w, seconds);
	moved = world_object_pose(w).x - 2.0;
	assert_true(fabs(world_object_pose(w).y - 2.0) < 0.05);
	world_destroy(w);
	wts_free(sc);
	return moved;
}

static void test_one_robot_cannot_push_2kg(void **state)
{
	(void)state;
	/* traction 0.75 * 0.69 kg * g = 5.1 N < 0.4 * 2 kg * g = 7.8 N */
	assert_true(fabs(push(1, 2.0, 440, 5.0)) < 0.01);
	assert_true(fabs(push(1, 2.0, 1000, 5.0)) < 0.01);
}

static void test_several_robots_push_2kg(void **state)
{
	double two, three;

	(void)state;
	two = push(2, 2.0, 440, 5.0);
	three = push(3, 2.0, 440, 5.0);
	/* 10.2 N and 15.2 N beat 7.8 N: close to cruise speed, 0.132 m/s */
	assert_true(two > 0.4);
	assert_true(three > 0.5);
	assert_true(three < 0.132 * 5.0 + 0.01);
}

static void test_one_robot_pushes_light_object(void **state)
{
	(void)state;
	/* 0.4 * 1 kg * g = 3.9 N < 5.1 N: experiment 1's object */
	assert_true(push(1, 1.0, 440, 5.0) > 0.3);
}

static void test_at_home_when_rims_touch(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	double touch = OBJ_R + 0.25;
	double hx, hy;

	(void)state;
	sc->home.x = 4.0;
	sc->home.y = 3.0;
	sc->object.x = 2.0;
	sc->object.y = 3.0;
	hx = sc->home.x;
	hy = sc->home.y;
	w = wts_make_world(sc);
	assert_false(world_object_at_home(w));
	world_place_object(w, (struct world_pose){ hx - touch - 0.01, hy, 0 });
	assert_false(world_object_at_home(w));
	world_place_object(w, (struct world_pose){ hx - touch - 0.004, hy, 0 });
	assert_true(world_object_at_home(w));
	world_place_object(w, (struct world_pose){ hx, hy + touch, 0 });
	assert_true(world_object_at_home(w));
	world_place_object(w, (struct world_pose){ hx, hy + touch + 0.2, 0 });
	assert_false(world_object_at_home(w));
	world_destroy(w);
	wts_free(sc);
}

/* Three robots push the object east into Home: it touches and stops,
 * Home being solid. */
static void test_pushed_into_home(void **state)
{
	struct scenario *sc = wts_new(6.0, 4.0, 3);
	struct world *w;
	int steps = 0;
	size_t i;
	double x;

	(void)state;
	sc->object.x = 2.0;
	sc->object.y = 2.0;
	sc->home.x = 2.0 + OBJ_R + 0.25 + 0.2;
	sc->home.y = 2.0;
	for (i = 0; i < 3; i++) {
		double dy = 0.14 * ((double)i - 1.0);
		double reach = OBJ_R + KHEPERA_RADIUS_M + 0.002;

		sc->robots.poses[i].x = 2.0 - sqrt(reach * reach - dy * dy);
		sc->robots.poses[i].y = 2.0 + dy;
	}
	w = wts_make_world(sc);
	for (i = 0; i < 3; i++)
		world_set_wheels(w, i, 440, 440);
	while (!world_object_at_home(w) && steps * WTS_DT < 10.0) {
		world_step(w, WTS_DT);
		steps++;
	}
	assert_true(world_object_at_home(w));
	/* 0.2 m at no more than 0.132 m/s */
	assert_true(steps * WTS_DT > 1.0);
	wts_run(w, 2.0);
	x = world_object_pose(w).x;
	assert_true(world_object_at_home(w));
	assert_true(x < sc->home.x - OBJ_R - 0.25 + 0.002);
	world_destroy(w);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_still_when_untouched),
		cmocka_unit_test(test_one_robot_cannot_push_2kg),
		cmocka_unit_test(test_several_robots_push_2kg),
		cmocka_unit_test(test_one_robot_pushes_light_object),
		cmocka_unit_test(test_at_home_when_rims_touch),
		cmocka_unit_test(test_pushed_into_home),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
