/*
 * replay.h - DIR/replay.html: one self-contained page that plays a run
 * back from above (docs/replay.md). The conventions of report.h hold:
 * files written whole, 0 or -1 with a message in err, inputs borrowed,
 * output depending only on the inputs.
 *
 * The page itself (sil/report/replay/replay.html, .css, .js) is built into
 * the program by CMake; this writer only adds the run's data:
 *  - a JSON header: arena, walls, Home, sizes, the names of states and
 *    transitions, the outcome, the sampling period;
 *  - the trajectories of report_traj, in fixed point (millimetres, yaw in
 *    1/4096 of a turn) as zig-zag varint deltas with runs of standing
 *    still folded, base64-encoded;
 *  - each robot's state history as events (firmware tick, state, the
 *    transition that led there, shell colour), also varint and base64.
 */
#ifndef SIL_REPORT_REPLAY_H
#define SIL_REPORT_REPLAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "report.h"
#include "scene.h"

/* Each robot's state history, kept in memory until the end of the run. */
struct report_replay;

/* An empty history for robot_count robots whose firmware ticks every
 * tick_s seconds. NULL when out of memory or tick_s is not positive. */
struct report_replay *report_replay_create(size_t robot_count, double tick_s);
void report_replay_destroy(struct report_replay *rp);

/*
 * What robot robot's firmware is doing at tick tick (time tick * tick_s).
 * Call it every tick, ticks in increasing order: only a change is kept,
 * that is a new state name, a transition taken (cause not NULL, even back
 * into the same state) or a new shell colour. cause names the transition
 * ("obp: timeout"); NULL when none was taken this tick. state and cause
 * are copied (interned). (x, y) is where the robot stands, kept with the
 * event when it has just become a guide (the guides' trail). Returns -1,
 * keeping everything earlier, when robot is out of range, a tick goes
 * backwards or memory runs out.
 */
int report_replay_note(struct report_replay *rp, size_t robot, uint32_t tick,
		       const char *state, const char *cause, bool guide,
		       double x, double y);

/* How the run ended, for the page's title line. Strings borrowed. */
struct report_replay_info {
	const char *scenario; /* the scenario's name */
	uint32_t seed;
	const char *outcome;   /* "success", "time limit", "interrupted" */
	double sim_time_s;     /* when the run stopped */
	double time_to_home_s; /* negative: not reached */
};

/*
 * Write dir/replay.html from the scene (arena, walls, Home, sizes; the
 * final one), the trajectories (every robot sampled at the same times, as
 * sil_run does) and the state history. Fails on a NULL argument, a robot
 * count that differs between traj, rp and scene, out of memory or any file
 * error.
 */
int report_replay_write(const char *dir, const struct scene *scene,
			const struct report_traj *traj,
			const struct report_replay *rp,
			const struct report_replay_info *info, char *err,
			size_t len);

/* The page template, built in by CMake from sil/report/replay/ (defined
 * in the generated replay_template.c). */
extern const char report_replay_html[];
extern const char report_replay_css[];
extern const char report_replay_js[];

#endif /* SIL_REPORT_REPLAY_H */
