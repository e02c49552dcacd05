/*
 * fw_params.c - the controller's defaults. docs/firmware.md lists each with
 * its source; keep the two in step.
 */
#include <string.h>

#include "fw_params.h"

/* Thesis Table 4.1, rows IR1..IR9, columns Motor 1, Motor 2. */
static const float table_4_1[FW_BRAITENBERG_ROWS][2] = {
	{ -20000.0f, 40000.0f }, { -30000.0f, 50000.0f },
	{ -70000.0f, 60000.0f }, { 60000.0f, -70000.0f },
	{ 50000.0f, -30000.0f }, { 40000.0f, -20000.0f },
	{ -5000.0f, -5000.0f },  { -10000.0f, -10000.0f },
	{ -5000.0f, -5000.0f },
};

struct fw_params fw_params_default(void)
{
	struct fw_params p;
	int i;

	/* A field this list forgets is 0, never whatever the stack held. */
	memset(&p, 0, sizeof(p));
	/* 2*pi rad/s on 21 mm wheels, the thesis's V-REP cap, is 0.132 m/s:
	 * 44 % of the Khepera III's 0.3 m/s. */
	p.cruise_pwm = 440;
	p.push_pwm = 440;
	p.turn_pwm = 350;
	p.wait_turn_pwm = 150;
	p.steer_pwm_per_rad = 500.0f;
	/* 350 PWM = 0.105 m/s per wheel on an 88.9 mm axle: 2.36 rad/s. */
	p.scan_duration_s = 2.7f;

	for (i = 0; i < FW_BRAITENBERG_ROWS; i++) {
		p.braitenberg_weights[i][FW_MOTOR_1] = table_4_1[i][0];
		p.braitenberg_weights[i][FW_MOTOR_2] = table_4_1[i][1];
	}
	/* The largest weight at full activation is twice the cruise PWM. */
	p.braitenberg_pwm_per_weight = 2.0f * 440.0f / 70000.0f;
	p.ir_floor = 30;     /* about 12 cm on the Khepera III's curve */
	p.ir_contact = 2000; /* about 2 cm */

	p.walk_straight_min_s = 10.0f;
	p.walk_straight_max_s = 30.0f;
	p.walk_turn_min_s = 0.4f;
	p.walk_turn_max_s = 1.5f;
	p.walk_wall_m = 0.4f;
	p.walk_room_bias = 0.75f;
	p.follow_share = 1.0f;
	p.follow_wall_m = 0.5f;
	p.follow_lost_m = 1.2f;
	p.follow_turn_rad = 0.6f;
	/* Explorers walking to guides found doorways on the tuning maps but
	 * lost experiment 3 (docs/experiments.md): off. */
	p.trail_seek_m = 0.0f;
	p.trail_pass_s = 40.0f;

	p.object_reached_frac = 0.8f;
	p.home_diameter_m = 0.5f;
	p.robot_diameter_m = 0.128f;
	p.object_diameter_m = 0.45f;

	p.push_check_s = 12.0f;
	p.goal_beside_hidden = 1;
	p.check_backoff_s = 2.5f;
	p.move_around_min_s = 3.0f;
	p.move_around_max_s = 8.0f;
	p.move_around_bearing_rad = 0.4f;
	p.move_around_backoff_s = 1.0f;
	p.circle_to_goal = 1;
	p.move_around_max_frac = 0.7f;
	p.approach_timeout_s = 40.0f;
	p.face_first = 1;
	p.target_lost_s = 2.0f;
	p.search_timeout_s = 180.0f;
	p.search_turn_s = 2.7f;

	p.guide_spacing_home_m = 6.0f;
	p.guide_spacing_m = 5.5f;
	p.guide_join_m = 1.0f;
	p.guide_at_object_m = 0.0f;
	p.los_margin_px = 2;
	p.abandon_on_any_robot = 0;
	p.explore_goal_timeout_s = 900.0f;
	p.join_when_goal_near = 1;
	p.join_near_m = 1.5f;
	p.corridor_centre_rad = 0.3f;
	p.corridor_sonar_max_m = 2.5f;
	p.guide_centred_frac = 0.33f;
	p.guide_wall_clearance_m = 0.6f;
	p.door_stand_m = 0.0f;
	p.door_backout_s = 0.0f;
	p.guide_walk_s = 0.0f;
	p.lead_s = 8.0f;
	p.lead_max = 1;
	/* 120 s within 2 m lost the maze; 300 s within 2 m did not:
	 * docs/firmware.md */
	p.guide_stall_s = 300.0f;
	p.guide_stall_m = 2.0f;

	/* Issue #10's behaviours: those on by default were measured on
	 * exp1, exp2 and generated maps (docs/experiments.md, the ablation
	 * table); pushing off walls (push_wall_m) and walking to the
	 * object along walls (seek_follow_share) did worse: both off. */
	p.rest_s = 30.0f;
	p.rest_crowd_robots = 3;
	p.rest_near_frac = 0.5f;
	p.rest_ahead_robots = 0;
	p.rest_stand = 0;
	p.trail_repair_s = 0.0f;
	p.guide_wait_max_s = 0.0f;
	p.abandon_max = 0;
	p.abandon_wait_s = 20.0f;
	p.keep_goal = 1;
	p.check_unsure_robot_m = 1.5f;
	p.check_unsure_max = 1;
	p.push_unseen_s = 0.0f;
	p.push_goal_gain = 0.0f;
	p.push_wall_m = 0.0f;
	p.seek_follow_share = 0.0f;
	p.follow_max_s = 0.0f;
	p.seek_follow_after_s = 0.0f;
	p.seek_follow_s = 0.0f;
	p.seek_follow_first = 0;
	p.push_wall_offset_rad = 0.0f;
	p.blind_retrace_s = 0.0f;
	p.wall_behind_m = 0.0f;
	return p;
}
