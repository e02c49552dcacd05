/*
 * scene.h - a read-only picture of the world at one instant, in 3D.
 *
 * The physics world (sil/world) keeps one up to date; the cameras
 * (sil/camera) and the top-down snapshots (sil/report) draw from it without
 * knowing about ODE. Same coordinates as scenario.h; z up from the floor.
 */
#ifndef SIL_SCENE_H
#define SIL_SCENE_H

#include <stddef.h>

enum scene_colour {
	SCENE_GREY = 0, /* walls and blocks */
	SCENE_RED,      /* Home */
	SCENE_BLUE,     /* the object */
	SCENE_GREEN,    /* a robot's shell */
	SCENE_ORANGE    /* a guide robot's shell */
};

/* An upright box: centre (cx, cy) on the floor, full sizes, yaw about z. */
struct scene_box {
	double cx, cy, sx, sy, height, yaw;
};

/* An upright cylinder standing on the floor. */
struct scene_cylinder {
	double x, y, radius, height;
	double yaw; /* for robots: heading, camera looks along it */
	enum scene_colour colour;
};

struct scene {
	double arena_width, arena_height;
	const struct scene_box *boxes; /* every wall and block, static */
	size_t box_count;
	struct scene_cylinder home;
	struct scene_cylinder object;
	const struct scene_cylinder *robots;
	size_t robot_count;
	double time_s;
};

#endif /* SIL_SCENE_H */
