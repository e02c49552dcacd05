/*
 * scenario_limits.c - the ranges of scenario_limits.h.
 */
#include "scenario_limits.h"

#include <math.h>
#include <stdio.h>

#include "scenario/scenario.h"

const struct scenario_range scenario_range_length = { 0, 1000, 1, 0, " m" };
const struct scenario_range scenario_range_thickness = { 0, 10, 1, 0, " m" };
const struct scenario_range scenario_range_height = { 0, 10, 1, 0, " m" };
const struct scenario_range scenario_range_radius = { 0, 100, 1, 0, " m" };
const struct scenario_range scenario_range_mass = { 0, 1000, 1, 0, " kg" };
const struct scenario_range scenario_range_friction = { 0, 10, 0, 0, "" };
const struct scenario_range scenario_range_robots = { 1, SCENARIO_MAX_ROBOTS, 0,
						      0, "" };
const struct scenario_range scenario_range_heading = { -360, 360, 0, 0, " deg" };
const struct scenario_range scenario_range_ir_noise = { 0, 1, 0, 0, "" };
const struct scenario_range scenario_range_sonar_noise = { 0, 100, 0, 0, " cm" };
const struct scenario_range scenario_range_width_px = { 1, 4096, 0, 0, " px" };
const struct scenario_range scenario_range_fov = { 0, 180, 1, 1, " deg" };
const struct scenario_range scenario_range_frame_rate = { 0, 1000, 1, 0, " Hz" };
const struct scenario_range scenario_range_cam_range = { 0, 1000, 1, 0, " m" };
const struct scenario_range scenario_range_step = { 0, 0.1, 1, 0, " s" };
const struct scenario_range scenario_range_time_limit = { 0, 1e7, 1, 0, " s" };
const struct scenario_range scenario_range_seed = { 0, 4294967295.0, 0, 0, "" };
const struct scenario_range scenario_range_fault_robot = {
	0, SCENARIO_MAX_ROBOTS - 1, 0, 0, ""
};
const struct scenario_range scenario_range_fault_time = { 0, 1e7, 0, 0, " s" };
const struct scenario_range scenario_range_ir_channel = { 0, 8, 0, 0, "" };
const struct scenario_range scenario_range_sonar_channel = { 0, 4, 0, 0, "" };
const struct scenario_range scenario_range_ir_counts = { 0, 4095, 0, 0, "" };
const struct scenario_range scenario_range_slip = { 0, 10, 0, 0, "" };

int scenario_range_contains(const struct scenario_range *r, double v)
{
	if (!isfinite(v))
		return 0;
	if (r->lo_open ? !(v > r->lo) : !(v >= r->lo))
		return 0;
	if (r->hi_open ? !(v < r->hi) : !(v <= r->hi))
		return 0;
	return 1;
}

void scenario_range_explain(const struct scenario_range *r, double v,
			    const char *what, char *msg, size_t len)
{
	if (!isfinite(v)) {
		snprintf(msg, len, "%s must be a finite number", what);
		return;
	}
	snprintf(msg, len, "%s must be %s %.10g and %s %.10g%s, not %.10g",
		 what, r->lo_open ? ">" : ">=", r->lo,
		 r->hi_open ? "<" : "<=", r->hi, r->unit, v);
}
