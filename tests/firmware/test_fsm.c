/*
 * test_fsm.c - the table engine, and the shape of every table: each state
 * and event named, targets in range, no (state, event) pair twice.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "fw.h"

static const struct fsm_table *const tables[] = { &mode_table, &obp_table,
						  &guide_table };

static void dispatch_follows_the_table(void **state)
{
	struct fsm_record rec;

	(void)state;
	fsm_reset(&rec, OBP_SEARCH_OBJECT, 1.0);
	assert_int_equal(rec.last_transition, FSM_NO_TRANSITION);
	assert_int_equal(fsm_dispatch(&obp_table, &rec, OBP_EV_OBJECT_SEEN, 2.5),
			 0);
	assert_int_equal(rec.state, OBP_APPROACH_OBJECT);
	assert_true(rec.entered_s == 2.5);
	assert_int_equal(rec.transition_count, 1);
	assert_true(fsm_time_in_state(&rec, 4.0) == 1.5);
}

/* A reset forgets everything: state, entry time, last transition, count. */
static void reset_starts_afresh(void **state)
{
	struct fsm_record rec;

	(void)state;
	fsm_reset(&rec, OBP_SEARCH_OBJECT, 1.0);
	fsm_dispatch(&obp_table, &rec, OBP_EV_OBJECT_SEEN, 2.0);
	fsm_dispatch(&obp_table, &rec, OBP_EV_OBJECT_REACHED, 3.0);
	assert_int_equal(rec.state, OBP_CHECK_FOR_GOAL);
	assert_int_equal(rec.last_transition, 2);
	assert_int_equal(rec.transition_count, 2);
	fsm_reset(&rec, OBP_PUSH_OBJECT, 7.0);
	assert_int_equal(rec.state, OBP_PUSH_OBJECT);
	assert_true(rec.entered_s == 7.0);
	assert_int_equal(rec.last_transition, FSM_NO_TRANSITION);
	assert_int_equal(rec.transition_count, 0);
	/* The last row of a table is found too (a wall behind the object:
	 * go round it first). */
	fsm_reset(&rec, OBP_CHECK_FOR_GOAL, 0.0);
	assert_int_equal(fsm_dispatch(&obp_table, &rec, OBP_EV_WALL_BEHIND, 1.0),
			 OBP_TRANSITION_COUNT - 1);
	assert_int_equal(rec.state, OBP_GO_ROUND);
}

static void unknown_event_changes_nothing(void **state)
{
	struct fsm_record rec;

	(void)state;
	fsm_reset(&rec, OBP_SEARCH_OBJECT, 1.0);
	assert_int_equal(fsm_dispatch(&obp_table, &rec, OBP_EV_TIMEOUT, 2.0),
			 FSM_NO_TRANSITION);
	assert_int_equal(fsm_dispatch(&obp_table, &rec, 200, 2.0),
			 FSM_NO_TRANSITION);
	assert_int_equal(rec.state, OBP_SEARCH_OBJECT);
	assert_true(rec.entered_s == 1.0);
	assert_int_equal(rec.transition_count, 0);
}

static void time_in_state_is_never_negative(void **state)
{
	struct fsm_record rec;

	(void)state;
	fsm_reset(&rec, 0, 5.0);
	assert_true(fsm_time_in_state(&rec, 4.0) == 0.0);
	assert_true(fsm_time_in_state(&rec, NAN) == 0.0);
}

static void names_are_bounded(void **state)
{
	(void)state;
	assert_string_equal(fsm_state_name(&guide_table, GUIDE_FOLLOW_OBJECT),
			    "guide/follow-object");
	assert_string_equal(fsm_state_name(&guide_table, 99), "?");
	assert_string_equal(fsm_state_name(&guide_table, GUIDE_STATE_COUNT),
			    "?");
	assert_string_equal(fsm_state_name(&obp_table, OBP_STATE_COUNT - 1),
			    "push/go-round-object");
	assert_string_equal(fsm_event_name(&mode_table, 99), "?");
	assert_string_equal(fsm_event_name(&obp_table, OBP_EVENT_COUNT), "?");
	assert_string_equal(fsm_event_name(&obp_table, OBP_EV_TIMEOUT),
			    "timeout");
	assert_string_equal(fsm_state_name(&mode_table, MODE_GUIDE), "guide");
}

static void tables_are_well_formed(void **state)
{
	size_t t, i, j;

	(void)state;
	for (t = 0; t < sizeof(tables) / sizeof(tables[0]); t++) {
		const struct fsm_table *tb = tables[t];

		for (i = 0; i < tb->state_count; i++)
			assert_non_null(tb->states[i].name);
		for (i = 0; i < tb->event_count; i++)
			assert_non_null(tb->event_names[i]);
		for (i = 0; i < tb->transition_count; i++) {
			const struct fsm_transition *a = &tb->transitions[i];

			assert_true(a->from < tb->state_count);
			assert_true(a->to < tb->state_count);
			assert_true(a->event < tb->event_count);
			for (j = i + 1; j < tb->transition_count; j++)
				assert_false(
					a->from == tb->transitions[j].from &&
					a->event == tb->transitions[j].event);
		}
	}
}

/* Every state of every table can be left, except Guide Mode's Done, which
 * hands over to Push Mode, and Push Mode's Trail Lost, which hands over to
 * Guide Mode (docs/firmware.md). */
static void only_done_is_final(void **state)
{
	size_t t, s, i;

	(void)state;
	for (t = 0; t < sizeof(tables) / sizeof(tables[0]); t++) {
		const struct fsm_table *tb = tables[t];

		for (s = 0; s < tb->state_count; s++) {
			int leaves = 0;

			for (i = 0; i < tb->transition_count; i++)
				leaves |= tb->transitions[i].from == s;
			if ((tb == &guide_table && s == GUIDE_DONE) ||
			    (tb == &obp_table && s == OBP_TRAIL_LOST))
				assert_false(leaves);
			else if (!leaves)
				fail_msg("%s: %s cannot be left", tb->name,
					 tb->states[s].name);
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(dispatch_follows_the_table),
		cmocka_unit_test(reset_starts_afresh),
		cmocka_unit_test(unknown_event_changes_nothing),
		cmocka_unit_test(time_in_state_is_never_negative),
		cmocka_unit_test(names_are_bounded),
		cmocka_unit_test(tables_are_well_formed),
		cmocka_unit_test(only_done_is_final),
	};

	return cmocka_run_group_tests_name("fsm", tests, NULL, NULL);
}
