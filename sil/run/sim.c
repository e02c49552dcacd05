/*
 * sim.c - the lockstep loop of one SIL run (sim.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bus/sensor_bus.h"
#include "camera/camera.h"
#include "fw.h"
#include "report/report.h"
#include "run/progress.h"
#include "sim.h"
#include "world/world.h"

struct sim {
	const struct scenario *sc;
	struct sim_options opt;
	struct world *world;
	struct camera_rig *rig;
	struct sensor_bus *bus;
	struct sim_actuators act;
	size_t robots;
	struct fw *fw;           /* one firmware instance per robot */
	struct world_rng *noise; /* one sensor noise source per robot */
	uint8_t *lines;          /* every robot's camera line, RGB */
	uint8_t *was_guide;
	struct report_point *guide_at; /* where each guide took its place */
	size_t guide_count, guide_capacity;
	double last_guide_s;
	struct report_traj *traj;
	uint32_t image_sequence;
	double phase_wall_s[SIM_PHASE_COUNT];
};

const char *const sim_phase_names[SIM_PHASE_COUNT] = {
	"physics", "camera", "sensors", "bus", "firmware"
};

struct sim_options sim_options_default(void)
{
	struct sim_options o;

	memset(&o, 0, sizeof(o));
	o.trajectory_period_s = 0.5;
	return o;
}

static void set_wheels(void *ctx, size_t robot, int16_t left, int16_t right)
{
	world_set_wheels(ctx, robot, left, right);
}

static void set_shell(void *ctx, size_t robot, enum hal_shell colour)
{
	world_set_shell(ctx, robot, colour);
}

/* A robot's seed: spread the run's seed over robots, never equal. */
static uint64_t robot_seed(uint32_t seed, size_t robot, uint64_t salt)
{
	uint64_t z = ((uint64_t)seed << 32) ^ (uint64_t)robot ^ salt;

	z += 0x9e3779b97f4a7c15ull;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

void sim_destroy(struct sim *s)
{
	if (s == NULL)
		return;
	report_traj_destroy(s->traj);
	sensor_bus_destroy(s->bus);
	camera_rig_destroy(s->rig);
	world_destroy(s->world);
	free(s->guide_at);
	free(s->was_guide);
	free(s->lines);
	free(s->noise);
	free(s->fw);
	free(s);
}

/* The longest file name the run will write into its --out folder. */
static void longest_out_name(const struct sim *s, char *name, size_t size)
{
	const double until = s->opt.until_s > 0.0 ? s->opt.until_s :
						    s->sc->sim.time_limit_s;
	char candidate[REPORT_SNAPSHOT_NAME_MAX];

	snprintf(name, size, "%s", "result.json");
	snprintf(candidate, sizeof(candidate), "robot_%zu.csv",
		 s->robots > 0 ? s->robots - 1 : 0);
	if (strlen(candidate) > strlen(name))
		snprintf(name, size, "%s", candidate);
	if (s->opt.snapshot_every_s > 0.0) {
		if (strlen("overview.png") > strlen(name))
			snprintf(name, size, "%s", "overview.png");
		report_snapshot_name(until, candidate);
		if (strlen(candidate) > strlen(name))
			snprintf(name, size, "%s", candidate);
	}
}

/*
 * Make the --out folder, check that the run's longest file name can be
 * written there, and remove an earlier run's files from it.
 */
static int prepare_out_dir(const struct sim *s, char *err, size_t len)
{
	char name[64], why[1024];
	const char *dir = s->opt.out_dir;

	longest_out_name(s, name, sizeof(name));
	if (report_make_dir(dir, why, sizeof(why)) != 0 ||
	    report_probe_dir(dir, name, why, sizeof(why)) != 0 ||
	    report_clean_dir(dir, why, sizeof(why)) != 0) {
		snprintf(err, len, "--out folder cannot be used: %s", why);
		return -1;
	}
	return 0;
}

struct sim *sim_create(const struct scenario *sc, const struct sim_options *opt,
		       char *err, size_t len)
{
	const struct scenario_camera *cam = &sc->sensors.camera;
	struct camera_params cp;
	struct sim *s;
	size_t i;

	s = calloc(1, sizeof(*s));
	if (s == NULL)
		goto out_of_memory;
	s->sc = sc;
	s->opt = opt != NULL ? *opt : sim_options_default();
	s->robots = sc->robots.count;
	s->last_guide_s = -1.0;

	s->fw = calloc(s->robots, sizeof(*s->fw));
	s->noise = calloc(s->robots, sizeof(*s->noise));
	s->lines = calloc(s->robots, (size_t)cam->width_px * 3);
	s->was_guide = calloc(s->robots, 1);
	s->traj = report_traj_create(s->robots);
	if (!s->fw || !s->noise || !s->lines || !s->was_guide || !s->traj)
		goto out_of_memory;

	/* A bad --out folder fails now, not after an hour of simulation. */
	if (s->opt.out_dir != NULL && prepare_out_dir(s, err, len) != 0)
		goto fail;
	s->world = world_create(sc, err, len);
	if (s->world == NULL)
		goto fail;
	cp = camera_params_default(cam->width_px, cam->fov_rad, cam->range_m);
	s->rig = camera_rig_create(&cp, s->robots, err, len);
	if (s->rig == NULL)
		goto fail;
	s->act.set_wheels = set_wheels;
	s->act.set_shell = set_shell;
	s->act.ctx = s->world;
	s->bus = sensor_bus_create(s->opt.lcm_url, s->robots, s->opt.lcm_log,
				   &s->act, SIM_FIRMWARE_TICK_S, err, len);
	if (s->bus == NULL)
		goto fail;

	sensor_bus_set_time(s->bus, 0.0);
	for (i = 0; i < s->robots; i++) {
		world_rng_seed(&s->noise[i], robot_seed(sc->sim.seed, i, 1));
		if (fw_init(&s->fw[i], &sc->firmware.params,
			    (uint32_t)robot_seed(sc->sim.seed, i, 2),
			    sensor_bus_hal(s->bus, i)) != FW_OK) {
			snprintf(err, len, "robot %zu: firmware init failed",
				 i);
			goto fail;
		}
	}
	return s;

out_of_memory:
	snprintf(err, len, "out of memory for %zu robots", sc->robots.count);
fail:
	sim_destroy(s);
	return NULL;
}

static double wall_clock_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Charge the wall time since *mark to phase, and move the mark. */
static void charge(struct sim *s, enum sim_phase phase, double *mark)
{
	double now = wall_clock_s();

	s->phase_wall_s[phase] += now - *mark;
	*mark = now;
}

/* Sample every robot's sensors and hand them over the bus. On failure,
 * err says which part failed and why. */
static int publish_sensors(struct sim *s, int with_image, char *err, size_t len)
{
	const struct scenario_camera *cam = &s->sc->sensors.camera;
	struct sensor_sample smp;
	double mark = wall_clock_s(), sensors = 0.0;
	size_t i;
	int rc;

	if (with_image) {
		if (camera_rig_render(s->rig, world_scene(s->world), NULL,
				      s->lines) != 0) {
			snprintf(err, len,
				 "camera: OSMesa could not render "
				 "the robots' views");
			return -1;
		}
		s->image_sequence++;
		charge(s, SIM_PHASE_CAMERA, &mark);
	}
	memset(&smp, 0, sizeof(smp));
	smp.has_image = with_image;
	smp.image_sequence = s->image_sequence;
	smp.width_px = cam->width_px;
	smp.fov_rad = (float)cam->fov_rad;
	for (i = 0; i < s->robots; i++) {
		double t0 = wall_clock_s();

		world_read_ir(s->world, i, &s->noise[i], smp.ir);
		world_read_sonar(s->world, i, &s->noise[i], smp.sonar_cm);
		sensors += wall_clock_s() - t0;
		smp.rgb = s->lines + i * (size_t)cam->width_px * 3;
		if (sensor_bus_publish(s->bus, i, &smp) != 0) {
			snprintf(err, len, "sensor bus, robot %zu: %s", i,
				 sensor_bus_error(s->bus));
			return -1;
		}
	}
	rc = sensor_bus_deliver(s->bus) < 0 ? -1 : 0;
	if (rc != 0)
		snprintf(err, len, "sensor bus, delivery: %s",
			 sensor_bus_error(s->bus));
	charge(s, SIM_PHASE_BUS, &mark);
	s->phase_wall_s[SIM_PHASE_BUS] -= sensors;
	s->phase_wall_s[SIM_PHASE_SENSORS] += sensors;
	return rc;
}

static int add_guide(struct sim *s, struct world_pose p)
{
	if (s->guide_count == s->guide_capacity) {
		size_t cap = s->guide_capacity ? 2 * s->guide_capacity : 16;
		struct report_point *g = realloc(s->guide_at, cap * sizeof(*g));

		if (g == NULL)
			return -1;
		s->guide_at = g;
		s->guide_capacity = cap;
	}
	s->guide_at[s->guide_count].x = p.x;
	s->guide_at[s->guide_count].y = p.y;
	s->guide_count++;
	return 0;
}

/* Note each robot that has just become a guide: where and when. */
static int track_guides(struct sim *s, double t)
{
	size_t i;

	for (i = 0; i < s->robots; i++) {
		int guide = fw_is_guide(&s->fw[i]);

		if (guide && !s->was_guide[i]) {
			if (add_guide(s, world_robot_pose(s->world, i)) != 0)
				return -1;
			s->last_guide_s = t;
		}
		s->was_guide[i] = (uint8_t)guide;
	}
	return 0;
}

static int sample_trajectories(struct sim *s, double t)
{
	struct world_pose o = world_object_pose(s->world);
	size_t i;

	for (i = 0; i < s->robots; i++) {
		struct world_pose p = world_robot_pose(s->world, i);

		if (report_traj_add_robot(s->traj, i, t, p.x, p.y, p.yaw,
					  fw_state_name(&s->fw[i]),
					  fw_is_guide(&s->fw[i])) != 0)
			return -1;
	}
	return report_traj_add_object(s->traj, t, o.x, o.y);
}

size_t sim_firmware_params(const struct fw_params *fp, struct report_param *out,
			   double *values)
{
	size_t i, j, used = 0;

	for (i = 0; i < fw_param_count; i++) {
		const struct fw_param_desc *d = &fw_param_table[i];
		size_t n = fw_param_elements(d);

		out[i].name = d->name;
		out[i].rows = n == 1 ? 1 : FW_BRAITENBERG_ROWS;
		out[i].cols = n == 1 ? 1 : 2;
		out[i].values = values + used;
		out[i].single = d->type == FW_PARAM_FLOAT ||
				d->type == FW_PARAM_WEIGHTS;
		for (j = 0; j < n; j++)
			values[used++] = fw_param_get(fp, d, j);
	}
	return fw_param_count;
}

/* Everything --out asks for, written whole. */
static int write_outputs(struct sim *s, const struct sim_summary *sum,
			 char *err, size_t len)
{
	struct report_robot_final *fin;
	struct report_param params[FW_PARAM_MAX];
	double values[FW_PARAM_MAX * FW_PARAM_WEIGHT_COUNT];
	struct report_result r;
	size_t i;
	int rc = -1;

	fin = calloc(s->robots ? s->robots : 1, sizeof(*fin));
	if (fin == NULL) {
		snprintf(err, len, "out of memory writing results");
		return -1;
	}
	for (i = 0; i < s->robots; i++) {
		struct world_pose p = world_robot_pose(s->world, i);

		fin[i].id = (unsigned)i;
		fin[i].state = fw_state_name(&s->fw[i]);
		fin[i].x = p.x;
		fin[i].y = p.y;
		fin[i].yaw = p.yaw;
		fin[i].guide = fw_is_guide(&s->fw[i]);
	}
	memset(&r, 0, sizeof(r));
	r.scenario = s->sc->path;
	r.seed = s->sc->sim.seed;
	r.robots = s->robots;
	r.success = sum->outcome == SIM_REACHED_HOME;
	r.interrupted = sum->outcome == SIM_INTERRUPTED;
	r.sim_time_s = sum->sim_time_s;
	r.time_to_home_s = r.success ? sum->time_to_home_s : NAN;
	r.guide_phase_s = sum->guide_phase_s;
	r.guide_count = s->guide_count;
	r.guide_positions = s->guide_at;
	r.wall_time_s = sum->wall_time_s;
	r.real_time_factor = sum->real_time_factor;
	r.robots_final = fin;
	r.time_limit_s = s->opt.until_s > 0.0 ? s->opt.until_s :
						s->sc->sim.time_limit_s;
	r.firmware_preset = s->sc->firmware.preset;
	r.param_count = sim_firmware_params(&s->sc->firmware.params, params,
					    values);
	r.params = params;

	/* result.json last: it is the mark of a complete set of results. */
	if (report_traj_write(s->traj, s->opt.out_dir, err, len) != 0)
		goto out;
	if (s->opt.snapshot_every_s > 0.0 &&
	    report_overview_write(s->opt.out_dir, world_scene(s->world),
				  s->traj, s->guide_at, s->guide_count, err,
				  len) != 0)
		goto out;
	if (report_write_result(s->opt.out_dir, &r, err, len) != 0)
		goto out;
	rc = 0;
out:
	free(fin);
	return rc;
}

/* Simulated time after k steps: k / 100 rather than k * 0.01 when the step
 * divides a second, so times print as 539.31, not 539.3100000000001. */
static double step_time(long k, double dt)
{
	double per_s = round(1.0 / dt);

	if (per_s >= 1.0 && fabs(per_s * dt - 1.0) < 1e-12)
		return (double)k / per_s;
	return (double)k * dt;
}

static long steps_per(double period_s, double step_s)
{
	long n = lround(period_s / step_s);

	return n < 1 ? 1 : n;
}

void sim_run(struct sim *s, volatile sig_atomic_t *stop,
	     struct sim_summary *out, char *err, size_t len)
{
	const double dt = s->sc->sim.physics_step_s;
	const double until = s->opt.until_s > 0.0 ? s->opt.until_s :
						    s->sc->sim.time_limit_s;
	const long fw_every = steps_per(SIM_FIRMWARE_TICK_S, dt);
	const long image_every =
		steps_per(1.0 / s->sc->sensors.camera.frame_rate_hz, dt);
	const long traj_every = steps_per(s->opt.trajectory_period_s, dt);
	const long snap_every = s->opt.snapshot_every_s > 0.0 ?
					steps_per(s->opt.snapshot_every_s, dt) :
					0;
	const long last_step = lround(until / dt);
	struct progress prog;
	double start = wall_clock_s(), t = 0.0, mark;
	char why[512];
	long k;
	size_t i;

	memset(out, 0, sizeof(*out));
	out->outcome = SIM_TIME_LIMIT;
	out->time_to_home_s = -1.0;
	progress_init(&prog, s->opt.progress, until);

	for (k = 0; k <= last_step; k++) {
		t = step_time(k, dt);
		if (stop != NULL && *stop) {
			out->outcome = SIM_INTERRUPTED;
			break;
		}
		if (k % fw_every == 0) {
			sensor_bus_set_time(s->bus, t);
			if (publish_sensors(s, k % image_every == 0, why,
					    sizeof(why)) != 0) {
				snprintf(err, len, "t=%.2f s: %s", t, why);
				out->outcome = SIM_FAILED;
				break;
			}
			mark = wall_clock_s();
			for (i = 0; i < s->robots; i++)
				fw_step(&s->fw[i], sensor_bus_hal(s->bus, i));
			charge(s, SIM_PHASE_FIRMWARE, &mark);
			if (track_guides(s, t) != 0) {
				snprintf(err, len, "out of memory for guides");
				out->outcome = SIM_FAILED;
				break;
			}
		}
		if (s->opt.out_dir != NULL && k % traj_every == 0 &&
		    sample_trajectories(s, t) != 0) {
			snprintf(err, len, "out of memory for trajectories");
			out->outcome = SIM_FAILED;
			break;
		}
		if (snap_every > 0 && s->opt.out_dir != NULL &&
		    k % snap_every == 0 &&
		    report_snapshot_write(s->opt.out_dir, world_scene(s->world),
					  err, len) != 0) {
			out->outcome = SIM_FAILED;
			break;
		}
		if (world_object_at_home(s->world)) {
			out->outcome = SIM_REACHED_HOME;
			out->time_to_home_s = t;
			break;
		}
		if (k == last_step)
			break;
		mark = wall_clock_s();
		world_step(s->world, dt);
		charge(s, SIM_PHASE_PHYSICS, &mark);
		progress_update(&prog, t, mark - start, s->fw, s->robots);
	}
	progress_end(&prog);

	out->sim_time_s = t;
	memcpy(out->phase_wall_s, s->phase_wall_s, sizeof(out->phase_wall_s));
	out->guides = s->guide_count;
	out->guide_phase_s = s->guide_count ? s->last_guide_s : -1.0;
	out->wall_time_s = wall_clock_s() - start;
	out->real_time_factor = out->wall_time_s > 0.0 ? t / out->wall_time_s :
							 0.0;
	if (s->opt.out_dir != NULL && out->outcome != SIM_FAILED &&
	    write_outputs(s, out, err, len) != 0)
		out->outcome = SIM_FAILED;
}
