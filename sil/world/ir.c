/*
 * ir.c - the nine IR proximity sensors: geometry, the real robot's
 * calibration curve and the ADC's noise (docs/physics.md).
 */
#include <math.h>
#include <string.h>

#include "world_internal.h"

#define WORLD_IR_SPREAD_RAD (5.0 * WORLD_PI / 180.0) /* the fan's half-width */
#define WORLD_IR_ADC_NOISE 1.5 /* counts, s.d., on top of the relative noise */

/* HAL order (hal.h): back-left first, back last. */
static const double ir_angle_deg[HAL_IR_COUNT] = {
	129.0, 77.0, 43.0, 13.0, -13.0, -43.0, -77.0, -129.0, 180.0
};

/* Measured on a Khepera III facing a white wall (distance in m, counts). */
static const double curve_m[] = {
	0.0, 0.018, 0.036, 0.0675, 0.1035, 0.153, 0.45
};
static const double curve_counts[] = { 3983.0, 2645.0, 841.0,           193.0,
				       60.0,   23.0,   WORLD_IR_AMBIENT };

#define CURVE_POINTS (sizeof(curve_m) / sizeof(curve_m[0]))

double world_ir_curve(double distance_m)
{
	size_t i;

	if (!(distance_m > 0.0))
		return curve_counts[0];
	for (i = 1; i < CURVE_POINTS; i++) {
		if (distance_m < curve_m[i]) {
			double t = (distance_m - curve_m[i - 1]) /
				   (curve_m[i] - curve_m[i - 1]);

			/* linear in log(counts) between the measured points */
			return curve_counts[i - 1] *
			       pow(curve_counts[i] / curve_counts[i - 1], t);
		}
	}
	return WORLD_IR_AMBIENT;
}

double world_ir_angle(unsigned i)
{
	if (i >= HAL_IR_COUNT)
		return 0.0;
	return ir_angle_deg[i] * WORLD_PI / 180.0;
}

void world_ir_init(struct world *w)
{
	unsigned i;

	for (i = 0; i < HAL_IR_COUNT; i++)
		world_fan_init(&w->ir_fans[i], world_ir_angle(i),
			       WORLD_IR_SPREAD_RAD);
}

static uint16_t to_counts(double counts)
{
	if (!(counts > 0.0))
		return 0;
	if (counts > HAL_IR_MAX)
		return HAL_IR_MAX;
	return (uint16_t)lround(counts);
}

void world_ir_cast(struct world *w, const struct world_rays *rays, size_t robot,
		   struct world_rng *rng, uint16_t out[HAL_IR_COUNT])
{
	double noise = w->sc->sensors.ir_noise;
	unsigned i;

	for (i = 0; i < HAL_IR_COUNT; i++) {
		double d[3], counts, relative, additive;

		world_sensor_fan(rays, &w->robots[robot], &w->ir_fans[i],
				 WORLD_IR_HEIGHT_M, WORLD_IR_RANGE_M, d);
		/* the beam is brightest on its axis */
		counts = 0.25 * world_ir_curve(d[0]) +
			 0.5 * world_ir_curve(d[1]) +
			 0.25 * world_ir_curve(d[2]);
		relative = world_rng_gaussian(rng);
		additive = world_rng_gaussian(rng);
		counts = counts * (1.0 + noise * relative) +
			 WORLD_IR_ADC_NOISE * additive;
		out[i] = to_counts(counts);
	}
}

void world_read_ir(struct world *w, size_t robot, struct world_rng *rng,
		   uint16_t out[HAL_IR_COUNT])
{
	struct world_rays rays;

	if (!w || robot >= w->robot_count) {
		memset(out, 0, HAL_IR_COUNT * sizeof(out[0]));
		return;
	}
	world_gather_near(w, &w->robots[robot], WORLD_IR_REACH_M);
	rays.ray = w->ray;
	rays.near = w->near;
	rays.count = w->near_count;
	world_ir_cast(w, &rays, robot, rng, out);
}
