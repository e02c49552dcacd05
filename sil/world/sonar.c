/*
 * sonar.c - the five ultrasonic rangers: a narrow cone of three rays, the
 * first echo wins (docs/physics.md).
 */
#include <math.h>

#include "world_internal.h"

#define WORLD_SONAR_SPREAD_RAD (7.5 * WORLD_PI / 180.0)

/* HAL order (hal.h): left first. */
static const double sonar_angle_deg[HAL_SONAR_COUNT] = { 90.0, 46.0, 0.0, -46.0,
							 -90.0 };

double world_sonar_angle(unsigned i)
{
	if (i >= HAL_SONAR_COUNT)
		return 0.0;
	return sonar_angle_deg[i] * WORLD_PI / 180.0;
}

void world_sonar_init(struct world *w)
{
	unsigned i;

	for (i = 0; i < HAL_SONAR_COUNT; i++)
		world_fan_init(&w->sonar_fans[i], world_sonar_angle(i),
			       WORLD_SONAR_SPREAD_RAD);
}

void world_sonar_cast(struct world *w, const struct world_rays *rays,
		      size_t robot, struct world_rng *rng,
		      int16_t out_cm[HAL_SONAR_COUNT])
{
	unsigned i;

	for (i = 0; i < HAL_SONAR_COUNT; i++) {
		double d[3], nearest, cm, noise;

		out_cm[i] = HAL_SONAR_NO_ECHO;
		world_sensor_fan(rays, &w->robots[robot], &w->sonar_fans[i],
				 WORLD_SONAR_HEIGHT_M, WORLD_SONAR_MAX_M, d);
		nearest = fmin(d[0], fmin(d[1], d[2]));
		noise = world_rng_gaussian(rng); /* drawn even without echo */
		if (nearest > WORLD_SONAR_MAX_M)
			continue;
		cm = 100.0 * fmax(nearest, WORLD_SONAR_MIN_M) +
		     w->sc->sensors.sonar_noise_cm * noise;
		cm = fmin(fmax(cm, 100.0 * WORLD_SONAR_MIN_M),
			  100.0 * WORLD_SONAR_MAX_M);
		out_cm[i] = (int16_t)lround(cm);
	}
}

void world_read_sonar(struct world *w, size_t robot, struct world_rng *rng,
		      int16_t out_cm[HAL_SONAR_COUNT])
{
	struct world_rays rays;
	unsigned i;

	for (i = 0; i < HAL_SONAR_COUNT; i++)
		out_cm[i] = HAL_SONAR_NO_ECHO;
	if (!w || robot >= w->robot_count)
		return;
	world_gather_near(w, &w->robots[robot], WORLD_SONAR_REACH_M);
	rays.ray = w->ray;
	rays.near = w->near;
	rays.count = w->near_count;
	world_sonar_cast(w, &rays, robot, rng, out_cm);
}
