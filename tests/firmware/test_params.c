/*
 * test_params.c - fw_params_default() is the table in docs/firmware.md
 * ("Parameters"), value for value, Table 4.1 of the thesis included; and
 * the per-robot random numbers are what fw_params.h promises.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "fw_params.h"

#define EQ(field, value) assert_true(p.field == (value))

static void defaults_are_the_documented_ones(void **state)
{
	struct fw_params p = fw_params_default();

	(void)state;
	EQ(cruise_pwm, 440);
	EQ(push_pwm, 440);
	EQ(turn_pwm, 350);
	EQ(wait_turn_pwm, 150);
	EQ(steer_pwm_per_rad, 500.0f);
	EQ(scan_duration_s, 2.7f);
	EQ(braitenberg_pwm_per_weight, 880.0f / 70000.0f);
	EQ(ir_floor, 30);
	EQ(ir_contact, 2000);
	EQ(walk_straight_min_s, 10.0f);
	EQ(walk_straight_max_s, 30.0f);
	EQ(walk_turn_min_s, 0.4f);
	EQ(walk_turn_max_s, 1.5f);
	EQ(walk_wall_m, 0.4f);
	EQ(walk_room_bias, 0.75f);
	EQ(follow_share, 1.0f);
	EQ(follow_wall_m, 0.5f);
	EQ(follow_lost_m, 1.2f);
	EQ(follow_turn_rad, 0.6f);
	EQ(corridor_centre_rad, 0.3f);
	EQ(corridor_sonar_max_m, 2.5f);
	EQ(guide_wall_clearance_m, 0.6f);
	EQ(guide_centred_frac, 0.33f);
	EQ(object_reached_frac, 0.8f);
	EQ(home_diameter_m, 0.5f);
	EQ(robot_diameter_m, 0.128f);
	EQ(object_diameter_m, 0.45f);
	EQ(push_check_s, 12.0f);
	EQ(goal_beside_hidden, 1);
	EQ(check_backoff_s, 2.5f);
	EQ(move_around_min_s, 3.0f);
	EQ(move_around_max_s, 8.0f);
	EQ(move_around_bearing_rad, 0.4f);
	EQ(move_around_backoff_s, 1.0f);
	EQ(move_around_max_frac, 0.7f);
	EQ(circle_to_goal, 1);
	EQ(face_first, 1);
	EQ(approach_timeout_s, 40.0f);
	EQ(target_lost_s, 2.0f);
	EQ(search_timeout_s, 180.0f);
	EQ(search_turn_s, 2.7f);
	EQ(guide_spacing_home_m, 6.0f);
	EQ(guide_spacing_m, 5.5f);
	EQ(guide_join_m, 1.0f);
	EQ(guide_at_object_m, 0.0f);
	EQ(los_margin_px, 2);
	EQ(abandon_on_any_robot, 0);
	EQ(explore_goal_timeout_s, 900.0f);
	EQ(join_when_goal_near, 1);
	EQ(join_near_m, 1.5f);
	EQ(door_stand_m, 0.0f);
	EQ(door_backout_s, 0.0f);
	EQ(guide_walk_s, 0.0f);
	EQ(lead_s, 8.0f);
	EQ(lead_max, 1);
	EQ(guide_stall_s, 300.0f);
	EQ(guide_stall_m, 2.0f);
	/* Issue #10's behaviours: trail repair, a guide's wait, the
	 * abandon cap, pushing off walls and wall following to the object
	 * are off; resting, waiting in the line of sight and keeping the
	 * goal are on. */
	EQ(rest_s, 30.0f);
	EQ(rest_crowd_robots, 3);
	EQ(rest_near_frac, 0.5f);
	EQ(rest_ahead_robots, 0);
	EQ(rest_stand, 0);
	EQ(trail_repair_s, 0.0f);
	EQ(push_unseen_s, 0.0f);
	EQ(blind_retrace_s, 0.0f);
	EQ(wall_behind_m, 0.0f);
	EQ(push_goal_gain, 0.0f);
	EQ(guide_wait_max_s, 0.0f);
	EQ(abandon_max, 0);
	EQ(keep_goal, 1);
	EQ(check_unsure_robot_m, 1.5f);
	EQ(check_unsure_max, 1);
	EQ(abandon_wait_s, 20.0f);
	EQ(push_wall_m, 0.0f);
	EQ(push_wall_offset_rad, 0.0f);
	EQ(seek_follow_share, 0.0f);
	EQ(follow_max_s, 0.0f);
	EQ(seek_follow_after_s, 0.0f);
	EQ(seek_follow_s, 0.0f);
	EQ(seek_follow_first, 0);
	EQ(trail_seek_m, 0.0f);
	EQ(trail_pass_s, 40.0f);
}

/* Thesis Table 4.1, rows IR1..IR9, columns Motor 1 and Motor 2. */
static void braitenberg_weights_are_table_4_1(void **state)
{
	static const float table[FW_BRAITENBERG_ROWS][2] = {
		{ -20000, 40000 }, { -30000, 50000 },  { -70000, 60000 },
		{ 60000, -70000 }, { 50000, -30000 },  { 40000, -20000 },
		{ -5000, -5000 },  { -10000, -10000 }, { -5000, -5000 },
	};
	struct fw_params p = fw_params_default();
	int i;

	(void)state;
	for (i = 0; i < FW_BRAITENBERG_ROWS; i++) {
		assert_true(p.braitenberg_weights[i][FW_MOTOR_1] ==
			    table[i][0]);
		assert_true(p.braitenberg_weights[i][FW_MOTOR_2] ==
			    table[i][1]);
	}
}

/* Uniform in [lo, hi): over many draws, within range and spread over it;
 * the coin gives both sides; a seed gives one sequence. */
static void rng_ranges_and_coins(void **state)
{
	struct fw_rng a, b;
	int i, low = 0, high = 0, heads = 0;

	(void)state;
	fw_rng_seed(&a, 5);
	fw_rng_seed(&b, 5);
	for (i = 0; i < 1000; i++) {
		float u = fw_rng_range(&a, 2.0f, 4.0f);
		int8_t s = fw_rng_sign(&a);

		assert_true(u >= 2.0f && u < 4.0f);
		low += u < 2.5f;
		high += u >= 3.5f;
		assert_true(s == 1 || s == -1);
		heads += s == 1;
	}
	assert_true(low > 150 && high > 150);
	assert_true(heads > 400 && heads < 600);
	fw_rng_seed(&a, 5);
	assert_int_equal(fw_rng_next(&a), fw_rng_next(&b));
	assert_int_equal(fw_rng_next(&a), fw_rng_next(&b));
	assert_true(fw_rng_next(&a) != fw_rng_next(&a));
	fw_rng_seed(&b, 6);
	fw_rng_seed(&a, 5);
	assert_true(fw_rng_next(&a) != fw_rng_next(&b));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(defaults_are_the_documented_ones),
		cmocka_unit_test(braitenberg_weights_are_table_4_1),
		cmocka_unit_test(rng_ranges_and_coins),
	};

	return cmocka_run_group_tests_name("params", tests, NULL, NULL);
}
