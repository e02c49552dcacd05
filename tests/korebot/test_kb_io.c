/*
 * test_kb_io.c - the Linux ends of the robot HAL (i2c-dev, sysfs lights,
 * V4L2) fail cleanly on files that are not the devices they expect.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "kb_i2c_dev.h"
#include "kb_sysfs.h"
#include "kb_v4l2.h"
#include "korebot_hal.h"

static void i2c_on_a_file_that_is_no_bus(void **state)
{
	struct kb_i2c_dev dev;
	struct kb_transport bus;
	uint8_t tx[2] = { 0x28, 0 }, rx[1];

	(void)state;
	assert_int_equal(kb_i2c_dev_open(&dev, "/dev/null", &bus), 0);
	assert_ptr_equal(bus.ctx, &dev);
	assert_int_equal(bus.transfer(bus.ctx, 0x29, tx, 2, NULL, 0), -1);
	assert_int_equal(bus.transfer(bus.ctx, 0x29, tx, 1, rx, 1), -1);
	/* arguments no I2C message can carry */
	assert_int_equal(bus.transfer(bus.ctx, 0x80, tx, 2, NULL, 0), -1);
	assert_int_equal(bus.transfer(bus.ctx, 0x29, NULL, 2, NULL, 0), -1);
	assert_int_equal(bus.transfer(bus.ctx, 0x29, NULL, 0, NULL, 0), -1);
	kb_i2c_dev_close(&dev);
	assert_int_equal(dev.fd, -1);
	kb_i2c_dev_close(&dev);
	assert_int_equal(kb_i2c_dev_transfer(&dev, 0x29, tx, 2, NULL, 0), -1);

	assert_int_equal(kb_i2c_dev_open(&dev, KOREBOT_TEST_TMP "/no/bus", &bus),
			 -1);
	assert_int_equal(dev.fd, -1);
}

static void sysfs_writes_one_boolean(void **state)
{
	const char *path = KOREBOT_TEST_TMP "/sysfs_value";
	char buf[8];
	FILE *f;
	size_t n;

	(void)state;
	f = fopen(path, "w");
	assert_non_null(f);
	fclose(f);
	assert_int_equal(kb_sysfs_write_bool(path, 5), 0);
	f = fopen(path, "r");
	assert_non_null(f);
	n = fread(buf, 1, sizeof(buf) - 1, f);
	fclose(f);
	buf[n] = '\0';
	assert_string_equal(buf, "1\n");
	assert_int_equal(kb_sysfs_write_bool(KOREBOT_TEST_TMP "/no/such", 1),
			 -1);
	assert_int_equal(kb_sysfs_write_bool(NULL, 1), -1);
}

static void camera_that_is_no_camera(void **state)
{
	struct kb_v4l2_config cfg = kb_v4l2_config_default();
	struct kb_line_camera cam;
	char err[160];

	(void)state;
	assert_string_equal(cfg.device, "/dev/video0");
	assert_int_equal(cfg.width_px, 160);
	cfg.device = "/dev/null";
	err[0] = '\0';
	assert_null(kb_v4l2_open(&cfg, &cam, err, sizeof(err)));
	assert_non_null(strstr(err, "/dev/null"));
	cfg.device = KOREBOT_TEST_TMP "/no/video";
	assert_null(kb_v4l2_open(&cfg, &cam, err, sizeof(err)));
	assert_null(kb_v4l2_open(NULL, &cam, err, sizeof(err)));
	kb_v4l2_close(NULL);
}

static void robot_that_is_no_robot(void **state)
{
	struct korebot_hal_config cfg = korebot_hal_config_default();
	char err[160];

	(void)state;
	assert_null(
		korebot_hal_open(&cfg, "/dev/null", NULL, err, sizeof(err)));
	assert_non_null(strstr(err, "dsPIC"));
	assert_null(korebot_hal_open(&cfg, KOREBOT_TEST_TMP "/no/bus", NULL,
				     err, sizeof(err)));
	assert_non_null(strstr(err, "I2C"));
	assert_null(korebot_hal_open(&cfg, NULL, NULL, err, sizeof(err)));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(i2c_on_a_file_that_is_no_bus),
		cmocka_unit_test(sysfs_writes_one_boolean),
		cmocka_unit_test(camera_that_is_no_camera),
		cmocka_unit_test(robot_that_is_no_robot),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
