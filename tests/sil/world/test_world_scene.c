/*
 * test_world_scene.c - the picture the cameras draw: every wall and block
 * (boundary included) as a box, Home red, the object blue, robots green or
 * orange with their headings.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdlib.h>

#include <cmocka.h>

#include "world/world.h"
#include "world_test_scenario.h"

static void test_scene_contents(void **state)
{
	struct scenario *sc = wts_new(8.0, 6.0, 2);
	const struct scene *s;
	struct world *w;
	char err[256];
	size_t i, hit_wall = 0, hit_block = 0;

	(void)state;
	wts_add_wall(sc, 1.0, 1.0, 4.0, 5.0);
	sc->blocks = calloc(1, sizeof(*sc->blocks));
	assert_non_null(sc->blocks);
	sc->block_count = 1;
	sc->blocks[0].x0 = 6.0;
	sc->blocks[0].y0 = 3.0;
	sc->blocks[0].x1 = 8.0;
	sc->blocks[0].y1 = 6.0;
	sc->blocks[0].height = 0.3;
	sc->robots.poses[0] = (struct scenario_pose){ 2.0, 4.0, 0.5, { 0, 0 } };
	sc->robots.poses[1] =
		(struct scenario_pose){ 5.0, 1.0, -2.0, { 0, 0 } };
	sc->home.x = 0.6;
	sc->home.y = 5.0;
	w = world_create(sc, err, sizeof(err));
	assert_non_null(w);

	s = world_scene(w);
	assert_true(s->arena_width == 8.0 && s->arena_height == 6.0);
	assert_int_equal(s->box_count, 4 + 1 + 1);
	for (i = 0; i < s->box_count; i++) {
		const struct scene_box *b = &s->boxes[i];

		if (fabs(b->cx - 2.5) < 1e-9 && fabs(b->cy - 3.0) < 1e-9) {
			assert_true(fabs(b->sx - 5.0) < 1e-9);
			assert_true(fabs(b->sy - 0.05) < 1e-9);
			assert_true(fabs(b->yaw - atan2(4.0, 3.0)) < 1e-9);
			assert_true(fabs(b->height - 0.2) < 1e-9);
			hit_wall++;
		}
		if (fabs(b->cx - 7.0) < 1e-9 && fabs(b->cy - 4.5) < 1e-9) {
			assert_true(b->sx == 2.0 && b->sy == 3.0);
			assert_true(b->height == 0.3);
			hit_block++;
		}
	}
	assert_int_equal(hit_wall, 1);
	assert_int_equal(hit_block, 1);

	assert_int_equal(s->home.colour, SCENE_RED);
	assert_true(s->home.x == 0.6 && s->home.radius == 0.25);
	assert_int_equal(s->object.colour, SCENE_BLUE);
	assert_true(fabs(s->object.x - 7.5) < 1e-9);
	assert_true(s->object.radius == 0.225 && s->object.height == 0.2);
	assert_int_equal(s->robot_count, 2);
	assert_true(fabs(s->robots[0].x - 2.0) < 1e-9);
	assert_true(fabs(s->robots[0].yaw - 0.5) < 1e-9);
	assert_true(fabs(s->robots[1].yaw + 2.0) < 1e-9);
	assert_true(s->robots[0].radius == KHEPERA_RADIUS_M);
	assert_int_equal(s->robots[0].colour, SCENE_GREEN);
	assert_int_equal(s->robots[1].colour, SCENE_GREEN);

	world_set_shell(w, 1, HAL_SHELL_ORANGE);
	s = world_scene(w);
	assert_int_equal(s->robots[0].colour, SCENE_GREEN);
	assert_int_equal(s->robots[1].colour, SCENE_ORANGE);

	/* the moving parts follow the physics */
	world_set_wheels(w, 0, 1000, 1000);
	world_step(w, 0.01);
	world_step(w, 0.01);
	s = world_scene(w);
	assert_true(s->robots[0].x > 2.0);
	assert_true(fabs(s->time_s - 0.02) < 1e-12);
	assert_true(s->robots[0].x == world_robot_pose(w, 0).x);

	world_destroy(w);
	wts_free(sc);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_scene_contents),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
