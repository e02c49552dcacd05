/*
 * scenario_read_robots.c - the robots section: a count and a start area
 * the robots are scattered in, or a list of explicit poses.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "scenario_error.h"
#include "scenario_read_parts.h"

#define ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

enum robots_key { ROBOTS_COUNT, ROBOTS_START_AREA, ROBOTS_POSES, ROBOTS_KEYS };

static int read_start_area(struct yaml_ctx *ctx, const struct yaml_entry *area,
			   struct scenario *sc)
{
	static const char *const keys[] = { "min", "max" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	struct scenario_src where = yaml_src(area->key);
	double lo[2], hi[2];

	if (yaml_map_read(ctx, area->value, "robots.start_area", keys,
			  ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], "robots.start_area", "min", where) ||
	    yaml_require(ctx, &e[1], "robots.start_area", "max", where) ||
	    yaml_read_point(ctx, e[0].value, "robots.start_area.min", lo) ||
	    yaml_read_point(ctx, e[1].value, "robots.start_area.max", hi))
		return -1;
	sc->robots.start_area.x0 = lo[0];
	sc->robots.start_area.y0 = lo[1];
	sc->robots.start_area.x1 = hi[0];
	sc->robots.start_area.y1 = hi[1];
	sc->robots.start_area.src = where;
	return 0;
}

static int read_pose(struct yaml_ctx *ctx, yaml_node_t *node, size_t index,
		     struct scenario_pose *pose)
{
	static const char *const keys[] = { "position", "heading" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	char what[40], key_what[64];
	double xy[2], heading_deg = 0.0;

	snprintf(what, sizeof(what), "robots.poses[%zu]", index);
	if (yaml_map_read(ctx, node, what, keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], what, "position", yaml_src(node)))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.position", what);
	if (yaml_read_point(ctx, e[0].value, key_what, xy))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.heading", what);
	if (e[1].value &&
	    yaml_read_number(ctx, e[1].value, key_what, &scenario_range_heading,
			     &heading_deg))
		return -1;
	pose->x = xy[0];
	pose->y = xy[1];
	/* remainder() wraps exactly into [-180, 180]. */
	pose->yaw = remainder(heading_deg, 360.0) * SCENARIO_DEG_TO_RAD;
	pose->src = yaml_src(node);
	return 0;
}

static int read_poses(struct yaml_ctx *ctx, const struct yaml_entry *poses,
		      struct scenario *sc)
{
	struct scenario_pose *list;
	size_t count, i;

	if (yaml_read_list(ctx, poses->value, "robots.poses", &count))
		return -1;
	if (!count || count > SCENARIO_MAX_ROBOTS)
		return scenario_error_set(ctx->err, ctx->file,
					  yaml_src(poses->value),
					  "robots.poses must list 1 to %d "
					  "poses, not %zu",
					  SCENARIO_MAX_ROBOTS, count);
	list = calloc(count, sizeof(*list));
	if (!list)
		return scenario_error_set(ctx->err, ctx->file,
					  yaml_src(poses->value),
					  "out of memory");
	sc->robots.poses = list;
	for (i = 0; i < count; i++)
		if (read_pose(ctx, yaml_list_item(ctx, poses->value, i), i,
			      &list[i]))
			return -1;
	sc->robots.count = count;
	sc->robots.explicit_poses = 1;
	return 0;
}

int scenario_read_robots(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[ROBOTS_KEYS] = { "count", "start_area",
						       "poses" };
	struct yaml_entry e[ROBOTS_KEYS];
	long long count = 0;

	if (yaml_map_read(ctx, node, "robots", keys, ROBOTS_KEYS, e))
		return -1;
	if (e[ROBOTS_START_AREA].value && e[ROBOTS_POSES].value)
		return scenario_error_set(ctx->err, ctx->file,
					  yaml_src(e[ROBOTS_POSES].key),
					  "robots: give either start_area or "
					  "poses, not both");
	if (!e[ROBOTS_START_AREA].value && !e[ROBOTS_POSES].value)
		return scenario_error_set(ctx->err, ctx->file, where,
					  "robots: missing required key "
					  "'start_area' (or 'poses')");
	if (e[ROBOTS_COUNT].value) {
		if (yaml_read_integer(ctx, e[ROBOTS_COUNT].value,
				      "robots.count", &scenario_range_robots,
				      &count))
			return -1;
		sc->robots.count_src = yaml_src(e[ROBOTS_COUNT].value);
	} else if (e[ROBOTS_POSES].value) {
		/* The poses list is what sets the count then. */
		sc->robots.count_src = yaml_src(e[ROBOTS_POSES].value);
	}

	if (e[ROBOTS_POSES].value) {
		if (read_poses(ctx, &e[ROBOTS_POSES], sc))
			return -1;
		if (e[ROBOTS_COUNT].value && (size_t)count != sc->robots.count)
			return scenario_error_set(ctx->err, ctx->file,
						  sc->robots.count_src,
						  "robots.count is %lld but "
						  "robots.poses lists %zu poses",
						  count, sc->robots.count);
		return 0;
	}

	if (yaml_require(ctx, &e[ROBOTS_COUNT], "robots", "count", where) ||
	    read_start_area(ctx, &e[ROBOTS_START_AREA], sc))
		return -1;
	sc->robots.count = (size_t)count;
	sc->robots.explicit_poses = 0;
	return 0;
}
