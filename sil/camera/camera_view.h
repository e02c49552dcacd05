/*
 * camera_view.h - one camera's view: world to clip space, clipping to its
 * frustum, and the strip of the rig's framebuffer it lands in.
 *
 * The rig draws every camera with a single draw call, so nothing here is
 * GL state: each camera's transform is applied on the CPU and its
 * triangles are clipped to its own frustum (a hair inside it), then mapped
 * into its strip. OSMesa only rasterises and depth-tests, and no triangle
 * can spill into a neighbour's strip (docs/camera.md, "Pipeline").
 */
#ifndef SIL_CAMERA_VIEW_H
#define SIL_CAMERA_VIEW_H

#include <stddef.h>
#include <stdint.h>

#include "camera/camera.h"

#define CAMERA_PI 3.14159265358979323846 /* strict C11 has no M_PI */

/* One vertex as OSMesa gets it: clip coordinates of the whole framebuffer
 * and a flat colour. */
struct camera_vertex {
	float x, y, z, w;
	uint8_t rgba[4];
};

/* A growing array of triangles (3 vertices each). failed is set, and
 * further triangles dropped, when memory runs out. */
struct camera_vbuf {
	struct camera_vertex *v;
	size_t count;
	size_t cap;
	int failed;
};

/* A point in the camera's own clip space. */
struct camera_clip {
	double x, y, z, w;
};

struct camera_view {
	double cx, cy, cz; /* camera position */
	double fx, fy;     /* heading (unit, horizontal) */
	double cos_pitch, sin_pitch;
	double inv_tan_h, inv_tan_v;
	double depth_a, depth_b; /* z_clip = depth_a * depth + depth_b */
	double strip_sx, strip_ox, strip_sy, strip_oy;
	double half_h; /* widest horizontal half-angle seen */
	double range;
	double px_rad; /* horizontal angle of one pixel */
};

/*
 * Set up robot's camera for the strip at (col, row) of a framebuffer of
 * cols x rows strips, with its near plane near_m ahead. p must be valid
 * (camera_params_valid()).
 */
void camera_view_init(struct camera_view *v, const struct camera_params *p,
		      const struct scene_cylinder *robot, double near_m,
		      uint32_t col, uint32_t row, uint32_t cols, uint32_t rows);

/* Non-zero when p describes a camera that can be rendered. */
int camera_params_valid(const struct camera_params *p);

/* World point (x, y, z) in the camera's clip space. */
struct camera_clip camera_view_point(const struct camera_view *v, double x,
				     double y, double z);

/*
 * Clip the convex polygon pts[0..n-1] (3 <= n <= 4, in clip space) to the
 * camera's frustum and append it to out as a fan of triangles in rgba.
 * Polygons wholly outside add nothing.
 */
void camera_view_polygon(const struct camera_view *v,
			 const struct camera_clip *pts, int n,
			 const uint8_t rgba[4], struct camera_vbuf *out);

/* Forget out's triangles, keeping its memory. */
void camera_vbuf_clear(struct camera_vbuf *out);
void camera_vbuf_free(struct camera_vbuf *out);

#endif /* SIL_CAMERA_VIEW_H */
