/*
 * fw_params.h - every tunable of the controller, in one struct.
 *
 * fw_params_default() gives the documented defaults; docs/firmware.md has
 * the table with each value's source (the thesis where it gives one, else
 * the Khepera III's geometry or our own tuning in the SIL). C99.
 */
#ifndef FW_PARAMS_H
#define FW_PARAMS_H

#include <stdint.h>

#include "hal.h"

/* Rows of the thesis's Table 4.1 (IR1..IR9) and its two motors. */
#define FW_BRAITENBERG_ROWS 9
enum fw_motor { FW_MOTOR_1 = 0, FW_MOTOR_2 = 1 };

struct fw_params {
	/* Motion (PWM units of hal.h, HAL_WHEEL_PWM_MAX = full speed) */
	int16_t cruise_pwm;    /* exploring and approaching */
	int16_t push_pwm;      /* pushing the object */
	int16_t turn_pwm;      /* each wheel, opposite signs, scanning turns */
	int16_t wait_turn_pwm; /* a guide's slow turn while it waits */
	float steer_pwm_per_rad; /* steering toward a bearing */
	float scan_duration_s;   /* one full turn on the spot at turn_pwm */

	/* Braitenberg obstacle avoidance (thesis Table 4.1) */
	float braitenberg_weights[FW_BRAITENBERG_ROWS][2];
	float braitenberg_pwm_per_weight; /* weight x activation -> PWM */
	uint16_t ir_floor;   /* counts at or below are "nothing there" */
	uint16_t ir_contact; /* front counts at or above: touching */

	/* Random walk */
	float walk_straight_min_s, walk_straight_max_s;
	float walk_turn_min_s, walk_turn_max_s;
	float walk_wall_m;     /* front sonar closer than this: turn away */
	float walk_room_bias;  /* chance of turning toward the roomier side */
	float follow_share;    /* chance an explorer walking back from the
				  object follows a wall instead */
	float follow_wall_m;   /* wall following: keep this far from it */
	float follow_lost_m;   /* side sonar beyond this: the wall fell away */
	float follow_turn_rad; /* bearing of the arc round a corner */
	float seek_follow_share; /* chance an explorer looking for the object
				    follows a wall (ours; 0 = the thesis's
				    random walk) */
	float follow_max_s;      /* wall following ends after this long, then
				    a random walk; 0 = never */
	/* Ours: an explorer that has wandered seek_follow_after_s without
	 * the object (0 = never) follows a wall for seek_follow_s (0 = until
	 * it sees the object), then wanders again. */
	float seek_follow_after_s;
	float seek_follow_s;
	uint8_t seek_follow_first; /* 1: only before it first saw the object */
	float trail_seek_m; /* ours: an explorer looking for the object walks
			       to a guide in view and on past it once
			       within this; 0 = guides are not sought */
	float trail_pass_s; /* ... then ignores guides this long */

	/* What the camera tells apart */
	float object_reached_frac; /* blue blob this share of the image */
	float home_diameter_m;     /* to estimate the distance to Home */
	float robot_diameter_m;    /* ... and to a guide */
	float object_diameter_m;   /* ... and to the object */

	/* OBP (Push Mode) */
	float push_check_s;         /* push this long, then check again */
	uint8_t goal_beside_hidden; /* 1: a goal in view only beside the
				       object's edge counts as hidden by it
				       (ours); 0: any of it seen counts */
	float check_backoff_s;      /* a pusher reverses this long before it
				  looks for the goal; 0 = at the object */
	float move_around_min_s, move_around_max_s;
	float move_around_bearing_rad; /* object kept this far off-centre */
	float move_around_backoff_s;   /* reverse this long first */
	uint8_t circle_to_goal;        /* 1: circle the object the way that puts
				   the goal seen last behind it (ours);
				   0: a random way (Chen et al.) */
	float move_around_max_frac;    /* turn away when the object is wider */
	float approach_timeout_s;      /* give up an approach after this */
	uint8_t face_first;     /* 1: an object cut off by the image's edge is
			       faced on the spot before it is approached */
	float target_lost_s;    /* a target out of view this long is lost */
	float search_turn_s;    /* a pusher that lost the object first turns
				   toward where it was this long; 0 = walks
				   at once */
	float search_timeout_s; /* a pusher that finds nothing this long
				     turns explorer (Guide Mode); 0 = never */

	/* Guide Mode */
	float guide_spacing_home_m;   /* stop this far from Home ... */
	float guide_spacing_m;        /* ... or from the previous guide */
	float guide_join_m;           /* object this close: join the pushers */
	float guide_at_object_m;      /* a guide seen beside the object (spans
				      within los_margin_px) and no farther
				      than it plus this is no goal: a live
				      one joins or leads on, one that died
				      stays; 0 = every guide is a goal */
	uint16_t los_margin_px;       /* a robot this close to the goal's span
				      stands in the line of sight */
	uint8_t abandon_on_any_robot; /* 1: thesis's strict rule (any robot
					 seen with the goal); 0: only one in
					 the line of sight and nearer */
	float explore_goal_timeout_s; /* then look for the object again;
					 0 = never (the thesis) */
	uint8_t join_when_goal_near;  /* 1: a goal first seen within its
					 spacing sends the explorer to push
					 (ours); 0: it approaches and may
					 stand as a guide (the thesis) */
	float join_near_m;            /* with join_when_goal_near: the goal
				      first seen this near (0: within its
				      spacing) sends the explorer to push */
	float corridor_centre_rad;    /* most a would-be guide veers toward the
				      middle between its side sonars */
	float corridor_sonar_max_m;   /* both sides this close: a corridor */
	float guide_wall_clearance_m; /* no guide stands with a side sonar
					 nearer than this */
	float door_stand_m;           /* ... except in the middle of a passage
				      this narrow (both 90-degree sonars
				      nearer): a doorway; 0 = never */
	float door_backout_s;         /* a would-be guide in a doorway's
				      middle backs out facing its goal
				      this long, then stands; 0 = never */
	float guide_centred_frac;     /* a guide stands only where the corridor
				      correction is below this share of
				      corridor_centre_rad */
	float guide_walk_s;           /* a would-be guide stands only after
				      approaching the goal this long, so not
				      in the corner it turned; 0 = at once */
	float lead_s;                 /* a guide the object reached walks on
				      toward its goal this long, then looks
				      back; joins once that goal is within
				      join_near_m; 0 = joins at once */
	uint8_t lead_max;             /* ... at most this many times, then
				      joins where the object reaches it;
				      0 = no limit */
	float guide_stall_s;          /* a guide that sees the object within
				      guide_stall_m come no nearer (by a
				      tenth) this long joins the pushers;
				      0 = waits for it */
	float guide_stall_m;

	/* Issue #10: each behaviour switched off by 0 (the thesis's
	 * controller); docs/firmware.md, "Crowds, resting and repair". */
	float rest_s;              /* a pusher that cannot help walks away
				     for rest_s..2 rest_s; 0 = never rests */
	uint8_t rest_crowd_robots; /* this many robots in front of the object
				     make an approach crowded */
	float rest_near_frac;      /* ... judged once the object is this wide */
	uint8_t rest_ahead_robots; /* a robot ahead, not yet touched, makes
				     a pusher rest only with this many
				     before the object; 0 or 1 = always */
	uint8_t rest_stand;        /* 1: a resting pusher stands where it
				     backed off to instead of walking */
	float trail_repair_s;      /* a pusher at the object that has seen no
				     goal for trail_repair_s..2x goes back to
				     Guide Mode; 0 = never */
	float guide_wait_max_s;    /* a guide that has not seen the object
				     this long explores again; 0 = never */
	float abandon_wait_s;      /* a would-be guide with a robot in its
				     line of sight stops and waits this long
				     for it to pass before abandoning; 0 =
				     abandon at once (thesis) */
	uint8_t abandon_max;       /* after this many abandons in a row a
				     would-be guide stands anyway; 0 = always
				     abandon (thesis) */
	float check_unsure_robot_m; /* a check turn that saw no goal but a
				     robot this near, on the far side from
				     the object, is inconclusive: the robot
				     may hide the goal; 0 = never */
	uint8_t check_unsure_max;   /* ... at most this many after coming
				     to the object, then push anyway */
	float push_goal_gain;       /* a pusher whose check saw the goal
				     beside the object aims this share of
				     the angle between them off the
				     object's centre, toward the goal: the
				     push turns the object to it; 0 = aim
				     at the centre (OBP) */
	float push_unseen_s;        /* a check turn that saw no goal, with
				     none seen this long, circles the object
				     to find one instead of pushing: a wall
				     may hide it; 0 = push (OBP) */
	uint8_t keep_goal;          /* 1: a circling pusher that sees the goal
				     slip behind the object approaches there
				     at once; 0 = circle the drawn time */
	float push_wall_m;          /* a pusher with a wall this near on one
				     side (90-degree sonar) ... */
	float push_wall_offset_rad; /* ... aims this far off the object's
				     centre toward it, so the push slides
				     the object off the wall; 0 = straight */
	/* Ours: a check turn that saw no goal, with none seen for this long
	 * (0 = push from here, OBP), first goes half round the object and
	 * pushes from its far side: the object goes back the way the robot
	 * came, which is most often toward Home (docs/firmware.md). */
	float blind_retrace_s;
	/* Ours: a check that saw no goal, with both 46-degree sonars
	 * echoing from 0.45 m to this far as it stopped backing off and
	 * nearer than a wall along its side (the 90-degree sonar) would
	 * echo, has a wall right behind the object: pushing would press it
	 * on. Go a quarter round the object first and push along the wall
	 * (0 = push, OBP). */
	float wall_behind_m;
};

/* The defaults documented in docs/firmware.md. */
struct fw_params fw_params_default(void);

/* Per-robot random numbers (xorshift32): no global state. */
struct fw_rng {
	uint32_t state;
};

void fw_rng_seed(struct fw_rng *rng, uint32_t seed);
uint32_t fw_rng_next(struct fw_rng *rng);
/* Uniform in [lo, hi). */
float fw_rng_range(struct fw_rng *rng, float lo, float hi);
/* +1 or -1 with equal chance, from one draw: the coin for a turn's side. */
int8_t fw_rng_sign(struct fw_rng *rng);

/* What one step asks of the robot. */
struct fw_command {
	int16_t left_pwm;
	int16_t right_pwm;
	enum hal_shell shell;
};

#endif /* FW_PARAMS_H */
