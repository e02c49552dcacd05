/*
 * motion.h - the movement primitives every behaviour is built from.
 *
 * Each writes wheel commands into a struct fw_command and touches nothing
 * else; the Braitenberg network (thesis Table 4.1) is layered on top of
 * every primitive that drives forward so that nothing collides. C99.
 */
#ifndef FW_MOTION_H
#define FW_MOTION_H

#include <stdint.h>

#include "fw_params.h"
#include "perception.h"

/* The random walk's own memory (per robot). */
struct walk_ctx {
	double phase_end_s; /* when the current straight or turn ends */
	int8_t turn_dir;    /* +1 left, -1 right, 0 going straight */
	int8_t wall_side;   /* wall following: +1 left wall, -1 right, 0 off */
};

/*
 * Braitenberg obstacle avoidance: add the weighted IR activations to
 * the base wheel speeds (base_left, base_right) and clamp. Table 4.1's row
 * IRk maps to HAL sensor index (k mod 9) and Motor 1 drives the right wheel,
 * Motor 2 the left (docs/firmware.md): a wall on the left turns the robot
 * right ("coward").
 */
void motion_braitenberg(const struct fw_params *p, const struct percept *pc,
			int16_t base_left, int16_t base_right,
			struct fw_command *cmd);

/*
 * The explorers' random walk: long straight runs (walk_straight_*) down the
 * middle of corridors with Braitenberg avoidance, a random turn on the spot
 * (walk_turn_*) between runs, and a turn away as soon as the front sonar
 * sees a wall within walk_wall_m or a front IR reads contact — toward the
 * side with more room, with probability walk_room_bias.
 */
void motion_random_walk(struct walk_ctx *walk, struct fw_rng *rng,
			const struct fw_params *p, const struct percept *pc,
			struct fw_command *cmd);

/* Start the random walk afresh (a straight phase from now). */
void motion_walk_reset(struct walk_ctx *walk, struct fw_rng *rng,
		       const struct fw_params *p, double now_s);

/*
 * Follow the wall on walk->wall_side with the 90-degree sonar on that side,
 * params.follow_wall_m from it: in a single-track arena this walks the whole
 * track, where a random walk can take hours. Turns away on the spot when
 * the front sonar or IR finds a wall ahead, arcs toward the side when the
 * wall falls away (an opening or a corner), avoids obstacles throughout.
 */
void motion_wall_follow(struct walk_ctx *walk, const struct fw_params *p,
			const struct percept *pc, struct fw_command *cmd);

/*
 * Approaching the object, avoid obstacles only while it covers less than
 * this share of the view (ours): up close the IR sees the object itself,
 * and avoiding it would turn the robot away from what it approaches.
 */
#define MOTION_AVOID_BELOW_FRAC 0.3f

/* Drive at speed while turning toward bearing_rad (left positive),
 * avoiding obstacles when avoid is non-zero. */
void motion_steer(const struct fw_params *p, const struct percept *pc,
		  float bearing_rad, int16_t speed, int avoid,
		  struct fw_command *cmd);

/*
 * A bearing correction toward the middle of a corridor: positive (left)
 * when the left wall is farther than the right one, at most
 * params.corridor_centre_rad; 0 unless both side sonars see a wall within
 * params.corridor_sonar_max_m.
 */
float motion_corridor_correction(const struct fw_params *p,
				 const struct percept *pc);

/*
 * Which side a wall is near, for pushing: +1 left, -1 right, when that
 * side's 90-degree sonar echoes within params.push_wall_m and the other
 * side's does not; 0 when neither or both do, or push_wall_m is 0.
 */
int motion_near_wall_side(const struct fw_params *p, const struct percept *pc);

/* Something touches the robot's left (side > 0) or right (side < 0)
 * flank: its 43- or 77-degree IR at MOTION_TOUCH_ACTIVATION or more. */
int motion_side_touching(const struct percept *pc, int side);

/*
 * With params.face_first, a target cut off by the image's edge may be right
 * beside the robot: turn on the spot toward it and return 1 (the caller
 * drives no further this tick); otherwise return 0 and touch nothing.
 */
int motion_face_cut_off(const struct fw_params *p,
			const struct percept_target *t, struct fw_command *cmd);

/* The IR activation of a touch, about 2 cm (2000 counts). */
#define MOTION_TOUCH_ACTIVATION 0.8f

/* Turn on the spot: dir +1 left (counter-clockwise), -1 right. */
void motion_turn(int dir, int16_t pwm, struct fw_command *cmd);

void motion_stop(struct fw_command *cmd);

/* Both wheels back at pwm: straight backwards. */
void motion_reverse(int16_t pwm, struct fw_command *cmd);

#endif /* FW_MOTION_H */
