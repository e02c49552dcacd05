/*
 * camera_cull.h - what can fall in one camera's view, without looking at
 * everything: a uniform grid over the arena holds the static boxes (built
 * once per scene) and the robots (re-bucketed every render, O(robots));
 * a camera visits only the cells its wedge (range and horizontal field of
 * view) touches. Every test is conservative: what it lets through is then
 * clipped exactly (docs/camera.md, "Culling").
 */
#ifndef SIL_CAMERA_CULL_H
#define SIL_CAMERA_CULL_H

#include <stddef.h>
#include <stdint.h>

#include "camera_shapes.h"
#include "camera_view.h"

/* The floor region a camera can see: apex, range and bearing limits. */
struct camera_wedge {
	double x, y, radius;
	double left_nx, left_ny; /* inward normals of the two edges */
	double right_nx, right_ny;
	double fx, fy, cos_half;
	int wide; /* half-angle >= 90 deg: range only */
};

void camera_wedge_init(struct camera_wedge *w, const struct camera_view *v);

/* Non-zero unless the disc (x, y, rad) surely misses the wedge. */
int camera_wedge_hits_circle(const struct camera_wedge *w, double x, double y,
			     double rad);

struct camera_grid {
	double x0, y0, cell;
	uint32_t nx, ny;
	size_t box_count;
	uint32_t *box_start; /* nx * ny + 1: CSR of box indices by cell */
	uint32_t *box_items;
	double *box_circle; /* per box: centre x, y and radius */
	uint32_t *box_seen; /* per box: stamp of the last query */
	uint32_t stamp;
	size_t robot_cap;
	uint32_t *robot_start; /* nx * ny + 1: CSR of robot indices */
	uint32_t *robot_items;
	uint32_t *robot_cell; /* scratch: each robot's cell */
};

/*
 * (Re)build g for an arena of width x height with the given boxes and
 * room for robot_cap robots; cells are sized from range_m. Returns 0, or
 * -1 when memory runs out (g is then empty but can be freed or rebuilt).
 */
int camera_grid_build(struct camera_grid *g, double width, double height,
		      const struct camera_box_corners *boxes, size_t box_count,
		      size_t robot_cap, double range_m);

/* Bucket robots[0..count-1] (count <= robot_cap) by cell. */
void camera_grid_place_robots(struct camera_grid *g,
			      const struct scene_cylinder *robots,
			      size_t count);

/*
 * The robots (except self) and boxes that may fall in wedge w, each once,
 * in a fixed order: robot indices into robots_out (room for robot_cap),
 * box indices into boxes_out (room for box_count). robots is the array
 * last placed.
 */
void camera_grid_query(struct camera_grid *g, const struct camera_wedge *w,
		       const struct scene_cylinder *robots, size_t self,
		       uint32_t *robots_out, size_t *robot_n,
		       uint32_t *boxes_out, size_t *box_n);

/* The same, with the caller's own marks (box_count entries, and their
 * stamp, both zero at first) instead of g's, so that queries on different
 * threads may run at once. */
void camera_grid_query_marked(const struct camera_grid *g, uint32_t *box_seen,
			      uint32_t *stamp, const struct camera_wedge *w,
			      const struct scene_cylinder *robots, size_t self,
			      uint32_t *robots_out, size_t *robot_n,
			      uint32_t *boxes_out, size_t *box_n);

void camera_grid_free(struct camera_grid *g);

#endif /* SIL_CAMERA_CULL_H */
