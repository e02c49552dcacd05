/*
 * obp.c - Push Mode, occlusion-based pushing (obp.h).
 *
 * Each tick (fsm_step): the percept decides at most one event, the
 * transition table decides the next state, and the state decides the
 * wheels. Each state is one row of obp_states: its name, what it does on
 * entry, which event it picks and how it drives.
 */
#include "obp.h"

/* Approach speed: cruise scaled by 1.2 - the object's share of the view,
 * clamped to [a third, 1] (ours): full speed while the object covers less
 * than a fifth of the view, a third of cruise from 87 % on, so a robot
 * arriving on the goal's side does not shove the object the wrong way. */
#define APPROACH_SLOWDOWN_OFFSET 1.2f
#define APPROACH_MIN_SHARE 0.33f

static const char *const obp_event_names[] = {
	[OBP_EV_OBJECT_SEEN] = "object-seen",
	[OBP_EV_OBJECT_LOST] = "object-lost",
	[OBP_EV_OBJECT_REACHED] = "object-reached",
	[OBP_EV_CONTACT_LOST] = "contact-lost",
	[OBP_EV_GOAL_OCCLUDED] = "goal-occluded",
	[OBP_EV_GOAL_VISIBLE] = "goal-visible",
	[OBP_EV_TIMEOUT] = "timeout",
};

/* docs/firmware.md, "Push Mode": one row a line, as
 * there (and as mutate.py reads them). */
/* clang-format off */
static const struct fsm_transition obp_transitions[] = {
	{ OBP_SEARCH_OBJECT, OBP_EV_OBJECT_SEEN, OBP_APPROACH_OBJECT },
	{ OBP_APPROACH_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT },
	{ OBP_APPROACH_OBJECT, OBP_EV_OBJECT_REACHED, OBP_CHECK_FOR_GOAL },
	{ OBP_APPROACH_OBJECT, OBP_EV_TIMEOUT, OBP_SEARCH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_OCCLUDED, OBP_PUSH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT },
	{ OBP_PUSH_OBJECT, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT },
	{ OBP_PUSH_OBJECT, OBP_EV_TIMEOUT, OBP_CHECK_FOR_GOAL },
	{ OBP_PUSH_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT },
	{ OBP_PUSH_OBJECT, OBP_EV_CONTACT_LOST, OBP_APPROACH_OBJECT },
	{ OBP_MOVE_AROUND_OBJECT, OBP_EV_TIMEOUT, OBP_APPROACH_OBJECT },
	{ OBP_MOVE_AROUND_OBJECT, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT },
};
/* clang-format on */

/* Time since the object was last in view is over the limit. */
static int object_lost(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	return io->pc->now_s - ctx->object_seen_s > io->p->target_lost_s;
}

static double in_state(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	return fsm_time_in_state(&ctx->rec, io->pc->now_s);
}

/* Turn toward where the object was last seen. */
static void look_for_object(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	motion_turn(ctx->object_bearing >= 0.0f ? 1 : -1, io->p->turn_pwm,
		    io->cmd);
}

/* ---- Search Object: the explorers' random walk ---------------------- */

static void search_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	motion_walk_reset(&ctx->walk, io->rng, io->p, io->pc->now_s);
}

static uint8_t search_event(const void *c, const struct fsm_io *io)
{
	(void)c;
	return io->pc->object.visible ? OBP_EV_OBJECT_SEEN : FSM_NO_EVENT;
}

static void search_act(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	motion_random_walk(&ctx->walk, io->rng, io->p, io->pc, io->cmd);
}

/* ---- Approach Object ------------------------------------------------ */

static uint8_t approach_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;

	if (io->pc->object_reached)
		return OBP_EV_OBJECT_REACHED;
	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	return in_state(ctx, io) > io->p->approach_timeout_s ?
		       OBP_EV_TIMEOUT :
		       FSM_NO_EVENT;
}

/* Full speed while the object is small, down to a third up close. */
static int16_t approach_speed(const struct fw_params *p,
			      const struct percept *pc)
{
	float k = APPROACH_SLOWDOWN_OFFSET - pc->object.width_frac;

	if (k > 1.0f)
		k = 1.0f;
	if (k < APPROACH_MIN_SHARE)
		k = APPROACH_MIN_SHARE;
	return (int16_t)(k * (float)p->cruise_pwm);
}

static void approach_act(void *c, const struct fsm_io *io)
{
	const struct percept *pc = io->pc;

	if (!pc->object.visible) {
		look_for_object(c, io);
		return;
	}
	/* Far off, avoid what is in the way; close, the object is what the
	 * IR sees, so stop avoiding it, and slow down: a robot arriving from
	 * the goal's side must not shove it. */
	motion_steer(io->p, pc, pc->object.bearing_rad,
		     approach_speed(io->p, pc),
		     pc->object.width_frac < MOTION_AVOID_BELOW_FRAC, io->cmd);
}

/* ---- Check for Goal: a full turn at the object ---------------------- */

static uint8_t check_event(const void *c, const struct fsm_io *io)
{
	if (io->pc->goal.visible)
		return OBP_EV_GOAL_VISIBLE;
	return in_state(c, io) >= io->p->scan_duration_s ?
		       OBP_EV_GOAL_OCCLUDED :
		       FSM_NO_EVENT;
}

static void check_act(void *c, const struct fsm_io *io)
{
	(void)c;
	motion_turn(1, io->p->turn_pwm, io->cmd);
}

/* ---- Push Object ---------------------------------------------------- */

static uint8_t push_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (pc->goal.visible)
		return OBP_EV_GOAL_VISIBLE;
	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	if (pc->object.visible && !pc->front_contact &&
	    pc->object.width_frac < io->p->object_reached_frac)
		return OBP_EV_CONTACT_LOST;
	return in_state(ctx, io) > io->p->push_check_s ? OBP_EV_TIMEOUT :
							 FSM_NO_EVENT;
}

static void push_act(void *c, const struct fsm_io *io)
{
	const struct percept *pc = io->pc;

	if (!pc->object.visible) {
		look_for_object(c, io);
		return;
	}
	motion_steer(io->p, pc, pc->object.bearing_rad, io->p->push_pwm, 0,
		     io->cmd);
}

/* ---- Move Around Object: back off, then circle for a random time ---- */

static void move_around_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	ctx->state_limit_s = fw_rng_range(io->rng, io->p->move_around_min_s,
					  io->p->move_around_max_s);
	ctx->circle_dir = fw_rng_sign(io->rng);
}

static uint8_t move_around_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;

	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	return in_state(ctx, io) > ctx->state_limit_s ? OBP_EV_TIMEOUT :
							FSM_NO_EVENT;
}

static void move_around_act(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;
	const struct fw_params *p = io->p;
	const struct percept *pc = io->pc;

	/* Back off first, then circle at a distance: sliding along the
	 * object would push it from the wrong side. */
	if (in_state(ctx, io) < p->move_around_backoff_s) {
		io->cmd->left_pwm = (int16_t)-p->cruise_pwm;
		io->cmd->right_pwm = (int16_t)-p->cruise_pwm;
		return;
	}
	if (!pc->object.visible) {
		look_for_object(ctx, io);
		return;
	}
	if (pc->object.width_frac > p->move_around_max_frac) {
		motion_turn(-ctx->circle_dir, p->turn_pwm, io->cmd);
		return;
	}
	motion_steer(p, pc,
		     pc->object.bearing_rad -
			     (float)ctx->circle_dir *
				     p->move_around_bearing_rad,
		     p->cruise_pwm, 1, io->cmd);
}

static const struct fsm_state obp_states[] = {
	[OBP_SEARCH_OBJECT] = {
		.name = "push/search-object",
		.on_entry = search_entry,
		.pick_event = search_event,
		.act = search_act,
	},
	[OBP_APPROACH_OBJECT] = {
		.name = "push/approach-object",
		.pick_event = approach_event,
		.act = approach_act,
	},
	[OBP_CHECK_FOR_GOAL] = {
		.name = "push/check-for-goal",
		.pick_event = check_event,
		.act = check_act,
	},
	[OBP_PUSH_OBJECT] = {
		.name = "push/push-object",
		.pick_event = push_event,
		.act = push_act,
	},
	[OBP_MOVE_AROUND_OBJECT] = {
		.name = "push/move-around-object",
		.on_entry = move_around_entry,
		.pick_event = move_around_event,
		.act = move_around_act,
	},
};

FSM_STATIC_CHECK(obp_states_counted,
		 FSM_COUNT_OF(obp_states) == OBP_STATE_COUNT);
FSM_STATIC_CHECK(obp_events_named,
		 FSM_COUNT_OF(obp_event_names) == OBP_EVENT_COUNT);
FSM_STATIC_CHECK(obp_transitions_counted,
		 FSM_COUNT_OF(obp_transitions) == OBP_TRANSITION_COUNT);

const struct fsm_table obp_table = {
	"obp",           obp_transitions, OBP_TRANSITION_COUNT, obp_states,
	OBP_STATE_COUNT, obp_event_names, OBP_EVENT_COUNT,
};

void obp_reset(struct obp_ctx *ctx, struct fw_rng *rng,
	       const struct fw_params *p, double now_s)
{
	fsm_reset(&ctx->rec, OBP_SEARCH_OBJECT, now_s);
	ctx->object_seen_s = now_s;
	ctx->object_bearing = 0.0f;
	ctx->circle_dir = 1;
	motion_walk_reset(&ctx->walk, rng, p, now_s);
}

enum obp_outcome obp_step(struct obp_ctx *ctx, struct fw_rng *rng,
			  const struct fw_params *p, const struct percept *pc,
			  struct fw_command *cmd)
{
	const struct fsm_io io = { rng, p, pc, cmd };

	if (pc->object.visible) {
		ctx->object_seen_s = pc->now_s;
		ctx->object_bearing = pc->object.bearing_rad;
	}
	fsm_step(&obp_table, &ctx->rec, ctx, &io);

	if (ctx->rec.state == OBP_SEARCH_OBJECT && p->search_timeout_s > 0.0f &&
	    fsm_time_in_state(&ctx->rec, pc->now_s) > p->search_timeout_s)
		return OBP_GAVE_UP;
	return OBP_CONTINUE;
}
