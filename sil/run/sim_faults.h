/*
 * sim_faults.h - the faults of one run (docs/scenarios.md, faults) put to
 * work: deaths and wheel slips on the world at their times, sensor faults
 * handed to each robot's HAL, which applies them itself.
 */
#ifndef SIL_SIM_FAULTS_H
#define SIL_SIM_FAULTS_H

#include <stddef.h>

#include "bus/sensor_bus.h"
#include "scenario/scenario.h"
#include "world/world.h"

struct sim_faults;

/*
 * The schedule of sc's faults for its seed (scenario_fault_schedule()),
 * with the sensor faults already given to bus. w and bus are borrowed and
 * must outlive the result, which must outlive bus's use of the HALs.
 * Returns NULL with a message in err (len bytes) when out of memory or the
 * scenario cannot give its schedule. A scenario without faults gives an
 * empty schedule whose updates do nothing.
 */
struct sim_faults *sim_faults_create(const struct scenario *sc, struct world *w,
				     struct sensor_bus *bus, char *err,
				     size_t len);
void sim_faults_destroy(struct sim_faults *f);

/* Apply what is due at simulated time t (non-decreasing from call to
 * call): robots whose death time has come die, slips start and end. */
void sim_faults_update(struct sim_faults *f, double t);

/* The schedule: count faults (robots and times drawn for this run). */
const struct scenario_fault *sim_faults_list(const struct sim_faults *f,
					     size_t *count);

#endif /* SIL_SIM_FAULTS_H */
