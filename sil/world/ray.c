/*
 * ray.c - the sensors' rays: one quadtree query gathers what lies near a
 * robot, then each ray of each sensor is tested against that short list
 * (box test first, then ODE's ray collider).
 */
#include <math.h>

#include "world_internal.h"

/* Rays start this far inside the body's rim, so a neighbour pressed into
 * the shell still lies ahead of the ray and is seen at distance 0. */
#define WORLD_SENSOR_INSET_M 0.01
/* The probe reaches from the floor to above every sensor. */
#define WORLD_PROBE_HEIGHT_M 0.1

void world_fan_init(struct world_fan *fan, double angle, double spread)
{
	int k;

	fan->mount[0] = (KHEPERA_RADIUS_M - WORLD_SENSOR_INSET_M) * cos(angle);
	fan->mount[1] = (KHEPERA_RADIUS_M - WORLD_SENSOR_INSET_M) * sin(angle);
	for (k = 0; k < 3; k++) {
		fan->dir[k][0] = cos(angle + (1 - k) * spread);
		fan->dir[k][1] = sin(angle + (1 - k) * spread);
	}
}

struct gather {
	struct world *w;
	dGeomID self;
};

static void gather_near(void *data, dGeomID a, dGeomID b)
{
	struct gather *g = data;
	struct world *w = g->w;
	dGeomID other = a == w->probe ? b : a;
	struct world_near *n;

	if (other == g->self || w->near_count >= w->near_cap)
		return;
	n = &w->near[w->near_count++];
	n->geom = other;
	dGeomGetAABB(other, n->aabb);
	n->radius = -1.0;
}

void world_gather_near(struct world *w, const struct world_robot *r,
		       double reach)
{
	const dReal *p = dBodyGetPosition(r->body);
	struct gather g = { w, r->geom };

	w->near_count = 0;
	dGeomBoxSetLengths(w->probe, 2.0 * reach, 2.0 * reach,
			   WORLD_PROBE_HEIGHT_M);
	dGeomSetPosition(w->probe, p[0], p[1], 0.5 * WORLD_PROBE_HEIGHT_M);
	/* the quadtree visits only the blocks the probe's box overlaps */
	dSpaceCollide2(w->probe, (dGeomID)w->space, &g, gather_near);
}

/* Slack on a footprint's radius: far above the rounding of ODE's
 * ray-cylinder test, far below anything a sensor resolves. */
#define WORLD_FOOTPRINT_SLACK_M 1e-7

/* True when the ray surely misses n's upright cylinder: its segment stays
 * farther than the radius from the axis. ODE would find no contact, so
 * skipping dCollide() changes nothing but the time. */
static int misses_footprint(const struct world_near *n, const double o[3],
			    const double dir[2], double length)
{
	double qx = n->cx - o[0], qy = n->cy - o[1];
	double t = qx * dir[0] + qy * dir[1], dx, dy;
	double reach = n->radius + WORLD_FOOTPRINT_SLACK_M;

	if (n->radius < 0.0)
		return 0;
	t = fmin(fmax(t, 0.0), length);
	dx = qx - t * dir[0];
	dy = qy - t * dir[1];
	return dx * dx + dy * dy > reach * reach;
}

/* Nearest hit along one ray among the gathered geoms, HUGE_VAL if none. */
static double cast(const struct world_rays *rays, const double o[3],
		   const double dir[2], double length)
{
	double ex = o[0] + length * dir[0], ey = o[1] + length * dir[1];
	double x0 = fmin(o[0], ex), x1 = fmax(o[0], ex);
	double y0 = fmin(o[1], ey), y1 = fmax(o[1], ey);
	double nearest = HUGE_VAL;
	int placed = 0;
	size_t i;

	for (i = 0; i < rays->count; i++) {
		const struct world_near *n = &rays->near[i];
		dContactGeom hit;

		if (n->aabb[0] > x1 || n->aabb[1] < x0 || n->aabb[2] > y1 ||
		    n->aabb[3] < y0 || n->aabb[4] > o[2] || n->aabb[5] < o[2] ||
		    misses_footprint(n, o, dir, length))
			continue;
		if (!placed) {
			dGeomRaySetLength(rays->ray, length);
			dGeomRaySet(rays->ray, o[0], o[1], o[2], dir[0], dir[1],
				    0.0);
			placed = 1;
		}
		if (dCollide(rays->ray, n->geom, 1, &hit, sizeof(hit)) == 1 &&
		    hit.depth < nearest)
			nearest = hit.depth;
	}
	return nearest;
}

void world_sensor_fan(const struct world_rays *rays,
		      const struct world_robot *r, const struct world_fan *fan,
		      double z, double range, double d[3])
{
	const dReal *p = dBodyGetPosition(r->body);
	const dReal *rot = dBodyGetRotation(r->body);
	/* the body turns about z only: its x axis is (cos yaw, sin yaw) */
	double c = rot[0], s = rot[4];
	double o[3];
	int k;

	o[0] = p[0] + c * fan->mount[0] - s * fan->mount[1];
	o[1] = p[1] + s * fan->mount[0] + c * fan->mount[1];
	o[2] = z;
	for (k = 0; k < 3; k++) {
		double dir[2] = { c * fan->dir[k][0] - s * fan->dir[k][1],
				  s * fan->dir[k][0] + c * fan->dir[k][1] };
		double hit = cast(rays, o, dir, range + WORLD_SENSOR_INSET_M);

		if (hit > range + WORLD_SENSOR_INSET_M)
			d[k] = HUGE_VAL;
		else
			d[k] = fmax(0.0, hit - WORLD_SENSOR_INSET_M);
	}
}
