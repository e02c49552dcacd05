/*
 * guide.c - Guide Mode (guide.h), thesis Fig. 3.3.
 *
 * Same shape as obp.c: percept -> event -> table -> action.
 */
#include <math.h>

#include "guide.h"

static const char *const guide_state_names[] = {
	"guide/explore-for-object", "guide/approach-object",
	"guide/check-home-object",  "guide/explore-for-goal",
	"guide/approach-goal",      "guide/light-and-turn",
	"guide/follow-object",      "guide/done",
};

static const char *const guide_event_names[] = {
	"object-seen", "object-lost",    "object-reached", "goal-seen",
	"goal-near",   "no-goal",        "goal-lost",      "robot-in-sight",
	"placed",      "object-arrived", "timeout",
};

static const struct fsm_transition guide_transitions[] = {
	{ GUIDE_EXPLORE_FOR_OBJECT, GUIDE_EV_OBJECT_SEEN,
	  GUIDE_APPROACH_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_LOST,
	  GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_REACHED,
	  GUIDE_CHECK_HOME_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_GOAL_SEEN, GUIDE_DONE },
	{ GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_NO_GOAL, GUIDE_EXPLORE_FOR_GOAL },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_TIMEOUT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT,
	  GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_LOST, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE },
};

FSM_STATIC_CHECK(guide_states_named,
		 FSM_COUNT_OF(guide_state_names) == GUIDE_STATE_COUNT);
FSM_STATIC_CHECK(guide_events_named,
		 FSM_COUNT_OF(guide_event_names) == GUIDE_EVENT_COUNT);
FSM_STATIC_CHECK(guide_transitions_counted,
		 FSM_COUNT_OF(guide_transitions) == GUIDE_TRANSITION_COUNT);

const struct fsm_table guide_table = {
	"guide",           guide_transitions, GUIDE_TRANSITION_COUNT,
	guide_state_names, GUIDE_STATE_COUNT, guide_event_names,
	GUIDE_EVENT_COUNT,
};

#define NO_EVENT 0xff

static void enter_state(struct guide_ctx *ctx, struct fw_rng *rng,
			const struct fw_params *p, double now_s)
{
	switch (ctx->rec.state) {
	case GUIDE_EXPLORE_FOR_OBJECT:
	case GUIDE_EXPLORE_FOR_GOAL:
		motion_walk_reset(&ctx->walk, rng, p, now_s);
		/* Leave the object (or the abandoned goal) behind first. */
		ctx->walk.turn_dir = (fw_rng_next(rng) & 1u) ? 1 : -1;
		ctx->walk.phase_end_s = now_s + 0.5 * p->scan_duration_s;
		ctx->walk.wall_side = 0;
		if (ctx->rec.state == GUIDE_EXPLORE_FOR_GOAL &&
		    fw_rng_range(rng, 0.0f, 1.0f) < p->follow_share)
			ctx->walk.wall_side = (fw_rng_next(rng) & 1u) ? 1 : -1;
		break;
	case GUIDE_APPROACH_GOAL:
		ctx->goal_seen_s = now_s;
		break;
	case GUIDE_LIGHT_AND_TURN:
		ctx->turn_dir = (fw_rng_next(rng) & 1u) ? 1 : -1;
		break;
	default:
		break;
	}
}

void guide_reset(struct guide_ctx *ctx, struct fw_rng *rng,
		 const struct fw_params *p, double now_s)
{
	fsm_reset(&ctx->rec, GUIDE_EXPLORE_FOR_OBJECT, now_s);
	ctx->object_seen_s = now_s;
	ctx->goal_seen_s = now_s;
	ctx->object_bearing = 0.0f;
	ctx->turn_dir = 1;
	motion_walk_reset(&ctx->walk, rng, p, now_s);
}

/* The goal in view is within the spacing a guide keeps from it. */
static int goal_within_spacing(const struct fw_params *p,
			       const struct percept *pc)
{
	return pc->goal.visible &&
	       pc->goal.distance_m <=
		       (pc->goal_is_home ? p->guide_spacing_home_m :
					   p->guide_spacing_m);
}

/* Close enough to the goal to stand as the next guide. Bumping into
 * something is no reason to stand: avoidance takes the robot round it. */
static int placed(const struct fw_params *p, const struct percept *pc)
{
	/* Never beside a wall or a corner: the pushers would drive the
	 * object into it on the way to this guide. */
	if (pc->sonar_side_min_m >= 0.0f &&
	    pc->sonar_side_min_m < p->guide_wall_clearance_m)
		return 0;
	/* In a corridor, stand near its middle: the object is pushed
	 * straight at a guide, and one by a wall drags it along the wall. */
	if (fabsf(motion_corridor_correction(p, pc)) >
	    p->guide_centred_frac * p->corridor_centre_rad)
		return 0;
	return goal_within_spacing(p, pc);
}

static uint8_t pick_event(const struct guide_ctx *ctx,
			  const struct fw_params *p, const struct percept *pc)
{
	double in_state = fsm_time_in_state(&ctx->rec, pc->now_s);
	int object_lost = pc->now_s - ctx->object_seen_s > p->target_lost_s;

	switch (ctx->rec.state) {
	case GUIDE_EXPLORE_FOR_OBJECT:
		return pc->object.visible ? GUIDE_EV_OBJECT_SEEN : NO_EVENT;
	case GUIDE_APPROACH_OBJECT:
		if (pc->object_reached)
			return GUIDE_EV_OBJECT_REACHED;
		if (object_lost)
			return GUIDE_EV_OBJECT_LOST;
		return in_state > p->approach_timeout_s ? GUIDE_EV_TIMEOUT :
							  NO_EVENT;
	case GUIDE_CHECK_HOME_OBJECT:
		if (pc->goal.visible)
			return GUIDE_EV_GOAL_SEEN;
		return in_state >= p->scan_duration_s ? GUIDE_EV_NO_GOAL :
							NO_EVENT;
	case GUIDE_EXPLORE_FOR_GOAL:
		/* A goal first seen this close means the trail already
		 * reaches here: one more guide would only crowd it. */
		if (p->join_when_goal_near && goal_within_spacing(p, pc))
			return GUIDE_EV_GOAL_NEAR;
		if (pc->goal.visible)
			return GUIDE_EV_GOAL_SEEN;
		/* 0: never give up (the thesis). */
		if (p->explore_goal_timeout_s > 0.0f &&
		    in_state > p->explore_goal_timeout_s)
			return GUIDE_EV_TIMEOUT;
		return NO_EVENT;
	case GUIDE_APPROACH_GOAL:
		if (pc->goal.visible && pc->robot_in_line_of_sight)
			return GUIDE_EV_ROBOT_IN_SIGHT;
		if (pc->now_s - ctx->goal_seen_s > p->target_lost_s)
			return GUIDE_EV_GOAL_LOST;
		return placed(p, pc) ? GUIDE_EV_PLACED : NO_EVENT;
	case GUIDE_LIGHT_AND_TURN:
		return pc->object.visible ? GUIDE_EV_OBJECT_SEEN : NO_EVENT;
	case GUIDE_FOLLOW_OBJECT:
		if (pc->object.visible &&
		    (pc->object.distance_m <= p->guide_join_m ||
		     pc->object_reached))
			return GUIDE_EV_OBJECT_ARRIVED;
		return object_lost ? GUIDE_EV_OBJECT_LOST : NO_EVENT;
	default:
		return NO_EVENT;
	}
}

static void act(struct guide_ctx *ctx, struct fw_rng *rng,
		const struct fw_params *p, const struct percept *pc,
		struct fw_command *cmd)
{
	cmd->shell = HAL_SHELL_GREEN;
	switch (ctx->rec.state) {
	case GUIDE_EXPLORE_FOR_GOAL:
		/* Some explorers walk back along a wall (after the half turn
		 * away from the object), the others wander. */
		if (ctx->walk.wall_side != 0 &&
		    !(ctx->walk.turn_dir != 0 &&
		      pc->now_s < ctx->walk.phase_end_s)) {
			ctx->walk.turn_dir = 0;
			motion_wall_follow(&ctx->walk, p, pc, cmd);
			break;
		}
		motion_random_walk(&ctx->walk, rng, p, pc, cmd);
		break;
	case GUIDE_EXPLORE_FOR_OBJECT:
		motion_random_walk(&ctx->walk, rng, p, pc, cmd);
		break;
	case GUIDE_APPROACH_OBJECT:
		if (!pc->object.visible) {
			motion_turn(ctx->object_bearing >= 0.0f ? 1 : -1,
				    p->turn_pwm, cmd);
			break;
		}
		/* Unlike Push Mode's approach this one keeps its speed: an
		 * explorer only needs to reach the object, and slowing it
		 * down too cost exp2 three of five runs (docs/firmware.md). */
		motion_steer(p, pc, pc->object.bearing_rad, p->cruise_pwm,
			     pc->object.width_frac < 0.3f, cmd);
		break;
	case GUIDE_CHECK_HOME_OBJECT:
		motion_turn(1, p->turn_pwm, cmd);
		break;
	case GUIDE_APPROACH_GOAL:
		if (!pc->goal.visible) {
			motion_stop(cmd);
			break;
		}
		/* Walk the middle of a corridor, so the guide ends up where
		 * the object can be pushed past it. */
		motion_steer(p, pc,
			     pc->goal.bearing_rad +
				     motion_corridor_correction(p, pc),
			     p->cruise_pwm, 1, cmd);
		break;
	case GUIDE_LIGHT_AND_TURN:
		cmd->shell = HAL_SHELL_ORANGE;
		motion_turn(ctx->turn_dir, p->wait_turn_pwm, cmd);
		break;
	case GUIDE_FOLLOW_OBJECT:
		cmd->shell = HAL_SHELL_ORANGE;
		if (!pc->object.visible) {
			motion_stop(cmd);
			break;
		}
		/* Turn on the spot only: keep the object centred. */
		motion_steer(p, pc, pc->object.bearing_rad, 0, 0, cmd);
		break;
	default:
		motion_stop(cmd);
		break;
	}
}

enum guide_outcome guide_step(struct guide_ctx *ctx, struct fw_rng *rng,
			      const struct fw_params *p,
			      const struct percept *pc, struct fw_command *cmd)
{
	uint8_t event;

	if (pc->object.visible) {
		ctx->object_seen_s = pc->now_s;
		ctx->object_bearing = pc->object.bearing_rad;
	}
	if (pc->goal.visible)
		ctx->goal_seen_s = pc->now_s;
	event = pick_event(ctx, p, pc);
	if (event != NO_EVENT && fsm_dispatch(&guide_table, &ctx->rec, event,
					      pc->now_s) != FSM_NO_TRANSITION)
		enter_state(ctx, rng, p, pc->now_s);

	act(ctx, rng, p, pc, cmd);
	return ctx->rec.state == GUIDE_DONE ? GUIDE_JOIN_PUSH : GUIDE_CONTINUE;
}
