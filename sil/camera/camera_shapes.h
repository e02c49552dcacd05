/*
 * camera_shapes.h - the scene's solids as one camera sees them.
 *
 * Only what faces the camera is made: a box's sides that face it (and its
 * top when the camera is above it), and for an upright cylinder the sheet
 * between its silhouette's lower and upper outlines, sampled along
 * bearings from the camera, with as many segments as its width in pixels
 * needs. Every triangle lies inside the solid, so depth-testing against
 * other solids is exact (docs/camera.md, "Geometry").
 */
#ifndef SIL_CAMERA_SHAPES_H
#define SIL_CAMERA_SHAPES_H

#include "camera_view.h"
#include "scene.h"

/* A box's floor corners counter-clockwise, made once per static scene. */
struct camera_box_corners {
	double x[4], y[4];
	double height;
};

void camera_box_corners_init(struct camera_box_corners *out,
			     const struct scene_box *b);

/* Append what v sees of the box to out, in rgba. */
void camera_shape_box(const struct camera_view *v,
		      const struct camera_box_corners *b, const uint8_t rgba[4],
		      struct camera_vbuf *out);

/* Append what v sees of the upright cylinder c to out, in rgba. Nothing
 * when the camera is inside it. */
void camera_shape_cylinder(const struct camera_view *v,
			   const struct scene_cylinder *c,
			   const uint8_t rgba[4], struct camera_vbuf *out);

#endif /* SIL_CAMERA_SHAPES_H */
