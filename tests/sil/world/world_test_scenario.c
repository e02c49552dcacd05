/*
 * world_test_scenario.c - see world_test_scenario.h.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "world_test_scenario.h"

struct scenario *wts_new(double width, double height, size_t robots)
{
	struct scenario *sc = scenario_new();
	size_t i;

	assert_non_null(sc);
	sc->robots.poses = calloc(robots ? robots : 1,
				  sizeof(*sc->robots.poses));
	assert_non_null(sc->robots.poses);
	strcpy(sc->name, "world-test");
	sc->arena.width = width;
	sc->arena.height = height;
	sc->home.x = width - 0.5;
	sc->home.y = height - 0.5;
	sc->object.x = width - 0.5;
	sc->object.y = 0.5;
	sc->robots.count = robots;
	sc->robots.explicit_poses = 1;
	for (i = 0; i < robots; i++) {
		sc->robots.poses[i].x = 1.0;
		sc->robots.poses[i].y = 1.0;
	}
	return sc;
}

void wts_add_wall(struct scenario *sc, double x0, double y0, double x1,
		  double y1)
{
	struct scenario_wall *walls =
		realloc(sc->walls, (sc->wall_count + 1) * sizeof(*walls));
	struct scenario_wall *w;

	assert_non_null(walls);
	sc->walls = walls;
	w = &walls[sc->wall_count++];
	memset(w, 0, sizeof(*w));
	w->x0 = x0;
	w->y0 = y0;
	w->x1 = x1;
	w->y1 = y1;
	w->thickness = 0.05;
	w->height = 0.2;
}

void wts_free(struct scenario *sc)
{
	scenario_free(sc);
}

struct world *wts_make_world(const struct scenario *sc)
{
	char err[256] = "";
	struct world *w = world_create(sc, err, sizeof(err));

	if (!w)
		fail_msg("world_create: %s", err);
	return w;
}

void wts_run(struct world *w, double seconds)
{
	int steps = (int)lround(seconds / WTS_DT), i;

	for (i = 0; i < steps; i++)
		world_step(w, WTS_DT);
}

int wts_setup_one_robot(void **state)
{
	static struct wts_fixture f;

	f.sc = wts_new(10.0, 10.0, 1);
	f.sc->robots.poses[0].x = 2.0;
	f.sc->robots.poses[0].y = 5.0;
	f.sc->robots.poses[0].yaw = 0.0;
	f.w = wts_make_world(f.sc);
	*state = &f;
	return 0;
}

int wts_teardown(void **state)
{
	struct wts_fixture *f = *state;

	world_destroy(f->w);
	wts_free(f->sc);
	return 0;
}
