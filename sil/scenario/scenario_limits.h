/*
 * scenario_limits.h - the allowed range of every number in a scenario,
 * shared by the YAML reader (which reports the value's own position) and
 * scenario_validate() (which re-checks scenarios built in code). Internal to
 * sil/scenario; docs/scenarios.md lists the same ranges.
 */
#ifndef SIL_SCENARIO_LIMITS_H
#define SIL_SCENARIO_LIMITS_H

#include <stddef.h>

/* Strict C11 has no M_PI. */
#define SCENARIO_PI 3.14159265358979323846
#define SCENARIO_DEG_TO_RAD (SCENARIO_PI / 180.0)

struct scenario_range {
	double lo, hi;
	int lo_open, hi_open; /* 1: the bound itself is not allowed */
	const char *unit;     /* "" when dimensionless */
};

extern const struct scenario_range scenario_range_length;    /* (0, 1000] m */
extern const struct scenario_range scenario_range_thickness; /* (0, 10] m */
extern const struct scenario_range scenario_range_height;    /* (0, 10] m */
extern const struct scenario_range scenario_range_radius;    /* (0, 100] m */
extern const struct scenario_range scenario_range_mass;      /* (0, 1000] kg */
extern const struct scenario_range scenario_range_friction;  /* [0, 10] */
extern const struct scenario_range scenario_range_robots;    /* [1, MAX] */
extern const struct scenario_range scenario_range_heading; /* [-360, 360] deg */
extern const struct scenario_range scenario_range_ir_noise;    /* [0, 1] */
extern const struct scenario_range scenario_range_sonar_noise; /* [0, 100] cm */
extern const struct scenario_range scenario_range_width_px;    /* [1, 4096] */
extern const struct scenario_range scenario_range_fov;        /* (0, 180) deg */
extern const struct scenario_range scenario_range_frame_rate; /* (0, 1000] Hz */
extern const struct scenario_range scenario_range_cam_range;  /* (0, 1000] m */
extern const struct scenario_range scenario_range_step;       /* (0, 0.1] s */
extern const struct scenario_range scenario_range_time_limit; /* (0, 1e7] s */
extern const struct scenario_range scenario_range_seed;       /* [0, 2^32-1] */
extern const struct scenario_range scenario_range_fault_robot; /* [0, MAX-1] */
extern const struct scenario_range scenario_range_fault_time;  /* [0, 1e7] s */
extern const struct scenario_range scenario_range_ir_channel;  /* [0, 8] */
extern const struct scenario_range scenario_range_sonar_channel; /* [0, 4] */
extern const struct scenario_range scenario_range_ir_counts;     /* [0, 4095] */
extern const struct scenario_range scenario_range_slip;          /* [0, 10] */

/* 1 when v is finite and inside r. */
int scenario_range_contains(const struct scenario_range *r, double v);

/*
 * Write "WHAT must be > LO and <= HI UNIT, not V" (or "... must be a
 * finite number" for NaN and infinities) into msg (len bytes).
 */
void scenario_range_explain(const struct scenario_range *r, double v,
			    const char *what, char *msg, size_t len);

#endif /* SIL_SCENARIO_LIMITS_H */
