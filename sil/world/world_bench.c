/*
 * world_bench.c - what a physics step and a sensor read cost as the swarm
 * grows: open square arenas at the thesis's 0.375 robots per m^2, robots
 * wandering under changing wheel commands. Prints microseconds; not a test.
 *
 * Usage: world_bench [STEPS]   (default 500 timed steps per size)
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "world/world.h"

#define BENCH_DENSITY 0.375 /* robots per m^2 (the thesis's experiments) */
#define BENCH_WARMUP_STEPS 100
#define BENCH_COMMAND_EVERY 50 /* steps between new wheel commands */
#define BENCH_READ_ROUNDS 5

static double now_s(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* An open arena, the robots on a jittered grid, Home and the object in
 * opposite corners; the scenario's documented defaults elsewhere. */
static struct scenario *bench_scenario(size_t n, struct world_rng *rng)
{
	struct scenario *sc = scenario_new();
	double side = sqrt((double)n / BENCH_DENSITY);
	size_t per_row = (size_t)ceil(sqrt((double)n)), i;
	double cell = (side - 2.0) / (double)per_row;

	if (!sc)
		return NULL;
	sc->robots.poses = calloc(n, sizeof(*sc->robots.poses));
	if (!sc->robots.poses) {
		scenario_free(sc);
		return NULL;
	}
	snprintf(sc->name, sizeof(sc->name), "open-%zu", n);
	sc->arena.width = side;
	sc->arena.height = side;
	sc->home.x = 0.5;
	sc->home.y = 0.5;
	sc->object.x = side - 0.5;
	sc->object.y = side - 0.5;
	sc->robots.count = n;
	sc->robots.explicit_poses = 1;
	for (i = 0; i < n; i++) {
		struct scenario_pose *p = &sc->robots.poses[i];
		double jitter = 0.25 * cell;

		p->x = 1.0 + cell * ((double)(i % per_row) + 0.5) +
		       jitter * (world_rng_uniform(rng) - 0.5);
		p->y = 1.0 + cell * ((double)(i / per_row) + 0.5) +
		       jitter * (world_rng_uniform(rng) - 0.5);
		p->yaw = 6.283185307179586 * world_rng_uniform(rng);
	}
	return sc;
}

/* Cruise with a random bend, like a wandering firmware would. */
static void command_all(struct world *w, size_t n, struct world_rng *rng)
{
	size_t i;

	for (i = 0; i < n; i++) {
		int base = 300 + (int)(140.0 * world_rng_uniform(rng));
		int bend = (int)(200.0 * (world_rng_uniform(rng) - 0.5));

		world_set_wheels(w, i, (int16_t)(base - bend),
				 (int16_t)(base + bend));
	}
}

static int bench_one(size_t n, int steps)
{
	struct world_rng rng;
	struct scenario *sc;
	struct world *w;
	char err[256];
	double t0, step_us, read_us, dt;
	unsigned long checksum = 0;
	int s, round;
	size_t i;

	world_rng_seed(&rng, 42 + n);
	sc = bench_scenario(n, &rng);
	if (!sc) {
		fprintf(stderr, "world_bench: out of memory\n");
		return -1;
	}
	w = world_create(sc, err, sizeof(err));
	if (!w) {
		fprintf(stderr, "world_bench: %s\n", err);
		scenario_free(sc);
		return -1;
	}
	dt = sc->sim.physics_step_s;
	for (s = 0; s < BENCH_WARMUP_STEPS; s++) {
		if (s % BENCH_COMMAND_EVERY == 0)
			command_all(w, n, &rng);
		world_step(w, dt);
	}
	t0 = now_s();
	for (s = 0; s < steps; s++) {
		if (s % BENCH_COMMAND_EVERY == 0)
			command_all(w, n, &rng);
		world_step(w, dt);
	}
	step_us = 1e6 * (now_s() - t0) / steps;

	t0 = now_s();
	for (round = 0; round < BENCH_READ_ROUNDS; round++) {
		for (i = 0; i < n; i++) {
			uint16_t ir[HAL_IR_COUNT];
			int16_t sonar[HAL_SONAR_COUNT];

			world_read_ir(w, i, &rng, ir);
			world_read_sonar(w, i, &rng, sonar);
			checksum += ir[HAL_IR_FRONT_LEFT] +
				    (unsigned long)(sonar[HAL_SONAR_FRONT] + 1);
		}
	}
	read_us = 1e6 * (now_s() - t0) / (double)(BENCH_READ_ROUNDS * n);

	printf("%5zu robots %5.1f m side %8.1f us/step %5.2f us/robot-step"
	       " (%4.0f us/robot/sim-s) %5.2f us/IR+sonar read  [%lu]\n",
	       n, sc->arena.width, step_us, step_us / (double)n,
	       step_us / (double)n / dt, read_us, checksum);
	world_destroy(w);
	scenario_free(sc);
	return 0;
}

int main(int argc, char **argv)
{
	static const size_t sizes[] = { 16, 64, 256, 1024 };
	int steps = 500;
	size_t i;

	if (argc > 1)
		steps = atoi(argv[1]);
	if (steps <= 0) {
		fprintf(stderr, "usage: world_bench [STEPS]\n");
		return 2;
	}
	printf("world_bench: %d physics steps of 0.01 s per size, %d IR+sonar"
	       " reads per robot, %.3f robots per m^2\n",
	       steps, BENCH_READ_ROUNDS, BENCH_DENSITY);
	for (i = 0; i < sizeof(sizes) / sizeof(sizes[0]); i++)
		if (bench_one(sizes[i], steps))
			return 1;
	return 0;
}
