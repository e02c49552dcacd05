/*
 * world_test_scenario.h - scenarios built in code for the world's tests:
 * scenario_new()'s defaults with the sizes and poses the tests need, no
 * YAML file.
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

#endif /* WORLD_TEST_SCENARIO_H */
