/*
 * test_obp_transitions.c - every transition of Push Mode (obp_table),
 * driven by what the robot sees through the fake HAL. Each test states the
 * state it expects, from the thesis's Fig. 2.3 (Chen et al.'s OBP) or the
 * row of docs/firmware.md's obp_table it checks, and each time limit is
 * tried exactly at the limit and one tick past it.
 */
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

/* Fig. 2.3: Check for Goal --goal not seen--> Push Object (row 4), once a
 * full turn (scan_duration_s) is over: at that instant, not before. */
static void check_finds_goal_occluded(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	see_object_touching();
	rig_at(&r, (double)r.fw.params.scan_duration_s - 0.01);
	stays(OBP_CHECK_FOR_GOAL);
	rig_at(&r, (double)r.fw.params.scan_duration_s);
	expect(OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT);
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
	rig_step(&r, 0.05);
	expect(OBP_PUSH_OBJECT, OBP_EV_CONTACT_LOST, OBP_APPROACH_OBJECT);
}

/* Still touching, or the object out of view for a moment, or as wide as
 * reached: contact is not lost. */
static void push_keeps_contact(void **state)
{
	(void)state;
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
		cmocka_unit_test_setup(check_sees_home, setup),
		cmocka_unit_test_setup(check_sees_guide, setup),
		cmocka_unit_test_setup(push_sees_guide_beside_object, setup),
		cmocka_unit_test_setup(push_checks_again_after_a_while, setup),
		cmocka_unit_test_setup(push_loses_object, setup),
		cmocka_unit_test_setup(push_loses_contact, setup),
		cmocka_unit_test_setup(push_keeps_contact, setup),
		cmocka_unit_test_setup(move_around_ends, setup),
		cmocka_unit_test_setup(move_around_time_is_drawn_in_range,
				       setup),
		cmocka_unit_test_setup(move_around_loses_object, setup),
		cmocka_unit_test_setup(search_ignores_goal, setup),
		/* Last: it reads what the tests above covered. */
		cmocka_unit_test(every_transition_is_tested),
	};

	return cmocka_run_group_tests_name("obp transitions", tests, NULL,
					   NULL);
}
