/*
 * test_sensor_bus.c - the LCM sensor link end to end: what a robot's HAL
 * decodes is what the simulator published, on that robot's channel only,
 * read once, and bad input fails with a reason.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "blob.h"
#include "bus/sensor_bus.h"

#define WIDTH_PX 64
#define TICK_S 0.05

struct span {
	int first, last;
	uint8_t r, g, b;
};

/* A grey line with one span of each colour the cameras know. */
static const struct span spans[] = {
	{ 4, 11, 220, 20, 20 },  /* red: Home */
	{ 16, 29, 20, 30, 220 }, /* blue: the object */
	{ 36, 39, 30, 200, 40 }, /* green: a robot */
	{ 50, 55, 255, 140, 0 }, /* orange: a guide */
};

static const int span_colour[] = { HAL_COLOUR_RED, HAL_COLOUR_BLUE,
				   HAL_COLOUR_GREEN, HAL_COLOUR_ORANGE };

static void paint(uint8_t rgb[3 * WIDTH_PX])
{
	size_t i;
	int x;

	memset(rgb, 110, 3 * WIDTH_PX);
	for (i = 0; i < sizeof(spans) / sizeof(spans[0]); i++) {
		for (x = spans[i].first; x <= spans[i].last; x++) {
			rgb[3 * x] = spans[i].r;
			rgb[3 * x + 1] = spans[i].g;
			rgb[3 * x + 2] = spans[i].b;
		}
	}
}

/* A frame whose every value depends on seed, so frames differ. */
static struct sensor_sample make_sample(int seed, int has_image,
					const uint8_t *rgb)
{
	struct sensor_sample s;
	int i;

	memset(&s, 0, sizeof(s));
	for (i = 0; i < HAL_IR_COUNT; i++)
		s.ir[i] = (uint16_t)((seed * 97 + i * 455) % (HAL_IR_MAX + 1));
	s.ir[HAL_IR_BACK] = HAL_IR_MAX;
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		s.sonar_cm[i] = (int16_t)(20 + seed * 3 + i * 70);
	s.sonar_cm[HAL_SONAR_LEFT_90] = HAL_SONAR_NO_ECHO;
	s.has_image = has_image;
	s.image_sequence = (uint32_t)seed;
	s.width_px = WIDTH_PX;
	s.fov_rad = 1.0471976f;
	s.rgb = rgb;
	return s;
}

/* Field by field: struct hal_blob has padding, whose bytes mean nothing. */
static void assert_blobs_equal(const struct hal_camera_frame *a,
			       const struct hal_camera_frame *b)
{
	int c, i;

	for (c = 0; c < HAL_COLOUR_COUNT; c++) {
		assert_int_equal(a->blob_count[c], b->blob_count[c]);
		for (i = 0; i < a->blob_count[c]; i++) {
			const struct hal_blob *x = &a->blobs[c][i];
			const struct hal_blob *y = &b->blobs[c][i];

			assert_int_equal(x->first_px, y->first_px);
			assert_int_equal(x->last_px, y->last_px);
			assert_int_equal(x->width_px, y->width_px);
			assert_true(x->centroid_px == y->centroid_px);
		}
	}
}

/* Everything a firmware can see in a frame. */
static void assert_frames_equal(const struct hal_camera_frame *a,
				const struct hal_camera_frame *b)
{
	assert_int_equal(a->sequence, b->sequence);
	assert_int_equal(a->width_px, b->width_px);
	assert_true(a->fov_rad == b->fov_rad);
	assert_blobs_equal(a, b);
}

static struct sensor_bus *open_bus(size_t robots)
{
	char err[256] = "";
	struct sensor_bus *bus;

	bus = sensor_bus_create(NULL, robots, NULL, NULL, TICK_S, err,
				sizeof(err));
	if (bus == NULL)
		fail_msg("sensor_bus_create: %s", err);
	return bus;
}

static void test_round_trip(void **state)
{
	uint8_t rgb[3 * WIDTH_PX];
	struct sensor_sample s;
	struct sensor_bus *bus = open_bus(3);
	struct hal_camera_frame frame, expected;
	struct blob_params params = blob_params_default();
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar[HAL_SONAR_COUNT];
	hal_t *hal = sensor_bus_hal(bus, 1);
	size_t i;

	(void)state;
	paint(rgb);
	s = make_sample(7, 1, rgb);
	assert_int_equal(sensor_bus_publish(bus, 1, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);

	assert_int_equal(hal_ir_read(hal, ir), HAL_OK);
	assert_memory_equal(ir, s.ir, sizeof(ir));
	assert_int_equal(hal_sonar_read(hal, sonar), HAL_OK);
	assert_memory_equal(sonar, s.sonar_cm, sizeof(sonar));

	assert_int_equal(hal_camera_read(hal, &frame), HAL_OK);
	assert_int_equal(frame.sequence, 7);
	assert_int_equal(frame.width_px, WIDTH_PX);
	assert_true(frame.fov_rad == s.fov_rad);
	/* One blob per painted span, of its colour, exactly over it. */
	for (i = 0; i < sizeof(spans) / sizeof(spans[0]); i++) {
		const struct hal_blob *b = &frame.blobs[span_colour[i]][0];

		assert_int_equal(frame.blob_count[span_colour[i]], 1);
		assert_int_equal(b->first_px, spans[i].first);
		assert_int_equal(b->last_px, spans[i].last);
		assert_int_equal(b->width_px,
				 spans[i].last - spans[i].first + 1);
		assert_true(b->centroid_px ==
			    0.5f * (float)(spans[i].first + spans[i].last));
	}
	/* And the same blobs the shared segmentation makes of the pixels. */
	memset(&expected, 0, sizeof(expected));
	assert_int_equal(blob_segment_line(&params, rgb, WIDTH_PX, &expected),
			 0);
	assert_memory_equal(frame.blob_count, expected.blob_count,
			    sizeof(frame.blob_count));
	assert_blobs_equal(&frame, &expected);
	sensor_bus_destroy(bus);
}

static void test_channels_are_per_robot(void **state)
{
	char name[64];
	uint8_t rgb[3 * WIDTH_PX];
	struct sensor_sample s;
	struct sensor_bus *bus = open_bus(12);
	struct hal_camera_frame frame;
	uint16_t ir[HAL_IR_COUNT];
	size_t i;

	(void)state;
	assert_int_equal(sensor_bus_channel(1, name, sizeof(name)), 0);
	assert_string_equal(name, "KHEPERA1/SENSORS");
	assert_int_equal(sensor_bus_channel(10, name, sizeof(name)), 0);
	assert_string_equal(name, "KHEPERA10/SENSORS");
	assert_int_equal(sensor_bus_channel(10, name, 8), -1);
	assert_string_equal(name, "");

	paint(rgb);
	s = make_sample(3, 1, rgb);
	assert_int_equal(sensor_bus_publish(bus, 1, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	/* Robot 1's frame reached robot 1 and no one else, not even robots
	 * 10 and 11 whose channel names start like robot 1's. */
	for (i = 0; i < 12; i++) {
		hal_t *hal = sensor_bus_hal(bus, i);

		assert_int_equal(hal_ir_read(hal, ir),
				 i == 1 ? HAL_OK : HAL_ERR_STALE);
		assert_int_equal(hal_camera_read(hal, &frame), HAL_OK);
		assert_int_equal(frame.width_px, i == 1 ? WIDTH_PX : 0);
	}

	/* Every robot its own frame, in one delivery. */
	for (i = 0; i < 12; i++) {
		s = make_sample((int)i + 20, 0, NULL);
		assert_int_equal(sensor_bus_publish(bus, i, &s), 0);
	}
	assert_int_equal(sensor_bus_deliver(bus), 12);
	for (i = 0; i < 12; i++) {
		s = make_sample((int)i + 20, 0, NULL);
		assert_int_equal(hal_ir_read(sensor_bus_hal(bus, i), ir),
				 HAL_OK);
		assert_memory_equal(ir, s.ir, sizeof(ir));
	}
	sensor_bus_destroy(bus);
}

/* Past 64 robots the bus spreads them over several LCM instances: robots
 * on either side of each boundary still get their own frames only. */
static void test_channels_are_per_robot_in_a_crowd(void **state)
{
	enum { CROWD = 200 };
	struct sensor_bus *bus = open_bus(CROWD);
	struct sensor_sample s;
	uint16_t ir[HAL_IR_COUNT];
	size_t i;

	(void)state;
	/* Every robot but 1, 4, ..., 199 (67 of them), last robot first. */
	for (i = CROWD; i-- > 0;)
		if (i % 3 != 1) {
			s = make_sample((int)i, 0, NULL);
			assert_int_equal(sensor_bus_publish(bus, i, &s), 0);
		}
	assert_int_equal(sensor_bus_deliver(bus), 133);
	for (i = 0; i < CROWD; i++) {
		hal_t *hal = sensor_bus_hal(bus, i);

		if (i % 3 == 1) {
			assert_int_equal(hal_ir_read(hal, ir), HAL_ERR_STALE);
			continue;
		}
		s = make_sample((int)i, 0, NULL);
		assert_int_equal(hal_ir_read(hal, ir), HAL_OK);
		assert_memory_equal(ir, s.ir, sizeof(ir));
	}
	sensor_bus_destroy(bus);
}

static void test_stale_reads(void **state)
{
	static const uint16_t zero_ir[HAL_IR_COUNT];
	static const int16_t zero_sonar[HAL_SONAR_COUNT];
	struct sensor_bus *bus = open_bus(1);
	hal_t *hal = sensor_bus_hal(bus, 0);
	struct sensor_sample s = make_sample(5, 0, NULL);
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar[HAL_SONAR_COUNT];

	(void)state;
	/* Nothing delivered yet: stale, and nothing old left in the buffer. */
	memset(ir, 0xAA, sizeof(ir));
	assert_int_equal(hal_ir_read(hal, ir), HAL_ERR_STALE);
	assert_memory_equal(ir, zero_ir, sizeof(ir));
	memset(sonar, 0xAA, sizeof(sonar));
	assert_int_equal(hal_sonar_read(hal, sonar), HAL_ERR_STALE);
	assert_memory_equal(sonar, zero_sonar, sizeof(sonar));

	assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_ir_read(hal, ir), HAL_OK);
	assert_memory_equal(ir, s.ir, sizeof(ir));
	/* Read once: the second read without a new frame is stale. */
	assert_int_equal(hal_ir_read(hal, ir), HAL_ERR_STALE);
	assert_memory_equal(ir, zero_ir, sizeof(ir));
	/* Each sensor keeps its own freshness. */
	assert_int_equal(hal_sonar_read(hal, sonar), HAL_OK);
	assert_memory_equal(sonar, s.sonar_cm, sizeof(sonar));
	assert_int_equal(hal_sonar_read(hal, sonar), HAL_ERR_STALE);
	assert_memory_equal(sonar, zero_sonar, sizeof(sonar));

	/* A delivery with nothing published refreshes nothing. */
	assert_int_equal(sensor_bus_deliver(bus), 0);
	assert_int_equal(hal_ir_read(hal, ir), HAL_ERR_STALE);

	s = make_sample(6, 0, NULL);
	assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_ir_read(hal, ir), HAL_OK);
	assert_memory_equal(ir, s.ir, sizeof(ir));
	sensor_bus_destroy(bus);
}

static void test_camera_keeps_newest_frame(void **state)
{
	uint8_t rgb[3 * WIDTH_PX];
	struct sensor_bus *bus = open_bus(1);
	hal_t *hal = sensor_bus_hal(bus, 0);
	struct hal_camera_frame frame, again;
	struct sensor_sample s;
	int c;

	(void)state;
	/* Before any image: an empty frame, and that is not an error. */
	memset(&frame, 0xAA, sizeof(frame));
	assert_int_equal(hal_camera_read(hal, &frame), HAL_OK);
	assert_int_equal(frame.width_px, 0);
	assert_int_equal(frame.sequence, 0);
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		assert_int_equal(frame.blob_count[c], 0);

	paint(rgb);
	s = make_sample(41, 1, rgb);
	assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_camera_read(hal, &frame), HAL_OK);
	assert_int_equal(frame.sequence, 41);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);

	/* A frame without an image leaves the camera's frame as it was and
	 * reading it again is still HAL_OK, with the same sequence. */
	s = make_sample(42, 0, NULL);
	assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_camera_read(hal, &again), HAL_OK);
	assert_frames_equal(&again, &frame);

	/* A new image of an empty grey line replaces it. */
	memset(rgb, 110, sizeof(rgb));
	s = make_sample(43, 1, rgb);
	assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_camera_read(hal, &frame), HAL_OK);
	assert_int_equal(frame.sequence, 43);
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		assert_int_equal(frame.blob_count[c], 0);
	sensor_bus_destroy(bus);
}

/* More frames than LCM's default per-subscription queue (30) between two
 * deliveries: all arrive, in order, and the last one wins. */
static void test_every_queued_frame_arrives(void **state)
{
	struct sensor_bus *bus = open_bus(2);
	struct sensor_sample s;
	uint16_t ir[HAL_IR_COUNT];
	int i;

	(void)state;
	for (i = 0; i < 40; i++) {
		s = make_sample(i, 0, NULL);
		assert_int_equal(sensor_bus_publish(bus, 0, &s), 0);
	}
	assert_int_equal(sensor_bus_deliver(bus), 40);
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 0), ir), HAL_OK);
	assert_memory_equal(ir, s.ir, sizeof(ir));
	assert_int_equal(sensor_bus_deliver(bus), 0);
	sensor_bus_destroy(bus);
}

static void expect_create_fails(const char *url, size_t robots,
				const char *log_path, double tick_s,
				const char *reason_part)
{
	char err[256];

	memset(err, 0, sizeof(err));
	assert_null(sensor_bus_create(url, robots, log_path, NULL, tick_s, err,
				      sizeof(err)));
	if (strstr(err, reason_part) == NULL)
		fail_msg("error \"%s\" does not say \"%s\"", err, reason_part);
}

static void test_bad_create_fails_with_a_message(void **state)
{
	(void)state;
	expect_create_fails("memq", 2, NULL, TICK_S, "memq");
	expect_create_fails("", 2, NULL, TICK_S, "URL");
	expect_create_fails("nosuchprovider://", 2, NULL, TICK_S,
			    "nosuchprovider://");
	expect_create_fails("udpm://300.0.0.1:7667", 2, NULL, TICK_S,
			    "udpm://300.0.0.1:7667");
	/* LCM makes this one without a descriptor to poll; using it would
	 * abort in select(). Nothing listens on port 1 of the loopback. */
	expect_create_fails("tcpq://127.0.0.1:1", 2, NULL, TICK_S,
			    "without a usable connection");
	expect_create_fails(NULL, 0, NULL, TICK_S, "0 robots");
	expect_create_fails(NULL, 2, NULL, 0.0, "tick");
	expect_create_fails(NULL, 2, NULL, -1.0, "tick");
	expect_create_fails(NULL, 2, "/nonexistent-dir/x/run.lcmlog", TICK_S,
			    "/nonexistent-dir/x/run.lcmlog");
	/* NULL err is allowed: the failure is still a NULL bus. */
	assert_null(sensor_bus_create("bad", 2, NULL, NULL, TICK_S, NULL, 0));
}

static void expect_publish_fails(struct sensor_bus *bus, size_t robot,
				 const struct sensor_sample *s,
				 const char *reason_part)
{
	assert_int_equal(sensor_bus_publish(bus, robot, s), -1);
	if (strstr(sensor_bus_error(bus), reason_part) == NULL)
		fail_msg("error \"%s\" does not say \"%s\"",
			 sensor_bus_error(bus), reason_part);
}

static void test_publish_rejects_what_hal_forbids(void **state)
{
	struct sensor_bus *bus = open_bus(2);
	struct sensor_sample s, good = make_sample(1, 0, NULL);
	uint16_t ir[HAL_IR_COUNT];

	(void)state;
	s = good;
	s.ir[HAL_IR_LEFT_45] = HAL_IR_MAX + 1;
	expect_publish_fails(bus, 0, &s, "IR sensor 2");
	s = good;
	s.sonar_cm[HAL_SONAR_FRONT] = -2;
	expect_publish_fails(bus, 0, &s, "sonar 2");
	s = good;
	s.has_image = 1;
	s.rgb = NULL;
	expect_publish_fails(bus, 0, &s, "without pixels");
	expect_publish_fails(bus, 2, &good, "robot 2");
	expect_publish_fails(bus, 0, NULL, "no sample");
	sensor_bus_set_time(bus, NAN);
	expect_publish_fails(bus, 0, &good, "time");
	assert_int_equal(sensor_bus_publish(NULL, 0, &good), -1);

	/* Nothing of it was sent. */
	assert_int_equal(sensor_bus_deliver(bus), 0);
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 0), ir),
			 HAL_ERR_STALE);

	/* And a good frame still goes through; errors are cleared. */
	sensor_bus_set_time(bus, 1.0);
	assert_int_equal(sensor_bus_publish(bus, 0, &good), 0);
	assert_string_equal(sensor_bus_error(bus), "");
	assert_int_equal(sensor_bus_deliver(bus), 1);
	assert_int_equal(hal_ir_read(sensor_bus_hal(bus, 0), ir), HAL_OK);
	assert_int_equal(sensor_bus_deliver(NULL), -1);
	sensor_bus_destroy(bus);
	sensor_bus_destroy(NULL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_channels_are_per_robot),
		cmocka_unit_test(test_channels_are_per_robot_in_a_crowd),
		cmocka_unit_test(test_stale_reads),
		cmocka_unit_test(test_camera_keeps_newest_frame),
		cmocka_unit_test(test_every_queued_frame_arrives),
		cmocka_unit_test(test_bad_create_fails_with_a_message),
		cmocka_unit_test(test_publish_rejects_what_hal_forbids),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
