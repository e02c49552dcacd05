/*
 * test_guide_transitions.c - every transition of Guide Mode (guide_table),
 * driven by what the robot sees through the fake HAL.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "rig.h"

static uint8_t covered[GUIDE_TRANSITION_COUNT];

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void expect(uint8_t from, uint8_t event)
{
	rig_expect_transition(&guide_table, &r.fw.guide.rec, from, event,
			      covered);
}

static void see_object_at(float distance_m)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, distance_m);
}

static void see_home_at(float distance_m)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.0f, 0.5f, distance_m);
}

static void explore_sees_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	see_object_at(4.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_OBJECT, GUIDE_EV_OBJECT_SEEN);
}

static void approach_object_loses_it(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	rig_run(&r, r.fw.params.target_lost_s + 0.2);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_LOST);
}

static void approach_object_reaches_it(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	see_object_at(0.3f);
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_REACHED);
}

static void approach_object_times_out(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	see_object_at(4.0f);
	rig_run(&r, r.fw.params.approach_timeout_s - 1.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_OBJECT);
	rig_run_until_transition(&r, &r.fw.guide.rec, 1.5);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_TIMEOUT);
}

static void check_sees_goal_and_joins_pushers(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	see_object_at(0.3f);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 2, 4);
	rig_step(&r, 0.05);
	expect(GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_GOAL_SEEN);
	/* Done means Push Mode from the start. */
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
}

static void check_sees_no_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	see_object_at(0.3f);
	rig_run(&r, r.fw.params.scan_duration_s - 0.2);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_CHECK_HOME_OBJECT);
	rig_run(&r, 0.4);
	expect(GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_NO_GOAL);
}

static void explore_for_goal_sees_guide(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f,
			    r.fw.params.guide_spacing_m + 1.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN);
}

static void explore_for_goal_finds_trail_already_here(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f,
			    r.fw.params.guide_spacing_m - 0.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_false(fw_is_guide(&r.fw));
}

/* The thesis's rule (join_when_goal_near = 0): a near goal is approached
 * like any other. */
static void explore_for_goal_near_goal_approached_as_thesis(void **state)
{
	(void)state;
	r.fw.params.join_when_goal_near = 0;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f,
			    r.fw.params.guide_spacing_m - 0.5f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
	assert_int_equal(r.fw.mode.rec.state, MODE_GUIDE);
}

/* explore_goal_timeout_s = 0: the thesis's explorer never gives up. */
static void explore_for_goal_never_gives_up_as_thesis(void **state)
{
	(void)state;
	r.fw.params.explore_goal_timeout_s = 0.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_run(&r, 2000.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_GOAL);
}

static void explore_for_goal_gives_up(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_run(&r, r.fw.params.explore_goal_timeout_s + 0.5);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_TIMEOUT);
}

static void approach_goal_abandons_for_robot_in_sight(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(5.0f);
	/* A robot nearer than Home, right in front of it. */
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 1.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT);
}

static void approach_goal_ignores_robot_off_the_line(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(5.0f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.4f, 0.128f, 1.0f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
}

static void approach_goal_ignores_robot_behind_goal_unless_strict(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	/* Same bearing, but farther than Home: behind it, not in the way. */
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f,
			    r.fw.params.guide_spacing_home_m + 4.0f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
	/* The thesis's rule abandons for any robot seen with the goal. */
	r.fw.params.abandon_on_any_robot = 1;
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
}

static void approach_goal_loses_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	rig_run(&r, r.fw.params.target_lost_s + 0.2);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_LOST);
}

static void approach_goal_places_itself(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.5f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m - 0.8f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	assert_true(fw_is_guide(&r.fw));
}

/* Behind an earlier guide the spacing is the guides' own, shorter one. */
static void approach_goal_stands_nearer_to_a_guide(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f,
			    r.fw.params.guide_spacing_m + 0.6f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f,
			    r.fw.params.guide_spacing_m - 0.6f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_LIGHT_AND_TURN);
}

static void light_and_turn_sees_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_LIGHT_AND_TURN);
	rig_run(&r, 5.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_LIGHT_AND_TURN);
	assert_true(r.hal.left_pwm == -r.hal.right_pwm && r.hal.left_pwm != 0);
	see_object_at(4.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
}

static void follow_loses_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	rig_run(&r, r.fw.params.target_lost_s + 0.2);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_LOST);
}

static void follow_object_arrives(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.2f, 0.45f, 3.0f);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_FOLLOW_OBJECT);
	/* It turns toward the object but stays where it stands. */
	assert_true(r.hal.right_pwm > 0 && r.hal.left_pwm == -r.hal.right_pwm);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(r.fw.params.guide_join_m - 0.1f);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

static void every_transition_is_tested(void **state)
{
	(void)state;
	rig_assert_all_covered(&guide_table, covered);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(explore_sees_object, setup),
		cmocka_unit_test_setup(approach_object_loses_it, setup),
		cmocka_unit_test_setup(approach_object_reaches_it, setup),
		cmocka_unit_test_setup(approach_object_times_out, setup),
		cmocka_unit_test_setup(check_sees_goal_and_joins_pushers, setup),
		cmocka_unit_test_setup(check_sees_no_goal, setup),
		cmocka_unit_test_setup(explore_for_goal_sees_guide, setup),
		cmocka_unit_test_setup(explore_for_goal_finds_trail_already_here,
				       setup),
		cmocka_unit_test_setup(explore_for_goal_gives_up, setup),
		cmocka_unit_test_setup(
			explore_for_goal_near_goal_approached_as_thesis, setup),
		cmocka_unit_test_setup(explore_for_goal_never_gives_up_as_thesis,
				       setup),
		cmocka_unit_test_setup(approach_goal_abandons_for_robot_in_sight,
				       setup),
		cmocka_unit_test_setup(approach_goal_ignores_robot_off_the_line,
				       setup),
		cmocka_unit_test_setup(
			approach_goal_ignores_robot_behind_goal_unless_strict,
			setup),
		cmocka_unit_test_setup(approach_goal_loses_goal, setup),
		cmocka_unit_test_setup(approach_goal_places_itself, setup),
		cmocka_unit_test_setup(approach_goal_stands_nearer_to_a_guide,
				       setup),
		cmocka_unit_test_setup(light_and_turn_sees_object, setup),
		cmocka_unit_test_setup(follow_loses_object, setup),
		cmocka_unit_test_setup(follow_object_arrives, setup),
		cmocka_unit_test(every_transition_is_tested),
	};

	return cmocka_run_group_tests_name("guide transitions", tests, NULL,
					   NULL);
}
