/*
 * camera_view.c - world to clip space, and clipping to one camera's
 * frustum into its strip of the framebuffer (camera_view.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "camera_view.h"

/*
 * Clip a hair inside the frustum, so that OSMesa never has to clip (its
 * clipper is slow) and rounding never puts a vertex outside a strip. A
 * pixel centre is half a pixel inside the strip, so nothing visible moves.
 */
#define CLIP_SHRINK (1.0 - 1e-6)
#define PLANES 6
#define MAX_POLY (4 + PLANES)

int camera_params_valid(const struct camera_params *p)
{
	double half = CAMERA_PI / 2.0;

	if (p == NULL || p->width_px == 0 || p->band_rows == 0)
		return 0;
	if (!isfinite(p->fov_rad) || !isfinite(p->band_rad) ||
	    !isfinite(p->pitch_rad) || !isfinite(p->range_m) ||
	    !isfinite(p->height_m))
		return 0;
	if (p->fov_rad <= 0.0 || p->fov_rad >= CAMERA_PI * 0.99)
		return 0;
	if (p->band_rad <= 0.0 ||
	    fabs(p->pitch_rad) + p->band_rad / 2.0 >= half * 0.99)
		return 0;
	return p->range_m > 0.0 && p->height_m > 0.0;
}

void camera_view_init(struct camera_view *v, const struct camera_params *p,
		      const struct scene_cylinder *robot, double near_m,
		      uint32_t col, uint32_t row, uint32_t cols, uint32_t rows)
{
	double tan_h = tan(p->fov_rad / 2.0), tan_v = tan(p->band_rad / 2.0);
	double n = near_m, f = p->range_m, widest;

	v->cx = robot->x;
	v->cy = robot->y;
	v->cz = p->height_m;
	v->fx = cos(robot->yaw);
	v->fy = sin(robot->yaw);
	v->cos_pitch = cos(p->pitch_rad);
	v->sin_pitch = sin(p->pitch_rad);
	v->inv_tan_h = 1.0 / tan_h;
	v->inv_tan_v = 1.0 / tan_v;
	v->depth_a = (f + n) / (f - n);
	v->depth_b = -2.0 * f * n / (f - n);
	v->strip_sx = 1.0 / cols;
	v->strip_ox = -1.0 + (2.0 * col + 1.0) / cols;
	v->strip_sy = 1.0 / rows;
	v->strip_oy = -1.0 + (2.0 * row + 1.0) / rows;
	/* Pitched, the band's lower corners look wider than fov/2. */
	widest = v->cos_pitch - tan_v * fabs(v->sin_pitch);
	v->half_h = widest > 0.0 ? atan(tan_h / widest) : CAMERA_PI / 2.0;
	v->range = f;
	v->px_rad = p->fov_rad / p->width_px;
}

struct camera_clip camera_view_point(const struct camera_view *v, double x,
				     double y, double z)
{
	double rx = x - v->cx, ry = y - v->cy, rz = z - v->cz;
	double fwd = v->fx * rx + v->fy * ry;
	double left = -v->fy * rx + v->fx * ry;
	double up = rz * v->cos_pitch + fwd * v->sin_pitch;
	double depth = fwd * v->cos_pitch - rz * v->sin_pitch;
	struct camera_clip c;

	/* Eye x points right: pixel 0, the image's left, is the robot's. */
	c.x = -left * v->inv_tan_h;
	c.y = up * v->inv_tan_v;
	c.z = v->depth_a * depth + v->depth_b;
	c.w = depth;
	return c;
}

/* Signed distance to frustum plane k, >= 0 inside. */
static double plane_distance(const struct camera_clip *c, int k)
{
	double w = c->w * CLIP_SHRINK;

	switch (k) {
	case 0:
		return w - c->x;
	case 1:
		return w + c->x;
	case 2:
		return w - c->y;
	case 3:
		return w + c->y;
	case 4:
		return w - c->z; /* far: range_m */
	default:
		return w + c->z; /* near */
	}
}

static unsigned outcode(const struct camera_clip *c)
{
	double w = c->w * CLIP_SHRINK;

	/* Bit k set when outside plane k of plane_distance(); written so
	 * that a NaN (a lost pose) is outside every plane. */
	return (unsigned)!(c->x <= w) | (unsigned)!(c->x >= -w) << 1 |
	       (unsigned)!(c->y <= w) << 2 | (unsigned)!(c->y >= -w) << 3 |
	       (unsigned)!(c->z <= w) << 4 | (unsigned)!(c->z >= -w) << 5;
}

/* Sutherland-Hodgman against one plane; returns the new vertex count. */
static int clip_plane(const struct camera_clip *in, int n, int k,
		      struct camera_clip *out)
{
	int i, m = 0;

	for (i = 0; i < n; i++) {
		const struct camera_clip *a = &in[i], *b = &in[(i + 1) % n];
		double da = plane_distance(a, k), db = plane_distance(b, k);

		if (da >= 0.0)
			out[m++] = *a;
		if ((da >= 0.0) != (db >= 0.0)) {
			double t = da / (da - db);

			out[m].x = a->x + t * (b->x - a->x);
			out[m].y = a->y + t * (b->y - a->y);
			out[m].z = a->z + t * (b->z - a->z);
			out[m].w = a->w + t * (b->w - a->w);
			m++;
		}
	}
	return m;
}

static int vbuf_reserve(struct camera_vbuf *out, size_t more)
{
	struct camera_vertex *grown;
	size_t cap;

	if (out->failed)
		return -1;
	if (out->count + more <= out->cap)
		return 0;
	cap = out->cap ? out->cap : 1024;
	while (cap < out->count + more)
		cap *= 2;
	grown = realloc(out->v, cap * sizeof(*grown));
	if (grown == NULL) {
		out->failed = 1;
		return -1;
	}
	out->v = grown;
	out->cap = cap;
	return 0;
}

static void put_vertex(const struct camera_view *v, const struct camera_clip *c,
		       const uint8_t rgba[4], struct camera_vertex *out)
{
	out->x = (float)(c->x * v->strip_sx + c->w * v->strip_ox);
	out->y = (float)(c->y * v->strip_sy + c->w * v->strip_oy);
	out->z = (float)c->z;
	out->w = (float)c->w;
	memcpy(out->rgba, rgba, 4);
}

void camera_view_polygon(const struct camera_view *v,
			 const struct camera_clip *pts, int n,
			 const uint8_t rgba[4], struct camera_vbuf *out)
{
	struct camera_clip buf[2][MAX_POLY];
	const struct camera_clip *poly = pts;
	unsigned all = 0, any = 0;
	struct camera_vertex *dst;
	int i, k, cur = 0;

	all = ~0u;
	for (i = 0; i < n; i++) {
		unsigned code = outcode(&pts[i]);

		all &= code;
		any |= code;
	}
	if (all != 0)
		return; /* wholly outside one plane */
	for (k = 0; k < PLANES && n >= 3; k++) {
		if (!(any & (1u << k)))
			continue;
		n = clip_plane(poly, n, k, buf[cur]);
		poly = buf[cur];
		cur ^= 1;
	}
	if (n < 3 || vbuf_reserve(out, 3 * (size_t)(n - 2)) != 0)
		return;
	dst = out->v + out->count;
	for (i = 1; i + 1 < n; i++) {
		put_vertex(v, &poly[0], rgba, dst++);
		put_vertex(v, &poly[i], rgba, dst++);
		put_vertex(v, &poly[i + 1], rgba, dst++);
	}
	out->count += 3 * (size_t)(n - 2);
}

void camera_vbuf_clear(struct camera_vbuf *out)
{
	out->count = 0;
	out->failed = 0;
}

void camera_vbuf_free(struct camera_vbuf *out)
{
	free(out->v);
	memset(out, 0, sizeof(*out));
}
