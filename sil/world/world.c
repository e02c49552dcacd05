/*
 * world.c - the ODE world: the arena's static boxes, Home, the object and
 * the robots' bodies; contacts and the fixed step (docs/physics.md).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "world_internal.h"

#define WORLD_MAX_CONTACTS 4 /* per touching pair */
#define WORLD_BODY_MU 0.3    /* shell on shell, wall or object */
#define WORLD_FLOOR_THICKNESS_M 0.1
#define WORLD_QUADTREE_LEAF_M 0.5 /* smallest quadtree block, about */
#define WORLD_QUADTREE_MAX_DEPTH 8
#define WORLD_SOLVER_ITERATIONS 20
#define WORLD_CONTACT_MAX_VEL 0.1 /* m/s: overlaps are undone gently */
#define WORLD_CONTACT_LAYER_M 0.0005

static void set_err(char *err, size_t len, const char *fmt, ...)
{
	va_list ap;

	if (!err || !len)
		return;
	va_start(ap, fmt);
	vsnprintf(err, len, fmt, ap);
	va_end(ap);
}

static void yaw_quaternion(double yaw, dQuaternion q)
{
	q[0] = cos(0.5 * yaw);
	q[1] = 0.0;
	q[2] = 0.0;
	q[3] = sin(0.5 * yaw);
}

static double body_yaw(dBodyID body)
{
	const dReal *q = dBodyGetQuaternion(body);
	double yaw = 2.0 * atan2(q[3], q[0]);

	if (yaw > WORLD_PI)
		yaw -= 2.0 * WORLD_PI;
	else if (yaw <= -WORLD_PI)
		yaw += 2.0 * WORLD_PI;
	return yaw;
}

static struct world_pose body_pose(dBodyID body)
{
	const dReal *p = dBodyGetPosition(body);
	struct world_pose pose = { p[0], p[1], body_yaw(body) };

	return pose;
}

static void set_body_pose(dBodyID body, struct world_pose pose)
{
	dQuaternion q;

	/* cppcheck sees no ODE header, so not that dQuaternion is an array. */
	/* cppcheck-suppress uninitvar */
	yaw_quaternion(pose.yaw, q);
	dBodySetPosition(body, pose.x, pose.y, 0.0);
	dBodySetQuaternion(body, q);
	dBodySetLinearVel(body, 0.0, 0.0, 0.0);
	dBodySetAngularVel(body, 0.0, 0.0, 0.0);
}

/* No force ever leaves the floor's plane (see contact_near), so only
 * rounding could tip a body: after each step keep just x, y and yaw. */
static void keep_planar(dBodyID body)
{
	const dReal *p = dBodyGetPosition(body);
	const dReal *v = dBodyGetLinearVel(body);
	const dReal *av = dBodyGetAngularVel(body);
	double x = p[0], y = p[1], vx = v[0], vy = v[1], wz = av[2];
	dQuaternion q;

	/* As in set_body_pose(): */
	/* cppcheck-suppress uninitvar */
	yaw_quaternion(body_yaw(body), q);
	dBodySetPosition(body, x, y, 0.0);
	dBodySetQuaternion(body, q);
	dBodySetLinearVel(body, vx, vy, 0.0);
	dBodySetAngularVel(body, 0.0, 0.0, wz);
}

static void set_bits(dGeomID g, unsigned category, unsigned collide)
{
	dGeomSetCategoryBits(g, category);
	dGeomSetCollideBits(g, collide);
}

/* A static upright box standing on the floor, remembered for the scene. */
static void add_solid(struct world *w, struct scene_box box)
{
	dGeomID g = dCreateBox(w->space, box.sx, box.sy, box.height);
	dMatrix3 r;

	dGeomSetPosition(g, box.cx, box.cy, 0.5 * box.height);
	dRFromAxisAndAngle(r, 0.0, 0.0, 1.0, box.yaw);
	dGeomSetRotation(g, r);
	set_bits(g, WORLD_CAT_STATIC, WORLD_CAT_ROBOT | WORLD_CAT_OBJECT);
	w->solids[w->solid_count] = g;
	w->boxes[w->solid_count] = box;
	w->solid_count++;
}

/* The boundary walls stand outside the arena, their inner faces on its
 * edges, and the horizontal ones are long enough to close the corners. */
static void add_boundary(struct world *w)
{
	const struct scenario *sc = w->sc;
	double wd = sc->arena.width, ht = sc->arena.height;
	double t = sc->arena.wall_thickness, h = sc->arena.wall_height;
	struct scene_box south = { 0.5 * wd, -0.5 * t, wd + 2 * t, t, h, 0 };
	struct scene_box north = { 0.5 * wd, ht + 0.5 * t, wd + 2 * t, t, h, 0 };
	struct scene_box west = { -0.5 * t, 0.5 * ht, t, ht, h, 0 };
	struct scene_box east = { wd + 0.5 * t, 0.5 * ht, t, ht, h, 0 };

	add_solid(w, south);
	add_solid(w, north);
	add_solid(w, west);
	add_solid(w, east);
}

/* A wall segment becomes a box centred on it, exactly as long as the
 * segment (flat ends, as scenario validation measures walls). */
static void add_wall(struct world *w, const struct scenario_wall *wall)
{
	double dx = wall->x1 - wall->x0, dy = wall->y1 - wall->y0;
	double t = wall->thickness > 0 ? wall->thickness :
					 w->sc->arena.wall_thickness;
	double h = wall->height > 0 ? wall->height : w->sc->arena.wall_height;
	struct scene_box box;

	box.cx = 0.5 * (wall->x0 + wall->x1);
	box.cy = 0.5 * (wall->y0 + wall->y1);
	box.sx = fmax(hypot(dx, dy), 1e-3);
	box.sy = t;
	box.height = h;
	box.yaw = atan2(dy, dx);
	add_solid(w, box);
}

static void add_block(struct world *w, const struct scenario_block *b)
{
	struct scene_box box;

	box.cx = 0.5 * (b->x0 + b->x1);
	box.cy = 0.5 * (b->y0 + b->y1);
	box.sx = b->x1 - b->x0;
	box.sy = b->y1 - b->y0;
	box.height = b->height > 0 ? b->height : w->sc->arena.wall_height;
	box.yaw = 0.0;
	add_solid(w, box);
}

/* A quadtree deep enough that its leaves are about half a metre: rays and
 * contacts then test only their neighbourhood (dxHashSpace::collide2 would
 * test every geom for every ray). */
static dSpaceID make_space(const struct scenario *sc)
{
	double margin = sc->arena.wall_thickness + 0.5;
	double side = fmax(sc->arena.width, sc->arena.height) + 2 * margin;
	dVector3 centre = { 0.5 * sc->arena.width, 0.5 * sc->arena.height, 0.0,
			    0.0 };
	dVector3 extents = { 0.5 * sc->arena.width + margin,
			     0.5 * sc->arena.height + margin, 10.0, 0.0 };
	int depth = 0;

	while (depth < WORLD_QUADTREE_MAX_DEPTH &&
	       side / (double)(1 << (depth + 1)) >= WORLD_QUADTREE_LEAF_M)
		depth++;
	return dQuadTreeSpaceCreate(0, centre, extents, depth);
}

static void add_floor_and_home(struct world *w)
{
	const struct scenario *sc = w->sc;
	double t = sc->arena.wall_thickness;

	w->floor = dCreateBox(w->space, sc->arena.width + 2 * t + 1.0,
			      sc->arena.height + 2 * t + 1.0,
			      WORLD_FLOOR_THICKNESS_M);
	dGeomSetPosition(w->floor, 0.5 * sc->arena.width,
			 0.5 * sc->arena.height,
			 -0.5 * WORLD_FLOOR_THICKNESS_M);
	set_bits(w->floor, WORLD_CAT_FLOOR, 0);

	w->home = dCreateCylinder(w->space, sc->home.radius, sc->home.height);
	dGeomSetPosition(w->home, sc->home.x, sc->home.y,
			 0.5 * sc->home.height);
	set_bits(w->home, WORLD_CAT_HOME, WORLD_CAT_ROBOT | WORLD_CAT_OBJECT);
}

/* An upright cylinder body whose origin sits on the floor (z = 0) with
 * its geom lifted to stand on the floor. */
static dBodyID add_cylinder_body(struct world *w, double mass, double radius,
				 double height, dGeomID *geom)
{
	dBodyID body = dBodyCreate(w->ode);
	dMass m;

	dMassSetCylinderTotal(&m, mass, 3, radius, height);
	dBodySetMass(body, &m);
	*geom = dCreateCylinder(w->space, radius, height);
	dGeomSetBody(*geom, body);
	dGeomSetOffsetPosition(*geom, 0.0, 0.0, 0.5 * height);
	return body;
}

static int add_object(struct world *w)
{
	const struct scenario *sc = w->sc;
	struct world_object *o = &w->object;
	struct world_pose start = { sc->object.x, sc->object.y, 0.0 };

	o->body = add_cylinder_body(w, sc->object.mass, sc->object.radius,
				    sc->object.height, &o->geom);
	set_bits(o->geom, WORLD_CAT_OBJECT,
		 WORLD_CAT_STATIC | WORLD_CAT_HOME | WORLD_CAT_ROBOT);
	if (world_object_friction_init(w))
		return -1;
	set_body_pose(o->body, start);
	return 0;
}

static int add_robot(struct world *w, struct world_robot *r,
		     const struct scenario_pose *p)
{
	struct world_pose start = { p->x, p->y, p->yaw };

	r->body = add_cylinder_body(w, WORLD_KHEPERA_MASS_KG, KHEPERA_RADIUS_M,
				    KHEPERA_HEIGHT_M, &r->geom);
	set_bits(r->geom, WORLD_CAT_ROBOT, WORLD_CAT_SOLID);
	r->shell = HAL_SHELL_GREEN;
	r->wheel_factor[0] = 1.0;
	r->wheel_factor[1] = 1.0;
	/* the drive's body-frame axes are given while the body is unrotated */
	if (world_drive_init(w, r))
		return -1;
	set_body_pose(r->body, start);
	return 0;
}

static int check_scenario(const struct scenario *sc, char *err, size_t len)
{
	if (!sc) {
		set_err(err, len, "no scenario");
		return -1;
	}
	if (!(sc->arena.width > 0 && sc->arena.height > 0 &&
	      sc->arena.wall_height > 0 && sc->arena.wall_thickness > 0)) {
		set_err(err, len, "arena sizes must be positive");
		return -1;
	}
	if (!(sc->home.radius > 0 && sc->home.height > 0 &&
	      sc->object.radius > 0 && sc->object.height > 0 &&
	      sc->object.mass > 0 && sc->object.friction >= 0)) {
		set_err(err, len, "Home and object sizes must be positive");
		return -1;
	}
	if (sc->robots.count > 0 && !sc->robots.poses) {
		set_err(err, len, "the robots are not placed");
		return -1;
	}
	if ((sc->wall_count && !sc->walls) ||
	    (sc->block_count && !sc->blocks)) {
		set_err(err, len, "walls or blocks missing");
		return -1;
	}
	return 0;
}

static int alloc_arrays(struct world *w)
{
	const struct scenario *sc = w->sc;
	size_t solids = 4 + sc->wall_count + sc->block_count;
	size_t robots = sc->robots.count ? sc->robots.count : 1;

	w->solids = calloc(solids, sizeof(*w->solids));
	w->boxes = calloc(solids, sizeof(*w->boxes));
	w->robots = calloc(robots, sizeof(*w->robots));
	w->scene_robots = calloc(robots, sizeof(*w->scene_robots));
	/* every geom a probe can meet: robots, solids, Home, the object */
	w->near_cap = sc->robots.count + solids + 2;
	w->near = calloc(w->near_cap, sizeof(*w->near));
	if (!w->solids || !w->boxes || !w->robots || !w->scene_robots ||
	    !w->near)
		return -1;
	return 0;
}

static void setup_ode_world(struct world *w)
{
	dWorldSetGravity(w->ode, 0.0, 0.0, 0.0); /* weight enters as limits */
	dWorldSetQuickStepNumIterations(w->ode, WORLD_SOLVER_ITERATIONS);
	dWorldSetContactMaxCorrectingVel(w->ode, WORLD_CONTACT_MAX_VEL);
	dWorldSetContactSurfaceLayer(w->ode, WORLD_CONTACT_LAYER_M);
	dWorldSetAutoDisableFlag(w->ode, 0);
}

struct world *world_create(const struct scenario *sc, char *err, size_t len)
{
	struct world *w;
	size_t i;

	if (check_scenario(sc, err, len))
		return NULL;
	w = calloc(1, sizeof(*w));
	if (!w) {
		set_err(err, len, "out of memory");
		return NULL;
	}
	w->sc = sc;
	if (!dInitODE2(0)) {
		set_err(err, len, "ODE cannot be initialised");
		free(w);
		return NULL;
	}
	if (!dAllocateODEDataForThread((unsigned int)dAllocateMaskAll)) {
		set_err(err, len, "ODE cannot allocate its thread data");
		goto fail;
	}
	if (alloc_arrays(w)) {
		set_err(err, len, "out of memory");
		goto fail;
	}
	w->ode = dWorldCreate();
	w->space = make_space(sc);
	w->contacts = dJointGroupCreate(0);
	w->ray = dCreateRay(0, 1.0);
	w->probe = dCreateBox(0, 1.0, 1.0, 1.0);
	if (!w->ode || !w->space || !w->contacts || !w->ray || !w->probe) {
		set_err(err, len, "ODE cannot create the world");
		goto fail;
	}
	set_bits(w->ray, WORLD_CAT_RAY, WORLD_CAT_SOLID);
	set_bits(w->probe, WORLD_CAT_RAY, WORLD_CAT_SOLID);
	world_ir_init(w);
	world_sonar_init(w);
	setup_ode_world(w);
	w->ode_rand_seed = 0;

	add_floor_and_home(w);
	add_boundary(w);
	for (i = 0; i < sc->wall_count; i++)
		add_wall(w, &sc->walls[i]);
	for (i = 0; i < sc->block_count; i++)
		add_block(w, &sc->blocks[i]);
	if (add_object(w)) {
		set_err(err, len, "ODE cannot create the object");
		goto fail;
	}
	for (i = 0; i < sc->robots.count; i++) {
		if (add_robot(w, &w->robots[i], &sc->robots.poses[i])) {
			set_err(err, len, "ODE cannot create robot %zu", i);
			goto fail;
		}
		w->robot_count++;
	}
	world_scene_init(w);
	return w;

fail:
	world_destroy(w);
	return NULL;
}

void world_destroy(struct world *w)
{
	if (!w)
		return;
	if (w->ray)
		dGeomDestroy(w->ray);
	if (w->probe)
		dGeomDestroy(w->probe);
	if (w->contacts)
		dJointGroupDestroy(w->contacts);
	/* a space destroys its geoms (cleanup mode is on by default) */
	if (w->space)
		dSpaceDestroy(w->space);
	/* and a world its bodies and joints */
	if (w->ode)
		dWorldDestroy(w->ode);
	free(w->solids);
	free(w->boxes);
	free(w->robots);
	free(w->scene_robots);
	free(w->near);
	free(w);
	dCloseODE();
}

/*
 * Every pair whose boxes overlap: real ODE contacts, made planar. Normals
 * are laid flat, the contact point is moved down to the bodies' origin
 * height and friction acts only along the horizontal tangent, so no
 * contact can lift or tip a body and each costs two solver rows.
 */
static void contact_near(void *data, dGeomID a, dGeomID b)
{
	struct world *w = data;
	dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
	dContactGeom cg[WORLD_MAX_CONTACTS];
	int n, i;

	if (!ba && !bb)
		return;
	n = dCollide(a, b, WORLD_MAX_CONTACTS, cg, sizeof(cg[0]));
	for (i = 0; i < n; i++) {
		double nx = cg[i].normal[0], ny = cg[i].normal[1];
		double flat = hypot(nx, ny);
		dContact c;
		dJointID j;

		if (flat < 1e-6)
			continue; /* a top or bottom face: no planar meaning */
		memset(&c, 0, sizeof(c));
		c.geom = cg[i];
		c.geom.normal[0] = nx / flat;
		c.geom.normal[1] = ny / flat;
		c.geom.normal[2] = 0.0;
		c.geom.pos[2] = 0.0;
		c.fdir1[0] = -c.geom.normal[1];
		c.fdir1[1] = c.geom.normal[0];
		c.fdir1[2] = 0.0;
		c.surface.mode = dContactApprox1_1 | dContactFDir1 |
				 dContactMu2;
		c.surface.mu = WORLD_BODY_MU;
		c.surface.mu2 = 0.0;
		j = dJointCreateContact(w->ode, w->contacts, &c);
		dJointAttach(j, ba, bb);
	}
}

void world_step(struct world *w, double dt)
{
	size_t i;

	if (!w || !(dt > 0))
		return;
	world_object_friction_update(w);
	dSpaceCollide(w->space, w, contact_near);
	/* QuickStep reorders constraints with ODE's one global generator */
	dRandSetSeed(w->ode_rand_seed);
	dWorldQuickStep(w->ode, dt);
	w->ode_rand_seed = dRandGetSeed();
	dJointGroupEmpty(w->contacts);

	keep_planar(w->object.body);
	for (i = 0; i < w->robot_count; i++)
		keep_planar(w->robots[i].body);
	w->time_s += dt;
	w->scene_fresh = 0;
}

double world_time(const struct world *w)
{
	return w ? w->time_s : 0.0;
}

struct world_pose world_robot_pose(const struct world *w, size_t robot)
{
	struct world_pose none = { 0.0, 0.0, 0.0 };

	if (!w || robot >= w->robot_count)
		return none;
	return body_pose(w->robots[robot].body);
}

struct world_pose world_object_pose(const struct world *w)
{
	struct world_pose none = { 0.0, 0.0, 0.0 };

	if (!w)
		return none;
	return body_pose(w->object.body);
}

int world_object_at_home(const struct world *w)
{
	const struct scenario *sc;
	const dReal *p;

	if (!w)
		return 0;
	sc = w->sc;
	p = dBodyGetPosition(w->object.body);
	return hypot(p[0] - sc->home.x, p[1] - sc->home.y) <=
	       sc->object.radius + sc->home.radius + WORLD_HOME_TOUCH_M;
}

void world_place_robot(struct world *w, size_t robot, struct world_pose pose)
{
	if (!w || robot >= w->robot_count)
		return;
	set_body_pose(w->robots[robot].body, pose);
	w->scene_fresh = 0;
}

void world_place_object(struct world *w, struct world_pose pose)
{
	if (!w)
		return;
	set_body_pose(w->object.body, pose);
	memset(&w->object.friction_fb, 0, sizeof(w->object.friction_fb));
	w->scene_fresh = 0;
}

size_t world_robot_count(const struct world *w)
{
	return w ? w->robot_count : 0;
}
