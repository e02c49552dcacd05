/*
 * test_korebot_hal.c - hal.h on the robot, over the dsPIC and motor double:
 * bring-up, sensor mapping, and that every failed or stale read stops the
 * wheels.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_kh3.h"
#include "kh3_motor.h"
#include "korebot_hal.h"

#define W 32

struct fake_clock {
	double t;
};

struct fake_cam {
	int next_rc; /* what the next grab returns; reset to 0 after it */
	int grabs;
	uint8_t line[W * 3];
};

struct fix {
	struct fake_kh3 fake;
	struct kb_transport bus;
	struct fake_clock clock;
	struct kb_clock kclock;
	struct fake_cam cam;
	struct kb_line_camera kcam;
	struct korebot_hal_config cfg;
	hal_t *hal;
	char err[128];
};

static double clock_now(void *ctx)
{
	return ((struct fake_clock *)ctx)->t;
}

static int cam_grab(void *ctx, uint8_t *rgb)
{
	struct fake_cam *c = ctx;
	int rc = c->next_rc;

	c->grabs++;
	c->next_rc = 0;
	if (rc > 0)
		memcpy(rgb, c->line, sizeof(c->line));
	return rc;
}

static void paint(struct fake_cam *c, int first, int last, uint8_t r, uint8_t g,
		  uint8_t b)
{
	int x;

	for (x = first; x <= last; x++) {
		c->line[3 * x] = r;
		c->line[3 * x + 1] = g;
		c->line[3 * x + 2] = b;
	}
}

/* Everything but the HAL, which each test makes (or the setup does). */
static struct fix *fixture(void)
{
	struct fix *x = calloc(1, sizeof(*x));

	if (!x)
		return NULL;
	fake_kh3_init(&x->fake);
	x->bus = fake_kh3_transport(&x->fake);
	x->kclock.ctx = &x->clock;
	x->kclock.now_s = clock_now;
	x->clock.t = 100.0;
	paint(&x->cam, 0, W - 1, 128, 128, 128);
	x->kcam.ctx = &x->cam;
	x->kcam.width_px = W;
	x->kcam.fov_rad = 1.0f;
	x->kcam.grab = cam_grab;
	x->cfg = korebot_hal_config_default();
	return x;
}

static int setup(void **state)
{
	struct fix *x = fixture();

	if (!x)
		return -1;
	x->hal = korebot_hal_create(&x->cfg, &x->bus, &x->kcam, &x->kclock,
				    x->err, sizeof(x->err));
	if (!x->hal) {
		free(x);
		return -1;
	}
	x->fake.log_len = 0;
	*state = x;
	return 0;
}

static int setup_bare(void **state)
{
	*state = fixture();
	return *state ? 0 : -1;
}

static int teardown(void **state)
{
	struct fix *x = *state;

	korebot_hal_destroy(x->hal);
	free(x);
	return 0;
}

/* Drive both wheels, so a later stop is visible. */
static void drive(struct fix *x)
{
	x->fake.regs[0][KMOT_REG_MODE] = KMOT_MODE_NORMAL;
	x->fake.regs[1][KMOT_REG_MODE] = KMOT_MODE_NORMAL;
	assert_int_equal(hal_wheels_set(x->hal, 600, 600), HAL_OK);
	assert_int_not_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_not_equal(fake_kh3_setpoint(&x->fake, 0x2a), 0);
}

static void assert_wheels_stopped(const struct fix *x)
{
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x2a), 0);
}

static void create_brings_the_robot_up(void **state)
{
	struct fix *x = *state;
	const uint8_t b[2] = { 0x02, 'B' };
	const uint8_t c[5] = { 0x05, 'C', 0, 0, 0x1f };
	struct korebot_hal_stats st;

	x->hal = korebot_hal_create(&x->cfg, &x->bus, &x->kcam, &x->kclock,
				    x->err, sizeof(x->err));
	assert_non_null(x->hal);
	/* 'B' first, then the sonar mask, then the motors */
	assert_int_equal(x->fake.log[0].tx_len, 2);
	assert_memory_equal(x->fake.log[0].tx, b, 2);
	assert_int_equal(x->fake.log[3].tx_len, 5);
	assert_memory_equal(x->fake.log[3].tx, c, 5);
	assert_int_equal(x->fake.log[6].addr, 0x29);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_MODE),
			 KMOT_MODE_NORMAL);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_MODE),
			 KMOT_MODE_NORMAL);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_SW_OPTIONS) &
				 KMOT_SW_INVERT_DIRECTION,
			 KMOT_SW_INVERT_DIRECTION);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_SW_OPTIONS) &
				 KMOT_SW_INVERT_DIRECTION,
			 0);
	assert_wheels_stopped(x);
	korebot_hal_get_stats(x->hal, &st);
	assert_int_equal(st.dspic_version, 3);
	assert_int_equal(st.dspic_revision, 7);
	assert_true(hal_tick_period_s(x->hal) == 0.05);
	assert_true(hal_time_s(x->hal) == 100.0);
}

static void create_fails_without_dspic_or_motors(void **state)
{
	struct fix *x = *state;
	struct korebot_hal_config bad = x->cfg;

	x->fake.fail_addr = 0x31;
	x->fake.regs[0][KMOT_REG_SETPOINT] = 9;
	assert_null(korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock,
				       x->err, sizeof(x->err)));
	assert_non_null(strstr(x->err, "dsPIC"));
	/* it still tried to stop the wheels */
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);

	x->fake.fail_addr = 0x2a;
	assert_null(korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock,
				       x->err, sizeof(x->err)));
	assert_non_null(strstr(x->err, "motor"));

	x->fake.fail_addr = -1;
	bad.tick_s = 0.0;
	assert_null(korebot_hal_create(&bad, &x->bus, NULL, &x->kclock, x->err,
				       sizeof(x->err)));
	bad = x->cfg;
	bad.sonar_mask = 0x20;
	assert_null(korebot_hal_create(&bad, &x->bus, NULL, &x->kclock, x->err,
				       sizeof(x->err)));
}

static void ir_maps_the_nine_and_clamps(void **state)
{
	struct fix *x = *state;
	uint16_t v[11] = { 5000, 11, 22, 33, 44, 55, 66, 77, 88, 900, 901 };
	uint16_t out[HAL_IR_COUNT];

	fake_kh3_ir(&x->fake, 'N', v, 10);
	assert_int_equal(hal_ir_read(x->hal, out), HAL_OK);
	assert_int_equal(out[HAL_IR_BACK_LEFT], HAL_IR_MAX);
	assert_int_equal(out[HAL_IR_LEFT_90], 11);
	assert_int_equal(out[HAL_IR_FRONT_LEFT], 33);
	assert_int_equal(out[HAL_IR_FRONT_RIGHT], 44);
	assert_int_equal(out[HAL_IR_BACK], 88);
}

static void failed_ir_read_stops_the_wheels(void **state)
{
	struct fix *x = *state;
	uint16_t out[HAL_IR_COUNT];
	struct korebot_hal_stats st;
	unsigned i;

	drive(x);
	memset(out, 0xff, sizeof(out));
	fake_kh3_fail_next(&x->fake, 1);
	assert_int_equal(hal_ir_read(x->hal, out), HAL_ERR_IO);
	for (i = 0; i < HAL_IR_COUNT; i++)
		assert_int_equal(out[i], 0);
	assert_wheels_stopped(x);
	korebot_hal_get_stats(x->hal, &st);
	assert_int_equal(st.io_errors, 1);
}

static void garbled_ir_reply_stops_the_wheels(void **state)
{
	struct fix *x = *state;
	uint8_t body[27];
	uint16_t out[HAL_IR_COUNT];

	memset(body, 0x22, sizeof(body));
	body[0] = 'q';
	fake_kh3_reply(&x->fake, 'N', sizeof(body), body, sizeof(body));
	drive(x);
	assert_int_equal(hal_ir_read(x->hal, out), HAL_ERR_IO);
	assert_wheels_stopped(x);
}

static void frozen_ir_time_stamp_is_stale(void **state)
{
	struct fix *x = *state;
	uint16_t v[11] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 };
	uint16_t out[HAL_IR_COUNT];
	struct korebot_hal_stats st;

	fake_kh3_ir(&x->fake, 'N', v, 500);
	assert_int_equal(hal_ir_read(x->hal, out), HAL_OK);
	/* the same measure again within ir_stale_s is still fresh enough */
	x->clock.t += 0.4;
	assert_int_equal(hal_ir_read(x->hal, out), HAL_OK);
	assert_int_equal(out[0], 1);

	drive(x);
	x->clock.t += 0.2; /* 0.6 s on one time stamp */
	memset(out, 0xff, sizeof(out));
	assert_int_equal(hal_ir_read(x->hal, out), HAL_ERR_STALE);
	assert_int_equal(out[0], 0);
	assert_wheels_stopped(x);
	korebot_hal_get_stats(x->hal, &st);
	assert_int_equal(st.stale_reads, 1);

	/* a new measure is fresh again */
	fake_kh3_ir(&x->fake, 'N', v, 501);
	assert_int_equal(hal_ir_read(x->hal, out), HAL_OK);
	assert_int_equal(out[8], 9);
}

static void broken_clock_makes_repeats_stale(void **state)
{
	struct fix *x = *state;
	uint16_t out[HAL_IR_COUNT];

	assert_int_equal(hal_ir_read(x->hal, out), HAL_OK);
	x->clock.t = NAN; /* freshness cannot be told */
	assert_int_equal(hal_ir_read(x->hal, out), HAL_ERR_STALE);
}

static void sonar_ranges_and_no_echo(void **state)
{
	struct fix *x = *state;
	int16_t cm[HAL_SONAR_COUNT];
	const uint8_t g5[3] = { 0x03, 'G', 5 };

	fake_kh3_sonar(&x->fake, 1, 0, 0);
	fake_kh3_sonar(&x->fake, 2, 1, 120);
	fake_kh3_sonar(&x->fake, 3, 3, 42);
	fake_kh3_sonar(&x->fake, 4, 5, 7);
	fake_kh3_sonar(&x->fake, 5, 1, 399);
	assert_int_equal(hal_sonar_read(x->hal, cm), HAL_OK);
	assert_int_equal(cm[HAL_SONAR_LEFT_90], HAL_SONAR_NO_ECHO);
	assert_int_equal(cm[HAL_SONAR_FRONT_LEFT], 120);
	assert_int_equal(cm[HAL_SONAR_FRONT], 42); /* the nearest echo */
	assert_int_equal(cm[HAL_SONAR_FRONT_RIGHT], 7);
	assert_int_equal(cm[HAL_SONAR_RIGHT_90], 399);
	/* sensors 1..5 asked in order */
	assert_int_equal(x->fake.log_len, 15);
	assert_memory_equal(x->fake.log[12].tx, g5, 3);
}

static void only_fired_sonars_are_read(void **state)
{
	struct fix *x = *state;
	int16_t cm[HAL_SONAR_COUNT];
	const uint8_t c[5] = { 0x05, 'C', 0, 0, 0x04 };
	const uint8_t g3[3] = { 0x03, 'G', 3 };

	x->cfg.sonar_mask = 0x04; /* the front one only */
	x->hal = korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock, x->err,
				    sizeof(x->err));
	assert_non_null(x->hal);
	assert_memory_equal(x->fake.log[3].tx, c, 5);
	fake_kh3_sonar(&x->fake, 3, 1, 60);
	x->fake.log_len = 0;
	assert_int_equal(hal_sonar_read(x->hal, cm), HAL_OK);
	assert_int_equal(x->fake.log_len, 3);
	assert_memory_equal(x->fake.log[0].tx, g3, 3);
	assert_int_equal(cm[HAL_SONAR_FRONT], 60);
	assert_int_equal(cm[HAL_SONAR_LEFT_90], HAL_SONAR_NO_ECHO);
	assert_int_equal(cm[HAL_SONAR_RIGHT_90], HAL_SONAR_NO_ECHO);
}

static void bad_sonar_reply_stops_the_wheels(void **state)
{
	struct fix *x = *state;
	int16_t cm[HAL_SONAR_COUNT];

	fake_kh3_sonar(&x->fake, 4, 1, 50);
	x->fake.sonar[4].body[0] = 'n';
	drive(x);
	memset(cm, 0x7f, sizeof(cm));
	assert_int_equal(hal_sonar_read(x->hal, cm), HAL_ERR_IO);
	assert_int_equal(cm[HAL_SONAR_LEFT_90], 0);
	assert_wheels_stopped(x);

	/* an echo beyond any range the sensor has is garbage */
	fake_kh3_sonar(&x->fake, 4, 1, 50);
	x->fake.sonar[2].body[4] = 0x90;
	x->fake.sonar[2].body[1] = 1;
	drive(x);
	assert_int_equal(hal_sonar_read(x->hal, cm), HAL_ERR_IO);
	assert_wheels_stopped(x);
}

static void camera_lines_become_blobs(void **state)
{
	struct fix *x = *state;
	struct hal_camera_frame f;

	/* before the first image: an empty frame */
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	assert_int_equal(f.width_px, 0);
	assert_int_equal(f.sequence, 0);

	paint(&x->cam, 10, 15, 220, 30, 30);
	x->cam.next_rc = 1;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	assert_int_equal(f.sequence, 1);
	assert_int_equal(f.width_px, W);
	assert_true(f.fov_rad == 1.0f);
	assert_int_equal(f.blob_count[HAL_COLOUR_RED], 1);
	assert_int_equal(f.blobs[HAL_COLOUR_RED][0].first_px, 10);
	assert_int_equal(f.blobs[HAL_COLOUR_RED][0].last_px, 15);
	assert_int_equal(f.blob_count[HAL_COLOUR_BLUE], 0);

	/* no new image yet: the same frame, not an error */
	x->clock.t += 0.5;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	assert_int_equal(f.sequence, 1);
	assert_int_equal(f.blob_count[HAL_COLOUR_RED], 1);

	x->cam.next_rc = 1;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	assert_int_equal(f.sequence, 2);
}

static void silent_camera_is_stale(void **state)
{
	struct fix *x = *state;
	struct hal_camera_frame f;

	x->cam.next_rc = 1;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	drive(x);
	x->clock.t += 1.5; /* camera_stale_s is 1 s */
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_ERR_STALE);
	assert_int_equal(f.sequence, 0);
	assert_wheels_stopped(x);

	/* a camera that never delivered goes stale too */
	korebot_hal_destroy(x->hal);
	x->hal = korebot_hal_create(&x->cfg, &x->bus, &x->kcam, &x->kclock,
				    x->err, sizeof(x->err));
	assert_non_null(x->hal);
	x->clock.t += 0.9;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	x->clock.t += 0.2;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_ERR_STALE);
}

static void camera_error_stops_the_wheels(void **state)
{
	struct fix *x = *state;
	struct hal_camera_frame f;

	drive(x);
	x->cam.next_rc = -1;
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_ERR_IO);
	assert_wheels_stopped(x);
}

static void no_camera_gives_empty_frames(void **state)
{
	struct fix *x = *state;
	struct hal_camera_frame f;

	x->hal = korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock, x->err,
				    sizeof(x->err));
	assert_non_null(x->hal);
	x->clock.t += 100.0;
	memset(&f, 0x5a, sizeof(f));
	assert_int_equal(hal_camera_read(x->hal, &f), HAL_OK);
	assert_int_equal(f.width_px, 0);
	assert_int_equal(f.blob_count[HAL_COLOUR_GREEN], 0);
}

static void wheels_left_right_and_direction(void **state)
{
	struct fix *x = *state;
	struct korebot_hal_stats st;

	x->fake.regs[0][KMOT_REG_MODE] = KMOT_MODE_NORMAL;
	x->fake.regs[1][KMOT_REG_MODE] = KMOT_MODE_NORMAL;
	/* version 3 firmware: 218.72 units per mm/s, 300 mm/s at 1000 */
	assert_int_equal(hal_wheels_set(x->hal, 1000, -500), HAL_OK);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 65616);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x2a), -32808);
	assert_int_equal(hal_wheels_set(x->hal, -3000, 3000), HAL_OK);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), -65616);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x2a), 65616);

	/* the right controller stops answering: the left is stopped too */
	x->fake.fail_addr = 0x2a;
	assert_int_equal(hal_wheels_set(x->hal, 800, 800), HAL_ERR_IO);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_equal(hal_wheels_set(x->hal, 800, 800), HAL_ERR_IO);
	korebot_hal_get_stats(x->hal, &st);
	assert_int_equal(st.wheel_failures, 2);
	x->fake.fail_addr = -1;
	assert_int_equal(hal_wheels_set(x->hal, 0, 0), HAL_OK);
	korebot_hal_get_stats(x->hal, &st);
	assert_int_equal(st.wheel_failures, 0);
}

static void shell_leds_change_only_on_change(void **state)
{
	struct fix *x = *state;
	const uint8_t g0[4] = { 0x04, 'K', 0, 0 };
	const uint8_t g1[4] = { 0x04, 'K', 1, 1 };
	const uint8_t o0[4] = { 0x04, 'K', 0, 1 };
	const uint8_t o1[4] = { 0x04, 'K', 1, 0 };

	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_OK);
	assert_int_equal(x->fake.log_len, 6);
	assert_memory_equal(x->fake.log[0].tx, g0, 4);
	assert_memory_equal(x->fake.log[3].tx, g1, 4);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_OK);
	assert_int_equal(x->fake.log_len, 6);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_ORANGE), HAL_OK);
	assert_int_equal(x->fake.log_len, 12);
	assert_memory_equal(x->fake.log[6].tx, o0, 4);
	assert_memory_equal(x->fake.log[9].tx, o1, 4);

	/* a failed LED command is tried again next time */
	fake_kh3_fail_next(&x->fake, 1);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_ERR_IO);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_OK);
	assert_int_equal(x->fake.log_len, 13 + 6);
	assert_int_equal(hal_shell_set(x->hal, (enum hal_shell)7), HAL_ERR_ARG);
}

static void read_file(const char *path, char *buf, size_t len)
{
	FILE *f = fopen(path, "r");
	size_t n;

	assert_non_null(f);
	n = fread(buf, 1, len - 1, f);
	buf[n] = '\0';
	fclose(f);
}

static void touch(const char *path)
{
	FILE *f = fopen(path, "w");

	assert_non_null(f);
	fclose(f);
}

static void shell_light_files_follow_the_colour(void **state)
{
	struct fix *x = *state;
	const char *green = KOREBOT_TEST_TMP "/shell_green";
	const char *orange = KOREBOT_TEST_TMP "/shell_orange";
	char buf[8];

	touch(green);
	touch(orange);
	x->cfg.shell_green_path = green;
	x->cfg.shell_orange_path = orange;
	x->hal = korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock, x->err,
				    sizeof(x->err));
	assert_non_null(x->hal);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_ORANGE), HAL_OK);
	read_file(orange, buf, sizeof(buf));
	assert_string_equal(buf, "1\n");
	read_file(green, buf, sizeof(buf));
	assert_string_equal(buf, "0\n");
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_OK);
	read_file(orange, buf, sizeof(buf));
	assert_string_equal(buf, "0\n");
	read_file(green, buf, sizeof(buf));
	assert_string_equal(buf, "1\n");

	/* a light that cannot be switched is an I/O error */
	korebot_hal_destroy(x->hal);
	x->cfg.shell_orange_path = KOREBOT_TEST_TMP "/no/such/file";
	x->hal = korebot_hal_create(&x->cfg, &x->bus, NULL, &x->kclock, x->err,
				    sizeof(x->err));
	assert_non_null(x->hal);
	assert_int_equal(hal_shell_set(x->hal, HAL_SHELL_GREEN), HAL_ERR_IO);
}

static void stop_and_destroy_leave_motors_stopped(void **state)
{
	struct fix *x = *state;

	drive(x);
	assert_int_equal(korebot_hal_stop(x->hal), HAL_OK);
	assert_wheels_stopped(x);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);

	drive(x);
	korebot_hal_destroy(x->hal);
	x->hal = NULL;
	assert_wheels_stopped(x);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);
}

static void null_arguments(void **state)
{
	struct fix *x = *state;
	uint16_t ir[HAL_IR_COUNT];
	int16_t cm[HAL_SONAR_COUNT];
	struct hal_camera_frame f;

	assert_int_equal(hal_ir_read(NULL, ir), HAL_ERR_ARG);
	assert_int_equal(hal_ir_read(x->hal, NULL), HAL_ERR_ARG);
	assert_int_equal(hal_sonar_read(NULL, cm), HAL_ERR_ARG);
	assert_int_equal(hal_camera_read(NULL, &f), HAL_ERR_ARG);
	assert_int_equal(hal_wheels_set(NULL, 0, 0), HAL_ERR_ARG);
	assert_int_equal(hal_shell_set(NULL, HAL_SHELL_GREEN), HAL_ERR_ARG);
	assert_int_equal(korebot_hal_stop(NULL), HAL_ERR_ARG);
	assert_true(hal_tick_period_s(NULL) > 0.0);
	assert_null(korebot_hal_bus(NULL));
	korebot_hal_destroy(NULL);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
#define B(f) cmocka_unit_test_setup_teardown(f, setup_bare, teardown)
	const struct CMUnitTest tests[] = {
		B(create_brings_the_robot_up),
		B(create_fails_without_dspic_or_motors),
		T(ir_maps_the_nine_and_clamps),
		T(failed_ir_read_stops_the_wheels),
		T(garbled_ir_reply_stops_the_wheels),
		T(frozen_ir_time_stamp_is_stale),
		T(broken_clock_makes_repeats_stale),
		T(sonar_ranges_and_no_echo),
		B(only_fired_sonars_are_read),
		T(bad_sonar_reply_stops_the_wheels),
		T(camera_lines_become_blobs),
		T(silent_camera_is_stale),
		T(camera_error_stops_the_wheels),
		B(no_camera_gives_empty_frames),
		T(wheels_left_right_and_direction),
		T(shell_leds_change_only_on_change),
		B(shell_light_files_follow_the_colour),
		T(stop_and_destroy_leave_motors_stopped),
		T(null_arguments),
	};
#undef T
#undef B

	return cmocka_run_group_tests(tests, NULL, NULL);
}
