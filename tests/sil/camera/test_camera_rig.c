/*
 * test_camera_rig.c - the rig as a whole: many cameras in one framebuffer
 * without bleeding into each other, determinism, want[], static changes,
 * the same lines when the work is split into parts, and bad arguments.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "camera_test_scene.h"

#define CROWD 24
#define LINE_BYTES (TEST_WIDTH * 3)

/* CROWD robots in rows, facing every way, some guides, a few walls, and
 * Home and the object in the middle. */
static void crowd(struct test_scene *t)
{
	size_t i;

	test_scene_init(t);
	t->robots[0].x = 1.0;
	t->robots[0].y = 1.0;
	for (i = 1; i < CROWD; i++)
		test_scene_add_robot(t, 1.0 + (double)(i % 6) * 1.6,
				     1.0 + (double)(i / 6) * 2.1,
				     0.37 * (double)i,
				     i % 5 == 0 ? SCENE_ORANGE : SCENE_GREEN);
	t->s.home.x = 4.2;
	t->s.home.y = 4.1;
	t->s.object.x = 6.3;
	t->s.object.y = 5.2;
	test_scene_add_wall(t, 0.0, 0.0, 10.0, 0.0);
	test_scene_add_wall(t, 10.0, 0.0, 10.0, 10.0);
	test_scene_add_wall(t, 3.0, 7.5, 8.0, 8.5);
}

static struct camera_rig *make_rig(size_t n)
{
	struct camera_params p = test_params();
	struct camera_rig *rig;
	char err[256];

	rig = camera_rig_create(&p, n, err, sizeof(err));
	if (rig == NULL)
		fail_msg("camera_rig_create: %s", err);
	return rig;
}

static void same_scene_gives_the_same_bytes(void **state)
{
	static uint8_t a[CROWD * LINE_BYTES], b[CROWD * LINE_BYTES];
	struct camera_rig *one = make_rig(CROWD), *two = make_rig(CROWD);
	struct test_scene t;
	int saturated = 0;
	size_t i;

	(void)state;
	crowd(&t);
	assert_int_equal(camera_rig_render(one, &t.s, NULL, a), 0);
	assert_int_equal(camera_rig_render(one, &t.s, NULL, b), 0);
	assert_memory_equal(a, b, sizeof(a));
	memset(b, 0, sizeof(b));
	assert_int_equal(camera_rig_render(two, &t.s, NULL, b), 0);
	assert_memory_equal(a, b, sizeof(a));
	/* ... and the crowd is not all background. */
	for (i = 0; i < CROWD; i++) {
		char cls[TEST_WIDTH + 1];

		test_classify(a + i * LINE_BYTES, TEST_WIDTH, cls);
		saturated += test_count(cls, '.') < TEST_WIDTH;
	}
	assert_true(saturated >= CROWD / 2);
	camera_rig_destroy(one);
	camera_rig_destroy(two);
}

/* A camera's line does not depend on which others share the frame. */
static void cameras_do_not_bleed_into_each_other(void **state)
{
	static uint8_t all[CROWD * LINE_BYTES], alone[CROWD * LINE_BYTES];
	struct camera_rig *rig = make_rig(CROWD);
	uint8_t want[CROWD];
	struct test_scene t;
	size_t i;

	(void)state;
	crowd(&t);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, all), 0);
	for (i = 0; i < CROWD; i++) {
		memset(want, 0, sizeof(want));
		want[i] = 1;
		assert_int_equal(camera_rig_render(rig, &t.s, want, alone), 0);
		assert_memory_equal(all + i * LINE_BYTES,
				    alone + i * LINE_BYTES, LINE_BYTES);
	}
	camera_rig_destroy(rig);
}

static void want_skips_cameras(void **state)
{
	static uint8_t all[CROWD * LINE_BYTES], some[CROWD * LINE_BYTES];
	struct camera_rig *rig = make_rig(CROWD);
	struct camera_rig_stats st;
	uint8_t want[CROWD];
	struct test_scene t;
	size_t i;

	(void)state;
	crowd(&t);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, all), 0);
	camera_rig_stats(rig, &st);
	assert_int_equal(st.cameras, CROWD);
	for (i = 0; i < CROWD; i++)
		want[i] = i % 3 == 1;
	memset(some, 0xAB, sizeof(some));
	assert_int_equal(camera_rig_render(rig, &t.s, want, some), 0);
	camera_rig_stats(rig, &st);
	assert_int_equal(st.cameras, CROWD / 3);
	for (i = 0; i < CROWD; i++) {
		if (want[i]) {
			assert_memory_equal(all + i * LINE_BYTES,
					    some + i * LINE_BYTES, LINE_BYTES);
		} else {
			size_t k;

			for (k = 0; k < LINE_BYTES; k++)
				assert_int_equal(some[i * LINE_BYTES + k],
						 0xAB);
		}
	}
	memset(want, 0, sizeof(want));
	assert_int_equal(camera_rig_render(rig, &t.s, want, some), 0);
	camera_rig_stats(rig, &st);
	assert_int_equal(st.cameras, 0);
	camera_rig_destroy(rig);
}

static void changed_walls_are_seen(void **state)
{
	struct camera_rig *rig = make_rig(1);
	uint8_t line[LINE_BYTES], grey[3];
	struct test_scene t;
	char cls[TEST_WIDTH + 1];

	(void)state;
	test_scene_init(&t);
	t.s.object.x = 4.0;
	t.s.object.y = 5.0;
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, line), 0);
	test_classify(line, TEST_WIDTH, cls);
	assert_true(test_count(cls, 'B') > 10);
	/* A wall put up between: the same rig must see it. */
	test_scene_add_wall(&t, 3.0, 3.0, 3.0, 7.0);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, line), 0);
	test_classify(line, TEST_WIDTH, cls);
	assert_int_equal(test_count(cls, 'B'), 0);
	camera_colour_rgb(SCENE_GREY, grey);
	assert_memory_equal(line + 3 * (TEST_WIDTH / 2), grey, 3);
	/* Moved aside, in place: seen again. */
	t.boxes[0].cy = 1.0;
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, line), 0);
	test_classify(line, TEST_WIDTH, cls);
	assert_true(test_count(cls, 'B') > 10);
	camera_rig_destroy(rig);
}

static void fewer_robots_than_cameras_is_fine(void **state)
{
	struct camera_rig *rig = make_rig(4);
	uint8_t lines[4 * LINE_BYTES];
	struct test_scene t;
	char cls[TEST_WIDTH + 1];

	(void)state;
	test_scene_init(&t);
	t.s.object.x = 3.0;
	t.s.object.y = 5.0;
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, lines), 0);
	test_classify(lines, TEST_WIDTH, cls);
	assert_true(test_count(cls, 'B') > 20);
	camera_rig_destroy(rig);
}

/* A robot whose pose went NaN (a physics fault) sees nothing and hides
 * nothing; the others render as before. */
static void a_lost_robot_breaks_nothing(void **state)
{
	struct camera_rig *rig = make_rig(3);
	uint8_t lines[3 * LINE_BYTES], bg[3];
	struct test_scene t;
	char cls[TEST_WIDTH + 1];
	int x;

	(void)state;
	test_scene_init(&t);
	t.s.object.x = 3.0;
	t.s.object.y = 5.0;
	test_scene_add_robot(&t, NAN, NAN, NAN, SCENE_GREEN);
	test_scene_add_robot(&t, 2.5, 5.0, 0.0, SCENE_ORANGE);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, lines), 0);
	test_classify(lines, TEST_WIDTH, cls);
	assert_true(test_count(cls, 'O') > 10);
	assert_true(test_count(cls, 'B') > 4);
	camera_background_rgb(bg);
	for (x = 0; x < TEST_WIDTH; x++)
		assert_memory_equal(lines + LINE_BYTES + 3 * x, bg, 3);
	camera_rig_destroy(rig);
}

static void bad_arguments_fail(void **state)
{
	struct camera_params p = test_params();
	uint8_t lines[2 * LINE_BYTES];
	struct camera_rig *rig;
	struct test_scene t;
	char err[256];

	(void)state;
	err[0] = '\0';
	p.width_px = 0;
	assert_null(camera_rig_create(&p, 2, err, sizeof(err)));
	assert_true(strlen(err) > 0);
	p = test_params();
	p.range_m = -1.0;
	assert_null(camera_rig_create(&p, 2, err, sizeof(err)));
	p = test_params();
	assert_null(camera_rig_create(&p, 0, err, sizeof(err)));
	assert_null(camera_rig_create(NULL, 2, err, sizeof(err)));

	rig = make_rig(1);
	test_scene_init(&t);
	test_scene_add_robot(&t, 3.0, 3.0, 0.0, SCENE_GREEN);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, lines), -1);
	t.s.robot_count = 1;
	assert_int_equal(camera_rig_render(rig, NULL, NULL, lines), -1);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, NULL), -1);
	assert_int_equal(camera_rig_render(NULL, &t.s, NULL, lines), -1);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, lines), 0);
	camera_rig_destroy(rig);
	camera_rig_destroy(NULL);
}

/* Runs the parts in reverse, as threads might finish. */
static void run_backwards(void *ctx, unsigned parts, camera_part_fn *fn,
			  void *arg)
{
	unsigned *calls = ctx;

	while (parts-- > 0) {
		fn(arg, parts);
		++*calls;
	}
}

static void parts_give_the_same_lines(void **state)
{
	static uint8_t one[CROWD * LINE_BYTES], split[CROWD * LINE_BYTES];
	struct camera_rig *rig;
	struct test_scene t;
	uint8_t want[CROWD];
	unsigned parts, calls = 0;
	size_t i;
	char classes[TEST_WIDTH + 1];
	int seen = 0;

	(void)state;
	crowd(&t);
	for (i = 0; i < CROWD; i++)
		want[i] = i % 7 != 3; /* some cameras skipped */
	rig = make_rig(CROWD);
	assert_int_equal(camera_rig_render(rig, &t.s, want, one), 0);
	for (i = 0; i < CROWD; i++) {
		test_classify(one + i * LINE_BYTES, TEST_WIDTH, classes);
		seen += TEST_WIDTH - test_count(classes, '.');
	}
	assert_true(seen > 100); /* the crowd sees itself */
	for (parts = 1; parts <= 7; parts++) {
		/* both zero where a camera was skipped */
		memset(split, 0, sizeof(split));
		assert_int_equal(camera_rig_render_parts(rig, &t.s, want, split,
							 parts, run_backwards,
							 &calls),
				 0);
		assert_memory_equal(one, split, sizeof(one));
	}
	/* parts 2..7 went through the runner, twice each (geometry, band) */
	assert_int_equal(calls, 2 * (2 + 3 + 4 + 5 + 6 + 7));
	assert_int_equal(camera_rig_render_parts(rig, &t.s, want, split, 0,
						 NULL, NULL),
			 -1);
	assert_int_equal(camera_rig_render_parts(rig, &t.s, want, split,
						 CAMERA_MAX_PARTS + 1, NULL,
						 NULL),
			 -1);
	camera_rig_destroy(rig);
}

/*
 * A rig given a warm context (made and drawn with once at 128 pixels,
 * as sil_run --serve does before it forks) draws a crowd's lines exactly
 * as a rig with a new context: the framebuffer it gets is larger, and
 * the state is set again.
 */
static void a_warm_context_draws_what_a_new_one_draws(void **state)
{
	static uint8_t a[CROWD * LINE_BYTES], b[CROWD * LINE_BYTES];
	struct camera_params p = test_params();
	struct camera_rig *fresh = make_rig(CROWD), *warmed;
	struct camera_gl *warm;
	struct test_scene t;
	char err[256];

	(void)state;
	warm = camera_context_warm(err, sizeof(err));
	if (warm == NULL)
		fail_msg("camera_context_warm: %s", err);
	warmed = camera_rig_create_warm(&p, CROWD, warm, err, sizeof(err));
	if (warmed == NULL)
		fail_msg("camera_rig_create_warm: %s", err);
	crowd(&t);
	assert_int_equal(camera_rig_render(fresh, &t.s, NULL, a), 0);
	memset(b, 0, sizeof(b));
	assert_int_equal(camera_rig_render(warmed, &t.s, NULL, b), 0);
	assert_memory_equal(a, b, sizeof(a));
	camera_rig_destroy(warmed);
	camera_rig_destroy(fresh);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(same_scene_gives_the_same_bytes),
		cmocka_unit_test(cameras_do_not_bleed_into_each_other),
		cmocka_unit_test(want_skips_cameras),
		cmocka_unit_test(changed_walls_are_seen),
		cmocka_unit_test(fewer_robots_than_cameras_is_fine),
		cmocka_unit_test(a_lost_robot_breaks_nothing),
		cmocka_unit_test(parts_give_the_same_lines),
		cmocka_unit_test(bad_arguments_fail),
		cmocka_unit_test(a_warm_context_draws_what_a_new_one_draws),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
