/*
 * scenario_fixture.c - see scenario_fixture.h.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario_fixture.h"

void fixture_write(char *path, size_t len, const char *name, const char *text)
{
	FILE *f;
	int n = snprintf(path, len, "%s/%s.yaml", SCENARIO_TEST_TMP, name);

	assert_true(n > 0 && (size_t)n < len);
	f = fopen(path, "wb");
	if (!f)
		fail_msg("cannot write %s", path);
	assert_int_equal(fwrite(text, 1, strlen(text), f), strlen(text));
	assert_int_equal(fclose(f), 0);
}

struct scenario *fixture_load(const char *name, const char *text)
{
	struct scenario_error err;
	struct scenario *sc;
	char path[512], msg[1024];

	fixture_write(path, sizeof(path), name, text);
	sc = scenario_load(path, &err);
	if (!sc)
		fail_msg("%s", scenario_error_format(&err, msg, sizeof(msg)));
	return sc;
}

/* Distance from a point to a wall's rectangle, written out the long way
 * (corners and edges) rather than as the library does it. */
static double wall_gap(const struct scenario_wall *w, double x, double y)
{
	double dx = w->x1 - w->x0, dy = w->y1 - w->y0;
	double len = sqrt(dx * dx + dy * dy);
	double t = ((x - w->x0) * dx + (y - w->y0) * dy) / (len * len);
	double nx = -dy / len, ny = dx / len;
	double off = (x - w->x0) * nx + (y - w->y0) * ny;
	double half = 0.5 * w->thickness, best = INFINITY;
	int s, e;

	if (t >= 0.0 && t <= 1.0 && fabs(off) <= half)
		return 0.0;
	if (t >= 0.0 && t <= 1.0)
		return fabs(off) - half;
	for (e = 0; e < 2; e++) {
		double ex = e ? w->x1 : w->x0, ey = e ? w->y1 : w->y0;
		double across = (x - ex) * nx + (y - ey) * ny;

		/* Beyond an end: the end edge, or one of its corners. */
		if (fabs(across) <= half) {
			double d = fabs((x - ex) * dx + (y - ey) * dy) / len;

			if (d < best)
				best = d;
		}
		for (s = -1; s <= 1; s += 2) {
			double cx = ex + s * half * nx, cy = ey + s * half * ny;
			double d = hypot(x - cx, y - cy);

			if (d < best)
				best = d;
		}
	}
	return best;
}

static double block_gap(const struct scenario_block *b, double x, double y)
{
	double cx = x < b->x0 ? b->x0 : (x > b->x1 ? b->x1 : x);
	double cy = y < b->y0 ? b->y0 : (y > b->y1 ? b->y1 : y);

	return hypot(x - cx, y - cy);
}

void fixture_assert_clear(const struct scenario *sc, double gap)
{
	const double r = KHEPERA_RADIUS_M;
	size_t i, j;

	assert_non_null(sc->robots.poses);
	for (i = 0; i < sc->robots.count; i++) {
		const struct scenario_pose *p = &sc->robots.poses[i];

		assert_true(isfinite(p->x) && isfinite(p->y));
		assert_true(p->yaw >= -FIXTURE_PI && p->yaw <= FIXTURE_PI);
		assert_true(p->x - r >= 0.0 && p->x + r <= sc->arena.width);
		assert_true(p->y - r >= 0.0 && p->y + r <= sc->arena.height);
		for (j = 0; j < sc->wall_count; j++)
			if (wall_gap(&sc->walls[j], p->x, p->y) < r + gap)
				fail_msg("robot %zu at (%g, %g) touches wall "
					 "%zu",
					 i, p->x, p->y, j);
		for (j = 0; j < sc->block_count; j++)
			if (block_gap(&sc->blocks[j], p->x, p->y) < r + gap)
				fail_msg("robot %zu at (%g, %g) touches block "
					 "%zu",
					 i, p->x, p->y, j);
		if (hypot(p->x - sc->home.x, p->y - sc->home.y) <
		    r + sc->home.radius + gap)
			fail_msg("robot %zu touches Home", i);
		if (hypot(p->x - sc->object.x, p->y - sc->object.y) <
		    r + sc->object.radius + gap)
			fail_msg("robot %zu touches the object", i);
		for (j = 0; j < i; j++) {
			const struct scenario_pose *q = &sc->robots.poses[j];

			if (hypot(p->x - q->x, p->y - q->y) < 2 * r + gap)
				fail_msg("robots %zu and %zu touch", j, i);
		}
	}
}

void fixture_assert_in_start_area(const struct scenario *sc)
{
	const double r = KHEPERA_RADIUS_M;
	size_t i;

	for (i = 0; i < sc->robots.count; i++) {
		const struct scenario_pose *p = &sc->robots.poses[i];

		assert_true(p->x - r >= sc->robots.start_area.x0);
		assert_true(p->x + r <= sc->robots.start_area.x1);
		assert_true(p->y - r >= sc->robots.start_area.y0);
		assert_true(p->y + r <= sc->robots.start_area.y1);
	}
}

void fixture_expect_error_at_path(const char *path, int line, int column,
				  const char *needle)
{
	struct scenario_error err;
	struct scenario *sc;
	char msg[1024];

	memset(&err, 0, sizeof(err));
	sc = scenario_load(path, &err);
	if (sc) {
		scenario_free(sc);
		fail_msg("%s loaded, but should fail with \"%s\"", path,
			 needle);
	}
	scenario_error_format(&err, msg, sizeof(msg));
	if (err.line != line || err.column != column ||
	    !strstr(err.message, needle))
		fail_msg("got   %s\nwant  %d:%d: ...%s...", msg, line, column,
			 needle);
	assert_string_equal(err.file, path);
}

void fixture_expect_error(const char *name, const char *yaml, int line,
			  int column, const char *needle)
{
	char path[512];

	fixture_write(path, sizeof(path), name, yaml);
	fixture_expect_error_at_path(path, line, column, needle);
}
