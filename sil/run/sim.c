/*
 * sim.c - the lockstep loop of one SIL run (sim.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bus/sensor_bus.h"
#include "camera/camera.h"
#include "common/splitmix64.h"
#include "fw.h"
#include "report/animation.h"
#include "report/report.h"
#include "run/progress.h"
#include "run/replay_watch.h"
#include "run/sim_faults.h"
#include "sim.h"
#include "world/world.h"

/* What a robot's firmware commanded in its step, applied after every
 * robot's step in robot order (so the steps can run on any thread). */
struct sim_command {
	bool wheels, shell;
	int16_t left, right;
	enum hal_shell colour;
};

struct sim;
/* Part t of a job; every part of it may run at once. */
typedef void sim_job(void *arg, unsigned part);

/* The worker threads: each runs part t of a job, the caller part 0. */
struct sim_pool {
	pthread_t *thread;
	unsigned started; /* workers running (threads - 1 when up) */
	pthread_mutex_t lock;
	pthread_cond_t go, done;
	unsigned long generation; /* bumped for every job */
	unsigned busy;            /* workers still in the current job */
	bool quit;
	sim_job *job;
	void *arg;
};

/* What the robot a fault struck was doing when it struck. */
struct fault_onset {
	bool began;
	bool guide;        /* standing as a guide */
	const char *state; /* robot_state(): static */
};

struct sim {
	const struct scenario *sc;
	struct sim_options opt;
	struct world *world;
	struct camera_rig *rig;
	struct sensor_bus *bus;
	struct sim_faults *faults;
	struct fault_onset *onset; /* per fault: its robot when it began */
	struct sim_actuators act;
	size_t robots;
	struct fw *fw;           /* one firmware instance per robot */
	struct world_rng *noise; /* one sensor noise source per robot */
	struct world_sensing *sensing;
	uint16_t (*ir)[HAL_IR_COUNT]; /* this tick's readings, per robot */
	int16_t (*sonar)[HAL_SONAR_COUNT];
	struct sim_command *cmd;
	unsigned threads;
	struct sim_pool pool;
	uint8_t *lines; /* every robot's camera line, RGB */
	uint8_t *was_guide;
	struct report_point *guide_at; /* where each guide took its place */
	size_t guide_count, guide_capacity;
	double last_guide_s;
	struct report_traj *traj;
	struct replay_watch *watch;   /* states for replay.html, with out_dir */
	struct report_animation *gif; /* run.gif, with snapshots */
	uint32_t image_sequence;
	double phase_wall_s[SIM_PHASE_COUNT];
	/* Sensing is handed out in chunks of robots to whichever thread is
	 * free, so that it can fill the workers while the main thread
	 * rasterizes the cameras; sense_next is the next chunk. */
	atomic_size_t sense_next;
	enum { SENSE_IDLE, SENSE_WAITING, SENSE_ON_WORKERS } sense_state;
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
	struct sim *s = ctx;

	s->cmd[robot].wheels = true;
	s->cmd[robot].left = left;
	s->cmd[robot].right = right;
}

static void set_shell(void *ctx, size_t robot, enum hal_shell colour)
{
	struct sim *s = ctx;

	s->cmd[robot].shell = true;
	s->cmd[robot].colour = colour;
}

/* Firmware commands touch nothing another robot's step reads, so applying
 * them after all steps is the same as applying them during each. */
static void apply_commands(struct sim *s)
{
	size_t i;

	for (i = 0; i < s->robots; i++) {
		struct sim_command *c = &s->cmd[i];

		if (c->wheels)
			world_set_wheels(s->world, i, c->left, c->right);
		if (c->shell)
			world_set_shell(s->world, i, c->colour);
		c->wheels = c->shell = false;
	}
}

/* Robots from..to-1 of part t: a fixed partition, whatever ran it. */
static void part_range(const struct sim *s, unsigned t, size_t *from,
		       size_t *to)
{
	*from = s->robots * t / s->threads;
	*to = s->robots * (t + 1) / s->threads;
}

static void *pool_worker(void *arg)
{
	struct sim *s = arg;
	struct sim_pool *p = &s->pool;
	unsigned long seen = 0;
	unsigned part;

	/* Each worker keeps its own part number. */
	pthread_mutex_lock(&p->lock);
	part = ++p->started;
	pthread_mutex_unlock(&p->lock);
	world_thread_begin();
	for (;;) {
		pthread_mutex_lock(&p->lock);
		while (!p->quit && p->generation == seen)
			pthread_cond_wait(&p->go, &p->lock);
		if (p->quit) {
			pthread_mutex_unlock(&p->lock);
			break;
		}
		seen = p->generation;
		pthread_mutex_unlock(&p->lock);

		p->job(p->arg, part);

		pthread_mutex_lock(&p->lock);
		if (--p->busy == 0)
			pthread_cond_signal(&p->done);
		pthread_mutex_unlock(&p->lock);
	}
	world_thread_end();
	return NULL;
}

/* Start parts 1.. of job on the workers and return at once. */
static void start_job(struct sim *s, sim_job *job, void *arg)
{
	struct sim_pool *p = &s->pool;

	if (s->threads <= 1)
		return;
	pthread_mutex_lock(&p->lock);
	p->job = job;
	p->arg = arg;
	p->busy = s->threads - 1;
	p->generation++;
	pthread_cond_broadcast(&p->go);
	pthread_mutex_unlock(&p->lock);
}

/* Run part 0 of the job start_job() started, here, and wait for the
 * workers' parts. */
static void finish_job(struct sim *s, sim_job *job, void *arg)
{
	struct sim_pool *p = &s->pool;

	job(arg, 0);
	if (s->threads <= 1)
		return;
	pthread_mutex_lock(&p->lock);
	while (p->busy > 0)
		pthread_cond_wait(&p->done, &p->lock);
	pthread_mutex_unlock(&p->lock);
}

/* Run every part of job: part 0 here, the others on the workers. */
static void run_job(struct sim *s, sim_job *job, void *arg)
{
	start_job(s, job, arg);
	finish_job(s, job, arg);
}

static void sense_part(void *arg, unsigned part);

/* The camera's parts on the workers (parts is always s->threads). The
 * camera runs its geometry, draws on this thread, then runs its band
 * reduction: sensing waiting for its turn starts on the workers after
 * the first, and this thread joins it before the second. */
static void run_camera_parts(void *ctx, unsigned parts, camera_part_fn *fn,
			     void *arg)
{
	struct sim *s = ctx;

	(void)parts;
	if (s->sense_state == SENSE_ON_WORKERS) {
		finish_job(s, sense_part, s);
		s->sense_state = SENSE_IDLE;
	}
	run_job(s, fn, arg);
	if (s->sense_state == SENSE_WAITING) {
		start_job(s, sense_part, s);
		s->sense_state = SENSE_ON_WORKERS;
	}
}

static void pool_stop(struct sim *s)
{
	struct sim_pool *p = &s->pool;
	unsigned t, n;

	if (p->thread == NULL)
		return;
	pthread_mutex_lock(&p->lock);
	p->quit = true;
	n = p->started;
	pthread_cond_broadcast(&p->go);
	pthread_mutex_unlock(&p->lock);
	for (t = 0; t < n; t++)
		pthread_join(p->thread[t], NULL);
	pthread_cond_destroy(&p->go);
	pthread_cond_destroy(&p->done);
	pthread_mutex_destroy(&p->lock);
	free(p->thread);
	p->thread = NULL;
}

static int pool_start(struct sim *s)
{
	struct sim_pool *p = &s->pool;
	unsigned t, want = s->threads - 1, up;

	if (want == 0)
		return 0;
	p->thread = calloc(want, sizeof(*p->thread));
	if (p->thread == NULL)
		return -1;
	pthread_mutex_init(&p->lock, NULL);
	pthread_cond_init(&p->go, NULL);
	pthread_cond_init(&p->done, NULL);
	for (t = 0; t < want; t++)
		if (pthread_create(&p->thread[t], NULL, pool_worker, s) != 0)
			break;
	/* Wait until each created worker has its part number. */
	pthread_mutex_lock(&p->lock);
	up = t;
	pthread_mutex_unlock(&p->lock);
	for (;;) {
		pthread_mutex_lock(&p->lock);
		t = p->started;
		pthread_mutex_unlock(&p->lock);
		if (t == up)
			break;
		sched_yield();
	}
	if (up < want) {
		pool_stop(s);
		return -1;
	}
	return 0;
}

/* A robot's seed: spread the run's seed over robots, never equal. */
static uint64_t robot_seed(uint32_t seed, size_t robot, uint64_t salt)
{
	uint64_t z = ((uint64_t)seed << 32) ^ (uint64_t)robot ^ salt;

	return splitmix64_next(&z);
}

void sim_destroy(struct sim *s)
{
	if (s == NULL)
		return;
	pool_stop(s);
	camera_context_leave(s->opt.warm_camera); /* not yet the rig's */
	world_sensing_destroy(s->sensing);
	free(s->ir);
	free(s->sonar);
	free(s->cmd);
	report_traj_destroy(s->traj);
	replay_watch_destroy(s->watch);
	report_animation_discard(s->gif);
	sensor_bus_destroy(s->bus);
	sim_faults_destroy(s->faults);
	free(s->onset);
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
	size_t i, fault_count;

	s = calloc(1, sizeof(*s));
	if (s == NULL) {
		if (opt != NULL)
			camera_context_leave(opt->warm_camera);
		goto out_of_memory;
	}
	s->sc = sc;
	s->opt = opt != NULL ? *opt : sim_options_default();
	s->robots = sc->robots.count;
	s->last_guide_s = -1.0;
	s->threads = s->opt.threads > 1 ? s->opt.threads : 1;
	if (s->threads > CAMERA_MAX_PARTS)
		s->threads = CAMERA_MAX_PARTS;
	if (s->threads > s->robots)
		s->threads = s->robots > 0 ? (unsigned)s->robots : 1;

	s->fw = calloc(s->robots, sizeof(*s->fw));
	s->noise = calloc(s->robots, sizeof(*s->noise));
	s->lines = calloc(s->robots, (size_t)cam->width_px * 3);
	s->was_guide = calloc(s->robots, 1);
	s->traj = report_traj_create(s->robots);
	s->ir = calloc(s->robots, sizeof(*s->ir));
	s->sonar = calloc(s->robots, sizeof(*s->sonar));
	s->cmd = calloc(s->robots, sizeof(*s->cmd));
	if (!s->fw || !s->noise || !s->lines || !s->was_guide || !s->traj ||
	    !s->ir || !s->sonar || !s->cmd)
		goto out_of_memory;
	if (s->opt.out_dir != NULL) {
		s->watch = replay_watch_create(s->robots, SIM_FIRMWARE_TICK_S);
		if (s->watch == NULL)
			goto out_of_memory;
	}

	/* A bad --out folder fails now, not after an hour of simulation. */
	if (s->opt.out_dir != NULL && prepare_out_dir(s, err, len) != 0)
		goto fail;
	if (s->opt.out_dir != NULL && s->opt.snapshot_every_s > 0.0) {
		s->gif = report_animation_open(s->opt.out_dir, err, len);
		if (s->gif == NULL)
			goto fail;
	}
	s->world = world_create(sc, err, len);
	if (s->world == NULL)
		goto fail;
	cp = camera_params_default(cam->width_px, cam->fov_rad, cam->range_m);
	s->rig = camera_rig_create_warm(&cp, s->robots, s->opt.warm_camera, err,
					len);
	s->opt.warm_camera = NULL;
	if (s->rig == NULL)
		goto fail;
	s->act.set_wheels = set_wheels;
	s->act.set_shell = set_shell;
	s->act.ctx = s;
	s->sensing = world_sensing_create(s->world, s->threads);
	if (s->sensing == NULL)
		goto out_of_memory;
	s->bus = sensor_bus_create(s->opt.lcm_url, s->robots, s->opt.lcm_log,
				   &s->act, SIM_FIRMWARE_TICK_S, err, len);
	if (s->bus == NULL)
		goto fail;
	s->faults = sim_faults_create(sc, s->world, s->bus, err, len);
	if (s->faults == NULL)
		goto fail;
	(void)sim_faults_list(s->faults, &fault_count);
	s->onset = calloc(fault_count ? fault_count : 1, sizeof(*s->onset));
	if (s->onset == NULL)
		goto out_of_memory;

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
	apply_commands(s);
	if (pool_start(s) != 0) {
		snprintf(err, len, "cannot start %u threads", s->threads);
		goto fail;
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

/* Robots a thread senses at a time: few enough to share out evenly,
 * enough that taking them is cheap beside reading them. */
#define SENSE_CHUNK 8

/* Read chunks of robots until none is left. Which thread reads a robot
 * does not matter: each reads with its own noise generator, and part
 * only picks the thread's scratch. */
static void sense_part(void *arg, unsigned part)
{
	struct sim *s = arg;
	size_t chunks = (s->robots + SENSE_CHUNK - 1) / SENSE_CHUNK, c, i;

	while ((c = atomic_fetch_add(&s->sense_next, 1)) < chunks) {
		size_t to = (c + 1) * SENSE_CHUNK;

		if (to > s->robots)
			to = s->robots;
		for (i = c * SENSE_CHUNK; i < to; i++)
			world_sensing_read(s->sensing, part, i, &s->noise[i],
					   s->ir[i], s->sonar[i]);
	}
}

static void firmware_part(void *arg, unsigned part)
{
	struct sim *s = arg;
	size_t i, from, to;

	part_range(s, part, &from, &to);
	/* A dead robot's firmware no longer runs (the dead flags change
	 * only between ticks, in the main thread). */
	for (i = from; i < to; i++)
		if (!world_robot_dead(s->world, i))
			fw_step(&s->fw[i], sensor_bus_hal(s->bus, i));
}

/* Sample every robot's sensors and hand them over the bus. On failure,
 * err says which part failed and why. */
static int publish_sensors(struct sim *s, int with_image, char *err, size_t len)
{
	const struct scenario_camera *cam = &s->sc->sensors.camera;
	struct sensor_sample smp;
	double mark = wall_clock_s();
	size_t i;
	int rc;

	/* Sensing reads the world as the cameras do, and neither changes
	 * it: with threads it runs while the cameras are drawn. */
	world_sensing_update(s->sensing);
	atomic_store(&s->sense_next, 0);
	s->sense_state = SENSE_WAITING;
	if (with_image) {
		rc = camera_rig_render_parts(s->rig, world_scene(s->world),
					     NULL, s->lines, s->threads,
					     run_camera_parts, s);
		if (s->sense_state == SENSE_ON_WORKERS)
			finish_job(s, sense_part, s);
		else if (s->sense_state == SENSE_WAITING)
			run_job(s, sense_part, s);
		s->sense_state = SENSE_IDLE;
		if (rc != 0) {
			snprintf(err, len,
				 "camera: OSMesa could not render "
				 "the robots' views");
			return -1;
		}
		s->image_sequence++;
		charge(s, SIM_PHASE_CAMERA, &mark);
	} else {
		run_job(s, sense_part, s);
		s->sense_state = SENSE_IDLE;
	}
	charge(s, SIM_PHASE_SENSORS, &mark);
	memset(&smp, 0, sizeof(smp));
	smp.has_image = with_image;
	smp.image_sequence = s->image_sequence;
	smp.width_px = cam->width_px;
	smp.fov_rad = (float)cam->fov_rad;
	for (i = 0; i < s->robots; i++) {
		memcpy(smp.ir, s->ir[i], sizeof(smp.ir));
		memcpy(smp.sonar_cm, s->sonar[i], sizeof(smp.sonar_cm));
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

/* A dead robot's firmware no longer runs: it reports "dead". */
static const char *robot_state(const struct sim *s, size_t i)
{
	return world_robot_dead(s->world, i) ? "dead" :
					       fw_state_name(&s->fw[i]);
}

/* Before the faults due at t act: what each robot they strike is doing. */
static void note_fault_onsets(struct sim *s, double t)
{
	const struct scenario_fault *sched;
	size_t i, count;

	sched = sim_faults_list(s->faults, &count);
	for (i = 0; i < count; i++) {
		struct fault_onset *o = &s->onset[i];

		if (o->began || sched[i].from_s > t)
			continue;
		o->began = true;
		o->guide = fw_is_guide(&s->fw[sched[i].robot]);
		o->state = robot_state(s, sched[i].robot);
	}
}

static int sample_trajectories(struct sim *s, double t)
{
	struct world_pose o = world_object_pose(s->world);
	size_t i;

	for (i = 0; i < s->robots; i++) {
		struct world_pose p = world_robot_pose(s->world, i);

		if (report_traj_add_robot(s->traj, i, t, p.x, p.y, p.yaw,
					  robot_state(s, i),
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

/* DIR/replay.html: the run to watch in a browser. */
static int write_replay(struct sim *s, const struct sim_summary *sum, char *err,
			size_t len)
{
	struct report_replay_info info;

	info.scenario = s->sc->name;
	info.seed = s->sc->sim.seed;
	info.outcome = sum->outcome == SIM_REACHED_HOME ? "success" :
		       sum->outcome == SIM_INTERRUPTED  ? "interrupted" :
							  "time limit";
	info.sim_time_s = sum->sim_time_s;
	info.time_to_home_s = sum->time_to_home_s;
	return report_replay_write(s->opt.out_dir, world_scene(s->world),
				   s->traj, replay_watch_history(s->watch),
				   &info, err, len);
}

/* Everything --out asks for, written whole. */
static int write_outputs(struct sim *s, const struct sim_summary *sum,
			 char *err, size_t len)
{
	const struct scenario_fault *sched;
	struct report_robot_final *fin;
	struct report_fault *faults;
	struct report_param params[FW_PARAM_MAX];
	double values[FW_PARAM_MAX * FW_PARAM_WEIGHT_COUNT];
	struct report_result r;
	size_t i, fault_count;
	int rc = -1;

	sched = sim_faults_list(s->faults, &fault_count);
	fin = calloc(s->robots ? s->robots : 1, sizeof(*fin));
	faults = calloc(fault_count ? fault_count : 1, sizeof(*faults));
	if (fin == NULL || faults == NULL) {
		free(fin);
		free(faults);
		snprintf(err, len, "out of memory writing results");
		return -1;
	}
	for (i = 0; i < s->robots; i++) {
		struct world_pose p = world_robot_pose(s->world, i);

		fin[i].id = (unsigned)i;
		fin[i].state = robot_state(s, i);
		fin[i].x = p.x;
		fin[i].y = p.y;
		fin[i].yaw = p.yaw;
		fin[i].guide = fw_is_guide(&s->fw[i]);
	}
	for (i = 0; i < fault_count; i++) {
		faults[i].kind = scenario_fault_kind_name(sched[i].kind);
		faults[i].robot = sched[i].robot;
		faults[i].from_s = sched[i].from_s;
		faults[i].until_s = sched[i].until_s;
		faults[i].began = s->onset[i].began;
		faults[i].guide_at_start = s->onset[i].guide;
		faults[i].state_at_start = s->onset[i].state;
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
	r.physics_step_s = s->sc->sim.physics_step_s;
	r.firmware_preset = s->sc->firmware.preset;
	r.param_count = sim_firmware_params(&s->sc->firmware.params, params,
					    values);
	r.params = params;
	r.fault_count = fault_count;
	r.faults = faults;

	/* result.json last: it is the mark of a complete set of results. */
	if (report_traj_write(s->traj, s->opt.out_dir, err, len) != 0)
		goto out;
	if (write_replay(s, sum, err, len) != 0)
		goto out;
	rc = report_animation_commit(s->gif, err, len);
	s->gif = NULL; /* committed or freed either way */
	if (rc != 0)
		goto out;
	rc = -1;
	if (s->opt.snapshot_every_s > 0.0 &&
	    report_overview_write(s->opt.out_dir, world_scene(s->world),
				  s->traj, s->guide_at, s->guide_count, err,
				  len) != 0)
		goto out;
	if (report_write_result(s->opt.out_dir, &r, err, len) != 0)
		goto out;
	rc = 0;
out:
	free(faults);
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
		note_fault_onsets(s, t);
		sim_faults_update(s->faults, t);
		if (k % fw_every == 0) {
			sensor_bus_set_time(s->bus, t);
			if (publish_sensors(s, k % image_every == 0, why,
					    sizeof(why)) != 0) {
				snprintf(err, len, "t=%.2f s: %s", t, why);
				out->outcome = SIM_FAILED;
				break;
			}
			mark = wall_clock_s();
			run_job(s, firmware_part, s);
			apply_commands(s);
			charge(s, SIM_PHASE_FIRMWARE, &mark);
			if (track_guides(s, t) != 0 ||
			    (s->watch != NULL &&
			     replay_watch_tick(s->watch,
					       (uint32_t)(k / fw_every), s->fw,
					       s->world) != 0)) {
				snprintf(err, len,
					 "out of memory for guides "
					 "or states");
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
		    (report_snapshot_write(s->opt.out_dir,
					   world_scene(s->world), err, len) !=
			     0 ||
		     report_animation_add(s->gif, world_scene(s->world), err,
					  len) != 0)) {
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
