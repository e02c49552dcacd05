/*
 * sim_faults.c - a run's faults on its world and HALs (sim_faults.h).
 */
#include "sim_faults.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

struct sim_faults {
	struct world *world;
	struct scenario_fault *list; /* the schedule, owned */
	size_t count;
	struct sim_sensor_fault *sensor; /* grouped by robot, owned */
	double next_event_s;             /* nothing changes before this time */
	double *factors; /* per robot: current left and right factor */
	size_t robots;
};

void sim_faults_destroy(struct sim_faults *f)
{
	if (f == NULL)
		return;
	free(f->list);
	free(f->sensor);
	free(f->factors);
	free(f);
}

static int is_sensor_fault(const struct scenario_fault *sf)
{
	return sf->kind == SCENARIO_FAULT_IR_STUCK ||
	       sf->kind == SCENARIO_FAULT_SONAR_SILENT ||
	       sf->kind == SCENARIO_FAULT_CAMERA_DARK;
}

static struct sim_sensor_fault to_sensor_fault(const struct scenario_fault *sf)
{
	struct sim_sensor_fault out;

	out.kind = sf->kind == SCENARIO_FAULT_IR_STUCK ?
			   SIM_FAULT_IR_STUCK :
		   sf->kind == SCENARIO_FAULT_SONAR_SILENT ?
			   SIM_FAULT_SONAR_SILENT :
			   SIM_FAULT_CAMERA_DARK;
	out.channel = sf->channel;
	out.ir_value = (uint16_t)sf->value;
	out.from_s = sf->from_s;
	out.until_s = sf->until_s;
	return out;
}

/* Hand each robot its sensor faults, in schedule order. */
static int give_sensor_faults(struct sim_faults *f, struct sensor_bus *bus)
{
	size_t i, r, used = 0, first;

	f->sensor = calloc(f->count ? f->count : 1, sizeof(*f->sensor));
	if (f->sensor == NULL)
		return -1;
	for (r = 0; r < f->robots; r++) {
		first = used;
		for (i = 0; i < f->count; i++)
			if (f->list[i].robot == r &&
			    is_sensor_fault(&f->list[i]))
				f->sensor[used++] = to_sensor_fault(
					&f->list[i]);
		if (used > first &&
		    sensor_bus_set_faults(bus, r, f->sensor + first,
					  used - first) != 0)
			return -1;
	}
	return 0;
}

struct sim_faults *sim_faults_create(const struct scenario *sc, struct world *w,
				     struct sensor_bus *bus, char *err,
				     size_t len)
{
	struct sim_faults *f = calloc(1, sizeof(*f));
	size_t i;

	if (f == NULL)
		goto out_of_memory;
	f->world = w;
	f->robots = sc->robots.count;
	f->next_event_s = HUGE_VAL;
	if (scenario_fault_schedule(sc, sc->sim.seed, &f->list, &f->count) !=
	    0) {
		snprintf(err, len,
			 "faults: cannot draw the schedule (out of "
			 "memory, or more random deaths than robots)");
		sim_faults_destroy(f);
		return NULL;
	}
	f->factors = malloc(
		2 * (f->robots ? f->robots : 1) * sizeof(*f->factors));
	if (f->factors == NULL)
		goto out_of_memory;
	for (i = 0; i < 2 * f->robots; i++)
		f->factors[i] = 1.0;
	if (give_sensor_faults(f, bus) != 0)
		goto out_of_memory;
	for (i = 0; i < f->count; i++)
		if (f->list[i].kind == SCENARIO_FAULT_DEATH ||
		    f->list[i].kind == SCENARIO_FAULT_WHEEL_SLIP)
			f->next_event_s = fmin(f->next_event_s,
					       f->list[i].from_s);
	return f;

out_of_memory:
	snprintf(err, len, "out of memory for the faults");
	sim_faults_destroy(f);
	return NULL;
}

/* Slips: each wheel's factor is the product of its active slips. */
static void update_slips(struct sim_faults *f, double t, size_t robot)
{
	double want[2] = { 1.0, 1.0 };
	size_t i;

	for (i = 0; i < f->count; i++) {
		const struct scenario_fault *sf = &f->list[i];

		if (sf->kind == SCENARIO_FAULT_WHEEL_SLIP &&
		    sf->robot == robot && sf->from_s <= t && t < sf->until_s)
			want[sf->channel] *= sf->value;
	}
	if (want[0] != f->factors[2 * robot] ||
	    want[1] != f->factors[2 * robot + 1]) {
		f->factors[2 * robot] = want[0];
		f->factors[2 * robot + 1] = want[1];
		world_set_wheel_factors(f->world, robot, want[0], want[1]);
	}
}

void sim_faults_update(struct sim_faults *f, double t)
{
	size_t i;

	if (t < f->next_event_s)
		return;
	f->next_event_s = HUGE_VAL;
	for (i = 0; i < f->count; i++) {
		const struct scenario_fault *sf = &f->list[i];

		if (sf->kind == SCENARIO_FAULT_WHEEL_SLIP) {
			update_slips(f, t, sf->robot);
			if (sf->from_s > t)
				f->next_event_s = fmin(f->next_event_s,
						       sf->from_s);
			else if (sf->until_s > t)
				f->next_event_s = fmin(f->next_event_s,
						       sf->until_s);
		} else if (sf->kind == SCENARIO_FAULT_DEATH) {
			if (sf->from_s <= t)
				world_kill_robot(f->world, sf->robot);
			else
				f->next_event_s = fmin(f->next_event_s,
						       sf->from_s);
		}
	}
}

const struct scenario_fault *sim_faults_list(const struct sim_faults *f,
					     size_t *count)
{
	*count = f->count;
	return f->list;
}
