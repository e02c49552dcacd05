/*
 * test_obp_transitions.c - every transition of Push Mode (obp_table),
 * driven by what the robot sees through the fake HAL. Each test states the
 * state it expects, from the thesis's Fig. 2.3 (Chen et al.'s OBP) or the
 * row of docs/firmware.md's obp_table it checks, and each time limit is
 * tried exactly at the limit and one tick past it.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "rig.h"

static uint8_t covered[OBP_TRANSITION_COUNT];

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void see_object_far(void)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.1f, 0.45f,
			    RIG_SMALL_OBJECT_M);
}

static void see_object_touching(void)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.3f);
	rig_touch_front(&r);
}

static void expect(uint8_t from, uint8_t event, uint8_t to)
{
	rig_expect_transition(&obp_table, &r.fw.obp.rec, from, event, to,
			      covered);
}

static void stays(uint8_t state)
{
	rig_expect_stay(&obp_table, &r.fw.obp.rec, state,
			r.fw.obp.rec.transition_count);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
}

/* A check that began at entered_s, judged at at_s: the event it ends
 * with and the state it leads to. */
static void check_ends(double entered_s, double at_s, uint8_t event, uint8_t to)
{
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, entered_s);
	rig_at(&r, at_s);
	expect(OBP_CHECK_FOR_GOAL, event, to);
}

/* Fig. 2.3: Search Object --object seen--> Approach Object (row 0). */
static void search_sees_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_step(&r, 0.05);
	stays(OBP_SEARCH_OBJECT);
	see_object_far();
	rig_step(&r, 0.05);
	expect(OBP_SEARCH_OBJECT, OBP_EV_OBJECT_SEEN, OBP_APPROACH_OBJECT);
}

/* Fig. 2.3: Approach Object --object lost--> Search Object (row 1): out
 * of view target_lost_s (2 s) is not yet lost, a tick more is. */
static void approach_loses_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	rig_at(&r, 2.0);
	stays(OBP_APPROACH_OBJECT);
	rig_at(&r, 2.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT);
}

/* Fig. 2.3: Approach Object --object reached--> Check for Goal (row 2). */
static void approach_reaches_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	see_object_touching();
	rig_step(&r, 0.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_OBJECT_REACHED, OBP_CHECK_FOR_GOAL);
}

/* docs/firmware.md obp_table row 3: approaching longer than
 * approach_timeout_s (40 s) gives up. */
static void approach_times_out(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	see_object_far();
	rig_run(&r, 39.9);
	rig_at(&r, 40.0);
	stays(OBP_APPROACH_OBJECT);
	rig_at(&r, 40.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_TIMEOUT, OBP_SEARCH_OBJECT);
}

/* Fig. 2.3: Check for Goal --goal not seen--> Push Object (row 4), once
 * the step back (check_backoff_s, 2.5 s) and a full turn
 * (scan_duration_s, 2.7 s) are over: at 5.2 s, not before. */
static void check_finds_goal_occluded(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	rig_at(&r, (double)r.fw.params.check_backoff_s +
			   (double)r.fw.params.scan_duration_s - 0.01);
	stays(OBP_CHECK_FOR_GOAL);
	rig_at(&r, (double)r.fw.params.check_backoff_s +
			   (double)r.fw.params.scan_duration_s);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
}

/* check_backoff_s (2 s here): the check starts with 2 s of reversing, so
 * the goal counts as occluded only after 2 s + a full turn; a goal seen
 * while reversing counts at once (row 5). */
static void check_from_a_step_back(void **state)
{
	(void)state;
	r.fw.params.check_backoff_s = 2.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	rig_at(&r, 2.0 + (double)r.fw.params.scan_duration_s - 0.01);
	stays(OBP_CHECK_FOR_GOAL);
	rig_at(&r, 2.0 + (double)r.fw.params.scan_duration_s);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	rig_step(&r, 0.05);
	fake_hal_clear_blobs(&r.hal); /* turned away from the object */
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.3f, 0.5f, 2.0f);
	rig_step(&r, 0.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* goal_beside_hidden: Home peeking out within 6 px of the object's edge
 * (object px 30-97, Home 100-110) is behind the object: the check ends
 * in a push (row 4), not a move (row 5); Home clear of the object (px
 * 110-120) is seen (row 5). Off, any of Home seen counts (row 5). The
 * same holds while pushing (row 6). */
static void a_goal_beside_the_object_is_hidden_by_it(void **state)
{
	(void)state;
	r.fw.params.goal_beside_hidden = 1;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 30, 97);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 100, 110);
	rig_touch_front(&r);
	rig_at(&r, (double)r.fw.params.check_backoff_s +
			   (double)r.fw.params.scan_duration_s);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 30, 97);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 110, 120);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
	r.fw.params.goal_beside_hidden = 0;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 30, 97);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 100, 110);
	rig_step(&r, 0.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* Fig. 2.3: Check for Goal --goal seen--> Move Around Object (row 5): a
 * pusher that can see the goal is on the wrong side. */
static void check_sees_home(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.3f, 0.5f, 2.0f);
	rig_step(&r, 0.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* A guide is a goal too (thesis §3.3: pushers push toward a guide). */
static void check_sees_guide(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 100, 103);
	rig_at(&r, (double)r.fw.params.scan_duration_s);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* Fig. 2.3: Push Object --goal seen--> Move Around Object (row 6). */
static void push_sees_guide_beside_object(void **state)
{
	(void)state;
	/* Over the object's span: the thesis's rule (any of the goal seen
	 * counts); goal_beside_hidden has its own test. */
	r.fw.params.goal_beside_hidden = 0;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_touching();
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 60, 62);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* docs/firmware.md obp_table row 7: after push_check_s (12 s) of pushing,
 * look again. */
static void push_checks_again_after_a_while(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_touching();
	rig_run(&r, 11.9);
	rig_at(&r, 12.0);
	stays(OBP_PUSH_OBJECT);
	rig_at(&r, 12.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_TIMEOUT, OBP_CHECK_FOR_GOAL);
}

/* Fig. 2.3: Push Object --object lost--> Search Object (row 8). */
static void push_loses_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	rig_at(&r, 2.0);
	stays(OBP_PUSH_OBJECT);
	rig_at(&r, 2.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT);
}

/* docs/firmware.md obp_table row 9: in view, not touching, narrower than
 * reached: the object got away, approach it again. */
static void push_loses_contact(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_far();
	/* Not before the way back from the check's step back: 1.5 x 2.5 s. */
	rig_at(&r, 3.7);
	stays(OBP_PUSH_OBJECT);
	rig_at(&r, 3.75);
	expect(OBP_PUSH_OBJECT, OBP_EV_CONTACT_LOST, OBP_APPROACH_OBJECT);
}

/* After a check from check_backoff_s (2 s) away, the pusher has 1.5 x 2
 * = 3 s to drive back before an object not yet touched counts as contact
 * lost (row 9). */
static void push_drives_back_after_a_step_back(void **state)
{
	(void)state;
	r.fw.params.check_backoff_s = 2.0f;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_far();
	rig_at(&r, 2.95);
	stays(OBP_PUSH_OBJECT);
	rig_at(&r, 3.0);
	expect(OBP_PUSH_OBJECT, OBP_EV_CONTACT_LOST, OBP_APPROACH_OBJECT);
}

/* Still touching, or the object out of view for a moment, or as wide as
 * reached: contact is not lost. */
static void push_keeps_contact(void **state)
{
	(void)state;
	r.fw.params.check_backoff_s = 0.0f; /* no way back to wait for */
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_far();
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_init(&r.hal);
	r.hal.time_s = 0.1;
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	/* 8 of 10 pixels: exactly object_reached_frac (0.8). */
	r.hal.frame.width_px = 10;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 1, 8);
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 1, 7);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_CONTACT_LOST, OBP_APPROACH_OBJECT);
}

/* docs/firmware.md obp_table row 10: circled for the drawn time (the rig
 * sets it to move_around_max_s, 8 s): approach again. */
static void move_around_ends(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.35f, 0.45f, 0.5f);
	rig_run(&r, 7.9);
	rig_at(&r, 8.0);
	stays(OBP_MOVE_AROUND_OBJECT);
	rig_at(&r, 8.05);
	expect(OBP_MOVE_AROUND_OBJECT, OBP_EV_TIMEOUT, OBP_APPROACH_OBJECT);
}

/* The circling time is drawn in move_around_min_s..max_s (3..8 s) each
 * time the state is entered. */
static void move_around_time_is_drawn_in_range(void **state)
{
	int i;

	(void)state;
	for (i = 0; i < 20; i++) {
		rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
		fake_hal_clear_blobs(&r.hal);
		fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 0, 10);
		rig_step(&r, 0.05);
		assert_int_equal(r.fw.obp.rec.state, OBP_MOVE_AROUND_OBJECT);
		assert_true(r.fw.obp.state_limit_s >= 3.0 &&
			    r.fw.obp.state_limit_s < 8.0);
	}
}

/* Fig. 2.3: Move Around Object --object lost--> Search Object (row 11). */
static void move_around_loses_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	rig_at(&r, 2.0);
	stays(OBP_MOVE_AROUND_OBJECT);
	rig_at(&r, 2.05);
	expect(OBP_MOVE_AROUND_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT);
}

/* Events a state has no transition for leave it where it is. */
static void search_ignores_goal(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.0f, 0.5f, 1.0f);
	rig_run(&r, 1.0);
	stays(OBP_SEARCH_OBJECT);
}

/* ---- Ours (issue #10; docs/firmware.md "Crowds, resting and repair") */

/* Trail repair is off by default (docs/firmware.md); these tests switch
 * it on at the value tried there, and judge a crowd at two robots. */
static int setup_on(void **state)
{
	(void)state;
	rig_init(&r);
	r.fw.params.rest_s = 30.0f;
	r.fw.params.rest_crowd_robots = 2;
	r.fw.params.trail_repair_s = 120.0f;
	r.fw.params.keep_goal = 1;
	return 0;
}

/* By default trail repair is off, and resting (30 s) judges a crowd at
 * three robots: two in front of the object do not make an approach
 * crowded, three do (row 12). */
static void by_default_three_robots_make_a_crowd(void **state)
{
	(void)state;
	assert_true(r.fw.params.rest_s == 30.0f);
	assert_true(r.fw.params.trail_repair_s == 0.0f);
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.15f, 0.128f, 0.45f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, -0.15f, 0.128f, 0.45f);
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.45f);
	rig_step(&r, 0.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* The object 0.75 m off: more than rest_near_frac (0.5) of the view,
 * less than reached (0.8). */
static void see_object_near(void)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
}

static void see_robot_before_object(float bearing_rad)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, bearing_rad, 0.128f,
			    0.45f);
}

/* A crowd is judged once the object covers rest_near_frac (0.5) of the
 * view: at 64 of 128 px exactly, with two robots in front, it rests (row
 * 12); at 63 px not yet. */
static void crowd_judged_from_rest_near_frac(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 32, 94); /* 63 px */
	fake_hal_add_blob(&r.hal, HAL_COLOUR_GREEN, 50, 55);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_GREEN, 70, 75);
	r.fw.params.robot_diameter_m = 0.01f; /* both look near */
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 32, 95); /* 64 px */
	fake_hal_add_blob(&r.hal, HAL_COLOUR_GREEN, 50, 55);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_GREEN, 70, 75);
	rig_step(&r, 0.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* obp_table row 12 (the thesis's resting algorithm, §5.2.1): near the
 * object with rest_crowd_robots (2) robots already in front of it: rest.
 * One robot is no crowd. */
static void approach_to_a_crowded_side_rests(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	see_object_near();
	see_robot_before_object(0.15f);
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);
	see_robot_before_object(-0.15f);
	rig_step(&r, 0.05);
	expect(OBP_APPROACH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* The crowd is judged only near the object (from rest_near_frac on), and
 * never when resting is off (rest_s = 0 or rest_crowd_robots = 0). */
static void no_rest_far_off_or_when_off(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 1.5f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.05f, 0.128f, 0.6f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, -0.05f, 0.128f, 0.6f);
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);

	fake_hal_clear_blobs(&r.hal);
	see_object_near();
	see_robot_before_object(0.15f);
	see_robot_before_object(-0.15f);
	r.fw.params.rest_s = 0.0f;
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);
	r.fw.params.rest_s = 30.0f;
	r.fw.params.rest_crowd_robots = 0;
	rig_step(&r, 0.05);
	stays(OBP_APPROACH_OBJECT);
}

/* obp_table row 13: pushing a robot (one right ahead, nearer than the
 * object), not the object: rest. One beside the line is no reason. */
static void pushing_a_robot_rests(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_touching();
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.45f, 0.128f, 0.25f);
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.25f);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* Pushing with rest_ahead_robots (2): the object 0.3 m off, not
 * touched, and one robot right ahead, nearer than it. */
static void push_with_a_robot_ahead(void)
{
	r.fw.params.rest_ahead_robots = 2;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.3f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.25f);
}

/* One robot right ahead but not yet touched (seen on the way back to
 * the object after a check) is no reason to rest; a second in front of
 * the object makes that side a crowd (row 13). */
static void robot_ahead_untouched_rests_only_in_a_crowd(void **state)
{
	(void)state;
	push_with_a_robot_ahead();
	rig_step(&r, 0.05);
	stays(OBP_PUSH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.35f, 0.128f, 0.25f);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* ... and one robot ahead that the front IR touches is pushed: rest. */
static void robot_ahead_touched_rests_whatever_the_crowd(void **state)
{
	(void)state;
	push_with_a_robot_ahead();
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* At 10 s, near the object with two robots in front of it: rest (row
 * 12). */
static void rest_at_ten_from_a_crowded_approach(void)
{
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	see_object_near();
	see_robot_before_object(0.15f);
	see_robot_before_object(-0.15f);
	rig_at(&r, 10.0);
	expect(OBP_APPROACH_OBJECT, OBP_EV_CROWDED, OBP_REST);
}

/* With rest_stand, a resting pusher backs off out of the crowd and then
 * stands there, wheels still, until its rest is over. */
static void rest_stand_backs_off_then_stands(void **state)
{
	double backoff_s;

	(void)state;
	r.fw.params.rest_stand = 1;
	backoff_s = (double)r.fw.params.move_around_backoff_s;
	rest_at_ten_from_a_crowded_approach();
	assert_true(r.hal.left_pwm < 0 && r.hal.right_pwm < 0);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 10.0 + backoff_s + 1.0);
	stays(OBP_REST);
	assert_int_equal(r.hal.left_pwm, 0);
	assert_int_equal(r.hal.right_pwm, 0);
}

/* obp_table row 14: a rest lasts a time drawn in rest_s..2 rest_s
 * (30..60 s): it backs off first, then walks; at the drawn time not yet
 * over, a tick later it searches for the object again. */
static void rest_ends_in_search(void **state)
{
	double limit;

	(void)state;
	rest_at_ten_from_a_crowded_approach();
	limit = r.fw.obp.state_limit_s;
	assert_true(limit >= 30.0 && limit < 60.0);
	/* Backing away from the crowd. */
	assert_true(r.hal.left_pwm < 0 && r.hal.right_pwm < 0);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 10.0 + limit);
	stays(OBP_REST);
	rig_at(&r, 10.0 + limit + 0.05);
	expect(OBP_REST, OBP_EV_TIMEOUT, OBP_SEARCH_OBJECT);
}

/* Switched off (trail_repair_s 0), trail repair draws no random number
 * at reset, so every run is the controller's without it: the generator
 * ends where the walk's own reset leaves it. On, it draws one more. */
static void trail_repair_off_draws_no_random_number(void **state)
{
	struct fw_params p = fw_params_default();
	struct fw_rng with_obp, walk_only;
	struct obp_ctx ctx;
	struct walk_ctx walk;

	(void)state;
	assert_true(p.trail_repair_s == 0.0f);
	fw_rng_seed(&with_obp, 7);
	fw_rng_seed(&walk_only, 7);
	obp_reset(&ctx, &with_obp, &p, 0.0);
	motion_walk_reset(&walk, &walk_only, &p, 0.0);
	assert_int_equal(with_obp.state, walk_only.state);

	p.trail_repair_s = 120.0f;
	fw_rng_seed(&with_obp, 7);
	obp_reset(&ctx, &with_obp, &p, 0.0);
	assert_int_not_equal(with_obp.state, walk_only.state);
}

/* A new Push Mode stint forgets which side of the object the goal was on
 * in the last one: a check with no goal for long (push_unseen_s 60)
 * circles the way the generator draws, not the old goal's way (+1 here).
 * Over 16 seeds both ways come up. */
static void push_mode_forgets_the_goal_side(void **state)
{
	uint32_t seed;
	int ways[2] = { 0, 0 };

	(void)state;
	for (seed = 1; seed <= 16; seed++) {
		rig_init(&r);
		r.fw.params.push_unseen_s = 60.0f;
		fw_rng_seed(&r.fw.rng, seed);
		r.fw.obp.goal_side = 1;
		rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
		see_object_touching();
		check_ends(54.2, 60.2, OBP_EV_GOAL_UNSEEN,
			   OBP_MOVE_AROUND_OBJECT);
		ways[r.fw.obp.circle_dir > 0]++;
	}
	assert_true(ways[0] > 0 && ways[1] > 0);
}

/* obp_table row 15: a check at the object that ends with no goal seen
 * for the drawn repair time (trail_repair_s..2x, 120..240 s): the trail
 * is lost, hand over to Guide Mode. Exactly at the limit it still
 * pushes (row 4). */
static void check_with_no_goal_for_long_loses_the_trail(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	assert_true(r.fw.obp.repair_after_s >= 120.0 &&
		    r.fw.obp.repair_after_s < 240.0);
	r.fw.obp.repair_after_s = 120.0;
	see_object_touching();
	/* Each check: 2.5 s back, a 2.7 s turn. */
	check_ends(114.0, 120.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	check_ends(120.0, 126.0, OBP_EV_TRAIL_LOST, OBP_TRAIL_LOST);
}

/* Push Mode starts its repair clock afresh: a goal last seen long ago,
 * in an earlier stint, does not lose the trail at the first check. */
static void push_mode_starts_with_the_goal_just_seen(void **state)
{
	(void)state;
	r.fw.obp.goal_seen_s = 0.0;
	r.hal.time_s = 1000.0;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	r.fw.obp.repair_after_s = 120.0;
	see_object_touching();
	rig_at(&r, 1006.0);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
}

/* A goal seen restarts the repair clock; trail_repair_s = 0 never
 * repairs. */
static void goal_seen_keeps_the_trail(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	r.fw.obp.repair_after_s = 120.0;
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 100.0);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 100, 103);
	rig_at(&r, 100.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	check_ends(200.0, 206.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);

	r.fw.params.trail_repair_s = 0.0f;
	check_ends(1000.0, 1006.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
}

/* The object 1 m off, 0.35 rad left: it spans px 0..47. */
static void see_object_while_circling(void)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.35f, 0.45f, 1.0f);
}

/* obp_table row 16 (Chen et al.'s occlusion, kept): circling, the goal
 * seen right by the object's edge is gone the next moment while the
 * object stays in view: it went behind the object, this is the side to
 * push from: approach now. */
static void circling_sees_goal_go_behind_the_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	see_object_while_circling();
	rig_at(&r, 1.5);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 50, 53);
	rig_at(&r, 1.55);
	stays(OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_at(&r, 1.6);
	expect(OBP_MOVE_AROUND_OBJECT, OBP_EV_GOAL_HIDDEN, OBP_APPROACH_OBJECT);
}

/* "Beside the object" is within 6 px of either edge of its span (here
 * px 60..100): a goal starting at px 106 or ending at px 54 is beside
 * it, one starting at 107 or ending at 53 is not. Circling, a goal seen
 * beside it and gone the next tick went behind it (row 16). */
static int goal_beside_then_gone(uint16_t first_px, uint16_t last_px)
{
	double t = r.hal.time_s;

	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 60, 100);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, first_px, last_px);
	rig_at(&r, t + 1.5);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 60, 100);
	rig_at(&r, t + 1.55);
	return r.fw.obp.rec.state == OBP_APPROACH_OBJECT;
}

static void beside_the_object_is_within_six_pixels(void **state)
{
	(void)state;
	assert_true(goal_beside_then_gone(106, 109));
	assert_false(goal_beside_then_gone(107, 110));
	assert_true(goal_beside_then_gone(50, 54));
	assert_false(goal_beside_then_gone(49, 53));
}

/* A goal seen beside the object in the very tick circling begins (with
 * goal_beside_hidden 0 that sighting is what starts it, row 6), and gone
 * the next tick, went behind the object: approach (row 16). */
static void goal_hidden_as_circling_begins(void **state)
{
	(void)state;
	r.fw.params.goal_beside_hidden = 0;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	see_object_while_circling(); /* px 0..47 */
	rig_touch_front(&r);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 50, 53);
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_step(&r, 0.05);
	expect(OBP_MOVE_AROUND_OBJECT, OBP_EV_GOAL_HIDDEN, OBP_APPROACH_OBJECT);
}

/* A goal that leaves the view far from the object's edge, one seen
 * before the circling began, one gone longer than half a second ago, or
 * keep_goal = 0: circle on. */
static void circling_keeps_circling_otherwise(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	see_object_while_circling();
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 100, 103);
	rig_at(&r, 1.5);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_at(&r, 1.55);
	stays(OBP_MOVE_AROUND_OBJECT);

	/* Seen by the edge, but at 2.0, and the state re-entered at 2.1. */
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 50, 53);
	rig_at(&r, 2.0);
	fsm_reset(&r.fw.obp.rec, OBP_MOVE_AROUND_OBJECT, 2.1);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_at(&r, 2.15);
	stays(OBP_MOVE_AROUND_OBJECT);

	/* Seen by the edge at 3.0, gone only from 3.55 on. */
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 50, 53);
	rig_at(&r, 3.0);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_at(&r, 3.55);
	stays(OBP_MOVE_AROUND_OBJECT);

	r.fw.params.keep_goal = 0;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 50, 53);
	rig_at(&r, 4.0);
	fake_hal_clear_blobs(&r.hal);
	see_object_while_circling();
	rig_at(&r, 4.05);
	stays(OBP_MOVE_AROUND_OBJECT);
}

/* A robot seen straight ahead of the camera, distance_m off, in the one
 * tick at time t, and nothing after it. */
static void robot_in_check_at(double t, float distance_m)
{
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, distance_m);
	rig_at(&r, t);
	fake_hal_clear_blobs(&r.hal);
}

/* The turn's half way: facing away from the object. */
static double half_turn_s(void)
{
	return (double)r.fw.params.check_backoff_s +
	       0.5 * (double)r.fw.params.scan_duration_s;
}

static double turn_end_s(void)
{
	return (double)r.fw.params.check_backoff_s +
	       (double)r.fw.params.scan_duration_s;
}

/* obp_table row 17 (a goal hidden by robots is not one hidden by the
 * object): a check turn that saw no goal, but half way round, facing
 * away from the object, a robot 0.5 m off, may have had the goal hidden
 * by that robot: drive back and look again. */
static void a_robot_behind_makes_the_check_unsure(void **state)
{
	(void)state;
	r.fw.params.check_unsure_robot_m = 1.5f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	rig_step(&r, 0.05);
	robot_in_check_at(half_turn_s(), 0.5f);
	rig_at(&r, turn_end_s() - 0.01);
	stays(OBP_CHECK_FOR_GOAL);
	rig_at(&r, turn_end_s());
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_UNSURE, OBP_APPROACH_OBJECT);
}

/* The check stays final (push, row 4) when the robot stood on the
 * object's side (a tenth of the turn in), farther than 1.5 m, was seen
 * while backing off, or check_unsure_robot_m is 0. */
static void robots_that_cannot_hide_the_goal_leave_it_occluded(void **state)
{
	const double at[4] = { 0.1, 0.5, -1.0, 0.5 };
	const float dist[4] = { 0.5f, 2.0f, 0.5f, 0.5f };
	int i;

	(void)state;
	for (i = 0; i < 4; i++) {
		double t0 = 100.0 * (double)(i + 1), when;

		r.fw.params.check_unsure_robot_m = i == 3 ? 0.0f : 1.5f;
		r.hal.time_s = t0;
		rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
		when = at[i] < 0.0 ? 1.0 :
				     (double)r.fw.params.check_backoff_s +
					     at[i] * (double)r.fw.params
							     .scan_duration_s;
		robot_in_check_at(t0 + when, dist[i]);
		rig_at(&r, t0 + turn_end_s());
		expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED,
		       OBP_PUSH_OBJECT);
	}
}

/* The distance the robot estimates for a robot distance_m off, dead
 * ahead. */
static float estimated_robot_m(float distance_m)
{
	struct percept pc;

	rig_percept_of_target(&r, HAL_COLOUR_GREEN, 0.0f, 0.128f, distance_m,
			      &pc);
	assert_true(pc.robot.visible);
	return pc.robot.distance_m;
}

/* Only a robot nearer than check_unsure_robot_m can hide the goal: one
 * estimated exactly at it leaves the goal occluded (push), one a hair
 * inside makes the check unsure. */
static void a_robot_at_the_limit_cannot_hide_the_goal(void **state)
{
	float at_m = estimated_robot_m(0.5f);

	(void)state;
	r.fw.params.check_unsure_robot_m = at_m;
	r.hal.time_s = 100.0;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	robot_in_check_at(100.0 + half_turn_s(), 0.5f);
	rig_at(&r, 100.0 + turn_end_s());
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);

	r.fw.params.check_unsure_robot_m = nextafterf(at_m, 10.0f);
	r.hal.time_s = 200.0;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	robot_in_check_at(200.0 + half_turn_s(), 0.5f);
	rig_at(&r, 200.0 + turn_end_s());
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_UNSURE, OBP_APPROACH_OBJECT);
}

/* One check turn from now, with a robot behind at its half way: where
 * it ends. */
static uint8_t check_with_robot_behind(void)
{
	double t0;

	assert_int_equal(r.fw.obp.rec.state, OBP_CHECK_FOR_GOAL);
	t0 = r.fw.obp.rec.entered_s;
	robot_in_check_at(t0 + half_turn_s(), 0.5f);
	rig_at(&r, t0 + turn_end_s());
	return r.fw.obp.rec.state;
}

/* check_unsure_max (2): on coming to the object, two unsure checks,
 * then the third pushes, robot or not; once pushing there, a check
 * without the goal is final. Circling (or searching, or resting) leaves
 * the object: on coming back, checks may be unsure again. */
static void unsure_checks_are_few(void **state)
{
	int i;

	(void)state;
	r.fw.params.check_unsure_robot_m = 1.5f;
	r.fw.params.check_unsure_max = 2;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	for (i = 0; i < 3; i++) {
		see_object_touching();
		rig_step(&r, 0.05);
		assert_int_equal(check_with_robot_behind(),
				 i < 2 ? OBP_APPROACH_OBJECT : OBP_PUSH_OBJECT);
	}
	/* Pushed push_check_s (12 s): the check after it is final. */
	see_object_touching();
	rig_at(&r, r.fw.obp.rec.entered_s + 12.05);
	assert_int_equal(check_with_robot_behind(), OBP_PUSH_OBJECT);

	/* Home in view: circle, for the rig's 8 s, then back. */
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 0, 10);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_MOVE_AROUND_OBJECT);
	r.fw.obp.state_limit_s = 1.0;
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	rig_at(&r, r.fw.obp.rec.entered_s + 1.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_APPROACH_OBJECT);
	rig_step(&r, 0.05);
	assert_int_equal(check_with_robot_behind(), OBP_APPROACH_OBJECT);

	/* The second unsure check, then pushing again, then the object
	 * lost: searched for and found again, it is a new arrival. */
	see_object_touching();
	rig_step(&r, 0.05);
	assert_int_equal(check_with_robot_behind(), OBP_APPROACH_OBJECT);
	see_object_touching();
	rig_step(&r, 0.05);
	assert_int_equal(check_with_robot_behind(), OBP_PUSH_OBJECT);
	rig_at(&r, r.fw.obp.rec.entered_s + 2.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
	see_object_far();
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_APPROACH_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	rig_step(&r, 0.05);
	assert_int_equal(check_with_robot_behind(), OBP_APPROACH_OBJECT);
}

/* Push Mode starts afresh: checks left over from an earlier stint in it
 * (before a spell in Guide Mode) do not count. */
static void push_mode_starts_with_no_checks(void **state)
{
	(void)state;
	r.fw.params.check_unsure_robot_m = 1.5f;
	r.fw.params.check_unsure_max = 1;
	r.fw.obp.checks_here = 7;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	see_object_touching();
	rig_step(&r, 0.05);
	assert_int_equal(check_with_robot_behind(), OBP_APPROACH_OBJECT);
}

/* obp_table row 18 (push_unseen_s 60, off by default): the object hides
 * the goal only from where the goal was in view just before. A check
 * turn that saw no goal, with none seen for more than 60 s in Push Mode,
 * circles the object instead of pushing (a wall may hide the goal);
 * exactly 60 s still pushes (row 4). */
static void a_check_with_no_goal_for_long_circles(void **state)
{
	(void)state;
	r.fw.params.push_unseen_s = 60.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL); /* Push Mode from t = 0 */
	see_object_touching();
	/* Each check: 2.5 s back, a 2.7 s turn. */
	check_ends(54.0, 60.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	check_ends(54.2, 60.2, OBP_EV_GOAL_UNSEEN, OBP_MOVE_AROUND_OBJECT);
}

/* A goal in view restarts that clock, and push_unseen_s 0 pushes after
 * any time without one (Chen et al.'s OBP). */
static void a_goal_seen_lets_the_check_push(void **state)
{
	(void)state;
	r.fw.params.push_unseen_s = 60.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 100.0);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 100, 103);
	rig_at(&r, 100.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	check_ends(153.0, 159.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);

	r.fw.params.push_unseen_s = 0.0f;
	check_ends(1000.0, 1006.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
}

/* obp_table row 19 (blind_retrace_s 20, off by default): a check turn
 * that saw no goal, with none seen for more than 20 s, goes round the
 * object before it pushes: pushed from where it arrived, the object would
 * go on away from where the robot came. Exactly 20 s still pushes. */
static void a_blind_check_goes_round_first(void **state)
{
	(void)state;
	r.fw.params.blind_retrace_s = 20.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL); /* Push Mode from t = 0 */
	see_object_touching();
	check_ends(14.0, 20.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	check_ends(14.2, 20.2, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);
}

/* Once round, the next blind check pushes: going round never repeats
 * until a goal comes into view, or the object is lost and found again;
 * blind_retrace_s 0 pushes at once (OBP). */
static void going_round_happens_once_a_stint(void **state)
{
	(void)state;
	r.fw.params.blind_retrace_s = 20.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	check_ends(24.0, 30.0, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);
	check_ends(54.0, 60.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);

	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 100, 103);
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 100.0);
	rig_at(&r, 100.05);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	check_ends(114.0, 120.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
	check_ends(114.1, 120.1, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);

	/* Lost while going round (last seen at 120.1 s) and found again:
	 * a fresh arrival goes round again. */
	fake_hal_clear_blobs(&r.hal);
	r.hal.ir[HAL_IR_FRONT_LEFT] = 0;
	r.hal.ir[HAL_IR_FRONT_RIGHT] = 0;
	rig_at(&r, 122.15);
	expect(OBP_GO_ROUND, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT);
	see_object_touching();
	check_ends(134.0, 140.0, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);

	r.fw.params.blind_retrace_s = 0.0f;
	fake_hal_clear_blobs(&r.hal);
	see_object_touching();
	check_ends(1000.0, 1006.0, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
}

static void see_object_at(float bearing_rad)
{
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, bearing_rad, 0.45f, 2.0f);
}

/* Sonar ranges in cm: the 46-degree pair, then the 90-degree pair. */
static void sonars(int16_t left_46, int16_t right_46, int16_t left_90,
		   int16_t right_90)
{
	r.hal.sonar_cm[HAL_SONAR_FRONT_LEFT] = left_46;
	r.hal.sonar_cm[HAL_SONAR_FRONT_RIGHT] = right_46;
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = left_90;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = right_90;
}

/* As check_ends, with one tick 0.1 s before the backing off (2.5 s) ends,
 * where the sonars are read. */
static void backed_off_check_ends(double entered_s, double at_s, uint8_t event,
				  uint8_t to)
{
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, entered_s);
	rig_at(&r, entered_s + 2.4);
	rig_at(&r, at_s);
	expect(OBP_CHECK_FOR_GOAL, event, to);
}

/* obp_table row 24 (wall_behind_m 1.5, off by default): backed off from
 * an object pressed against a wall, both 46-degree sonars echo from the
 * wall beside it (1.15 m, with nothing at the sides): the check that saw
 * no goal goes round the object first. wall_behind_m 0 pushes (OBP). */
static void a_wall_behind_the_object_goes_round_first(void **state)
{
	(void)state;
	r.fw.params.wall_behind_m = 1.5f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	sonars(115, 115, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO);
	backed_off_check_ends(14.0, 20.0, OBP_EV_WALL_BEHIND, OBP_GO_ROUND);

	see_object_touching();
	r.fw.params.wall_behind_m = 0.0f;
	backed_off_check_ends(34.0, 40.0, OBP_EV_GOAL_OCCLUDED,
			      OBP_PUSH_OBJECT);
}

/* Each 46-degree echo must lie from 0.45 m (nearer: a robot beside) to
 * wall_behind_m (1.5), on both sides, with the object within 0.2 rad of
 * the view's centre; otherwise the check pushes. */
static void only_a_wall_on_both_sides_is_behind(void **state)
{
	static const struct {
		int16_t left_46, right_46;
		float object_rad;
		uint8_t event, to;
	} cases[] = {
		{ 115, HAL_SONAR_NO_ECHO, 0.0f, OBP_EV_GOAL_OCCLUDED,
		  OBP_PUSH_OBJECT },
		{ 44, 115, 0.0f, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT },
		{ 46, 115, 0.0f, OBP_EV_WALL_BEHIND, OBP_GO_ROUND },
		{ 115, 151, 0.0f, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT },
		{ 115, 149, 0.0f, OBP_EV_WALL_BEHIND, OBP_GO_ROUND },
		{ 115, 115, 0.25f, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT },
		{ 115, 115, -0.15f, OBP_EV_WALL_BEHIND, OBP_GO_ROUND },
	};
	size_t i;

	(void)state;
	r.fw.params.wall_behind_m = 1.5f;
	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		double t0 = 100.0 * (double)(i + 1);

		rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
		fake_hal_clear_blobs(&r.hal);
		fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE,
				    cases[i].object_rad, 0.45f, 0.6f);
		sonars(cases[i].left_46, cases[i].right_46, HAL_SONAR_NO_ECHO,
		       HAL_SONAR_NO_ECHO);
		backed_off_check_ends(t0, t0 + 6.0, cases[i].event,
				      cases[i].to);
	}
}

/* In a corridor the 46-degree sonars echo from the side walls: with the
 * 90-degree one at 68 cm a wall along that side reads about 1.39 times
 * as far (0.97 m), and only an echo 0.15 m nearer than that, below
 * 0.795 m, is a wall ahead: 80 cm pushes, 79 cm goes round. */
static void a_corridor_wall_is_not_behind(void **state)
{
	(void)state;
	r.fw.params.wall_behind_m = 1.5f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	sonars(98, 98, 68, 68);
	backed_off_check_ends(14.0, 20.0, OBP_EV_GOAL_OCCLUDED,
			      OBP_PUSH_OBJECT);
	see_object_touching();
	sonars(80, 79, 68, 68);
	backed_off_check_ends(34.0, 40.0, OBP_EV_GOAL_OCCLUDED,
			      OBP_PUSH_OBJECT);
	see_object_touching();
	sonars(79, 79, 68, 68);
	backed_off_check_ends(54.0, 60.0, OBP_EV_WALL_BEHIND, OBP_GO_ROUND);
}

/* The check goes by the sonars at the end of its backing off (2.5 s):
 * a wall seen before that and gone then does not count, nor one seen
 * only once the turn has begun. */
static void the_wall_is_judged_as_backing_off_ends(void **state)
{
	(void)state;
	r.fw.params.wall_behind_m = 1.5f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 100.0);
	sonars(115, 115, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO);
	rig_at(&r, 102.0);
	sonars(HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO,
	       HAL_SONAR_NO_ECHO);
	rig_at(&r, 102.45);
	sonars(115, 115, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO);
	rig_at(&r, 102.55);
	rig_at(&r, 106.0);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);

	/* ... while the same wall at that last tick does. */
	see_object_touching();
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 200.0);
	sonars(HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO,
	       HAL_SONAR_NO_ECHO);
	rig_at(&r, 202.0);
	sonars(115, 115, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO);
	rig_at(&r, 202.45);
	rig_at(&r, 206.0);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_WALL_BEHIND, OBP_GO_ROUND);
}

/* From a wall, going round ends a quarter round the object: backed off
 * 1 s with the object seen 0.5 rad to the left, then turning left toward
 * it at 2.327 rad/s, after (1.5708 - 0.5) / 2.327 = 0.460 s. */
static void going_round_from_a_wall_ends_a_quarter_round(void **state)
{
	(void)state;
	r.fw.params.wall_behind_m = 1.5f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	sonars(115, 115, HAL_SONAR_NO_ECHO, HAL_SONAR_NO_ECHO);
	backed_off_check_ends(94.0, 100.0, OBP_EV_WALL_BEHIND, OBP_GO_ROUND);
	r.hal.ir[HAL_IR_FRONT_LEFT] = 0;
	r.hal.ir[HAL_IR_FRONT_RIGHT] = 0;
	see_object_at(0.5f);
	rig_at(&r, 100.95);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 101.0);
	rig_run_until_transition(&r, &r.fw.obp.rec, 0.42);
	stays(OBP_GO_ROUND);
	rig_run_until_transition(&r, &r.fw.obp.rec, 0.1);
	expect(OBP_GO_ROUND, OBP_EV_GONE_ROUND, OBP_APPROACH_OBJECT);
}

/* Enter Go Round at t0 from a blind check, the object straight ahead. */
static double start_going_round(void)
{
	r.fw.params.blind_retrace_s = 20.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	check_ends(94.0, 100.0, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);
	return 100.0;
}

/* Row 20: half round the object, it approaches it again to push. The
 * direction to the object turns by the robot's heading, from its wheels
 * at a full turn per scan_duration_s (2.7 s: 2.327 rad/s), plus the
 * object's bearing. Backed off for 1 s with the object seen 0.5 rad to
 * the left, then turned left on the spot toward it (out of view now),
 * the robot is half round after (3.1416 - 0.5) / 2.327 = 1.135 s. */
static void going_round_ends_half_way_round(void **state)
{
	double t0;

	(void)state;
	t0 = start_going_round();
	see_object_at(0.5f);
	rig_at(&r, t0 + 0.95);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, t0 + 1.0);
	rig_run_until_transition(&r, &r.fw.obp.rec, 1.1);
	stays(OBP_GO_ROUND);
	rig_run_until_transition(&r, &r.fw.obp.rec, 0.1);
	expect(OBP_GO_ROUND, OBP_EV_GONE_ROUND, OBP_APPROACH_OBJECT);
}

/* ... counted from the object's bearing when going round began: seen
 * 0.2 rad to the right then, with the heading turned 2.8 rad, the object
 * seen 0.1 rad to the left leaves the robot short of half round (3.1
 * rad), 0.2 rad to the left is past it (3.2 rad). */
static void going_round_counts_the_object_bearing(void **state)
{
	(void)state;
	r.fw.params.blind_retrace_s = 20.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_at(-0.2f);
	rig_touch_front(&r);
	check_ends(94.0, 100.0, OBP_EV_GOAL_BLIND, OBP_GO_ROUND);
	r.hal.ir[HAL_IR_FRONT_LEFT] = 0;
	r.hal.ir[HAL_IR_FRONT_RIGHT] = 0;
	r.fw.obp.round_heading_rad = 2.8f;
	see_object_at(0.1f);
	rig_at(&r, 100.5); /* backing off: wheels straight */
	stays(OBP_GO_ROUND);
	see_object_at(0.2f);
	rig_at(&r, 100.55);
	expect(OBP_GO_ROUND, OBP_EV_GONE_ROUND, OBP_APPROACH_OBJECT);
}

/* Row 21: a goal in view while going round: circle as OBP does. */
static void going_round_sees_a_goal(void **state)
{
	double t0;

	(void)state;
	t0 = start_going_round();
	see_object_at(0.0f);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 10, 13);
	rig_at(&r, t0 + 0.05);
	expect(OBP_GO_ROUND, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT);
}

/* Row 22: the object out of view target_lost_s (2 s) is not yet lost, a
 * tick more is. */
static void going_round_loses_the_object(void **state)
{
	double t0;

	(void)state;
	t0 = start_going_round();
	fake_hal_clear_blobs(&r.hal);
	r.hal.ir[HAL_IR_FRONT_LEFT] = 0;
	r.hal.ir[HAL_IR_FRONT_RIGHT] = 0;
	rig_at(&r, t0 + 0.5);
	r.fw.obp.round_heading_rad = 0.0f;
	r.fw.obp.round_rate_rad_s = 0.0f;
	r.fw.params.turn_pwm = 0; /* no turn counted: only the clock runs */
	rig_at(&r, t0 + 2.0);
	stays(OBP_GO_ROUND);
	rig_at(&r, t0 + 2.05);
	expect(OBP_GO_ROUND, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT);
}

/* Row 23: not round in 40 s (held back by robots and walls), it
 * approaches and pushes anyway: exactly 40 s is not yet over. */
static void going_round_gives_up(void **state)
{
	double t0;

	(void)state;
	t0 = start_going_round();
	r.fw.params.turn_pwm = 0; /* no turn counted: only the clock runs */
	see_object_at(0.0f);
	rig_at(&r, t0 + 40.0);
	stays(OBP_GO_ROUND);
	rig_at(&r, t0 + 40.05);
	expect(OBP_GO_ROUND, OBP_EV_TIMEOUT, OBP_APPROACH_OBJECT);
}

static void every_transition_is_tested(void **state)
{
	(void)state;
	rig_assert_all_covered(&obp_table, covered);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(search_sees_object, setup),
		cmocka_unit_test_setup(approach_loses_object, setup),
		cmocka_unit_test_setup(approach_reaches_object, setup),
		cmocka_unit_test_setup(approach_times_out, setup),
		cmocka_unit_test_setup(check_finds_goal_occluded, setup),
		cmocka_unit_test_setup(check_from_a_step_back, setup),
		cmocka_unit_test_setup(a_goal_beside_the_object_is_hidden_by_it,
				       setup),
		cmocka_unit_test_setup(check_sees_home, setup),
		cmocka_unit_test_setup(check_sees_guide, setup),
		cmocka_unit_test_setup(push_sees_guide_beside_object, setup),
		cmocka_unit_test_setup(push_checks_again_after_a_while, setup),
		cmocka_unit_test_setup(push_loses_object, setup),
		cmocka_unit_test_setup(push_loses_contact, setup),
		cmocka_unit_test_setup(push_drives_back_after_a_step_back,
				       setup),
		cmocka_unit_test_setup(push_keeps_contact, setup),
		cmocka_unit_test_setup(move_around_ends, setup),
		cmocka_unit_test_setup(move_around_time_is_drawn_in_range,
				       setup),
		cmocka_unit_test_setup(move_around_loses_object, setup),
		cmocka_unit_test_setup(search_ignores_goal, setup),
		cmocka_unit_test_setup(by_default_three_robots_make_a_crowd,
				       setup),
		cmocka_unit_test_setup(crowd_judged_from_rest_near_frac,
				       setup_on),
		cmocka_unit_test_setup(approach_to_a_crowded_side_rests,
				       setup_on),
		cmocka_unit_test_setup(no_rest_far_off_or_when_off, setup_on),
		cmocka_unit_test_setup(pushing_a_robot_rests, setup_on),
		cmocka_unit_test_setup(
			robot_ahead_untouched_rests_only_in_a_crowd, setup_on),
		cmocka_unit_test_setup(
			robot_ahead_touched_rests_whatever_the_crowd, setup_on),
		cmocka_unit_test_setup(rest_ends_in_search, setup_on),
		cmocka_unit_test_setup(push_mode_forgets_the_goal_side, setup),
		cmocka_unit_test(trail_repair_off_draws_no_random_number),
		cmocka_unit_test_setup(rest_stand_backs_off_then_stands,
				       setup_on),
		cmocka_unit_test_setup(
			check_with_no_goal_for_long_loses_the_trail, setup_on),
		cmocka_unit_test_setup(push_mode_starts_with_the_goal_just_seen,
				       setup_on),
		cmocka_unit_test_setup(goal_seen_keeps_the_trail, setup_on),
		cmocka_unit_test_setup(circling_sees_goal_go_behind_the_object,
				       setup_on),
		cmocka_unit_test_setup(beside_the_object_is_within_six_pixels,
				       setup),
		cmocka_unit_test_setup(goal_hidden_as_circling_begins, setup),
		cmocka_unit_test_setup(circling_keeps_circling_otherwise,
				       setup_on),
		/* Last: it reads what the tests above covered. */
		cmocka_unit_test_setup(a_robot_behind_makes_the_check_unsure,
				       setup),
		cmocka_unit_test_setup(
			robots_that_cannot_hide_the_goal_leave_it_occluded,
			setup),
		cmocka_unit_test_setup(a_robot_at_the_limit_cannot_hide_the_goal,
				       setup),
		cmocka_unit_test_setup(unsure_checks_are_few, setup),
		cmocka_unit_test_setup(push_mode_starts_with_no_checks, setup),
		cmocka_unit_test_setup(a_check_with_no_goal_for_long_circles,
				       setup),
		cmocka_unit_test_setup(a_goal_seen_lets_the_check_push, setup),
		cmocka_unit_test_setup(a_blind_check_goes_round_first, setup),
		cmocka_unit_test_setup(going_round_happens_once_a_stint, setup),
		cmocka_unit_test_setup(a_wall_behind_the_object_goes_round_first,
				       setup),
		cmocka_unit_test_setup(only_a_wall_on_both_sides_is_behind,
				       setup),
		cmocka_unit_test_setup(a_corridor_wall_is_not_behind, setup),
		cmocka_unit_test_setup(the_wall_is_judged_as_backing_off_ends,
				       setup),
		cmocka_unit_test_setup(
			going_round_from_a_wall_ends_a_quarter_round, setup),
		cmocka_unit_test_setup(going_round_ends_half_way_round, setup),
		cmocka_unit_test_setup(going_round_counts_the_object_bearing,
				       setup),
		cmocka_unit_test_setup(going_round_sees_a_goal, setup),
		cmocka_unit_test_setup(going_round_loses_the_object, setup),
		cmocka_unit_test_setup(going_round_gives_up, setup),
		cmocka_unit_test(every_transition_is_tested),
	};

	return cmocka_run_group_tests_name("obp transitions", tests, NULL,
					   NULL);
}
