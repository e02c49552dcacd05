/*
 * test_bus_log.c - --lcm-log: every published sensor message is also in an
 * LCM event log, on its robot's channel, stamped with the simulated time,
 * and decodes back to what was published.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <lcm/eventlog.h>

#include "bus/sensor_bus.h"
#include "khepera_sensors_t.h"

#ifndef BUS_LOG_DIR
#error "BUS_LOG_DIR must name a writable folder (set by CMake)"
#endif

#define WIDTH_PX 16

struct published {
	size_t robot;
	double time_s;
	int64_t utime;
	struct sensor_sample s;
};

static uint8_t line[3 * WIDTH_PX];

/* Three frames: two robots, with and without an image, at three times. */
static void make_frames(struct published out[3])
{
	int i, k;

	for (i = 0; i < 3 * WIDTH_PX; i++)
		line[i] = (uint8_t)(i * 7);
	memset(out, 0, 3 * sizeof(out[0]));
	for (k = 0; k < 3; k++) {
		struct sensor_sample *s = &out[k].s;

		for (i = 0; i < HAL_IR_COUNT; i++)
			s->ir[i] = (uint16_t)(100 * k + i);
		for (i = 0; i < HAL_SONAR_COUNT; i++)
			s->sonar_cm[i] =
				(int16_t)(k == 1 ? HAL_SONAR_NO_ECHO : 30 + i);
		s->fov_rad = 0.9f;
	}
	out[0].robot = 0;
	out[0].time_s = 0.0;
	out[0].utime = 0;
	out[0].s.has_image = 1;
	out[0].s.image_sequence = 1;
	out[0].s.width_px = WIDTH_PX;
	out[0].s.rgb = line;

	out[1].robot = 1;
	out[1].time_s = 0.25;
	out[1].utime = 250000;

	out[2].robot = 0;
	out[2].time_s = 1234.567891;
	out[2].utime = 1234567891;
	out[2].s.has_image = 1;
	out[2].s.image_sequence = 4000000000u; /* above INT32_MAX on purpose */
	out[2].s.width_px = WIDTH_PX;
	out[2].s.rgb = line;
}

static void check_event(const lcm_eventlog_event_t *ev,
			const struct published *p)
{
	char channel[64];
	khepera_sensors_t msg;
	int i;

	assert_int_equal(sensor_bus_channel(p->robot, channel, sizeof(channel)),
			 0);
	assert_int_equal(ev->channellen, (int32_t)strlen(channel));
	assert_memory_equal(ev->channel, channel, strlen(channel));
	assert_int_equal(ev->timestamp, p->utime);

	memset(&msg, 0, sizeof(msg));
	assert_int_equal(khepera_sensors_t_decode(ev->data, 0, ev->datalen,
						  &msg),
			 ev->datalen);
	assert_int_equal(msg.utime, p->utime);
	assert_int_equal(msg.robot, (int32_t)p->robot);
	for (i = 0; i < HAL_IR_COUNT; i++)
		assert_int_equal(msg.ir[i], p->s.ir[i]);
	for (i = 0; i < HAL_SONAR_COUNT; i++)
		assert_int_equal(msg.sonar_cm[i], p->s.sonar_cm[i]);
	assert_int_equal(msg.has_image != 0, p->s.has_image != 0);
	assert_true(msg.fov_rad == p->s.fov_rad);
	if (p->s.has_image) {
		uint32_t sequence;

		memcpy(&sequence, &msg.image_sequence, sizeof(sequence));
		assert_int_equal(sequence, p->s.image_sequence);
		assert_int_equal(msg.width_px, WIDTH_PX);
		assert_int_equal(msg.rgb_len, 3 * WIDTH_PX);
		assert_memory_equal(msg.rgb, line, 3 * WIDTH_PX);
	} else {
		assert_int_equal(msg.rgb_len, 0);
	}
	khepera_sensors_t_decode_cleanup(&msg);
}

static void test_log_round_trip(void **state)
{
	const char *path = BUS_LOG_DIR "/test_bus_log.lcmlog";
	struct published frames[3];
	struct sensor_sample bad;
	struct sensor_bus *bus;
	lcm_eventlog_t *log;
	lcm_eventlog_event_t *ev;
	char err[256] = "";
	int k;

	(void)state;
	make_frames(frames);
	remove(path);
	bus = sensor_bus_create(NULL, 2, path, NULL, 0.05, err, sizeof(err));
	if (bus == NULL)
		fail_msg("sensor_bus_create: %s", err);
	for (k = 0; k < 3; k++) {
		sensor_bus_set_time(bus, frames[k].time_s);
		assert_int_equal(sensor_bus_publish(bus, frames[k].robot,
						    &frames[k].s),
				 0);
		/* A refused frame never reaches the log. */
		bad = frames[k].s;
		bad.ir[0] = HAL_IR_MAX + 1;
		assert_int_equal(sensor_bus_publish(bus, 0, &bad), -1);
		assert_int_equal(sensor_bus_deliver(bus), 1);
	}
	sensor_bus_destroy(bus);

	log = lcm_eventlog_create(path, "r");
	assert_non_null(log);
	for (k = 0; k < 3; k++) {
		ev = lcm_eventlog_read_next_event(log);
		assert_non_null(ev);
		assert_int_equal(ev->eventnum, k);
		check_event(ev, &frames[k]);
		lcm_eventlog_free_event(ev);
	}
	assert_null(lcm_eventlog_read_next_event(log));
	lcm_eventlog_destroy(log);
	remove(path);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_log_round_trip),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
