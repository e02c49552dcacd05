/*
 * obp.h - Push Mode: occlusion-based pushing (Chen et al. 2015; thesis
 * section 2.2, Fig. 2.3). A robot pushes the object only from where the
 * object hides the goal (Home, or the nearest guide in view) from it.
 */
#ifndef FW_OBP_H
#define FW_OBP_H

#include "fsm.h"
#include "fw_params.h"
#include "motion.h"
#include "perception.h"

enum obp_state {
	OBP_SEARCH_OBJECT = 0,
	OBP_APPROACH_OBJECT,
	OBP_CHECK_FOR_GOAL,
	OBP_PUSH_OBJECT,
	OBP_MOVE_AROUND_OBJECT,
	OBP_REST,       /* ours (thesis's future work): out of the way */
	OBP_TRAIL_LOST, /* ours: hand over to Guide Mode (final) */
	OBP_GO_ROUND,   /* ours: half round the object before a blind push */
	OBP_STATE_COUNT
};

enum obp_event {
	OBP_EV_OBJECT_SEEN = 0,
	OBP_EV_OBJECT_LOST, /* out of view for too long */
	OBP_EV_OBJECT_REACHED,
	OBP_EV_CONTACT_LOST,  /* still in view, no longer touching */
	OBP_EV_GOAL_OCCLUDED, /* a whole turn at the object saw no goal */
	OBP_EV_GOAL_VISIBLE,
	OBP_EV_TIMEOUT,
	OBP_EV_CROWDED,     /* robots already in front of the object, or
				  driving into one */
	OBP_EV_TRAIL_LOST,  /* no goal seen for too long, at the object */
	OBP_EV_GOAL_HIDDEN, /* circling, the goal slipped behind it */
	OBP_EV_GOAL_UNSURE, /* no goal in the turn, but a robot behind
				  may hide it */
	OBP_EV_GOAL_UNSEEN, /* no goal in the turn, nor for long before:
				  a wall may hide it */
	OBP_EV_GOAL_BLIND,  /* likewise, and the robot has not yet gone
				  round to push it back the way it came */
	OBP_EV_GONE_ROUND,  /* half round the object (a quarter from a
				  wall) */
	OBP_EV_WALL_BEHIND, /* no goal in the turn, and a wall right
				  behind the object: pushing presses it on */
	OBP_EVENT_COUNT
};

#define OBP_TRANSITION_COUNT 25

extern const struct fsm_table obp_table;

struct obp_ctx {
	struct fsm_record rec;
	struct walk_ctx walk;
	double state_limit_s;    /* this state's drawn duration */
	double object_seen_s;    /* last time the object was in view */
	double goal_seen_s;      /* ... and Home or a guide */
	double goal_by_object_s; /* ... a goal beside the object's edge */
	double repair_after_s;   /* no goal this long: the trail is lost */
	float object_bearing;    /* where it was then */
	int8_t circle_dir;       /* +1 keep the object on the left, -1 right */
	int8_t goal_side; /* the goal last seen left (+1) or right (-1) of the
			     object, 0 not yet */
	double robot_behind_s;     /* last time, in a check turn, a robot
				      near on the far side from the object */
	uint8_t checks_here;       /* checks since it came to the object
				      (the last search or circle) */
	float goal_off_object_rad; /* in the last check, the goal seen
				      beside the object: its bearing less
				      the object's (left positive); 0 none */
	/* Going round (blind_retrace_s): how far round the object so far,
	 * from the heading the wheels turned it (the tick before's command
	 * since round_tick_s) and the object's bearing then and now. */
	float round_heading_rad;
	float round_rate_rad_s;
	float round_bearing_rad;
	double round_tick_s;
	uint8_t retraced; /* gone round since it last saw a goal or found
			     the object (a search; a rest ends in one):
			     the next blind check pushes */
	/* A wall right behind the object (wall_behind_m), as the 46-degree
	 * sonars saw it at the end of the check's backing off; going round
	 * then goes round_target_rad, a quarter turn, else half. */
	uint8_t wall_behind;
	float round_target_rad;
};

enum obp_outcome {
	OBP_CONTINUE = 0,
	OBP_GAVE_UP,     /* searched longer than params.search_timeout_s */
	OBP_REPAIR_TRAIL /* reached OBP_TRAIL_LOST: switch to Guide Mode */
};

/* Start Push Mode in Search Object at time now_s. */
void obp_reset(struct obp_ctx *ctx, struct fw_rng *rng,
	       const struct fw_params *p, double now_s);

/* One tick: pick the event the percept implies, dispatch it, and write the
 * current state's action into cmd. */
enum obp_outcome obp_step(struct obp_ctx *ctx, struct fw_rng *rng,
			  const struct fw_params *p, const struct percept *pc,
			  struct fw_command *cmd);

#endif /* FW_OBP_H */
