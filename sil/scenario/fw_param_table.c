/*
 * fw_param_table.c - the table and presets of fw_param_table.h. Keep the
 * ranges in step with docs/scenarios.md and the presets with
 * docs/firmware.md.
 */
#include "scenario/fw_param_table.h"

#include <string.h>

#define ROW(field, type, lo, hi, lo_open, unit) \
	{ \
#field, type, offsetof(struct fw_params, field), \
		{ \
			lo, hi, lo_open, 0, unit \
		} \
	}
#define PWM(field) ROW(field, FW_PARAM_INT16, 0, HAL_WHEEL_PWM_MAX, 0, "")
#define SECONDS(field, lo_open) \
	ROW(field, FW_PARAM_FLOAT, 0, 1e7, lo_open, " s")
#define METRES(field, lo_open) ROW(field, FW_PARAM_FLOAT, 0, 100, lo_open, " m")
#define SHARE(field, lo_open) ROW(field, FW_PARAM_FLOAT, 0, 1, lo_open, "")
#define RADIANS(field) \
	ROW(field, FW_PARAM_FLOAT, 0, 3.14159265358979, 0, " rad")
#define SWITCH(field) ROW(field, FW_PARAM_UINT8, 0, 1, 0, "")

const struct fw_param_desc fw_param_table[] = {
	PWM(cruise_pwm),
	PWM(push_pwm),
	PWM(turn_pwm),
	PWM(wait_turn_pwm),
	ROW(steer_pwm_per_rad, FW_PARAM_FLOAT, 0, 1e5, 0, " PWM/rad"),
	SECONDS(scan_duration_s, 1),
	ROW(braitenberg_weights, FW_PARAM_WEIGHTS, -1e7, 1e7, 0, ""),
	ROW(braitenberg_pwm_per_weight, FW_PARAM_FLOAT, 0, 10, 0, ""),
	ROW(ir_floor, FW_PARAM_UINT16, 0, 4095, 0, " counts"),
	ROW(ir_contact, FW_PARAM_UINT16, 1, 4095, 0, " counts"),
	SECONDS(walk_straight_min_s, 0),
	SECONDS(walk_straight_max_s, 0),
	SECONDS(walk_turn_min_s, 0),
	SECONDS(walk_turn_max_s, 0),
	METRES(walk_wall_m, 0),
	SHARE(walk_room_bias, 0),
	SHARE(follow_share, 0),
	METRES(follow_wall_m, 0),
	METRES(follow_lost_m, 0),
	RADIANS(follow_turn_rad),
	SHARE(seek_follow_share, 0),
	SECONDS(follow_max_s, 0),
	SECONDS(seek_follow_after_s, 0),
	SECONDS(seek_follow_s, 0),
	SWITCH(seek_follow_first),
	METRES(trail_seek_m, 0),
	SECONDS(trail_pass_s, 0),
	SHARE(object_reached_frac, 1),
	METRES(home_diameter_m, 1),
	METRES(robot_diameter_m, 1),
	METRES(object_diameter_m, 1),
	SECONDS(push_check_s, 1),
	SWITCH(goal_beside_hidden),
	SECONDS(check_backoff_s, 0),
	SECONDS(move_around_min_s, 0),
	SECONDS(move_around_max_s, 0),
	RADIANS(move_around_bearing_rad),
	SECONDS(move_around_backoff_s, 0),
	SWITCH(circle_to_goal),
	SHARE(move_around_max_frac, 1),
	SECONDS(approach_timeout_s, 1),
	SWITCH(face_first),
	SECONDS(target_lost_s, 1),
	SECONDS(search_timeout_s, 0),
	SECONDS(search_turn_s, 0),
	METRES(guide_spacing_home_m, 1),
	METRES(guide_spacing_m, 1),
	METRES(guide_join_m, 0),
	METRES(guide_at_object_m, 0),
	ROW(los_margin_px, FW_PARAM_UINT16, 0, 4096, 0, " px"),
	SWITCH(abandon_on_any_robot),
	SECONDS(explore_goal_timeout_s, 0),
	SWITCH(join_when_goal_near),
	METRES(join_near_m, 0),
	RADIANS(corridor_centre_rad),
	METRES(corridor_sonar_max_m, 0),
	METRES(guide_wall_clearance_m, 0),
	METRES(door_stand_m, 0),
	SECONDS(door_backout_s, 0),
	ROW(guide_centred_frac, FW_PARAM_FLOAT, 0, 100, 0, ""),
	SECONDS(guide_walk_s, 0),
	SECONDS(lead_s, 0),
	ROW(lead_max, FW_PARAM_UINT8, 0, 255, 0, " times"),
	SECONDS(guide_stall_s, 0),
	METRES(guide_stall_m, 0),
	SECONDS(rest_s, 0),
	ROW(rest_crowd_robots, FW_PARAM_UINT8, 0, 255, 0, " robots"),
	SHARE(rest_near_frac, 0),
	ROW(rest_ahead_robots, FW_PARAM_UINT8, 0, 255, 0, " robots"),
	SWITCH(rest_stand),
	SECONDS(trail_repair_s, 0),
	SECONDS(guide_wait_max_s, 0),
	ROW(abandon_max, FW_PARAM_UINT8, 0, 255, 0, ""),
	SECONDS(abandon_wait_s, 0),
	SWITCH(keep_goal),
	METRES(check_unsure_robot_m, 0),
	ROW(check_unsure_max, FW_PARAM_UINT8, 0, 255, 0, " checks"),
	SECONDS(push_unseen_s, 0),
	ROW(push_goal_gain, FW_PARAM_FLOAT, 0, 2, 0, ""),
	METRES(push_wall_m, 0),
	RADIANS(push_wall_offset_rad),
	SECONDS(blind_retrace_s, 0),
	METRES(wall_behind_m, 0),
};

const size_t fw_param_count = sizeof(fw_param_table) /
			      sizeof(fw_param_table[0]);

/* The table must fit the masks sized FW_PARAM_MAX. */
typedef char fw_param_table_fits
	[(sizeof(fw_param_table) / sizeof(fw_param_table[0]) <= FW_PARAM_MAX) ?
		 1 :
		 -1];

const struct fw_param_desc *fw_param_find(const char *name)
{
	size_t i;

	for (i = 0; i < fw_param_count; i++)
		if (!strcmp(fw_param_table[i].name, name))
			return &fw_param_table[i];
	return NULL;
}

size_t fw_param_elements(const struct fw_param_desc *d)
{
	return d->type == FW_PARAM_WEIGHTS ? FW_PARAM_WEIGHT_COUNT : 1;
}

static size_t field_size(const struct fw_param_desc *d)
{
	switch (d->type) {
	case FW_PARAM_INT16:
		return sizeof(int16_t);
	case FW_PARAM_UINT16:
		return sizeof(uint16_t);
	case FW_PARAM_UINT8:
		return sizeof(uint8_t);
	case FW_PARAM_FLOAT:
		return sizeof(float);
	default:
		return sizeof(float) * FW_PARAM_WEIGHT_COUNT;
	}
}

double fw_param_get(const struct fw_params *p, const struct fw_param_desc *d,
		    size_t i)
{
	const unsigned char *at = (const unsigned char *)p + d->offset;
	int16_t s16;
	uint16_t u16;
	uint8_t u8;
	float f;

	switch (d->type) {
	case FW_PARAM_INT16:
		memcpy(&s16, at, sizeof(s16));
		return s16;
	case FW_PARAM_UINT16:
		memcpy(&u16, at, sizeof(u16));
		return u16;
	case FW_PARAM_UINT8:
		memcpy(&u8, at, sizeof(u8));
		return u8;
	case FW_PARAM_FLOAT:
		memcpy(&f, at, sizeof(f));
		return f;
	default:
		memcpy(&f, at + i * sizeof(float), sizeof(f));
		return f;
	}
}

void fw_param_put(struct fw_params *p, const struct fw_param_desc *d, size_t i,
		  double v)
{
	unsigned char *at = (unsigned char *)p + d->offset;
	int16_t s16;
	uint16_t u16;
	uint8_t u8;
	float f;

	/* Convert only to the field's own type: v is in its range. */
	switch (d->type) {
	case FW_PARAM_INT16:
		s16 = (int16_t)v;
		memcpy(at, &s16, sizeof(s16));
		break;
	case FW_PARAM_UINT16:
		u16 = (uint16_t)v;
		memcpy(at, &u16, sizeof(u16));
		break;
	case FW_PARAM_UINT8:
		u8 = (uint8_t)v;
		memcpy(at, &u8, sizeof(u8));
		break;
	case FW_PARAM_FLOAT:
		f = (float)v;
		memcpy(at, &f, sizeof(f));
		break;
	default:
		f = (float)v;
		memcpy(at + i * sizeof(float), &f, sizeof(f));
		break;
	}
}

void fw_param_copy(struct fw_params *to, const struct fw_params *from,
		   const struct fw_param_desc *d)
{
	memcpy((unsigned char *)to + d->offset,
	       (const unsigned char *)from + d->offset, field_size(d));
}

const char *const fw_param_preset_names[] = { "default", "thesis", NULL };

/*
 * The thesis's controller (chapter 3, docs/firmware.md "The thesis
 * preset"): our additions switched off, our tuning kept where the thesis
 * gives no number.
 */
static struct fw_params thesis_params(void)
{
	struct fw_params p = fw_params_default();

	p.abandon_on_any_robot = 1;      /* any robot seen with the goal */
	p.corridor_centre_rad = 0.0f;    /* no corridor centring */
	p.follow_share = 0.0f;           /* no wall following */
	p.walk_room_bias = 0.0f;         /* turns at walls are random */
	p.search_timeout_s = 0.0f;       /* pushers never turn explorers */
	p.explore_goal_timeout_s = 0.0f; /* explorers never give up */
	p.join_when_goal_near = 0;       /* a near goal is approached */
	p.guide_wall_clearance_m = 0.0f; /* guides stand anywhere */
	/* Issue #10's additions, off (docs/firmware.md). */
	p.goal_beside_hidden = 0;      /* any of the goal seen counts */
	p.check_backoff_s = 0.0f;      /* look for the goal at the object */
	p.circle_to_goal = 0;          /* circle either way */
	p.face_first = 0;              /* approach at once */
	p.search_turn_s = 0.0f;        /* walk off at once */
	p.join_near_m = 0.0f;          /* (join_when_goal_near is off) */
	p.abandon_wait_s = 0.0f;       /* abandon at once */
	p.keep_goal = 0;               /* circle the drawn time */
	p.check_unsure_robot_m = 0.0f; /* a turn without the goal is final */
	p.lead_s = 0.0f;               /* a guide joins where reached */
	p.rest_s = 0.0f;               /* never rest (thesis: future work) */
	p.guide_stall_s = 0.0f;        /* a guide waits for the object */
	return p;
}

int fw_param_preset(const char *name, struct fw_params *out)
{
	if (!name)
		return -1;
	if (!strcmp(name, "default")) {
		*out = fw_params_default();
		return 0;
	}
	if (!strcmp(name, "thesis")) {
		*out = thesis_params();
		return 0;
	}
	return -1;
}
