/*
 * test_sim_hal.c - the simulator's HAL on its own: commands reach the
 * actuators clamped and tagged with the right robot, time and tick are the
 * simulator's, and NULL handles or buffers fail without touching anything.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "bus/sensor_bus.h"

#define MAX_CALLS 8

/* Everything the HALs commanded, in order. */
struct recorder {
	int wheel_calls;
	size_t wheel_robot[MAX_CALLS];
	int16_t left[MAX_CALLS], right[MAX_CALLS];
	int shell_calls;
	size_t shell_robot[MAX_CALLS];
	enum hal_shell shell[MAX_CALLS];
};

static void record_wheels(void *ctx, size_t robot, int16_t left, int16_t right)
{
	struct recorder *rec = ctx;

	assert_true(rec->wheel_calls < MAX_CALLS);
	rec->wheel_robot[rec->wheel_calls] = robot;
	rec->left[rec->wheel_calls] = left;
	rec->right[rec->wheel_calls] = right;
	rec->wheel_calls++;
}

static void record_shell(void *ctx, size_t robot, enum hal_shell colour)
{
	struct recorder *rec = ctx;

	assert_true(rec->shell_calls < MAX_CALLS);
	rec->shell_robot[rec->shell_calls] = robot;
	rec->shell[rec->shell_calls] = colour;
	rec->shell_calls++;
}

static struct sensor_bus *open_bus(size_t robots, struct recorder *rec,
				   double tick_s)
{
	struct sim_actuators act = { record_wheels, record_shell, rec };
	char err[256] = "";
	struct sensor_bus *bus;

	memset(rec, 0, sizeof(*rec));
	bus = sensor_bus_create(NULL, robots, NULL, &act, tick_s, err,
				sizeof(err));
	if (bus == NULL)
		fail_msg("sensor_bus_create: %s", err);
	return bus;
}

static void test_wheels_are_clamped_and_forwarded(void **state)
{
	struct recorder rec;
	struct sensor_bus *bus = open_bus(3, &rec, 0.05);

	(void)state;
	assert_int_equal(hal_wheels_set(sensor_bus_hal(bus, 2), 300, -450),
			 HAL_OK);
	assert_int_equal(hal_wheels_set(sensor_bus_hal(bus, 0), 1500, -2000),
			 HAL_OK);
	assert_int_equal(hal_wheels_set(sensor_bus_hal(bus, 1), INT16_MIN,
					INT16_MAX),
			 HAL_OK);
	assert_int_equal(hal_wheels_set(sensor_bus_hal(bus, 1),
					HAL_WHEEL_PWM_MAX, -HAL_WHEEL_PWM_MAX),
			 HAL_OK);

	assert_int_equal(rec.wheel_calls, 4);
	assert_int_equal(rec.wheel_robot[0], 2);
	assert_int_equal(rec.left[0], 300);
	assert_int_equal(rec.right[0], -450);
	assert_int_equal(rec.wheel_robot[1], 0);
	assert_int_equal(rec.left[1], HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.right[1], -HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.wheel_robot[2], 1);
	assert_int_equal(rec.left[2], -HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.right[2], HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.left[3], HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.right[3], -HAL_WHEEL_PWM_MAX);
	assert_int_equal(rec.shell_calls, 0);
	sensor_bus_destroy(bus);
}

static void test_shell_is_forwarded(void **state)
{
	struct recorder rec;
	struct sensor_bus *bus = open_bus(2, &rec, 0.05);

	(void)state;
	assert_int_equal(hal_shell_set(sensor_bus_hal(bus, 1), HAL_SHELL_ORANGE),
			 HAL_OK);
	assert_int_equal(hal_shell_set(sensor_bus_hal(bus, 0), HAL_SHELL_GREEN),
			 HAL_OK);
	/* Not a colour the LED has: refused, nothing forwarded. */
	assert_int_equal(hal_shell_set(sensor_bus_hal(bus, 0),
				       (enum hal_shell)7),
			 HAL_ERR_ARG);

	assert_int_equal(rec.shell_calls, 2);
	assert_int_equal(rec.shell_robot[0], 1);
	assert_int_equal(rec.shell[0], HAL_SHELL_ORANGE);
	assert_int_equal(rec.shell_robot[1], 0);
	assert_int_equal(rec.shell[1], HAL_SHELL_GREEN);
	assert_int_equal(rec.wheel_calls, 0);
	sensor_bus_destroy(bus);
}

static void test_without_actuators_commands_are_dropped(void **state)
{
	char err[256] = "";
	struct sim_actuators none = { NULL, NULL, NULL };
	struct sensor_bus *bus;
	hal_t *hal;

	(void)state;
	bus = sensor_bus_create(NULL, 1, NULL, NULL, 0.05, err, sizeof(err));
	assert_non_null(bus);
	hal = sensor_bus_hal(bus, 0);
	assert_int_equal(hal_wheels_set(hal, 10, 10), HAL_OK);
	assert_int_equal(hal_shell_set(hal, HAL_SHELL_ORANGE), HAL_OK);
	sensor_bus_destroy(bus);

	bus = sensor_bus_create(NULL, 1, NULL, &none, 0.05, err, sizeof(err));
	assert_non_null(bus);
	hal = sensor_bus_hal(bus, 0);
	assert_int_equal(hal_wheels_set(hal, 10, 10), HAL_OK);
	assert_int_equal(hal_shell_set(hal, HAL_SHELL_GREEN), HAL_OK);
	sensor_bus_destroy(bus);
}

static void test_time_and_tick(void **state)
{
	struct recorder rec;
	struct sensor_bus *bus = open_bus(3, &rec, 0.032);
	size_t i;

	(void)state;
	for (i = 0; i < 3; i++) {
		assert_true(hal_time_s(sensor_bus_hal(bus, i)) == 0.0);
		assert_true(hal_tick_period_s(sensor_bus_hal(bus, i)) == 0.032);
	}
	sensor_bus_set_time(bus, 12.5);
	for (i = 0; i < 3; i++)
		assert_true(hal_time_s(sensor_bus_hal(bus, i)) == 12.5);
	sensor_bus_set_time(bus, 12.55);
	assert_true(hal_time_s(sensor_bus_hal(bus, 1)) == 12.55);
	assert_true(hal_tick_period_s(sensor_bus_hal(bus, 1)) == 0.032);
	sensor_bus_set_time(NULL, 1.0); /* ignored, no crash */
	sensor_bus_destroy(bus);
}

static void test_null_handles_and_buffers(void **state)
{
	static const uint16_t zero_ir[HAL_IR_COUNT];
	static const int16_t zero_sonar[HAL_SONAR_COUNT];
	static const struct hal_camera_frame zero_frame;
	struct recorder rec;
	struct sensor_bus *bus = open_bus(2, &rec, 0.05);
	hal_t *hal = sensor_bus_hal(bus, 0);
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar[HAL_SONAR_COUNT];
	struct hal_camera_frame frame;

	(void)state;
	memset(ir, 0xAA, sizeof(ir));
	assert_int_equal(hal_ir_read(NULL, ir), HAL_ERR_ARG);
	assert_memory_equal(ir, zero_ir, sizeof(ir));
	assert_int_equal(hal_ir_read(hal, NULL), HAL_ERR_ARG);

	memset(sonar, 0xAA, sizeof(sonar));
	assert_int_equal(hal_sonar_read(NULL, sonar), HAL_ERR_ARG);
	assert_memory_equal(sonar, zero_sonar, sizeof(sonar));
	assert_int_equal(hal_sonar_read(hal, NULL), HAL_ERR_ARG);

	memset(&frame, 0xAA, sizeof(frame));
	assert_int_equal(hal_camera_read(NULL, &frame), HAL_ERR_ARG);
	assert_memory_equal(&frame, &zero_frame, sizeof(frame));
	assert_int_equal(hal_camera_read(hal, NULL), HAL_ERR_ARG);

	assert_int_equal(hal_wheels_set(NULL, 1, 1), HAL_ERR_ARG);
	assert_int_equal(hal_shell_set(NULL, HAL_SHELL_ORANGE), HAL_ERR_ARG);
	assert_true(isnan(hal_time_s(NULL)));
	assert_true(isnan(hal_tick_period_s(NULL)));
	assert_int_equal(rec.wheel_calls, 0);
	assert_int_equal(rec.shell_calls, 0);

	assert_null(sensor_bus_hal(bus, 2));
	assert_null(sensor_bus_hal(NULL, 0));
	sensor_bus_destroy(bus);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_wheels_are_clamped_and_forwarded),
		cmocka_unit_test(test_shell_is_forwarded),
		cmocka_unit_test(test_without_actuators_commands_are_dropped),
		cmocka_unit_test(test_time_and_tick),
		cmocka_unit_test(test_null_handles_and_buffers),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
