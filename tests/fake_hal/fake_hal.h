/*
 * fake_hal.h - a HAL for unit tests: the test sets what the robot senses
 * and reads back what the firmware commanded. One struct hal per robot.
 */
#ifndef FAKE_HAL_H
#define FAKE_HAL_H

#include "hal.h"

struct hal {
	/* What the robot senses (set by the test). */
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar_cm[HAL_SONAR_COUNT];
	struct hal_camera_frame frame;
	double time_s;
	double tick_s;
	/* Make the next reads fail with this status (HAL_OK: succeed). */
	enum hal_status ir_status, sonar_status, camera_status;
	/* What the firmware commanded (read by the test). */
	int16_t left_pwm, right_pwm;
	enum hal_shell shell;
	unsigned wheel_calls, shell_calls;
};

/* A robot in open space, no blobs, time 0, tick 0.05 s, 128 px, 60 deg. */
void fake_hal_init(struct hal *h);

/* Blob helpers: put a blob of colour covering [first, last] in the frame. */
void fake_hal_add_blob(struct hal *h, enum hal_colour colour, uint16_t first_px,
		       uint16_t last_px);
void fake_hal_clear_blobs(struct hal *h);

/* A blob centred at bearing_rad (left positive) with the angular width the
 * given diameter has at distance_m. */
void fake_hal_add_target(struct hal *h, enum hal_colour colour,
			 float bearing_rad, float diameter_m, float distance_m);

#endif /* FAKE_HAL_H */
