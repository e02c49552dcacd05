/*
 * fsm.h - table-driven state machines.
 *
 * A machine is two const tables: one row per state (its name and what it
 * does: on entry, which event the percept implies, the wheels' action) and
 * the (state, event) -> state transitions, plus the names of its events. A
 * per-robot struct fsm_record says where one robot is in it. The tables live
 * in read-only memory; all that changes is the record and the machine's own
 * context, which the caller owns. The shape is Zephyr's smf and the
 * Crazyflie supervisor's: adding a state is one row in the state table plus
 * its transitions. C99.
 */
#ifndef FW_FSM_H
#define FW_FSM_H

#include <stddef.h>
#include <stdint.h>

#include "fw_params.h"
#include "perception.h"

/* C99 has no static_assert: an array of negative size fails to compile. */
#define FSM_STATIC_CHECK(name, cond) typedef char name[(cond) ? 1 : -1]

#define FSM_COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))

/* What a state's pick_event returns when nothing happened this tick. */
#define FSM_NO_EVENT 0xff

struct fsm_transition {
	uint8_t from;
	uint8_t event;
	uint8_t to;
};

/* What one tick hands to a state's functions. Borrowed for the call. */
struct fsm_io {
	struct fw_rng *rng;
	const struct fw_params *p;
	const struct percept *pc;
	struct fw_command *cmd;
};

/*
 * One state: its name and its three functions, each optional (NULL: none).
 * ctx is the machine's own context (struct obp_ctx, struct guide_ctx...),
 * whose first member is its struct fsm_record.
 *  - on_entry runs once when a transition enters the state, at pc->now_s;
 *  - pick_event turns the percept into at most one event (or FSM_NO_EVENT);
 *  - act writes the state's wheels (and shell) into io->cmd.
 */
struct fsm_state {
	const char *name;
	void (*on_entry)(void *ctx, const struct fsm_io *io);
	uint8_t (*pick_event)(const void *ctx, const struct fsm_io *io);
	void (*act)(void *ctx, const struct fsm_io *io);
};

struct fsm_table {
	const char *name;
	const struct fsm_transition *transitions;
	size_t transition_count;
	const struct fsm_state *states;
	size_t state_count;
	const char *const *event_names;
	size_t event_count;
};

#define FSM_NO_TRANSITION (-1)

struct fsm_record {
	uint8_t state;
	double entered_s;        /* time the current state was entered */
	int16_t last_transition; /* index into the table, or FSM_NO_TRANSITION */
	uint32_t transition_count;
};

/* Put rec in state at time now_s, as if just entered; no transition taken.
 * Runs no on_entry: the caller sets up the context. */
void fsm_reset(struct fsm_record *rec, uint8_t state, double now_s);

/*
 * Apply event to rec: if the table has a transition from rec->state on
 * event, move to its target, stamp entered_s = now_s and return the
 * transition's index (also kept in rec->last_transition). Otherwise return
 * FSM_NO_TRANSITION and leave rec's state as it was (last_transition too).
 * Runs no state functions.
 */
int fsm_dispatch(const struct fsm_table *table, struct fsm_record *rec,
		 uint8_t event, double now_s);

/*
 * One tick of a machine whose states have functions, the skeleton every
 * such machine shares: the current state's pick_event chooses an event;
 * if the table takes a transition on it, the new state's on_entry runs;
 * then the shell is set green and the (new) current state's act runs. rec
 * is the record inside ctx. A state out of range does nothing but stop the
 * wheels.
 */
void fsm_step(const struct fsm_table *table, struct fsm_record *rec, void *ctx,
	      const struct fsm_io *io);

/* Seconds spent in the current state at time now_s (never negative). */
double fsm_time_in_state(const struct fsm_record *rec, double now_s);

/* Name of state or event, or "?" if out of range. Static strings. */
const char *fsm_state_name(const struct fsm_table *table, uint8_t state);
const char *fsm_event_name(const struct fsm_table *table, uint8_t event);

#endif /* FW_FSM_H */
