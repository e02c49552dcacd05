/*
 * scenario_faults.h - checks of the faults section against the rest of a
 * scenario (internal to sil/scenario).
 */
#ifndef SIL_SCENARIO_FAULTS_H
#define SIL_SCENARIO_FAULTS_H

#include "scenario/scenario.h"

/*
 * Check every fault's values (as the reader does, for scenarios built in
 * code) and that it fits robot_count robots: each fault's robot index
 * below it, random deaths no more than it. Returns 0, or -1 with *err at
 * the offending list item.
 */
int scenario_faults_check(const struct scenario *sc, size_t robot_count,
			  struct scenario_error *err);

#endif /* SIL_SCENARIO_FAULTS_H */
