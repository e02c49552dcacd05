/*
 * kb_loop.h - the robot's control loop: one step per tick on an absolute
 * schedule, stopping the wheels whenever it ends.
 *
 * Time and sleeping come through struct kb_loop_ops, so tests drive the
 * loop with a fake clock (no timed tests); kb_loop_ops_monotonic() gives
 * the real ones: CLOCK_MONOTONIC and clock_nanosleep(TIMER_ABSTIME). C99.
 */
#ifndef KB_LOOP_H
#define KB_LOOP_H

#include <signal.h>
#include <stdint.h>
#include <time.h>

#include "hal.h"

/* POSIX's; a file that looks inside needs _POSIX_C_SOURCE >= 199309L */
struct timespec;

struct kb_loop_ops {
	void *ctx; /* handed to every call; owned by the caller */
	/* One control step (fw_step()): 0, or -1 for a sensor fault. */
	int (*step)(void *ctx);
	/* The current time into *ts: 0, or -1 on failure. */
	int (*now)(void *ctx, struct timespec *ts);
	/* Sleep until the absolute time *deadline: 0, or -1 with errno
	 * (EINTR when a signal cut the sleep short). */
	int (*sleep_until)(void *ctx, const struct timespec *deadline);
};

/* step(ctx) with CLOCK_MONOTONIC and clock_nanosleep(TIMER_ABSTIME). */
struct kb_loop_ops kb_loop_ops_monotonic(int (*step)(void *ctx), void *ctx);

struct kb_loop_config {
	double tick_s;       /* step period (hal_tick_period_s()), 0 < tick_s
				<= 10 */
	uint32_t max_faults; /* this many faulty steps in a row is fatal, > 0 */
	uint64_t max_steps;  /* stop after this many steps; 0: never */
};

enum kb_loop_end {
	KB_LOOP_STOPPED = 0,   /* *stop became non-zero (SIGINT, SIGTERM) */
	KB_LOOP_DONE,          /* max_steps reached */
	KB_LOOP_FATAL_SENSORS, /* max_faults faulty steps in a row */
	KB_LOOP_FATAL_WHEELS,  /* max_faults failed wheel commands in a row */
	KB_LOOP_FATAL_CLOCK,   /* the clock or the sleep failed */
	KB_LOOP_BAD_ARGS       /* NULL or invalid argument: nothing ran */
};

/*
 * Run ops->step every cfg->tick_s, each deadline one tick after the last
 * (a step more than a tick late restarts the schedule from now instead of
 * bursting), until *stop is set, max_steps, or a fatal condition. Whatever
 * ends it, both wheels of hal (a korebot HAL) are then stopped with
 * korebot_hal_stop(). Returns why it ended.
 */
enum kb_loop_end kb_loop_run(hal_t *hal, const struct kb_loop_config *cfg,
			     const struct kb_loop_ops *ops,
			     volatile sig_atomic_t *stop);

/* A short name for an end ("signal", "fatal sensor faults"...). */
const char *kb_loop_end_name(enum kb_loop_end end);

#endif /* KB_LOOP_H */
