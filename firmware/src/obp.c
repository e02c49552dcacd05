/*
 * obp.c - Push Mode, occlusion-based pushing (obp.h).
 *
 * Each tick: the percept decides at most one event, the table decides the
 * next state, and the state decides the wheels.
 */
#include "obp.h"

static const char *const obp_state_names[] = {
	"push/search-object", "push/approach-object",    "push/check-for-goal",
	"push/push-object",   "push/move-around-object",
};

static const char *const obp_event_names[] = {
	"object-seen",   "object-lost",  "object-reached", "contact-lost",
	"goal-occluded", "goal-visible", "timeout",
};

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

FSM_STATIC_CHECK(obp_states_named,
		 FSM_COUNT_OF(obp_state_names) == OBP_STATE_COUNT);
FSM_STATIC_CHECK(obp_events_named,
		 FSM_COUNT_OF(obp_event_names) == OBP_EVENT_COUNT);
FSM_STATIC_CHECK(obp_transitions_counted,
		 FSM_COUNT_OF(obp_transitions) == OBP_TRANSITION_COUNT);

const struct fsm_table obp_table = {
	"obp",           obp_transitions, OBP_TRANSITION_COUNT, obp_state_names,
	OBP_STATE_COUNT, obp_event_names, OBP_EVENT_COUNT,
};

#define NO_EVENT 0xff

static void enter_state(struct obp_ctx *ctx, struct fw_rng *rng,
			const struct fw_params *p, double now_s)
{
	ctx->state_limit_s = 0.0;
	switch (ctx->rec.state) {
	case OBP_SEARCH_OBJECT:
		motion_walk_reset(&ctx->walk, rng, p, now_s);
		break;
	case OBP_MOVE_AROUND_OBJECT:
		ctx->state_limit_s = fw_rng_range(rng, p->move_around_min_s,
						  p->move_around_max_s);
		ctx->circle_dir = (fw_rng_next(rng) & 1u) ? 1 : -1;
		break;
	default:
		break;
	}
}

void obp_reset(struct obp_ctx *ctx, struct fw_rng *rng,
	       const struct fw_params *p, double now_s)
{
	fsm_reset(&ctx->rec, OBP_SEARCH_OBJECT, now_s);
	ctx->object_seen_s = now_s;
	ctx->object_bearing = 0.0f;
	ctx->circle_dir = 1;
	enter_state(ctx, rng, p, now_s);
}

static uint8_t pick_event(const struct obp_ctx *ctx, const struct fw_params *p,
			  const struct percept *pc)
{
	double in_state = fsm_time_in_state(&ctx->rec, pc->now_s);
	int lost = pc->now_s - ctx->object_seen_s > p->target_lost_s;

	switch (ctx->rec.state) {
	case OBP_SEARCH_OBJECT:
		return pc->object.visible ? OBP_EV_OBJECT_SEEN : NO_EVENT;
	case OBP_APPROACH_OBJECT:
		if (pc->object_reached)
			return OBP_EV_OBJECT_REACHED;
		if (lost)
			return OBP_EV_OBJECT_LOST;
		return in_state > p->approach_timeout_s ? OBP_EV_TIMEOUT :
							  NO_EVENT;
	case OBP_CHECK_FOR_GOAL:
		if (pc->goal.visible)
			return OBP_EV_GOAL_VISIBLE;
		return in_state >= p->scan_duration_s ? OBP_EV_GOAL_OCCLUDED :
							NO_EVENT;
	case OBP_PUSH_OBJECT:
		if (pc->goal.visible)
			return OBP_EV_GOAL_VISIBLE;
		if (lost)
			return OBP_EV_OBJECT_LOST;
		if (pc->object.visible && !pc->front_contact &&
		    pc->object.width_frac < p->object_reached_frac)
			return OBP_EV_CONTACT_LOST;
		return in_state > p->push_check_s ? OBP_EV_TIMEOUT : NO_EVENT;
	case OBP_MOVE_AROUND_OBJECT:
		if (lost)
			return OBP_EV_OBJECT_LOST;
		return in_state > ctx->state_limit_s ? OBP_EV_TIMEOUT :
						       NO_EVENT;
	default:
		return NO_EVENT;
	}
}

/* Full speed while the object is small, down to a third up close. */
static int16_t approach_speed(const struct fw_params *p,
			      const struct percept *pc)
{
	float k = 1.2f - pc->object.width_frac;

	if (k > 1.0f)
		k = 1.0f;
	if (k < 0.33f)
		k = 0.33f;
	return (int16_t)(k * (float)p->cruise_pwm);
}

/* Turn toward where the object was last seen. */
static void look_for_object(const struct obp_ctx *ctx,
			    const struct fw_params *p, struct fw_command *cmd)
{
	motion_turn(ctx->object_bearing >= 0.0f ? 1 : -1, p->turn_pwm, cmd);
}

static void act(struct obp_ctx *ctx, struct fw_rng *rng,
		const struct fw_params *p, const struct percept *pc,
		struct fw_command *cmd)
{
	switch (ctx->rec.state) {
	case OBP_SEARCH_OBJECT:
		motion_random_walk(&ctx->walk, rng, p, pc, cmd);
		break;
	case OBP_APPROACH_OBJECT:
		if (!pc->object.visible) {
			look_for_object(ctx, p, cmd);
			break;
		}
		/* Far off, avoid what is in the way; close, the object is
		 * what the IR sees, so stop avoiding it, and slow down: a
		 * robot arriving from the goal's side must not shove it. */
		motion_steer(p, pc, pc->object.bearing_rad,
			     approach_speed(p, pc),
			     pc->object.width_frac < 0.3f, cmd);
		break;
	case OBP_CHECK_FOR_GOAL:
		motion_turn(1, p->turn_pwm, cmd);
		break;
	case OBP_PUSH_OBJECT:
		if (!pc->object.visible) {
			look_for_object(ctx, p, cmd);
			break;
		}
		motion_steer(p, pc, pc->object.bearing_rad, p->push_pwm, 0,
			     cmd);
		break;
	case OBP_MOVE_AROUND_OBJECT:
		/* Back off first, then circle at a distance: sliding along
		 * the object would push it from the wrong side. */
		if (fsm_time_in_state(&ctx->rec, pc->now_s) <
		    p->move_around_backoff_s) {
			cmd->left_pwm = (int16_t)-p->cruise_pwm;
			cmd->right_pwm = (int16_t)-p->cruise_pwm;
			break;
		}
		if (!pc->object.visible) {
			look_for_object(ctx, p, cmd);
			break;
		}
		if (pc->object.width_frac > p->move_around_max_frac) {
			motion_turn(-ctx->circle_dir, p->turn_pwm, cmd);
			break;
		}
		motion_steer(p, pc,
			     pc->object.bearing_rad -
				     (float)ctx->circle_dir *
					     p->move_around_bearing_rad,
			     p->cruise_pwm, 1, cmd);
		break;
	default:
		motion_stop(cmd);
		break;
	}
}

enum obp_outcome obp_step(struct obp_ctx *ctx, struct fw_rng *rng,
			  const struct fw_params *p, const struct percept *pc,
			  struct fw_command *cmd)
{
	uint8_t event;

	if (pc->object.visible) {
		ctx->object_seen_s = pc->now_s;
		ctx->object_bearing = pc->object.bearing_rad;
	}
	event = pick_event(ctx, p, pc);
	if (event != NO_EVENT && fsm_dispatch(&obp_table, &ctx->rec, event,
					      pc->now_s) != FSM_NO_TRANSITION)
		enter_state(ctx, rng, p, pc->now_s);

	cmd->shell = HAL_SHELL_GREEN;
	act(ctx, rng, p, pc, cmd);

	if (ctx->rec.state == OBP_SEARCH_OBJECT && p->search_timeout_s > 0.0f &&
	    fsm_time_in_state(&ctx->rec, pc->now_s) > p->search_timeout_s)
		return OBP_GAVE_UP;
	return OBP_CONTINUE;
}
