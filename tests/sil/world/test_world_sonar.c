/*
 * test_world_sonar.c - the sonar model: ranges to a wall at 1 m and 2 m,
 * the 20 cm floor, no echo beyond 4 m, the side sensors' angles.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define READS 200
#define DEG (3.14159265358979323846 / 180.0)

static struct world *make_world(struct scenario *sc)
{
	char err[256] = "";
	struct world *w = world_create(sc, err, sizeof(err));

	if (!w)
		fail_msg("world_create: %s", err);
	return w;
}

struct stats {
	double mean, sd;
	int no_echo;
};

static struct stats read_stats(struct world *w, unsigned i,
			       struct world_rng *rng)
{
	double sum = 0.0, sum2 = 0.0;
	struct stats s = { 0.0, 0.0, 0 };
	int k, n = 0;

	for (k = 0; k < READS; k++) {
		int16_t cm[HAL_SONAR_COUNT];

		world_read_sonar(w, 0, rng, cm);
		if (cm[i] == HAL_SONAR_NO_ECHO) {
			s.no_echo++;
			continue;
		}
		sum += cm[i];
		sum2 += (double)cm[i] * cm[i];
		n++;
	}
	if (n) {
		s.mean = sum / n;
		s.sd = sqrt(fmax(0.0, sum2 / n - s.mean * s.mean));
	}
	return s;
}

/* The front sonar d metres from the east wall (inner face at x = 6). */
static struct stats front_at(struct world *w, double d, struct world_rng *rng)
{
	struct world_pose p = { 6.0 - KHEPERA_RADIUS_M - d, 3.0, 0.0 };

	world_place_robot(w, 0, p);
	return read_stats(w, HAL_SONAR_FRONT, rng);
}

static void test_wall_ranges(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	struct world_rng rng;
	struct stats s;

	(void)state;
	sc->object.x = 0.5; /* out of the beams */
	sc->home.x = 0.5;
	sc->home.y = 0.5;
	sc->object.y = 5.5;
	w = make_world(sc);
	world_rng_seed(&rng, 11);
	s = front_at(w, 1.0, &rng);
	assert_int_equal(s.no_echo, 0);
	assert_true(fabs(s.mean - 100.0) < 0.5);
	assert_true(fabs(s.sd - 1.0) < 0.3);
	s = front_at(w, 2.0, &rng);
	assert_int_equal(s.no_echo, 0);
	assert_true(fabs(s.mean - 200.0) < 0.5);
	s = front_at(w, 3.5, &rng);
	assert_true(fabs(s.mean - 350.0) < 0.5);
	/* closer than 20 cm reads 20 cm */
	s = front_at(w, 0.1, &rng);
	assert_true(s.mean >= 20.0 && s.mean < 21.0);
	world_destroy(w);
	wts_free(sc);
}

static void test_side_sensors(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	struct world_rng rng;
	double gap = 1.5;

	(void)state;
	sc->sensors.sonar_noise_cm = 0.0;
	sc->object.x = 0.5;
	sc->home.x = 0.5;
	sc->home.y = 0.5;
	sc->object.y = 5.5;
	w = make_world(sc);
	world_rng_seed(&rng, 12);
	/* facing north, the east wall 1.5 m to the right */
	world_place_robot(w, 0,
			  (struct world_pose){ 6.0 - KHEPERA_RADIUS_M - gap,
					       3.0, 90.0 * DEG });
	assert_true(fabs(read_stats(w, HAL_SONAR_RIGHT_90, &rng).mean -
			 100.0 * gap) < 1.0);
	/* the -46 degree sensor: 1/cos(44 deg) farther, less the cone's
	 * nearer edge (7.5 degrees closer to the wall's normal) */
	{
		double a = 44.0 * DEG, mount = KHEPERA_RADIUS_M * cos(a);
		double along = (gap + KHEPERA_RADIUS_M - mount) /
			       cos(a - 7.5 * DEG);
		double m = read_stats(w, HAL_SONAR_FRONT_RIGHT, &rng).mean;

		assert_true(fabs(m - 100.0 * along) < 2.0);
	}
	world_destroy(w);
	wts_free(sc);
}

static void test_no_echo_in_open(void **state)
{
	struct scenario *sc = wts_new(12.0, 12.0, 1);
	struct world *w;
	struct world_rng rng;
	unsigned i;
	int k;

	(void)state;
	sc->robots.poses[0] = (struct scenario_pose){ 6.0, 6.0, 0.2, { 0, 0 } };
	w = make_world(sc);
	world_rng_seed(&rng, 13);
	for (k = 0; k < 50; k++) {
		int16_t cm[HAL_SONAR_COUNT];

		world_read_sonar(w, 0, &rng, cm);
		for (i = 0; i < HAL_SONAR_COUNT; i++)
			assert_int_equal(cm[i], HAL_SONAR_NO_ECHO);
	}
	/* a wall at 4.2 m is beyond range too */
	world_place_robot(w, 0,
			  (struct world_pose){ 12.0 - KHEPERA_RADIUS_M - 4.2,
					       6.0, 0.0 });
	assert_int_equal(read_stats(w, HAL_SONAR_FRONT, &rng).no_echo, READS);
	world_destroy(w);
	wts_free(sc);
}

static void test_sees_object(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world *w;
	struct world_rng rng;

	(void)state;
	sc->object.x = 3.0;
	sc->object.y = 3.0;
	sc->robots.poses[0] = (struct scenario_pose){
		3.0 - 0.225 - 0.8 - KHEPERA_RADIUS_M, 3.0, 0.0, { 0, 0 }
	};
	w = make_world(sc);
	world_rng_seed(&rng, 14);
	assert_true(fabs(read_stats(w, HAL_SONAR_FRONT, &rng).mean - 80.0) <
		    0.5);
	world_destroy(w);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_wall_ranges),
		cmocka_unit_test(test_side_sensors),
		cmocka_unit_test(test_no_echo_in_open),
		cmocka_unit_test(test_sees_object),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
