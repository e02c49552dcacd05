/*
 * test_motion.c - the movement primitives' edges (motion.h): where the
 * random walk turns and which way, wall following's distances, the
 * corridor correction's limits, turning on the spot. Default parameters
 * (docs/firmware.md): cruise 440, turn 350, walk_wall_m 0.4,
 * follow_wall_m 0.5, follow_lost_m 1.2, corridor_sonar_max_m 2.5.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "fw.h"
#include "motion.h"
#include "perception.h"

static struct fw_params p;
static struct percept pc;
static struct fw_command cmd;
static struct walk_ctx walk;
static struct fw_rng rng;
static uint16_t ir[HAL_IR_COUNT];
static int16_t sonar[HAL_SONAR_COUNT];

static int setup(void **state)
{
	int i;

	(void)state;
	p = fw_params_default();
	for (i = 0; i < HAL_IR_COUNT; i++)
		ir[i] = 7;
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		sonar[i] = HAL_SONAR_NO_ECHO;
	memset(&cmd, 0, sizeof(cmd));
	fw_rng_seed(&rng, 3);
	motion_walk_reset(&walk, &rng, &p, 0.0);
	return 0;
}

static void sense(double now_s)
{
	percept_update(&pc, &p, ir, sonar, NULL, now_s);
}

static int turning_left(void)
{
	return cmd.left_pwm == -p.turn_pwm && cmd.right_pwm == p.turn_pwm;
}

static int turning_right(void)
{
	return cmd.left_pwm == p.turn_pwm && cmd.right_pwm == -p.turn_pwm;
}

/* A walk starts straight, for walk_straight_min_s..max_s (10..30 s); then
 * turns on the spot for walk_turn_min_s..max_s (0.4..1.5 s); then goes
 * straight again. */
static void random_walk_alternates_straight_and_turns(void **state)
{
	double t;
	int straight_end = 0, turn_end = 0;

	(void)state;
	assert_int_equal(walk.turn_dir, 0);
	assert_true(walk.phase_end_s >= 10.0 && walk.phase_end_s < 30.0);
	for (t = 0.0; t < 40.0; t += 0.05) {
		int was = walk.turn_dir;
		double started = walk.phase_end_s;

		sense(t);
		motion_random_walk(&walk, &rng, &p, &pc, &cmd);
		if (walk.turn_dir == 0) {
			assert_int_equal(cmd.left_pwm, 440);
			assert_int_equal(cmd.right_pwm, 440);
		} else {
			assert_true(turning_left() || turning_right());
		}
		if (was == 0 && walk.turn_dir != 0) {
			straight_end = 1;
			assert_true(walk.phase_end_s - t >= 0.4 &&
				    walk.phase_end_s - t < 1.5);
		}
		if (was != 0 && walk.turn_dir == 0) {
			turn_end = 1;
			assert_true(t >= started);
		}
	}
	assert_true(straight_end && turn_end);
}

/* The front sonar nearer than walk_wall_m blocks the way (a 0 cm echo
 * too); farther, or no echo, does not. */
static void front_sonar_blocks_the_way(void **state)
{
	(void)state;
	sonar[HAL_SONAR_FRONT] = 41;
	sense(0.05);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_int_equal(walk.turn_dir, 0);
	sonar[HAL_SONAR_FRONT] = 39;
	sense(0.1);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(walk.turn_dir != 0);
	setup(NULL);
	sonar[HAL_SONAR_FRONT] = 0;
	sense(0.05);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(walk.turn_dir != 0);
}

/* Exactly at walk_wall_m is not yet blocked (50 cm reads as exactly
 * 0.5 m), for the random walk and for wall following alike. */
static void wall_distance_edge(void **state)
{
	(void)state;
	p.walk_wall_m = 0.5f;
	sonar[HAL_SONAR_FRONT] = 50;
	sense(0.05);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_int_equal(walk.turn_dir, 0);
	walk.wall_side = 1;
	sonar[HAL_SONAR_LEFT_90] = 50;
	sense(0.05);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 440);
	assert_int_equal(cmd.right_pwm, 440);
	sonar[HAL_SONAR_FRONT] = 49;
	sense(0.1);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(turning_right());
}

/* A phase ends at its end time exactly: a straight run turns, a turn
 * goes straight again. */
static void phases_end_on_time(void **state)
{
	(void)state;
	walk.turn_dir = 0;
	walk.phase_end_s = 1.0;
	sense(0.95);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_int_equal(walk.turn_dir, 0);
	sense(1.0);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(walk.turn_dir != 0);
	walk.phase_end_s = 2.0;
	sense(1.95);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(walk.turn_dir != 0);
	sense(2.0);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_int_equal(walk.turn_dir, 0);
	assert_int_equal(cmd.left_pwm, 440);
	assert_true(walk.phase_end_s >= 12.0 && walk.phase_end_s < 32.0);
}

/* Touching more on one side: turn away from it, whatever the sonars. */
static void contact_turns_away_from_the_nearer_side(void **state)
{
	(void)state;
	ir[HAL_IR_FRONT_LEFT] = 2500;
	ir[HAL_IR_FRONT_RIGHT] = 2100;
	sense(0.05);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(turning_right());
	setup(NULL);
	ir[HAL_IR_FRONT_LEFT] = 2100;
	ir[HAL_IR_FRONT_RIGHT] = 2500;
	sense(0.05);
	motion_random_walk(&walk, &rng, &p, &pc, &cmd);
	assert_true(turning_left());
}

/* At a wall, with walk_room_bias 1, always toward the roomier side; no
 * echo counts as 4 m of room, a 0 cm echo as none. The front IR seeing
 * more on one side without touching (below ir_contact) does not decide. */
static void wall_ahead_turns_toward_room(void **state)
{
	static const int16_t sides[][2] = {
		/* left, right: which way */
		{ 300, 100 }, { -1, 300 }, { 0, 100 },
		{ 100, 300 }, { 300, -1 },
	};
	static const int left_expected[] = { 1, 1, 0, 0, 0 };
	size_t i;
	int n;

	(void)state;
	for (i = 0; i < sizeof(sides) / sizeof(sides[0]); i++) {
		for (n = 0; n < 8; n++) {
			setup(NULL);
			fw_rng_seed(&rng, (uint32_t)((size_t)n + 100 * i));
			p.walk_room_bias = 1.0f;
			sonar[HAL_SONAR_FRONT] = 20;
			sonar[HAL_SONAR_LEFT_90] = sides[i][0];
			sonar[HAL_SONAR_RIGHT_90] = sides[i][1];
			ir[HAL_IR_FRONT_LEFT] = n % 2 ? 1500 : 100;
			ir[HAL_IR_FRONT_RIGHT] = n % 2 ? 100 : 1500;
			sense(0.05);
			motion_random_walk(&walk, &rng, &p, &pc, &cmd);
			if (left_expected[i])
				assert_true(turning_left());
			else
				assert_true(turning_right());
		}
	}
}

/* With walk_room_bias 0, or both sides alike, the side is a coin: both
 * happen. */
static void without_a_roomier_side_the_turn_is_a_coin(void **state)
{
	int n, left = 0, right = 0;

	(void)state;
	for (n = 0; n < 32; n++) {
		setup(NULL);
		fw_rng_seed(&rng, (uint32_t)n);
		p.walk_room_bias = 0.0f;
		sonar[HAL_SONAR_FRONT] = 20;
		sonar[HAL_SONAR_LEFT_90] = 300;
		sonar[HAL_SONAR_RIGHT_90] = 100;
		sense(0.05);
		motion_random_walk(&walk, &rng, &p, &pc, &cmd);
		left += turning_left();
		right += turning_right();
	}
	assert_int_equal(left + right, 32);
	assert_true(left > 4 && right > 4);
}

/* Wall following: the bearing is the distance error, capped at 0.5 rad;
 * wall_side 0 means the left wall. */
static void wall_follow_error_is_capped(void **state)
{
	(void)state;
	walk.wall_side = 1;
	sonar[HAL_SONAR_LEFT_90] = 110; /* 0.6 m too far: capped at 0.5 */
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 190);
	assert_int_equal(cmd.right_pwm, 690);
	sonar[HAL_SONAR_LEFT_90] = 70; /* 0.2 m too far */
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(cmd.left_pwm >= 339 && cmd.left_pwm <= 341);
	assert_true(cmd.right_pwm >= 539 && cmd.right_pwm <= 541);
	/* 0.8 m too near (follow_wall_m 1.0): capped at -0.5. */
	p.follow_wall_m = 1.0f;
	sonar[HAL_SONAR_LEFT_90] = 20;
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 690);
	assert_int_equal(cmd.right_pwm, 190);
	/* An echo at 0 m is a wall right there, not a wall gone: away. */
	sonar[HAL_SONAR_LEFT_90] = 0;
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 690);
	assert_int_equal(cmd.right_pwm, 190);
	walk.wall_side = 0;
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 690);
	assert_int_equal(cmd.right_pwm, 190);
}

/* The wall "falls away" beyond follow_lost_m; at exactly it, it is still
 * there (50 cm reads as exactly 0.5 m). */
static void wall_follow_lost_edge(void **state)
{
	(void)state;
	walk.wall_side = -1;
	p.follow_lost_m = 0.5f;
	p.follow_wall_m = 0.5f;
	sonar[HAL_SONAR_RIGHT_90] = 50;
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_int_equal(cmd.left_pwm, 440);
	assert_int_equal(cmd.right_pwm, 440);
	sonar[HAL_SONAR_RIGHT_90] = 51;
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	/* Round the corner toward the right wall at half speed. */
	assert_int_equal(cmd.left_pwm, 520);
	assert_int_equal(cmd.right_pwm, -80);
	/* A wall ahead (or a 0 cm echo there): turn away from the wall. */
	sonar[HAL_SONAR_FRONT] = 0;
	sense(0.0);
	motion_wall_follow(&walk, &p, &pc, &cmd);
	assert_true(turning_left());
}

/* A corridor is both side sonars within corridor_sonar_max_m (exactly
 * 2.5 m included); the correction is corridor_centre_rad * (l - r) /
 * (l + r), toward the farther wall. */
static void corridor_correction_limits(void **state)
{
	(void)state;
	sonar[HAL_SONAR_LEFT_90] = 250;
	sonar[HAL_SONAR_RIGHT_90] = 50;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) > 0.199f &&
		    motion_corridor_correction(&p, &pc) < 0.201f);
	sonar[HAL_SONAR_LEFT_90] = 50;
	sonar[HAL_SONAR_RIGHT_90] = 250;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) < -0.199f &&
		    motion_corridor_correction(&p, &pc) > -0.201f);
	sonar[HAL_SONAR_RIGHT_90] = 251;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
	sonar[HAL_SONAR_LEFT_90] = 251;
	sonar[HAL_SONAR_RIGHT_90] = 50;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
	sonar[HAL_SONAR_LEFT_90] = 0;
	sonar[HAL_SONAR_RIGHT_90] = 0;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
	sonar[HAL_SONAR_LEFT_90] = 0;
	sonar[HAL_SONAR_RIGHT_90] = 100;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) < -0.299f);
	sonar[HAL_SONAR_LEFT_90] = -1;
	sense(0.0);
	assert_true(motion_corridor_correction(&p, &pc) == 0.0f);
}

/* Steering adds steer_pwm_per_rad (500) per radian, left positive; dir 0
 * turns left. */
static void steer_and_turn(void **state)
{
	(void)state;
	sense(0.0);
	motion_steer(&p, &pc, 0.2f, 300, 0, &cmd);
	assert_int_equal(cmd.left_pwm, 200);
	assert_int_equal(cmd.right_pwm, 400);
	motion_steer(&p, &pc, -3.0f, 300, 0, &cmd);
	assert_int_equal(cmd.left_pwm, 1000);
	assert_int_equal(cmd.right_pwm, -1000);
	motion_turn(0, 120, &cmd);
	assert_int_equal(cmd.left_pwm, -120);
	assert_int_equal(cmd.right_pwm, 120);
	motion_turn(-1, 120, &cmd);
	assert_int_equal(cmd.left_pwm, 120);
	assert_int_equal(cmd.right_pwm, -120);
	motion_stop(&cmd);
	assert_int_equal(cmd.left_pwm, 0);
	assert_int_equal(cmd.right_pwm, 0);
}

/* motion.h: a flank touches when its 43- or 77-degree IR reads an
 * activation of 0.8 or more; 0.79 on both is clear of it. The front and
 * back sensors are no flank. */
static void a_flank_touches_at_0_8(void **state)
{
	static const int flank[2][2] = {
		{ HAL_IR_LEFT_45, HAL_IR_LEFT_90 },
		{ HAL_IR_RIGHT_45, HAL_IR_RIGHT_90 },
	};
	int side, k, i;

	(void)state;
	for (side = 0; side < 2; side++) {
		for (k = 0; k < 2; k++) {
			memset(&pc, 0, sizeof(pc));
			pc.ir[flank[side][k]] = 0.8f;
			assert_true(motion_side_touching(&pc, side ? -1 : 1));
			assert_false(motion_side_touching(&pc, side ? 1 : -1));
			pc.ir[flank[side][k]] = 0.79f;
			assert_false(motion_side_touching(&pc, side ? -1 : 1));
		}
	}
	memset(&pc, 0, sizeof(pc));
	for (i = 0; i < HAL_IR_COUNT; i++)
		pc.ir[i] = 1.0f;
	pc.ir[HAL_IR_LEFT_45] = pc.ir[HAL_IR_LEFT_90] = 0.0f;
	pc.ir[HAL_IR_RIGHT_45] = pc.ir[HAL_IR_RIGHT_90] = 0.0f;
	assert_false(motion_side_touching(&pc, 1));
	assert_false(motion_side_touching(&pc, -1));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(random_walk_alternates_straight_and_turns,
				       setup),
		cmocka_unit_test_setup(front_sonar_blocks_the_way, setup),
		cmocka_unit_test_setup(wall_distance_edge, setup),
		cmocka_unit_test_setup(phases_end_on_time, setup),
		cmocka_unit_test_setup(contact_turns_away_from_the_nearer_side,
				       setup),
		cmocka_unit_test_setup(wall_ahead_turns_toward_room, setup),
		cmocka_unit_test_setup(without_a_roomier_side_the_turn_is_a_coin,
				       setup),
		cmocka_unit_test_setup(wall_follow_error_is_capped, setup),
		cmocka_unit_test_setup(wall_follow_lost_edge, setup),
		cmocka_unit_test_setup(corridor_correction_limits, setup),
		cmocka_unit_test_setup(steer_and_turn, setup),
		cmocka_unit_test_setup(a_flank_touches_at_0_8, setup),
	};

	return cmocka_run_group_tests_name("motion", tests, NULL, NULL);
}
