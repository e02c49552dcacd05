/*
 * report.h - what a run leaves behind in its --out folder: result.json,
 * one CSV trajectory per robot plus object.csv, and top-down PNG snapshots
 * of the arena (--snapshot-every) with one overview of the object's path.
 *
 * Conventions for every call:
 *  - Every file is written whole: into "NAME.tmp.<pid>" in the same folder,
 *    flushed and fsync()ed, then rename()d over NAME. A reader (or a run cut
 *    short by Ctrl-C) sees either the old file or the complete new one,
 *    never a part. On any failure the temporary file is removed.
 *  - Functions returning int return 0 on success and -1 on failure, with a
 *    one-line message naming the file and strerror(errno) written into err
 *    (len bytes, always NUL-terminated; err may be NULL when len is 0).
 *  - Inputs are borrowed for the duration of the call only, except where a
 *    comment says otherwise.
 *  - Output depends only on the inputs, never on time, addresses or the
 *    environment: the same inputs give the same bytes. Numbers are printed
 *    in the "C" numeric locale's format, so do not setlocale(LC_NUMERIC).
 *  - Nothing here is async-signal-safe: on SIGINT set a flag, leave the
 *    simulation loop, then write the reports from normal code.
 *
 * Coordinates are those of scenario.h: metres, origin at the arena's lower
 * left corner, y up, yaw counter-clockwise from +x in radians.
 */
#ifndef SIL_REPORT_H
#define SIL_REPORT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "scene.h"

/* A point on the floor, e.g. where a guide took its place. */
struct report_point {
	double x, y;
};

/* ---- Output folder ----------------------------------------------------- */

/*
 * Create the folder path and any missing parents (mkdir -p, mode 0777 less
 * the umask). An existing folder is fine; an existing file (or a file in
 * place of a parent) is an error (ENOTDIR).
 */
int report_make_dir(const char *path, char *err, size_t len);

/*
 * Check that dir can hold a run's files before the run: create and remove
 * dir/<longest_name>.tmp.<pid>, the longest path the run will write (every
 * file goes through such a temporary, see above). Fails, with the reason,
 * when the folder cannot be written or the path would be too long.
 */
int report_probe_dir(const char *dir, const char *longest_name, char *err,
		     size_t len);

/*
 * True for the names of the files a run writes into its folder, which
 * report_clean_dir() removes: result.json, object.csv, overview.png,
 * replay.html, run.gif, robot_<digits>.csv, snapshot_<digits and dots>.png, and any of those
 * followed by .tmp.<digits> (the temporary of a run that was killed).
 */
bool report_is_own_file(const char *name);

/*
 * Remove from dir every file report_is_own_file() names, so that a run
 * into a folder used before does not mix with the old run's files (a
 * robot_11.csv of a larger earlier run, its result.json). Nothing else in
 * dir is touched. Fails on the first file that cannot be removed, or when
 * dir cannot be read.
 */
int report_clean_dir(const char *dir, char *err, size_t len);

/* ---- result.json ------------------------------------------------------- */

/* One robot as it ended the run. */
struct report_robot_final {
	unsigned id;       /* the robot's index in the scenario */
	const char *state; /* firmware state name; NULL is written as null */
	double x, y, yaw;
	bool guide; /* its shell shows the guide colour */
};

/* One firmware parameter as the run used it: a number (rows = cols = 1)
 * or a table of rows lists of cols numbers (values row-major). Floats are
 * written with the fewest digits that read back as the same float. */
struct report_param {
	const char *name;
	size_t rows, cols;
	const double *values;
	bool single; /* the field is a float (else a whole number) */
};

/*
 * Everything result.json says about one run. Strings and arrays are
 * borrowed. A number that is not finite is written as null (JSON has no
 * NaN or infinity).
 */
/* One fault of the run's schedule (docs/scenarios.md, faults). */
struct report_fault {
	const char *kind; /* "death", "ir_stuck", ... */
	size_t robot;
	double from_s, until_s;     /* until_s infinite: to the end (null) */
	bool began;                 /* the run reached from_s; if not, the two
				   below are written as null */
	const char *state_at_start; /* the robot's state as it began */
	bool guide_at_start;        /* ... and whether it stood as a guide */
};

struct report_result {
	const char *scenario; /* the scenario file's path */
	uint32_t seed;
	size_t robots;         /* entries in robots_final */
	bool success;          /* the object touched Home */
	bool interrupted;      /* the run was cut short (Ctrl-C) */
	double sim_time_s;     /* simulated time when the run stopped */
	double time_to_home_s; /* written as null unless success */
	double guide_phase_s;  /* sim time the last guide took its place;
				     written as null when guide_count is 0 */
	size_t guide_count;
	const struct report_point *guide_positions; /* guide_count entries */
	double wall_time_s;      /* the only two fields that may differ */
	double real_time_factor; /* between runs with the same seed */
	const struct report_robot_final *robots_final; /* robots entries */
	double time_limit_s;   /* the run's limit (scenario or --until) */
	double physics_step_s; /* the run's step (scenario or --physics-step) */
	const char *firmware_preset; /* the preset the parameters start from */
	size_t param_count;          /* every firmware parameter, in order */
	const struct report_param *params;
	size_t fault_count;                /* 0: no "faults" key at all */
	const struct report_fault *faults; /* fault_count entries */
};

/*
 * Write dir/result.json from *r, with the fields in this order: scenario,
 * seed, robots, success, interrupted, sim_time_s, time_to_home_s,
 * guide_phase_s, guides {count, positions [[x, y], ...]}, wall_time_s,
 * real_time_factor, robots_final [{id, state, x, y, yaw, guide}, ...],
 * time_limit_s, physics_step_s, firmware_preset, firmware {NAME: value,
 * ...} (the whole parameter set, so that the file alone reproduces the
 * run),
 * and only when fault_count > 0: faults [{kind, robot, from_s, until_s,
 * state, guide}, ...] (until_s null for "to the end"; state and guide the
 * robot's as the fault began, null if the run stopped before).
 * Numbers carry the fewest digits that read back as the same double.
 * Strings are escaped, and bytes that are not valid UTF-8 become U+FFFD.
 * Fails on a NULL argument, out of memory or any file error.
 */
int report_write_result(const char *dir, const struct report_result *r,
			char *err, size_t len);

/*
 * Print {"firmware_preset": ..., "firmware": {...}} to to, exactly as
 * result.json holds them (sil_run --print-params). Fails on a NULL
 * argument, out of memory or a write error.
 */
int report_print_params(FILE *to, const char *preset,
			const struct report_param *params, size_t count,
			char *err, size_t len);

/* ---- Trajectories ------------------------------------------------------ */

/*
 * Samples of every robot and of the object, kept in memory until the end
 * of the run. The caller decides when to sample (its sampling period); the
 * samples of one robot are written in the order they were added. Positions
 * and yaw are stored as float (sub-micrometre at arena sizes), time as
 * double: 24 bytes per robot sample, 16 per object sample.
 */
struct report_traj;

/* An empty trajectory set for robot_count robots (ids 0..robot_count-1).
 * NULL when out of memory. The caller frees it with report_traj_destroy(). */
struct report_traj *report_traj_create(size_t robot_count);
void report_traj_destroy(struct report_traj *traj);

/*
 * Append one sample of robot robot. The state name is copied (interned), so
 * it need not outlive the call; NULL leaves the CSV field empty. Returns -1,
 * keeping every earlier sample, when robot is out of range or memory runs
 * out.
 */
int report_traj_add_robot(struct report_traj *traj, size_t robot, double t_s,
			  double x, double y, double yaw, const char *state,
			  bool guide);

/* Append one sample of the object's centre. -1 when out of memory. */
int report_traj_add_object(struct report_traj *traj, double t_s, double x,
			   double y);

/*
 * Write dir/robot_<id>.csv for every robot (header "t,x,y,yaw,state,guide";
 * guide is 0 or 1) and dir/object.csv (header "t,x,y"), a file per robot
 * even when it has no samples. Times carry round-trip digits, positions
 * and yaw six decimals; a non-finite value is an empty field. Stops at the
 * first failing file; the files written before it stay complete. Safe to
 * call again (e.g. after an interrupt) to rewrite them all.
 */
int report_traj_write(const struct report_traj *traj, const char *dir,
		      char *err, size_t len);

/* ---- PNG snapshots ----------------------------------------------------- */

/*
 * Snapshots are drawn top-down, y up, with cairo (anti-aliased), in the
 * style of the thesis's figures 5.3-5.6: at 100 pixels per metre, more when
 * the arena plus a 0.1 m margin on each side would be narrower than 800
 * pixels (then exactly 800 wide), less when it would be wider or taller
 * than 1600 pixels (then that is the longer side). Below the floor a strip
 * shows the simulated time ("t = 754.5 s  (0:12:35)"), a scale bar (1, 2 or
 * 5 x 10^k m) and a legend of the colours. Text is DejaVu Sans through
 * fontconfig. 8-bit RGB, no time chunk: the same scene on the same machine
 * always gives the same bytes. Colours (exact inside shapes):
 *   floor       (220, 220, 220)   walls and blocks  ( 80,  80,  80)
 *   Home        (220,  30,  30)   the object        ( 30,  80, 220)
 *   robot       ( 40, 170,  60)   guide             (255, 150,  20)
 *   guide ring  (170,  90,   0)   heading tick, rim ( 20,  20,  20)
 *   object path (  0,   0, 120)   outside, strip    (255, 255, 255)
 * A robot is a disc in its shell colour (at least 4 px in radius) with a
 * thin dark rim and a tick from its centre along its heading, beyond the
 * rim; a guide (SCENE_ORANGE) is an orange disc inside a ring.
 */

/* Longest name report_snapshot_name() can produce, with the NUL. */
#define REPORT_SNAPSHOT_NAME_MAX 32

/* Later snapshot times are named as this one (the width stays fixed). */
#define REPORT_SNAPSHOT_TIME_MAX_S 99999999.999

/*
 * The file name of a snapshot at simulated time time_s:
 * "snapshot_<whole seconds, 8 digits>.<milliseconds, 3 digits>.png", e.g.
 * snapshot_00000060.300.png, so that names sort by time and snapshots at
 * least a millisecond apart never share one. Negative or non-finite times
 * count as 0, times beyond REPORT_SNAPSHOT_TIME_MAX_S as that. Returns
 * name, which must hold REPORT_SNAPSHOT_NAME_MAX bytes.
 */
const char *report_snapshot_name(double time_s,
				 char name[REPORT_SNAPSHOT_NAME_MAX]);

/*
 * Draw *scene and write it to dir/<report_snapshot_name(scene->time_s)>.
 * Fails on an arena that is not positive and finite, out of memory, a
 * libpng error or a file error.
 */
int report_snapshot_write(const char *dir, const struct scene *scene, char *err,
			  size_t len);

/*
 * Write dir/overview.png: *scene (normally the final one), the object's
 * path as a polyline through traj's object samples (traj may be NULL for
 * none), and a guide ring at each of the guide_count points of guides
 * (where the guides took their places). Fails as report_snapshot_write().
 */
int report_overview_write(const char *dir, const struct scene *scene,
			  const struct report_traj *traj,
			  const struct report_point *guides, size_t guide_count,
			  char *err, size_t len);

#endif /* SIL_REPORT_H */
