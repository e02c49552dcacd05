/*
 * scenario_faults.c - the faults of a scenario checked against its robots,
 * and the schedule of one run: explicit faults plus random deaths drawn
 * from the run's seed.
 */
#include "scenario_faults.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "prng.h"
#include "scenario_error.h"
#include "scenario_limits.h"

/* Fixed salt: the random deaths' stream differs from placement's. */
#define FAULT_SALT UINT64_C(0x6661756c74732d31)

static int check_value(const struct scenario *sc,
		       const struct scenario_fault *f, size_t i,
		       struct scenario_error *err)
{
	const struct scenario_range *channel = NULL, *value = NULL;

	if (!scenario_range_contains(&scenario_range_fault_time, f->from_s) ||
	    !(f->until_s > f->from_s))
		return scenario_error_set(err, sc->path, f->src,
					  "faults[%zu]: from must be 0 to "
					  "1e+07 s and until later than from",
					  i);
	switch (f->kind) {
	case SCENARIO_FAULT_IR_STUCK:
		channel = &scenario_range_ir_channel;
		value = &scenario_range_ir_counts;
		break;
	case SCENARIO_FAULT_SONAR_SILENT:
		if (f->channel != SCENARIO_FAULT_ALL_CHANNELS)
			channel = &scenario_range_sonar_channel;
		break;
	case SCENARIO_FAULT_WHEEL_SLIP:
		if (f->channel != SCENARIO_FAULT_WHEEL_LEFT &&
		    f->channel != SCENARIO_FAULT_WHEEL_RIGHT)
			return scenario_error_set(err, sc->path, f->src,
						  "faults[%zu]: wheel must be "
						  "left or right",
						  i);
		value = &scenario_range_slip;
		break;
	case SCENARIO_FAULT_DEATH:
	case SCENARIO_FAULT_CAMERA_DARK:
		break;
	default:
		return scenario_error_set(err, sc->path, f->src,
					  "faults[%zu]: unknown kind %d", i,
					  (int)f->kind);
	}
	if (channel && !scenario_range_contains(channel, f->channel))
		return scenario_error_set(err, sc->path, f->src,
					  "faults[%zu]: channel %d out of "
					  "range %g to %g",
					  i, f->channel, channel->lo,
					  channel->hi);
	if (value && !scenario_range_contains(value, f->value))
		return scenario_error_set(err, sc->path, f->src,
					  "faults[%zu]: value %g out of range "
					  "%g to %g",
					  i, f->value, value->lo, value->hi);
	return 0;
}

int scenario_faults_check(const struct scenario *sc, size_t robot_count,
			  struct scenario_error *err)
{
	size_t i;

	for (i = 0; i < sc->faults.count; i++) {
		const struct scenario_fault *f = &sc->faults.list[i];

		if (check_value(sc, f, i, err))
			return -1;
		if (f->robot >= robot_count)
			return scenario_error_set(err, sc->path, f->src,
						  "faults[%zu]: robot %zu does "
						  "not exist: the run has %zu "
						  "robots (0 to %zu)",
						  i, f->robot, robot_count,
						  robot_count - 1);
	}
	if (sc->faults.random_deaths > robot_count)
		return scenario_error_set(err, sc->path, sc->faults.random_src,
					  "faults: %zu random deaths, but the "
					  "run has only %zu robots",
					  sc->faults.random_deaths,
					  robot_count);
	if (sc->faults.random_deaths &&
	    (!scenario_range_contains(&scenario_range_fault_time,
				      sc->faults.random_from_s) ||
	     !scenario_range_contains(&scenario_range_fault_time,
				      sc->faults.random_until_s) ||
	     sc->faults.random_until_s < sc->faults.random_from_s))
		return scenario_error_set(err, sc->path, sc->faults.random_src,
					  "faults: random deaths between "
					  "[%g, %g] s: want 0 <= a <= b <= "
					  "1e+07",
					  sc->faults.random_from_s,
					  sc->faults.random_until_s);
	return 0;
}

int scenario_fault_schedule(const struct scenario *sc, uint32_t seed,
			    struct scenario_fault **out, size_t *count)
{
	size_t n = sc->robots.count, deaths = sc->faults.random_deaths;
	size_t total = sc->faults.count + deaths, i;
	struct scenario_prng prng = { (uint64_t)seed ^ FAULT_SALT };
	struct scenario_fault *list;
	size_t *order = NULL;

	*out = NULL;
	*count = 0;
	if (deaths > n)
		return -1;
	if (!total)
		return 0;
	list = calloc(total, sizeof(*list));
	if (deaths)
		order = malloc(n * sizeof(*order));
	if (!list || (deaths && !order)) {
		free(list);
		free(order);
		return -1;
	}
	if (sc->faults.count)
		memcpy(list, sc->faults.list, sc->faults.count * sizeof(*list));
	/* A partial Fisher-Yates shuffle: the first `deaths` robots of a
	 * random order, each with its own time. */
	for (i = 0; i < n && deaths; i++)
		order[i] = i;
	for (i = 0; i < deaths; i++) {
		struct scenario_fault *f = &list[sc->faults.count + i];
		size_t j = i + (size_t)(scenario_prng_next(&prng) %
					(uint64_t)(n - i));
		size_t t = order[i];

		order[i] = order[j];
		order[j] = t;
		f->kind = SCENARIO_FAULT_DEATH;
		f->robot = order[i];
		f->from_s = scenario_prng_uniform(&prng,
						  sc->faults.random_from_s,
						  sc->faults.random_until_s);
		f->until_s = HUGE_VAL;
		f->src = sc->faults.random_src;
	}
	free(order);
	*out = list;
	*count = total;
	return 0;
}
