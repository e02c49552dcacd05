/*
 * korebot_hal.c - hal.h over the Khepera III's dsPIC, motor controllers,
 * USB camera and CLOCK_MONOTONIC.
 */
#define _POSIX_C_SOURCE 200112L

#include "korebot_hal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "blob.h"
#include "kb_i2c_dev.h"
#include "kb_sysfs.h"
#include "kh3_dspic.h"
#include "kh3_motor.h"

/* The LEDs on the robot that mirror the shell colour for a person nearby. */
#define KB_LED_GUIDE 0    /* on while orange */
#define KB_LED_ORDINARY 1 /* on while green */

struct hal {
	struct korebot_hal_config cfg;
	struct kb_transport bus;
	struct kb_line_camera camera;
	int have_camera;
	struct kb_clock clock;
	double units_per_mm_s;
	struct korebot_hal_stats stats;

	/* the dsPIC's IR time stamp and when we first saw its value */
	int have_ir_stamp;
	uint32_t ir_stamp;
	double ir_stamp_since_s;

	/* the camera's last good frame */
	struct blob_params blob;
	uint8_t *line;
	struct hal_camera_frame frame;
	int have_image;
	double last_image_s;
	double created_s;

	int shell_known;
	enum hal_shell shell;

	/* what korebot_hal_open() opened for us */
	struct kb_i2c_dev *own_i2c;
	struct kb_v4l2 *own_camera;
};

struct korebot_hal_config korebot_hal_config_default(void)
{
	struct korebot_hal_config c;

	c.tick_s = HAL_TICK_DEFAULT_S;
	c.ir_stale_s = 0.5;
	c.camera_stale_s = 1.0;
	c.sonar_mask = KH3_SONAR_MASK_ALL;
	c.max_speed_mm_s = 300.0;
	c.shell_green_path = NULL;
	c.shell_orange_path = NULL;
	return c;
}

double kb_monotonic_s(void *unused)
{
	struct timespec ts;

	(void)unused;
	if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
		return NAN;
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double now_s(const hal_t *hal)
{
	return hal->clock.now_s(hal->clock.ctx);
}

/* Zero set point on both wheels, as far as the bus allows. */
static void halt_wheels(hal_t *hal)
{
	if (kmot_write32(&hal->bus, KH3_MOTOR_LEFT_ADDR, KMOT_REG_SETPOINT, 0))
		hal->stats.io_errors++;
	if (kmot_write32(&hal->bus, KH3_MOTOR_RIGHT_ADDR, KMOT_REG_SETPOINT, 0))
		hal->stats.io_errors++;
}

/* A sensor read failed or was stale: count it, zero the output, stop. */
static enum hal_status refuse(hal_t *hal, void *out, size_t size,
			      enum hal_status st)
{
	if (st == HAL_ERR_STALE)
		hal->stats.stale_reads++;
	else
		hal->stats.io_errors++;
	memset(out, 0, size);
	halt_wheels(hal);
	return st;
}

enum hal_status hal_ir_read(hal_t *hal, uint16_t out[HAL_IR_COUNT])
{
	struct kh3_ir_reading r;
	enum hal_status st;
	double now;
	unsigned i;

	if (!hal || !out)
		return HAL_ERR_ARG;
	st = kh3_read_proximity(&hal->bus, &r);
	if (st != HAL_OK)
		return refuse(hal, out, HAL_IR_COUNT * sizeof(out[0]), st);

	now = now_s(hal);
	if (!hal->have_ir_stamp || r.timestamp != hal->ir_stamp) {
		hal->have_ir_stamp = 1;
		hal->ir_stamp = r.timestamp;
		hal->ir_stamp_since_s = now;
	} else if (!(now - hal->ir_stamp_since_s <= hal->cfg.ir_stale_s)) {
		/* the dsPIC stopped measuring (or our clock failed) */
		return refuse(hal, out, HAL_IR_COUNT * sizeof(out[0]),
			      HAL_ERR_STALE);
	}
	for (i = 0; i < HAL_IR_COUNT; i++)
		out[i] = r.value[i] > HAL_IR_MAX ? HAL_IR_MAX : r.value[i];
	return HAL_OK;
}

enum hal_status hal_sonar_read(hal_t *hal, int16_t out_cm[HAL_SONAR_COUNT])
{
	struct kh3_sonar_reading r;
	int16_t cm[HAL_SONAR_COUNT];
	enum hal_status st;
	unsigned i;

	if (!hal || !out_cm)
		return HAL_ERR_ARG;
	for (i = 0; i < HAL_SONAR_COUNT; i++) {
		cm[i] = HAL_SONAR_NO_ECHO;
		if (!(hal->cfg.sonar_mask & (1u << i)))
			continue;
		st = kh3_read_sonar(&hal->bus, i + 1, &r);
		if (st == HAL_OK && r.echo_count > 0 &&
		    r.echo[0].distance_cm > INT16_MAX)
			st = HAL_ERR_IO; /* no range of a 4 m sensor */
		if (st != HAL_OK)
			return refuse(hal, out_cm,
				      HAL_SONAR_COUNT * sizeof(out_cm[0]), st);
		if (r.echo_count > 0)
			cm[i] = (int16_t)r.echo[0].distance_cm;
	}
	memcpy(out_cm, cm, sizeof(cm));
	return HAL_OK;
}

enum hal_status hal_camera_read(hal_t *hal, struct hal_camera_frame *out)
{
	double now, since;
	int rc;

	if (!hal || !out)
		return HAL_ERR_ARG;
	if (!hal->have_camera) {
		memset(out, 0, sizeof(*out));
		return HAL_OK;
	}
	rc = hal->camera.grab(hal->camera.ctx, hal->line);
	if (rc < 0)
		return refuse(hal, out, sizeof(*out), HAL_ERR_IO);
	now = now_s(hal);
	if (rc > 0) {
		uint32_t seq = hal->frame.sequence + 1;

		if (blob_segment_line(&hal->blob, hal->line,
				      hal->camera.width_px, &hal->frame) < 0)
			return refuse(hal, out, sizeof(*out), HAL_ERR_IO);
		hal->frame.sequence = seq;
		hal->frame.fov_rad = hal->camera.fov_rad;
		hal->have_image = 1;
		hal->last_image_s = now;
	}
	since = hal->have_image ? hal->last_image_s : hal->created_s;
	if (!(now - since <= hal->cfg.camera_stale_s))
		return refuse(hal, out, sizeof(*out), HAL_ERR_STALE);
	/* before the first image: an empty frame (width 0), not an error */
	*out = hal->frame;
	return HAL_OK;
}

enum hal_status hal_wheels_set(hal_t *hal, int16_t left, int16_t right)
{
	int32_t l, r;
	enum hal_status st;

	if (!hal)
		return HAL_ERR_ARG;
	l = kh3_wheel_setpoint(left, hal->cfg.max_speed_mm_s,
			       hal->units_per_mm_s);
	r = kh3_wheel_setpoint(right, hal->cfg.max_speed_mm_s,
			       hal->units_per_mm_s);
	st = kmot_set_speed(&hal->bus, KH3_MOTOR_LEFT_ADDR, l);
	if (st == HAL_OK)
		st = kmot_set_speed(&hal->bus, KH3_MOTOR_RIGHT_ADDR, r);
	if (st != HAL_OK) {
		/* never leave one wheel driving alone */
		hal->stats.io_errors++;
		hal->stats.wheel_failures++;
		halt_wheels(hal);
		return st;
	}
	hal->stats.wheel_failures = 0;
	return HAL_OK;
}

/* Switch one optional shell light file; 0 if absent or written. */
static int shell_light(const char *path, int on)
{
	return path ? kb_sysfs_write_bool(path, on) : 0;
}

enum hal_status hal_shell_set(hal_t *hal, enum hal_shell colour)
{
	int orange;
	enum hal_status st;

	if (!hal || (colour != HAL_SHELL_GREEN && colour != HAL_SHELL_ORANGE))
		return HAL_ERR_ARG;
	/* the LEDs keep their state: spare the bus every tick */
	if (hal->shell_known && hal->shell == colour)
		return HAL_OK;
	hal->shell_known = 0;
	orange = colour == HAL_SHELL_ORANGE;
	st = kh3_set_led(&hal->bus, KB_LED_GUIDE, (uint8_t)orange);
	if (st == HAL_OK)
		st = kh3_set_led(&hal->bus, KB_LED_ORDINARY, (uint8_t)!orange);
	/* light the new colour only after the old one is off */
	if (st == HAL_OK && (shell_light(hal->cfg.shell_green_path, 0) ||
			     shell_light(hal->cfg.shell_orange_path, 0) ||
			     shell_light(orange ? hal->cfg.shell_orange_path :
						  hal->cfg.shell_green_path,
					 1)))
		st = HAL_ERR_IO;
	if (st != HAL_OK) {
		hal->stats.io_errors++;
		return st;
	}
	hal->shell_known = 1;
	hal->shell = colour;
	return HAL_OK;
}

double hal_time_s(hal_t *hal)
{
	if (!hal)
		return NAN;
	return now_s(hal);
}

double hal_tick_period_s(hal_t *hal)
{
	if (!hal)
		return HAL_TICK_DEFAULT_S;
	return hal->cfg.tick_s;
}

static int config_ok(const struct korebot_hal_config *c)
{
	return c->tick_s > 0.0 && c->ir_stale_s > 0.0 &&
	       c->camera_stale_s > 0.0 && c->max_speed_mm_s > 0.0 &&
	       (c->sonar_mask & ~KH3_SONAR_MASK_ALL) == 0;
}

hal_t *korebot_hal_create(const struct korebot_hal_config *cfg,
			  const struct kb_transport *bus,
			  const struct kb_line_camera *camera,
			  const struct kb_clock *clock, char *err, size_t len)
{
	struct kh3_revision rev;
	hal_t *hal;

	if (!cfg || !bus || !bus->transfer || !config_ok(cfg)) {
		snprintf(err, len, "korebot HAL: bad configuration");
		return NULL;
	}
	if (camera && (!camera->grab || camera->width_px == 0)) {
		snprintf(err, len, "korebot HAL: bad camera");
		return NULL;
	}
	hal = calloc(1, sizeof(*hal));
	if (!hal) {
		snprintf(err, len, "out of memory");
		return NULL;
	}
	hal->cfg = *cfg;
	hal->bus = *bus;
	hal->blob = blob_params_default();
	if (clock && clock->now_s) {
		hal->clock = *clock;
	} else {
		hal->clock.ctx = NULL;
		hal->clock.now_s = kb_monotonic_s;
	}
	if (camera) {
		hal->camera = *camera;
		hal->have_camera = 1;
		hal->line = calloc(camera->width_px, 3);
		if (!hal->line) {
			snprintf(err, len, "out of memory");
			goto fail;
		}
	}

	if (kh3_read_revision(&hal->bus, &rev) != HAL_OK) {
		snprintf(err, len, "dsPIC at 0x%02x does not answer 'B'",
			 KH3_DSPIC_ADDR);
		goto fail;
	}
	hal->stats.dspic_version = rev.version;
	hal->stats.dspic_revision = rev.revision;
	hal->units_per_mm_s = kh3_speed_units_per_mm_s(rev.version);

	if (kh3_configure(&hal->bus, KH3_CONFIG_SONAR_MASK, cfg->sonar_mask) !=
	    HAL_OK) {
		snprintf(err, len, "dsPIC refuses the sonar mask ('C')");
		goto fail;
	}
	if (kmot_init_speed(&hal->bus, KH3_MOTOR_LEFT_ADDR, 1) != HAL_OK ||
	    kmot_init_speed(&hal->bus, KH3_MOTOR_RIGHT_ADDR, 0) != HAL_OK) {
		snprintf(err, len,
			 "motor controllers at 0x%02x/0x%02x do not "
			 "answer",
			 KH3_MOTOR_LEFT_ADDR, KH3_MOTOR_RIGHT_ADDR);
		goto fail;
	}
	hal->created_s = now_s(hal);
	return hal;
fail:
	halt_wheels(hal);
	free(hal->line);
	free(hal);
	return NULL;
}

hal_t *korebot_hal_open(const struct korebot_hal_config *cfg,
			const char *i2c_path,
			const struct kb_v4l2_config *cam_cfg, char *err,
			size_t len)
{
	struct kb_i2c_dev *i2c;
	struct kb_v4l2 *v4l2 = NULL;
	struct kb_transport bus;
	struct kb_line_camera cam;
	hal_t *hal;

	if (!i2c_path) {
		snprintf(err, len, "no I2C bus given");
		return NULL;
	}
	i2c = malloc(sizeof(*i2c));
	if (!i2c) {
		snprintf(err, len, "out of memory");
		return NULL;
	}
	if (kb_i2c_dev_open(i2c, i2c_path, &bus) < 0) {
		snprintf(err, len, "%s: cannot open the I2C bus", i2c_path);
		free(i2c);
		return NULL;
	}
	if (cam_cfg) {
		v4l2 = kb_v4l2_open(cam_cfg, &cam, err, len);
		if (!v4l2)
			goto fail;
	}
	hal = korebot_hal_create(cfg, &bus, v4l2 ? &cam : NULL, NULL, err, len);
	if (!hal)
		goto fail;
	hal->own_i2c = i2c;
	hal->own_camera = v4l2;
	return hal;
fail:
	kb_v4l2_close(v4l2);
	kb_i2c_dev_close(i2c);
	free(i2c);
	return NULL;
}

enum hal_status korebot_hal_stop(hal_t *hal)
{
	enum hal_status l, r;

	if (!hal)
		return HAL_ERR_ARG;
	l = kmot_stop(&hal->bus, KH3_MOTOR_LEFT_ADDR);
	r = kmot_stop(&hal->bus, KH3_MOTOR_RIGHT_ADDR);
	if (l != HAL_OK || r != HAL_OK) {
		hal->stats.io_errors++;
		return HAL_ERR_IO;
	}
	return HAL_OK;
}

void korebot_hal_destroy(hal_t *hal)
{
	if (!hal)
		return;
	korebot_hal_stop(hal);
	kb_v4l2_close(hal->own_camera);
	if (hal->own_i2c) {
		kb_i2c_dev_close(hal->own_i2c);
		free(hal->own_i2c);
	}
	free(hal->line);
	free(hal);
}

void korebot_hal_get_stats(const hal_t *hal, struct korebot_hal_stats *out)
{
	if (!out)
		return;
	if (!hal) {
		memset(out, 0, sizeof(*out));
		return;
	}
	*out = hal->stats;
}

const struct kb_transport *korebot_hal_bus(const hal_t *hal)
{
	return hal ? &hal->bus : NULL;
}
