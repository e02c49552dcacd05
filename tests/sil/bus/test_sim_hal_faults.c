/*
 * test_sim_hal_faults.c - sensor faults in the simulator's HAL: a stuck IR
 * channel reads its stuck value, a silent sonar reads no echo, a dark
 * camera delivers images without blobs, each only inside its time window
 * and only for its own robot.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "bus/sensor_bus.h"

#define WIDTH_PX 64
#define ROBOTS 2
#define IR_SEEN 500
#define SONAR_SEEN_CM 120

/* A grey line with a blue span (the object) at pixels 20..29. */
static void paint(uint8_t rgb[3 * WIDTH_PX])
{
	int x;

	memset(rgb, 110, 3 * WIDTH_PX);
	for (x = 20; x <= 29; x++) {
		rgb[3 * x] = 20;
		rgb[3 * x + 1] = 30;
		rgb[3 * x + 2] = 220;
	}
}

static struct sensor_bus *open_bus(void)
{
	char err[256] = "";
	struct sensor_bus *bus = sensor_bus_create(NULL, ROBOTS, NULL, NULL,
						   0.05, err, sizeof(err));

	if (bus == NULL)
		fail_msg("sensor_bus_create: %s", err);
	return bus;
}

/* Publish the same readings (IR_SEEN everywhere, SONAR_SEEN_CM, the
 * painted line) to every robot at time t and deliver them. */
static void deliver_at(struct sensor_bus *bus, double t, uint32_t sequence)
{
	static uint8_t rgb[3 * WIDTH_PX];
	struct sensor_sample s;
	size_t r;
	int i;

	paint(rgb);
	memset(&s, 0, sizeof(s));
	for (i = 0; i < HAL_IR_COUNT; i++)
		s.ir[i] = IR_SEEN;
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		s.sonar_cm[i] = SONAR_SEEN_CM;
	s.has_image = 1;
	s.image_sequence = sequence;
	s.width_px = WIDTH_PX;
	s.fov_rad = 1.0f;
	s.rgb = rgb;
	sensor_bus_set_time(bus, t);
	for (r = 0; r < ROBOTS; r++)
		assert_int_equal(sensor_bus_publish(bus, r, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), ROBOTS);
}

static void test_stuck_ir_reads_its_value_in_its_window(void **state)
{
	const struct sim_sensor_fault stuck = {
		SIM_FAULT_IR_STUCK, HAL_IR_FRONT_LEFT, 3000, 10.0, 20.0
	};
	struct sensor_bus *bus = open_bus();
	uint16_t ir[HAL_IR_COUNT];

	(void)state;
	assert_int_equal(sensor_bus_set_faults(bus, 1, &stuck, 1), 0);

	deliver_at(bus, 9.95, 1); /* before the window */
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 1), ir), HAL_OK);
	assert_int_equal(ir[HAL_IR_FRONT_LEFT], IR_SEEN);

	deliver_at(bus, 10.0, 2); /* from is inside */
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 1), ir), HAL_OK);
	assert_int_equal(ir[HAL_IR_FRONT_LEFT], 3000);
	assert_int_equal(ir[HAL_IR_FRONT_RIGHT], IR_SEEN);
	assert_int_equal(ir[HAL_IR_BACK], IR_SEEN);
	/* The other robot's sensor is sound. */
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 0), ir), HAL_OK);
	assert_int_equal(ir[HAL_IR_FRONT_LEFT], IR_SEEN);

	deliver_at(bus, 20.0, 3); /* until is outside */
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 1), ir), HAL_OK);
	assert_int_equal(ir[HAL_IR_FRONT_LEFT], IR_SEEN);
	sensor_bus_destroy(bus);
}

static void test_silent_sonar_reads_no_echo(void **state)
{
	const struct sim_sensor_fault faults[] = {
		{ SIM_FAULT_SONAR_SILENT, HAL_SONAR_FRONT, 0, 0.0, 1e9 },
		{ SIM_FAULT_SONAR_SILENT, -1, 0, 5.0, 6.0 },
	};
	struct sensor_bus *bus = open_bus();
	int16_t cm[HAL_SONAR_COUNT];
	int i;

	(void)state;
	assert_int_equal(sensor_bus_set_faults(bus, 0, faults, 2), 0);
	deliver_at(bus, 1.0, 1);
	assert_int_equal(hal_sonar_read(sensor_bus_hal(bus, 0), cm), HAL_OK);
	assert_int_equal(cm[HAL_SONAR_FRONT], HAL_SONAR_NO_ECHO);
	assert_int_equal(cm[HAL_SONAR_FRONT_LEFT], SONAR_SEEN_CM);
	assert_int_equal(cm[HAL_SONAR_RIGHT_90], SONAR_SEEN_CM);

	deliver_at(bus, 5.5, 2); /* all five silent */
	assert_int_equal(hal_sonar_read(sensor_bus_hal(bus, 0), cm), HAL_OK);
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		assert_int_equal(cm[i], HAL_SONAR_NO_ECHO);
	sensor_bus_destroy(bus);
}

static void test_dark_camera_gives_no_blobs(void **state)
{
	const struct sim_sensor_fault dark = { SIM_FAULT_CAMERA_DARK, 0, 0, 2.0,
					       3.0 };
	struct sensor_bus *bus = open_bus();
	struct hal_camera_frame frame;
	int c;

	(void)state;
	assert_int_equal(sensor_bus_set_faults(bus, 0, &dark, 1), 0);
	deliver_at(bus, 1.0, 1);
	assert_int_equal(hal_camera_read(sensor_bus_hal(bus, 0), &frame),
			 HAL_OK);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);

	deliver_at(bus, 2.5, 2);
	assert_int_equal(hal_camera_read(sensor_bus_hal(bus, 0), &frame),
			 HAL_OK);
	/* A new image arrived (its sequence) and it shows nothing. */
	assert_int_equal(frame.sequence, 2);
	assert_int_equal(frame.width_px, WIDTH_PX);
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		assert_int_equal(frame.blob_count[c], 0);
	/* Robot 1 sees the object at the same time. */
	assert_int_equal(hal_camera_read(sensor_bus_hal(bus, 1), &frame),
			 HAL_OK);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);

	deliver_at(bus, 3.0, 3);
	assert_int_equal(hal_camera_read(sensor_bus_hal(bus, 0), &frame),
			 HAL_OK);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	sensor_bus_destroy(bus);
}

static void test_bad_arguments_are_refused(void **state)
{
	const struct sim_sensor_fault dark = { SIM_FAULT_CAMERA_DARK, 0, 0, 0.0,
					       1.0 };
	struct sensor_bus *bus = open_bus();

	(void)state;
	assert_int_equal(sensor_bus_set_faults(bus, ROBOTS, &dark, 1), -1);
	assert_int_equal(sensor_bus_set_faults(bus, 0, NULL, 1), -1);
	assert_int_equal(sensor_bus_set_faults(NULL, 0, &dark, 1), -1);
	assert_int_equal(sensor_bus_set_faults(bus, 0, NULL, 0), 0);
	sensor_bus_destroy(bus);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_stuck_ir_reads_its_value_in_its_window),
		cmocka_unit_test(test_silent_sonar_reads_no_echo),
		cmocka_unit_test(test_dark_camera_gives_no_blobs),
		cmocka_unit_test(test_bad_arguments_are_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
