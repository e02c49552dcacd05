/*
 * scenario_validate.c - every value and every geometric constraint of a
 * scenario, whether it came from a file or was built in code. Checks run in
 * the order of the file's sections, so the first error reported is the
 * first one a reader of the file meets.
 */
#include <math.h>
#include <stdio.h>

#include "hal.h"
#include "scenario/scenario.h"
#include "scenario_error.h"
#include "scenario_faults.h"
#include "scenario_geometry.h"
#include "scenario_limits.h"

struct check {
	const struct scenario *sc;
	struct scenario_error *err;
};

static int fail_range(struct check *c, struct scenario_src src,
		      const struct scenario_range *range, double v,
		      const char *what)
{
	char msg[sizeof(c->err->message)];

	scenario_range_explain(range, v, what, msg, sizeof(msg));
	return scenario_error_set(c->err, c->sc->path, src, "%s", msg);
}

static int check_range(struct check *c, struct scenario_src src,
		       const struct scenario_range *range, double v,
		       const char *what)
{
	if (scenario_range_contains(range, v))
		return 0;
	return fail_range(c, src, range, v, what);
}

static int check_finite(struct check *c, struct scenario_src src, double x,
			double y, const char *what)
{
	if (isfinite(x) && isfinite(y))
		return 0;
	return scenario_error_set(c->err, c->sc->path, src,
				  "%s must be finite numbers", what);
}

static int check_arena(struct check *c)
{
	const struct scenario *sc = c->sc;
	struct scenario_src src = sc->arena.src;

	return check_range(c, src, &scenario_range_length, sc->arena.width,
			   "arena.width") ||
	       check_range(c, src, &scenario_range_length, sc->arena.height,
			   "arena.height") ||
	       check_range(c, src, &scenario_range_height,
			   sc->arena.wall_height, "arena.wall_height") ||
	       check_range(c, src, &scenario_range_thickness,
			   sc->arena.wall_thickness, "arena.wall_thickness");
}

static int point_in_arena(const struct scenario *sc, double x, double y)
{
	return x >= 0.0 && x <= sc->arena.width && y >= 0.0 &&
	       y <= sc->arena.height;
}

static int check_walls(struct check *c)
{
	const struct scenario *sc = c->sc;
	char what[64];
	size_t i;

	for (i = 0; i < sc->wall_count; i++) {
		const struct scenario_wall *w = &sc->walls[i];

		snprintf(what, sizeof(what), "walls[%zu]", i);
		if (check_finite(c, w->src, w->x0, w->y0, what) ||
		    check_finite(c, w->src, w->x1, w->y1, what))
			return -1;
		snprintf(what, sizeof(what), "walls[%zu].thickness", i);
		if (check_range(c, w->src, &scenario_range_thickness,
				w->thickness, what))
			return -1;
		snprintf(what, sizeof(what), "walls[%zu].height", i);
		if (check_range(c, w->src, &scenario_range_height, w->height,
				what))
			return -1;
		if (!point_in_arena(sc, w->x0, w->y0) ||
		    !point_in_arena(sc, w->x1, w->y1))
			return scenario_error_set(c->err, sc->path, w->src,
						  "walls[%zu]: both ends must "
						  "lie inside the arena "
						  "[0, %g] x [0, %g] m",
						  i, sc->arena.width,
						  sc->arena.height);
		if (hypot(w->x1 - w->x0, w->y1 - w->y0) < 0.01)
			return scenario_error_set(c->err, sc->path, w->src,
						  "walls[%zu]: from and to are "
						  "less than 1 cm apart",
						  i);
	}
	return 0;
}

static int check_blocks(struct check *c)
{
	const struct scenario *sc = c->sc;
	char what[64];
	size_t i;

	for (i = 0; i < sc->block_count; i++) {
		const struct scenario_block *b = &sc->blocks[i];

		snprintf(what, sizeof(what), "blocks[%zu]", i);
		if (check_finite(c, b->src, b->x0, b->y0, what) ||
		    check_finite(c, b->src, b->x1, b->y1, what))
			return -1;
		snprintf(what, sizeof(what), "blocks[%zu].height", i);
		if (check_range(c, b->src, &scenario_range_height, b->height,
				what))
			return -1;
		if (!(b->x0 < b->x1 && b->y0 < b->y1))
			return scenario_error_set(c->err, sc->path, b->src,
						  "blocks[%zu]: min must be "
						  "left of and below max",
						  i);
		if (!point_in_arena(sc, b->x0, b->y0) ||
		    !point_in_arena(sc, b->x1, b->y1))
			return scenario_error_set(c->err, sc->path, b->src,
						  "blocks[%zu] must lie inside "
						  "the arena [0, %g] x [0, %g] m",
						  i, sc->arena.width,
						  sc->arena.height);
	}
	return 0;
}

/* A disc (Home, the object, a robot) inside the arena and clear of every
 * wall and block. */
static int check_disc_placement(struct check *c, struct scenario_src src,
				double x, double y, double r, const char *what)
{
	const struct scenario *sc = c->sc;
	struct scenario_hit hit;
	char other[48];

	if (!scenario_disc_in_box(x, y, r, 0.0, 0.0, sc->arena.width,
				  sc->arena.height))
		return scenario_error_set(c->err, sc->path, src,
					  "%s at (%g, %g) with radius %g m "
					  "does not lie inside the arena "
					  "[0, %g] x [0, %g] m",
					  what, x, y, r, sc->arena.width,
					  sc->arena.height);
	if (scenario_disc_hits_obstacle(sc, x, y, r, &hit))
		return scenario_error_set(c->err, sc->path, src,
					  "%s at (%g, %g) overlaps %s", what, x,
					  y,
					  scenario_hit_name(sc, &hit, other,
							    sizeof(other)));
	return 0;
}

static int check_home(struct check *c)
{
	const struct scenario *sc = c->sc;
	struct scenario_src src = sc->home.src;

	return check_finite(c, src, sc->home.x, sc->home.y, "home.position") ||
	       check_range(c, src, &scenario_range_radius, sc->home.radius,
			   "home.radius") ||
	       check_range(c, src, &scenario_range_height, sc->home.height,
			   "home.height") ||
	       check_disc_placement(c, src, sc->home.x, sc->home.y,
				    sc->home.radius, "home");
}

static int check_object(struct check *c)
{
	const struct scenario *sc = c->sc;
	struct scenario_src src = sc->object.src;
	double gap;

	if (check_finite(c, src, sc->object.x, sc->object.y,
			 "object.position") ||
	    check_range(c, src, &scenario_range_radius, sc->object.radius,
			"object.radius") ||
	    check_range(c, src, &scenario_range_height, sc->object.height,
			"object.height") ||
	    check_range(c, src, &scenario_range_mass, sc->object.mass,
			"object.mass") ||
	    check_range(c, src, &scenario_range_friction, sc->object.friction,
			"object.friction") ||
	    check_disc_placement(c, src, sc->object.x, sc->object.y,
				 sc->object.radius, "object"))
		return -1;
	/* Touching Home is success, so it may not start there. */
	gap = hypot(sc->object.x - sc->home.x, sc->object.y - sc->home.y) -
	      sc->object.radius - sc->home.radius;
	if (!(gap > 0.0))
		return scenario_error_set(c->err, sc->path, src,
					  "object overlaps home (line %d): it "
					  "would be at Home before the run "
					  "starts",
					  sc->home.src.line);
	return 0;
}

static int check_pose(struct check *c, size_t i, const char *list)
{
	const struct scenario *sc = c->sc;
	const struct scenario_pose *p = &sc->robots.poses[i];
	const double r = KHEPERA_RADIUS_M;
	char what[64];
	size_t j;

	snprintf(what, sizeof(what), "%s[%zu]", list, i);
	if (check_finite(c, p->src, p->x, p->y, what) ||
	    check_finite(c, p->src, p->yaw, 0.0, what) ||
	    check_disc_placement(c, p->src, p->x, p->y, r, what))
		return -1;
	if (scenario_discs_overlap(p->x, p->y, r, sc->home.x, sc->home.y,
				   sc->home.radius))
		return scenario_error_set(c->err, sc->path, p->src,
					  "%s at (%g, %g) overlaps home", what,
					  p->x, p->y);
	if (scenario_discs_overlap(p->x, p->y, r, sc->object.x, sc->object.y,
				   sc->object.radius))
		return scenario_error_set(c->err, sc->path, p->src,
					  "%s at (%g, %g) overlaps the object",
					  what, p->x, p->y);
	for (j = 0; j < i; j++) {
		const struct scenario_pose *q = &sc->robots.poses[j];

		if (scenario_discs_overlap(p->x, p->y, r, q->x, q->y, r))
			return scenario_error_set(c->err, sc->path, p->src,
						  "%s at (%g, %g) overlaps "
						  "%s[%zu] at (%g, %g)",
						  what, p->x, p->y, list, j,
						  q->x, q->y);
	}
	return 0;
}

static int check_start_area(struct check *c)
{
	const struct scenario *sc = c->sc;
	struct scenario_src src = sc->robots.start_area.src;
	double x0 = sc->robots.start_area.x0, y0 = sc->robots.start_area.y0;
	double x1 = sc->robots.start_area.x1, y1 = sc->robots.start_area.y1;
	size_t room;

	if (check_finite(c, src, x0, y0, "robots.start_area.min") ||
	    check_finite(c, src, x1, y1, "robots.start_area.max"))
		return -1;
	if (!(x0 < x1 && y0 < y1))
		return scenario_error_set(c->err, sc->path, src,
					  "robots.start_area: min must be "
					  "left of and below max");
	if (!point_in_arena(sc, x0, y0) || !point_in_arena(sc, x1, y1))
		return scenario_error_set(c->err, sc->path, src,
					  "robots.start_area must lie inside "
					  "the arena [0, %g] x [0, %g] m",
					  sc->arena.width, sc->arena.height);
	room = scenario_start_area_capacity(sc);
	if (sc->robots.count > room)
		return scenario_error_set(c->err, sc->path, src,
					  "robots.start_area (%g x %g m) is "
					  "too small for %zu robots: it holds "
					  "at most %zu",
					  x1 - x0, y1 - y0, sc->robots.count,
					  room);
	return 0;
}

static int check_robots(struct check *c)
{
	const struct scenario *sc = c->sc;
	const char *list;
	size_t i;

	if (check_range(c, sc->robots.count_src, &scenario_range_robots,
			(double)sc->robots.count, "robots.count"))
		return -1;
	if (sc->robots.explicit_poses && !sc->robots.poses)
		return scenario_error_set(c->err, sc->path,
					  sc->robots.count_src,
					  "robots: explicit poses announced "
					  "but none given");
	if (!sc->robots.explicit_poses && check_start_area(c))
		return -1;
	if (!sc->robots.poses)
		return 0;
	list = sc->robots.explicit_poses ? "robots.poses" : "placed robot";
	for (i = 0; i < sc->robots.count; i++)
		if (check_pose(c, i, list))
			return -1;
	return 0;
}

static int check_sensors(struct check *c)
{
	const struct scenario *sc = c->sc;
	const struct scenario_camera *cam = &sc->sensors.camera;

	return check_range(c, sc->sensors.src, &scenario_range_ir_noise,
			   sc->sensors.ir_noise, "sensors.ir_noise") ||
	       check_range(c, sc->sensors.src, &scenario_range_sonar_noise,
			   sc->sensors.sonar_noise_cm,
			   "sensors.sonar_noise_cm") ||
	       check_range(c, cam->src, &scenario_range_width_px,
			   (double)cam->width_px, "sensors.camera.width_px") ||
	       check_range(c, cam->src, &scenario_range_fov,
			   cam->fov_rad / SCENARIO_DEG_TO_RAD,
			   "sensors.camera.fov_deg") ||
	       check_range(c, cam->src, &scenario_range_frame_rate,
			   cam->frame_rate_hz,
			   "sensors.camera.frame_rate_hz") ||
	       check_range(c, cam->src, &scenario_range_cam_range, cam->range_m,
			   "sensors.camera.range_m");
}

/* x is a whole number, 1 or more, to rounding. */
static int whole(double x)
{
	return x >= 1.0 - 1e-9 && fabs(x - round(x)) <= 1e-9 * x;
}

/* The step divides the firmware's tick into whole steps. */
static int divides_tick(double step_s)
{
	return whole(HAL_TICK_DEFAULT_S / step_s);
}

int scenario_set_physics_step(struct scenario *sc, double step_s,
			      struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };

	if (!sc)
		return scenario_error_set(err, "", nowhere, "no scenario");
	if (!scenario_range_contains(&scenario_range_step, step_s) ||
	    !divides_tick(step_s))
		return scenario_error_set(err, sc->path, nowhere,
					  "the physics step must divide the "
					  "firmware's %g s tick into whole "
					  "steps (0.05, 0.025, 0.01, 0.005, "
					  "...), not %g s",
					  HAL_TICK_DEFAULT_S, step_s);
	sc->sim.physics_step_s = step_s;
	return 0;
}

static int check_sim(struct check *c)
{
	const struct scenario *sc = c->sc;
	const double tick = HAL_TICK_DEFAULT_S;

	if (check_range(c, sc->sim.src, &scenario_range_step,
			sc->sim.physics_step_s, "sim.physics_step_s") ||
	    check_range(c, sc->sim.src, &scenario_range_time_limit,
			sc->sim.time_limit_s, "sim.time_limit_s"))
		return -1;
	/* The simulator hands the sensors over every firmware tick, after
	 * whole physics steps, and a frame with a tick's message: any other
	 * step or rate would be rounded to another tick or frame rate. */
	if (!divides_tick(sc->sim.physics_step_s))
		return scenario_error_set(c->err, sc->path, sc->sim.src,
					  "sim.physics_step_s (%g) must "
					  "divide the firmware's %g s tick "
					  "into whole steps (0.05, 0.025, "
					  "0.01, 0.005, ...)",
					  sc->sim.physics_step_s, tick);
	if (!whole(1.0 / (sc->sensors.camera.frame_rate_hz * tick)))
		return scenario_error_set(c->err, sc->path,
					  sc->sensors.camera.src,
					  "sensors.camera.frame_rate_hz (%g) "
					  "must divide the firmware's %g Hz "
					  "tick rate (20, 10, 5, 4, 2.5, 2, "
					  "1, ...): a frame goes out with a "
					  "tick's sensor message",
					  sc->sensors.camera.frame_rate_hz,
					  1.0 / tick);
	return 0;
}

int scenario_validate(const struct scenario *sc, struct scenario_error *err)
{
	struct scenario_error scratch;
	struct check c = { sc, err ? err : &scratch };
	struct scenario_src nowhere = { 0, 0 };

	if (!sc)
		return scenario_error_set(c.err, "", nowhere, "no scenario");
	if (check_arena(&c) || check_walls(&c) || check_blocks(&c) ||
	    check_home(&c) || check_object(&c) || check_robots(&c) ||
	    check_sensors(&c) || check_sim(&c) ||
	    scenario_faults_check(sc, sc->robots.count, c.err))
		return -1;
	return 0;
}
