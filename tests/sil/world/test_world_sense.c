/*
 * test_world_sense.c - world_sensing_read(), the readings of many robots
 * from several threads: the same numbers, bit for bit, as world_read_ir()
 * then world_read_sonar(), in crowds, against rotated walls, Home and the
 * object, and the range to a wall stated here.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <string.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define ROBOTS 60
#define THREADS 3

static struct world *make_world(struct scenario *sc)
{
	char err[256] = "";
	struct world *w = world_create(sc, err, sizeof(err));

	if (!w)
		fail_msg("world_create: %s", err);
	return w;
}

/* Every robot read both ways with equal noise sources: equal numbers and
 * equal draws. Returns how many sonar echoes there were (the test must see
 * things for the comparison to mean anything). */
static int compare_all(struct world *w, struct world_sensing *s,
		       struct world_rng *noise)
{
	size_t i, n = world_robot_count(w);
	int echoes = 0;

	world_sensing_update(s);
	for (i = 0; i < n; i++) {
		struct world_rng a = noise[i], b = noise[i];
		uint16_t ir_a[HAL_IR_COUNT], ir_b[HAL_IR_COUNT];
		int16_t cm_a[HAL_SONAR_COUNT], cm_b[HAL_SONAR_COUNT];
		unsigned k;

		world_read_ir(w, i, &a, ir_a);
		world_read_sonar(w, i, &a, cm_a);
		world_sensing_read(s, (unsigned)(i % THREADS), i, &b, ir_b,
				   cm_b);
		assert_memory_equal(ir_a, ir_b, sizeof(ir_a));
		assert_memory_equal(cm_a, cm_b, sizeof(cm_a));
		assert_true(a.state == b.state);
		for (k = 0; k < HAL_SONAR_COUNT; k++)
			echoes += cm_a[k] != HAL_SONAR_NO_ECHO;
		noise[i] = a;
	}
	return echoes;
}

static void test_crowd_matches_ode_queries(void **state)
{
	struct scenario *sc = wts_new(9.0, 7.0, ROBOTS);
	struct world_rng noise[ROBOTS], place;
	struct world_sensing *s;
	struct world *w;
	size_t i;
	int round, echoes = 0;

	(void)state;
	wts_add_wall(sc, 2.0, 2.0, 5.0, 4.5); /* rotated */
	wts_add_wall(sc, 6.0, 1.0, 6.0, 5.0); /* upright */
	wts_add_wall(sc, 7.0, 6.0, 8.5, 6.2);
	w = make_world(sc);
	s = world_sensing_create(w, THREADS);
	assert_non_null(s);
	world_rng_seed(&place, 7);
	for (i = 0; i < ROBOTS; i++)
		world_rng_seed(&noise[i], 100 + i);
	for (round = 0; round < 8; round++) {
		for (i = 0; i < ROBOTS; i++) {
			/* crowded into one corner half the time, so bodies
			 * touch, overlap and hide each other */
			double span = round % 2 ? 9.0 : 2.5;
			struct world_pose p = {
				0.1 + (span - 0.2) * world_rng_uniform(&place),
				0.1 + (fmin(span, 7.0) - 0.2) *
						world_rng_uniform(&place),
				6.2 * world_rng_uniform(&place) - 3.1
			};

			world_place_robot(w, i, p);
		}
		echoes += compare_all(w, s, noise);
		/* and after the physics has moved them apart */
		world_step(w, 0.01);
		echoes += compare_all(w, s, noise);
	}
	assert_true(echoes > 100);
	world_sensing_destroy(s);
	world_destroy(w);
	wts_free(sc);
}

static void test_front_sonar_range_to_wall(void **state)
{
	struct scenario *sc = wts_new(6.0, 6.0, 1);
	struct world_sensing *s;
	struct world_rng rng;
	struct world *w;
	/* 1.5 m from the rim to the east wall's inner face at x = 6 */
	struct world_pose p = { 6.0 - KHEPERA_RADIUS_M - 1.5, 3.0, 0.0 };
	uint16_t ir[HAL_IR_COUNT];
	int16_t cm[HAL_SONAR_COUNT];

	(void)state;
	sc->sensors.sonar_noise_cm = 0.0;
	sc->object.x = 0.5;
	sc->object.y = 5.5;
	sc->home.x = 0.5;
	sc->home.y = 0.5;
	w = make_world(sc);
	s = world_sensing_create(w, 1);
	assert_non_null(s);
	world_place_robot(w, 0, p);
	world_sensing_update(s);
	world_rng_seed(&rng, 1);
	world_sensing_read(s, 0, 0, &rng, ir, cm);
	assert_int_equal(cm[HAL_SONAR_FRONT], 150);
	/* a bad robot index reads as world_read_sonar() does: no echo */
	world_sensing_read(s, 0, 5, &rng, ir, cm);
	assert_int_equal(cm[HAL_SONAR_FRONT], HAL_SONAR_NO_ECHO);
	assert_int_equal(ir[0], 0);
	world_sensing_destroy(s);
	world_destroy(w);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_crowd_matches_ode_queries),
		cmocka_unit_test(test_front_sonar_range_to_wall),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
