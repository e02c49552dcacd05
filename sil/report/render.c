/*
 * render.c - a scene drawn top-down.
 */
#include "render.h"

#include <errno.h>
#include <math.h>

#include "scenario/scenario.h"

#define PX_PER_M 50.0
#define MAX_SIDE_PX 1200.0
#define MARGIN_M 0.1
#define MIN_ROBOT_RADIUS_PX 3.0
#define RING_GAP_PX 1.5
#define RING_WIDTH_PX 2.0
#define TICK_BEYOND_PX 2.0 /* the heading tick sticks out of the disc */
#define TICK_HALF_WIDTH_PX 0.75
#define PATH_HALF_WIDTH_PX 1.0

static const struct rgb outside_rgb = { 255, 255, 255 };
static const struct rgb floor_rgb = { 220, 220, 220 };
static const struct rgb wall_rgb = { 80, 80, 80 };
static const struct rgb home_rgb = { 220, 30, 30 };
static const struct rgb object_rgb = { 30, 80, 220 };
static const struct rgb robot_rgb = { 40, 170, 60 };
static const struct rgb guide_rgb = { 255, 150, 20 };
static const struct rgb ring_rgb = { 170, 90, 0 };
static const struct rgb tick_rgb = { 20, 20, 20 };
static const struct rgb path_rgb = { 0, 0, 120 };

int render_begin(struct raster *r, const struct scene *scene)
{
	double w = scene->arena_width, h = scene->arena_height;
	double side, scale = PX_PER_M;
	double u, v;
	size_t i;

	if (!isfinite(w) || !isfinite(h) || !(w > 0) || !(h > 0)) {
		errno = EINVAL;
		return -1;
	}
	side = fmax(w, h) + 2 * MARGIN_M;
	if (side * scale > MAX_SIDE_PX)
		scale = MAX_SIDE_PX / side;
	if (raster_create(r, -MARGIN_M, -MARGIN_M, w + 2 * MARGIN_M,
			  h + 2 * MARGIN_M, scale, outside_rgb) != 0)
		return -1;
	raster_fill_rect(r, 0, 0, w, h, floor_rgb);
	raster_to_px(r, scene->home.x, scene->home.y, &u, &v);
	raster_fill_disc(r, u, v, scene->home.radius * scale, home_rgb);
	for (i = 0; i < scene->box_count; i++)
		raster_fill_box(r, &scene->boxes[i], wall_rgb);
	return 0;
}

void render_path(struct raster *r, const struct traj_object_sample *samples,
		 size_t n)
{
	double last_u = 0, last_v = 0;
	bool have_last = false;
	size_t i;

	for (i = 0; i < n; i++) {
		double u, v;

		raster_to_px(r, samples[i].x, samples[i].y, &u, &v);
		if (!isfinite(u) || !isfinite(v)) {
			have_last = false; /* a gap in the path */
			continue;
		}
		if (!have_last) {
			raster_draw_segment(r, u, v, u, v, PATH_HALF_WIDTH_PX,
					    path_rgb);
		} else {
			/* Steps shorter than a pixel add nothing but time;
			 * the last sample is always drawn. */
			double du = u - last_u, dv = v - last_v;

			if (du * du + dv * dv < 1 && i + 1 < n)
				continue;
			raster_draw_segment(r, last_u, last_v, u, v,
					    PATH_HALF_WIDTH_PX, path_rgb);
		}
		last_u = u;
		last_v = v;
		have_last = true;
	}
}

static double robot_radius_px(const struct raster *r, double radius_m)
{
	return fmax(radius_m * r->px_per_m, MIN_ROBOT_RADIUS_PX);
}

static void draw_ring(struct raster *r, double u, double v, double radius)
{
	raster_fill_ring(r, u, v, radius + RING_GAP_PX,
			 radius + RING_GAP_PX + RING_WIDTH_PX, ring_rgb);
}

static void draw_robot(struct raster *r, const struct scene_cylinder *c)
{
	double radius = robot_radius_px(r, c->radius);
	double tick = radius + TICK_BEYOND_PX;
	bool guide = c->colour == SCENE_ORANGE;
	double u, v;

	raster_to_px(r, c->x, c->y, &u, &v);
	if (guide)
		draw_ring(r, u, v, radius);
	raster_fill_disc(r, u, v, radius, guide ? guide_rgb : robot_rgb);
	/* Rows go down, so a heading's y turns negative in pixels. */
	raster_draw_segment(r, u, v, u + tick * cos(c->yaw),
			    v - tick * sin(c->yaw), TICK_HALF_WIDTH_PX,
			    tick_rgb);
}

void render_bodies(struct raster *r, const struct scene *scene)
{
	double u, v;
	size_t i;

	raster_to_px(r, scene->object.x, scene->object.y, &u, &v);
	raster_fill_disc(r, u, v, scene->object.radius * r->px_per_m,
			 object_rgb);
	for (i = 0; i < scene->robot_count; i++)
		draw_robot(r, &scene->robots[i]);
}

void render_guide_marks(struct raster *r, const struct report_point *points,
			size_t n)
{
	double radius = robot_radius_px(r, KHEPERA_RADIUS_M);
	size_t i;

	for (i = 0; i < n; i++) {
		double u, v;

		raster_to_px(r, points[i].x, points[i].y, &u, &v);
		draw_ring(r, u, v, radius);
	}
}
