/*
 * scenario_read.c - the top level of a scenario file and its fixed
 * sections: name, arena, home, object, sensors, sim (firmware and faults
 * have their own files). Sections are read in this order whatever their
 * order in the file, because walls and blocks take their default height
 * and thickness from the arena.
 */
#include "scenario_read.h"

#include <string.h>

#include "scenario_error.h"
#include "scenario_read_parts.h"

#define ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

static int read_arena(struct yaml_ctx *ctx, yaml_node_t *node,
		      struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[] = { "width", "height", "wall_height",
					    "wall_thickness" };
	struct yaml_entry e[ARRAY_SIZE(keys)];

	if (yaml_map_read(ctx, node, "arena", keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], "arena", "width", where) ||
	    yaml_require(ctx, &e[1], "arena", "height", where) ||
	    yaml_read_number(ctx, e[0].value, "arena.width",
			     &scenario_range_length, &sc->arena.width) ||
	    yaml_read_number(ctx, e[1].value, "arena.height",
			     &scenario_range_length, &sc->arena.height))
		return -1;
	if (e[2].value &&
	    yaml_read_number(ctx, e[2].value, "arena.wall_height",
			     &scenario_range_height, &sc->arena.wall_height))
		return -1;
	if (e[3].value &&
	    yaml_read_number(ctx, e[3].value, "arena.wall_thickness",
			     &scenario_range_thickness,
			     &sc->arena.wall_thickness))
		return -1;
	sc->arena.src = where;
	return 0;
}

static int read_home(struct yaml_ctx *ctx, yaml_node_t *node,
		     struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[] = { "position", "radius", "height" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	double xy[2];

	if (yaml_map_read(ctx, node, "home", keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], "home", "position", where) ||
	    yaml_read_point(ctx, e[0].value, "home.position", xy))
		return -1;
	if (e[1].value &&
	    yaml_read_number(ctx, e[1].value, "home.radius",
			     &scenario_range_radius, &sc->home.radius))
		return -1;
	if (e[2].value &&
	    yaml_read_number(ctx, e[2].value, "home.height",
			     &scenario_range_height, &sc->home.height))
		return -1;
	sc->home.x = xy[0];
	sc->home.y = xy[1];
	sc->home.src = yaml_src(e[0].value);
	return 0;
}

static int read_object(struct yaml_ctx *ctx, yaml_node_t *node,
		       struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[] = { "position", "radius", "height",
					    "mass", "friction" };
	static const struct {
		const char *what;
		const struct scenario_range *range;
	} numbers[] = {
		{ NULL, NULL },
		{ "object.radius", &scenario_range_radius },
		{ "object.height", &scenario_range_height },
		{ "object.mass", &scenario_range_mass },
		{ "object.friction", &scenario_range_friction },
	};
	double *fields[] = { NULL, &sc->object.radius, &sc->object.height,
			     &sc->object.mass, &sc->object.friction };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	double xy[2];
	size_t i;

	if (yaml_map_read(ctx, node, "object", keys, ARRAY_SIZE(keys), e) ||
	    yaml_require(ctx, &e[0], "object", "position", where) ||
	    yaml_read_point(ctx, e[0].value, "object.position", xy))
		return -1;
	for (i = 1; i < ARRAY_SIZE(keys); i++)
		if (e[i].value &&
		    yaml_read_number(ctx, e[i].value, numbers[i].what,
				     numbers[i].range, fields[i]))
			return -1;
	sc->object.x = xy[0];
	sc->object.y = xy[1];
	sc->object.src = yaml_src(e[0].value);
	return 0;
}

static int read_camera(struct yaml_ctx *ctx, yaml_node_t *node,
		       struct scenario_src where, struct scenario_camera *cam)
{
	static const char *const keys[] = { "width_px", "fov_deg",
					    "frame_rate_hz", "range_m" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	long long width;
	double fov_deg;

	if (yaml_map_read(ctx, node, "sensors.camera", keys, ARRAY_SIZE(keys),
			  e))
		return -1;
	if (e[0].value) {
		if (yaml_read_integer(ctx, e[0].value,
				      "sensors.camera.width_px",
				      &scenario_range_width_px, &width))
			return -1;
		cam->width_px = (uint16_t)width;
	}
	if (e[1].value) {
		if (yaml_read_number(ctx, e[1].value, "sensors.camera.fov_deg",
				     &scenario_range_fov, &fov_deg))
			return -1;
		cam->fov_rad = fov_deg * SCENARIO_DEG_TO_RAD;
	}
	if (e[2].value &&
	    yaml_read_number(ctx, e[2].value, "sensors.camera.frame_rate_hz",
			     &scenario_range_frame_rate, &cam->frame_rate_hz))
		return -1;
	if (e[3].value &&
	    yaml_read_number(ctx, e[3].value, "sensors.camera.range_m",
			     &scenario_range_cam_range, &cam->range_m))
		return -1;
	cam->src = where;
	return 0;
}

static int read_sensors(struct yaml_ctx *ctx, yaml_node_t *node,
			struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[] = { "ir_noise", "sonar_noise_cm",
					    "camera" };
	struct yaml_entry e[ARRAY_SIZE(keys)];

	if (yaml_map_read(ctx, node, "sensors", keys, ARRAY_SIZE(keys), e))
		return -1;
	if (e[0].value &&
	    yaml_read_number(ctx, e[0].value, "sensors.ir_noise",
			     &scenario_range_ir_noise, &sc->sensors.ir_noise))
		return -1;
	if (e[1].value &&
	    yaml_read_number(ctx, e[1].value, "sensors.sonar_noise_cm",
			     &scenario_range_sonar_noise,
			     &sc->sensors.sonar_noise_cm))
		return -1;
	if (e[2].value && read_camera(ctx, e[2].value, yaml_src(e[2].key),
				      &sc->sensors.camera))
		return -1;
	sc->sensors.src = where;
	return 0;
}

static int read_sim(struct yaml_ctx *ctx, yaml_node_t *node,
		    struct scenario_src where, struct scenario *sc)
{
	static const char *const keys[] = { "physics_step_s", "time_limit_s",
					    "seed" };
	struct yaml_entry e[ARRAY_SIZE(keys)];
	long long seed;

	if (yaml_map_read(ctx, node, "sim", keys, ARRAY_SIZE(keys), e))
		return -1;
	if (e[0].value &&
	    yaml_read_number(ctx, e[0].value, "sim.physics_step_s",
			     &scenario_range_step, &sc->sim.physics_step_s))
		return -1;
	if (e[1].value &&
	    yaml_read_number(ctx, e[1].value, "sim.time_limit_s",
			     &scenario_range_time_limit, &sc->sim.time_limit_s))
		return -1;
	if (e[2].value) {
		if (yaml_read_integer(ctx, e[2].value, "sim.seed",
				      &scenario_range_seed, &seed))
			return -1;
		sc->sim.seed = (uint32_t)seed;
	}
	sc->sim.src = where;
	return 0;
}

/* "dir/exp2.yaml" -> "exp2": the name when the file gives none. */
static void name_from_path(const char *path, char *name, size_t len)
{
	const char *base = strrchr(path, '/');
	size_t n;

	base = base ? base + 1 : path;
	n = strlen(base);
	if (n > 5 && !strcmp(base + n - 5, ".yaml"))
		n -= 5;
	else if (n > 4 && !strcmp(base + n - 4, ".yml"))
		n -= 4;
	if (n >= len)
		n = len - 1;
	memcpy(name, base, n);
	name[n] = '\0';
}

enum root_key {
	ROOT_NAME,
	ROOT_ARENA,
	ROOT_WALLS,
	ROOT_BLOCKS,
	ROOT_HOME,
	ROOT_OBJECT,
	ROOT_ROBOTS,
	ROOT_SENSORS,
	ROOT_SIM,
	ROOT_FIRMWARE,
	ROOT_FAULTS,
	ROOT_KEY_COUNT
};

int scenario_read_document(struct yaml_ctx *ctx, struct scenario *sc)
{
	static const char *const keys[ROOT_KEY_COUNT] = {
		"name",   "arena",   "walls", "blocks",   "home",  "object",
		"robots", "sensors", "sim",   "firmware", "faults"
	};
	static const enum root_key required[] = { ROOT_ARENA, ROOT_HOME,
						  ROOT_OBJECT, ROOT_ROBOTS };
	yaml_node_t *root = yaml_document_get_root_node(ctx->doc);
	struct yaml_entry e[ROOT_KEY_COUNT];
	struct scenario_src where = yaml_src(root);
	size_t i;

	if (root->type != YAML_MAPPING_NODE)
		return scenario_error_set(ctx->err, ctx->file, where,
					  "a scenario file is a mapping of "
					  "sections (arena, home, object, "
					  "robots, ...), not a %s",
					  root->type == YAML_SEQUENCE_NODE ?
						  "list" :
						  "single value");
	if (yaml_map_read(ctx, root, "the scenario", keys, ROOT_KEY_COUNT, e))
		return -1;
	for (i = 0; i < ARRAY_SIZE(required); i++)
		if (yaml_require(ctx, &e[required[i]], "the scenario",
				 keys[required[i]], where))
			return -1;

	if (e[ROOT_NAME].value) {
		if (yaml_read_text(ctx, e[ROOT_NAME].value, "name", sc->name,
				   sizeof(sc->name)))
			return -1;
	} else {
		name_from_path(ctx->file, sc->name, sizeof(sc->name));
	}
	if (read_arena(ctx, e[ROOT_ARENA].value, yaml_src(e[ROOT_ARENA].key),
		       sc))
		return -1;
	if (e[ROOT_WALLS].value &&
	    scenario_read_walls(ctx, e[ROOT_WALLS].value, sc))
		return -1;
	if (e[ROOT_BLOCKS].value &&
	    scenario_read_blocks(ctx, e[ROOT_BLOCKS].value, sc))
		return -1;
	if (read_home(ctx, e[ROOT_HOME].value, yaml_src(e[ROOT_HOME].key), sc))
		return -1;
	if (read_object(ctx, e[ROOT_OBJECT].value, yaml_src(e[ROOT_OBJECT].key),
			sc))
		return -1;
	if (scenario_read_robots(ctx, e[ROOT_ROBOTS].value,
				 yaml_src(e[ROOT_ROBOTS].key), sc))
		return -1;
	if (e[ROOT_SENSORS].value &&
	    read_sensors(ctx, e[ROOT_SENSORS].value,
			 yaml_src(e[ROOT_SENSORS].key), sc))
		return -1;
	if (e[ROOT_SIM].value &&
	    read_sim(ctx, e[ROOT_SIM].value, yaml_src(e[ROOT_SIM].key), sc))
		return -1;
	if (e[ROOT_FIRMWARE].value &&
	    scenario_read_firmware(ctx, e[ROOT_FIRMWARE].value,
				   yaml_src(e[ROOT_FIRMWARE].key), sc))
		return -1;
	if (e[ROOT_FAULTS].value &&
	    scenario_read_faults(ctx, e[ROOT_FAULTS].value,
				 yaml_src(e[ROOT_FAULTS].key), sc))
		return -1;
	return 0;
}
