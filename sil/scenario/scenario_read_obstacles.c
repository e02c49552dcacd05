/*
 * scenario_read_obstacles.c - the walls and blocks lists. A wall or block
 * without its own height (or thickness) takes the arena's.
 */
#include <stdio.h>
#include <stdlib.h>

#include "scenario_error.h"
#include "scenario_read_parts.h"

#define ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

/* Room for "walls[<any size_t>]" and then ".thickness" after it. */
#define WHAT_LEN 32
#define KEY_WHAT_LEN 64

static int read_wall(struct yaml_ctx *ctx, yaml_node_t *node, size_t index,
		     const struct scenario *sc, struct scenario_wall *wall)
{
	static const char *const keys[] = { "from", "to", "thickness",
					    "height" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	char what[WHAT_LEN], key_what[KEY_WHAT_LEN];
	double from[2], to[2];

	snprintf(what, sizeof(what), "walls[%zu]", index);
	if (yaml_map_read(ctx, node, what, keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], what, "from", yaml_src(node)) ||
	    yaml_require(ctx, &e[1], what, "to", yaml_src(node)))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.from", what);
	if (yaml_read_point(ctx, e[0].value, key_what, from))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.to", what);
	if (yaml_read_point(ctx, e[1].value, key_what, to))
		return -1;
	wall->thickness = sc->arena.wall_thickness;
	wall->height = sc->arena.wall_height;
	snprintf(key_what, sizeof(key_what), "%s.thickness", what);
	if (e[2].value &&
	    yaml_read_number(ctx, e[2].value, key_what,
			     &scenario_range_thickness, &wall->thickness))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.height", what);
	if (e[3].value &&
	    yaml_read_number(ctx, e[3].value, key_what, &scenario_range_height,
			     &wall->height))
		return -1;
	wall->x0 = from[0];
	wall->y0 = from[1];
	wall->x1 = to[0];
	wall->y1 = to[1];
	wall->src = yaml_src(node);
	return 0;
}

static int read_block(struct yaml_ctx *ctx, yaml_node_t *node, size_t index,
		      const struct scenario *sc, struct scenario_block *block)
{
	static const char *const keys[] = { "min", "max", "height" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	char what[WHAT_LEN], key_what[KEY_WHAT_LEN];
	double lo[2], hi[2];

	snprintf(what, sizeof(what), "blocks[%zu]", index);
	if (yaml_map_read(ctx, node, what, keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], what, "min", yaml_src(node)) ||
	    yaml_require(ctx, &e[1], what, "max", yaml_src(node)))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.min", what);
	if (yaml_read_point(ctx, e[0].value, key_what, lo))
		return -1;
	snprintf(key_what, sizeof(key_what), "%s.max", what);
	if (yaml_read_point(ctx, e[1].value, key_what, hi))
		return -1;
	block->height = sc->arena.wall_height;
	snprintf(key_what, sizeof(key_what), "%s.height", what);
	if (e[2].value &&
	    yaml_read_number(ctx, e[2].value, key_what, &scenario_range_height,
			     &block->height))
		return -1;
	block->x0 = lo[0];
	block->y0 = lo[1];
	block->x1 = hi[0];
	block->y1 = hi[1];
	block->src = yaml_src(node);
	return 0;
}

/* The most walls or blocks a file may list: far beyond any maze here, and
 * small enough that a runaway file cannot exhaust memory. */
#define MAX_OBSTACLES 4096

int scenario_read_walls(struct yaml_ctx *ctx, yaml_node_t *node,
			struct scenario *sc)
{
	struct scenario_wall *walls;
	size_t count, i;

	if (yaml_read_list(ctx, node, "walls", &count))
		return -1;
	if (count > MAX_OBSTACLES)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "walls: more than %d walls",
					  MAX_OBSTACLES);
	if (!count)
		return 0;
	walls = calloc(count, sizeof(*walls));
	if (!walls)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "out of memory");
	/* Owned by sc from here on, so a failure below frees it too. */
	sc->walls = walls;
	for (i = 0; i < count; i++) {
		if (read_wall(ctx, yaml_list_item(ctx, node, i), i, sc,
			      &walls[i]))
			return -1;
		sc->wall_count = i + 1;
	}
	return 0;
}

int scenario_read_blocks(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario *sc)
{
	struct scenario_block *blocks;
	size_t count, i;

	if (yaml_read_list(ctx, node, "blocks", &count))
		return -1;
	if (count > MAX_OBSTACLES)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "blocks: more than %d blocks",
					  MAX_OBSTACLES);
	if (!count)
		return 0;
	blocks = calloc(count, sizeof(*blocks));
	if (!blocks)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "out of memory");
	sc->blocks = blocks;
	for (i = 0; i < count; i++) {
		if (read_block(ctx, yaml_list_item(ctx, node, i), i, sc,
			       &blocks[i]))
			return -1;
		sc->block_count = i + 1;
	}
	return 0;
}
