/*
 * camera_cull.c - the grid and the wedge test (camera_cull.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "camera_cull.h"

#define MIN_CELL_M 0.25
#define MAX_CELLS (1u << 20)

void camera_wedge_init(struct camera_wedge *w, const struct camera_view *v)
{
	double c = cos(v->half_h), s = sin(v->half_h);
	double lx = v->fx * c - v->fy * s, ly = v->fy * c + v->fx * s;
	double rx = v->fx * c + v->fy * s, ry = v->fy * c - v->fx * s;

	w->x = v->cx;
	w->y = v->cy;
	w->radius = v->range;
	w->left_nx = ly;
	w->left_ny = -lx;
	w->right_nx = -ry;
	w->right_ny = rx;
	w->fx = v->fx;
	w->fy = v->fy;
	w->cos_half = c;
	w->wide = v->half_h >= CAMERA_PI / 2.0 * 0.999;
}

int camera_wedge_hits_circle(const struct camera_wedge *w, double x, double y,
			     double rad)
{
	double dx = x - w->x, dy = y - w->y, reach = w->radius + rad;

	if (dx * dx + dy * dy > reach * reach)
		return 0;
	if (w->wide)
		return 1;
	/* Below 90 deg the wedge is the meet of two half-planes; widening
	 * both by rad keeps every disc that touches it. */
	return dx * w->left_nx + dy * w->left_ny >= -rad &&
	       dx * w->right_nx + dy * w->right_ny >= -rad;
}

static uint32_t cell_of(double v, double origin, double cell, uint32_t n)
{
	double i = floor((v - origin) / cell);

	if (!(i > 0.0))
		return 0; /* also NaN: a lost robot still lands somewhere */
	if (i >= (double)(n - 1))
		return n - 1;
	return (uint32_t)i;
}

/* Distance from (px, py) to the convex quad b (0 inside). */
static double quad_distance(const struct camera_box_corners *b, double px,
			    double py)
{
	double best = INFINITY;
	int i, inside = 1;

	for (i = 0; i < 4; i++) {
		int j = (i + 1) % 4;
		double ex = b->x[j] - b->x[i], ey = b->y[j] - b->y[i];
		double qx = px - b->x[i], qy = py - b->y[i];
		double len2 = ex * ex + ey * ey, t, dx, dy;

		if (ex * qy - ey * qx < 0.0)
			inside = 0;
		t = len2 > 0.0 ? (qx * ex + qy * ey) / len2 : 0.0;
		t = fmin(fmax(t, 0.0), 1.0);
		dx = qx - t * ex;
		dy = qy - t * ey;
		best = fmin(best, sqrt(dx * dx + dy * dy));
	}
	return inside ? 0.0 : best;
}

static void box_bounds(const struct camera_box_corners *b, double *x0,
		       double *y0, double *x1, double *y1)
{
	int i;

	*x0 = *x1 = b->x[0];
	*y0 = *y1 = b->y[0];
	for (i = 1; i < 4; i++) {
		*x0 = fmin(*x0, b->x[i]);
		*x1 = fmax(*x1, b->x[i]);
		*y0 = fmin(*y0, b->y[i]);
		*y1 = fmax(*y1, b->y[i]);
	}
}

void camera_grid_free(struct camera_grid *g)
{
	free(g->box_start);
	free(g->box_items);
	free(g->box_circle);
	free(g->box_seen);
	free(g->robot_start);
	free(g->robot_items);
	free(g->robot_cell);
	memset(g, 0, sizeof(*g));
}

/* Visit the cells box b overlaps; count them, or file b when items. */
static size_t file_box(const struct camera_grid *g,
		       const struct camera_box_corners *b, uint32_t index,
		       uint32_t *fill, uint32_t *items)
{
	double x0, y0, x1, y1, reach = g->cell * 0.7072;
	uint32_t i, j, i0, i1, j0, j1;
	size_t n = 0;

	box_bounds(b, &x0, &y0, &x1, &y1);
	i0 = cell_of(x0, g->x0, g->cell, g->nx);
	i1 = cell_of(x1, g->x0, g->cell, g->nx);
	j0 = cell_of(y0, g->y0, g->cell, g->ny);
	j1 = cell_of(y1, g->y0, g->cell, g->ny);
	for (j = j0; j <= j1; j++) {
		for (i = i0; i <= i1; i++) {
			double cx = g->x0 + (i + 0.5) * g->cell;
			double cy = g->y0 + (j + 0.5) * g->cell;
			uint32_t c = j * g->nx + i;

			if (quad_distance(b, cx, cy) > reach)
				continue;
			if (items != NULL)
				items[fill[c]++] = index;
			else
				fill[c]++;
			n++;
		}
	}
	return n;
}

int camera_grid_build(struct camera_grid *g, double width, double height,
		      const struct camera_box_corners *boxes, size_t box_count,
		      size_t robot_cap, double range_m)
{
	double x0 = 0.0, y0 = 0.0, x1 = width, y1 = height, cell;
	uint32_t *fill = NULL;
	size_t b, c, cells, filed = 0;

	camera_grid_free(g);
	for (b = 0; b < box_count; b++) {
		double bx0, by0, bx1, by1;

		box_bounds(&boxes[b], &bx0, &by0, &bx1, &by1);
		x0 = fmin(x0, bx0);
		y0 = fmin(y0, by0);
		x1 = fmax(x1, bx1);
		y1 = fmax(y1, by1);
	}
	if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1))
		return -1;
	cell = fmax(range_m / 4.0, MIN_CELL_M);
	while ((x1 - x0) / cell * ((y1 - y0) / cell) > MAX_CELLS)
		cell *= 2.0;
	/* One spare cell round the edge: the border cells also hold whatever
	 * strayed outside. */
	g->cell = cell;
	g->x0 = x0 - cell;
	g->y0 = y0 - cell;
	g->nx = (uint32_t)ceil((x1 - x0) / cell) + 2;
	g->ny = (uint32_t)ceil((y1 - y0) / cell) + 2;
	cells = (size_t)g->nx * g->ny;
	g->box_count = box_count;
	g->robot_cap = robot_cap;
	g->box_start = calloc(cells + 1, sizeof(*g->box_start));
	g->robot_start = calloc(cells + 1, sizeof(*g->robot_start));
	g->robot_items = calloc(robot_cap + 1, sizeof(*g->robot_items));
	g->robot_cell = calloc(robot_cap + 1, sizeof(*g->robot_cell));
	g->box_circle = calloc(3 * box_count + 1, sizeof(*g->box_circle));
	g->box_seen = calloc(box_count + 1, sizeof(*g->box_seen));
	fill = calloc(cells + 1, sizeof(*fill));
	if (!g->box_start || !g->robot_start || !g->robot_items ||
	    !g->robot_cell || !g->box_circle || !g->box_seen || !fill)
		goto fail;

	for (b = 0; b < box_count; b++)
		filed += file_box(g, &boxes[b], (uint32_t)b, fill, NULL);
	g->box_items = calloc(filed + 1, sizeof(*g->box_items));
	if (g->box_items == NULL)
		goto fail;
	for (c = 0; c < cells; c++) {
		g->box_start[c + 1] = g->box_start[c] + fill[c];
		fill[c] = g->box_start[c];
	}
	for (b = 0; b < box_count; b++) {
		const struct camera_box_corners *q = &boxes[b];
		double bx0, by0, bx1, by1;

		file_box(g, q, (uint32_t)b, fill, g->box_items);
		box_bounds(q, &bx0, &by0, &bx1, &by1);
		g->box_circle[3 * b] = (q->x[0] + q->x[2]) / 2.0;
		g->box_circle[3 * b + 1] = (q->y[0] + q->y[2]) / 2.0;
		g->box_circle[3 * b + 2] = hypot(bx1 - bx0, by1 - by0) / 2.0;
	}
	free(fill);
	return 0;
fail:
	free(fill);
	camera_grid_free(g);
	return -1;
}

void camera_grid_place_robots(struct camera_grid *g,
			      const struct scene_cylinder *robots, size_t count)
{
	size_t cells = (size_t)g->nx * g->ny, c, i;
	uint32_t *start = g->robot_start;

	memset(start, 0, (cells + 1) * sizeof(*start));
	for (i = 0; i < count; i++) {
		c = (size_t)cell_of(robots[i].y, g->y0, g->cell, g->ny) *
			    g->nx +
		    cell_of(robots[i].x, g->x0, g->cell, g->nx);
		g->robot_cell[i] = (uint32_t)c;
		start[c + 1]++;
	}
	for (c = 0; c < cells; c++)
		start[c + 1] += start[c];
	/* Stable: within a cell robots keep their index order. The start
	 * entries are used as cursors and restored afterwards. */
	for (i = 0; i < count; i++)
		g->robot_items[start[g->robot_cell[i]]++] = (uint32_t)i;
	for (c = cells; c > 0; c--)
		start[c] = start[c - 1];
	start[0] = 0;
}

/* The cells spanned by the wedge's bounding box. */
static void wedge_cells(const struct camera_grid *g,
			const struct camera_wedge *w, uint32_t *i0,
			uint32_t *i1, uint32_t *j0, uint32_t *j1)
{
	static const double axis[4][2] = {
		{ 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 }
	};
	/* Both ends start at the apex and are moved apart below. */
	/* cppcheck-suppress duplicateAssignExpression */
	double x0 = w->x, x1 = w->x, y0 = w->y, y1 = w->y, r = w->radius;
	int k;

	if (w->wide) {
		x0 -= r;
		x1 += r;
		y0 -= r;
		y1 += r;
	} else {
		/* Edge ends: the edge directions are the normals turned. */
		double ex[2] = { -w->left_ny, w->right_ny };
		double ey[2] = { w->left_nx, -w->right_nx };

		for (k = 0; k < 2; k++) {
			x0 = fmin(x0, w->x + r * ex[k]);
			x1 = fmax(x1, w->x + r * ex[k]);
			y0 = fmin(y0, w->y + r * ey[k]);
			y1 = fmax(y1, w->y + r * ey[k]);
		}
		for (k = 0; k < 4; k++) {
			if (axis[k][0] * w->fx + axis[k][1] * w->fy <
			    w->cos_half)
				continue;
			x0 = fmin(x0, w->x + r * axis[k][0]);
			x1 = fmax(x1, w->x + r * axis[k][0]);
			y0 = fmin(y0, w->y + r * axis[k][1]);
			y1 = fmax(y1, w->y + r * axis[k][1]);
		}
	}
	*i0 = cell_of(x0, g->x0, g->cell, g->nx);
	*i1 = cell_of(x1, g->x0, g->cell, g->nx);
	*j0 = cell_of(y0, g->y0, g->cell, g->ny);
	*j1 = cell_of(y1, g->y0, g->cell, g->ny);
}

void camera_grid_query(struct camera_grid *g, const struct camera_wedge *w,
		       const struct scene_cylinder *robots, size_t self,
		       uint32_t *robots_out, size_t *robot_n,
		       uint32_t *boxes_out, size_t *box_n)
{
	camera_grid_query_marked(g, g->box_seen, &g->stamp, w, robots, self,
				 robots_out, robot_n, boxes_out, box_n);
}

void camera_grid_query_marked(const struct camera_grid *g, uint32_t *box_seen,
			      uint32_t *stamp, const struct camera_wedge *w,
			      const struct scene_cylinder *robots, size_t self,
			      uint32_t *robots_out, size_t *robot_n,
			      uint32_t *boxes_out, size_t *box_n)
{
	double half_diag = g->cell * 0.7072;
	uint32_t i, j, i0, i1, j0, j1, k;
	size_t nr = 0, nb = 0;

	if (++*stamp == 0) {
		memset(box_seen, 0, g->box_count * sizeof(*box_seen));
		*stamp = 1;
	}
	wedge_cells(g, w, &i0, &i1, &j0, &j1);
	for (j = j0; j <= j1; j++) {
		for (i = i0; i <= i1; i++) {
			uint32_t c = j * g->nx + i;
			int border = i == 0 || j == 0 || i == g->nx - 1 ||
				     j == g->ny - 1;

			if (!border &&
			    !camera_wedge_hits_circle(w,
						      g->x0 + (i + 0.5) *
								      g->cell,
						      g->y0 + (j + 0.5) *
								      g->cell,
						      half_diag))
				continue;
			for (k = g->robot_start[c]; k < g->robot_start[c + 1];
			     k++) {
				uint32_t r = g->robot_items[k];
				const struct scene_cylinder *q = &robots[r];

				if (r != self &&
				    camera_wedge_hits_circle(w, q->x, q->y,
							     q->radius))
					robots_out[nr++] = r;
			}
			for (k = g->box_start[c]; k < g->box_start[c + 1];
			     k++) {
				uint32_t b = g->box_items[k];
				const double *s = &g->box_circle[3 * b];

				if (box_seen[b] == *stamp)
					continue;
				box_seen[b] = *stamp;
				if (camera_wedge_hits_circle(w, s[0], s[1],
							     s[2]))
					boxes_out[nb++] = b;
			}
		}
	}
	*robot_n = nr;
	*box_n = nb;
}
