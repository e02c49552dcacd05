/*
 * render.c - a scene drawn top-down with cairo, in the style of the
 * thesis's figures 5.3-5.6: the floor from above, robots as discs in their
 * shell colour with a heading tick, and below it the time, a scale bar and
 * a legend.
 */
#include "render.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>

#include "scenario/scenario.h"

#define PX_PER_M 100.0
#define MIN_WIDTH_PX 800.0 /* readable: legend and robots */
#define MAX_SIDE_PX 1600.0
#define MARGIN_M 0.1
#define MIN_ROBOT_RADIUS_PX 4.0
#define RING_GAP_PX 1.5
#define RING_WIDTH_PX 2.0
#define TICK_BEYOND_PX 3.0 /* the heading tick sticks out of the disc */
#define PATH_WIDTH_PX 2.0
#define FONT "DejaVu Sans"
#define FONT_PX 15.0
#define ROW_PX 24.0
#define PAD_PX 10.0
#define PI 3.14159265358979323846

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
static const struct rgb text_rgb = { 0, 0, 0 };

enum swatch {
	SW_ROBOT,
	SW_GUIDE,
	SW_PLACE,
	SW_OBJECT,
	SW_PATH,
	SW_HOME,
	SW_WALL
};

struct legend_item {
	enum swatch swatch;
	const char *label;
	bool overview_only;
};

static const struct legend_item legend[] = {
	{ SW_ROBOT, "robot (shell green), tick: heading", false },
	{ SW_GUIDE, "guide (shell orange)", false },
	{ SW_PLACE, "where a guide took its place", true },
	{ SW_OBJECT, "object", false },
	{ SW_PATH, "object's path", true },
	{ SW_HOME, "Home", false },
	{ SW_WALL, "wall", false },
};

#define LEGEND_COUNT (sizeof(legend) / sizeof(legend[0]))
#define SWATCH_PX 28.0 /* swatch and the gap to its label */
#define ITEM_GAP_PX 22.0

static void set_font(cairo_t *cr, bool bold)
{
	cairo_select_font_face(cr, FONT, CAIRO_FONT_SLANT_NORMAL,
			       bold ? CAIRO_FONT_WEIGHT_BOLD :
				      CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, FONT_PX);
}

static double text_width(cairo_t *cr, const char *s)
{
	cairo_text_extents_t e;

	cairo_text_extents(cr, s, &e);
	return e.x_advance;
}

/*
 * Lay the legend out in rows across width: when draw, draw it from row
 * top; either way return how many rows it takes.
 */
static int lay_out_legend(struct raster *r, cairo_t *cr, double width,
			  double top, bool overview, bool draw);

static int legend_rows(double width)
{
	cairo_surface_t *s =
		cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
	cairo_t *cr = cairo_create(s);
	int rows;

	set_font(cr, false);
	rows = lay_out_legend(NULL, cr, width, 0, true, false);
	cairo_destroy(cr);
	cairo_surface_destroy(s);
	return rows;
}

static double robot_radius_px(const struct raster *r, double radius_m)
{
	return fmax(radius_m * r->px_per_m, MIN_ROBOT_RADIUS_PX);
}

static void disc(struct raster *r, double u, double v, double radius,
		 struct rgb c)
{
	cairo_new_path(r->cr);
	cairo_arc(r->cr, u, v, radius, 0, 2 * PI);
	raster_set_colour(r, c);
	cairo_fill(r->cr);
}

static void ring(struct raster *r, double u, double v, double radius)
{
	cairo_new_path(r->cr);
	cairo_arc(r->cr, u, v, radius + RING_GAP_PX + RING_WIDTH_PX / 2, 0,
		  2 * PI);
	cairo_set_line_width(r->cr, RING_WIDTH_PX);
	raster_set_colour(r, ring_rgb);
	cairo_stroke(r->cr);
}

static void box(struct raster *r, const struct scene_box *b, struct rgb c)
{
	double u, v;

	raster_to_px(r, b->cx, b->cy, &u, &v);
	cairo_save(r->cr);
	cairo_translate(r->cr, u, v);
	cairo_rotate(r->cr, -b->yaw); /* rows go down */
	cairo_rectangle(r->cr, -b->sx * r->px_per_m / 2,
			-b->sy * r->px_per_m / 2, b->sx * r->px_per_m,
			b->sy * r->px_per_m);
	raster_set_colour(r, c);
	cairo_fill(r->cr);
	cairo_restore(r->cr);
}

int render_begin(struct raster *r, const struct scene *scene)
{
	double w = scene->arena_width, h = scene->arena_height;
	double side_w, side_h, scale = PX_PER_M, u, v;
	int rows;
	size_t i;

	r->pixels = NULL;
	r->surface = NULL;
	r->cr = NULL;
	if (!isfinite(w) || !isfinite(h) || !(w > 0) || !(h > 0)) {
		errno = EINVAL;
		return -1;
	}
	side_w = w + 2 * MARGIN_M;
	side_h = h + 2 * MARGIN_M;
	if (side_w * scale < MIN_WIDTH_PX)
		scale = MIN_WIDTH_PX / side_w;
	if (fmax(side_w, side_h) * scale > MAX_SIDE_PX)
		scale = MAX_SIDE_PX / fmax(side_w, side_h);
	rows = legend_rows(ceil(side_w * scale - 1e-6));
	if (raster_create(r, -MARGIN_M, -MARGIN_M, side_w, side_h, scale,
			  (int)(2 * PAD_PX + (rows + 1) * ROW_PX),
			  outside_rgb) != 0)
		return -1;
	raster_to_px(r, 0, h, &u, &v);
	cairo_rectangle(r->cr, u, v, w * scale, h * scale);
	raster_set_colour(r, floor_rgb);
	cairo_fill(r->cr);
	raster_to_px(r, scene->home.x, scene->home.y, &u, &v);
	disc(r, u, v, scene->home.radius * scale, home_rgb);
	for (i = 0; i < scene->box_count; i++)
		box(r, &scene->boxes[i], wall_rgb);
	return 0;
}

void render_path(struct raster *r, const struct traj_object_sample *samples,
		 size_t n)
{
	double last_u = 0, last_v = 0;
	bool have_last = false;
	size_t i;

	cairo_new_path(r->cr);
	for (i = 0; i < n; i++) {
		double u, v;

		raster_to_px(r, samples[i].x, samples[i].y, &u, &v);
		if (!isfinite(u) || !isfinite(v)) {
			have_last = false; /* a gap in the path */
			continue;
		}
		if (!have_last) {
			cairo_move_to(r->cr, u, v);
			cairo_line_to(r->cr, u, v);
		} else {
			/* Steps shorter than a pixel add nothing but time;
			 * the last sample is always drawn. */
			double du = u - last_u, dv = v - last_v;

			if (du * du + dv * dv < 1 && i + 1 < n)
				continue;
			cairo_line_to(r->cr, u, v);
		}
		last_u = u;
		last_v = v;
		have_last = true;
	}
	cairo_set_line_width(r->cr, PATH_WIDTH_PX);
	cairo_set_line_cap(r->cr, CAIRO_LINE_CAP_ROUND);
	cairo_set_line_join(r->cr, CAIRO_LINE_JOIN_ROUND);
	raster_set_colour(r, path_rgb);
	cairo_stroke(r->cr);
}

static void heading(struct raster *r, double u, double v, double radius,
		    double yaw)
{
	double tick = radius + TICK_BEYOND_PX;

	/* Rows go down, so a heading's y turns negative in pixels. */
	cairo_new_path(r->cr);
	cairo_move_to(r->cr, u, v);
	cairo_line_to(r->cr, u + tick * cos(yaw), v - tick * sin(yaw));
	cairo_set_line_width(r->cr, fmax(1.5, radius * 0.3));
	cairo_set_line_cap(r->cr, CAIRO_LINE_CAP_BUTT);
	raster_set_colour(r, tick_rgb);
	cairo_stroke(r->cr);
}

static void draw_robot(struct raster *r, double u, double v, double radius,
		       double yaw, bool guide)
{
	if (guide)
		ring(r, u, v, radius);
	disc(r, u, v, radius, guide ? guide_rgb : robot_rgb);
	/* A thin dark rim keeps neighbours apart. */
	cairo_new_path(r->cr);
	cairo_arc(r->cr, u, v, radius - 0.5, 0, 2 * PI);
	cairo_set_line_width(r->cr, 1.0);
	raster_set_colour(r, tick_rgb);
	cairo_stroke(r->cr);
	heading(r, u, v, radius, yaw);
}

void render_bodies(struct raster *r, const struct scene *scene)
{
	double u, v;
	size_t i;

	raster_to_px(r, scene->object.x, scene->object.y, &u, &v);
	disc(r, u, v, scene->object.radius * r->px_per_m, object_rgb);
	for (i = 0; i < scene->robot_count; i++) {
		const struct scene_cylinder *c = &scene->robots[i];

		raster_to_px(r, c->x, c->y, &u, &v);
		draw_robot(r, u, v, robot_radius_px(r, c->radius), c->yaw,
			   c->colour == SCENE_ORANGE);
	}
}

void render_guide_marks(struct raster *r, const struct report_point *points,
			size_t n)
{
	double radius = robot_radius_px(r, KHEPERA_RADIUS_M);
	size_t i;

	for (i = 0; i < n; i++) {
		double u, v;

		raster_to_px(r, points[i].x, points[i].y, &u, &v);
		ring(r, u, v, radius);
	}
}

/* ---- The strip below the floor ----------------------------------------- */

static void swatch(struct raster *r, enum swatch sw, double u, double v)
{
	double rad = 7;

	switch (sw) {
	case SW_ROBOT:
	case SW_GUIDE:
		draw_robot(r, u, v, 6, 0, sw == SW_GUIDE);
		break;
	case SW_PLACE:
		ring(r, u, v, 5);
		break;
	case SW_OBJECT:
		disc(r, u, v, rad, object_rgb);
		break;
	case SW_HOME:
		disc(r, u, v, rad, home_rgb);
		break;
	case SW_PATH:
		cairo_new_path(r->cr);
		cairo_move_to(r->cr, u - 9, v + 4);
		cairo_curve_to(r->cr, u - 3, v - 8, u + 3, v + 8, u + 9, v - 4);
		cairo_set_line_width(r->cr, PATH_WIDTH_PX);
		raster_set_colour(r, path_rgb);
		cairo_stroke(r->cr);
		break;
	case SW_WALL:
		cairo_rectangle(r->cr, u - 9, v - 5, 18, 10);
		raster_set_colour(r, wall_rgb);
		cairo_fill(r->cr);
		break;
	}
}

static int lay_out_legend(struct raster *r, cairo_t *cr, double width,
			  double top, bool overview, bool draw)
{
	double x = PAD_PX, y = top;
	int rows = 1;
	size_t i;

	for (i = 0; i < LEGEND_COUNT; i++) {
		const struct legend_item *it = &legend[i];
		double w = SWATCH_PX + text_width(cr, it->label);

		/* The strip is sized for the overview's longer legend. */
		if (it->overview_only && !overview)
			continue;

		if (x > PAD_PX && x + w > width - PAD_PX) {
			x = PAD_PX;
			y += ROW_PX;
			rows++;
		}
		if (draw) {
			swatch(r, it->swatch, x + 9, y + ROW_PX / 2);
			cairo_move_to(cr, x + SWATCH_PX,
				      y + ROW_PX / 2 + FONT_PX * 0.35);
			raster_set_colour(r, text_rgb);
			cairo_show_text(cr, it->label);
		}
		x += w + ITEM_GAP_PX;
	}
	return rows;
}

/* The longest of 1, 2, 5 x 10^k m that fits in a fifth of the width. */
static double scale_bar_m(const struct raster *r)
{
	static const double steps[] = {
		0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100
	};
	double best = steps[0];
	size_t i;

	for (i = 0; i < sizeof(steps) / sizeof(steps[0]); i++)
		if (steps[i] * r->px_per_m <= r->width / 5.0)
			best = steps[i];
	return best;
}

static void draw_scale_bar(struct raster *r, double y)
{
	double m = scale_bar_m(r), len = m * r->px_per_m;
	double x1 = r->width - PAD_PX, x0 = x1 - len;
	char label[32];

	raster_set_colour(r, text_rgb);
	cairo_rectangle(r->cr, x0, y - 4, len, 4);
	cairo_rectangle(r->cr, x0, y - 10, 2, 10);
	cairo_rectangle(r->cr, x1 - 2, y - 10, 2, 10);
	cairo_fill(r->cr);
	if (m >= 1)
		snprintf(label, sizeof(label), "%g m", m);
	else
		snprintf(label, sizeof(label), "%g cm", m * 100);
	set_font(r->cr, false);
	cairo_move_to(r->cr, x0 - text_width(r->cr, label) - 8, y);
	cairo_show_text(r->cr, label);
}

static void draw_time(struct raster *r, double t, double y, bool overview)
{
	char text[96];
	long long whole;

	if (!isfinite(t) || t < 0)
		t = 0;
	/* The clock shows what the tenths show: 59.99 s is 0:01:00. */
	t = round(fmin(t, 1e12) * 10) / 10;
	whole = (long long)floor(t);
	snprintf(text, sizeof(text), "t = %.1f s  (%lld:%02lld:%02lld)%s", t,
		 whole / 3600, whole / 60 % 60, whole % 60,
		 overview ? ", end of run" : "");
	set_font(r->cr, true);
	raster_set_colour(r, text_rgb);
	cairo_move_to(r->cr, PAD_PX, y);
	cairo_show_text(r->cr, text);
}

int render_end(struct raster *r, const struct scene *scene, bool overview)
{
	double top = r->map_height;

	cairo_rectangle(r->cr, 0, top, r->width, r->height - top);
	raster_set_colour(r, outside_rgb);
	cairo_fill(r->cr);
	cairo_rectangle(r->cr, 0, top, r->width, 1);
	raster_set_colour(r, wall_rgb);
	cairo_fill(r->cr);
	draw_time(r, scene->time_s, top + PAD_PX + ROW_PX * 0.7, overview);
	draw_scale_bar(r, top + PAD_PX + ROW_PX * 0.7);
	set_font(r->cr, false);
	lay_out_legend(r, r->cr, r->width, top + PAD_PX + ROW_PX, overview,
		       true);
	return raster_finish(r);
}
