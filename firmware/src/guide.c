/*
 * guide.c - Guide Mode (guide.h), thesis Fig. 3.3.
 *
 * Same shape as obp.c: percept -> event -> table -> action, one row of
 * guide_states per state, driven by fsm_step().
 */
#include <float.h>
#include <math.h>

#include "guide.h"

/* An explorer leaving the object (or an abandoned goal) first turns this
 * share of a full turn on the spot, to put it behind (ours: half). */
#define LEAVE_TURN_SHARE 0.5

/* A doorway's middle: the two side echoes within this of each other. */
#define DOOR_CENTRED_M 0.15f

/* Backing out (door_backout_s): a doorway is where both 90-degree sonars
 * echo nearer than this (about a 1.2 m opening), and one this near the
 * goal is the goal's own. */
#define DOOR_SIDE_M 0.55f
#define DOOR_GOAL_MIN_M 1.0f

/* A sought guide is passed this far to one side, so that the explorer
 * walks on past it rather than into it and away (ours). */
#define TRAIL_PASS_OFFSET_M 0.35f

/* The object comes nearer to a guide when its estimated distance drops
 * below this share of what it was when it last came nearer: single
 * frames' noise in the blob's width is smaller. */
#define NEARER_SHARE 0.9f

static const char *const guide_event_names[] = {
	[GUIDE_EV_OBJECT_SEEN] = "object-seen",
	[GUIDE_EV_OBJECT_LOST] = "object-lost",
	[GUIDE_EV_OBJECT_REACHED] = "object-reached",
	[GUIDE_EV_GOAL_SEEN] = "goal-seen",
	[GUIDE_EV_GOAL_NEAR] = "goal-near",
	[GUIDE_EV_NO_GOAL] = "no-goal",
	[GUIDE_EV_GOAL_LOST] = "goal-lost",
	[GUIDE_EV_ROBOT_IN_SIGHT] = "robot-in-sight",
	[GUIDE_EV_PLACED] = "placed",
	[GUIDE_EV_OBJECT_ARRIVED] = "object-arrived",
	[GUIDE_EV_LEAD] = "lead",
	[GUIDE_EV_OBJECT_STALLED] = "object-stalled",
	[GUIDE_EV_DOORWAY] = "doorway",
	[GUIDE_EV_TIMEOUT] = "timeout",
};

/* docs/firmware.md, "Guide Mode": one row a line, as
 * there (and as mutate.py reads them). */
/* clang-format off */
static const struct fsm_transition guide_transitions[] = {
	{ GUIDE_EXPLORE_FOR_OBJECT, GUIDE_EV_OBJECT_SEEN, GUIDE_APPROACH_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_LOST, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_OBJECT_REACHED, GUIDE_CHECK_HOME_OBJECT },
	{ GUIDE_APPROACH_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_GOAL_SEEN, GUIDE_DONE },
	{ GUIDE_CHECK_HOME_OBJECT, GUIDE_EV_NO_GOAL, GUIDE_EXPLORE_FOR_GOAL },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_SEEN, GUIDE_APPROACH_GOAL },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE },
	{ GUIDE_EXPLORE_FOR_GOAL, GUIDE_EV_TIMEOUT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_ROBOT_IN_SIGHT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_LIGHT_AND_TURN, GUIDE_EV_OBJECT_SEEN, GUIDE_FOLLOW_OBJECT },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_LOST, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_ARRIVED, GUIDE_DONE },
	{ GUIDE_LIGHT_AND_TURN, GUIDE_EV_TIMEOUT, GUIDE_EXPLORE_FOR_OBJECT },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_GOAL_NEAR, GUIDE_DONE },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_LEAD, GUIDE_LEAD_OBJECT },
	{ GUIDE_LEAD_OBJECT, GUIDE_EV_GOAL_NEAR, GUIDE_DONE },
	{ GUIDE_LEAD_OBJECT, GUIDE_EV_NO_GOAL, GUIDE_DONE },
	{ GUIDE_LEAD_OBJECT, GUIDE_EV_TIMEOUT, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_FOLLOW_OBJECT, GUIDE_EV_OBJECT_STALLED, GUIDE_DONE },
	{ GUIDE_APPROACH_GOAL, GUIDE_EV_DOORWAY, GUIDE_BACK_OUT },
	{ GUIDE_BACK_OUT, GUIDE_EV_PLACED, GUIDE_LIGHT_AND_TURN },
	{ GUIDE_BACK_OUT, GUIDE_EV_GOAL_LOST, GUIDE_EXPLORE_FOR_GOAL },
};
/* clang-format on */

static int object_lost(const struct guide_ctx *ctx, const struct fsm_io *io)
{
	return io->pc->now_s - ctx->object_seen_s >
	       (double)io->p->target_lost_s;
}

static double in_state(const struct guide_ctx *ctx, const struct fsm_io *io)
{
	return fsm_time_in_state(&ctx->rec, io->pc->now_s);
}

static uint8_t object_seen_event(const void *c, const struct fsm_io *io)
{
	(void)c;
	return io->pc->object.visible ? GUIDE_EV_OBJECT_SEEN : FSM_NO_EVENT;
}

static void turn_act(void *c, const struct fsm_io *io)
{
	(void)c;
	motion_turn(1, io->p->turn_pwm, io->cmd);
}

static void stop_act(void *c, const struct fsm_io *io)
{
	(void)c;
	motion_stop(io->cmd);
}

/* ---- Explore for Object / for Home or a guide ----------------------- */

/* Leave the object (or the abandoned goal) behind first. */
static void leave_entry(struct guide_ctx *ctx, const struct fsm_io *io)
{
	double now_s = io->pc->now_s;

	motion_walk_reset(&ctx->walk, io->rng, io->p, now_s);
	ctx->walk.turn_dir = fw_rng_sign(io->rng);
	ctx->walk.phase_end_s = now_s + LEAVE_TURN_SHARE *
						(double)io->p->scan_duration_s;
	ctx->walk.wall_side = 0;
}

/* With chance share, walk along a wall (either side) rather than wander,
 * for at most follow_max_s. */
static void maybe_follow_wall(struct guide_ctx *ctx, struct fw_rng *rng,
			      const struct fw_params *p, double now_s,
			      float share)
{
	if (fw_rng_range(rng, 0.0f, 1.0f) < share) {
		ctx->walk.wall_side = fw_rng_sign(rng);
		ctx->follow_end_s = now_s + (double)p->follow_max_s;
	}
}

static void explore_entry(void *c, const struct fsm_io *io)
{
	struct guide_ctx *ctx = c;

	leave_entry(ctx, io);
	ctx->wander_since_s = io->pc->now_s;
	ctx->seek_following = 0;
	/* Drawn only when on, so that off, every run is as before. */
	if (io->p->seek_follow_share > 0.0f)
		maybe_follow_wall(ctx, io->rng, io->p, io->pc->now_s,
				  io->p->seek_follow_share);
}

/* Some explorers walking back from the object follow a wall. */
static void explore_goal_entry(void *c, const struct fsm_io *io)
{
	struct guide_ctx *ctx = c;

	leave_entry(ctx, io);
	maybe_follow_wall(ctx, io->rng, io->p, io->pc->now_s,
			  io->p->follow_share);
}

/* Along the wall chosen on entry (after the half turn away from the
 * object), else a random walk. */
static void explore_act(void *c, const struct fsm_io *io)
{
	struct guide_ctx *ctx = c;

	if (ctx->walk.wall_side != 0 && io->p->follow_max_s > 0.0f &&
	    io->pc->now_s >= ctx->follow_end_s)
		ctx->walk.wall_side = 0;
	if (ctx->walk.wall_side != 0 &&
	    !(ctx->walk.turn_dir != 0 &&
	      io->pc->now_s < ctx->walk.phase_end_s)) {
		ctx->walk.turn_dir = 0;
		motion_wall_follow(&ctx->walk, io->p, io->pc, io->cmd);
		return;
	}
	motion_random_walk(&ctx->walk, io->rng, io->p, io->pc, io->cmd);
}

/* Ours (trail_seek_m > 0): guides stand in doorways and at turns, the
 * passages a random walk seldom finds. An explorer that sees one walks
 * to it, passes it on one side and walks straight on, then ignores
 * guides for trail_pass_s. 1: it steered toward the guide this tick. */
static int seek_trail(struct guide_ctx *ctx, const struct fsm_io *io)
{
	const struct fw_params *p = io->p;
	const struct percept *pc = io->pc;
	float aim;

	if (!(p->trail_seek_m > 0.0f) || !pc->guide.visible ||
	    pc->now_s < ctx->trail_pass_end_s)
		return 0;
	/* A turn under way (leaving the object, escaping a wall) ends
	 * first. */
	if (ctx->walk.turn_dir != 0 && pc->now_s < ctx->walk.phase_end_s)
		return 0;
	if (pc->guide.distance_m <= p->trail_seek_m) {
		ctx->trail_pass_end_s = pc->now_s + (double)p->trail_pass_s;
		ctx->trail_side = 0;
		motion_walk_reset(&ctx->walk, io->rng, p, pc->now_s);
		return 0;
	}
	if (ctx->trail_side == 0)
		ctx->trail_side = fw_rng_sign(io->rng);
	aim = pc->guide.bearing_rad -
	      (float)ctx->trail_side *
		      atanf(TRAIL_PASS_OFFSET_M / pc->guide.distance_m);
	motion_steer(p, pc, aim, p->cruise_pwm, 1, io->cmd);
	return 1;
}

/* Ours (seek_follow_after_s > 0): a random walk finds an object nearby
 * soon, but in a maze it enters the same dead ends again and again. An
 * explorer that has wandered seek_follow_after_s without finding the
 * object follows a wall (either side), which passes every dead end of a
 * maze once, for seek_follow_s (0: until it sees the object), then
 * wanders again. After the walk's tick: a turn under way ends first, and
 * follow_max_s, when set, may have ended the following. */
static void seek_follow_after_wandering(struct guide_ctx *ctx,
					const struct fsm_io *io)
{
	const struct fw_params *p = io->p;
	double now_s = io->pc->now_s;

	if (!(p->seek_follow_after_s > 0.0f))
		return;
	if (ctx->seek_following) {
		if (ctx->walk.wall_side == 0 ||
		    (p->seek_follow_s > 0.0f &&
		     now_s >= ctx->seek_follow_end_s)) {
			ctx->walk.wall_side = 0;
			ctx->seek_following = 0;
			ctx->wander_since_s = now_s;
		}
		return;
	}
	/* seek_follow_first: only the swarm's first search, from Home. */
	if (p->seek_follow_first && ctx->object_ever_seen)
		return;
	if (ctx->walk.wall_side == 0 &&
	    now_s - ctx->wander_since_s >= (double)p->seek_follow_after_s) {
		ctx->walk.wall_side = fw_rng_sign(io->rng);
		ctx->follow_end_s = now_s + (double)p->follow_max_s;
		ctx->seek_follow_end_s = now_s + (double)p->seek_follow_s;
		ctx->seek_following = 1;
	}
}

static void explore_object_act(void *c, const struct fsm_io *io)
{
	if (!seek_trail(c, io))
		explore_act(c, io);
	seek_follow_after_wandering(c, io);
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

/* Near enough that the trail reaches here: within join_near_m, or
 * (join_near_m 0) within the spacing a guide keeps. */
static int trail_reaches_here(const struct fw_params *p,
			      const struct percept *pc)
{
	if (p->join_near_m > 0.0f)
		return pc->goal.visible &&
		       pc->goal.distance_m <= p->join_near_m;
	return goal_within_spacing(p, pc);
}

static uint8_t explore_goal_event(const void *c, const struct fsm_io *io)
{
	/* A goal first seen this close means the trail already reaches
	 * here: one more guide would only crowd it. */
	if (io->p->join_when_goal_near && trail_reaches_here(io->p, io->pc))
		return GUIDE_EV_GOAL_NEAR;
	if (io->pc->goal.visible)
		return GUIDE_EV_GOAL_SEEN;
	/* 0: never give up (the thesis). */
	if (io->p->explore_goal_timeout_s > 0.0f &&
	    in_state(c, io) > (double)io->p->explore_goal_timeout_s)
		return GUIDE_EV_TIMEOUT;
	return FSM_NO_EVENT;
}

/* ---- Approach Object ------------------------------------------------ */

static uint8_t approach_object_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	if (io->pc->object_reached)
		return GUIDE_EV_OBJECT_REACHED;
	if (object_lost(ctx, io))
		return GUIDE_EV_OBJECT_LOST;
	return in_state(ctx, io) > (double)io->p->approach_timeout_s ?
		       GUIDE_EV_TIMEOUT :
		       FSM_NO_EVENT;
}

static void approach_object_act(void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (!pc->object.visible) {
		motion_turn(ctx->object_bearing >= 0.0f ? 1 : -1,
			    io->p->turn_pwm, io->cmd);
		return;
	}
	/* As Push Mode's approach: face an object cut off by the edge. */
	if (motion_face_cut_off(io->p, &pc->object, io->cmd))
		return;
	/* Unlike Push Mode's approach this one keeps its speed: an explorer
	 * only needs to reach the object, and slowing it down too cost exp2
	 * three of five runs (docs/firmware.md). */
	motion_steer(io->p, pc, pc->object.bearing_rad, io->p->cruise_pwm,
		     pc->object.width_frac < MOTION_AVOID_BELOW_FRAC, io->cmd);
}

/* ---- Check Home & Object: a full turn at the object ----------------- */

static uint8_t check_event(const void *c, const struct fsm_io *io)
{
	if (io->pc->goal.visible)
		return GUIDE_EV_GOAL_SEEN;
	return in_state(c, io) >= (double)io->p->scan_duration_s ?
		       GUIDE_EV_NO_GOAL :
		       FSM_NO_EVENT;
}

/* ---- Approach Home or a guide --------------------------------------- */
/* (No on_entry: it is entered on seeing the goal, and guide_step() has
 * already noted that tick as the goal's last sighting.) */

/* Close enough to the goal to stand as the next guide. Bumping into
 * something is no reason to stand: avoidance takes the robot round it. */
/* In the middle of a doorway: both 90-degree sonars echo within
 * door_stand_m, and nearly alike. */
static int in_doorway(const struct fw_params *p, const struct percept *pc)
{
	float l = pc->sonar_left_m, r = pc->sonar_right_m;

	return p->door_stand_m > 0.0f && l >= 0.0f && r >= 0.0f &&
	       l < p->door_stand_m && r < p->door_stand_m &&
	       fabsf(l - r) <= DOOR_CENTRED_M;
}

static int placed(const struct fw_params *p, const struct percept *pc)
{
	/* Never beside a wall or a corner: the pushers would drive the
	 * object into it on the way to this guide. In a doorway's middle
	 * is the exception: pushed at, the object goes through. */
	if (pc->sonar_side_min_m >= 0.0f &&
	    pc->sonar_side_min_m < p->guide_wall_clearance_m &&
	    !in_doorway(p, pc))
		return 0;
	/* In a corridor, stand near its middle: the object is pushed
	 * straight at a guide, and one by a wall drags it along the wall. */
	if (fabsf(motion_corridor_correction(p, pc)) >
	    p->guide_centred_frac * p->corridor_centre_rad)
		return 0;
	return goal_within_spacing(p, pc);
}

/* Walking to a goal still farther off, in the middle of a doorway (both
 * 90-degree sonars near and alike). */
static int in_door_middle(const struct percept *pc)
{
	float l = pc->sonar_left_m, r = pc->sonar_right_m;

	return pc->goal.visible && pc->goal.distance_m > DOOR_GOAL_MIN_M &&
	       l >= 0.0f && r >= 0.0f && l < DOOR_SIDE_M && r < DOOR_SIDE_M &&
	       fabsf(l - r) <= DOOR_CENTRED_M;
}

/* Another robot stands between this one and the goal in view. */
static int los_blocked(const struct percept *pc)
{
	return pc->goal.visible && pc->robot_in_line_of_sight;
}

static uint8_t approach_goal_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;
	const struct percept *pc = io->pc;

	/* The thesis abandons every time; after abandon_max abandons in a
	 * row the robot stands anyway, or a crowd would starve the trail.
	 * A robot only passing through the line of sight is waited for. */
	if (los_blocked(pc) &&
	    pc->now_s - ctx->los_clear_s >= (double)io->p->abandon_wait_s &&
	    (io->p->abandon_max == 0 || ctx->abandons < io->p->abandon_max))
		return GUIDE_EV_ROBOT_IN_SIGHT;
	if (pc->now_s - ctx->goal_seen_s > (double)io->p->target_lost_s)
		return GUIDE_EV_GOAL_LOST;
	/* Walked up to a guide without finding a place to stand (a wall
	 * too near, off-centre): standing beside it would add nothing. */
	if (io->p->join_when_goal_near && io->p->join_near_m > 0.0f &&
	    trail_reaches_here(io->p, pc))
		return GUIDE_EV_GOAL_NEAR;
	/* Through a doorway the line to the goal may graze a jamb; the line
	 * through the doorway's middle does not. Back out along it. */
	if (io->p->door_backout_s > 0.0f && in_door_middle(pc))
		return GUIDE_EV_DOORWAY;
	/* An explorer that follows a wall back sees the goal first from the
	 * turn's outer corner; standing there draws the object into it. */
	if (in_state(ctx, io) < (double)io->p->guide_walk_s)
		return FSM_NO_EVENT;
	return placed(io->p, pc) ? GUIDE_EV_PLACED : FSM_NO_EVENT;
}

/* Toward the goal in view along the middle of a corridor, so the guide
 * ends up where the object can be pushed past it. */
static void walk_to_goal(const struct fsm_io *io)
{
	motion_steer(io->p, io->pc,
		     io->pc->goal.bearing_rad +
			     motion_corridor_correction(io->p, io->pc),
		     io->p->cruise_pwm, 1, io->cmd);
}

static void approach_goal_act(void *c, const struct fsm_io *io)
{
	const struct percept *pc = io->pc;

	(void)c;
	/* Waiting for a robot in the line of sight to pass: stand still,
	 * or the two meet. */
	if (!pc->goal.visible ||
	    (los_blocked(pc) && io->p->abandon_wait_s > 0.0f)) {
		motion_stop(io->cmd);
		return;
	}
	walk_to_goal(io);
}

/* ---- Back Out: ours (door_backout_s > 0) ---------------------------- */
/* From a doorway's middle, reverse for door_backout_s facing the goal, so
 * the guide stands on the line from the goal through the doorway's
 * middle, on the side it came from: pushed toward it, the object lines up
 * with the doorway. Something behind ends it early. */
static uint8_t back_out_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	if (io->pc->now_s - ctx->goal_seen_s > (double)io->p->target_lost_s)
		return GUIDE_EV_GOAL_LOST;
	return in_state(ctx, io) >= (double)io->p->door_backout_s ||
			       io->pc->back_contact ?
		       GUIDE_EV_PLACED :
		       FSM_NO_EVENT;
}

static void back_out_act(void *c, const struct fsm_io *io)
{
	(void)c;
	if (!io->pc->goal.visible) {
		motion_stop(io->cmd);
		return;
	}
	motion_steer(io->p, io->pc, io->pc->goal.bearing_rad,
		     (int16_t)-io->p->cruise_pwm, 0, io->cmd);
}

/* ---- Light Color & Turn, Follow Object & Wait: standing as a guide -- */

static void light_entry(void *c, const struct fsm_io *io)
{
	struct guide_ctx *ctx = c;

	ctx->turn_dir = fw_rng_sign(io->rng);
}

/* A guide that has not seen the object for guide_wait_max_s: the object
 * went another way, or the trail broke. Find out: look for it again. */
static uint8_t light_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	if (io->pc->object.visible)
		return GUIDE_EV_OBJECT_SEEN;
	return io->p->guide_wait_max_s > 0.0f &&
			       io->pc->now_s - ctx->object_seen_s >
				       (double)io->p->guide_wait_max_s ?
		       GUIDE_EV_TIMEOUT :
		       FSM_NO_EVENT;
}

static void light_act(void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	io->cmd->shell = HAL_SHELL_ORANGE;
	motion_turn(ctx->turn_dir, io->p->wait_turn_pwm, io->cmd);
}

/* Lead the object on (lead_s), at most lead_max times since standing:
 * a guide that walks on is a pusher less. */
static int leads_on(const struct guide_ctx *ctx, const struct fw_params *p)
{
	return p->lead_s > 0.0f &&
	       (p->lead_max == 0 || ctx->leads < p->lead_max);
}

static uint8_t follow_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (pc->object.visible &&
	    (pc->object.distance_m <= io->p->guide_join_m ||
	     pc->object_reached))
		return leads_on(ctx, io->p) ? GUIDE_EV_LEAD :
					      GUIDE_EV_OBJECT_ARRIVED;
	/* Near, in view and coming no nearer: too few pushers to move it,
	 * or it is stuck; this guide helps more as a pusher, and the trail
	 * beyond it still stands. */
	if (io->p->guide_stall_s > 0.0f && pc->object.visible &&
	    pc->object.distance_m <= io->p->guide_stall_m &&
	    pc->now_s - ctx->object_nearer_s >= (double)io->p->guide_stall_s)
		return GUIDE_EV_OBJECT_STALLED;
	return object_lost(ctx, io) ? GUIDE_EV_OBJECT_LOST : FSM_NO_EVENT;
}

static void follow_act(void *c, const struct fsm_io *io)
{
	const struct percept *pc = io->pc;

	(void)c;
	io->cmd->shell = HAL_SHELL_ORANGE;
	if (!pc->object.visible) {
		motion_stop(io->cmd);
		return;
	}
	/* Turn on the spot only: keep the object centred. */
	motion_steer(io->p, pc, pc->object.bearing_rad, 0, 0, io->cmd);
}

/* ---- Lead Object: ours (lead_s > 0) ---------------------------------- */
/* Joining where the object arrived leaves the pushers blind when the next
 * goal is out of sight from there (round a turn, through a doorway): they
 * push on the way they came, into the wall. A guide that walks on toward
 * its own goal instead stays the goal they push toward, along the line it
 * saw that goal by, and joins only where the trail goes on. */
static uint8_t lead_event(const void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	if (trail_reaches_here(io->p, io->pc))
		return GUIDE_EV_GOAL_NEAR;
	/* A whole turn without its goal: join here, as the thesis does. */
	if (ctx->goal_seen_s < ctx->rec.entered_s &&
	    in_state(ctx, io) >= (double)io->p->scan_duration_s)
		return GUIDE_EV_NO_GOAL;
	return in_state(ctx, io) >= (double)io->p->lead_s ? GUIDE_EV_TIMEOUT :
							    FSM_NO_EVENT;
}

static void lead_act(void *c, const struct fsm_io *io)
{
	const struct guide_ctx *ctx = c;

	io->cmd->shell = HAL_SHELL_ORANGE;
	if (!io->pc->goal.visible) {
		motion_turn(ctx->turn_dir, io->p->turn_pwm, io->cmd);
		return;
	}
	walk_to_goal(io);
}

static const struct fsm_state guide_states[] = {
	[GUIDE_EXPLORE_FOR_OBJECT] = {
		.name = "guide/explore-for-object",
		.on_entry = explore_entry,
		.pick_event = object_seen_event,
		.act = explore_object_act,
	},
	[GUIDE_APPROACH_OBJECT] = {
		.name = "guide/approach-object",
		.pick_event = approach_object_event,
		.act = approach_object_act,
	},
	[GUIDE_CHECK_HOME_OBJECT] = {
		.name = "guide/check-home-object",
		.pick_event = check_event,
		.act = turn_act,
	},
	[GUIDE_EXPLORE_FOR_GOAL] = {
		.name = "guide/explore-for-goal",
		.on_entry = explore_goal_entry,
		.pick_event = explore_goal_event,
		.act = explore_act,
	},
	[GUIDE_APPROACH_GOAL] = {
		.name = "guide/approach-goal",
		.pick_event = approach_goal_event,
		.act = approach_goal_act,
	},
	[GUIDE_LIGHT_AND_TURN] = {
		.name = "guide/light-and-turn",
		.on_entry = light_entry,
		.pick_event = light_event,
		.act = light_act,
	},
	[GUIDE_FOLLOW_OBJECT] = {
		.name = "guide/follow-object",
		.pick_event = follow_event,
		.act = follow_act,
	},
	[GUIDE_LEAD_OBJECT] = {
		.name = "guide/lead-object",
		.pick_event = lead_event,
		.act = lead_act,
	},
	[GUIDE_BACK_OUT] = {
		.name = "guide/back-out",
		.pick_event = back_out_event,
		.act = back_out_act,
	},
	[GUIDE_DONE] = {
		.name = "guide/done",
		.act = stop_act,
	},
};

FSM_STATIC_CHECK(guide_states_counted,
		 FSM_COUNT_OF(guide_states) == GUIDE_STATE_COUNT);
FSM_STATIC_CHECK(guide_events_named,
		 FSM_COUNT_OF(guide_event_names) == GUIDE_EVENT_COUNT);
FSM_STATIC_CHECK(guide_transitions_counted,
		 FSM_COUNT_OF(guide_transitions) == GUIDE_TRANSITION_COUNT);

const struct fsm_table guide_table = {
	"guide",           guide_transitions, GUIDE_TRANSITION_COUNT,
	guide_states,      GUIDE_STATE_COUNT, guide_event_names,
	GUIDE_EVENT_COUNT,
};

/* The object's approach is judged afresh from where a guide stands. */
static void forget_object_distance(struct guide_ctx *ctx, double now_s)
{
	ctx->object_nearer_m = FLT_MAX;
	ctx->object_nearer_s = now_s;
}

void guide_reset(struct guide_ctx *ctx, struct fw_rng *rng,
		 const struct fw_params *p, double now_s)
{
	fsm_reset(&ctx->rec, GUIDE_EXPLORE_FOR_OBJECT, now_s);
	ctx->object_seen_s = now_s;
	ctx->goal_seen_s = now_s;
	ctx->object_bearing = 0.0f;
	ctx->turn_dir = 1;
	ctx->abandons = 0;
	ctx->leads = 0;
	ctx->los_clear_s = now_s;
	ctx->trail_pass_end_s = now_s;
	ctx->trail_side = 0;
	ctx->wander_since_s = now_s;
	ctx->seek_following = 0;
	forget_object_distance(ctx, now_s);
	/* A fresh walk, without the half turn: nothing to leave behind. */
	motion_walk_reset(&ctx->walk, rng, p, now_s);
	ctx->walk.wall_side = 0;
	if (p->seek_follow_share > 0.0f)
		maybe_follow_wall(ctx, rng, p, now_s, p->seek_follow_share);
}

void guide_start_at_object(struct guide_ctx *ctx, double now_s)
{
	fsm_reset(&ctx->rec, GUIDE_CHECK_HOME_OBJECT, now_s);
	ctx->object_seen_s = now_s;
}

/* After a transition: an abandon and a lead count, standing as a guide
 * clears both; standing, or standing again after a lead, starts the
 * object's approach afresh. */
static void note_transition(struct guide_ctx *ctx, double now_s)
{
	const struct fsm_transition *t =
		&guide_table.transitions[ctx->rec.last_transition];

	if (t->event == GUIDE_EV_ROBOT_IN_SIGHT && ctx->abandons < UINT8_MAX)
		ctx->abandons++;
	else if (t->event == GUIDE_EV_LEAD && ctx->leads < UINT8_MAX)
		ctx->leads++;
	else if (t->event == GUIDE_EV_PLACED) {
		ctx->abandons = 0;
		ctx->leads = 0;
	}
	if (t->to == GUIDE_LIGHT_AND_TURN && t->from != GUIDE_FOLLOW_OBJECT)
		forget_object_distance(ctx, now_s);
}

/* Note when the object came nearer (its distance estimated from the
 * blob's width); what counts is only since the robot last stood as a
 * guide, which forgets what came before. */
static void note_object_distance(struct guide_ctx *ctx,
				 const struct percept *pc)
{
	if (pc->object.visible &&
	    pc->object.distance_m < NEARER_SHARE * ctx->object_nearer_m) {
		ctx->object_nearer_m = pc->object.distance_m;
		ctx->object_nearer_s = pc->now_s;
	}
}

enum guide_outcome guide_step(struct guide_ctx *ctx, struct fw_rng *rng,
			      const struct fw_params *p,
			      const struct percept *pc, struct fw_command *cmd)
{
	const struct fsm_io io = { rng, p, pc, cmd };
	uint32_t before;

	if (pc->object.visible) {
		ctx->object_seen_s = pc->now_s;
		ctx->object_bearing = pc->object.bearing_rad;
		ctx->object_ever_seen = 1;
	}
	if (pc->goal.visible)
		ctx->goal_seen_s = pc->now_s;
	if (!los_blocked(pc))
		ctx->los_clear_s = pc->now_s;
	note_object_distance(ctx, pc);
	before = ctx->rec.transition_count;
	fsm_step(&guide_table, &ctx->rec, ctx, &io);
	if (ctx->rec.transition_count != before)
		note_transition(ctx, pc->now_s);
	return ctx->rec.state == GUIDE_DONE ? GUIDE_JOIN_PUSH : GUIDE_CONTINUE;
}
