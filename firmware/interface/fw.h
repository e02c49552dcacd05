/*
 * fw.h - the Guide-Based OBP controller of one Khepera III.
 *
 * The caller owns a struct fw per robot (no allocation, no global state:
 * many robots live in one process) and calls fw_step() every
 * hal_tick_period_s(). Everything the firmware senses and does goes
 * through the hal_t it is handed. C99.
 */
#ifndef FW_H
#define FW_H

#include <stdint.h>

#include "hal.h"
#include "fw_params.h"
#include "fsm.h"
#include "mode.h"
#include "obp.h"
#include "guide.h"

enum fw_status {
	FW_OK = 0,
	FW_SENSOR_FAULT = -1, /* a HAL read failed: the wheels were stopped */
	FW_ARG_ERROR = -2     /* fw or hal was NULL: nothing was done */
};

struct fw {
	struct fw_params params;
	struct fw_rng rng;
	struct mode_ctx mode;   /* Check Home & Object / Push / Guide */
	struct obp_ctx obp;     /* Push Mode (OBP, Chen et al. 2015) */
	struct guide_ctx guide; /* Guide Mode (thesis Fig. 3.3) */
	double last_time_s;     /* time of the last good step */
	uint32_t steps;
	uint32_t sensor_faults;
	struct fw_command command; /* what the last step asked of the robot */
};

/*
 * Reset *fw to the start of a mission with the given parameters (NULL for
 * fw_params_default()) and random seed (each robot should get its own).
 * Reads the time from hal and sets the shell green. Returns FW_OK, or
 * FW_ARG_ERROR (and touches nothing) if fw or hal is NULL.
 */
enum fw_status fw_init(struct fw *fw, const struct fw_params *params,
		       uint32_t seed, hal_t *hal);

/*
 * One control tick: read the sensors, advance the state machines, set the
 * wheels and the shell. If any read fails the wheels are set to zero, the
 * state machines do not advance and FW_SENSOR_FAULT is returned; the next
 * good step carries on. A non-finite or backwards time counts as no time
 * passing. A NULL fw or hal is FW_ARG_ERROR: nothing is read or set.
 */
enum fw_status fw_step(struct fw *fw, hal_t *hal);

/* A short, static, human-readable name of the robot's current behaviour
 * ("push/approach-object", "guide/follow-object"...), for logs. */
const char *fw_state_name(const struct fw *fw);

/* True when the robot is standing as a guide (shell orange). */
int fw_is_guide(const struct fw *fw);

#endif /* FW_H */
