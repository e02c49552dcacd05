/*
 * world.h - the ODE world of one run: arena, Home, the object and the
 * robots' bodies, with their IR and sonar sensors modelled on the real
 * Khepera III (docs/physics.md).
 *
 * Single-threaded but for world_sensing_read() (below); one world per run.
 * The world owns every ODE object it creates; world_destroy() frees them
 * all.
 */
#ifndef SIL_WORLD_H
#define SIL_WORLD_H

#include <stddef.h>
#include <stdint.h>

#include "hal.h"
#include "scene.h"
#include "scenario/scenario.h"

struct world;

/* The Khepera III as the world models it (docs/physics.md). Body radius and
 * height are KHEPERA_RADIUS_M and KHEPERA_HEIGHT_M in scenario.h. */
#define WORLD_KHEPERA_MASS_KG 0.69
#define WORLD_KHEPERA_WHEEL_RADIUS_M 0.021
#define WORLD_KHEPERA_AXLE_M 0.0889     /* between the wheels' contacts */
#define WORLD_KHEPERA_TOP_SPEED_MPS 0.3 /* a wheel at HAL_WHEEL_PWM_MAX */
#define WORLD_KHEPERA_TRACTION_MU 0.75  /* tyres on the floor */
#define WORLD_IR_HEIGHT_M 0.027
#define WORLD_IR_RANGE_M 0.5
#define WORLD_IR_AMBIENT 7 /* counts with nothing in range */
#define WORLD_SONAR_HEIGHT_M 0.05
#define WORLD_SONAR_MIN_M 0.2    /* closer reads as this */
#define WORLD_SONAR_MAX_M 4.0    /* farther is HAL_SONAR_NO_ECHO */
#define WORLD_HOME_TOUCH_M 0.005 /* slack of world_object_at_home */
#define WORLD_GRAVITY 9.81

/* Deterministic noise source, one per robot: same seed, same numbers. */
struct world_rng {
	uint64_t state;
};

void world_rng_seed(struct world_rng *rng, uint64_t seed);
double world_rng_uniform(struct world_rng *rng);  /* [0, 1) */
double world_rng_gaussian(struct world_rng *rng); /* mean 0, s.d. 1 */

/*
 * Build the world from a validated scenario whose robots are placed. The
 * scenario must outlive the world. Returns NULL and writes a message into
 * err (len bytes) when ODE cannot be set up, memory runs out or the
 * scenario is unusable (robots not placed, sizes not positive).
 */
struct world *world_create(const struct scenario *sc, char *err, size_t len);
void world_destroy(struct world *w);

/* Advance the physics by dt seconds (the scenario's physics step). */
void world_step(struct world *w, double dt);

/* Simulated time since world_create(), seconds. */
double world_time(const struct world *w);

/* Wheel commands, applied from the next world_step() on. PWM is
 * -HAL_WHEEL_PWM_MAX..HAL_WHEEL_PWM_MAX; outside is clamped. */
void world_set_wheels(struct world *w, size_t robot, int16_t left_pwm,
		      int16_t right_pwm);
void world_set_shell(struct world *w, size_t robot, enum hal_shell colour);
/* (Both ignore an out-of-range robot index and a dead robot.) */

/*
 * Faults (docs/scenarios.md, faults). world_set_wheel_factors() makes each
 * wheel run at factor times its commanded speed (1 = sound, 0 = a wheel
 * that only slips), from now on, re-applying the last command; factors
 * must be finite and >= 0. world_kill_robot() stops both wheels for good
 * (the motors hold the body like a robot switched off on its wheels:
 * pushing it takes more than its traction) and freezes its shell colour;
 * later wheel, factor and shell commands are ignored. The body stays an
 * obstacle that sensors and cameras see. Out-of-range robots are ignored.
 */
void world_set_wheel_factors(struct world *w, size_t robot, double left,
			     double right);
void world_kill_robot(struct world *w, size_t robot);
/* 1 once world_kill_robot() was called for robot, else 0. */
int world_robot_dead(const struct world *w, size_t robot);

/* IR proximity counts as the robot's dsPIC would report them, with noise
 * drawn from rng (always two draws per sensor, whatever is seen). The
 * robot's own body is never seen. An out-of-range robot reads all zero. */
void world_read_ir(struct world *w, size_t robot, struct world_rng *rng,
		   uint16_t out[HAL_IR_COUNT]);

/* Sonar ranges in cm, HAL_SONAR_NO_ECHO beyond range, with noise (one
 * draw per sensor). Ranges are measured from the body's rim; closer than
 * WORLD_SONAR_MIN_M reads as that. An out-of-range robot reads no echo. */
void world_read_sonar(struct world *w, size_t robot, struct world_rng *rng,
		      int16_t out_cm[HAL_SONAR_COUNT]);

/* ---- Sensing in parallel (sense.c) ------------------------------------
 *
 * The same IR and sonar readings as world_read_ir() then world_read_sonar()
 * (bit for bit, the same draws from rng), but readable from several threads
 * at once: each thread has its own ray and neighbour list, and the world's
 * geometry is copied once per tick by world_sensing_update().
 */
struct world_sensing;

/* For reads from threads 0..thread_count-1 of world w, which must outlive
 * it. NULL when memory or ODE runs out, w is NULL or thread_count is 0. */
struct world_sensing *world_sensing_create(struct world *w,
					   unsigned thread_count);
void world_sensing_destroy(struct world_sensing *s);

/* Set up (and free) what ODE keeps per thread, on each thread other than
 * world_create()'s that calls world_sensing_read(). 0, or -1 if ODE
 * cannot. */
int world_thread_begin(void);
void world_thread_end(void);

/* Take the world's geometry as it is now. On one thread, after anything
 * moved (world_step(), world_place_*()) and before the reads. */
void world_sensing_update(struct world_sensing *s);

/*
 * Robot's IR counts and sonar ranges as of the last update, drawing from
 * rng as world_read_ir() then world_read_sonar() would. Reads on different
 * threads (each its own thread index, robot and rng) may run at once, with
 * nothing else touching the world meanwhile. A bad robot or thread index
 * reads as an out-of-range robot does there.
 */
void world_sensing_read(struct world_sensing *s, unsigned thread, size_t robot,
			struct world_rng *rng, uint16_t ir[HAL_IR_COUNT],
			int16_t sonar_cm[HAL_SONAR_COUNT]);

struct world_pose {
	double x, y, yaw;
};

/* Poses on the floor; yaw in (-pi, pi]. An out-of-range robot gives
 * {0, 0, 0}. */
struct world_pose world_robot_pose(const struct world *w, size_t robot);
struct world_pose world_object_pose(const struct world *w);

/* True once the object's edge touches Home's edge (or overlaps it):
 * centres no farther apart than the radii plus WORLD_HOME_TOUCH_M. */
int world_object_at_home(const struct world *w);

/*
 * Move robot (or the object) to a pose at rest, for tests and tools: the
 * body keeps no velocity and the next world_step() starts from there.
 * Nothing checks for overlaps; contacts push overlapping bodies apart.
 * An out-of-range robot index is ignored.
 */
void world_place_robot(struct world *w, size_t robot, struct world_pose pose);
void world_place_object(struct world *w, struct world_pose pose);

/* Number of robots the world was built with. */
size_t world_robot_count(const struct world *w);

/*
 * The real robot's IR calibration without noise: counts for an obstacle
 * distance_m from the sensor (interpolated in log space between the
 * measured points, WORLD_IR_AMBIENT beyond 0.45 m, 3983 at contact).
 */
double world_ir_curve(double distance_m);

/* The body-frame angle (radians, 0 = forward, left positive) of IR sensor
 * i (enum hal_ir_index) or sonar i (enum hal_sonar_index); 0 if out of
 * range. */
double world_ir_angle(unsigned i);
double world_sonar_angle(unsigned i);

/* A picture of the world now, valid until the next world_step() or
 * world_set_shell(). Owned by the world. */
const struct scene *world_scene(struct world *w);

#endif /* SIL_WORLD_H */
