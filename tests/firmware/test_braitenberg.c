/*
 * test_braitenberg.c - the obstacle avoidance of thesis Table 4.1 is a
 * "coward": it turns away from what is near.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fw.h"
#include "motion.h"
#include "perception.h"

static struct fw_params p;
static struct percept pc;
static struct fw_command cmd;

static uint16_t ir[HAL_IR_COUNT];
static const int16_t no_echo[HAL_SONAR_COUNT] = { -1, -1, -1, -1, -1 };

static int setup(void **state)
{
	int i;

	(void)state;
	p = fw_params_default();
	for (i = 0; i < HAL_IR_COUNT; i++)
		ir[i] = 7;
	memset(&cmd, 0, sizeof(cmd));
	return 0;
}

static void sense(void)
{
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	motion_braitenberg(&p, &pc, p.cruise_pwm, p.cruise_pwm, &cmd);
}

static void open_space_goes_straight_at_cruise(void **state)
{
	(void)state;
	sense();
	assert_int_equal(cmd.left_pwm, p.cruise_pwm);
	assert_int_equal(cmd.right_pwm, p.cruise_pwm);
}

static void wall_on_the_left_turns_right(void **state)
{
	(void)state;
	ir[HAL_IR_LEFT_45] = 900;
	ir[HAL_IR_LEFT_90] = 600;
	sense();
	assert_true(cmd.left_pwm > cmd.right_pwm);
}

static void wall_on_the_right_turns_left(void **state)
{
	(void)state;
	ir[HAL_IR_RIGHT_45] = 900;
	ir[HAL_IR_RIGHT_90] = 600;
	sense();
	assert_true(cmd.right_pwm > cmd.left_pwm);
}

static void obstacle_front_left_turns_right(void **state)
{
	(void)state;
	ir[HAL_IR_FRONT_LEFT] = 1500;
	sense();
	assert_true(cmd.left_pwm > cmd.right_pwm);
}

static void obstacle_front_right_turns_left(void **state)
{
	(void)state;
	ir[HAL_IR_FRONT_RIGHT] = 1500;
	sense();
	assert_true(cmd.right_pwm > cmd.left_pwm);
}

/* Straight ahead the table is symmetric: the robot slows down... */
static void obstacle_dead_ahead_slows_down(void **state)
{
	(void)state;
	ir[HAL_IR_FRONT_LEFT] = 1500;
	ir[HAL_IR_FRONT_RIGHT] = 1500;
	sense();
	assert_int_equal(cmd.left_pwm, cmd.right_pwm);
	assert_true(cmd.left_pwm < p.cruise_pwm);
}

/* ... and the random walk turns it away on the spot once it touches. */
static void random_walk_turns_away_from_contact(void **state)
{
	struct walk_ctx walk;
	struct fw_rng rng;

	(void)state;
	fw_rng_seed(&rng, 7);
	motion_walk_reset(&walk, &rng, &p, 0.0);
	ir[HAL_IR_FRONT_LEFT] = 3000;
	ir[HAL_IR_FRONT_RIGHT] = 2500;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.1);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	/* More on the left: turn right on the spot. */
	assert_true(cmd.left_pwm > 0 && cmd.right_pwm < 0);
}

/* A wall ahead on the sonar (not yet touching): turn toward more room. */
static void random_walk_turns_toward_room_at_a_wall(void **state)
{
	const int16_t wall_ahead[HAL_SONAR_COUNT] = { 30, -1, 25, -1, 250 };
	struct walk_ctx walk;
	struct fw_rng rng;
	int right = 0, i;

	(void)state;
	p.walk_room_bias = 1.0f;
	for (i = 0; i < 20; i++) {
		fw_rng_seed(&rng, (uint32_t)i);
		motion_walk_reset(&walk, &rng, &p, 0.0);
		percept_update(&pc, &p, ir, wall_ahead, NULL, 0.1);
		motion_random_walk(&walk, &rng, &p, &pc, &cmd);
		right += cmd.left_pwm > 0 && cmd.right_pwm < 0;
	}
	assert_int_equal(right, 20);
}

static void corridor_correction_steers_to_the_middle(void **state)
{
	const int16_t near_left[HAL_SONAR_COUNT] = { 40, -1, -1, -1, 200 };
	const int16_t centred[HAL_SONAR_COUNT] = { 120, -1, -1, -1, 120 };
	const int16_t open[HAL_SONAR_COUNT] = { 40, -1, -1, -1, -1 };

	(void)state;
	percept_update(&pc, &p, ir, near_left, NULL, 0.0);
	/* Left wall nearer: veer right (negative), within the limit. */
	assert_true(motion_corridor_correction(&p, &pc) < -0.1f);
	assert_true(motion_corridor_correction(&p, &pc) >=
		    -p.corridor_centre_rad);
	percept_update(&pc, &p, ir, centred, NULL, 0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
	/* One side open: not a corridor. */
	percept_update(&pc, &p, ir, open, NULL, 0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
}

/* Following the left wall: toward it when far, away when near, round the
 * corner when it falls away, away on the spot from a wall ahead. */
static void wall_follower_keeps_its_distance(void **state)
{
	const int16_t far_left[HAL_SONAR_COUNT] = { 90, -1, -1, -1, -1 };
	const int16_t near_left[HAL_SONAR_COUNT] = { 25, -1, -1, -1, -1 };
	const int16_t lost[HAL_SONAR_COUNT] = { -1, -1, -1, -1, -1 };
	const int16_t ahead[HAL_SONAR_COUNT] = { 50, -1, 20, -1, -1 };
	struct walk_ctx walk;

	(void)state;
	walk.wall_side = 1;
	percept_update(&pc, &p, ir, far_left, NULL, 0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.right_pwm > cmd.left_pwm && cmd.left_pwm > 0);
	percept_update(&pc, &p, ir, near_left, NULL, 0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.left_pwm > cmd.right_pwm && cmd.right_pwm > 0);
	percept_update(&pc, &p, ir, lost, NULL, 0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.right_pwm > cmd.left_pwm);
	assert_true(cmd.right_pwm < p.cruise_pwm + 300);
	percept_update(&pc, &p, ir, ahead, NULL, 0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.left_pwm > 0 && cmd.right_pwm == -cmd.left_pwm);
	/* The right wall mirrors it. */
	walk.wall_side = -1;
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.right_pwm > 0 && cmd.left_pwm == -cmd.right_pwm);
}

static void nearer_obstacle_turns_harder(void **state)
{
	int far_turn, near_turn;

	(void)state;
	ir[HAL_IR_LEFT_45] = 200;
	sense();
	far_turn = cmd.left_pwm - cmd.right_pwm;
	ir[HAL_IR_LEFT_45] = 2500;
	sense();
	near_turn = cmd.left_pwm - cmd.right_pwm;
	assert_true(near_turn > far_turn && far_turn > 0);
}

static void output_stays_in_pwm_range(void **state)
{
	int i;

	(void)state;
	for (i = 0; i < HAL_IR_COUNT; i++)
		ir[i] = HAL_IR_MAX;
	ir[HAL_IR_LEFT_90] = 7;
	ir[HAL_IR_LEFT_45] = 7;
	sense();
	assert_true(cmd.left_pwm <= HAL_WHEEL_PWM_MAX &&
		    cmd.left_pwm >= -HAL_WHEEL_PWM_MAX);
	assert_true(cmd.right_pwm <= HAL_WHEEL_PWM_MAX &&
		    cmd.right_pwm >= -HAL_WHEEL_PWM_MAX);
}

/*
 * Every row of Table 4.1 on its own: HAL sensor (k mod 9) at full
 * activation (4095 counts), base speed 0, so each wheel is the row's weight
 * times braitenberg_pwm_per_weight (880/70000): Motor 1 the right wheel,
 * Motor 2 the left (docs/firmware.md's mapping). Truncated toward zero.
 */
static void each_table_4_1_row_steers_as_the_thesis_says(void **state)
{
	static const struct {
		const char *row;
		int sensor, left, right;
	} rows[] = {
		{ "IR1 left 90", HAL_IR_LEFT_90, 502, -251 },
		{ "IR2 left 45", HAL_IR_LEFT_45, 628, -377 },
		{ "IR3 front-left", HAL_IR_FRONT_LEFT, 754, -880 },
		{ "IR4 front-right", HAL_IR_FRONT_RIGHT, -880, 754 },
		{ "IR5 right 45", HAL_IR_RIGHT_45, -377, 628 },
		{ "IR6 right 90", HAL_IR_RIGHT_90, -251, 502 },
		{ "IR7 back-right", HAL_IR_BACK_RIGHT, -62, -62 },
		{ "IR8 back", HAL_IR_BACK, -125, -125 },
		{ "IR9 back-left", HAL_IR_BACK_LEFT, -62, -62 },
	};
	size_t k;

	(void)state;
	for (k = 0; k < sizeof(rows) / sizeof(rows[0]); k++) {
		int i;

		for (i = 0; i < HAL_IR_COUNT; i++)
			ir[i] = 7;
		ir[rows[k].sensor] = HAL_IR_MAX;
		percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
		motion_braitenberg(&p, &pc, 0, 0, &cmd);
		if (abs(cmd.left_pwm - rows[k].left) > 1 ||
		    abs(cmd.right_pwm - rows[k].right) > 1)
			fail_msg("%s: wheels %d %d, Table 4.1 says %d %d",
				 rows[k].row, cmd.left_pwm, cmd.right_pwm,
				 rows[k].left, rows[k].right);
	}
}

/* The wheels are clamped to +-HAL_WHEEL_PWM_MAX, and a NaN activation
 * (a broken input) does not move them. */
static void wheels_are_clamped_and_nan_stops(void **state)
{
	(void)state;
	ir[HAL_IR_FRONT_LEFT] = HAL_IR_MAX;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	motion_braitenberg(&p, &pc, 440, 440, &cmd);
	assert_int_equal(cmd.left_pwm, 1000);
	assert_true(cmd.right_pwm >= -441 && cmd.right_pwm <= -439);
	motion_braitenberg(&p, &pc, -440, -440, &cmd);
	assert_int_equal(cmd.right_pwm, -1000);
	assert_true(cmd.left_pwm >= 313 && cmd.left_pwm <= 315);
	pc.ir[HAL_IR_BACK] = NAN;
	motion_braitenberg(&p, &pc, 440, 440, &cmd);
	assert_int_equal(cmd.left_pwm, 0);
	assert_int_equal(cmd.right_pwm, 0);
}

static void something_behind_slows_down(void **state)
{
	(void)state;
	ir[HAL_IR_BACK] = 1500;
	sense();
	assert_int_equal(cmd.left_pwm, cmd.right_pwm);
	assert_true(cmd.left_pwm < p.cruise_pwm);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(open_space_goes_straight_at_cruise,
				       setup),
		cmocka_unit_test_setup(wall_on_the_left_turns_right, setup),
		cmocka_unit_test_setup(wall_on_the_right_turns_left, setup),
		cmocka_unit_test_setup(obstacle_front_left_turns_right, setup),
		cmocka_unit_test_setup(obstacle_front_right_turns_left, setup),
		cmocka_unit_test_setup(obstacle_dead_ahead_slows_down, setup),
		cmocka_unit_test_setup(random_walk_turns_away_from_contact,
				       setup),
		cmocka_unit_test_setup(random_walk_turns_toward_room_at_a_wall,
				       setup),
		cmocka_unit_test_setup(corridor_correction_steers_to_the_middle,
				       setup),
		cmocka_unit_test_setup(wall_follower_keeps_its_distance, setup),
		cmocka_unit_test_setup(nearer_obstacle_turns_harder, setup),
		cmocka_unit_test_setup(output_stays_in_pwm_range, setup),
		cmocka_unit_test_setup(something_behind_slows_down, setup),
		cmocka_unit_test_setup(
			each_table_4_1_row_steers_as_the_thesis_says, setup),
		cmocka_unit_test_setup(wheels_are_clamped_and_nan_stops, setup),
	};

	return cmocka_run_group_tests_name("braitenberg", tests, NULL, NULL);
}
