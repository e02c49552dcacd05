/*
 * obp.c - Push Mode, occlusion-based pushing (obp.h).
 *
 * Each tick (fsm_step): the percept decides at most one event, the
 * transition table decides the next state, and the state decides the
 * wheels. Each state is one row of obp_states: its name, what it does on
 * entry, which event it picks and how it drives.
 */
#include <math.h>

#include "obp.h"

/* Approach speed: cruise scaled by 1.2 - the object's share of the view,
 * clamped to [a third, 1] (ours): full speed while the object covers less
 * than a fifth of the view, a third of cruise from 87 % on, so a robot
 * arriving on the goal's side does not shove the object the wrong way. */
#define APPROACH_SLOWDOWN_OFFSET 1.2f
#define APPROACH_MIN_SHARE 0.33f

/* Keeping the goal (ours): a goal seen within this many pixels of the
 * object's edge, and gone within this time while the object stays in
 * view, went behind the object. */
#define KEEP_GOAL_EDGE_PX 6
#define KEEP_GOAL_WINDOW_S 0.5

/* Back at the object after a check from check_backoff_s away: the way
 * back at push speed, with a margin. */
#define PUSH_RETURN_SHARE 1.5

#define FW_TWO_PI 6.283185307179586

/* Going round before a blind push (ours): half a turn round the object,
 * in at most this long. */
#define GO_ROUND_RAD 3.141592653589793
#define GO_ROUND_MAX_S 40.0

/* A wall behind the object (wall_behind_m): an echo nearer than this is a
 * robot beside the pusher; one along a wall beside the robot reads
 * 1 / sin(46 deg) of the 90-degree sonar's range, so a wall ahead reads
 * at least WALL_AHEAD_SHORT_M less; the object near the view's centre. */
#define WALL_BEHIND_NEAR_M 0.45f
#define WALL_ALONG_RATIO 1.39f
#define WALL_AHEAD_SHORT_M 0.15f
#define WALL_BEHIND_CENTRED_RAD 0.2f

static const char *const obp_event_names[] = {
	[OBP_EV_OBJECT_SEEN] = "object-seen",
	[OBP_EV_OBJECT_LOST] = "object-lost",
	[OBP_EV_OBJECT_REACHED] = "object-reached",
	[OBP_EV_CONTACT_LOST] = "contact-lost",
	[OBP_EV_GOAL_OCCLUDED] = "goal-occluded",
	[OBP_EV_GOAL_VISIBLE] = "goal-visible",
	[OBP_EV_TIMEOUT] = "timeout",
	[OBP_EV_CROWDED] = "crowded",
	[OBP_EV_TRAIL_LOST] = "trail-lost",
	[OBP_EV_GOAL_HIDDEN] = "goal-hidden",
	[OBP_EV_GOAL_UNSURE] = "goal-unsure",
	[OBP_EV_GOAL_UNSEEN] = "goal-unseen",
	[OBP_EV_GOAL_BLIND] = "goal-blind",
	[OBP_EV_GONE_ROUND] = "gone-round",
	[OBP_EV_WALL_BEHIND] = "wall-behind",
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
	{ OBP_APPROACH_OBJECT, OBP_EV_CROWDED, OBP_REST },
	{ OBP_PUSH_OBJECT, OBP_EV_CROWDED, OBP_REST },
	{ OBP_REST, OBP_EV_TIMEOUT, OBP_SEARCH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_TRAIL_LOST, OBP_TRAIL_LOST },
	{ OBP_MOVE_AROUND_OBJECT, OBP_EV_GOAL_HIDDEN, OBP_APPROACH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_UNSURE, OBP_APPROACH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_UNSEEN, OBP_MOVE_AROUND_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_GOAL_BLIND, OBP_GO_ROUND },
	{ OBP_GO_ROUND, OBP_EV_GONE_ROUND, OBP_APPROACH_OBJECT },
	{ OBP_GO_ROUND, OBP_EV_GOAL_VISIBLE, OBP_MOVE_AROUND_OBJECT },
	{ OBP_GO_ROUND, OBP_EV_OBJECT_LOST, OBP_SEARCH_OBJECT },
	{ OBP_GO_ROUND, OBP_EV_TIMEOUT, OBP_APPROACH_OBJECT },
	{ OBP_CHECK_FOR_GOAL, OBP_EV_WALL_BEHIND, OBP_GO_ROUND },
};
/* clang-format on */

/* The goal in view right beside (or over) the object's span. */
static int goal_by_object(const struct percept *pc)
{
	return pc->object.visible &&
	       (int)pc->goal.first_px <=
		       (int)pc->object.last_px + KEEP_GOAL_EDGE_PX &&
	       (int)pc->goal.last_px + KEEP_GOAL_EDGE_PX >=
		       (int)pc->object.first_px;
}

/* The goal counts as seen: in view, and (with goal_beside_hidden) not
 * only peeking out beside the object: a goal wider than the object
 * behind it, as Home near the end, is never hidden whole. */
static int goal_seen(const struct fw_params *p, const struct percept *pc)
{
	return pc->goal.visible &&
	       !(p->goal_beside_hidden && goal_by_object(pc));
}

/* Time since the object was last in view is over the limit. */
static int object_lost(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	return io->pc->now_s - ctx->object_seen_s >
	       (double)io->p->target_lost_s;
}

static double in_state(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	return fsm_time_in_state(&ctx->rec, io->pc->now_s);
}

/* Turn toward where the object was last seen. Touching it with that
 * side (out of the camera's view, beside the robot), a turn on the spot
 * only rolls the robot round it: back away first. */
static void look_for_object(const struct obp_ctx *ctx, const struct fsm_io *io)
{
	int dir = ctx->object_bearing >= 0.0f ? 1 : -1;

	if (motion_side_touching(io->pc, dir)) {
		motion_reverse(io->p->cruise_pwm, io->cmd);
		return;
	}
	motion_turn(dir, io->p->turn_pwm, io->cmd);
}

/* ---- Search Object: the explorers' random walk ---------------------- */

static void search_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	ctx->checks_here = 0;
	ctx->retraced = 0;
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

	/* Lost a moment ago (circling, avoiding a robot), the object is
	 * most likely just out of the view: look there before walking off. */
	if (in_state(ctx, io) < (double)io->p->search_turn_s) {
		look_for_object(ctx, io);
		return;
	}
	motion_random_walk(&ctx->walk, io->rng, io->p, io->pc, io->cmd);
}

/* ---- Approach Object ------------------------------------------------ */

/* Resting is on (rest_s and rest_crowd_robots both non-zero). */
static int resting_on(const struct fw_params *p)
{
	return p->rest_s > 0.0f && p->rest_crowd_robots > 0;
}

/* Close to the object with robots already in front of it on this side:
 * one more would only crowd them (the thesis's resting algorithm). */
static int crowded_approach(const struct fw_params *p, const struct percept *pc)
{
	return resting_on(p) && pc->object.visible &&
	       pc->object.width_frac >= p->rest_near_frac &&
	       pc->robots_before_object >= p->rest_crowd_robots;
}

static uint8_t approach_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;

	if (crowded_approach(io->p, io->pc))
		return OBP_EV_CROWDED;
	if (io->pc->object_reached)
		return OBP_EV_OBJECT_REACHED;
	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	return in_state(ctx, io) > (double)io->p->approach_timeout_s ?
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
	/* Cut off by the image's edge it may be right beside the robot:
	 * face it before driving, or avoidance (seeing it small) would
	 * circle the robot round it for ever. */
	if (motion_face_cut_off(io->p, &pc->object, io->cmd))
		return;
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
	const struct obp_ctx *ctx = c;

	if (goal_seen(io->p, io->pc))
		return OBP_EV_GOAL_VISIBLE;
	if (in_state(ctx, io) <
	    (double)io->p->check_backoff_s + (double)io->p->scan_duration_s)
		return FSM_NO_EVENT;
	/* No goal from anywhere near the object for minutes: no trail
	 * leads here (its last guide joined, or the object was pushed off
	 * it). Re-form it from here rather than push blind. */
	if (io->p->trail_repair_s > 0.0f &&
	    io->pc->now_s - ctx->goal_seen_s > ctx->repair_after_s)
		return OBP_EV_TRAIL_LOST;
	/* A robot behind may be what hid the goal: this may be the goal's
	 * side. Just arrived, drive back and look again (at most
	 * check_unsure_max times); once pushing here, a check without the
	 * goal is final. */
	if (ctx->robot_behind_s >= ctx->rec.entered_s &&
	    ctx->checks_here <= io->p->check_unsure_max)
		return OBP_EV_GOAL_UNSURE;
	/* What hides the goal is the wall the object stands against, and
	 * pushing from here presses it on: push along the wall instead. */
	if (ctx->wall_behind)
		return OBP_EV_WALL_BEHIND;
	/* The object hides the goal only from where the goal was in view a
	 * moment before. With none in view for long, a wall may hide it:
	 * pushed from here, the object goes where no goal is. Circle it
	 * until the goal comes out from behind it (row 16). */
	if (io->p->push_unseen_s > 0.0f &&
	    io->pc->now_s - ctx->goal_seen_s > (double)io->p->push_unseen_s)
		return OBP_EV_GOAL_UNSEEN;
	/* Pushed from where it arrived, the object goes on away from where
	 * the robot came from; with no goal in view for long that is most
	 * often away from Home too. Go round and push it back, once. */
	if (io->p->blind_retrace_s > 0.0f && !ctx->retraced &&
	    io->pc->now_s - ctx->goal_seen_s > (double)io->p->blind_retrace_s)
		return OBP_EV_GOAL_BLIND;
	return OBP_EV_GOAL_OCCLUDED;
}

static void check_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	(void)io;
	if (ctx->checks_here < UINT8_MAX)
		ctx->checks_here++;
	ctx->goal_off_object_rad = 0.0f;
	ctx->wall_behind = 0;
}

/* A 46-degree echo from something ahead: not a robot beside (too near),
 * not a wall along this side (as near as the 90-degree sonar's allows). */
static int wall_ahead(float at_46_m, float at_90_m, float max_m)
{
	return at_46_m >= WALL_BEHIND_NEAR_M && at_46_m < max_m &&
	       (at_90_m < 0.0f ||
		at_46_m < WALL_ALONG_RATIO * at_90_m - WALL_AHEAD_SHORT_M);
}

static int wall_behind_object(const struct fw_params *p,
			      const struct percept *pc)
{
	return p->wall_behind_m > 0.0f && pc->object.visible &&
	       fabsf(pc->object.bearing_rad) < WALL_BEHIND_CENTRED_RAD &&
	       wall_ahead(pc->sonar_front_left_m, pc->sonar_left_m,
			  p->wall_behind_m) &&
	       wall_ahead(pc->sonar_front_right_m, pc->sonar_right_m,
			  p->wall_behind_m);
}

/* Back off first (check_backoff_s), then a full turn: from farther off
 * the object hides less of the view, so a goal it hides lies nearer the
 * line through its centre, and pushers from there push together. */
static void check_act(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	/* Facing the object while backing off: the last such reading,
	 * farthest from the object, is the one the check goes by. */
	if (in_state(c, io) < (double)io->p->check_backoff_s) {
		ctx->wall_behind = (uint8_t)wall_behind_object(io->p, io->pc);
		motion_reverse(io->p->cruise_pwm, io->cmd);
		return;
	}
	motion_turn(1, io->p->turn_pwm, io->cmd);
}

/* ---- Push Object ---------------------------------------------------- */

static uint8_t push_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (goal_seen(io->p, pc))
		return OBP_EV_GOAL_VISIBLE;
	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	/* Pushing a robot, not the object: step back, rest. */
	if (resting_on(io->p) && pc->robot_ahead &&
	    (pc->front_contact ||
	     pc->robots_before_object >= io->p->rest_ahead_robots))
		return OBP_EV_CROWDED;
	/* After a check from farther off, driving back takes as long. */
	if (pc->object.visible && !pc->front_contact &&
	    pc->object.width_frac < io->p->object_reached_frac &&
	    in_state(ctx, io) >=
		    (double)io->p->check_backoff_s * PUSH_RETURN_SHARE)
		return OBP_EV_CONTACT_LOST;
	return in_state(ctx, io) > (double)io->p->push_check_s ?
		       OBP_EV_TIMEOUT :
		       FSM_NO_EVENT;
}

static void push_act(void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (!pc->object.visible) {
		look_for_object(c, io);
		return;
	}
	/* Beside a wall, aim at the object's wall side: the push then has a
	 * part away from the wall and slides the object off it, where a
	 * push at its centre would press it on. The goal seen beside the
	 * object in the check: aim at the object's goal side, so the push
	 * turns the object toward the goal, not past it. */
	motion_steer(io->p, pc,
		     pc->object.bearing_rad +
			     (float)motion_near_wall_side(io->p, pc) *
				     io->p->push_wall_offset_rad +
			     io->p->push_goal_gain * ctx->goal_off_object_rad,
		     io->p->push_pwm, 0, io->cmd);
}

/* ---- Move Around Object: back off, then circle for a random time ---- */

static void move_around_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	ctx->checks_here = 0;
	ctx->state_limit_s = fw_rng_range(io->rng, io->p->move_around_min_s,
					  io->p->move_around_max_s);
	ctx->circle_dir = fw_rng_sign(io->rng);
	if (io->p->circle_to_goal && ctx->goal_side != 0)
		ctx->circle_dir = ctx->goal_side;
}

static uint8_t move_around_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;
	const struct percept *pc = io->pc;

	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	/* The goal just went behind the object: this is the side to push
	 * from (Chen et al.'s occlusion), no need to circle on. */
	if (io->p->keep_goal && pc->object.visible && !pc->goal.visible &&
	    ctx->goal_by_object_s >= ctx->rec.entered_s &&
	    pc->now_s - ctx->goal_by_object_s <= KEEP_GOAL_WINDOW_S)
		return OBP_EV_GOAL_HIDDEN;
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
	if (in_state(ctx, io) < (double)p->move_around_backoff_s) {
		motion_reverse(p->cruise_pwm, io->cmd);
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

/* ---- Go Round: half round the object before a blind push ---------- */

/* The heading's turn rate the wheels give: a turn on the spot at
 * turn_pwm each way takes scan_duration_s. */
static float heading_rate_rad_s(const struct fw_params *p,
				const struct fw_command *cmd)
{
	if (p->turn_pwm <= 0 || !(p->scan_duration_s > 0.0f))
		return 0.0f;
	return (float)(cmd->right_pwm - cmd->left_pwm) /
	       (2.0f * (float)p->turn_pwm) * (float)FW_TWO_PI /
	       p->scan_duration_s;
}

/* How far round the object the robot has gone: the direction from the
 * robot to the object turns by the robot's heading plus the object's
 * bearing. */
static float gone_round_rad(const struct obp_ctx *ctx)
{
	return ctx->round_heading_rad + ctx->object_bearing -
	       ctx->round_bearing_rad;
}

/* From a blind check (half round), set retraced on entry: whether it gets
 * all the way round or not, the next blind check pushes, so going round
 * never repeats. From a wall behind the object, a quarter round: pushed
 * from there the object goes along the wall. */
static void go_round_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	ctx->round_target_rad = (float)GO_ROUND_RAD;
	if (ctx->wall_behind)
		ctx->round_target_rad *= 0.5f;
	else
		ctx->retraced = 1;
	ctx->circle_dir = fw_rng_sign(io->rng);
	/* With no turn rate yet, the first act adds nothing to the heading,
	 * whenever round_tick_s was set. */
	ctx->round_heading_rad = 0.0f;
	ctx->round_rate_rad_s = 0.0f;
	ctx->round_bearing_rad = ctx->object_bearing;
}

static uint8_t go_round_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;

	if (object_lost(ctx, io))
		return OBP_EV_OBJECT_LOST;
	if (goal_seen(io->p, io->pc))
		return OBP_EV_GOAL_VISIBLE;
	if (fabsf(gone_round_rad(ctx)) >= ctx->round_target_rad)
		return OBP_EV_GONE_ROUND;
	return in_state(ctx, io) > GO_ROUND_MAX_S ? OBP_EV_TIMEOUT :
						    FSM_NO_EVENT;
}

/* As Move Around (back off, circle at a distance), counting the turn. */
static void go_round_act(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;
	double now_s = io->pc->now_s;

	ctx->round_heading_rad += ctx->round_rate_rad_s *
				  (float)(now_s - ctx->round_tick_s);
	ctx->round_tick_s = now_s;
	move_around_act(c, io);
	ctx->round_rate_rad_s = heading_rate_rad_s(io->p, io->cmd);
}

/* ---- Rest: step back and walk away, out of the pushers' way ------- */

static void rest_entry(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;
	const struct fw_params *p = io->p;
	double now_s = io->pc->now_s;

	ctx->state_limit_s = fw_rng_range(io->rng, p->rest_s, 2.0f * p->rest_s);
	motion_walk_reset(&ctx->walk, io->rng, p, now_s);
	/* After backing off, a half turn puts the object behind. */
	ctx->walk.turn_dir = fw_rng_sign(io->rng);
	ctx->walk.phase_end_s = now_s + (double)p->move_around_backoff_s +
				0.5 * (double)p->scan_duration_s;
}

static uint8_t rest_event(const void *c, const struct fsm_io *io)
{
	const struct obp_ctx *ctx = c;

	return in_state(ctx, io) > ctx->state_limit_s ? OBP_EV_TIMEOUT :
							FSM_NO_EVENT;
}

static void rest_act(void *c, const struct fsm_io *io)
{
	struct obp_ctx *ctx = c;

	if (in_state(ctx, io) < (double)io->p->move_around_backoff_s) {
		motion_reverse(io->p->cruise_pwm, io->cmd);
		return;
	}
	if (io->p->rest_stand) {
		motion_stop(io->cmd);
		return;
	}
	motion_random_walk(&ctx->walk, io->rng, io->p, io->pc, io->cmd);
}

static void stop_act(void *c, const struct fsm_io *io)
{
	(void)c;
	motion_stop(io->cmd);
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
		.on_entry = check_entry,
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
	[OBP_REST] = {
		.name = "push/rest",
		.on_entry = rest_entry,
		.pick_event = rest_event,
		.act = rest_act,
	},
	[OBP_TRAIL_LOST] = {
		.name = "push/trail-lost",
		.act = stop_act,
	},
	[OBP_GO_ROUND] = {
		.name = "push/go-round-object",
		.on_entry = go_round_entry,
		.pick_event = go_round_event,
		.act = go_round_act,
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

/* How far the check turn has turned since it began, facing the object
 * (it turns at a full turn per scan_duration_s); 0 while backing off. */
static double check_turned_rad(const struct obp_ctx *ctx,
			       const struct fw_params *p, double now_s)
{
	double turned = fsm_time_in_state(&ctx->rec, now_s) -
			(double)p->check_backoff_s;

	if (turned < 0.0)
		turned = 0.0;
	return FW_TWO_PI * turned / (double)p->scan_duration_s;
}

/* In a check turn, a robot near enough to hide the goal, on the far
 * side from the object (more than a quarter turn from it): if the goal
 * is behind that robot, this is the goal's side of the object. Backing
 * off it still faces the object (turned 0), so a 60-degree camera sees
 * nothing on the far side; with check_unsure_robot_m 0 no robot is near
 * enough. */
static int robot_behind(const struct obp_ctx *ctx, const struct fw_params *p,
			const struct percept *pc)
{
	if (ctx->rec.state != OBP_CHECK_FOR_GOAL || !pc->robot.visible ||
	    !(pc->robot.distance_m < p->check_unsure_robot_m))
		return 0;
	return cos(check_turned_rad(ctx, p, pc->now_s) +
		   (double)pc->robot.bearing_rad) < 0.0;
}

/*
 * Which side of the object the goal in view lies, seen from the robot:
 * +1 left, -1 right, 0 unknown. Circling that way (keeping the object on
 * the left for +1) carries the robot toward the side opposite the goal.
 * During the check turn the object is out of view: its direction is where
 * the robot faced when the turn began, so the turn so far is added.
 */
static int8_t goal_side_of_object(const struct obp_ctx *ctx,
				  const struct fw_params *p,
				  const struct percept *pc)
{
	double a;

	if (ctx->rec.state == OBP_CHECK_FOR_GOAL) {
		a = check_turned_rad(ctx, p, pc->now_s) +
		    (double)pc->goal.bearing_rad;
	} else if (pc->object.visible) {
		a = (double)pc->goal.bearing_rad -
		    (double)pc->object.bearing_rad;
	} else {
		return 0;
	}
	a = fmod(a, FW_TWO_PI);
	if (a < 0.0)
		a += FW_TWO_PI;
	return a < 0.5 * FW_TWO_PI ? 1 : -1;
}

void obp_reset(struct obp_ctx *ctx, struct fw_rng *rng,
	       const struct fw_params *p, double now_s)
{
	fsm_reset(&ctx->rec, OBP_SEARCH_OBJECT, now_s);
	ctx->object_seen_s = now_s;
	ctx->goal_seen_s = now_s;
	ctx->goal_by_object_s = -1.0;
	/* Drawn only when on: switched off, the random numbers (and so
	 * every run) are those of the controller without it. */
	ctx->repair_after_s =
		p->trail_repair_s > 0.0f ?
			(double)fw_rng_range(rng, p->trail_repair_s,
					     2.0f * p->trail_repair_s) :
			0.0;
	ctx->object_bearing = 0.0f;
	ctx->circle_dir = 1;
	ctx->goal_side = 0;
	ctx->robot_behind_s = -1.0;
	ctx->checks_here = 0;
	ctx->goal_off_object_rad = 0.0f;
	ctx->round_heading_rad = 0.0f;
	ctx->round_rate_rad_s = 0.0f;
	ctx->round_bearing_rad = 0.0f;
	ctx->round_tick_s = now_s;
	ctx->retraced = 0;
	ctx->wall_behind = 0;
	ctx->round_target_rad = (float)GO_ROUND_RAD;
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
	if (pc->goal.visible) {
		ctx->goal_seen_s = pc->now_s;
		ctx->retraced = 0;
		ctx->goal_side = goal_side_of_object(ctx, p, pc);
		if (goal_by_object(pc)) {
			ctx->goal_by_object_s = pc->now_s;
			if (ctx->rec.state == OBP_CHECK_FOR_GOAL)
				ctx->goal_off_object_rad =
					pc->goal.bearing_rad -
					pc->object.bearing_rad;
		}
	}
	if (robot_behind(ctx, p, pc))
		ctx->robot_behind_s = pc->now_s;
	fsm_step(&obp_table, &ctx->rec, ctx, &io);
	if (ctx->rec.state == OBP_TRAIL_LOST)
		return OBP_REPAIR_TRAIL;

	if (ctx->rec.state == OBP_SEARCH_OBJECT && p->search_timeout_s > 0.0f &&
	    fsm_time_in_state(&ctx->rec, pc->now_s) >
		    (double)p->search_timeout_s)
		return OBP_GAVE_UP;
	return OBP_CONTINUE;
}
