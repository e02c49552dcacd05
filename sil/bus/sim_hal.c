/*
 * sim_hal.c - hal.h implemented for the simulator (see sim_hal.h).
 *
 * Reads never block: they return what the last sensor_bus_deliver() left.
 * Every value a robot can act on was decoded from an LCM message.
 */
#include <math.h>
#include <string.h>

#include "sim_hal.h"

void sim_hal_init(struct hal *hal, size_t robot, const struct sim_clock *clock,
		  const struct sim_actuators *act)
{
	memset(hal, 0, sizeof(*hal));
	hal->robot = robot;
	hal->clock = clock;
	hal->act = act;
	hal->blob_params = blob_params_default();
}

void sim_hal_set_faults(struct hal *hal, const struct sim_sensor_fault *faults,
			size_t count)
{
	hal->faults = count > 0 ? faults : NULL;
	hal->fault_count = count > 0 ? count : 0;
}

static bool fault_active(const struct sim_sensor_fault *f, double t)
{
	return f->from_s <= t && t < f->until_s;
}

/* 1 when a camera_dark fault is active now. */
static bool camera_dark(const struct hal *hal)
{
	size_t i;

	for (i = 0; i < hal->fault_count; i++)
		if (hal->faults[i].kind == SIM_FAULT_CAMERA_DARK &&
		    fault_active(&hal->faults[i], hal->clock->time_s))
			return true;
	return false;
}

/* Stuck IR channels and silent sonars, over the values just received. */
static void corrupt_ranges(struct hal *hal)
{
	size_t i;
	int k;

	for (i = 0; i < hal->fault_count; i++) {
		const struct sim_sensor_fault *f = &hal->faults[i];

		if (!fault_active(f, hal->clock->time_s))
			continue;
		if (f->kind == SIM_FAULT_IR_STUCK && f->channel >= 0 &&
		    f->channel < HAL_IR_COUNT)
			hal->ir[f->channel] = f->ir_value;
		if (f->kind != SIM_FAULT_SONAR_SILENT)
			continue;
		for (k = 0; k < HAL_SONAR_COUNT; k++)
			if (f->channel < 0 || f->channel == k)
				hal->sonar_cm[k] = HAL_SONAR_NO_ECHO;
	}
}

int sim_hal_receive(struct hal *hal, const struct sensor_sample *s)
{
	struct hal_camera_frame frame;

	/* Segment first so a failure leaves every part of the HAL as it was.
	 * A dark camera still delivers images, with nothing in them. */
	if (s->has_image) {
		memset(&frame, 0, sizeof(frame));
		if (!camera_dark(hal) &&
		    blob_segment_line(&hal->blob_params, s->rgb, s->width_px,
				      &frame) != 0)
			return -1;
		frame.sequence = s->image_sequence;
		frame.width_px = s->width_px;
		frame.fov_rad = s->fov_rad;
		hal->frame = frame;
	}
	memcpy(hal->ir, s->ir, sizeof(hal->ir));
	memcpy(hal->sonar_cm, s->sonar_cm, sizeof(hal->sonar_cm));
	corrupt_ranges(hal);
	hal->ir_fresh = true;
	hal->sonar_fresh = true;
	return 0;
}

enum hal_status hal_ir_read(hal_t *hal, uint16_t out[HAL_IR_COUNT])
{
	if (out == NULL)
		return HAL_ERR_ARG;
	memset(out, 0, HAL_IR_COUNT * sizeof(out[0]));
	if (hal == NULL)
		return HAL_ERR_ARG;
	if (!hal->ir_fresh)
		return HAL_ERR_STALE;
	memcpy(out, hal->ir, sizeof(hal->ir));
	hal->ir_fresh = false;
	return HAL_OK;
}

enum hal_status hal_sonar_read(hal_t *hal, int16_t out_cm[HAL_SONAR_COUNT])
{
	if (out_cm == NULL)
		return HAL_ERR_ARG;
	memset(out_cm, 0, HAL_SONAR_COUNT * sizeof(out_cm[0]));
	if (hal == NULL)
		return HAL_ERR_ARG;
	if (!hal->sonar_fresh)
		return HAL_ERR_STALE;
	memcpy(out_cm, hal->sonar_cm, sizeof(hal->sonar_cm));
	hal->sonar_fresh = false;
	return HAL_OK;
}

enum hal_status hal_camera_read(hal_t *hal, struct hal_camera_frame *out)
{
	if (out == NULL)
		return HAL_ERR_ARG;
	if (hal == NULL) {
		memset(out, 0, sizeof(*out));
		return HAL_ERR_ARG;
	}
	/* The same frame twice is not stale: the camera is slower than the
	 * firmware's tick and the sequence number tells the two apart. */
	*out = hal->frame;
	return HAL_OK;
}

static int16_t clamp_pwm(int16_t pwm)
{
	if (pwm > HAL_WHEEL_PWM_MAX)
		return HAL_WHEEL_PWM_MAX;
	if (pwm < -HAL_WHEEL_PWM_MAX)
		return -HAL_WHEEL_PWM_MAX;
	return pwm;
}

enum hal_status hal_wheels_set(hal_t *hal, int16_t left, int16_t right)
{
	if (hal == NULL)
		return HAL_ERR_ARG;
	if (hal->act->set_wheels != NULL)
		hal->act->set_wheels(hal->act->ctx, hal->robot, clamp_pwm(left),
				     clamp_pwm(right));
	return HAL_OK;
}

enum hal_status hal_shell_set(hal_t *hal, enum hal_shell colour)
{
	if (hal == NULL)
		return HAL_ERR_ARG;
	/* Anything but the two LED colours would paint a shell no camera
	 * model knows: refuse it rather than guess. */
	if (colour != HAL_SHELL_GREEN && colour != HAL_SHELL_ORANGE)
		return HAL_ERR_ARG;
	if (hal->act->set_shell != NULL)
		hal->act->set_shell(hal->act->ctx, hal->robot, colour);
	return HAL_OK;
}

double hal_time_s(hal_t *hal)
{
	if (hal == NULL)
		return NAN;
	return hal->clock->time_s;
}

double hal_tick_period_s(hal_t *hal)
{
	if (hal == NULL)
		return NAN;
	return hal->clock->tick_s;
}
