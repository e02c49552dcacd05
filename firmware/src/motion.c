/*
 * motion.c - movement primitives (motion.h).
 */
#include <math.h>

#include "motion.h"

/* A sonar with no echo counts as a wall this far (hal.h: about the
 * sensor's 4 m range), so a side without echo is the roomier one. */
#define NO_ECHO_AS_M 4.0f

/* Wall following steers by the distance error, capped at this bearing
 * (ours): far from the wall it closes in at a steady angle. */
#define WALL_ERROR_MAX_RAD 0.5f

/* Table 4.1's row IRk is HAL sensor (k mod 9): IR1 left 90, IR2 left 45,
 * IR3 front-left, IR4 front-right, IR5 right 45, IR6 right 90, IR7
 * back-right, IR8 back, IR9 back-left. */
static const uint8_t table_row_sensor[FW_BRAITENBERG_ROWS] = {
	HAL_IR_LEFT_90,     HAL_IR_LEFT_45,  HAL_IR_FRONT_LEFT,
	HAL_IR_FRONT_RIGHT, HAL_IR_RIGHT_45, HAL_IR_RIGHT_90,
	HAL_IR_BACK_RIGHT,  HAL_IR_BACK,     HAL_IR_BACK_LEFT
};

static int16_t clamp_pwm(float v)
{
	if (isnan(v)) /* a broken input must not move the robot */
		return 0;
	if (v > HAL_WHEEL_PWM_MAX)
		return HAL_WHEEL_PWM_MAX;
	if (v < -HAL_WHEEL_PWM_MAX)
		return -HAL_WHEEL_PWM_MAX;
	return (int16_t)v;
}

void motion_braitenberg(const struct fw_params *p, const struct percept *pc,
			int16_t base_left, int16_t base_right,
			struct fw_command *cmd)
{
	float left = (float)base_left, right = (float)base_right;
	int k;

	for (k = 0; k < FW_BRAITENBERG_ROWS; k++) {
		float a = pc->ir[table_row_sensor[k]] *
			  p->braitenberg_pwm_per_weight;

		/* Motor 1 is the right wheel, Motor 2 the left: "coward". */
		right += a * p->braitenberg_weights[k][FW_MOTOR_1];
		left += a * p->braitenberg_weights[k][FW_MOTOR_2];
	}
	cmd->left_pwm = clamp_pwm(left);
	cmd->right_pwm = clamp_pwm(right);
}

void motion_walk_reset(struct walk_ctx *walk, struct fw_rng *rng,
		       const struct fw_params *p, double now_s)
{
	walk->turn_dir = 0;
	walk->phase_end_s = now_s +
			    (double)fw_rng_range(rng, p->walk_straight_min_s,
						 p->walk_straight_max_s);
}

/* Which way to turn away from what blocks the way ahead. */
static int8_t escape_direction(struct fw_rng *rng, const struct fw_params *p,
			       const struct percept *pc)
{
	float l = pc->sonar_left_m < 0.0f ? NO_ECHO_AS_M : pc->sonar_left_m;
	float r = pc->sonar_right_m < 0.0f ? NO_ECHO_AS_M : pc->sonar_right_m;
	float fl = pc->ir[HAL_IR_FRONT_LEFT], fr = pc->ir[HAL_IR_FRONT_RIGHT];

	if (pc->front_contact && fl != fr)
		return fl > fr ? -1 : 1;
	/* Mostly toward the side with more room, sometimes the other. */
	if (l != r && fw_rng_range(rng, 0.0f, 1.0f) < p->walk_room_bias)
		return l > r ? 1 : -1;
	return fw_rng_sign(rng);
}

void motion_random_walk(struct walk_ctx *walk, struct fw_rng *rng,
			const struct fw_params *p, const struct percept *pc,
			struct fw_command *cmd)
{
	int blocked = pc->front_contact || (pc->sonar_front_m >= 0.0f &&
					    pc->sonar_front_m < p->walk_wall_m);

	/* NaN-safe: a phase ends only when now has really passed it. */
	if (walk->turn_dir != 0 && pc->now_s >= walk->phase_end_s)
		motion_walk_reset(walk, rng, p, pc->now_s);
	if (walk->turn_dir == 0 &&
	    (blocked || pc->now_s >= walk->phase_end_s)) {
		walk->turn_dir = blocked ? escape_direction(rng, p, pc) :
					   fw_rng_sign(rng);
		walk->phase_end_s =
			pc->now_s +
			(double)fw_rng_range(rng, p->walk_turn_min_s,
					     p->walk_turn_max_s);
	}
	if (walk->turn_dir != 0) {
		motion_turn(walk->turn_dir, p->turn_pwm, cmd);
		return;
	}
	/* Long straight runs down the middle of corridors: far more ground
	 * covered than a drunkard's walk, with no map. */
	motion_steer(p, pc, motion_corridor_correction(p, pc), p->cruise_pwm, 1,
		     cmd);
}

void motion_wall_follow(struct walk_ctx *walk, const struct fw_params *p,
			const struct percept *pc, struct fw_command *cmd)
{
	int side = walk->wall_side >= 0 ? 1 : -1;
	float d = side > 0 ? pc->sonar_left_m : pc->sonar_right_m;
	float err;

	if (pc->front_contact ||
	    (pc->sonar_front_m >= 0.0f && pc->sonar_front_m < p->walk_wall_m)) {
		motion_turn(-side, p->turn_pwm, cmd);
		return;
	}
	if (d < 0.0f || d > p->follow_lost_m) {
		/* The wall fell away: round the corner toward it. */
		motion_steer(p, pc, (float)side * p->follow_turn_rad,
			     (int16_t)(p->cruise_pwm / 2), 1, cmd);
		return;
	}
	err = d - p->follow_wall_m;
	if (err > WALL_ERROR_MAX_RAD)
		err = WALL_ERROR_MAX_RAD;
	if (err < -WALL_ERROR_MAX_RAD)
		err = -WALL_ERROR_MAX_RAD;
	motion_steer(p, pc, (float)side * err, p->cruise_pwm, 1, cmd);
}

void motion_steer(const struct fw_params *p, const struct percept *pc,
		  float bearing_rad, int16_t speed, int avoid,
		  struct fw_command *cmd)
{
	float turn = p->steer_pwm_per_rad * bearing_rad;
	float left = (float)speed - turn, right = (float)speed + turn;

	if (!(turn == turn)) { /* NaN bearing: go straight */
		left = right = (float)speed;
	}
	if (avoid) {
		motion_braitenberg(p, pc, clamp_pwm(left), clamp_pwm(right),
				   cmd);
		return;
	}
	cmd->left_pwm = clamp_pwm(left);
	cmd->right_pwm = clamp_pwm(right);
}

float motion_corridor_correction(const struct fw_params *p,
				 const struct percept *pc)
{
	float l = pc->sonar_left_m, r = pc->sonar_right_m;

	if (l < 0.0f || r < 0.0f || l > p->corridor_sonar_max_m ||
	    r > p->corridor_sonar_max_m || l + r <= 0.0f)
		return 0.0f;
	return p->corridor_centre_rad * (l - r) / (l + r);
}

static int echo_within(float m, float limit_m)
{
	return m >= 0.0f && m < limit_m;
}

int motion_near_wall_side(const struct fw_params *p, const struct percept *pc)
{
	int left = echo_within(pc->sonar_left_m, p->push_wall_m);
	int right = echo_within(pc->sonar_right_m, p->push_wall_m);

	if (left == right)
		return 0;
	return left ? 1 : -1;
}

int motion_side_touching(const struct percept *pc, int side)
{
	int a = side > 0 ? HAL_IR_LEFT_45 : HAL_IR_RIGHT_45;
	int b = side > 0 ? HAL_IR_LEFT_90 : HAL_IR_RIGHT_90;

	return pc->ir[a] >= MOTION_TOUCH_ACTIVATION ||
	       pc->ir[b] >= MOTION_TOUCH_ACTIVATION;
}

int motion_face_cut_off(const struct fw_params *p,
			const struct percept_target *t, struct fw_command *cmd)
{
	if (!p->face_first || !t->visible || !t->at_edge)
		return 0;
	motion_turn(t->bearing_rad >= 0.0f ? 1 : -1, p->turn_pwm, cmd);
	return 1;
}

void motion_turn(int dir, int16_t pwm, struct fw_command *cmd)
{
	int16_t v = dir >= 0 ? pwm : (int16_t)-pwm;

	/* Counter-clockwise (left) turn: left wheel back, right forward. */
	cmd->left_pwm = (int16_t)-v;
	cmd->right_pwm = v;
}

void motion_stop(struct fw_command *cmd)
{
	cmd->left_pwm = 0;
	cmd->right_pwm = 0;
}

void motion_reverse(int16_t pwm, struct fw_command *cmd)
{
	cmd->left_pwm = (int16_t)-pwm;
	cmd->right_pwm = (int16_t)-pwm;
}
