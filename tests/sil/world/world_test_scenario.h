/*
 * world_test_scenario.h - scenarios built in code for the world's tests:
 * scenario_new()'s defaults with the sizes and poses the tests need, no
 * YAML file; the one-robot fixture and the stepping the tests share.
 */
#ifndef WORLD_TEST_SCENARIO_H
#define WORLD_TEST_SCENARIO_H

#include <stddef.h>

#include "scenario/scenario.h"
#include "world/world.h"

/*
 * An open width x height arena with robots robots, all at (1, 1) yaw 0
 * until the test places them, Home at (width - 0.5, height - 0.5) and the
 * object at (width - 0.5, 0.5). Never NULL (aborts the test when out of
 * memory). Free with wts_free().
 */
struct scenario *wts_new(double width, double height, size_t robots);

/* Add a wall segment of thickness 0.05 and height 0.2. */
void wts_add_wall(struct scenario *sc, double x0, double y0, double x1,
		  double y1);

void wts_free(struct scenario *sc);

/*
 * The world of scenario sc (world_create()). Never NULL: fails the test
 * with world_create()'s message. The caller owns the world (world_destroy())
 * and sc, which must outlive the world.
 */
struct world *wts_make_world(const struct scenario *sc);

/* The tests' physics step: the simulator's default, 10 ms; the _25ms
 * builds of the drive and object tests use 25 ms, a coarser step a
 * scenario may choose. */
#ifndef WTS_DT
#define WTS_DT 0.01
#endif

/* Advance w by seconds of simulated time, rounded to whole WTS_DT steps. */
void wts_run(struct world *w, double seconds);

/*
 * A CMocka fixture: one robot at (2, 5) facing +x in an open 10 m x 10 m
 * arena (wts_new()), its world made. wts_setup_one_robot() points *state
 * at it; wts_teardown() frees both.
 */
struct wts_fixture {
	struct scenario *sc;
	struct world *w;
};

int wts_setup_one_robot(void **state);
int wts_teardown(void **state);

#endif /* WORLD_TEST_SCENARIO_H */
