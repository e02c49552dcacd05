/*
 * test_perception.c - what the camera's blobs mean to the controller.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "fake_hal.h"
#include "perception.h"

static struct hal h;
static struct fw_params p;
static struct percept pc;
static const int16_t no_echo[HAL_SONAR_COUNT] = { -1, -1, -1, -1, -1 };

static int setup(void **state)
{
	(void)state;
	fake_hal_init(&h);
	p = fw_params_default();
	return 0;
}

static void sense(void)
{
	percept_update(&pc, &p, h.ir, no_echo, &h.frame, 0.0);
}

static void object_cut_by_robots_counts_whole(void **state)
{
	(void)state;
	/* Object from 10 to 100, two robots in front of it. */
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 10, 39);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 50, 69);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 80, 100);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 40, 49);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 70, 79);
	sense();
	assert_true(pc.object.visible);
	assert_int_equal(pc.object.first_px, 10);
	assert_int_equal(pc.object.last_px, 100);
	assert_true(fabsf(pc.object.width_frac - 91.0f / 128.0f) < 1e-6f);
	assert_true(pc.object_reached == (pc.object.width_frac >=
					  p.object_reached_frac));
	/* The span's centre (55) is left of the image's (63.5): positive. */
	assert_true(pc.object.bearing_rad > 0.0f);
}

static void distance_follows_apparent_width(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_RED, 0.0f, 0.5f, 3.0f);
	sense();
	assert_true(pc.home.visible && pc.goal_is_home);
	assert_true(fabsf(pc.home.distance_m - 3.0f) < 0.3f);
	assert_true(fabsf(pc.home.bearing_rad) < 0.02f);
}

static void goal_is_home_before_any_guide(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 1.0f);
	sense();
	assert_true(pc.goal.visible && !pc.goal_is_home);
	assert_true(pc.goal.bearing_rad > 0.2f);
	fake_hal_add_target(&h, HAL_COLOUR_RED, -0.3f, 0.5f, 5.0f);
	sense();
	assert_true(pc.goal.visible && pc.goal_is_home);
	assert_true(pc.goal.bearing_rad < -0.2f);
}

static void nearest_guide_is_the_widest(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 3.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.3f, 0.128f, 1.0f);
	sense();
	assert_true(pc.guide.bearing_rad < 0.0f);
	assert_true(pc.guide.distance_m < 1.5f);
}

static void sonar_sides_and_nearest(void **state)
{
	const int16_t sonar[HAL_SONAR_COUNT] = { 120, 80, 30, -1, 200 };

	(void)state;
	percept_update(&pc, &p, h.ir, sonar, &h.frame, 0.0);
	assert_true(fabsf(pc.sonar_front_m - 0.30f) < 1e-6f);
	assert_true(fabsf(pc.sonar_left_m - 1.20f) < 1e-6f);
	assert_true(fabsf(pc.sonar_right_m - 2.00f) < 1e-6f);
	/* The front one is not a side. */
	assert_true(fabsf(pc.sonar_side_min_m - 0.80f) < 1e-6f);
	percept_update(&pc, &p, h.ir, no_echo, &h.frame, 0.0);
	assert_true(pc.sonar_side_min_m < 0.0f);
}

/* docs/firmware.md "Crowds, resting and repair": the robots counted in
 * front of the object are green blobs over its span that look nearer;
 * one over the image's centre is the robot a pusher drives into. */
static void robots_before_the_object(void **state)
{
	(void)state;
	/* The object 0.75 m ahead spans about px 35..92. */
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	/* In front of it, off centre. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.2f, 0.128f, 0.45f);
	/* Over its span but farther: behind it. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, -0.2f, 0.128f, 1.5f);
	/* Near, but well beside the object. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.48f, 0.128f, 0.45f);
	sense();
	assert_int_equal(pc.robots_before_object, 1);
	assert_false(pc.robot_ahead);

	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.4f);
	sense();
	assert_int_equal(pc.robots_before_object, 2);
	assert_true(pc.robot_ahead);

	/* No object in view: nothing is in front of it. */
	fake_hal_init(&h);
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.4f);
	sense();
	assert_int_equal(pc.robots_before_object, 0);
	assert_false(pc.robot_ahead);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(object_cut_by_robots_counts_whole, setup),
		cmocka_unit_test_setup(distance_follows_apparent_width, setup),
		cmocka_unit_test_setup(goal_is_home_before_any_guide, setup),
		cmocka_unit_test_setup(nearest_guide_is_the_widest, setup),
		cmocka_unit_test_setup(sonar_sides_and_nearest, setup),
		cmocka_unit_test_setup(robots_before_the_object, setup),
	};

	return cmocka_run_group_tests_name("perception", tests, NULL, NULL);
}
