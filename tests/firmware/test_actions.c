/*
 * test_actions.c - what each state of Push and Guide Mode does with the
 * wheels and the shell (docs/firmware.md, the "Actions" paragraphs), with
 * the default parameters: cruise and push 440, turns 350, a guide's turn
 * 150, steering 500 PWM per radian. In open space the IR read ambient, so
 * obstacle avoidance adds nothing unless a test puts something near.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <setjmp.h>
#include <cmocka.h>

#include "rig.h"

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void wheels(int left, int right)
{
	if (r.hal.left_pwm != left || r.hal.right_pwm != right)
		fail_msg("wheels %d %d, expected %d %d", r.hal.left_pwm,
			 r.hal.right_pwm, left, right);
}

static void wheels_near(int left, int right)
{
	if (r.hal.left_pwm < left - 1 || r.hal.left_pwm > left + 1 ||
	    r.hal.right_pwm < right - 1 || r.hal.right_pwm > right + 1)
		fail_msg("wheels %d %d, expected %d %d (+-1)", r.hal.left_pwm,
			 r.hal.right_pwm, left, right);
}

/* A blob centred in the 128 px image (bearing exactly 0), n px wide. */
static void centred_blob(enum hal_colour c, int n)
{
	fake_hal_add_blob(&r.hal, c, (uint16_t)(64 - n / 2),
			  (uint16_t)(63 + n / 2));
}

/* ---- Push Mode ----------------------------------------------------- */

/* Search: after its look toward the last sighting (search_turn_s,
 * 2.7 s), a straight run at cruise. */
static void search_walks_straight_at_cruise(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_at(&r, (double)r.fw.params.search_turn_s); /* the look is over */
	wheels(440, 440);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

/* With search_turn_s (2 s), a pusher that lost the object turns toward
 * where it last saw it (right, here) for 2 s, then walks. */
static void search_looks_where_the_object_was_first(void **state)
{
	(void)state;
	r.fw.params.search_turn_s = 2.0f;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	r.fw.obp.object_bearing = -0.3f; /* last seen on the right */
	rig_at(&r, r.hal.time_s + 1.95);
	wheels(350, -350);
	rig_at(&r, r.hal.time_s + 0.1);
	wheels(440, 440);
}

/* Full speed while the object is small, slower as it fills the view
 * (1.2 - share of the view, times cruise), a third of cruise at most. */
static void approach_slows_down_near_the_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 20);
	rig_step(&r, 0.05);
	wheels(440, 440);
	fake_hal_clear_blobs(&r.hal);
	centred_blob(HAL_COLOUR_BLUE, 80); /* 0.625 of the view */
	rig_step(&r, 0.05);
	wheels_near(253, 253);
	r.fw.params.object_reached_frac = 1.5f; /* never reached */
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 1,
			  126); /* clear of the edge */
	rig_step(&r, 0.05);
	wheels_near(145, 145);
}

/* Far off it avoids obstacles; once the object covers 0.3 of the view it
 * no longer does: what the IR sees is the object. */
static void approach_avoids_only_while_the_object_is_small(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	r.hal.ir[HAL_IR_LEFT_45] = 1500;
	centred_blob(HAL_COLOUR_BLUE, 20);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm > r.hal.right_pwm + 100);
	fake_hal_clear_blobs(&r.hal);
	centred_blob(HAL_COLOUR_BLUE, 40);
	rig_step(&r, 0.05);
	assert_int_equal(r.hal.left_pwm, r.hal.right_pwm);
	/* Exactly 0.3 of a 20 px line, centred: no longer avoiding. */
	r.hal.frame.width_px = 20;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 7, 12);
	rig_step(&r, 0.05);
	assert_int_equal(r.hal.left_pwm, r.hal.right_pwm);
}

/* face_first: an object cut off by the image's edge (pixel 0, the
 * left) may be right beside the robot: it turns left on the spot rather
 * than drive (avoidance would circle it round the object). Once the blob
 * is clear of the edge it drives again; off, it drives at once. */
static void approach_faces_an_object_at_the_edge(void **state)
{
	(void)state;
	r.fw.params.face_first = 1;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 0, 9);
	rig_step(&r, 0.05);
	wheels(-350, 350);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 118, 127);
	rig_step(&r, 0.05);
	wheels(350, -350);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 1, 10);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm > 0 || r.hal.right_pwm > 0);
	assert_true(r.hal.left_pwm + r.hal.right_pwm > 0);
	r.fw.params.face_first = 0;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 0, 9);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm + r.hal.right_pwm > 0);
}

/* Looking for the object it touches with its left flank (the 43-degree
 * IR at contact): a turn on the spot would only roll it round the
 * object, so it backs straight off first; then it turns. */
static void look_for_object_backs_off_a_touch(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	r.fw.obp.object_bearing = 1.2f; /* last seen on the left */
	r.hal.ir[HAL_IR_LEFT_45] = 3000;
	rig_step(&r, 0.05);
	wheels(-440, -440);
	r.hal.ir[HAL_IR_LEFT_45] = 40;
	rig_step(&r, 0.05);
	wheels(-350, 350);
	r.hal.ir[HAL_IR_RIGHT_90] = 3000; /* the other flank: no matter */
	rig_step(&r, 0.05);
	wheels(-350, 350);
}

/* Out of view, it turns toward where the object was last seen: left when
 * it has never been seen, right after seeing it on the right. */
static void approach_turns_toward_the_last_sighting(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	rig_step(&r, 0.05);
	wheels(-350, 350);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, -0.3f, 0.45f, 3.0f);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm > r.hal.right_pwm);
	fake_hal_clear_blobs(&r.hal);
	rig_step(&r, 0.05);
	wheels(350, -350);
}

/* Check for Goal: after its step back (check_backoff_s, 2.5 s), a turn
 * to the left on the spot. */
static void check_for_goal_turns_left_on_the_spot(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	rig_at(&r, 2.55);
	wheels(-350, 350);
}

/* With check_backoff_s (1 s), it reverses at cruise (440) first. */
static void check_for_goal_backs_off_first(void **state)
{
	(void)state;
	r.fw.params.check_backoff_s = 1.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	rig_at(&r, 0.95);
	wheels(-440, -440);
	rig_at(&r, 1.0);
	wheels(-350, 350);
}

/* Pushing drives into the object at push_pwm without avoiding it. */
static void push_drives_into_the_object(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 110);
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	wheels(440, 440);
	r.fw.params.push_pwm = 300;
	rig_step(&r, 0.05);
	wheels(300, 300);
	fake_hal_clear_blobs(&r.hal);
	rig_step(&r, 0.05);
	wheels(-350, 350);
}

/* Beside a wall (one 90-degree sonar within push_wall_m, 0.45 m here),
 * the pusher aims push_wall_offset_rad (0.3 rad) toward the wall, so its
 * push has a part away from the wall: 500 PWM/rad x 0.3 = 150. A wall on
 * both sides (a corridor), or the behaviour off, pushes straight. */
static void push_aims_at_the_wall_side(void **state)
{
	(void)state;
	r.fw.params.push_wall_m = 0.45f;
	r.fw.params.push_wall_offset_rad = 0.3f;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 110);
	rig_touch_front(&r);
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 30;
	rig_step(&r, 0.05);
	wheels_near(590, 290); /* wall right: veer right */
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = HAL_SONAR_NO_ECHO;
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 44;
	rig_step(&r, 0.05);
	wheels_near(290, 590);                  /* wall left: veer left */
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 45; /* not within 0.45 m */
	rig_step(&r, 0.05);
	wheels(440, 440);
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 30;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 30;
	rig_step(&r, 0.05);
	wheels(440, 440); /* both sides: a corridor */
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = HAL_SONAR_NO_ECHO;
	r.fw.params.push_wall_m = 0.0f;
	rig_step(&r, 0.05);
	wheels(440, 440); /* off */
}

/* The goal seen beside the object in the check (an orange blob at px
 * 110..113, just right of the object's px 20..107): its bearing is 48 px
 * = 22.5 degrees = pi/8 right of the object's. With push_goal_gain 1 the
 * push aims that far right of the object's centre, 500 PWM/rad x pi/8 =
 * 196 of steering; with 0.5 half of it. The next check, without the goal
 * beside the object, pushes straight again. */
static void push_aims_toward_the_goal_seen_beside_the_object(void **state)
{
	(void)state;
	r.fw.params.push_goal_gain = 1.0f;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	centred_blob(HAL_COLOUR_BLUE, 88);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_ORANGE, 110, 113);
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_CHECK_FOR_GOAL);
	fake_hal_clear_blobs(&r.hal);
	centred_blob(HAL_COLOUR_BLUE, 88);
	rig_touch_front(&r);
	rig_at(&r, 6.0);
	assert_int_equal(r.fw.obp.rec.state, OBP_PUSH_OBJECT);
	wheels_near(636, 244);
	r.fw.params.push_goal_gain = 0.5f;
	rig_step(&r, 0.05);
	wheels_near(538, 342);

	rig_at(&r, 6.0 + 12.05); /* push_check_s: a new check */
	assert_int_equal(r.fw.obp.rec.state, OBP_CHECK_FOR_GOAL);
	rig_at(&r, 6.0 + 12.05 + 6.0);
	assert_int_equal(r.fw.obp.rec.state, OBP_PUSH_OBJECT);
	wheels(440, 440);
}

/* Move Around: backs off for move_around_backoff_s (1 s), then circles
 * with the object move_around_bearing_rad (0.4) off-centre, and turns away
 * while the object is wider than move_around_max_frac (0.7). */
static void move_around_backs_off_then_circles(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_MOVE_AROUND_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 40);
	rig_at(&r, 0.95);
	wheels(-440, -440);
	rig_at(&r, 1.0);
	/* circle_dir +1 (the rig's): steer to bearing -0.4: 440 -+ 200. */
	wheels(640, 240);
	fake_hal_clear_blobs(&r.hal);
	centred_blob(HAL_COLOUR_BLUE, 100);
	rig_at(&r, 1.05);
	wheels(350, -350);
	/* Exactly 0.7 of a 10 px line is not wider. */
	r.hal.frame.width_px = 10;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 1, 7);
	rig_at(&r, 1.1);
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm > 0);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 1.15);
	wheels(-350, 350);
}

/* The tick that enters a state already does that state's action. */
static void a_new_state_acts_at_once(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_PUSH_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 60);
	rig_touch_front(&r);
	rig_step(&r, 0.05);
	wheels(440, 440);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 0, 5); /* clear of it */
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_MOVE_AROUND_OBJECT);
	wheels(-440, -440);
}

/* The side it circles is drawn on entry: both sides happen. */
static void move_around_side_is_drawn(void **state)
{
	int left = 0, right = 0, i;

	(void)state;
	r.fw.params.circle_to_goal = 0; /* Chen et al.'s random side */
	for (i = 0; i < 16; i++) {
		rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
		fake_hal_clear_blobs(&r.hal);
		fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 0, 10);
		rig_step(&r, 0.05);
		assert_int_equal(r.fw.obp.rec.state, OBP_MOVE_AROUND_OBJECT);
		left += r.fw.obp.circle_dir == 1;
		right += r.fw.obp.circle_dir == -1;
	}
	assert_int_equal(left + right, 16);
	assert_true(left > 0 && right > 0);
}

/* circle_to_goal: the side follows where the goal was seen. Pushing
 * (object dead ahead, px 44-83), Home at px 10-16, to the left: circle
 * keeping the object on the left (+1), which carries the robot round to
 * the side opposite Home; to the right: -1. In the check turn (2.7 s a
 * turn, after its 2.5 s step back) the object was ahead when the turn
 * began: Home straight ahead after a quarter turn lies to the object's
 * left (+1), after three quarters to its right (-1). Every draw, not by
 * chance. */
static void move_around_side_follows_the_goal(void **state)
{
	static const struct {
		enum obp_state from;
		double turned_s;
		uint16_t home_first_px, home_last_px; /* 128 px, 60 deg */
		int8_t side;
	} cases[] = {
		{ OBP_PUSH_OBJECT, 0.0, 10, 16, 1 },
		{ OBP_PUSH_OBJECT, 0.0, 111, 117, -1 },
		{ OBP_CHECK_FOR_GOAL, 2.5 + 0.675, 61, 66, 1 },
		{ OBP_CHECK_FOR_GOAL, 2.5 + 2.025, 61, 66, -1 },
		/* Home dead ahead as the turn begins (the object between):
		 * either way is as short; the left is taken. */
		{ OBP_CHECK_FOR_GOAL, 1.0, 61, 66, 1 },
		/* Home a little left just before the turn ends (almost a
		 * whole turn): just left of the object, as at the start. */
		{ OBP_CHECK_FOR_GOAL, 2.5 + 2.69, 40, 45, 1 },
	};
	size_t c;
	int i;

	(void)state;
	r.fw.params.circle_to_goal = 1;
	for (c = 0; c < sizeof(cases) / sizeof(cases[0]); c++)
		for (i = 0; i < 8; i++) {
			rig_put_obp(&r, cases[c].from);
			fake_hal_clear_blobs(&r.hal);
			centred_blob(HAL_COLOUR_BLUE, 40);
			rig_touch_front(&r);
			if (cases[c].from == OBP_CHECK_FOR_GOAL) {
				fake_hal_clear_blobs(&r.hal);
				rig_at(&r, r.hal.time_s + cases[c].turned_s);
			}
			fake_hal_add_blob(&r.hal, HAL_COLOUR_RED,
					  cases[c].home_first_px,
					  cases[c].home_last_px);
			rig_step(&r, 0.05);
			assert_int_equal(r.fw.obp.rec.state,
					 OBP_MOVE_AROUND_OBJECT);
			assert_int_equal(r.fw.obp.circle_dir, cases[c].side);
		}
}

/* Rest (obp_table rows 12-14): it backs off for move_around_backoff_s
 * (1 s), then turns on the spot for half a turn (1.35 s) to put the
 * object behind, then walks straight at cruise. */
static void rest_backs_off_turns_away_then_walks(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_APPROACH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.15f, 0.128f, 0.45f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.45f);
	fake_hal_add_target(&r.hal, HAL_COLOUR_GREEN, -0.15f, 0.128f, 0.45f);
	rig_at(&r, 0.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_REST);
	wheels(-440, -440);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, 1.1);
	assert_true((r.hal.left_pwm == -350 && r.hal.right_pwm == 350) ||
		    (r.hal.left_pwm == 350 && r.hal.right_pwm == -350));
	rig_at(&r, 2.3);
	assert_true(r.hal.left_pwm == -r.hal.right_pwm && r.hal.left_pwm != 0);
	rig_at(&r, 2.5);
	wheels(440, 440);
}

/* Entering Explore for Object (here: the object lost on the way to it)
 * ends any wall following of before: it wanders (seek_follow_share 0),
 * after its half turn. */
static void explore_for_object_stops_following_a_wall(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	r.fw.guide.walk.wall_side = 1;
	rig_at(&r, 2.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
}

/* A record out of range stops the wheels (and the shell stays green). */
static void unknown_state_stops(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_step(&r, 0.05);
	r.fw.obp.rec.state = OBP_STATE_COUNT;
	rig_step(&r, 0.05);
	wheels(0, 0);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	rig_step(&r, 0.05);
	r.fw.guide.rec.state = GUIDE_STATE_COUNT;
	rig_step(&r, 0.05);
	wheels(0, 0);
	r.fw.mode.rec.state = MODE_STATE_COUNT;
	r.hal.left_pwm = 7;
	rig_step(&r, 0.05);
	wheels(0, 0);
	assert_string_equal(fw_state_name(&r.fw), "?");
}

/* ---- Guide Mode ---------------------------------------------------- */

static void explore_for_object_walks_straight(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	rig_step(&r, 0.05);
	wheels(440, 440);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
}

/* Guides off (trail_seek_m 0): a guide in view changes nothing. */
static void explore_for_object_ignores_guides_when_off(void **state)
{
	(void)state;
	r.fw.params.trail_seek_m = 0.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 3.0f);
	rig_step(&r, 0.05);
	wheels(440, 440);
}

/* Seeking the trail (trail_seek_m 0.6): a guide about 3 m away on the
 * left is steered at and passed 0.35 m to one side (0.3 -+ about 0.12
 * rad: the right wheel faster by about 180 or 420 PWM, not by the 300 of
 * steering straight at it), on the same side tick after tick. */
static void explore_for_object_walks_to_a_guide(void **state)
{
	int diff, i;

	(void)state;
	r.fw.params.trail_seek_m = 0.6f;
	r.fw.params.trail_pass_s = 40.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 3.0f);
	rig_step(&r, 0.05);
	diff = r.hal.right_pwm - r.hal.left_pwm;
	if (!(diff >= 150 && diff <= 230) && !(diff >= 370 && diff <= 450))
		fail_msg("wheels %d %d: not past the guide on the left",
			 r.hal.left_pwm, r.hal.right_pwm);
	assert_true(abs(r.hal.left_pwm + r.hal.right_pwm - 880) <= 2);
	for (i = 0; i < 10; i++) {
		rig_step(&r, 0.05);
		assert_int_equal(r.hal.right_pwm - r.hal.left_pwm, diff);
	}
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
}

/* Within trail_seek_m of the guide it walks straight on past it, a
 * fresh straight run of the walk (45 s here), and guides are ignored for
 * trail_pass_s (40 s), then sought again. */
static void explore_for_object_passes_the_guide_then_ignores_guides(void **state)
{
	double passed_s;

	(void)state;
	r.fw.params.trail_seek_m = 0.6f;
	r.fw.params.trail_pass_s = 40.0f;
	r.fw.params.walk_straight_min_s = 45.0f;
	r.fw.params.walk_straight_max_s = 45.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	rig_at(&r, r.hal.time_s + 30.0);
	wheels(440, 440);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 0.5f);
	rig_step(&r, 0.05);
	wheels(440, 440);
	passed_s = r.hal.time_s;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_target(&r.hal, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 3.0f);
	/* The walk's run before the pass would have ended 15 s after it. */
	rig_at(&r, passed_s + 15.2);
	wheels(440, 440);
	rig_at(&r, passed_s + 39.9);
	wheels(440, 440);
	rig_at(&r, passed_s + 40.1);
	assert_true(r.hal.right_pwm > r.hal.left_pwm + 150);
}

/* Unlike Push Mode's, Guide Mode's approach keeps cruise speed. */
static void guide_approach_keeps_its_speed(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	centred_blob(HAL_COLOUR_BLUE, 80);
	rig_step(&r, 0.05);
	wheels(440, 440);
	/* Avoiding while small, not once 0.3 of the view. */
	r.hal.ir[HAL_IR_RIGHT_45] = 1500;
	rig_step(&r, 0.05);
	wheels(440, 440);
	fake_hal_clear_blobs(&r.hal);
	centred_blob(HAL_COLOUR_BLUE, 20);
	rig_step(&r, 0.05);
	assert_true(r.hal.right_pwm > r.hal.left_pwm + 100);
	r.hal.frame.width_px = 20;
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 7, 12);
	rig_step(&r, 0.05);
	wheels(440, 440);
}

static void guide_approach_turns_toward_the_last_sighting(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	rig_step(&r, 0.05);
	wheels(-350, 350);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, -0.3f, 0.45f, 3.0f);
	rig_step(&r, 0.05);
	fake_hal_clear_blobs(&r.hal);
	rig_step(&r, 0.05);
	wheels(350, -350);
}

static void guide_check_turns_left_on_the_spot(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	rig_step(&r, 0.05);
	wheels(-350, 350);
}

/* Entered from the object, Explore for Home or a guide first turns on the
 * spot for half a turn (0.5 x 2.7 s), then walks: straight with
 * follow_share 0, along a wall with follow_share 1. */
static void explore_for_goal_turns_away_then_walks(void **state)
{
	double t0 = (double)r.fw.params.scan_duration_s;

	(void)state;
	r.fw.params.follow_share = 0.0f;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	rig_at(&r, t0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_GOAL);
	assert_true(r.hal.left_pwm == -r.hal.right_pwm &&
		    (r.hal.right_pwm == 350 || r.hal.right_pwm == -350));
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	rig_at(&r, t0 + 1.3);
	assert_true(r.hal.left_pwm == -r.hal.right_pwm && r.hal.right_pwm != 0);
	rig_at(&r, t0 + 1.4);
	wheels(440, 440);
}

/* Following the left (or right) wall, none in sight: an arc toward it at
 * half cruise, follow_turn_rad (0.6) off: 220 -+ 300. */
static void explore_for_goal_follows_a_wall(void **state)
{
	double t0 = (double)r.fw.params.scan_duration_s;
	int i, seen_left = 0, seen_right = 0;

	(void)state;
	r.fw.params.follow_share = 1.0f;
	for (i = 0; i < 12; i++) {
		double start = r.hal.time_s;

		rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
		rig_at(&r, start + t0);
		assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_GOAL);
		assert_true(r.hal.left_pwm == -r.hal.right_pwm);
		rig_at(&r, start + t0 + 1.4);
		if (r.fw.guide.walk.wall_side > 0) {
			wheels(-80, 520);
			seen_left++;
		} else {
			assert_int_equal(r.fw.guide.walk.wall_side, -1);
			wheels(520, -80);
			seen_right++;
		}
	}
	assert_true(seen_left > 0 && seen_right > 0);
}

/* With follow_max_s 5, wall following ends 5 s after entering: still an
 * arc toward the wall at 4.95 s, and at 5 s exactly a random walk, which
 * starts with a turn on the spot at turn_pwm (350). */
static void wall_following_ends_after_follow_max_s(void **state)
{
	double t0 = (double)r.fw.params.scan_duration_s;
	double start = r.hal.time_s;

	(void)state;
	r.fw.params.follow_share = 1.0f;
	r.fw.params.follow_max_s = 5.0f;
	rig_put_guide(&r, GUIDE_CHECK_HOME_OBJECT);
	rig_at(&r, start + t0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_GOAL);
	rig_at(&r, start + t0 + 4.95);
	assert_true((r.hal.left_pwm == -80 && r.hal.right_pwm == 520) ||
		    (r.hal.left_pwm == 520 && r.hal.right_pwm == -80));
	rig_at(&r, start + t0 + 5.0);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	assert_true((r.hal.left_pwm == -350 && r.hal.right_pwm == 350) ||
		    (r.hal.left_pwm == 350 && r.hal.right_pwm == -350));
}

/* Following a wall with none in sight: the arc toward it, at half cruise
 * and follow_turn_rad (0.6) off, -80 520 toward the left, 520 -80 right. */
static void arcs_toward_the_wall_followed(void)
{
	if (r.fw.guide.walk.wall_side > 0)
		wheels(-80, 520);
	else if (r.fw.guide.walk.wall_side < 0)
		wheels(520, -80);
	else
		fail_msg("not following a wall");
}

/* The explorer has just chosen a wall to follow: a turn of the random
 * walk under way ends first (walk_turn_max_s 1.5), then it arcs toward
 * the wall. */
static void follows_a_wall_from(double t_s)
{
	rig_at(&r, t_s);
	assert_int_not_equal(r.fw.guide.walk.wall_side, 0);
	rig_at(&r, t_s + 1.6);
	arcs_toward_the_wall_followed();
}

/* An explorer for the object from now, following a wall after after_s
 * of wandering; returns now. */
static double wandering_explorer(float after_s)
{
	double start = r.hal.time_s;

	r.fw.params.seek_follow_after_s = after_s;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	return start;
}

/* seek_follow_after_s 60: an explorer that has looked for the object 60 s
 * follows a wall from then on (seek_follow_s 0: until it sees it). The
 * wait counts from Guide Mode's start (here at 1000 s, as after a pusher
 * turned explorer), not from the robot's. */
static void explore_for_object_follows_a_wall_after_wandering(void **state)
{
	double start = 1000.0;
	int side;

	(void)state;
	r.hal.time_s = start;
	r.fw.params.seek_follow_after_s = 60.0f;
	rig_put_guide(&r, GUIDE_EXPLORE_FOR_OBJECT);
	rig_at(&r, start + 59.9);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	follows_a_wall_from(start + 60.1);
	side = r.fw.guide.walk.wall_side;
	rig_at(&r, start + 5000.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	assert_int_equal(r.fw.guide.walk.wall_side, side);
	arcs_toward_the_wall_followed();
}

/* With seek_follow_s 20 it follows from 60 s to 80 s, wanders 60 s more
 * and follows again; follow_max_s (10) ends it sooner, and the wandering
 * then counts from there. */
static void seek_following_ends_and_comes_again(void **state)
{
	double start;

	(void)state;
	r.fw.params.seek_follow_s = 20.0f;
	start = wandering_explorer(60.0f);
	follows_a_wall_from(start + 60.1);
	rig_at(&r, start + 79.9);
	arcs_toward_the_wall_followed();
	rig_at(&r, start + 80.1);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	rig_at(&r, start + 139.9);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	follows_a_wall_from(start + 140.2);

	r.fw.params.follow_max_s = 10.0f;
	start = wandering_explorer(60.0f);
	follows_a_wall_from(start + 60.1);
	rig_at(&r, start + 70.2);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	rig_at(&r, start + 130.1);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	follows_a_wall_from(start + 130.3);
}

/* seek_follow_first: only an explorer that has never seen the object
 * follows a wall after wandering; once it has seen the object (here for
 * a tick, then lost on the way to it), it wanders as long as it looks. */
static void seek_following_first_search_only(void **state)
{
	double start;

	(void)state;
	r.fw.params.seek_follow_first = 1;
	start = wandering_explorer(60.0f);
	follows_a_wall_from(start + 60.1);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 3.0f);
	rig_at(&r, start + 70.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, start + 72.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	rig_at(&r, start + 5000.0);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
}

/* The wall is the left one or the right one, drawn each time. */
static void seek_following_draws_either_side(void **state)
{
	int i, left = 0, right = 0;

	(void)state;
	for (i = 0; i < 12; i++) {
		double start = wandering_explorer(60.0f);

		rig_at(&r, start + 60.1);
		left += r.fw.guide.walk.wall_side > 0;
		right += r.fw.guide.walk.wall_side < 0;
	}
	assert_int_equal(left + right, 12);
	assert_true(left > 0 && right > 0);
}

/* An explorer already following a wall (seek_follow_share 1 drew it on
 * entry) keeps to it: seek_follow_s does not end what it did not begin. */
static void seek_following_leaves_a_drawn_follow_alone(void **state)
{
	double start;

	(void)state;
	r.fw.params.seek_follow_share = 1.0f;
	r.fw.params.seek_follow_s = 20.0f;
	start = wandering_explorer(60.0f);
	follows_a_wall_from(start + 0.05);
	rig_at(&r, start + 60.1);
	rig_at(&r, start + 90.0);
	arcs_toward_the_wall_followed();
}

/* The wandering counts from entering Explore for Object (here, 2 s after
 * the object, seen at 0.05 s, was lost on the way to it), not from Guide
 * Mode's start; having seen the object changes nothing while
 * seek_follow_first is 0; with seek_follow_after_s 0 (the default)
 * nobody follows a wall. */
static void seek_following_counts_from_entry(void **state)
{
	double start = r.hal.time_s;

	(void)state;
	r.fw.params.seek_follow_after_s = 60.0f;
	rig_put_guide(&r, GUIDE_APPROACH_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 3.0f);
	rig_at(&r, start + 0.05);
	fake_hal_clear_blobs(&r.hal);
	rig_at(&r, start + 2.1);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	rig_at(&r, start + 62.0);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
	follows_a_wall_from(start + 62.3);

	start = wandering_explorer(0.0f);
	rig_at(&r, start + 5000.0);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
}

/* Approaching the goal: steer at it with avoidance, veering toward the
 * middle of a corridor; with the goal out of view, wait. */
static void approach_goal_steers_to_the_goal(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_APPROACH_GOAL);
	centred_blob(HAL_COLOUR_RED, 6);
	rig_step(&r, 0.05);
	wheels(440, 440);
	/* Left wall 1 m, right 2 m: -0.1 rad toward the middle. */
	r.hal.sonar_cm[HAL_SONAR_LEFT_90] = 100;
	r.hal.sonar_cm[HAL_SONAR_RIGHT_90] = 200;
	rig_step(&r, 0.05);
	wheels_near(490, 390);
	fake_hal_clear_blobs(&r.hal);
	rig_step(&r, 0.05);
	wheels(0, 0);
}

/* Light Color & Turn: orange, turning slowly (wait_turn_pwm, 150); the
 * side is drawn on entry. */
static void light_and_turn_turns_slowly_in_orange(void **state)
{
	int left = 0, right = 0, i;

	(void)state;
	rig_put_guide(&r, GUIDE_LIGHT_AND_TURN);
	rig_step(&r, 0.05);
	wheels(-150, 150);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	assert_true(fw_is_guide(&r.fw));
	for (i = 0; i < 16; i++) {
		rig_put_guide(&r, GUIDE_APPROACH_GOAL);
		fake_hal_clear_blobs(&r.hal);
		fake_hal_add_target(&r.hal, HAL_COLOUR_RED, 0.0f, 0.5f, 3.0f);
		rig_step(&r, 0.05);
		assert_int_equal(r.fw.guide.rec.state, GUIDE_LIGHT_AND_TURN);
		left += r.hal.right_pwm == 150 && r.hal.left_pwm == -150;
		right += r.hal.right_pwm == -150 && r.hal.left_pwm == 150;
	}
	assert_int_equal(left + right, 16);
	assert_true(left > 0 && right > 0);
}

/* Follow Object & Wait: orange, turning on the spot to keep the object
 * centred; still while it is out of view. */
static void follow_object_turns_on_the_spot(void **state)
{
	(void)state;
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, -0.2f, 0.45f, 3.0f);
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm > 0 && r.hal.right_pwm == -r.hal.left_pwm);
	assert_true(r.hal.left_pwm >= 90 && r.hal.left_pwm <= 110);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
	fake_hal_clear_blobs(&r.hal);
	rig_step(&r, 0.05);
	wheels(0, 0);
	assert_int_equal(r.hal.shell, HAL_SHELL_ORANGE);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(search_walks_straight_at_cruise, setup),
		cmocka_unit_test_setup(search_looks_where_the_object_was_first,
				       setup),
		cmocka_unit_test_setup(approach_slows_down_near_the_object,
				       setup),
		cmocka_unit_test_setup(
			approach_avoids_only_while_the_object_is_small, setup),
		cmocka_unit_test_setup(approach_turns_toward_the_last_sighting,
				       setup),
		cmocka_unit_test_setup(approach_faces_an_object_at_the_edge,
				       setup),
		cmocka_unit_test_setup(look_for_object_backs_off_a_touch, setup),
		cmocka_unit_test_setup(check_for_goal_turns_left_on_the_spot,
				       setup),
		cmocka_unit_test_setup(check_for_goal_backs_off_first, setup),
		cmocka_unit_test_setup(push_drives_into_the_object, setup),
		cmocka_unit_test_setup(push_aims_at_the_wall_side, setup),
		cmocka_unit_test_setup(
			push_aims_toward_the_goal_seen_beside_the_object,
			setup),
		cmocka_unit_test_setup(move_around_backs_off_then_circles,
				       setup),
		cmocka_unit_test_setup(move_around_side_is_drawn, setup),
		cmocka_unit_test_setup(rest_backs_off_turns_away_then_walks,
				       setup),
		cmocka_unit_test_setup(explore_for_object_stops_following_a_wall,
				       setup),
		cmocka_unit_test_setup(move_around_side_follows_the_goal, setup),
		cmocka_unit_test_setup(a_new_state_acts_at_once, setup),
		cmocka_unit_test_setup(unknown_state_stops, setup),
		cmocka_unit_test_setup(explore_for_object_walks_straight, setup),
		cmocka_unit_test_setup(explore_for_object_ignores_guides_when_off,
				       setup),
		cmocka_unit_test_setup(explore_for_object_walks_to_a_guide,
				       setup),
		cmocka_unit_test_setup(
			explore_for_object_passes_the_guide_then_ignores_guides,
			setup),
		cmocka_unit_test_setup(guide_approach_keeps_its_speed, setup),
		cmocka_unit_test_setup(
			guide_approach_turns_toward_the_last_sighting, setup),
		cmocka_unit_test_setup(guide_check_turns_left_on_the_spot,
				       setup),
		cmocka_unit_test_setup(explore_for_goal_turns_away_then_walks,
				       setup),
		cmocka_unit_test_setup(explore_for_goal_follows_a_wall, setup),
		cmocka_unit_test_setup(wall_following_ends_after_follow_max_s,
				       setup),
		cmocka_unit_test_setup(
			explore_for_object_follows_a_wall_after_wandering,
			setup),
		cmocka_unit_test_setup(seek_following_ends_and_comes_again,
				       setup),
		cmocka_unit_test_setup(seek_following_counts_from_entry, setup),
		cmocka_unit_test_setup(seek_following_draws_either_side, setup),
		cmocka_unit_test_setup(seek_following_first_search_only, setup),
		cmocka_unit_test_setup(seek_following_leaves_a_drawn_follow_alone,
				       setup),
		cmocka_unit_test_setup(approach_goal_steers_to_the_goal, setup),
		cmocka_unit_test_setup(light_and_turn_turns_slowly_in_orange,
				       setup),
		cmocka_unit_test_setup(follow_object_turns_on_the_spot, setup),
	};

	return cmocka_run_group_tests_name("actions", tests, NULL, NULL);
}
