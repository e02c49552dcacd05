/*
 * scene.c - the world as the cameras and snapshots see it (scene.h),
 * refreshed lazily: only the moving parts, only when asked.
 */
#include <math.h>

#include "world_internal.h"

void world_scene_init(struct world *w)
{
	const struct scenario *sc = w->sc;
	struct scene *s = &w->scene;

	s->arena_width = sc->arena.width;
	s->arena_height = sc->arena.height;
	s->boxes = w->boxes;
	s->box_count = w->solid_count;
	s->home.x = sc->home.x;
	s->home.y = sc->home.y;
	s->home.radius = sc->home.radius;
	s->home.height = sc->home.height;
	s->home.yaw = 0.0;
	s->home.colour = SCENE_RED;
	s->object.radius = sc->object.radius;
	s->object.height = sc->object.height;
	s->object.colour = SCENE_BLUE;
	s->robots = w->scene_robots;
	s->robot_count = w->robot_count;
	w->scene_fresh = 0;
}

const struct scene *world_scene(struct world *w)
{
	struct scene *s;
	struct world_pose p;
	size_t i;

	if (!w)
		return NULL;
	s = &w->scene;
	if (w->scene_fresh)
		return s;
	p = world_object_pose(w);
	s->object.x = p.x;
	s->object.y = p.y;
	s->object.yaw = p.yaw;
	for (i = 0; i < w->robot_count; i++) {
		struct scene_cylinder *c = &w->scene_robots[i];

		p = world_robot_pose(w, i);
		c->x = p.x;
		c->y = p.y;
		c->yaw = p.yaw;
		c->radius = KHEPERA_RADIUS_M;
		c->height = KHEPERA_HEIGHT_M;
		c->colour = w->robots[i].shell == HAL_SHELL_ORANGE ?
				    SCENE_ORANGE :
				    SCENE_GREEN;
	}
	s->time_s = w->time_s;
	w->scene_fresh = 1;
	return s;
}
