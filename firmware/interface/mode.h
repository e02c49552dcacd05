/*
 * mode.h - the top of Guide-Based OBP (thesis Fig. 3.2): a first 360-degree
 * "Check Home & Object" decides between Push Mode (OBP) and Guide Mode.
 */
#ifndef FW_MODE_H
#define FW_MODE_H

#include "fsm.h"

enum mode_state {
	MODE_CHECK_HOME_OBJECT = 0,
	MODE_PUSH,
	MODE_GUIDE,
	MODE_STATE_COUNT
};

enum mode_event {
	MODE_EV_SAW_BOTH = 0,
	MODE_EV_SAW_OBJECT_ONLY,
	MODE_EV_SAW_HOME_ONLY,
	MODE_EV_SAW_NEITHER,
	MODE_EV_GUIDE_DONE,     /* a guide joins the pushers */
	MODE_EV_SEARCH_GAVE_UP, /* a pusher found no object for too long */
	MODE_EV_TRAIL_LOST,     /* a pusher at the object saw no goal for
				    too long: re-form the trail from there */
	MODE_EVENT_COUNT
};

#define MODE_TRANSITION_COUNT 7

extern const struct fsm_table mode_table;

struct mode_ctx {
	struct fsm_record rec;
	uint8_t seen_home; /* during the current check turn */
	uint8_t seen_object;
};

#endif /* FW_MODE_H */
