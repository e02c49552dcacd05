/*
 * scenario_place.c - the robot count and where the robots start.
 *
 * Placement is rejection sampling: each robot in turn draws positions
 * uniformly in the start area (its whole body inside) from a splitmix64
 * stream seeded by the seed alone, and keeps the first one clear of walls,
 * blocks, Home, the object and the robots already placed by
 * SCENARIO_PLACE_CLEARANCE_M. Robots are drawn in order, so the first k
 * poses of a seed do not depend on how many robots follow.
 */
#include <math.h>
#include <stdlib.h>

#include "prng.h"
#include "scenario/scenario.h"
#include "scenario_error.h"
#include "scenario_faults.h"
#include "scenario_geometry.h"
#include "scenario_limits.h"

/* Fixed salt so that seed 0 does not start the stream at state 0. */
#define PLACE_SALT UINT64_C(0x6b6865706572612d)

int scenario_set_robot_count(struct scenario *sc, size_t n,
			     struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	size_t room;

	if (!sc)
		return scenario_error_set(err, "", nowhere, "no scenario");
	if (n < 1 || n > SCENARIO_MAX_ROBOTS)
		return scenario_error_set(err, sc->path, nowhere,
					  "the robot count must be 1 to %d, "
					  "not %zu",
					  SCENARIO_MAX_ROBOTS, n);
	/* A fault of a robot the run will not have is an error, not a
	 * fault quietly dropped. */
	if (scenario_faults_check(sc, n, err))
		return -1;
	if (sc->robots.explicit_poses) {
		if (n > sc->robots.count)
			return scenario_error_set(err, sc->path, nowhere,
						  "%zu robots asked for, but "
						  "the scenario gives only %zu "
						  "explicit poses",
						  n, sc->robots.count);
		sc->robots.count = n;
		return 0;
	}
	room = scenario_start_area_capacity(sc);
	if (n > room)
		return scenario_error_set(err, sc->path,
					  sc->robots.start_area.src,
					  "%zu robots asked for, but "
					  "robots.start_area holds at most %zu",
					  n, room);
	/* Poses placed for the old count are void: place again. */
	free(sc->robots.poses);
	sc->robots.poses = NULL;
	sc->robots.count = n;
	return 0;
}

/* 1 when a robot at (x, y) keeps the clearance from everything placed so
 * far (the first placed poses) and from the fixed world. */
static int spot_is_clear(const struct scenario *sc,
			 const struct scenario_pose *poses, size_t placed,
			 double x, double y)
{
	const double r = KHEPERA_RADIUS_M, gap = SCENARIO_PLACE_CLEARANCE_M;
	struct scenario_hit hit;
	size_t i;

	if (scenario_disc_hits_obstacle(sc, x, y, r + gap, &hit))
		return 0;
	if (scenario_discs_overlap(x, y, r + gap, sc->home.x, sc->home.y,
				   sc->home.radius))
		return 0;
	if (scenario_discs_overlap(x, y, r + gap, sc->object.x, sc->object.y,
				   sc->object.radius))
		return 0;
	for (i = 0; i < placed; i++)
		if (scenario_discs_overlap(x, y, r + gap, poses[i].x,
					   poses[i].y, r))
			return 0;
	return 1;
}

static int place_one(const struct scenario *sc, struct scenario_prng *rng,
		     struct scenario_pose *poses, size_t index)
{
	const double r = KHEPERA_RADIUS_M;
	double x0 = sc->robots.start_area.x0 + r;
	double x1 = sc->robots.start_area.x1 - r;
	double y0 = sc->robots.start_area.y0 + r;
	double y1 = sc->robots.start_area.y1 - r;
	int attempt;

	for (attempt = 0; attempt < SCENARIO_PLACE_ATTEMPTS; attempt++) {
		double x = scenario_prng_uniform(rng, x0, x1);
		double y = scenario_prng_uniform(rng, y0, y1);
		/* Drawn every try, so the stream does not depend on which
		 * tries succeed. */
		double yaw = scenario_prng_uniform(rng, -SCENARIO_PI,
						   SCENARIO_PI);

		if (!spot_is_clear(sc, poses, index, x, y))
			continue;
		poses[index].x = x;
		poses[index].y = y;
		poses[index].yaw = yaw;
		poses[index].src = sc->robots.start_area.src;
		return 0;
	}
	return -1;
}

int scenario_place_robots(struct scenario *sc, uint32_t seed,
			  struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	struct scenario_prng rng = { PLACE_SALT ^ seed };
	struct scenario_pose *poses;
	size_t i, n;

	if (!sc)
		return scenario_error_set(err, "", nowhere, "no scenario");
	if (sc->robots.explicit_poses)
		return 0;
	n = sc->robots.count;
	if (n < 1 || n > SCENARIO_MAX_ROBOTS)
		return scenario_error_set(err, sc->path, sc->robots.count_src,
					  "the robot count must be 1 to %d, "
					  "not %zu",
					  SCENARIO_MAX_ROBOTS, n);
	if (!(sc->robots.start_area.x1 - sc->robots.start_area.x0 >=
		      2.0 * KHEPERA_RADIUS_M &&
	      sc->robots.start_area.y1 - sc->robots.start_area.y0 >=
		      2.0 * KHEPERA_RADIUS_M))
		return scenario_error_set(err, sc->path,
					  sc->robots.start_area.src,
					  "robots.start_area is smaller than "
					  "a robot");
	poses = calloc(n, sizeof(*poses));
	if (!poses)
		return scenario_error_set(err, sc->path, nowhere,
					  "out of memory");
	for (i = 0; i < n; i++) {
		if (place_one(sc, &rng, poses, i)) {
			free(poses);
			return scenario_error_set(err, sc->path,
						  sc->robots.start_area.src,
						  "cannot place robot %zu of "
						  "%zu in robots.start_area "
						  "clear of walls, blocks, "
						  "Home, the object and the "
						  "other robots after %d tries: "
						  "enlarge the area or use "
						  "fewer robots",
						  i + 1, n,
						  SCENARIO_PLACE_ATTEMPTS);
		}
	}
	free(sc->robots.poses);
	sc->robots.poses = poses;
	return 0;
}
