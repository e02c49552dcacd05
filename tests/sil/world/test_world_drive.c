/*
 * test_world_drive.c - the wheel model: speed linear in PWM, turning in
 * place at the axle's rate, clamping, and walls stopping a robot.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

/* Forward speed at a fixed PWM once the robot is up to speed. */
static double measured_speed(struct world *w, int16_t pwm)
{
	struct world_pose a, b;

	world_place_robot(w, 0, (struct world_pose){ 2.0, 5.0, 0.0 });
	world_set_wheels(w, 0, pwm, pwm);
	wts_run(w, 0.5);
	a = world_robot_pose(w, 0);
	wts_run(w, 2.0);
	b = world_robot_pose(w, 0);
	assert_true(fabs(b.y - a.y) < 1e-3); /* straight */
	assert_true(fabs(b.yaw) < 1e-3);
	return (b.x - a.x) / 2.0;
}

static void test_speed_linear_in_pwm(void **state)
{
	struct wts_fixture *f = *state;
	double v440 = measured_speed(f->w, 440);
	double v1000 = measured_speed(f->w, 1000);
	double v200 = measured_speed(f->w, 200);

	assert_true(fabs(v440 - 0.132) < 0.132 * 0.02);
	assert_true(fabs(v1000 - 0.3) < 0.3 * 0.02);
	assert_true(fabs(v200 - 0.06) < 0.06 * 0.02);
	/* out of range is clamped */
	assert_true(fabs(measured_speed(f->w, 3000) - v1000) < 1e-6);
	/* backwards */
	assert_true(fabs(measured_speed(f->w, -440) + 0.132) < 0.132 * 0.02);
}

static void test_stopped_robot_stays(void **state)
{
	struct wts_fixture *f = *state;
	struct world_pose p;

	world_place_robot(f->w, 0, (struct world_pose){ 3.0, 4.0, 1.0 });
	world_set_wheels(f->w, 0, 0, 0);
	wts_run(f->w, 1.0);
	p = world_robot_pose(f->w, 0);
	assert_true(fabs(p.x - 3.0) < 1e-9);
	assert_true(fabs(p.y - 4.0) < 1e-9);
	assert_true(fabs(p.yaw - 1.0) < 1e-9);
}

static double wrap(double a)
{
	while (a > 3.14159265358979323846)
		a -= 2.0 * 3.14159265358979323846;
	while (a <= -3.14159265358979323846)
		a += 2.0 * 3.14159265358979323846;
	return a;
}

static void test_turn_in_place(void **state)
{
	struct wts_fixture *f = *state;
	/* wheels at +-0.15 m/s, 0.0889 m apart */
	double expected = 2.0 * 0.15 / WORLD_KHEPERA_AXLE_M;
	const int one_s = (int)lround(1.0 / WTS_DT);
	struct world_pose start, p, last;
	double turned = 0.0;
	int i;

	world_place_robot(f->w, 0, (struct world_pose){ 5.0, 5.0, 0.0 });
	world_set_wheels(f->w, 0, -500, 500);
	wts_run(f->w, 0.5);
	start = world_robot_pose(f->w, 0);
	last = start;
	for (i = 0; i < 2 * one_s; i++) {
		world_step(f->w, WTS_DT);
		p = world_robot_pose(f->w, 0);
		turned += wrap(p.yaw - last.yaw);
		last = p;
	}
	assert_true(fabs(turned / 2.0 - expected) < expected * 0.02);
	/* in place: the centre does not wander */
	assert_true(hypot(p.x - start.x, p.y - start.y) < 1e-3);

	/* the other way round */
	world_set_wheels(f->w, 0, 500, -500);
	wts_run(f->w, 0.5);
	last = world_robot_pose(f->w, 0);
	turned = 0.0;
	for (i = 0; i < one_s; i++) {
		world_step(f->w, WTS_DT);
		p = world_robot_pose(f->w, 0);
		turned += wrap(p.yaw - last.yaw);
		last = p;
	}
	assert_true(fabs(turned + expected) < expected * 0.02);
}

/* A differential command curves: radius v / omega. */
static void test_arc(void **state)
{
	struct wts_fixture *f = *state;
	double v = 0.5 * (0.09 + 0.15),
	       omega = (0.15 - 0.09) / WORLD_KHEPERA_AXLE_M;
	struct world_pose a, b;

	world_place_robot(f->w, 0, (struct world_pose){ 5.0, 5.0, 0.0 });
	world_set_wheels(f->w, 0, 300, 500);
	wts_run(f->w, 0.5);
	a = world_robot_pose(f->w, 0);
	wts_run(f->w, 1.0);
	b = world_robot_pose(f->w, 0);
	/* chord of an arc of radius v/omega swept through omega * 1 s */
	assert_true(fabs(hypot(b.x - a.x, b.y - a.y) -
			 2.0 * v / omega * sin(0.5 * omega)) < 0.005);
	assert_true(fabs(wrap(b.yaw - a.yaw) - omega) < omega * 0.02);
}

static void test_wall_stops_robot(void **state)
{
	struct wts_fixture *f = *state;
	struct world_pose p;

	/* the east boundary wall's inner face is at x = 10 */
	world_place_robot(f->w, 0, (struct world_pose){ 9.5, 5.0, 0.0 });
	world_set_wheels(f->w, 0, 1000, 1000);
	wts_run(f->w, 4.0);
	p = world_robot_pose(f->w, 0);
	assert_true(p.x < 10.0 - KHEPERA_RADIUS_M + 0.003);
	assert_true(p.x > 10.0 - KHEPERA_RADIUS_M - 0.003);
	world_set_wheels(f->w, 0, 0, 0);
}

static void test_interior_wall_stops_robot(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	struct world_pose p;

	(void)state;
	wts_add_wall(sc, 3.0, 1.0, 3.0, 5.0); /* faces at x = 2.975, 3.025 */
	sc->robots.poses[0].x = 2.0;
	sc->robots.poses[0].y = 3.0;
	w = wts_make_world(sc);
	world_set_wheels(w, 0, 600, 600);
	wts_run(w, 8.0);
	p = world_robot_pose(w, 0);
	assert_true(fabs(p.x - (2.975 - KHEPERA_RADIUS_M)) < 0.003);
	world_destroy(w);
	wts_free(sc);
}

static void test_out_of_range_robot_ignored(void **state)
{
	struct wts_fixture *f = *state;
	struct world_pose p = world_robot_pose(f->w, 7);

	world_set_wheels(f->w, 7, 1000, 1000);
	world_set_shell(f->w, 7, HAL_SHELL_ORANGE);
	assert_true(p.x == 0.0 && p.y == 0.0 && p.yaw == 0.0);
	assert_int_equal(world_robot_count(f->w), 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_speed_linear_in_pwm,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(test_stopped_robot_stays,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(test_turn_in_place,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(test_arc, wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test_setup_teardown(test_wall_stops_robot,
						wts_setup_one_robot,
						wts_teardown),
		cmocka_unit_test(test_interior_wall_stops_robot),
		cmocka_unit_test_setup_teardown(test_out_of_range_robot_ignored,
						wts_setup_one_robot,
						wts_teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
