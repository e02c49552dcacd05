/*
 * mode.c - the top-level table of Guide-Based OBP (thesis Fig. 3.2).
 * fw.c drives it; this file only says which changes are allowed.
 */
#include "mode.h"

static const char *const mode_state_names[] = {
	"check-home-object",
	"push",
	"guide",
};

static const char *const mode_event_names[] = {
	"saw-both",    "saw-object-only", "saw-home-only",
	"saw-neither", "guide-done",      "search-gave-up",
};

static const struct fsm_transition mode_transitions[] = {
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_BOTH, MODE_PUSH },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_OBJECT_ONLY, MODE_PUSH },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_HOME_ONLY, MODE_GUIDE },
	{ MODE_CHECK_HOME_OBJECT, MODE_EV_SAW_NEITHER, MODE_GUIDE },
	{ MODE_GUIDE, MODE_EV_GUIDE_DONE, MODE_PUSH },
	{ MODE_PUSH, MODE_EV_SEARCH_GAVE_UP, MODE_GUIDE },
};

FSM_STATIC_CHECK(mode_states_named,
		 FSM_COUNT_OF(mode_state_names) == MODE_STATE_COUNT);
FSM_STATIC_CHECK(mode_events_named,
		 FSM_COUNT_OF(mode_event_names) == MODE_EVENT_COUNT);
FSM_STATIC_CHECK(mode_transitions_counted,
		 FSM_COUNT_OF(mode_transitions) == MODE_TRANSITION_COUNT);

const struct fsm_table mode_table = {
	"mode",           mode_transitions, MODE_TRANSITION_COUNT,
	mode_state_names, MODE_STATE_COUNT, mode_event_names,
	MODE_EVENT_COUNT,
};
