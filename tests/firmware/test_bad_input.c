/*
 * test_bad_input.c - what the firmware does with readings no sane sensor
 * gives: each has a defined, tested outcome.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "rig.h"
#include "perception.h"

static struct rig r;

static int setup(void **state)
{
	(void)state;
	rig_init(&r);
	return 0;
}

static void adc_beyond_12_bits_reads_as_contact(void **state)
{
	struct fw_params p = fw_params_default();
	struct percept pc;
	uint16_t ir[HAL_IR_COUNT] = { 7, 7, 7, 65535, 4096, 7, 7, 7, 7 };
	const int16_t sonar[HAL_SONAR_COUNT] = { -1, -1, -1, -1, -1 };

	(void)state;
	percept_update(&pc, &p, ir, sonar, NULL, 0.0);
	assert_true(pc.ir[HAL_IR_FRONT_LEFT] == 1.0f);
	assert_true(pc.ir[HAL_IR_FRONT_RIGHT] == 1.0f);
	assert_true(pc.front_contact);
}

static void zero_width_frame_sees_nothing(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 0, 10);
	r.hal.frame.width_px = 0;
	rig_run(&r, r.fw.params.scan_duration_s + 0.2);
	/* It saw neither Home nor the object: Guide Mode. */
	assert_int_equal(r.fw.mode.rec.state, MODE_GUIDE);
}

static void nan_field_of_view_sees_nothing(void **state)
{
	struct fw_params p = fw_params_default();
	struct percept pc;
	uint16_t ir[HAL_IR_COUNT] = { 7, 7, 7, 7, 7, 7, 7, 7, 7 };
	const int16_t sonar[HAL_SONAR_COUNT] = { -1, -1, 150, -1, -1 };

	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 0, 10);
	r.hal.frame.fov_rad = NAN;
	percept_update(&pc, &p, ir, sonar, &r.hal.frame, 0.0);
	assert_false(pc.image_valid);
	assert_false(pc.object.visible);
	assert_true(pc.sonar_front_m == 1.5f);
}

static void blob_count_beyond_array_is_bounded(void **state)
{
	(void)state;
	fake_hal_add_blob(&r.hal, HAL_COLOUR_BLUE, 10, 20);
	fake_hal_add_blob(&r.hal, HAL_COLOUR_RED, 30, 40);
	r.hal.frame.blob_count[HAL_COLOUR_BLUE] = 255;
	r.hal.frame.blob_count[HAL_COLOUR_RED] = 255;
	rig_step(&r, 0.05);
	assert_int_equal(r.fw.mode.rec.state, MODE_PUSH);
}

static void nan_time_stands_still(void **state)
{
	int i;

	(void)state;
	r.hal.time_s = 1.0;
	rig_step(&r, 0.0);
	for (i = 0; i < 200; i++) {
		r.hal.time_s = NAN;
		assert_int_equal(fw_step(&r.fw, &r.hal), FW_OK);
	}
	/* 200 ticks of no time: the first turn is not over. */
	assert_int_equal(r.fw.mode.rec.state, MODE_CHECK_HOME_OBJECT);
	assert_true(r.fw.last_time_s == 1.0);
	r.hal.time_s = INFINITY;
	assert_int_equal(fw_step(&r.fw, &r.hal), FW_OK);
	assert_true(r.fw.last_time_s == 1.0);
}

static void time_going_backwards_stands_still(void **state)
{
	(void)state;
	r.hal.time_s = 10.0;
	rig_step(&r, 0.0);
	r.hal.time_s = 2.0;
	rig_step(&r, 0.0);
	assert_true(r.fw.last_time_s == 10.0);
}

static void failed_read_stops_the_wheels(void **state)
{
	uint8_t before;

	(void)state;
	rig_run(&r, 0.5);
	assert_true(r.hal.left_pwm != 0);
	before = r.fw.mode.rec.state;
	r.hal.ir_status = HAL_ERR_IO;
	r.hal.time_s += 0.05;
	assert_int_equal(fw_step(&r.fw, &r.hal), FW_SENSOR_FAULT);
	assert_int_equal(r.hal.left_pwm, 0);
	assert_int_equal(r.hal.right_pwm, 0);
	assert_int_equal(r.fw.mode.rec.state, before);
	assert_int_equal(r.fw.sensor_faults, 1);
}

/* Every sensor's failure path (IR, sonar, camera, I/O error or stale):
 * FW_SENSOR_FAULT, wheels stopped at the HAL and in the command, the
 * state kept, the fault counted; the next good read carries on. */
static void each_sensor_failure_stops_the_wheels(void **state)
{
	enum hal_status *status[] = { &r.hal.ir_status, &r.hal.sonar_status,
				      &r.hal.camera_status };
	size_t i;

	(void)state;
	for (i = 0; i < 3; i++) {
		uint8_t before;
		uint32_t steps, faults = r.fw.sensor_faults;

		rig_run(&r, 0.5);
		assert_true(r.hal.left_pwm != 0);
		before = r.fw.mode.rec.state;
		steps = r.fw.steps;
		*status[i] = i == 1 ? HAL_ERR_IO : HAL_ERR_STALE;
		r.hal.time_s += 0.05;
		assert_int_equal(fw_step(&r.fw, &r.hal), FW_SENSOR_FAULT);
		assert_int_equal(r.hal.left_pwm, 0);
		assert_int_equal(r.hal.right_pwm, 0);
		assert_int_equal(r.fw.command.left_pwm, 0);
		assert_int_equal(r.fw.command.right_pwm, 0);
		assert_int_equal(r.fw.mode.rec.state, before);
		assert_int_equal(r.fw.sensor_faults, faults + 1);
		assert_int_equal(r.fw.steps, steps);
		*status[i] = HAL_OK;
		rig_step(&r, 0.05);
		assert_true(r.hal.left_pwm != 0);
		assert_int_equal(r.fw.steps, steps + 1);
	}
}

/* fw_init: the parameters given (or the defaults), the HAL's time (0 if
 * not finite), the shell set green. */
static void init_takes_params_time_and_sets_green(void **state)
{
	struct fw_params p = fw_params_default();

	(void)state;
	p.turn_pwm = 200;
	r.hal.time_s = 5.0;
	r.hal.shell = HAL_SHELL_ORANGE;
	assert_int_equal(fw_init(&r.fw, &p, 1, &r.hal), FW_OK);
	assert_int_equal(r.hal.shell, HAL_SHELL_GREEN);
	assert_true(r.fw.last_time_s == 5.0);
	assert_true(r.fw.mode.rec.entered_s == 5.0);
	rig_step(&r, 0.05);
	assert_int_equal(r.hal.left_pwm, -200);
	assert_int_equal(r.hal.right_pwm, 200);
	/* The first turn lasts scan_duration_s from the init time. */
	rig_at(&r, 5.0 + (double)p.scan_duration_s - 0.01);
	assert_int_equal(r.fw.mode.rec.state, MODE_CHECK_HOME_OBJECT);
	r.hal.time_s = NAN;
	assert_int_equal(fw_init(&r.fw, NULL, 1, &r.hal), FW_OK);
	assert_true(r.fw.last_time_s == 0.0);
	assert_int_equal(r.fw.params.turn_pwm, 350);
	assert_string_equal(fw_state_name(&r.fw), "check-home-object");
	assert_false(fw_is_guide(&r.fw));
}

/* One seed, one robot: two robots with different seeds draw differently,
 * two with the same seed alike. */
static void seeds_make_robots_differ(void **state)
{
	struct rig a, b;

	(void)state;
	fake_hal_init(&a.hal);
	fake_hal_init(&b.hal);
	assert_int_equal(fw_init(&a.fw, NULL, 1, &a.hal), FW_OK);
	assert_int_equal(fw_init(&b.fw, NULL, 2, &b.hal), FW_OK);
	assert_true(a.fw.obp.walk.phase_end_s != b.fw.obp.walk.phase_end_s);
	assert_int_equal(fw_init(&b.fw, NULL, 1, &b.hal), FW_OK);
	assert_true(a.fw.obp.walk.phase_end_s == b.fw.obp.walk.phase_end_s);
	assert_true(a.fw.guide.walk.phase_end_s == b.fw.guide.walk.phase_end_s);
	assert_true(a.fw.obp.walk.phase_end_s != a.fw.guide.walk.phase_end_s);
	assert_true(a.fw.guide.walk.phase_end_s >= 10.0);
}

static void stale_camera_stops_the_wheels(void **state)
{
	(void)state;
	rig_run(&r, 0.5);
	r.hal.camera_status = HAL_ERR_STALE;
	assert_int_equal(fw_step(&r.fw, &r.hal), FW_SENSOR_FAULT);
	assert_int_equal(r.hal.left_pwm, 0);
	assert_int_equal(r.hal.right_pwm, 0);
	/* The next good read carries on. */
	r.hal.camera_status = HAL_OK;
	rig_step(&r, 0.05);
	assert_true(r.hal.left_pwm != 0);
}

static void null_arguments_are_refused(void **state)
{
	struct fw fw;

	(void)state;
	assert_int_equal(fw_init(NULL, NULL, 1, &r.hal), FW_ARG_ERROR);
	assert_int_equal(fw_init(&fw, NULL, 1, NULL), FW_ARG_ERROR);
	assert_int_equal(fw_step(NULL, &r.hal), FW_ARG_ERROR);
	assert_int_equal(fw_step(&r.fw, NULL), FW_ARG_ERROR);
}

static void nan_bearing_drives_straight(void **state)
{
	struct fw_params p = fw_params_default();
	struct percept pc;
	struct fw_command cmd;

	(void)state;
	memset(&pc, 0, sizeof(pc));
	motion_steer(&p, &pc, NAN, 300, 0, &cmd);
	assert_int_equal(cmd.left_pwm, 300);
	assert_int_equal(cmd.right_pwm, 300);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(adc_beyond_12_bits_reads_as_contact,
				       setup),
		cmocka_unit_test_setup(zero_width_frame_sees_nothing, setup),
		cmocka_unit_test_setup(nan_field_of_view_sees_nothing, setup),
		cmocka_unit_test_setup(blob_count_beyond_array_is_bounded,
				       setup),
		cmocka_unit_test_setup(nan_time_stands_still, setup),
		cmocka_unit_test_setup(time_going_backwards_stands_still, setup),
		cmocka_unit_test_setup(failed_read_stops_the_wheels, setup),
		cmocka_unit_test_setup(stale_camera_stops_the_wheels, setup),
		cmocka_unit_test_setup(each_sensor_failure_stops_the_wheels,
				       setup),
		cmocka_unit_test_setup(init_takes_params_time_and_sets_green,
				       setup),
		cmocka_unit_test_setup(seeds_make_robots_differ, setup),
		cmocka_unit_test_setup(null_arguments_are_refused, setup),
		cmocka_unit_test_setup(nan_bearing_drives_straight, setup),
	};

	return cmocka_run_group_tests_name("bad input", tests, NULL, NULL);
}
