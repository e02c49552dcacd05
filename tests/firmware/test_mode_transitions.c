/*
 * test_mode_transitions.c - every transition of the top level (mode_table):
 * the first 360-degree turn and the hand-overs between Push and Guide Mode.
 * Each test states the mode it expects, from the thesis's Fig. 3.2 or the
 * row of docs/firmware.md's mode_table it checks.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "rig.h"

static uint8_t covered[MODE_TRANSITION_COUNT];

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void expect(uint8_t from, uint8_t event, uint8_t to)
{
	rig_expect_transition(&mode_table, &r.fw.mode.rec, from, event, to,
			      covered);
}

/* Fig. 3.2: both seen in the first check: Push Mode (row 0), at once. */
static void both_seen_at_once_means_push(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 5, 12);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 40, 44);
	rig_step(&r, 0.05);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_BOTH, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
}

/* Home early in the turn, the object later: still both. */
static void both_seen_during_the_turn_means_push(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 5, 12);
	rig_run(&r, 1.0);
	assert_int_equal(r.fw.mode.rec.state, MODE_CHECK_HOME_OBJECT);
	fake_hal_clear_blobs(&r.hal);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 40, 44);
	rig_step(&r, 0.05);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_BOTH, MODE_PUSH);
}

/* The check is one full turn (scan_duration_s): still turning just
 * before it is over, decided at that instant. */
static void the_first_check_is_one_turn(void **state)
{
	(void)state;
	rig_at(&r, (double)r.fw.params.scan_duration_s - 0.01);
	assert_int_equal(r.fw.mode.rec.state, MODE_CHECK_HOME_OBJECT);
	/* It turns on the spot, to the left, at turn_pwm. */
	assert_int_equal(r.hal.left_pwm, -r.fw.params.turn_pwm);
	assert_int_equal(r.hal.right_pwm, r.fw.params.turn_pwm);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	rig_at(&r, (double)r.fw.params.scan_duration_s);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_NEITHER, MODE_GUIDE);
}

/* Fig. 2.3's OBP needs the object; Home out of sight is the pushers'
 * problem (docs/firmware.md mode_table row 1): Push Mode. */
static void object_only_means_push(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 40, 44);
	rig_at(&r, (double)r.fw.params.scan_duration_s - 0.01);
	assert_int_equal(r.fw.mode.rec.state, MODE_CHECK_HOME_OBJECT);
	rig_at(&r, (double)r.fw.params.scan_duration_s);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_OBJECT_ONLY, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
}

/* Fig. 3.2 and §3.2: "In the case that home is the only target perceived,
 * the robot will perform the guide mode algorithm" (row 2). */
static void home_only_means_guide(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 5, 12);
	rig_run(&r, r.fw.params.scan_duration_s + 0.2);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_HOME_ONLY, MODE_GUIDE);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
}

/* docs/firmware.md mode_table row 3: neither seen: Guide Mode. */
static void neither_means_guide(void **state)
{
	(void)state;
	rig_run(&r, r.fw.params.scan_duration_s + 0.2);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_NEITHER, MODE_GUIDE);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
}

/* Fig. 3.3: a guide whose object arrives joins the pushers (row 4). */
static void guide_done_means_push(void **state)
{
	(void)state;
	r.fw.params.lead_s = 0.0f; /* joins where the object arrives */
	rig_put_guide(&r, GUIDE_FOLLOW_OBJECT);
	/* Whatever Push Mode was before (here: handed over to Guide Mode
	 * by trail repair), it starts afresh. */
	r.fw.obp.rec.state = OBP_TRAIL_LOST;
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.4f);
	rig_step(&r, 0.05);
	expect(MODE_GUIDE, MODE_EV_GUIDE_DONE, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	assert_false(fw_is_guide(&r.fw));
	assert_string_equal(fw_state_name(&r.fw), "push/search-object");
}

/* docs/firmware.md mode_table row 5: search_timeout_s (180 s) without the
 * object: explore (Guide Mode); at the limit not yet. */
static void pusher_that_finds_nothing_turns_explorer(void **state)
{
	(void)state;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_at(&r, 180.0);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	rig_at(&r, 180.05);
	expect(MODE_PUSH, MODE_EV_SEARCH_GAVE_UP, MODE_GUIDE);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	assert_string_equal(fw_state_name(&r.fw), "guide/explore-for-object");
}

/* A pusher turned explorer has seen the object: with seek_follow_first
 * it wanders for it and never follows a wall (docs/firmware.md). */
static void pusher_turned_explorer_wanders(void **state)
{
	(void)state;
	r.fw.params.seek_follow_after_s = 60.0f;
	r.fw.params.seek_follow_first = 1;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_at(&r, 180.05);
	expect(MODE_PUSH, MODE_EV_SEARCH_GAVE_UP, MODE_GUIDE);
	rig_at(&r, 5000.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
	assert_int_equal(r.fw.guide.walk.wall_side, 0);
}

/* Push Mode starts afresh when the first turn chooses it: its clocks
 * (the search's time limit, the object's last sighting) start then. */
static void push_mode_starts_when_chosen(void **state)
{
	(void)state;
	rig_at(&r, 1.0);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 5, 12);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 40, 44);
	rig_at(&r, 2.0);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_BOTH, MODE_PUSH);
	assert_true(r.fw.obp.rec.entered_s == 2.0);
	fake_hal_clear_blobs(&r.hal);
	/* It saw the object at 2 s: approaching, lost only after 4 s. */
	rig_at(&r, 2.05);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
	r.fw.obp.rec.state = OBP_APPROACH_OBJECT;
	rig_at(&r, 4.0);
	assert_int_equal(r.fw.obp.rec.state, OBP_APPROACH_OBJECT);
	r.fw.obp.rec.state = OBP_SEARCH_OBJECT;
	rig_at(&r, 182.0);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	rig_at(&r, 182.05);
	expect(MODE_PUSH, MODE_EV_SEARCH_GAVE_UP, MODE_GUIDE);
}

/* Guide Mode too: chosen at 2.7 s, its object clock starts then. */
static void guide_mode_starts_when_chosen(void **state)
{
	double t0 = (double)r.fw.params.scan_duration_s;

	(void)state;
	rig_at(&r, t0);
	expect(MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_NEITHER, MODE_GUIDE);
	assert_true(r.fw.guide.rec.entered_s == t0);
	r.fw.guide.rec.state = GUIDE_APPROACH_OBJECT;
	rig_at(&r, t0 + 2.0);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_APPROACH_OBJECT);
	rig_at(&r, t0 + 2.05);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_OBJECT);
}

/* search_timeout_s = 0 means never. */
static void pushers_can_search_forever(void **state)
{
	(void)state;
	r.fw.params.search_timeout_s = 0.0f;
	rig_put_obp(&r, OBP_SEARCH_OBJECT);
	rig_at(&r, 1000.0);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
	assert_int_equal(r.fw.obp.rec.state, OBP_SEARCH_OBJECT);
}

/* docs/firmware.md mode_table row 6 (ours, issue #10): a pusher whose
 * check at the object ends with no goal seen for its repair time goes
 * back to Guide Mode from the object, in Check Home & Object (thesis
 * Fig. 3.3: from there it explores for a goal and re-forms the trail). */
static void pusher_with_no_trail_turns_guide_at_the_object(void **state)
{
	(void)state;
	r.fw.params.trail_repair_s = 120.0f; /* off by default */
	rig_put_obp(&r, OBP_CHECK_FOR_GOAL);
	r.fw.obp.repair_after_s = 120.0;
	fake_hal_add_target(&r.hal, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.3f);
	/* The check, from 118 s: 2.5 s backing off, a 2.7 s turn. */
	fsm_reset(&r.fw.obp.rec, OBP_CHECK_FOR_GOAL, 118.0);
	rig_at(&r, 123.5);
	expect(MODE_PUSH, MODE_EV_TRAIL_LOST, MODE_GUIDE);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_CHECK_HOME_OBJECT);
	assert_string_equal(fw_state_name(&r.fw), "guide/check-home-object");
	/* Its check (a turn, no backing off) still sees no goal: it
	 * explores for one. */
	rig_at(&r, 126.5);
	assert_int_equal(r.fw.guide.rec.state, GUIDE_EXPLORE_FOR_GOAL);
}

static void every_transition_is_tested(void **state)
{
	(void)state;
	rig_assert_all_covered(&mode_table, covered);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(both_seen_at_once_means_push, setup),
		cmocka_unit_test_setup(both_seen_during_the_turn_means_push,
				       setup),
		cmocka_unit_test_setup(the_first_check_is_one_turn, setup),
		cmocka_unit_test_setup(object_only_means_push, setup),
		cmocka_unit_test_setup(home_only_means_guide, setup),
		cmocka_unit_test_setup(neither_means_guide, setup),
		cmocka_unit_test_setup(guide_done_means_push, setup),
		cmocka_unit_test_setup(pusher_that_finds_nothing_turns_explorer,
				       setup),
		cmocka_unit_test_setup(pusher_turned_explorer_wanders, setup),
		cmocka_unit_test_setup(pushers_can_search_forever, setup),
		cmocka_unit_test_setup(
			pusher_with_no_trail_turns_guide_at_the_object, setup),
		cmocka_unit_test_setup(push_mode_starts_when_chosen, setup),
		cmocka_unit_test_setup(guide_mode_starts_when_chosen, setup),
		cmocka_unit_test(every_transition_is_tested),
	};

	return cmocka_run_group_tests_name("mode transitions", tests, NULL,
					   NULL);
}
