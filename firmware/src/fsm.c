/*
 * fsm.c - the one engine behind every state machine's table (fsm.h).
 */
#include <stddef.h>

#include "fsm.h"

void fsm_reset(struct fsm_record *rec, uint8_t state, double now_s)
{
	rec->state = state;
	rec->entered_s = now_s;
	rec->last_transition = FSM_NO_TRANSITION;
	rec->transition_count = 0;
}

int fsm_dispatch(const struct fsm_table *table, struct fsm_record *rec,
		 uint8_t event, double now_s)
{
	size_t i;

	for (i = 0; i < table->transition_count; i++) {
		const struct fsm_transition *t = &table->transitions[i];

		if (t->from == rec->state && t->event == event) {
			rec->state = t->to;
			rec->entered_s = now_s;
			rec->last_transition = (int16_t)i;
			rec->transition_count++;
			return (int)i;
		}
	}
	return FSM_NO_TRANSITION;
}

void fsm_step(const struct fsm_table *table, struct fsm_record *rec, void *ctx,
	      const struct fsm_io *io)
{
	const struct fsm_state *s;
	uint8_t event = FSM_NO_EVENT;

	io->cmd->shell = HAL_SHELL_GREEN;
	if (rec->state >= table->state_count) {
		io->cmd->left_pwm = 0;
		io->cmd->right_pwm = 0;
		return;
	}
	s = &table->states[rec->state];
	if (s->pick_event != NULL)
		event = s->pick_event(ctx, io);
	if (event != FSM_NO_EVENT &&
	    fsm_dispatch(table, rec, event, io->pc->now_s) !=
		    FSM_NO_TRANSITION) {
		s = &table->states[rec->state];
		if (s->on_entry != NULL)
			s->on_entry(ctx, io);
	}
	if (s->act != NULL)
		s->act(ctx, io);
}

double fsm_time_in_state(const struct fsm_record *rec, double now_s)
{
	double dt = now_s - rec->entered_s;

	/* Also false for NaN: a broken clock never yields a negative age. */
	return dt > 0.0 ? dt : 0.0;
}

const char *fsm_state_name(const struct fsm_table *table, uint8_t state)
{
	return state < table->state_count ? table->states[state].name : "?";
}

const char *fsm_event_name(const struct fsm_table *table, uint8_t event)
{
	return event < table->event_count ? table->event_names[event] : "?";
}
