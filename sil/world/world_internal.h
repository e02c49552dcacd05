/*
 * world_internal.h - what the files of sil/world share and nobody else
 * sees: the layout of struct world and the helpers each file provides.
 */
#ifndef SIL_WORLD_INTERNAL_H
#define SIL_WORLD_INTERNAL_H

#include <ode/ode.h>

#include "world.h"

#define WORLD_PI 3.14159265358979323846 /* strict C11 has no M_PI */

/* Category bits: who may touch whom (collideAABBs() tests these before any
 * geometry). The bodies are planar and their floor friction is modelled
 * by motors (drive.c), so nothing collides with the floor; rays look at
 * everything solid. */
enum world_category {
	WORLD_CAT_FLOOR = 1u << 0,
	WORLD_CAT_STATIC = 1u << 1, /* walls and blocks */
	WORLD_CAT_HOME = 1u << 2,
	WORLD_CAT_OBJECT = 1u << 3,
	WORLD_CAT_ROBOT = 1u << 4,
	WORLD_CAT_RAY = 1u << 5
};

#define WORLD_CAT_SOLID \
	(WORLD_CAT_STATIC | WORLD_CAT_HOME | WORLD_CAT_OBJECT | WORLD_CAT_ROBOT)

/* One Khepera III: a planar cylinder driven by force-limited motors. */
struct world_robot {
	dBodyID body;
	dGeomID geom;
	dJointID drive; /* LMotor in the body frame: forward, no side slip */
	dJointID turn;  /* AMotor about z: the wheels' yaw rate */
	enum hal_shell shell;
	int16_t pwm[2];         /* the last wheel command, left and right */
	double wheel_factor[2]; /* slip faults; 1 = a sound wheel */
	int dead;               /* world_kill_robot(): ignores commands */
};

struct world_object {
	dBodyID body;
	dGeomID geom;
	dJointID friction; /* LMotor, world frame, target speed 0 */
	dJointID spin;     /* AMotor about z, target 0: the floor's torque */
	dJointFeedback friction_fb;
	double friction_dir[2]; /* unit vector of the friction motor's axis 0 */
	double friction_force;  /* N, Coulomb limit mu * m * g */
};

/* A sensor's geometry in the body frame: its mount on the rim and the
 * unit directions of its fan of rays (left edge, axis, right edge). */
struct world_fan {
	double mount[2];
	double dir[3][2];
};

/* A geom near the robot being sensed, with its bounding box and, for an
 * upright cylinder, its footprint (radius < 0: none known). */
struct world_near {
	dGeomID geom;
	dReal aabb[6];
	double cx, cy, radius;
};

/* What one sensor ring casts against: a ray geom in no space, used by one
 * thread at a time, and the geoms gathered near the robot. */
struct world_rays {
	dGeomID ray;
	const struct world_near *near;
	size_t count;
};

struct world {
	const struct scenario *sc;
	dWorldID ode;
	dSpaceID space;
	dJointGroupID contacts;
	unsigned long ode_rand_seed; /* ODE's solver shuffles with a global
					generator: each world keeps its own */
	double time_s;

	dGeomID floor;
	dGeomID *solids;         /* boundary walls, then walls, then blocks */
	struct scene_box *boxes; /* the same, for the scene */
	size_t solid_count;
	dGeomID home;

	struct world_object object;

	struct world_robot *robots;
	size_t robot_count;

	dGeomID ray;   /* the one ray every sensor casts; in no space */
	dGeomID probe; /* a box that gathers a sensor ring's neighbourhood */
	struct world_near *near; /* what the probe found, preallocated */
	size_t near_count, near_cap;
	struct world_fan ir_fans[HAL_IR_COUNT];
	struct world_fan sonar_fans[HAL_SONAR_COUNT];

	struct scene scene;
	struct scene_cylinder *scene_robots;
	int scene_fresh;
};

/* ---- drive.c --------------------------------------------------------- */

/* Set up robot r's drive and turn motors with traction limits; 0 or -1. */
int world_drive_init(struct world *w, struct world_robot *r);
/* Point the object's friction motor along its sliding direction (or, at
 * rest, along last step's friction force). Called before every step. */
void world_object_friction_update(struct world *w);
/* Set up the object's friction motors (sliding and spinning); 0 or -1. */
int world_object_friction_init(struct world *w);

/* ---- scene.c ---------------------------------------------------------- */

/* Fill the parts of w->scene that never change (after the geometry). */
void world_scene_init(struct world *w);

/* ---- ray.c ------------------------------------------------------------ */

/* Fill fan with the body-frame geometry of a sensor at angle, its rays
 * spread by +-spread (radians). */
void world_fan_init(struct world_fan *fan, double angle, double spread);

/* Gather into w->near every solid geom but robot r's own whose box comes
 * within reach of the robot's centre: one quadtree query per read. */
void world_gather_near(struct world *w, const struct world_robot *r,
		       double reach);

/*
 * Distances from robot r's rim along each ray of fan, at height z, to the
 * nearest of rays->near: d[k] for ray k, HUGE_VAL beyond range. The list
 * must hold every solid geom but r's own whose box overlaps the ring's
 * reach (any more only cost time: the nearest hit is a minimum).
 */
void world_sensor_fan(const struct world_rays *rays,
		      const struct world_robot *r, const struct world_fan *fan,
		      double z, double range, double d[3]);

/* ---- ir.c / sonar.c -------------------------------------------------- */

/* Fill w->ir_fans and w->sonar_fans. */
void world_ir_init(struct world *w);
void world_sonar_init(struct world *w);

/* The reach of the IR and sonar rings from the robot's centre: a gather
 * that far finds everything their rays can hit. */
#define WORLD_IR_REACH_M (KHEPERA_RADIUS_M + WORLD_IR_RANGE_M + 0.05)
#define WORLD_SONAR_REACH_M (KHEPERA_RADIUS_M + WORLD_SONAR_MAX_M + 0.05)

/* Robot's IR counts and sonar ranges (world_read_ir(), world_read_sonar())
 * cast against rays, which satisfy world_sensor_fan() for that ring. */
void world_ir_cast(struct world *w, const struct world_rays *rays, size_t robot,
		   struct world_rng *rng, uint16_t out[HAL_IR_COUNT]);
void world_sonar_cast(struct world *w, const struct world_rays *rays,
		      size_t robot, struct world_rng *rng,
		      int16_t out_cm[HAL_SONAR_COUNT]);

#endif /* SIL_WORLD_INTERNAL_H */
