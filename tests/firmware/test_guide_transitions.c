/*
 * test_guide_transitions.c - every transition of Guide Mode (guide_table),
 * driven by what the robot sees through the fake HAL. Each test states the
 * state it expects, from the thesis's Fig. 3.3 (and Fig. 3.4 for the
 * robot in the line of sight) or the row of docs/firmware.md's guide_table
 * it checks; limits are tried on both sides.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "perception.h"
#include "rig.h"

static uint8_t covered[GUIDE_TRANSITION_COUNT];

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void expect(uint8_t from, uint8_t event, uint8_t to)
{
	rig_expect_transition(&guide_table, &r.fw.guide.rec, from, event, to,
			      covered);
}

static void stays(uint8_t state)
{
	rig_expect_stay(&guide_table, &r.fw.guide.rec, state,
			r.fw.guide.rec.transition_count);
	assert_int_equal(r.fw.mode.rec.state, MODE_GUIDE);
}

static void see_object_at(float distance_m)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, distance_m);
}

static void see_home_at(float distance_m)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.0f, 0.5f, distance_m);
}

static void see_guide_at(float distance_m)
{
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f,
			    distance_m);
}

/* The distance the robot estimates for what the fake HAL shows now. */
static float estimated_goal_m(void)
{
	struct percept pc;

	percept_update(&pc, &r.fw.params, r.hal.ir, r.hal.sonar_cm,
		       &r.hal.frame, 0.0);
	assert_true(pc.goal.visible);
	return pc.goal.distance_m;
}

/* Fig. 3.3: Explore for Object --object seen--> Approach Object (row 0). */
static void explore_sees_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	rig_step(&r, 0.05);
	stays(GUIDE_EXPLORE_FOR_OBJECT);
	see_object_at(4.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_OBJECT, GUIDE_EV_OBJECT_SEEN,
	       GUIDE_APPROACH_OBJECT);
}

/* docs/firmware.md guide_table row 1: out of view 2 s is not yet lost. */
static void approach_object_loses_it(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	rig_at(&r, 2.0);
	stays(GUIDE_APPROACH_OBJECT);
	rig_at(&r, 2.05);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_LOST,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* Fig. 3.3: Approach Object --reached--> Check Home & Object (row 2). */
static void approach_object_reaches_it(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	see_object_at(0.3f);
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_REACHED,
	       GUIDE_CHECK_HOME_OBJECT);
}

/* docs/firmware.md guide_table row 3: approach_timeout_s is 40 s. */
static void approach_object_times_out(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	see_object_at(4.0f);
	rig_run(&r, 39.9);
	rig_at(&r, 40.0);
	stays(GUIDE_APPROACH_OBJECT);
	rig_at(&r, 40.05);
	expect(GUIDE_APPROACH_OBJECT, GUIDE_EV_TIMEOUT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* Fig. 3.3: from the object, Home or a guide observable: "the robot
 * starts to perform the Push Mode" (row 4, then mode_table row 4). */
static void check_sees_goal_and_joins_pushers(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	see_object_at(0.3f);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 2, 4);
	rig_step(&r, 0.05);
	expect(GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_GOAL_SEEN, GUIDE_DONE);
	/* Done means Push Mode from the start. */
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
}

/* Fig. 3.3: no goal after the full turn: explore back (row 5), at the
 * instant the turn (scan_duration_s) is over. */
static void check_sees_no_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	see_object_at(0.3f);
	rig_at(&r, (double)r.fw.params.scan_duration_s - 0.01);
	stays(GUIDE_CHECK_HOME_OBJECT);
	/* It turns on the spot while it looks. */
	assert_true(r.hal.right_pwm > 0 && r.hal.left_pwm == -r.hal.right_pwm);
	rig_at(&r, (double)r.fw.params.scan_duration_s);
	expect(GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_NO_GOAL,
	       GUIDE_EXPLORE_FOR_GOAL);
}

/* Fig. 3.3: Explore for Home or guide --seen--> Approach (row 6). */
static void explore_for_goal_sees_guide(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_step(&r, 0.05);
	stays(GUIDE_EXPLORE_FOR_GOAL);
	see_guide_at(r.fw.params.guide_spacing_m + 1.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL);
}

/* docs/firmware.md guide_table row 7: the goal first seen already within
 * its spacing: join the pushers. */
static void explore_for_goal_finds_trail_already_here(void **state)
{
	(void)state;
	/* "Near" as the spacing (join_near_m 0); join_near_m has its own
	 * test. */
	r.fw.params.join_near_m = 0.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f,
			    r.fw.params.guide_spacing_m - 0.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_false(fw_is_guide(&r.fw));
}

/* guide_table row 16: approaching, a guide comes within join_near_m
 * (1.5 m) before the robot found a place to stand (here a wall 0.3 m off
 * its side): it joins the pushers rather than stand beside that guide.
 * At 1.6 m not yet; with join_near_m 0 never. */
static void approach_goal_joins_when_it_reaches_a_guide(void **state)
{
	(void)state;
	r.fw.params.join_near_m = 1.5f;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 30;
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f, 1.6f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.0f, 0.128f, 1.4f);
	r.fw.params.join_near_m = 0.0f;
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	r.fw.params.join_near_m = 1.5f;
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
}

/* join_near_m (1.5 m here) narrows "near": a guide first seen at 1.3 m
 * sends the explorer to push (row 7); one at 2.5 m, within the 3.5 m
 * spacing but beyond 1.5 m, is approached (row 6): the trail does not
 * quite reach here, so it may stand. */
static void explore_for_goal_near_is_join_near_m(void **state)
{
	(void)state;
	r.fw.params.join_near_m = 1.5f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f, 2.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL);
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f, 1.3f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
}

/* The distance the robot estimates for a guide distance_m off, at
 * bearing 0.2 rad. */
static float estimated_guide_m(float distance_m)
{
	struct percept pc;

	rig_percept_of_target(&r, HAL_COLOUR_ORANGE, 0.2f, 0.128f, distance_m,
			      &pc);
	assert_true(pc.goal.visible);
	return pc.goal.distance_m;
}

/* "Within join_near_m" includes a guide estimated exactly at it; one a
 * hair beyond is approached. */
static void explore_for_goal_near_includes_the_limit(void **state)
{
	float at_m = estimated_guide_m(1.3f);

	(void)state;
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.2f, 0.128f, 1.3f);
	r.fw.params.join_near_m = at_m;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
	r.fw.params.join_near_m = nextafterf(at_m, 0.0f);
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL);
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

/* The spacing is Home's (5 m) for Home, the guides' (3.5 m) for a guide;
 * a goal exactly at the spacing is within it. */
static void goal_spacing_depends_on_the_goal(void **state)
{
	(void)state;
	/* "Near" as the spacing (join_near_m 0); join_near_m has its own
	 * test. */
	r.fw.params.join_near_m = 0.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	/* 5 m from Home, 3.5 m from a guide: 4.5 m is near Home only. */
	r.fw.params.guide_spacing_home_m = 5.0f;
	r.fw.params.guide_spacing_m = 3.5f;
	see_home_at(4.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);

	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	fake_hal_clear_blobs(&r.hal);
	see_guide_at(4.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL);

	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	r.fw.params.guide_spacing_m = estimated_goal_m();
	rig_step(&r, 0.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
}

/* docs/firmware.md guide_table row 8: nothing for 900 s: find the object
 * again. */
static void explore_for_goal_gives_up(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_at(&r, 900.0);
	stays(GUIDE_EXPLORE_FOR_GOAL);
	rig_at(&r, 900.05);
	expect(GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_TIMEOUT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* Fig. 3.4: another robot in the line of sight to the goal: abandon and
 * go back to the object (row 9). */
static void approach_goal_abandons_for_robot_in_sight(void **state)
{
	(void)state;
	/* Abandon at once, as the thesis (waiting has its own test). */
	r.fw.params.abandon_wait_s = 0.0f;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	/* A robot nearer than Home, right in front of it. */
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 1.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

static void approach_goal_ignores_robot_off_the_line(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.4f, 0.128f, 1.0f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
}

/* Ours (docs/firmware.md, line-of-sight rule): a robot behind the goal is
 * not in the way; abandon_on_any_robot = 1 is the thesis's rule. */
static void approach_goal_ignores_robot_behind_goal_unless_strict(void **state)
{
	(void)state;
	/* Abandon at once, as the thesis (waiting has its own test). */
	r.fw.params.abandon_wait_s = 0.0f;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	/* Same bearing, but farther than Home: behind it, not in the way. */
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f,
			    r.fw.params.guide_spacing_home_m + 4.0f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	r.fw.params.abandon_on_any_robot = 1;
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* docs/firmware.md guide_table row 10: goal out of view 2 s is not yet
 * lost, a tick more is. */
static void approach_goal_loses_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	rig_at(&r, 2.0);
	stays(GUIDE_APPROACH_GOAL);
	rig_at(&r, 2.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL);
}

/* The goal seen keeps the approach alive; the clock restarts on entry. */
static void approach_goal_remembers_the_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_GOAL);
	rig_at(&r, 10.0);
	see_guide_at(r.fw.params.guide_spacing_m + 2.0f);
	rig_at(&r, 10.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_GOAL);
	rig_at(&r, 11.0);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 13.0);
	stays(GUIDE_APPROACH_GOAL);
	rig_at(&r, 13.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL);
}

/* Fig. 3.3: close enough to Home: stand, shell orange (row 11). */
static void approach_goal_places_itself(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.5f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m - 0.8f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	assert_true(fw_is_guide(&r.fw));
}

/* Behind an earlier guide the spacing is the guides' own, shorter one. */
static void approach_goal_stands_nearer_to_a_guide(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_guide_at(r.fw.params.guide_spacing_m + 0.6f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	fake_hal_clear_blobs(&r.hal);
	see_guide_at(r.fw.params.guide_spacing_m - 0.6f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* docs/firmware.md guide_table row 11: no side sonar nearer than
 * guide_wall_clearance_m; exactly at it is clear. A 0 cm echo is a wall. */
static void no_guide_stands_by_a_wall(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(3.0f);
	r.hal.sonar_cm[HAL_SONAR_FRONT_RIGHT] = 59;
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	r.hal.sonar_cm[HAL_SONAR_FRONT_RIGHT] = 0;
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	/* 50 cm reads as exactly 0.5 m. */
	r.fw.params.guide_wall_clearance_m = 0.5f;
	r.hal.sonar_cm[HAL_SONAR_FRONT_RIGHT] = 50;
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* One tick with the 90-degree sonars' echoes at left_cm and right_cm. */
static void step_with_sides_at(int16_t left_cm, int16_t right_cm)
{
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = left_cm;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = right_cm;
	rig_step(&r, 0.05);
}

/* In a doorway's middle on the way to Home 3 m off: both 90-degree
 * sonars at 44 cm, within 0.15 m of each other. */
static void walk_to_home_through_a_doorway(void)
{
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(3.0f);
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 44;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 44;
}

/* door_stand_m (0.7 m here): in the middle of a doorway (both 90-degree
 * sonars at 44 cm, within 0.15 m of each other) a guide stands though
 * the walls are nearer than the 0.6 m clearance (row 11); 30 and 58 cm
 * is beside a door post, not in its middle: no; off, never. */
static void a_guide_stands_in_a_doorway(void **state)
{
	(void)state;
	walk_to_home_through_a_doorway();
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL); /* off by default */
	r.fw.params.door_stand_m = 0.7f;
	step_with_sides_at(30, 58);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(44, 44);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* "Alike" includes sides exactly 0.15 m apart: 64 and 49 cm (0.64f -
 * 0.49f is 0.15f to the last bit) stand in the doorway, 65 and 49 cm do
 * not. */
static void doorway_stand_sides_alike_at_the_limit(void **state)
{
	(void)state;
	walk_to_home_through_a_doorway();
	r.fw.params.door_stand_m = 0.7f;
	step_with_sides_at(65, 49);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(64, 49);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* door_backout_s (8 s here): in a doorway's middle, walking to its goal,
 * a would-be guide backs out (row 22), reversing on both wheels; beside a
 * door post (30 and 58 cm), or with either side at 55 cm (alike, but
 * wider than a doorway), it walks on, and off (0) it never backs out. */
static void a_guide_backs_out_of_a_doorway(void **state)
{
	(void)state;
	walk_to_home_through_a_doorway();
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL); /* off by default */
	r.fw.params.door_backout_s = 8.0f;
	step_with_sides_at(30, 58);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(50, 55);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(55, 50);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(44, 44);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_DOORWAY, GUIDE_BACK_OUT);
	assert_true(r.hal.left_pwm < 0 && r.hal.right_pwm < 0);
}

/* Sides "alike" include sides exactly DOOR_CENTRED_M apart: 19 cm and
 * 4 cm (0.19f - 0.04f is 0.15f to the last bit) back out, 20 cm and 4 cm
 * do not. */
static void doorway_sides_alike_at_the_limit(void **state)
{
	(void)state;
	walk_to_home_through_a_doorway();
	r.fw.params.door_backout_s = 8.0f;
	step_with_sides_at(20, 4);
	stays(GUIDE_APPROACH_GOAL);
	step_with_sides_at(19, 4);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_DOORWAY, GUIDE_BACK_OUT);
}

/* door_backout_s 8 s: in a doorway's middle on the way Home, it backs
 * out (row 22). */
static void start_backing_out(void)
{
	r.fw.params.door_backout_s = 8.0f;
	walk_to_home_through_a_doorway();
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_DOORWAY, GUIDE_BACK_OUT);
}

/* Backing out, it keeps facing the goal: with Home to its left the right
 * wheel reverses slower, turning it left. After 8 s it stands (row 23);
 * just before, not yet. */
static void backing_out_faces_the_goal_then_stands(void **state)
{
	double t0;

	(void)state;
	start_backing_out();
	t0 = r.hal.time_s;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.3f, 0.5f, 3.0f);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm < 0 && r.hal.right_pwm < 0);
	assert_true(r.hal.right_pwm > r.hal.left_pwm);
	rig_at(&r, t0 + 7.95);
	stays(GUIDE_BACK_OUT);
	rig_at(&r, t0 + 8.0);
	expect(GUIDE_BACK_OUT, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* Something behind (a back IR at contact) ends the backing out at once
 * (row 23); a goal out of view for target_lost_s (2 s) ends it in a
 * search for one (row 24). */
static void backing_out_stops_at_contact_or_without_the_goal(void **state)
{
	double t0;

	(void)state;
	start_backing_out();
	r.hal.ir[HAL_IR_BACK] = 3900;
	rig_step(&r, 0.05);
	expect(GUIDE_BACK_OUT, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);

	r.hal.ir[HAL_IR_BACK] = 0;
	start_backing_out();
	t0 = r.hal.time_s;
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, t0 + 2.0);
	stays(GUIDE_BACK_OUT);
	rig_at(&r, t0 + 2.05);
	expect(GUIDE_BACK_OUT, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL);
}

/* guide_walk_s (4 s here): a robot that sees the goal within its spacing
 * from where it entered the approach does not stand for 4 s; at 4 s it
 * does (row 11). Off (0), it stands on the first tick. */
static void a_guide_walks_before_it_stands(void **state)
{
	double entered;

	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(3.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);

	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	entered = r.hal.time_s;
	r.fw.params.guide_walk_s = 4.0f;
	rig_run(&r, 3.9);
	rig_at(&r, entered + 3.95);
	stays(GUIDE_APPROACH_GOAL);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	/* Walking on toward the goal, not standing still. */
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm > 0);
	rig_at(&r, entered + 4.0);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* In a corridor a guide stands only near its middle. */
static void no_guide_stands_off_centre_in_a_corridor(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_at(3.0f);
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 70;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 150;
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 100;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 100;
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
}

/* Fig. 3.3: Light Color & Turn --object seen--> Follow Object & Wait
 * (row 12). */
static void light_and_turn_sees_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_LIGHT_AND_TURN);
	rig_run(&r, 5.0);
	stays(GUIDE_LIGHT_AND_TURN);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	see_object_at(4.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
}

/* docs/firmware.md guide_table row 13: object out of view 2 s is not yet
 * lost, a tick more is. */
static void follow_loses_object(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	rig_at(&r, 2.0);
	stays(GUIDE_FOLLOW_OBJECT);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	rig_at(&r, 2.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_LOST, GUIDE_LIGHT_AND_TURN);
}

/* Fig. 3.3: the object close enough: join the pushers (row 14, with
 * lead_s 0, the thesis's guide). */
static void follow_object_arrives(void **state)
{
	(void)state;
	r.fw.params.lead_s = 0.0f;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.2f, 0.45f, 3.0f);
	rig_step(&r, 0.05);
	stays(GUIDE_FOLLOW_OBJECT);
	/* It turns toward the object but stays where it stands. */
	assert_true(r.hal.right_pwm > 0 && r.hal.left_pwm == -r.hal.right_pwm);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(r.fw.params.guide_join_m - 0.1f);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

/* Exactly guide_join_m away is arrived; so is an object that fills the
 * view, however far the estimate says it is. */
static void follow_object_arrival_edges(void **state)
{
	(void)state;
	r.fw.params.lead_s = 0.0f;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	see_object_at(2.0f);
	{
		struct percept pc;

		percept_update(&pc, &r.fw.params, r.hal.ir, r.hal.sonar_cm,
			       &r.hal.frame, 0.0);
		r.fw.params.guide_join_m = pc.object.distance_m;
	}
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE);

	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	r.fw.params.guide_join_m = 0.01f;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 0, 120);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE);
}

/* ---- Ours (issue #10; docs/firmware.md "Crowds, resting and repair") */

/* The abandon cap and the guide's wait are off by default
 * (docs/firmware.md); these tests switch them on at the values tried. */
static int setup_on(void **state)
{
	(void)state;
	rig_init(&r);
	r.fw.params.abandon_max = 3;
	r.fw.params.guide_wait_max_s = 900.0f;
	return 0;
}

/* Home 1 m beyond its spacing with a robot right in front of it, nearer. */
static void see_home_blocked(void)
{
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 1.0f);
}

/* Fig. 3.4's abandon, but not for ever: abandon_max (3) abandons in a
 * row, then the would-be guide stands anyway (row 11, placed), and
 * standing clears the count. */
static void abandons_are_capped(void **state)
{
	int i;

	(void)state;
	/* Abandon at once, as the thesis (waiting has its own test). */
	r.fw.params.abandon_wait_s = 0.0f;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	for (i = 0; i < 3; i++) {
		fsm_reset(&r.fw.guide.rec, GUIDE_APPROACH_GOAL, r.hal.time_s);
		see_home_blocked();
		rig_step(&r, 0.05);
		expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
		       GUIDE_EXPLORE_FOR_OBJECT);
	}
	assert_int_equal(r.fw.guide.abandons, 3);
	fsm_reset(&r.fw.guide.rec, GUIDE_APPROACH_GOAL, r.hal.time_s);
	see_home_blocked();
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	/* With no wait (abandon_wait_s 0) it walks on toward the goal
	 * rather than stand behind the robot in the way for ever. */
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm > 0);
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m - 0.8f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 1.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
	assert_int_equal(r.fw.guide.abandons, 0);
}

/* Guide Mode starts afresh: abandons left over from an earlier stint in
 * it (before a spell in Push Mode) do not count, so the first robot in
 * the line of sight is abandoned for (row 9). */
static void guide_mode_starts_with_no_abandons(void **state)
{
	(void)state;
	r.fw.params.abandon_wait_s = 0.0f;
	r.fw.guide.abandons = 3;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_blocked();
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* abandon_wait_s (20 s here): a robot in the line of sight is waited for,
 * standing still; one that passes (10 s, then clear) costs nothing; one
 * that stays 20 s is abandoned for (row 9), as the thesis does at once. */
static void a_robot_in_the_line_of_sight_is_waited_for(void **state)
{
	(void)state;
	r.fw.params.abandon_wait_s = 20.0f;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	see_home_blocked();
	rig_run(&r, 10.0);
	stays(GUIDE_APPROACH_GOAL);
	assert_int_equal(r.hal.left_pwm, 0);
	assert_int_equal(r.hal.right_pwm, 0);
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m + 1.0f);
	rig_step(&r, 0.05);
	stays(GUIDE_APPROACH_GOAL);
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm > 0);
	see_home_blocked();
	rig_run(&r, 19.9);
	stays(GUIDE_APPROACH_GOAL);
	rig_run(&r, 0.2);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
	       GUIDE_EXPLORE_FOR_OBJECT);
}

/* abandon_max = 0 is the thesis's rule: abandon every time. */
static void abandon_max_zero_always_abandons(void **state)
{
	int i;

	(void)state;
	/* Abandon at once, as the thesis (waiting has its own test). */
	r.fw.params.abandon_wait_s = 0.0f;
	r.fw.params.abandon_max = 0;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	for (i = 0; i < 6; i++) {
		fsm_reset(&r.fw.guide.rec, GUIDE_APPROACH_GOAL, r.hal.time_s);
		see_home_blocked();
		rig_step(&r, 0.05);
		expect(GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
		       GUIDE_EXPLORE_FOR_OBJECT);
	}
}

/* guide_table row 15: a guide that has not seen the object for
 * guide_wait_max_s (900 s) goes back to looking for it; at 900 s not
 * yet. */
static void guide_waiting_too_long_explores(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_LIGHT_AND_TURN);
	rig_at(&r, 900.0);
	stays(GUIDE_LIGHT_AND_TURN);
	rig_at(&r, 900.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_TIMEOUT,
	       GUIDE_EXPLORE_FOR_OBJECT);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	assert_false(fw_is_guide(&r.fw));
}

/* The object seen restarts the wait; guide_wait_max_s = 0 waits for
 * ever. */
static void guide_wait_restarts_and_can_be_off(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	see_object_at(4.0f);
	rig_at(&r, 500.0);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 502.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_LIGHT_AND_TURN);
	rig_at(&r, 1400.0);
	stays(GUIDE_LIGHT_AND_TURN);
	rig_at(&r, 1400.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_TIMEOUT,
	       GUIDE_EXPLORE_FOR_OBJECT);

	rig_put_guide(&r, GUIDE_LIGHT_AND_TURN);
	r.fw.params.guide_wait_max_s = 0.0f;
	rig_at(&r, 10000.0);
	stays(GUIDE_LIGHT_AND_TURN);
}

/* ---- Leading the object on (lead_s; docs/firmware.md guide_table rows
 * 17-20) ----------------------------------------------------------------- */

/* Put a guide (lead_s 8 s) in Lead Object, through row 17: the object
 * arrived, and with lead_s > 0 the guide walks on instead of joining. */
static void lead_from_follow(void)
{
	r.fw.params.lead_s = 8.0f;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	see_object_at(r.fw.params.guide_join_m - 0.1f);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_LEAD, GUIDE_LEAD_OBJECT);
	fake_hal_clear_blobs(&r.hal);
}

/* Row 17: still a guide, orange, in Guide Mode. */
static void a_guide_leads_the_object_on(void **state)
{
	(void)state;
	lead_from_follow();
	assert_int_equal(r.fw.mode.rec.state, MODE_GUIDE);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	assert_true(fw_is_guide(&r.fw));
}

/* Row 18: it walks toward its goal (both wheels forward, still orange)
 * and joins the pushers once the goal is within join_near_m (1.5 m); at
 * 1.7 m not yet. */
static void a_leading_guide_joins_at_its_goal(void **state)
{
	(void)state;
	lead_from_follow();
	see_guide_at(3.0f);
	rig_step(&r, 0.05);
	stays(GUIDE_LEAD_OBJECT);
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm > 0);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	fake_hal_clear_blobs(&r.hal);
	see_guide_at(r.fw.params.join_near_m + 0.2f);
	rig_step(&r, 0.05);
	stays(GUIDE_LEAD_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_guide_at(r.fw.params.join_near_m - 0.2f);
	rig_step(&r, 0.05);
	expect(GUIDE_LEAD_OBJECT, GUIDE_EV_GOAL_NEAR, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

/* Row 19: no goal in a whole turn (turning on the spot meanwhile): join
 * here, as the thesis's guide does; a tick short of the turn, not yet. */
static void a_leading_guide_without_its_goal_joins(void **state)
{
	double entered;

	(void)state;
	lead_from_follow();
	entered = r.hal.time_s;
	rig_at(&r, entered + (double)r.fw.params.scan_duration_s - 0.05);
	stays(GUIDE_LEAD_OBJECT);
	assert_true(r.hal.left_pwm == -r.hal.right_pwm && r.hal.left_pwm != 0);
	rig_at(&r, entered + (double)r.fw.params.scan_duration_s);
	expect(GUIDE_LEAD_OBJECT, GUIDE_EV_NO_GOAL, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
}

/* Row 20: after lead_s (8 s) it looks back for the object, a guide
 * still; a goal seen in the turn, lost again, is no reason to join. */
static void a_leading_guide_looks_back(void **state)
{
	double entered;

	(void)state;
	lead_from_follow();
	entered = r.hal.time_s;
	see_guide_at(4.0f);
	rig_step(&r, 0.05);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, entered + 7.95);
	stays(GUIDE_LEAD_OBJECT);
	rig_at(&r, entered + 8.0);
	expect(GUIDE_LEAD_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_LIGHT_AND_TURN);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	assert_int_equal(r.fw.mode.rec.state, MODE_GUIDE);
}

/* lead_max (1): the object arriving again after one lead is joined as
 * row 14 has it; with lead_max 0 it is led on again; standing anew
 * (row 11) clears the count. */
static void a_guide_leads_lead_max_times(void **state)
{
	(void)state;
	lead_from_follow();
	r.fw.params.lead_max = 1;
	see_guide_at(4.0f);
	rig_run_until_transition(&r, &r.fw.guide.rec, 9.0);
	expect(GUIDE_LEAD_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_LIGHT_AND_TURN);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(4.0f);
	rig_step(&r, 0.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(r.fw.params.guide_join_m - 0.1f);
	r.fw.params.lead_max = 0;
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_LEAD, GUIDE_LEAD_OBJECT);
	assert_int_equal(r.fw.guide.leads, 2);

	r.fw.params.lead_max = 2;
	fsm_reset(&r.fw.guide.rec, GUIDE_FOLLOW_OBJECT, r.hal.time_s);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE);

	/* A robot that stands as a guide again may lead again. */
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	r.fw.guide.leads = 2;
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m - 0.5f);
	rig_step(&r, 0.05);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
	assert_int_equal(r.fw.guide.leads, 0);
}

/* A robot that comes to Guide Mode again has led nothing yet: it leads
 * the first time its object arrives, whatever it did before. */
static void guide_mode_starts_with_no_leads(void **state)
{
	(void)state;
	r.fw.params.lead_s = 8.0f;
	r.fw.params.lead_max = 1;
	r.fw.guide.leads = 1;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	see_object_at(r.fw.params.guide_join_m - 0.1f);
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_LEAD, GUIDE_LEAD_OBJECT);
}

/* ---- An object that comes no nearer (guide_stall_s; docs/firmware.md
 * guide_table row 21) ------------------------------------------------- */

/* The distance the robot estimates for the object the fake HAL shows. */
static float estimated_object_m(void)
{
	struct percept pc;

	percept_update(&pc, &r.fw.params, r.hal.ir, r.hal.sonar_cm,
		       &r.hal.frame, 0.0);
	assert_true(pc.object.visible);
	return pc.object.distance_m;
}

/* Stand as a guide by Home at `at_s` (row 11), as a guide does. */
static void stand_by_home_at(double at_s)
{
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	fake_hal_clear_blobs(&r.hal);
	see_home_at(r.fw.params.guide_spacing_home_m - 0.5f);
	rig_at(&r, at_s);
	expect(GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN);
	fake_hal_clear_blobs(&r.hal);
}

/* Row 21: a guide that has watched the object 1.8 m away (within
 * guide_stall_m, 2 m) for 120 s (guide_stall_s) without it coming
 * nearer joins the pushers; a tick before, it still waits, orange, and
 * with the object hidden for a moment (a pusher in front) too. */
static void a_guide_joins_an_object_that_comes_no_nearer(void **state)
{
	(void)state;
	r.fw.params.guide_stall_s = 120.0f;
	r.fw.params.guide_stall_m = 2.0f;
	stand_by_home_at(100.0);
	see_object_at(1.8f);
	rig_at(&r, 100.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT);
	rig_run(&r, 119.0);
	rig_at(&r, 219.95);
	stays(GUIDE_FOLLOW_OBJECT);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 220.05);
	stays(GUIDE_FOLLOW_OBJECT);
	see_object_at(1.8f);
	rig_at(&r, 220.1);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

/* Only a near object: 3 m away (beyond guide_stall_m) it is waited for
 * however long it takes; with guide_stall_m exactly its estimated
 * distance, the wait is over. */
static void a_far_object_is_waited_for(void **state)
{
	(void)state;
	r.fw.params.guide_stall_s = 120.0f;
	r.fw.params.guide_stall_m = 2.0f;
	stand_by_home_at(100.0);
	see_object_at(3.0f);
	rig_at(&r, 100.05);
	rig_run(&r, 1000.0);
	stays(GUIDE_FOLLOW_OBJECT);
	r.fw.params.guide_stall_m = estimated_object_m();
	rig_step(&r, 0.05);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE);
}

/* The wait runs from the object's last coming nearer by a tenth: from
 * 1.8 m to 1.5 m starts it again, to 1.75 m does not. */
static void a_nearer_object_is_waited_for_again(void **state)
{
	float far_m, nearer_m;

	(void)state;
	r.fw.params.guide_stall_s = 120.0f;
	r.fw.params.guide_stall_m = 2.0f;
	stand_by_home_at(100.0);
	see_object_at(1.8f);
	far_m = estimated_object_m();
	rig_run(&r, 100.0);
	stays(GUIDE_FOLLOW_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(1.5f);
	nearer_m = estimated_object_m();
	assert_true(nearer_m < 0.9f * far_m);
	rig_step(&r, 0.05);
	rig_at(&r, 200.0 + 119.9);
	stays(GUIDE_FOLLOW_OBJECT);
	rig_at(&r, 200.0 + 120.1);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE);

	stand_by_home_at(1000.0);
	see_object_at(1.8f);
	rig_at(&r, 1000.05);
	rig_run(&r, 100.0);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(1.75f);
	assert_true(estimated_object_m() >= 0.9f * far_m);
	rig_at(&r, 1000.05 + 120.0);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE);
}

/* The wait starts when the guide first sees the object, not when it
 * stood; time with the object out of view counts (it may be behind a
 * pusher), but the guide joins only with the object in view. After
 * leading the object on (row 20) the wait starts again. */
static void a_stalled_object_is_joined_in_view(void **state)
{
	(void)state;
	r.fw.params.guide_stall_s = 120.0f;
	r.fw.params.guide_stall_m = 2.0f;
	stand_by_home_at(100.0);
	rig_at(&r, 101.0);
	rig_at(&r, 500.0);
	stays(GUIDE_LIGHT_AND_TURN);
	see_object_at(1.8f);
	rig_at(&r, 500.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT);
	rig_at(&r, 600.0);
	stays(GUIDE_FOLLOW_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 605.0);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_LOST, GUIDE_LIGHT_AND_TURN);
	rig_at(&r, 700.0);
	stays(GUIDE_LIGHT_AND_TURN);
	see_object_at(1.8f);
	rig_at(&r, 700.05);
	expect(GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT);
	rig_at(&r, 700.1);
	expect(GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE);

	lead_from_follow();
	see_guide_at(4.0f);
	rig_run_until_transition(&r, &r.fw.guide.rec, 9.0);
	expect(GUIDE_LEAD_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_LIGHT_AND_TURN);
	fake_hal_clear_blobs(&r.hal);
	see_object_at(1.8f);
	rig_run(&r, 119.0);
	stays(GUIDE_FOLLOW_OBJECT);
}

/* guide_stall_s 0 (the thesis): a guide waits for the object for ever. */
static void stall_off_waits_for_ever(void **state)
{
	(void)state;
	r.fw.params.guide_stall_s = 0.0f;
	stand_by_home_at(100.0);
	see_object_at(1.8f);
	rig_at(&r, 100.05);
	rig_at(&r, 10000.0);
	stays(GUIDE_FOLLOW_OBJECT);
}

/* Wall following to the object off (seek_follow_share 0, the default):
 * Guide Mode's start draws no number for it. The generator advances as
 * for the fresh walk alone, so runs are as they were without it
 * (docs/firmware.md: a behaviour off draws nothing). */
static void seek_follow_off_draws_nothing(void **state)
{
	struct fw_rng expected;
	struct walk_ctx walk;

	(void)state;
	r.fw.params.seek_follow_share = 0.0f;
	expected = r.fw.rng;
	motion_walk_reset(&walk, &expected, &r.fw.params, r.hal.time_s);
	guide_reset(&r.fw.guide, &r.fw.rng, &r.fw.params, r.hal.time_s);
	assert_memory_equal(&expected, &r.fw.rng, sizeof(expected));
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
		cmocka_unit_test_setup(goal_spacing_depends_on_the_goal, setup),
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
		cmocka_unit_test_setup(approach_goal_remembers_the_goal, setup),
		cmocka_unit_test_setup(approach_goal_places_itself, setup),
		cmocka_unit_test_setup(approach_goal_stands_nearer_to_a_guide,
				       setup),
		cmocka_unit_test_setup(no_guide_stands_by_a_wall, setup),
		cmocka_unit_test_setup(no_guide_stands_off_centre_in_a_corridor,
				       setup),
		cmocka_unit_test_setup(a_guide_walks_before_it_stands, setup),
		cmocka_unit_test_setup(light_and_turn_sees_object, setup),
		cmocka_unit_test_setup(follow_loses_object, setup),
		cmocka_unit_test_setup(follow_object_arrives, setup),
		cmocka_unit_test_setup(follow_object_arrival_edges, setup),
		cmocka_unit_test_setup(abandons_are_capped, setup_on),
		cmocka_unit_test_setup(guide_mode_starts_with_no_abandons,
				       setup_on),
		cmocka_unit_test_setup(abandon_max_zero_always_abandons,
				       setup_on),
		cmocka_unit_test_setup(guide_waiting_too_long_explores,
				       setup_on),
		cmocka_unit_test_setup(guide_wait_restarts_and_can_be_off,
				       setup_on),
		cmocka_unit_test_setup(a_robot_in_the_line_of_sight_is_waited_for,
				       setup),
		cmocka_unit_test_setup(explore_for_goal_near_is_join_near_m,
				       setup),
		cmocka_unit_test_setup(explore_for_goal_near_includes_the_limit,
				       setup),
		cmocka_unit_test_setup(a_guide_stands_in_a_doorway, setup),
		cmocka_unit_test_setup(doorway_stand_sides_alike_at_the_limit,
				       setup),
		cmocka_unit_test_setup(a_guide_backs_out_of_a_doorway, setup),
		cmocka_unit_test_setup(doorway_sides_alike_at_the_limit, setup),
		cmocka_unit_test_setup(backing_out_faces_the_goal_then_stands,
				       setup),
		cmocka_unit_test_setup(
			backing_out_stops_at_contact_or_without_the_goal,
			setup),
		cmocka_unit_test_setup(
			approach_goal_joins_when_it_reaches_a_guide, setup),
		cmocka_unit_test_setup(a_guide_leads_the_object_on, setup),
		cmocka_unit_test_setup(a_leading_guide_joins_at_its_goal, setup),
		cmocka_unit_test_setup(a_leading_guide_without_its_goal_joins,
				       setup),
		cmocka_unit_test_setup(a_leading_guide_looks_back, setup),
		cmocka_unit_test_setup(a_guide_leads_lead_max_times, setup),
		cmocka_unit_test_setup(guide_mode_starts_with_no_leads, setup),
		cmocka_unit_test_setup(seek_follow_off_draws_nothing, setup),
		cmocka_unit_test_setup(
			a_guide_joins_an_object_that_comes_no_nearer, setup),
		cmocka_unit_test_setup(a_far_object_is_waited_for, setup),
		cmocka_unit_test_setup(a_nearer_object_is_waited_for_again,
				       setup),
		cmocka_unit_test_setup(a_stalled_object_is_joined_in_view,
				       setup),
		cmocka_unit_test_setup(stall_off_waits_for_ever, setup),
		cmocka_unit_test(every_transition_is_tested),
	};

	return cmocka_run_group_tests_name("guide transitions", tests, NULL,
					   NULL);
}
