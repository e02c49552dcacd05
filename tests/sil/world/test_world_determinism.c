/*
 * test_world_determinism.c - two worlds built from the same scenario and
 * fed the same commands stay identical bit for bit, even when stepped in
 * turn in one process (ODE's solver shares one global generator); a
 * different command makes them part.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <string.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

#define ROBOTS 8
#define STEPS 1500

/* Eight robots crowding round the object: plenty of contacts. */
static struct scenario *crowd(void)
{
	struct scenario *sc = wts_new(3.0, 3.0, ROBOTS);
	size_t i;

	sc->object.x = 1.5;
	sc->object.y = 1.5;
	sc->home.x = 0.4;
	sc->home.y = 2.6;
	for (i = 0; i < ROBOTS; i++) {
		double a = 2.0 * 3.14159265358979323846 * (double)i / ROBOTS;

		sc->robots.poses[i].x = 1.5 + 0.45 * cos(a);
		sc->robots.poses[i].y = 1.5 + 0.45 * sin(a);
		sc->robots.poses[i].yaw = a + 3.0; /* roughly inwards */
	}
	return sc;
}

static void command(struct world *w, struct world_rng *rng, int16_t bias)
{
	size_t i;

	for (i = 0; i < ROBOTS; i++) {
		/* half the ring shoves harder, so the object gives way */
		double push = i < ROBOTS / 2 ? 500.0 : 0.0;
		int16_t l = (int16_t)(600.0 * world_rng_uniform(rng) - 200.0 +
				      push);
		int16_t r = (int16_t)(600.0 * world_rng_uniform(rng) - 200.0 +
				      push);

		world_set_wheels(w, i, (int16_t)(l + bias), r);
	}
}

static int same_state(struct world *a, struct world *b)
{
	struct world_pose pa, pb;
	size_t i;

	for (i = 0; i < ROBOTS; i++) {
		pa = world_robot_pose(a, i);
		pb = world_robot_pose(b, i);
		if (memcmp(&pa, &pb, sizeof(pa)))
			return 0;
	}
	pa = world_object_pose(a);
	pb = world_object_pose(b);
	return memcmp(&pa, &pb, sizeof(pa)) == 0;
}

static void test_identical_bit_for_bit(void **state)
{
	struct scenario *sc = crowd();
	struct world *a = wts_make_world(sc), *b = wts_make_world(sc);
	struct world_rng ca, cb, na, nb;
	struct world_pose start = world_object_pose(a);
	int s;

	(void)state;
	world_rng_seed(&ca, 99);
	world_rng_seed(&cb, 99);
	world_rng_seed(&na, 5);
	world_rng_seed(&nb, 5);
	for (s = 0; s < STEPS; s++) {
		if (s % 25 == 0) {
			command(a, &ca, 0);
			command(b, &cb, 0);
		}
		world_step(a, 0.01);
		world_step(b, 0.01);
		if (s % 100 == 0) {
			uint16_t ia[HAL_IR_COUNT], ib[HAL_IR_COUNT];
			int16_t sa[HAL_SONAR_COUNT], sb[HAL_SONAR_COUNT];

			world_read_ir(a, (size_t)(s % ROBOTS), &na, ia);
			world_read_ir(b, (size_t)(s % ROBOTS), &nb, ib);
			world_read_sonar(a, (size_t)(s % ROBOTS), &na, sa);
			world_read_sonar(b, (size_t)(s % ROBOTS), &nb, sb);
			assert_memory_equal(ia, ib, sizeof(ia));
			assert_memory_equal(sa, sb, sizeof(sa));
		}
	}
	assert_true(same_state(a, b));
	assert_true(world_time(a) == world_time(b));
	/* the crowd did push the object: the test saw contacts */
	assert_true(hypot(world_object_pose(a).x - start.x,
			  world_object_pose(a).y - start.y) > 0.01);
	world_destroy(a);
	world_destroy(b);
	wts_free(sc);
}

static void test_different_commands_part(void **state)
{
	struct scenario *sc = crowd();
	struct world *a = wts_make_world(sc), *b = wts_make_world(sc);
	struct world_rng ca, cb;
	int s;

	(void)state;
	world_rng_seed(&ca, 99);
	world_rng_seed(&cb, 99);
	for (s = 0; s < 300; s++) {
		if (s % 25 == 0) {
			command(a, &ca, 0);
			command(b, &cb, s == 100 ? 1 : 0);
		}
		world_step(a, 0.01);
		world_step(b, 0.01);
	}
	assert_false(same_state(a, b));
	world_destroy(a);
	world_destroy(b);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_identical_bit_for_bit),
		cmocka_unit_test(test_different_commands_part),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
