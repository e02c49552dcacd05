/*
 * mode.c - the top-level table of Guide-Based OBP (thesis Fig. 3.2).
 * fw.c drives it; this file only says which changes are allowed.
 */
#include "mode.h"

/* Names only: fw.c runs the first turn and hands over to the modes. */
static const struct fsm_state mode_states[] = {
	[MODE_CHECK_HOME_OBJECT] = { .name = "check-home-object" },
	[MODE_PUSH] = { .name = "push" },
	[MODE_GUIDE] = { .name = "guide" },
};

static const char *const mode_event_names[] = {
	[MODE_EV_SAW_BOTH] = "saw-both",
	[MODE_EV_SAW_OBJECT_ONLY] = "saw-object-only",
	[MODE_EV_SAW_HOME_ONLY] = "saw-home-only",
	[MODE_EV_SAW_NEITHER] = "saw-neither",
	[MODE_EV_GUIDE_DONE] = "guide-done",
	[MODE_EV_SEARCH_GAVE_UP] = "search-gave-up",
	[MODE_EV_TRAIL_LOST] = "trail-lost",
};

/* docs/firmware.md, "Top level (thesis Fig. 3.2)": one row a line, as
 * there (and as mutate.py reads them). */
/* clang-format off */
static const struct fsm_transition mode_transitions[] = {
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_BOTH, MODE_PUSH },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_OBJECT_ONLY, MODE_PUSH },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_HOME_ONLY, MODE_GUIDE },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_NEITHER, MODE_GUIDE },
	{ MODE_GUIDE, MODE_EV_GUIDE_DONE, MODE_PUSH },
	{ MODE_PUSH, MODE_EV_SEARCH_GAVE_UP, MODE_GUIDE },
	{ MODE_PUSH, MODE_EV_TRAIL_LOST, MODE_GUIDE },
};
/* clang-format on */

FSM_STATIC_CHECK(mode_states_named,
		 FSM_COUNT_OF(mode_states) == MODE_STATE_COUNT);
FSM_STATIC_CHECK(mode_events_named,
		 FSM_COUNT_OF(mode_event_names) == MODE_EVENT_COUNT);
FSM_STATIC_CHECK(mode_transitions_counted,
		 FSM_COUNT_OF(mode_transitions) == MODE_TRANSITION_COUNT);

const struct fsm_table mode_table = {
	"mode",           mode_transitions, MODE_TRANSITION_COUNT, mode_states,
	MODE_STATE_COUNT, mode_event_names, MODE_EVENT_COUNT,
};
