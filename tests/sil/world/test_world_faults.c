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

static void test_dead_robot_does_not_move(void **state)
{
	struct wts_fixture *f = *state;
	struct world_pose a, b;

	world_set_wheels(f->w, 0, 800, 800);
	wts_run(f->w, 1.0);
	a = world_robot_pose(f->w, 0);
	assert_true(a.x > 2.1); /* it was driving: 0.24 m/s */
	assert_int_equal(world_robot_dead(f->w, 0), 0);

	world_kill_robot(f->w, 0);
	assert_int_equal(world_robot_dead(f->w, 0), 1);
	wts_run(f->w, 0.5); /* it brakes within its traction */
	a = world_robot_pose(f->w, 0);
	world_set_wheels(f->w, 0, HAL_WHEEL_PWM_MAX, -HAL_WHEEL_PWM_MAX);
	world_set_wheel_factors(f->w, 0, 2.0, 2.0);
	wts_run(f->w, 3.0);
	b = world_robot_pose(f->w, 0);
	assert_true(fabs(b.x - a.x) < 1e-6);
	assert_true(fabs(b.y - a.y) < 1e-6);
	assert_true(fabs(b.yaw - a.yaw) < 1e-6);
}

static void test_dead_robot_keeps_its_shell(void **state)
{
	struct wts_fixture *f = *state;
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
	struct wts_fixture *f = *state;
	struct world_pose a, b;
	double v = 500.0 * WORLD_KHEPERA_TOP_SPEED_MPS / HAL_WHEEL_PWM_MAX;
	double rate = (v - 0.5 * v) / WORLD_KHEPERA_AXLE_M; /* 0.84 rad/s */

	world_set_wheel_factors(f->w, 0, 0.5, 1.0);
	world_set_wheels(f->w, 0, 500, 500);
	wts_run(f->w, 0.5);
	a = world_robot_pose(f->w, 0);
	wts_run(f->w, 1.0);
	b = world_robot_pose(f->w, 0);
	assert_true(b.yaw - a.yaw > 0.9 * rate);
	assert_true(b.yaw - a.yaw < 1.1 * rate);

	/* Sound again: straight on. */
	world_set_wheel_factors(f->w, 0, 1.0, 1.0);
	wts_run(f->w, 0.5);
	a = world_robot_pose(f->w, 0);
	wts_run(f->w, 1.0);
	b = world_robot_pose(f->w, 0);
	assert_true(fabs(b.yaw - a.yaw) < 1e-3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_dead_robot_does_not_move,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(test_dead_robot_keeps_its_shell,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(
			test_slipping_wheel_turns_the_robot,
			wts_setup_one_robot, wts_teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
