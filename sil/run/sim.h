/*
 * sim.h - one software-in-the-loop run: the ODE world, every robot's camera
 * and sensors, the LCM sensor bus and one firmware instance per robot, in
 * lockstep on simulated time.
 *
 * Each physics step advances the world by the scenario's step. Every
 * firmware tick (SIM_FIRMWARE_TICK_S) the simulator renders the cameras
 * whose frame is due, samples IR and sonar, publishes one LCM message per
 * robot on that robot's channel, delivers them, and runs every robot's
 * fw_step() on its own HAL. The same scenario and seed give the same run,
 * bit for bit: nothing depends on wall-clock time.
 */
#ifndef SIL_SIM_H
#define SIL_SIM_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "hal.h"
#include "report/report.h"
#include "scenario/scenario.h"

/* 20 Hz: the firmware's control period on the robot and in the SIL. */
#define SIM_FIRMWARE_TICK_S HAL_TICK_DEFAULT_S

struct sim_options {
	double until_s;             /* stop here (<= 0: the scenario's limit) */
	const char *lcm_url;        /* NULL: "memq://" */
	const char *lcm_log;        /* NULL: no event log */
	const char *out_dir;        /* NULL: no files */
	double snapshot_every_s;    /* <= 0: no snapshots (needs out_dir) */
	double trajectory_period_s; /* CSV sampling, default 0.5 */
	int progress;               /* print a live progress line on stderr */
	/* sensing and firmware on this many threads (0 or 1: the caller's
	 * only); the run's result does not depend on it */
	unsigned threads;
	/* NULL, or, in a child forked after camera_context_warm(), that
	 * context (sil_run --serve): sim_create() owns it from the call on,
	 * even when it fails (camera_rig_create_warm()) */
	struct camera_gl *warm_camera;
};

struct sim_options sim_options_default(void);

enum sim_outcome {
	SIM_REACHED_HOME = 0,
	SIM_TIME_LIMIT,
	SIM_INTERRUPTED,
	SIM_FAILED /* rendering, LCM or file output failed */
};

/* Where the wall-clock time of a run went. */
enum sim_phase {
	SIM_PHASE_PHYSICS = 0, /* world_step */
	SIM_PHASE_CAMERA,      /* OSMesa rendering */
	SIM_PHASE_SENSORS,     /* IR and sonar ray casts */
	SIM_PHASE_BUS,         /* LCM encode, publish, deliver, segment */
	SIM_PHASE_FIRMWARE,    /* every robot's fw_step */
	SIM_PHASE_COUNT
};

extern const char *const sim_phase_names[SIM_PHASE_COUNT];

struct sim_summary {
	enum sim_outcome outcome;
	double sim_time_s;
	double time_to_home_s; /* < 0 when not reached */
	double guide_phase_s;  /* < 0 without guides */
	size_t guides;
	double wall_time_s;
	double real_time_factor;
	double phase_wall_s[SIM_PHASE_COUNT];
};

struct sim;

/*
 * Build a run from a scenario whose robots are placed (scenario_place_
 * robots()). With opt->out_dir: create the folder, check that the run's
 * longest file name can be written there, and remove the files an earlier
 * run left in it (report_clean_dir(); nothing else). The scenario is
 * borrowed and must outlive the run. Returns NULL with a message in err
 * (len bytes) when a part cannot be set up or the output folder cannot be
 * used.
 */
struct sim *sim_create(const struct scenario *sc, const struct sim_options *opt,
		       char *err, size_t len);
void sim_destroy(struct sim *s);

/*
 * Run until the object touches Home, the time limit, or *stop becomes
 * non-zero (stop may be NULL). Then, when out_dir is set, write the
 * trajectories, the overview image and, last, result.json (an interrupted
 * run too, marked so): a folder with result.json holds a complete set.
 * Fills *out. A message for SIM_FAILED goes to err.
 */
void sim_run(struct sim *s, volatile sig_atomic_t *stop,
	     struct sim_summary *out, char *err, size_t len);

/*
 * Every row of fw_param_table with its value in *fp, as result.json
 * records them: out[] needs FW_PARAM_MAX entries, values[] FW_PARAM_MAX *
 * FW_PARAM_WEIGHT_COUNT numbers (out[] points into it). Returns the count.
 */
size_t sim_firmware_params(const struct fw_params *fp, struct report_param *out,
			   double *values);

#endif /* SIL_SIM_H */
