/*
 * korebot_hal.h - hal.h on the Khepera III with a KoreBot II.
 *
 * The HAL talks to the dsPIC (IR, sonar, LEDs) and the two motor
 * controllers over a struct kb_transport (Linux i2c-dev on the robot, a
 * test double in tests), takes its camera line from a struct
 * kb_line_camera (V4L2 on the robot) and its time from CLOCK_MONOTONIC.
 *
 * Safety: every failed or stale sensor read (HAL_ERR_IO, HAL_ERR_STALE)
 * also commands both wheels to zero before it returns, so the robot never
 * drives on old data even if its caller carries on. C99.
 */
#ifndef KOREBOT_HAL_H
#define KOREBOT_HAL_H

#include <stddef.h>
#include <stdint.h>

#include "hal.h"
#include "kb_camera.h"
#include "kb_transport.h"
#include "kb_v4l2.h"

struct korebot_hal_config {
	double tick_s;         /* what hal_tick_period_s() returns */
	double ir_stale_s;     /* IR time stamp frozen this long: stale */
	double camera_stale_s; /* no new camera image this long: stale */
	uint8_t sonar_mask;    /* bit i: sonar i+1 (hal.h order) is fired;
				   the others read HAL_SONAR_NO_ECHO */
	double max_speed_mm_s; /* wheel speed at HAL_WHEEL_PWM_MAX */
	const char *shell_green_path;  /* sysfs files switching the fitted */
	const char *shell_orange_path; /* shell lights, or NULL (kb_sysfs.h) */
};

/* tick 0.05 s, IR stale after 0.5 s, camera after 1 s, all five sonars,
 * 300 mm/s at full PWM, no shell light files. */
struct korebot_hal_config korebot_hal_config_default(void);

/* Where the HAL's time comes from; NULL in korebot_hal_create() means
 * CLOCK_MONOTONIC. Tests pass a fake one. */
struct kb_clock {
	void *ctx;
	double (*now_s)(void *ctx); /* seconds; non-finite on a fault */
};

/* Seconds of CLOCK_MONOTONIC, or NaN if it cannot be read. */
double kb_monotonic_s(void *unused);

/*
 * Make a HAL over bus, camera (NULL: no camera, hal_camera_read() then
 * returns empty frames) and clock (NULL: CLOCK_MONOTONIC). The structs are
 * copied; what their ctx point to is borrowed and must outlive the HAL.
 *
 * Brings the robot up: reads the dsPIC firmware revision ('B', which sets
 * the speed scale), sets the sonar mask ('C'), puts both motor controllers
 * into speed regulation at zero speed. Returns NULL with a message in err
 * (len bytes) if any of that fails; both wheels are then commanded to stop
 * as far as the bus allows.
 */
hal_t *korebot_hal_create(const struct korebot_hal_config *cfg,
			  const struct kb_transport *bus,
			  const struct kb_line_camera *camera,
			  const struct kb_clock *clock, char *err, size_t len);

/*
 * Open the real robot: the I2C bus at i2c_path (e.g. "/dev/i2c-0") and,
 * unless cam_cfg is NULL, the camera it names; then korebot_hal_create().
 * The HAL owns the bus and camera and closes them in korebot_hal_destroy().
 * Returns NULL with a message in err on failure.
 */
hal_t *korebot_hal_open(const struct korebot_hal_config *cfg,
			const char *i2c_path,
			const struct kb_v4l2_config *cam_cfg, char *err,
			size_t len);

/*
 * Leave the robot at rest: set point 0 and stop mode on both motor
 * controllers, trying both even if one fails. Returns HAL_OK if both
 * obeyed, else HAL_ERR_IO (or HAL_ERR_ARG for NULL).
 */
enum hal_status korebot_hal_stop(hal_t *hal);

/* korebot_hal_stop(), then free the HAL and close what it owns. NULL is a
 * no-op. */
void korebot_hal_destroy(hal_t *hal);

struct korebot_hal_stats {
	uint32_t io_errors;      /* failed transactions or replies */
	uint32_t stale_reads;    /* reads refused as stale */
	uint32_t wheel_failures; /* hal_wheels_set() failures in a row */
	uint16_t dspic_version;  /* from 'B' at start-up */
	uint16_t dspic_revision;
};

/* Counters for the main loop and for logs; *out zeroed for a NULL hal. */
void korebot_hal_get_stats(const hal_t *hal, struct korebot_hal_stats *out);

/* The HAL's transport, for bring-up tools (khepera_fw --probe). */
const struct kb_transport *korebot_hal_bus(const hal_t *hal);

#endif /* KOREBOT_HAL_H */
