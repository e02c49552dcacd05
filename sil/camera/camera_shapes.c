/*
 * camera_shapes.c - boxes and cylinders as one camera sees them
 * (camera_shapes.h).
 */
#include <math.h>

#include "camera_shapes.h"

/* A cylinder's sheet gets a segment per this many pixels of its width,
 * within these bounds: the outline then stays within a small fraction of
 * a pixel of the true curve. */
#define SHEET_SEGMENT_PX 6.0
#define SHEET_MIN_SEGMENTS 2
#define SHEET_MAX_SEGMENTS 12

void camera_box_corners_init(struct camera_box_corners *out,
			     const struct scene_box *b)
{
	double ux = cos(b->yaw), uy = sin(b->yaw);
	double hx = b->sx / 2.0, hy = b->sy / 2.0;
	static const double sign_u[4] = { -1.0, 1.0, 1.0, -1.0 };
	static const double sign_v[4] = { -1.0, -1.0, 1.0, 1.0 };
	int i;

	for (i = 0; i < 4; i++) {
		double a = sign_u[i] * hx, c = sign_v[i] * hy;

		out->x[i] = b->cx + ux * a - uy * c;
		out->y[i] = b->cy + uy * a + ux * c;
	}
	out->height = b->height;
}

void camera_shape_box(const struct camera_view *v,
		      const struct camera_box_corners *b, const uint8_t rgba[4],
		      struct camera_vbuf *out)
{
	struct camera_clip low[4], high[4], quad[4];
	int i, projected = 0;

	if (!(b->height > 0.0))
		return;
	for (i = 0; i < 4; i++) {
		int j = (i + 1) % 4;
		double ex = b->x[j] - b->x[i], ey = b->y[j] - b->y[i];

		/* Outward normal of a counter-clockwise edge: (ey, -ex). */
		if (ey * (v->cx - b->x[i]) - ex * (v->cy - b->y[i]) <= 0.0)
			continue;
		if (!projected) {
			int k;

			for (k = 0; k < 4; k++) {
				low[k] = camera_view_point(v, b->x[k], b->y[k],
							   0.0);
				high[k] = camera_view_point(v, b->x[k], b->y[k],
							    b->height);
			}
			projected = 1;
		}
		quad[0] = low[i];
		quad[1] = low[j];
		quad[2] = high[j];
		quad[3] = high[i];
		camera_view_polygon(v, quad, 4, rgba, out);
	}
	if (projected && v->cz > b->height)
		camera_view_polygon(v, high, 4, rgba, out);
}

/* Number of segments for a sheet spanning span_rad of bearing. */
static int sheet_segments(const struct camera_view *v, double span_rad)
{
	double want = ceil(span_rad / (SHEET_SEGMENT_PX * v->px_rad));

	if (want < SHEET_MIN_SEGMENTS)
		return SHEET_MIN_SEGMENTS;
	if (want > SHEET_MAX_SEGMENTS)
		return SHEET_MAX_SEGMENTS;
	return (int)want;
}

void camera_shape_cylinder(const struct camera_view *v,
			   const struct scene_cylinder *c,
			   const uint8_t rgba[4], struct camera_vbuf *out)
{
	struct camera_clip low[SHEET_MAX_SEGMENTS + 1];
	struct camera_clip high[SHEET_MAX_SEGMENTS + 1];
	double dx = c->x - v->cx, dy = c->y - v->cy;
	double d2 = dx * dx + dy * dy, r = c->radius, r2 = r * r;
	double d, half, centre, lo, hi, step_c, step_s, ux, uy;
	int k, j, above;

	if (!(r > 0.0) || !(c->height > 0.0) || d2 <= r2 * (1.0 + 1e-9))
		return;
	d = sqrt(d2);
	half = asin(r / d);
	/* Bearing of the axis from the heading, left positive. */
	centre = atan2(-v->fy * dx + v->fx * dy, v->fx * dx + v->fy * dy);
	lo = fmax(centre - half, -v->half_h);
	hi = fmin(centre + half, v->half_h);
	if (!(lo < hi))
		return;
	k = sheet_segments(v, hi - lo);
	/* Seen from above, the outline's top is the far rim of the top. */
	above = v->cz > c->height;
	ux = v->fx * cos(lo) - v->fy * sin(lo);
	uy = v->fy * cos(lo) + v->fx * sin(lo);
	step_c = cos((hi - lo) / k);
	step_s = sin((hi - lo) / k);
	for (j = 0; j <= k; j++) {
		double along = ux * dx + uy * dy;
		double off2 = r2 - (d2 - along * along);
		double chord = off2 > 0.0 ? sqrt(off2) : 0.0;
		double near = along - chord, top = above ? along + chord : near;
		double nx;

		low[j] = camera_view_point(v, v->cx + ux * near,
					   v->cy + uy * near, 0.0);
		high[j] = camera_view_point(v, v->cx + ux * top,
					    v->cy + uy * top, c->height);
		nx = ux * step_c - uy * step_s;
		uy = uy * step_c + ux * step_s;
		ux = nx;
	}
	for (j = 0; j < k; j++) {
		struct camera_clip quad[4] = { low[j], low[j + 1], high[j + 1],
					       high[j] };

		camera_view_polygon(v, quad, 4, rgba, out);
	}
}
