/*
 * camera_test_scene.c - helpers of the camera tests.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "blob.h"
#include "camera_test_scene.h"

void test_scene_init(struct test_scene *t)
{
	memset(t, 0, sizeof(*t));
	t->s.arena_width = 10.0;
	t->s.arena_height = 10.0;
	t->s.boxes = t->boxes;
	t->s.robots = t->robots;
	t->s.home =
		(struct scene_cylinder){ 9.5, 9.5, 0.25, 0.1, 0.0, SCENE_RED };
	t->s.object = (struct scene_cylinder){ 9.5, 0.5, 0.225,
					       0.2, 0.0, SCENE_BLUE };
	test_scene_add_robot(t, 2.0, 5.0, 0.0, SCENE_GREEN);
}

size_t test_scene_add_robot(struct test_scene *t, double x, double y,
			    double yaw, enum scene_colour colour)
{
	size_t i = t->s.robot_count;

	assert_true(i < TEST_MAX_ROBOTS);
	t->robots[i] =
		(struct scene_cylinder){ x, y, 0.064, 0.07, yaw, colour };
	t->s.robot_count = i + 1;
	return i;
}

void test_scene_add_wall(struct test_scene *t, double x0, double y0, double x1,
			 double y1)
{
	struct scene_box *b;

	assert_true(t->s.box_count < TEST_MAX_BOXES);
	b = &t->boxes[t->s.box_count++];
	b->cx = (x0 + x1) / 2.0;
	b->cy = (y0 + y1) / 2.0;
	b->sx = hypot(x1 - x0, y1 - y0);
	b->sy = 0.05;
	b->height = 0.2;
	b->yaw = atan2(y1 - y0, x1 - x0);
}

struct camera_params test_params(void)
{
	return camera_params_default(TEST_WIDTH, TEST_PI / 3.0, 6.0);
}

void test_classify(const uint8_t *line, uint16_t width, char *out)
{
	static const char names[] = { 'R', 'B', 'G', 'O' };
	struct blob_params p = blob_params_default();
	uint16_t x;

	for (x = 0; x < width; x++) {
		int c = blob_classify_rgb(&p, line[3 * x], line[3 * x + 1],
					  line[3 * x + 2]);

		out[x] = c < HAL_COLOUR_COUNT ? names[c] : '.';
	}
	out[width] = '\0';
}

int test_first(const char *classes, char c)
{
	const char *p = strchr(classes, c);

	return p ? (int)(p - classes) : -1;
}

int test_last(const char *classes, char c)
{
	const char *p = strrchr(classes, c);

	return p ? (int)(p - classes) : -1;
}

int test_count(const char *classes, char c)
{
	int n = 0;

	for (; *classes; classes++)
		n += *classes == c;
	return n;
}

void test_render_classes(const struct test_scene *t, size_t robot, char *out)
{
	struct camera_params p = test_params();
	uint8_t lines[TEST_MAX_ROBOTS * TEST_WIDTH * 3];
	struct camera_rig *rig;
	char err[256];

	rig = camera_rig_create(&p, t->s.robot_count, err, sizeof(err));
	if (rig == NULL)
		fail_msg("camera_rig_create: %s", err);
	assert_int_equal(camera_rig_render(rig, &t->s, NULL, lines), 0);
	test_classify(lines + robot * TEST_WIDTH * 3, TEST_WIDTH, out);
	print_message("robot %zu sees |%s|\n", robot, out);
	camera_rig_destroy(rig);
}
