/*
 * fake_hal.c - the test HAL (fake_hal.h).
 */
#include <math.h>
#include <string.h>

#include "fake_hal.h"

void fake_hal_init(struct hal *h)
{
	int i;

	memset(h, 0, sizeof(*h));
	for (i = 0; i < HAL_IR_COUNT; i++)
		h->ir[i] = 7; /* ambient: nothing near */
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		h->sonar_cm[i] = HAL_SONAR_NO_ECHO;
	h->frame.width_px = 128;
	h->frame.fov_rad = 1.04719755f /* 60 degrees */;
	h->tick_s = 0.05;
}

void fake_hal_clear_blobs(struct hal *h)
{
	memset(h->frame.blob_count, 0, sizeof(h->frame.blob_count));
	memset(h->frame.blobs, 0, sizeof(h->frame.blobs));
}

void fake_hal_add_blob(struct hal *h, enum hal_colour colour, uint16_t first_px,
		       uint16_t last_px)
{
	struct hal_blob *b;

	if (h->frame.blob_count[colour] >= HAL_CAMERA_MAX_BLOBS)
		return;
	b = &h->frame.blobs[colour][h->frame.blob_count[colour]++];
	b->first_px = first_px;
	b->last_px = last_px;
	b->width_px = (uint16_t)(last_px - first_px + 1);
	b->centroid_px = 0.5f * (float)(first_px + last_px);
}

void fake_hal_add_target(struct hal *h, enum hal_colour colour,
			 float bearing_rad, float diameter_m, float distance_m)
{
	float px_rad = h->frame.fov_rad / (float)h->frame.width_px;
	float centre = 0.5f * (float)(h->frame.width_px - 1) -
		       bearing_rad / px_rad;
	float half = atanf(0.5f * diameter_m / distance_m) / px_rad;
	float first = centre - half + 0.5f, last = centre + half - 0.5f;
	float max = (float)(h->frame.width_px - 1);

	if (last < first)
		last = first = centre;
	if (first < 0.0f)
		first = 0.0f;
	if (last > max)
		last = max;
	fake_hal_add_blob(h, colour, (uint16_t)lrintf(first),
			  (uint16_t)lrintf(last));
}

enum hal_status hal_ir_read(hal_t *hal, uint16_t out[HAL_IR_COUNT])
{
	if (hal->ir_status != HAL_OK) {
		memset(out, 0, sizeof(uint16_t) * HAL_IR_COUNT);
		return hal->ir_status;
	}
	memcpy(out, hal->ir, sizeof(hal->ir));
	return HAL_OK;
}

enum hal_status hal_sonar_read(hal_t *hal, int16_t out_cm[HAL_SONAR_COUNT])
{
	if (hal->sonar_status != HAL_OK) {
		memset(out_cm, 0, sizeof(int16_t) * HAL_SONAR_COUNT);
		return hal->sonar_status;
	}
	memcpy(out_cm, hal->sonar_cm, sizeof(hal->sonar_cm));
	return HAL_OK;
}

enum hal_status hal_camera_read(hal_t *hal, struct hal_camera_frame *out)
{
	if (hal->camera_status != HAL_OK) {
		memset(out, 0, sizeof(*out));
		return hal->camera_status;
	}
	*out = hal->frame;
	return HAL_OK;
}

enum hal_status hal_wheels_set(hal_t *hal, int16_t left, int16_t right)
{
	hal->left_pwm = left;
	hal->right_pwm = right;
	hal->wheel_calls++;
	return HAL_OK;
}

enum hal_status hal_shell_set(hal_t *hal, enum hal_shell colour)
{
	hal->shell = colour;
	hal->shell_calls++;
	return HAL_OK;
}

double hal_time_s(hal_t *hal)
{
	return hal->time_s;
}

double hal_tick_period_s(hal_t *hal)
{
	return hal->tick_s;
}
