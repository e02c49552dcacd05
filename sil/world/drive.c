/*
 * drive.c - how bodies meet the floor: the Khepera III's two wheels as
 * force-limited planar motors, and the object's Coulomb friction as
 * force-limited zero-speed motors (docs/physics.md).
 */
#include <math.h>

#include "world_internal.h"

/* Below this the object counts as resting (m/s). */
#define WORLD_OBJECT_REST_SPEED 1e-4

/* A motor about the vertical axis driving the yaw rate toward vel with at
 * most torque fmax. */
static dJointID yaw_motor(struct world *w, dBodyID body, double fmax)
{
	dJointID j = dJointCreateAMotor(w->ode, 0);

	if (!j)
		return NULL;
	dJointAttach(j, body, 0);
	dJointSetAMotorMode(j, dAMotorUser);
	dJointSetAMotorNumAxes(j, 1);
	dJointSetAMotorAxis(j, 0, 0, 0.0, 0.0, 1.0);
	dJointSetAMotorParam(j, dParamVel, 0.0);
	dJointSetAMotorParam(j, dParamFMax, fmax);
	return j;
}

static double robot_traction(void)
{
	return WORLD_KHEPERA_TRACTION_MU * WORLD_KHEPERA_MASS_KG *
	       WORLD_GRAVITY;
}

int world_drive_init(struct world *w, struct world_robot *r)
{
	double traction = robot_traction();

	/* turning in place: each wheel pushes with half the traction at half
	 * the axle from the centre */
	r->turn = yaw_motor(w, r->body, traction * 0.5 * WORLD_KHEPERA_AXLE_M);
	r->drive = dJointCreateLMotor(w->ode, 0);
	if (!r->turn || !r->drive)
		return -1;
	/* the body is unrotated now, so these world axes are its own x, y */
	dJointAttach(r->drive, r->body, 0);
	dJointSetLMotorNumAxes(r->drive, 2);
	dJointSetLMotorAxis(r->drive, 0, 1, 1.0, 0.0, 0.0);
	dJointSetLMotorAxis(r->drive, 1, 1, 0.0, 1.0, 0.0);
	dJointSetLMotorParam(r->drive, dParamVel, 0.0);
	dJointSetLMotorParam(r->drive, dParamFMax, traction);
	dJointSetLMotorParam(r->drive, dParamVel2, 0.0); /* no side slip */
	dJointSetLMotorParam(r->drive, dParamFMax2, traction);
	return 0;
}

static double clamp_pwm(int16_t pwm)
{
	if (pwm > HAL_WHEEL_PWM_MAX)
		return HAL_WHEEL_PWM_MAX;
	if (pwm < -HAL_WHEEL_PWM_MAX)
		return -HAL_WHEEL_PWM_MAX;
	return pwm;
}

/* Drive r at its last command, each wheel's speed times its factor. */
static void apply_wheels(struct world_robot *r)
{
	const double per_pwm = WORLD_KHEPERA_TOP_SPEED_MPS / HAL_WHEEL_PWM_MAX;
	double left, right;

	/* A factor of exactly 1 leaves the product exact: without faults
	 * the speeds are bit for bit those of a world without factors. */
	left = clamp_pwm(r->pwm[0]) * per_pwm * r->wheel_factor[0];
	right = clamp_pwm(r->pwm[1]) * per_pwm * r->wheel_factor[1];
	dJointSetLMotorParam(r->drive, dParamVel, 0.5 * (left + right));
	dJointSetAMotorParam(r->turn, dParamVel,
			     (right - left) / WORLD_KHEPERA_AXLE_M);
}

void world_set_wheels(struct world *w, size_t robot, int16_t left_pwm,
		      int16_t right_pwm)
{
	struct world_robot *r;

	if (!w || robot >= w->robot_count || w->robots[robot].dead)
		return;
	r = &w->robots[robot];
	r->pwm[0] = left_pwm;
	r->pwm[1] = right_pwm;
	apply_wheels(r);
}

void world_set_wheel_factors(struct world *w, size_t robot, double left,
			     double right)
{
	struct world_robot *r;

	if (!w || robot >= w->robot_count || w->robots[robot].dead)
		return;
	r = &w->robots[robot];
	r->wheel_factor[0] = left;
	r->wheel_factor[1] = right;
	apply_wheels(r);
}

void world_kill_robot(struct world *w, size_t robot)
{
	struct world_robot *r;

	if (!w || robot >= w->robot_count)
		return;
	r = &w->robots[robot];
	r->pwm[0] = 0;
	r->pwm[1] = 0;
	apply_wheels(r);
	r->dead = 1;
}

int world_robot_dead(const struct world *w, size_t robot)
{
	return w && robot < w->robot_count && w->robots[robot].dead;
}

void world_set_shell(struct world *w, size_t robot, enum hal_shell colour)
{
	if (!w || robot >= w->robot_count || w->robots[robot].dead)
		return;
	w->robots[robot].shell = colour;
	w->scene_fresh = 0;
}

int world_object_friction_init(struct world *w)
{
	const struct scenario *sc = w->sc;
	struct world_object *o = &w->object;
	double weight = sc->object.mass * WORLD_GRAVITY;

	/* a uniformly loaded disc: the friction torque is 2/3 mu m g R */
	o->spin = yaw_motor(w, o->body,
			    2.0 / 3.0 * sc->object.friction * weight *
				    sc->object.radius);
	o->friction = dJointCreateLMotor(w->ode, 0);
	if (!o->spin || !o->friction)
		return -1;
	o->friction_force = sc->object.friction * weight;
	o->friction_dir[0] = 1.0;
	o->friction_dir[1] = 0.0;
	dJointAttach(o->friction, o->body, 0);
	dJointSetLMotorNumAxes(o->friction, 2);
	dJointSetLMotorAxis(o->friction, 0, 0, 1.0, 0.0, 0.0);
	dJointSetLMotorAxis(o->friction, 1, 0, 0.0, 1.0, 0.0);
	dJointSetLMotorParam(o->friction, dParamVel, 0.0);
	dJointSetLMotorParam(o->friction, dParamFMax, o->friction_force);
	dJointSetLMotorParam(o->friction, dParamVel2, 0.0);
	dJointSetLMotorParam(o->friction, dParamFMax2, o->friction_force);
	dJointSetFeedback(o->friction, &o->friction_fb);
	return 0;
}

/*
 * Two zero-speed motors with limit mu m g each make a square friction
 * "cone". Turning it so one side faces the sliding direction (or, at rest,
 * last step's friction force, i.e. the push) makes the limit exactly
 * mu m g where it matters: in the direction the object is pushed.
 */
void world_object_friction_update(struct world *w)
{
	struct world_object *o = &w->object;
	const dReal *v = dBodyGetLinearVel(o->body);
	double speed = hypot(v[0], v[1]);
	double fx = o->friction_fb.f1[0], fy = o->friction_fb.f1[1];
	double force = hypot(fx, fy);

	if (speed > WORLD_OBJECT_REST_SPEED) {
		o->friction_dir[0] = v[0] / speed;
		o->friction_dir[1] = v[1] / speed;
	} else if (force > 1e-9) {
		o->friction_dir[0] = fx / force;
		o->friction_dir[1] = fy / force;
	}
	dJointSetLMotorAxis(o->friction, 0, 0, o->friction_dir[0],
			    o->friction_dir[1], 0.0);
	dJointSetLMotorAxis(o->friction, 1, 0, -o->friction_dir[1],
			    o->friction_dir[0], 0.0);
}
