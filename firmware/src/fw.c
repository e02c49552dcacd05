/*
 * fw.c - fw_init/fw_step: one tick of sensing, deciding and acting (fw.h).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "fw.h"
#include "perception.h"

/* The current time, or the last good one if the clock misbehaves. */
static double sane_time(const struct fw *fw, double now_s)
{
	if (!isfinite(now_s) || now_s < fw->last_time_s)
		return fw->last_time_s;
	return now_s;
}

enum fw_status fw_init(struct fw *fw, const struct fw_params *params,
		       uint32_t seed, hal_t *hal)
{
	double now_s;

	if (fw == NULL || hal == NULL)
		return FW_ARG_ERROR;
	memset(fw, 0, sizeof(*fw));
	fw->params = params != NULL ? *params : fw_params_default();
	fw_rng_seed(&fw->rng, seed);
	now_s = hal_time_s(hal);
	fw->last_time_s = isfinite(now_s) ? now_s : 0.0;

	fsm_reset(&fw->mode.rec, MODE_CHECK_HOME_OBJECT, fw->last_time_s);
	obp_reset(&fw->obp, &fw->rng, &fw->params, fw->last_time_s);
	guide_reset(&fw->guide, &fw->rng, &fw->params, fw->last_time_s);
	/* fw->command is zeroed: wheels 0, shell HAL_SHELL_GREEN. */
	hal_shell_set(hal, HAL_SHELL_GREEN);
	return FW_OK;
}

/* The first 360-degree turn: what it saw decides the mode. */
static void check_home_object(struct fw *fw, const struct percept *pc)
{
	struct mode_ctx *m = &fw->mode;
	uint8_t event;

	m->seen_home |= pc->home.visible;
	m->seen_object |= pc->object.visible;
	/* The shell is still green from fw_init(). */
	motion_turn(1, fw->params.turn_pwm, &fw->command);

	if (!(m->seen_home && m->seen_object) &&
	    fsm_time_in_state(&m->rec, pc->now_s) <
		    (double)fw->params.scan_duration_s)
		return;
	if (m->seen_object)
		event = m->seen_home ? MODE_EV_SAW_BOTH :
				       MODE_EV_SAW_OBJECT_ONLY;
	else
		event = m->seen_home ? MODE_EV_SAW_HOME_ONLY :
				       MODE_EV_SAW_NEITHER;
	fsm_dispatch(&mode_table, &m->rec, event, pc->now_s);
	if (m->rec.state == MODE_PUSH)
		obp_reset(&fw->obp, &fw->rng, &fw->params, pc->now_s);
	else
		guide_reset(&fw->guide, &fw->rng, &fw->params, pc->now_s);
}

static void decide(struct fw *fw, const struct percept *pc)
{
	switch (fw->mode.rec.state) {
	case MODE_CHECK_HOME_OBJECT:
		check_home_object(fw, pc);
		break;
	case MODE_PUSH:
		switch (obp_step(&fw->obp, &fw->rng, &fw->params, pc,
				 &fw->command)) {
		case OBP_GAVE_UP:
			fsm_dispatch(&mode_table, &fw->mode.rec,
				     MODE_EV_SEARCH_GAVE_UP, pc->now_s);
			guide_reset(&fw->guide, &fw->rng, &fw->params,
				    pc->now_s);
			fw->guide.object_ever_seen = 1;
			break;
		case OBP_REPAIR_TRAIL:
			/* At the object already: Guide Mode from its check
			 * (thesis Fig. 3.3), which re-forms the trail. */
			fsm_dispatch(&mode_table, &fw->mode.rec,
				     MODE_EV_TRAIL_LOST, pc->now_s);
			guide_reset(&fw->guide, &fw->rng, &fw->params,
				    pc->now_s);
			guide_start_at_object(&fw->guide, pc->now_s);
			break;
		default:
			break;
		}
		break;
	case MODE_GUIDE:
		if (guide_step(&fw->guide, &fw->rng, &fw->params, pc,
			       &fw->command) == GUIDE_JOIN_PUSH) {
			fsm_dispatch(&mode_table, &fw->mode.rec,
				     MODE_EV_GUIDE_DONE, pc->now_s);
			/* Done's action already stopped and turned green. */
			obp_reset(&fw->obp, &fw->rng, &fw->params, pc->now_s);
		}
		break;
	default:
		motion_stop(&fw->command);
		break;
	}
}

enum fw_status fw_step(struct fw *fw, hal_t *hal)
{
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar_cm[HAL_SONAR_COUNT];
	struct hal_camera_frame frame;
	struct percept pc;
	double now_s;

	if (fw == NULL || hal == NULL)
		return FW_ARG_ERROR;
	if (hal_ir_read(hal, ir) != HAL_OK ||
	    hal_sonar_read(hal, sonar_cm) != HAL_OK ||
	    hal_camera_read(hal, &frame) != HAL_OK) {
		fw->sensor_faults++;
		motion_stop(&fw->command);
		hal_wheels_set(hal, 0, 0);
		return FW_SENSOR_FAULT;
	}

	now_s = sane_time(fw, hal_time_s(hal));
	fw->last_time_s = now_s;
	percept_update(&pc, &fw->params, ir, sonar_cm, &frame, now_s);
	decide(fw, &pc);
	fw->steps++;

	hal_wheels_set(hal, fw->command.left_pwm, fw->command.right_pwm);
	hal_shell_set(hal, fw->command.shell);
	return FW_OK;
}

const char *fw_state_name(const struct fw *fw)
{
	switch (fw->mode.rec.state) {
	case MODE_PUSH:
		return fsm_state_name(&obp_table, fw->obp.rec.state);
	case MODE_GUIDE:
		return fsm_state_name(&guide_table, fw->guide.rec.state);
	default:
		return fsm_state_name(&mode_table, fw->mode.rec.state);
	}
}

int fw_is_guide(const struct fw *fw)
{
	return fw->command.shell == HAL_SHELL_ORANGE;
}
