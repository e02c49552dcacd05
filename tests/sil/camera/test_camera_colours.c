/*
 * test_camera_colours.c - each kind of thing ahead is seen in its colour:
 * the object blue, Home red, robots green or orange, walls not at all.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "camera_test_scene.h"

/* A run of c that is contiguous, at least min_width wide and centred
 * within tolerance of the image's middle (31.5). */
static void assert_centred_run(const char *classes, char c, int min_width,
			       double tolerance)
{
	int first = test_first(classes, c), last = test_last(classes, c);

	assert_true(first >= 0);
	assert_int_equal(test_count(classes, c), last - first + 1);
	assert_true(last - first + 1 >= min_width);
	assert_true(fabs((first + last) / 2.0 - 31.5) <= tolerance);
}

static void object_ahead_is_a_wide_centred_blue_run(void **state)
{
	struct test_scene t;
	char cls[TEST_WIDTH + 1];

	(void)state;
	test_scene_init(&t);
	t.s.object.x = 3.0; /* 1 m ahead: 2 asin(0.225) = 26 deg, 28 px */
	t.s.object.y = 5.0;
	test_render_classes(&t, 0, cls);
	assert_centred_run(cls, 'B', 24, 1.0);
	assert_true(test_last(cls, 'B') - test_first(cls, 'B') + 1 <= 31);
	assert_int_equal(test_count(cls, 'B'),
			 test_count(cls, 'B') + test_count(cls, 'R') +
				 test_count(cls, 'G') + test_count(cls, 'O'));
}

static void home_ahead_is_red(void **state)
{
	struct test_scene t;
	char cls[TEST_WIDTH + 1];

	(void)state;
	test_scene_init(&t);
	t.s.home.x = 3.0; /* 1 m ahead: 2 asin(0.25) = 29 deg, 31 px */
	t.s.home.y = 5.0;
	test_render_classes(&t, 0, cls);
	assert_centred_run(cls, 'R', 27, 1.0);
	assert_int_equal(test_count(cls, 'B'), 0);
}

static void robot_ahead_is_green_then_orange_as_a_guide(void **state)
{
	struct test_scene t;
	char cls[TEST_WIDTH + 1];
	size_t other;

	(void)state;
	test_scene_init(&t);
	other = test_scene_add_robot(&t, 2.5, 5.0, TEST_PI, SCENE_GREEN);
	test_render_classes(&t, 0, cls);
	/* 0.5 m: 2 asin(0.064 / 0.5) = 14.7 deg, 16 px */
	assert_centred_run(cls, 'G', 13, 1.0);
	assert_int_equal(test_count(cls, 'O'), 0);

	t.robots[other].colour = SCENE_ORANGE;
	test_render_classes(&t, 0, cls);
	assert_centred_run(cls, 'O', 13, 1.0);
	assert_int_equal(test_count(cls, 'G'), 0);
}

/* The band sees a shell from close by out to the range. */
static void robots_are_seen_from_close_to_far(void **state)
{
	static const double distance[] = { 0.15, 0.3, 1.0, 2.0, 3.5, 5.5 };
	size_t k;

	(void)state;
	for (k = 0; k < sizeof(distance) / sizeof(distance[0]); k++) {
		struct test_scene t;
		char cls[TEST_WIDTH + 1];
		double d = distance[k];
		/* Pixels are even in the tangent of the bearing. */
		double px = tan(asin(0.064 / d)) / tan(TEST_PI / 6.0) *
			    TEST_WIDTH;

		test_scene_init(&t);
		test_scene_add_robot(&t, 2.0 + d, 5.0, 0.0, SCENE_GREEN);
		test_render_classes(&t, 0, cls);
		assert_true(test_count(cls, 'G') >= (int)floor(px) - 1);
		assert_true(test_count(cls, 'G') <= (int)ceil(px) + 1);
		assert_true(fabs((test_first(cls, 'G') + test_last(cls, 'G')) /
					 2.0 -
				 31.5) <= 1.0);
	}
}

static void a_wall_ahead_gives_only_grey(void **state)
{
	struct test_scene t;
	uint8_t lines[TEST_WIDTH * 3], grey[3];
	struct camera_params p = test_params();
	struct camera_rig *rig;
	char err[256], cls[TEST_WIDTH + 1];
	int x;

	(void)state;
	test_scene_init(&t);
	test_scene_add_wall(&t, 3.0, 3.0, 3.0, 7.0);
	rig = camera_rig_create(&p, 1, err, sizeof(err));
	assert_non_null(rig);
	assert_int_equal(camera_rig_render(rig, &t.s, NULL, lines), 0);
	test_classify(lines, TEST_WIDTH, cls);
	assert_int_equal(test_count(cls, '.'), TEST_WIDTH);
	/* Each column shows the wall in its middle row, not the floor. */
	camera_colour_rgb(SCENE_GREY, grey);
	for (x = 0; x < TEST_WIDTH; x++)
		assert_memory_equal(lines + 3 * x, grey, 3);
	camera_rig_destroy(rig);
}

static void palette_matches_the_segmentation(void **state)
{
	static const struct {
		enum scene_colour scene;
		char seen;
	} want[] = {
		{ SCENE_RED, 'R' },   { SCENE_BLUE, 'B' },
		{ SCENE_GREEN, 'G' }, { SCENE_ORANGE, 'O' },
		{ SCENE_GREY, '.' },
	};
	uint8_t rgb[3];
	char cls[2];
	size_t k;

	(void)state;
	for (k = 0; k < sizeof(want) / sizeof(want[0]); k++) {
		camera_colour_rgb(want[k].scene, rgb);
		test_classify(rgb, 1, cls);
		assert_int_equal(cls[0], want[k].seen);
	}
	camera_background_rgb(rgb);
	test_classify(rgb, 1, cls);
	assert_int_equal(cls[0], '.');
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(object_ahead_is_a_wide_centred_blue_run),
		cmocka_unit_test(home_ahead_is_red),
		cmocka_unit_test(robot_ahead_is_green_then_orange_as_a_guide),
		cmocka_unit_test(robots_are_seen_from_close_to_far),
		cmocka_unit_test(a_wall_ahead_gives_only_grey),
		cmocka_unit_test(palette_matches_the_segmentation),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
