/*
 * camera_bench.c - what a camera render costs (not a test; make bench).
 *
 * Open square arenas grown to keep the thesis's density of 0.375 robots
 * per m^2, four boundary walls and four inner ones, Home and the object
 * in opposite corners, robots scattered with random headings (one in
 * eight a guide). Each frame every camera is rendered, after the robots
 * moved a little. Prints microseconds per camera and the per-robot cost
 * relative to 16 robots (the bound: at most 2 at 1024).
 *
 * First the thesis's exp2 and exp3 as the world builds them, robots
 * driving in circles from their start near Home; only the camera renders
 * are timed, not the physics between them.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "camera/camera.h"
#include "scenario/scenario.h"
#include "world/world.h"

#define DENSITY 0.375 /* robots per m^2 (thesis, exp3) */
#define CAMERAS_PER_SIZE 24000
#define THESIS_FRAMES 600 /* 60 simulated seconds at 10 Hz */
#define PI 3.14159265358979323846

struct bench_rng {
	uint64_t s;
};

static double rng_uniform(struct bench_rng *r)
{
	r->s ^= r->s << 13;
	r->s ^= r->s >> 7;
	r->s ^= r->s << 17;
	return (double)(r->s >> 11) / 9007199254740992.0;
}

static double now_s(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static struct scene_box wall(double x0, double y0, double x1, double y1)
{
	struct scene_box b;

	b.cx = (x0 + x1) / 2.0;
	b.cy = (y0 + y1) / 2.0;
	b.sx = hypot(x1 - x0, y1 - y0);
	b.sy = 0.05;
	b.height = 0.2;
	b.yaw = atan2(y1 - y0, x1 - x0);
	return b;
}

struct bench_result {
	double us_per_camera;
	double triangles, candidates;
};

static int run(size_t n, struct bench_result *out)
{
	struct camera_params p = camera_params_default(64, PI / 3.0, 6.0);
	double side = sqrt((double)n / DENSITY), t0, t1;
	struct bench_rng rng = { 0x9E3779B97F4A7C15ull ^ n };
	struct scene_cylinder *robots = calloc(n, sizeof(*robots));
	uint8_t *lines = malloc(n * p.width_px * 3);
	struct scene_box boxes[8];
	struct camera_rig_stats st;
	struct camera_rig *rig;
	struct scene s;
	char err[256];
	size_t i, frames = CAMERAS_PER_SIZE / n, f;
	double tri = 0.0, cand = 0.0;

	if (robots == NULL || lines == NULL)
		return -1;
	if (frames < 20)
		frames = 20;
	boxes[0] = wall(0.0, 0.0, side, 0.0);
	boxes[1] = wall(side, 0.0, side, side);
	boxes[2] = wall(side, side, 0.0, side);
	boxes[3] = wall(0.0, side, 0.0, 0.0);
	boxes[4] = wall(side * 0.2, side * 0.3, side * 0.45, side * 0.3);
	boxes[5] = wall(side * 0.7, side * 0.15, side * 0.7, side * 0.4);
	boxes[6] = wall(side * 0.3, side * 0.6, side * 0.3, side * 0.85);
	boxes[7] = wall(side * 0.55, side * 0.7, side * 0.8, side * 0.7);
	memset(&s, 0, sizeof(s));
	s.arena_width = side;
	s.arena_height = side;
	s.boxes = boxes;
	s.box_count = 8;
	s.home = (struct scene_cylinder){ 0.6, 0.6, 0.25, 0.1, 0.0, SCENE_RED };
	s.object = (struct scene_cylinder){
		side - 0.8, side - 0.8, 0.225, 0.2, 0.0, SCENE_BLUE
	};
	for (i = 0; i < n; i++) {
		robots[i].x = 0.2 + rng_uniform(&rng) * (side - 0.4);
		robots[i].y = 0.2 + rng_uniform(&rng) * (side - 0.4);
		robots[i].yaw = rng_uniform(&rng) * 2.0 * PI;
		robots[i].radius = 0.064;
		robots[i].height = 0.07;
		robots[i].colour = i % 8 == 0 ? SCENE_ORANGE : SCENE_GREEN;
	}
	s.robots = robots;
	s.robot_count = n;
	rig = camera_rig_create(&p, n, err, sizeof(err));
	if (rig == NULL) {
		fprintf(stderr, "%s\n", err);
		return -1;
	}
	for (f = 0; f < 3; f++)
		camera_rig_render(rig, &s, NULL, lines); /* warm-up */
	t0 = now_s();
	for (f = 0; f < frames; f++) {
		for (i = 0; i < n; i++) {
			robots[i].x += 0.01 * cos(robots[i].yaw);
			robots[i].y += 0.01 * sin(robots[i].yaw);
			robots[i].yaw += 0.02;
		}
		if (camera_rig_render(rig, &s, NULL, lines) != 0) {
			fprintf(stderr, "render failed\n");
			camera_rig_destroy(rig);
			return -1;
		}
		camera_rig_stats(rig, &st);
		tri += (double)st.triangles / (double)n;
		cand += (double)st.candidates / (double)n;
	}
	t1 = now_s();
	out->us_per_camera = (t1 - t0) * 1e6 / ((double)frames * (double)n);
	out->triangles = tri / (double)frames;
	out->candidates = cand / (double)frames;
	camera_rig_destroy(rig);
	free(robots);
	free(lines);
	return 0;
}

/* Render a thesis scenario's cameras at 10 Hz while its robots drive. */
static int run_thesis(const char *name, struct bench_result *out)
{
	struct scenario_error serr;
	struct camera_rig_stats st;
	struct camera_params p;
	struct camera_rig *rig = NULL;
	struct world *w = NULL;
	struct scenario *sc;
	uint8_t *lines = NULL;
	char path[1024], err[512];
	double busy = 0.0, tri = 0.0, cand = 0.0, dt;
	size_t n, i, f;
	int k, steps, rc = -1;

	snprintf(path, sizeof(path), "%s/scenarios/%s.yaml", SOURCE_DIR, name);
	sc = scenario_load(path, &serr);
	if (sc == NULL || scenario_place_robots(sc, sc->sim.seed, &serr) != 0) {
		fprintf(stderr, "%s\n",
			scenario_error_format(&serr, err, sizeof(err)));
		goto out;
	}
	n = sc->robots.count;
	p = camera_params_default(sc->sensors.camera.width_px,
				  sc->sensors.camera.fov_rad,
				  sc->sensors.camera.range_m);
	w = world_create(sc, err, sizeof(err));
	rig = w ? camera_rig_create(&p, n, err, sizeof(err)) : NULL;
	lines = malloc(n * p.width_px * 3);
	if (w == NULL || rig == NULL || lines == NULL) {
		fprintf(stderr, "%s: %s\n", name, err);
		goto out;
	}
	for (i = 0; i < n; i++)
		world_set_wheels(w, i, (int16_t)(350 + (i * 37) % 250),
				 (int16_t)(350 + (i * 53) % 250));
	dt = sc->sim.physics_step_s;
	steps = (int)lround(0.1 / dt);
	for (f = 0; f < THESIS_FRAMES; f++) {
		double t0;

		for (k = 0; k < steps; k++)
			world_step(w, dt);
		t0 = now_s();
		if (camera_rig_render(rig, world_scene(w), NULL, lines) != 0) {
			fprintf(stderr, "%s: render failed\n", name);
			goto out;
		}
		busy += now_s() - t0;
		camera_rig_stats(rig, &st);
		tri += (double)st.triangles / (double)n;
		cand += (double)st.candidates / (double)n;
	}
	out->us_per_camera = busy * 1e6 / ((double)THESIS_FRAMES * (double)n);
	out->triangles = tri / THESIS_FRAMES;
	out->candidates = cand / THESIS_FRAMES;
	printf("%-8s %5zu robots %12.2f %10.1f %11.1f   %5.1f%% of a core "
	       "at 100x\n",
	       name, n, out->us_per_camera, out->triangles, out->candidates,
	       out->us_per_camera * (double)n * 10.0 * 100.0 / 1e4);
	rc = 0;
out:
	camera_rig_destroy(rig);
	world_destroy(w);
	scenario_free(sc);
	free(lines);
	return rc;
}

int main(void)
{
	static const size_t sizes[] = { 16, 64, 256, 1024 };
	struct bench_result r[4];
	size_t k;

	printf("camera_bench: thesis scenarios, %d frames at 10 Hz, robots "
	       "driving\n",
	       THESIS_FRAMES);
	printf("%-8s %12s %12s %10s %11s\n", "scenario", "", "us/camera",
	       "tris/cam", "items/cam");
	if (run_thesis("exp2", &r[0]) != 0 || run_thesis("exp3", &r[0]) != 0)
		return 1;
	printf("\ncamera_bench: 64 px, 60 deg, 6 m range, 8-row band, "
	       "%.3f robots/m^2, every camera every frame\n",
	       DENSITY);
	printf("%8s %9s %12s %10s %11s %10s\n", "robots", "arena_m",
	       "us/camera", "tris/cam", "items/cam", "vs_16");
	for (k = 0; k < 4; k++) {
		if (run(sizes[k], &r[k]) != 0)
			return 1;
		printf("%8zu %9.1f %12.2f %10.1f %11.1f %10.2f\n", sizes[k],
		       sqrt((double)sizes[k] / DENSITY), r[k].us_per_camera,
		       r[k].triangles, r[k].candidates,
		       r[k].us_per_camera / r[0].us_per_camera);
		fflush(stdout);
	}
	return 0;
}
