/*
 * bus_bench.c - what one sensor frame costs on the bus: microseconds per
 * message published and delivered (decoded, and with an image segmented)
 * for 16 and 1024 robots over memq://. Not a test: it reads the wall clock.
 *
 * Usage: bus_bench [MESSAGES]   (messages per measurement, default 200000)
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sensor_bus.h"

#define WIDTH_PX 64 /* the scenarios' default camera width */

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void set_px(uint8_t *px, uint8_t r, uint8_t g, uint8_t b)
{
	px[0] = r;
	px[1] = g;
	px[2] = b;
}

/* A grey line with a blue object, a red Home and a green robot in it. */
static void paint_line(uint8_t *rgb)
{
	int x;

	for (x = 0; x < WIDTH_PX; x++) {
		uint8_t *px = rgb + 3 * x;

		if (x >= 8 && x < 20)
			set_px(px, 20, 30, 220);
		else if (x >= 30 && x < 36)
			set_px(px, 220, 20, 20);
		else if (x >= 50 && x < 54)
			set_px(px, 30, 200, 40);
		else
			set_px(px, 128, 128, 128);
	}
}

/* One round: every robot publishes one frame, then all are delivered. */
static int round_trip(struct sensor_bus *bus, size_t robots,
		      struct sensor_sample *s, double t)
{
	size_t i;

	sensor_bus_set_time(bus, t);
	for (i = 0; i < robots; i++) {
		s->ir[0] = (uint16_t)(i % 4096);
		if (sensor_bus_publish(bus, i, s) != 0)
			return -1;
	}
	return sensor_bus_deliver(bus) == (int)robots ? 0 : -1;
}

static int bench(size_t robots, long messages, int with_image)
{
	uint8_t rgb[3 * WIDTH_PX];
	struct sensor_sample s;
	struct sensor_bus *bus;
	char err[256];
	double t0, t_created, t_first, t_end;
	long rounds, r, timed;
	int status = -1;

	memset(&s, 0, sizeof(s));
	paint_line(rgb);
	s.has_image = with_image;
	s.width_px = WIDTH_PX;
	s.fov_rad = 1.047f;
	s.rgb = rgb;
	rounds = messages / (long)robots;
	if (rounds < 2)
		rounds = 2;

	t0 = now_s();
	bus = sensor_bus_create(NULL, robots, NULL, NULL, 0.01, err,
				sizeof(err));
	if (bus == NULL) {
		fprintf(stderr, "bus_bench: %s\n", err);
		return -1;
	}
	t_created = now_s();
	/* The first message on each channel makes LCM build that channel's
	 * subscriber list: a one-off cost, reported apart. */
	if (round_trip(bus, robots, &s, 0.0) != 0)
		goto out;
	t_first = now_s();
	for (r = 1; r < rounds; r++) {
		s.image_sequence = (uint32_t)r;
		if (round_trip(bus, robots, &s, 0.01 * (double)r) != 0)
			goto out;
	}
	t_end = now_s();

	timed = (rounds - 1) * (long)robots;
	printf("%5zu robots, %-8s: %7.3f us/message (%ld messages); "
	       "create %.1f ms, first round %.1f ms\n",
	       robots, with_image ? "image" : "no image",
	       1e6 * (t_end - t_first) / (double)timed, timed,
	       1e3 * (t_created - t0), 1e3 * (t_first - t_created));
	status = 0;
out:
	if (status != 0)
		fprintf(stderr, "bus_bench: %s\n", sensor_bus_error(bus));
	sensor_bus_destroy(bus);
	return status;
}

int main(int argc, char **argv)
{
	static const size_t robot_counts[] = { 16, 1024 };
	long messages = 200000;
	size_t i;

	if (argc > 1) {
		messages = strtol(argv[1], NULL, 10);
		if (messages <= 0) {
			fprintf(stderr, "usage: bus_bench [MESSAGES]\n");
			return 2;
		}
	}
	printf("sensor bus over memq://, %d px line camera, "
	       "publish + deliver per message\n",
	       WIDTH_PX);
	for (i = 0; i < sizeof(robot_counts) / sizeof(robot_counts[0]); i++) {
		if (bench(robot_counts[i], messages, 1) != 0 ||
		    bench(robot_counts[i], messages, 0) != 0)
			return 1;
	}
	return 0;
}
