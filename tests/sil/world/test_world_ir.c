/*
 * test_world_ir.c - the IR model: the calibration curve, readings at known
 * distances from a wall (noisy means and spread), a sensor meeting the
 * wall at a known angle, open space at ambient, other robots seen and the
 * robot's own body never.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define READS 400
#define WALL_X 4.0 /* the east boundary wall's inner face */
#define DEG (3.14159265358979323846 / 180.0) /* one degree */

static struct world *make_world(struct scenario *sc)
{
	char err[256] = "";
	struct world *w = world_create(sc, err, sizeof(err));

	if (!w)
		fail_msg("world_create: %s", err);
	return w;
}

static void test_curve_points(void **state)
{
	static const double m[] = { 0.0,    0.018, 0.036, 0.0675,
				    0.1035, 0.153, 0.45 };
	static const double c[] = { 3983, 2645, 841, 193, 60, 23, 7 };
	double d, last = 1e9;
	size_t i;

	(void)state;
	for (i = 0; i < sizeof(m) / sizeof(m[0]); i++)
		assert_true(fabs(world_ir_curve(m[i]) - c[i]) < 1e-9);
	/* between points: geometric mean at the middle (log space) */
	assert_true(fabs(world_ir_curve(0.027) - sqrt(2645.0 * 841.0)) < 1e-6);
	assert_true(world_ir_curve(-0.01) == 3983.0);
	assert_true(world_ir_curve(0.6) == WORLD_IR_AMBIENT);
	assert_true(world_ir_curve(10.0) == WORLD_IR_AMBIENT);
	for (d = 0.0; d < 0.5; d += 0.001) {
		double v = world_ir_curve(d);

		assert_true(v <= last);
		last = v;
	}
}

static void test_angles(void **state)
{
	(void)state;
	assert_true(fabs(world_ir_angle(HAL_IR_BACK_LEFT) - 129.0 * DEG) <
		    1e-9);
	assert_true(fabs(world_ir_angle(HAL_IR_FRONT_RIGHT) + 13.0 * DEG) <
		    1e-9);
	assert_true(fabs(world_ir_angle(HAL_IR_BACK) - 180.0 * DEG) < 1e-9);
	assert_true(world_ir_angle(HAL_IR_COUNT) == 0.0);
}

struct stats {
	double mean, sd;
};

static struct stats read_stats(struct world *w, size_t robot, unsigned i,
			       struct world_rng *rng)
{
	double sum = 0.0, sum2 = 0.0;
	struct stats s;
	int k;

	for (k = 0; k < READS; k++) {
		uint16_t ir[HAL_IR_COUNT];

		world_read_ir(w, robot, rng, ir);
		sum += ir[i];
		sum2 += (double)ir[i] * ir[i];
	}
	s.mean = sum / READS;
	s.sd = sqrt(fmax(0.0, sum2 / READS - s.mean * s.mean));
	return s;
}

/* Turn the robot so sensor i looks straight at the east wall from d. */
static void face_wall(struct world *w, unsigned i, double d)
{
	struct world_pose p = { WALL_X - KHEPERA_RADIUS_M - d, 2.0,
				-world_ir_angle(i) };

	world_place_robot(w, 0, p);
}

static void test_wall_distances(void **state)
{
	static const double d[] = { 0.0,  0.005,  0.018,  0.027, 0.036,
				    0.05, 0.0675, 0.1035, 0.153, 0.3 };
	static const unsigned sensors[] = { HAL_IR_FRONT_LEFT, HAL_IR_LEFT_45,
					    HAL_IR_RIGHT_90, HAL_IR_BACK };
	struct scenario *sc = wts_new(4.0, 4.0, 1);
	struct world *w = make_world(sc);
	struct world_rng rng;
	size_t s, k;

	(void)state;
	world_rng_seed(&rng, 3);
	for (s = 0; s < sizeof(sensors) / sizeof(sensors[0]); s++) {
		for (k = 0; k < sizeof(d) / sizeof(d[0]); k++) {
			double expect = world_ir_curve(d[k]);
			struct stats st;

			face_wall(w, sensors[s], d[k]);
			st = read_stats(w, 0, sensors[s], &rng);
			/* mean on the curve within 3 % (+ a count), spread
			 * 5 % relative plus 1.5 counts of ADC noise */
			assert_true(fabs(st.mean - expect) <
				    0.03 * expect + 1.0);
			if (expect * 1.1 > HAL_IR_MAX)
				continue; /* noise clipped at the ADC's top */
			assert_true(fabs(st.sd - hypot(0.05 * expect, 1.5)) <
				    0.25 * hypot(0.05 * expect, 1.5) + 0.3);
		}
	}
	world_destroy(w);
	wts_free(sc);
}

/* The 43 degree sensor with the robot facing the wall: its beam meets the
 * wall obliquely, 1/cos(43 deg) farther than the sensor is from it. */
static void test_oblique_sensor(void **state)
{
	struct scenario *sc = wts_new(4.0, 4.0, 1);
	struct world *w = make_world(sc);
	struct world_rng rng;
	double a = world_ir_angle(HAL_IR_LEFT_45);
	double gap = 0.04; /* from the sensor's mount to the wall, along x */
	struct world_pose p = { WALL_X - KHEPERA_RADIUS_M * cos(a) - gap, 2.0,
				0.0 };
	struct stats st, other;
	double expect = world_ir_curve(gap / cos(a));

	(void)state;
	world_rng_seed(&rng, 4);
	world_place_robot(w, 0, p);
	st = read_stats(w, 0, HAL_IR_LEFT_45, &rng);
	assert_true(fabs(st.mean - expect) < 0.05 * expect + 1.0);
	/* the 77 degree sensor grazes the wall from far: barely lit; the
	 * 129 degree one faces away: ambient */
	other = read_stats(w, 0, HAL_IR_LEFT_90, &rng);
	assert_true(other.mean < 0.05 * st.mean);
	other = read_stats(w, 0, HAL_IR_BACK_LEFT, &rng);
	assert_true(fabs(other.mean - WORLD_IR_AMBIENT) < 1.0);
	/* the front pair is nearer the wall: brighter than the 43 degree */
	assert_true(read_stats(w, 0, HAL_IR_FRONT_LEFT, &rng).mean > st.mean);
	world_destroy(w);
	wts_free(sc);
}

static void test_open_space_ambient(void **state)
{
	struct scenario *sc = wts_new(4.0, 4.0, 1);
	struct world *w;
	struct world_rng rng;
	unsigned i;
	int k;

	(void)state;
	sc->robots.poses[0].x = 2.0;
	sc->robots.poses[0].y = 2.0;
	sc->robots.poses[0].yaw = 0.3;
	w = make_world(sc);
	world_rng_seed(&rng, 5);
	for (i = 0; i < HAL_IR_COUNT; i++) {
		struct stats st = read_stats(w, 0, i, &rng);

		assert_true(fabs(st.mean - WORLD_IR_AMBIENT) < 0.5);
	}
	for (k = 0; k < 100; k++) {
		uint16_t ir[HAL_IR_COUNT];

		world_read_ir(w, 0, &rng, ir);
		for (i = 0; i < HAL_IR_COUNT; i++)
			assert_true(ir[i] <= WORLD_IR_AMBIENT + 8);
	}
	world_destroy(w);
	wts_free(sc);
}

/* A neighbour touching the left side is seen; the robot's own shell,
 * which every ray starts inside, never is. */
static void test_other_robot_seen_self_never(void **state)
{
	struct scenario *sc = wts_new(4.0, 4.0, 2);
	struct world *w;
	struct world_rng rng;
	struct stats left, right;

	(void)state;
	sc->sensors.ir_noise = 0.0;
	sc->robots.poses[0] = (struct scenario_pose){ 2.0, 2.0, 0.0, { 0, 0 } };
	/* robot 1 in the direction of robot 0's 77 degree sensor, 2 cm off */
	sc->robots.poses[1].x = 2.0 +
				(2 * KHEPERA_RADIUS_M + 0.02) *
					cos(world_ir_angle(HAL_IR_LEFT_90));
	sc->robots.poses[1].y = 2.0 +
				(2 * KHEPERA_RADIUS_M + 0.02) *
					sin(world_ir_angle(HAL_IR_LEFT_90));
	w = make_world(sc);
	world_rng_seed(&rng, 6);
	left = read_stats(w, 0, HAL_IR_LEFT_90, &rng);
	right = read_stats(w, 0, HAL_IR_RIGHT_90, &rng);
	/* a round neighbour 2 cm away: brighter than the curve at 2.5 cm,
	 * darker than at 1.5 cm (the fan's side rays see it farther) */
	assert_true(left.mean > world_ir_curve(0.025));
	assert_true(left.mean < world_ir_curve(0.015));
	assert_true(fabs(right.mean - WORLD_IR_AMBIENT) < 1.0);
	/* robot 1 has robot 0 on its right, nothing on its left */
	assert_true(fabs(read_stats(w, 1, HAL_IR_LEFT_90, &rng).mean -
			 WORLD_IR_AMBIENT) < 1.0);
	world_destroy(w);
	wts_free(sc);
}

static void test_object_and_home_seen(void **state)
{
	struct scenario *sc = wts_new(4.0, 4.0, 2);
	struct world *w;
	struct world_rng rng;

	(void)state;
	sc->sensors.ir_noise = 0.0;
	sc->object.x = 2.0;
	sc->object.y = 2.0;
	sc->home.x = 1.0;
	sc->home.y = 3.0;
	/* robot 0: back to the object, 3 cm from its rim */
	sc->robots.poses[0] = (struct scenario_pose){
		2.0 - 0.225 - 0.03 - KHEPERA_RADIUS_M, 2.0, DEG * 180.0, { 0, 0 }
	};
	/* robot 1: facing Home, its front pair 5 cm from Home's rim */
	sc->robots.poses[1] = (struct scenario_pose){
		1.0, 3.0 - 0.25 - 0.05 - KHEPERA_RADIUS_M, DEG * 90.0, { 0, 0 }
	};
	w = make_world(sc);
	world_rng_seed(&rng, 8);
	assert_true(fabs(read_stats(w, 0, HAL_IR_BACK, &rng).mean -
			 world_ir_curve(0.03)) < 0.05 * world_ir_curve(0.03));
	assert_true(read_stats(w, 1, HAL_IR_FRONT_LEFT, &rng).mean >
		    0.8 * world_ir_curve(0.055));
	world_destroy(w);
	wts_free(sc);
}

static void test_bad_robot_reads_zero(void **state)
{
	struct scenario *sc = wts_new(4.0, 4.0, 1);
	struct world *w = make_world(sc);
	struct world_rng rng;
	uint16_t ir[HAL_IR_COUNT];
	unsigned i;

	(void)state;
	world_rng_seed(&rng, 9);
	for (i = 0; i < HAL_IR_COUNT; i++)
		ir[i] = 99;
	world_read_ir(w, 1, &rng, ir);
	for (i = 0; i < HAL_IR_COUNT; i++)
		assert_int_equal(ir[i], 0);
	world_destroy(w);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_curve_points),
		cmocka_unit_test(test_angles),
		cmocka_unit_test(test_wall_distances),
		cmocka_unit_test(test_oblique_sensor),
		cmocka_unit_test(test_open_space_ambient),
		cmocka_unit_test(test_other_robot_seen_self_never),
		cmocka_unit_test(test_object_and_home_seen),
		cmocka_unit_test(test_bad_robot_reads_zero),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
