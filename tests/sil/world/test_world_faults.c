/*
 * test_world_faults.c - the world's side of faults: a dead robot's wheels
 * no longer move it and its shell keeps its colour; a slipping wheel makes
 * a robot driven straight turn toward that wheel's side.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define DT 0.01

struct fixture {
	struct scenario *sc;
	struct world *w;
};

static int setup(void **state)
{
	static struct fixture f;
	char err[256] = "";

	f.sc = wts_new(10.0, 10.0, 1);
	f.sc->robots.poses[0].x = 2.0;
	f.sc->robots.poses[0].y = 5.0;
	f.sc->robots.poses[0].yaw = 0.0;
	f.w = world_create(f.sc, err, sizeof(err));
	if (!f.w)
		fail_msg("world_create: %s", err);
	*state = &f;
	return 0;
}

static int teardown(void **state)
{
	struct fixture *f = *state;

	world_destroy(f->w);
	wts_free(f->sc);
	return 0;
}

static void run(struct world *w, double seconds)
{
	int steps = (int)lround(seconds / DT), i;

	for (i = 0; i < steps; i++)
		world_step(w, DT);
}

static void test_dead_robot_does_not_move(void **state)
{
	struct fixture *f = *state;
	struct world_pose a, b;

	world_set_wheels(f->w, 0, 800, 800);
	run(f->w, 1.0);
	a = world_robot_pose(f->w, 0);
	assert_true(a.x > 2.1); /* it was driving: 0.24 m/s */
	assert_int_equal(world_robot_dead(f->w, 0), 0);

	world_kill_robot(f->w, 0);
	assert_int_equal(world_robot_dead(f->w, 0), 1);
	run(f->w, 0.5); /* it brakes within its traction */
	a = world_robot_pose(f->w, 0);
	world_set_wheels(f->w, 0, HAL_WHEEL_PWM_MAX, -HAL_WHEEL_PWM_MAX);
	world_set_wheel_factors(f->w, 0, 2.0, 2.0);
	run(f->w, 3.0);
	b = world_robot_pose(f->w, 0);
	assert_true(fabs(b.x - a.x) < 1e-6);
	assert_true(fabs(b.y - a.y) < 1e-6);
	assert_true(fabs(b.yaw - a.yaw) < 1e-6);
}

static void test_dead_robot_keeps_its_shell(void **state)
{
	struct fixture *f = *state;
	const struct scene *sc;

	world_set_shell(f->w, 0, HAL_SHELL_ORANGE);
	world_kill_robot(f->w, 0);
	world_set_shell(f->w, 0, HAL_SHELL_GREEN);
	sc = world_scene(f->w);
	assert_int_equal(sc->robots[0].colour, SCENE_ORANGE);
}

/* Both wheels commanded the same, the left one slipping at half speed:
 * the right wheel is faster, so the robot turns left (counter-clockwise)
 * at (v_r - v_l) / axle. */
static void test_slipping_wheel_turns_the_robot(void **state)
{
	struct fixture *f = *state;
	struct world_pose a, b;
	double v = 500.0 * WORLD_KHEPERA_TOP_SPEED_MPS / HAL_WHEEL_PWM_MAX;
	double rate = (v - 0.5 * v) / WORLD_KHEPERA_AXLE_M; /* 0.84 rad/s */

	world_set_wheel_factors(f->w, 0, 0.5, 1.0);
	world_set_wheels(f->w, 0, 500, 500);
	run(f->w, 0.5);
	a = world_robot_pose(f->w, 0);
	run(f->w, 1.0);
	b = world_robot_pose(f->w, 0);
	assert_true(b.yaw - a.yaw > 0.9 * rate);
	assert_true(b.yaw - a.yaw < 1.1 * rate);

	/* Sound again: straight on. */
	world_set_wheel_factors(f->w, 0, 1.0, 1.0);
	run(f->w, 0.5);
	a = world_robot_pose(f->w, 0);
	run(f->w, 1.0);
	b = world_robot_pose(f->w, 0);
	assert_true(fabs(b.yaw - a.yaw) < 1e-3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_dead_robot_does_not_move,
						setup, teardown),
		cmocka_unit_test_setup_teardown(test_dead_robot_keeps_its_shell,
						setup, teardown),
		cmocka_unit_test_setup_teardown(
			test_slipping_wheel_turns_the_robot, setup, teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
