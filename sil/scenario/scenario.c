/*
 * scenario.c - making, loading and freeing scenarios.
 */
#include "scenario/scenario.h"

#include <stdlib.h>
#include <string.h>

#include "scenario_error.h"
#include "scenario_limits.h"
#include "scenario_read.h"
#include "yaml_file.h"

/* The defaults documented in scenario.h and docs/scenarios.md. */
static void set_defaults(struct scenario *sc)
{
	sc->arena.width = 4.0;
	sc->arena.height = 4.0;
	sc->arena.wall_height = 0.2;
	sc->arena.wall_thickness = 0.05;

	sc->home.x = 1.0;
	sc->home.y = 1.0;
	sc->home.radius = 0.25;
	sc->home.height = 0.1;

	sc->object.x = 3.0;
	sc->object.y = 3.0;
	sc->object.radius = 0.225;
	sc->object.height = 0.2;
	sc->object.mass = 2.0;
	sc->object.friction = 0.4;

	sc->sensors.ir_noise = 0.05;
	sc->sensors.sonar_noise_cm = 1.0;
	sc->sensors.camera.width_px = 128;
	sc->sensors.camera.fov_rad = 60.0 * SCENARIO_DEG_TO_RAD;
	sc->sensors.camera.frame_rate_hz = 10.0;
	sc->sensors.camera.range_m = 6.0;

	sc->sim.physics_step_s = 0.01;
	sc->sim.time_limit_s = 3600.0;
	sc->sim.seed = 1;

	sc->firmware.params = fw_params_default();
	scenario_copy_string(sc->firmware.preset, sizeof(sc->firmware.preset),
			     "default");
}

struct scenario *scenario_new(void)
{
	struct scenario *sc = calloc(1, sizeof(*sc));

	if (sc)
		set_defaults(sc);
	return sc;
}

void scenario_free(struct scenario *sc)
{
	if (!sc)
		return;
	free(sc->walls);
	free(sc->blocks);
	free(sc->robots.poses);
	free(sc->faults.list);
	free(sc);
}

struct scenario *scenario_load(const char *path, struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	struct scenario_error scratch;
	struct scenario *sc = NULL;
	yaml_document_t doc;
	struct yaml_ctx ctx;

	if (!err)
		err = &scratch;
	if (!path || !*path) {
		scenario_error_set(err, "", nowhere, "no scenario file given");
		return NULL;
	}
	if (strlen(path) >= sizeof(sc->path)) {
		scenario_error_set(err, path, nowhere,
				   "the path is longer than %zu bytes",
				   sizeof(sc->path) - 1);
		return NULL;
	}
	if (yaml_file_load(path, &doc, err))
		return NULL;

	sc = scenario_new();
	if (!sc) {
		scenario_error_set(err, path, nowhere, "out of memory");
		goto fail;
	}
	scenario_copy_string(sc->path, sizeof(sc->path), path);
	ctx.doc = &doc;
	ctx.file = path;
	ctx.err = err;
	if (scenario_read_document(&ctx, sc) || scenario_validate(sc, err))
		goto fail;
	yaml_document_delete(&doc);
	return sc;

fail:
	scenario_free(sc);
	yaml_document_delete(&doc);
	return NULL;
}
