/*
 * replay_watch.h - what replay.html needs from a run beyond the
 * trajectories: every robot's firmware state at every tick, the
 * transition that led there and its shell colour (internal to sil_run).
 *
 * It reads the firmware only through fw.h's public fields and accessors
 * (fw_state_name, fw_is_guide, the fsm records and tables), never changes
 * it, and so never changes the simulation.
 */
#ifndef SIL_RUN_REPLAY_WATCH_H
#define SIL_RUN_REPLAY_WATCH_H

#include <stddef.h>
#include <stdint.h>

#include "fw.h"
#include "report/replay.h"
#include "world/world.h"

struct replay_watch;

/* A watch of robot_count robots ticking every tick_s. NULL when out of
 * memory. Free with replay_watch_destroy(). */
struct replay_watch *replay_watch_create(size_t robot_count, double tick_s);
void replay_watch_destroy(struct replay_watch *w);

/*
 * Note every robot's state after the firmware ran tick tick (fw holds
 * robot_count entries; world gives where the robots stand). -1 when out of
 * memory.
 */
int replay_watch_tick(struct replay_watch *w, uint32_t tick,
		      const struct fw *fw, const struct world *world);

/* The history so far, for report_replay_write(). */
const struct report_replay *replay_watch_history(const struct replay_watch *w);

#endif /* SIL_RUN_REPLAY_WATCH_H */
