/*
 * camera_test_scene.h - small scenes for the camera tests, built in code,
 * and a readable picture of a rendered line.
 */
#ifndef CAMERA_TEST_SCENE_H
#define CAMERA_TEST_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "camera/camera.h"

#define TEST_PI 3.14159265358979323846
#define TEST_WIDTH 64
#define TEST_MAX_ROBOTS 32
#define TEST_MAX_BOXES 8

struct test_scene {
	struct scene s;
	struct scene_cylinder robots[TEST_MAX_ROBOTS];
	struct scene_box boxes[TEST_MAX_BOXES];
};

/*
 * A 10 m x 10 m arena without walls; robot 0 at (2, 5) facing +x; Home and
 * the object parked in far corners, out of its 6 m range.
 */
void test_scene_init(struct test_scene *t);

/* Add a robot (Khepera III size) and return its index. */
size_t test_scene_add_robot(struct test_scene *t, double x, double y,
			    double yaw, enum scene_colour colour);

/* Add a wall from (x0, y0) to (x1, y1), 0.05 m thick, 0.2 m high. */
void test_scene_add_wall(struct test_scene *t, double x0, double y0, double x1,
			 double y1);

/* The defaults of the scenario: 64 px, 60 deg, 6 m. */
struct camera_params test_params(void);

/*
 * Classify each pixel of a line with the segmentation's own classifier:
 * 'R' red, 'B' blue, 'G' green, 'O' orange, '.' background. out gets
 * width + 1 chars.
 */
void test_classify(const uint8_t *line, uint16_t width, char *out);

/* First and last index of c in the classified line; -1 when absent. */
int test_first(const char *classes, char c);
int test_last(const char *classes, char c);

/* Number of pixels of class c. */
int test_count(const char *classes, char c);

/* Render every camera of t with a fresh rig, classify robot's line. */
void test_render_classes(const struct test_scene *t, size_t robot, char *out);

#endif /* CAMERA_TEST_SCENE_H */
