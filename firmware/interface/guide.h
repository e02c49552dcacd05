/*
 * guide.h - Guide Mode (thesis section 3.3, Fig. 3.3): find the object, then
 * walk back until Home or a guide is in view and stand there, shell orange,
 * as the next sub-goal of a trail; join the pushers when the object arrives.
 */
#ifndef FW_GUIDE_H
#define FW_GUIDE_H

#include "fsm.h"
#include "fw_params.h"
#include "motion.h"
#include "perception.h"

enum guide_state {
	GUIDE_EXPLORE_FOR_OBJECT = 0,
	GUIDE_APPROACH_OBJECT,
	GUIDE_CHECK_HOME_OBJECT,
	GUIDE_EXPLORE_FOR_GOAL, /* "Explore for Home or a guide" */
	GUIDE_APPROACH_GOAL,
	GUIDE_LIGHT_AND_TURN,
	GUIDE_FOLLOW_OBJECT, /* "Follow object & wait" */
	GUIDE_LEAD_OBJECT,   /* ours: walk on toward its goal, still a guide */
	GUIDE_BACK_OUT,      /* ours: back out of a doorway facing the goal */
	GUIDE_DONE,          /* handed over to Push Mode */
	GUIDE_STATE_COUNT
};

enum guide_event {
	GUIDE_EV_OBJECT_SEEN = 0,
	GUIDE_EV_OBJECT_LOST,
	GUIDE_EV_OBJECT_REACHED,
	GUIDE_EV_GOAL_SEEN, /* Home or a guide in view */
	GUIDE_EV_GOAL_NEAR, /* ... and already within guide spacing */
	GUIDE_EV_NO_GOAL,   /* a whole turn at the object saw none */
	GUIDE_EV_GOAL_LOST,
	GUIDE_EV_ROBOT_IN_SIGHT, /* another robot in the line of sight */
	GUIDE_EV_PLACED,         /* close enough to the goal to stand */
	GUIDE_EV_OBJECT_ARRIVED,
	GUIDE_EV_LEAD, /* ... arrived, and lead_s, lead_max say lead it on */
	GUIDE_EV_OBJECT_STALLED, /* near, in view, no nearer for guide_stall_s */
	GUIDE_EV_DOORWAY, /* in a doorway's middle, walking to the goal */
	GUIDE_EV_TIMEOUT,
	GUIDE_EVENT_COUNT
};

#define GUIDE_TRANSITION_COUNT 25

extern const struct fsm_table guide_table;

struct guide_ctx {
	struct fsm_record rec;
	struct walk_ctx walk;
	double object_seen_s;
	double goal_seen_s;
	float object_bearing;
	int8_t turn_dir;
	uint8_t abandons;    /* line-of-sight abandons since it last stood */
	uint8_t leads;       /* times it led the object on since it stood */
	double los_clear_s;  /* last tick no robot stood in the line of sight */
	double follow_end_s; /* wall following ends (follow_max_s > 0) */
	float object_nearer_m;   /* the object's distance when it last came a
				   tenth nearer, since the guide stood ... */
	double object_nearer_s;  /* ... and when */
	double trail_pass_end_s; /* guides are not sought until then */
	int8_t trail_side;       /* a sought guide is passed on this side */
	/* Wandering for the object began (seek_follow_after_s), following a
	 * wall since, and until when. */
	double wander_since_s;
	uint8_t seek_following;
	double seek_follow_end_s;
	/* The object was in view since fw_init(), in either mode: kept
	 * by guide_reset(); Push Mode sees the object, so fw.c sets it
	 * when a pusher turns explorer. */
	uint8_t object_ever_seen;
};

enum guide_outcome {
	GUIDE_CONTINUE = 0,
	GUIDE_JOIN_PUSH /* reached GUIDE_DONE: switch to Push Mode */
};

void guide_reset(struct guide_ctx *ctx, struct fw_rng *rng,
		 const struct fw_params *p, double now_s);

/* Skip to Check Home & Object at now_s, as a robot that has just reached
 * the object (a pusher re-forming the trail); call after guide_reset(). */
void guide_start_at_object(struct guide_ctx *ctx, double now_s);

/* One tick, as obp_step(). The shell colour is part of cmd: orange from
 * Light & Turn until Done. */
enum guide_outcome guide_step(struct guide_ctx *ctx, struct fw_rng *rng,
			      const struct fw_params *p,
			      const struct percept *pc, struct fw_command *cmd);

#endif /* FW_GUIDE_H */
