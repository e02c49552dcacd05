/*
 * test_perception.c - what the camera's blobs mean to the controller.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "fake_hal.h"
#include "perception.h"

static struct hal h;
static struct fw_params p;
static struct percept pc;
static const int16_t no_echo[HAL_SONAR_COUNT] = { -1, -1, -1, -1, -1 };

static int setup(void **state)
{
	(void)state;
	fake_hal_init(&h);
	p = fw_params_default();
	return 0;
}

static void sense(void)
{
	percept_update(&pc, &p, h.ir, no_echo, &h.frame, 0.0);
}

static void object_cut_by_robots_counts_whole(void **state)
{
	(void)state;
	/* Object from 10 to 100, two robots in front of it. */
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 10, 39);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 50, 69);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 80, 100);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 40, 49);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 70, 79);
	sense();
	assert_true(pc.object.visible);
	assert_int_equal(pc.object.first_px, 10);
	assert_int_equal(pc.object.last_px, 100);
	assert_true(fabsf(pc.object.width_frac - 91.0f / 128.0f) < 1e-6f);
	assert_true(pc.object_reached ==
		    (pc.object.width_frac >= p.object_reached_frac));
	/* The span's centre (55) is left of the image's (63.5): positive. */
	assert_true(pc.object.bearing_rad > 0.0f);
}

static void distance_follows_apparent_width(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_RED, 0.0f, 0.5f, 3.0f);
	sense();
	assert_true(pc.home.visible && pc.goal_is_home);
	assert_true(fabsf(pc.home.distance_m - 3.0f) < 0.3f);
	assert_true(fabsf(pc.home.bearing_rad) < 0.02f);
}

/* The nearest robot is the widest green blob, with its own bearing and
 * distance: a robot 0.5 m off, 0.3 rad right, before one 2 m off ahead. */
static void nearest_robot_is_the_widest(void **state)
{
	(void)state;
	sense();
	assert_false(pc.robot.visible);
	assert_false(pc.robot_seen);
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, -0.3f, 0.128f, 0.5f);
	sense();
	assert_true(pc.robot.visible && pc.robot_seen);
	assert_true(fabsf(pc.robot.distance_m - 0.5f) < 0.1f);
	assert_true(fabsf(pc.robot.bearing_rad + 0.3f) < 0.03f);
}

static void goal_is_home_before_any_guide(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 1.0f);
	sense();
	assert_true(pc.goal.visible && !pc.goal_is_home);
	assert_true(pc.goal.bearing_rad > 0.2f);
	fake_hal_add_target(&h, HAL_COLOUR_RED, -0.3f, 0.5f, 5.0f);
	sense();
	assert_true(pc.goal.visible && pc.goal_is_home);
	assert_true(pc.goal.bearing_rad < -0.2f);
}

static void nearest_guide_is_the_widest(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.3f, 0.128f, 3.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.3f, 0.128f, 1.0f);
	sense();
	assert_true(pc.guide.bearing_rad < 0.0f);
	assert_true(pc.guide.distance_m < 1.5f);
}

/* guide_at_object_m (0.6 m here): a guide beside the object (2 m off,
 * 27 px wide, the guide's blob touching its right edge) and no farther
 * than 2.6 m is no goal; off (0, the default) it is the nearest guide. */
static void a_guide_at_the_object_is_no_goal(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 2.2f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.35f, 0.128f, 5.0f);
	sense();
	assert_true(pc.guide.visible && pc.guide.distance_m < 3.0f);
	/* Off, even one beside the object and nearer than it is a goal. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 1.8f);
	sense();
	assert_true(pc.goal.visible && pc.goal.distance_m < 2.0f);
	fake_hal_clear_blobs(&h);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 2.2f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, 0.35f, 0.128f, 5.0f);
	p.guide_at_object_m = 0.6f;
	sense();
	assert_true(pc.goal.visible && pc.goal.distance_m > 4.0f);
	assert_true(pc.goal.bearing_rad > 0.0f);
	/* Alone, it leaves no guide in view. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 2.2f);
	sense();
	assert_false(pc.guide.visible);
	assert_false(pc.goal.visible);
	/* Farther than the object plus 0.6 m it stands beyond: a goal. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 2.0f);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 3.0f);
	sense();
	assert_true(pc.goal.visible && pc.goal.distance_m > 2.6f);
	/* Without the object in view there is nothing to stand at, even for
	 * a near guide at the image's left edge, where an unseen object's
	 * empty span would be. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_target(&h, HAL_COLOUR_ORANGE, -0.14f, 0.128f, 2.2f);
	sense();
	assert_true(pc.goal.visible);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 0, 40); /* about 0.4 m */
	sense();
	assert_true(pc.goal.visible && pc.goal.distance_m < 0.6f);
}

static void sonar_sides_and_nearest(void **state)
{
	const int16_t sonar[HAL_SONAR_COUNT] = { 120, 80, 30, -1, 200 };

	(void)state;
	percept_update(&pc, &p, h.ir, sonar, &h.frame, 0.0);
	assert_true(fabsf(pc.sonar_front_m - 0.30f) < 1e-6f);
	assert_true(fabsf(pc.sonar_left_m - 1.20f) < 1e-6f);
	assert_true(fabsf(pc.sonar_right_m - 2.00f) < 1e-6f);
	assert_true(fabsf(pc.sonar_front_left_m - 0.80f) < 1e-6f);
	assert_true(pc.sonar_front_right_m < 0.0f);
	/* The front one is not a side. */
	assert_true(fabsf(pc.sonar_side_min_m - 0.80f) < 1e-6f);
	percept_update(&pc, &p, h.ir, no_echo, &h.frame, 0.0);
	assert_true(pc.sonar_side_min_m < 0.0f);
}

/* docs/firmware.md "Crowds, resting and repair": the robots counted in
 * front of the object are green blobs over its span that look nearer;
 * one over the image's centre is the robot a pusher drives into. */
static void robots_before_the_object(void **state)
{
	(void)state;
	/* The object 0.75 m ahead spans about px 35..92. */
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	/* In front of it, off centre. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.2f, 0.128f, 0.45f);
	/* Over its span but farther: behind it. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, -0.2f, 0.128f, 1.5f);
	/* Near, but well beside the object. */
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.48f, 0.128f, 0.45f);
	sense();
	assert_int_equal(pc.robots_before_object, 1);
	assert_false(pc.robot_ahead);

	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.4f);
	sense();
	assert_int_equal(pc.robots_before_object, 2);
	assert_true(pc.robot_ahead);

	/* No object in view: nothing is in front of it. */
	fake_hal_init(&h);
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.4f);
	sense();
	assert_int_equal(pc.robots_before_object, 0);
	assert_false(pc.robot_ahead);
}

/* A robot is ahead when its blob covers the image's centre, its edges
 * included: in an 11 px frame the centre is px 5, so a blob starting or
 * ending there is ahead, one starting at px 6 is not. */
static void robot_ahead_includes_the_centre_pixel(void **state)
{
	(void)state;
	p.robot_diameter_m = 0.01f; /* every robot looks nearer */
	h.frame.width_px = 11;
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 0, 10);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 6, 8);
	sense();
	assert_int_equal(pc.robots_before_object, 1);
	assert_false(pc.robot_ahead);
	h.frame.blob_count[HAL_COLOUR_GREEN] = 0;
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 5, 7);
	sense();
	assert_true(pc.robot_ahead);
	h.frame.blob_count[HAL_COLOUR_GREEN] = 0;
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 3, 5);
	sense();
	assert_true(pc.robot_ahead);
}

/* Only the first blob_count blobs of a colour are blobs: a stale green
 * entry past the count, right in front of Home and of the object, is
 * neither a robot in the line of sight nor one before the object. */
static void blobs_past_the_count_are_not_seen(void **state)
{
	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_RED, 0.0f, 0.5f, 3.0f);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	fake_hal_add_target(&h, HAL_COLOUR_GREEN, 0.0f, 0.128f, 0.4f);
	sense();
	assert_true(pc.robot_in_line_of_sight);
	assert_int_equal(pc.robots_before_object, 1);
	h.frame.blob_count[HAL_COLOUR_GREEN] = 0; /* the entry stays */
	sense();
	assert_false(pc.robot_in_line_of_sight);
	assert_int_equal(pc.robots_before_object, 0);
	assert_false(pc.robot_ahead);
}

/* A frame may count more blobs of a colour than it holds (the widest
 * HAL_CAMERA_MAX_BLOBS are kept): eight green ones far off to the side
 * and a count of nine read the eight only, not the row after them (the
 * orange one, in front of Home and of the object). */
static void only_the_blobs_held_are_read(void **state)
{
	int i;

	(void)state;
	fake_hal_add_target(&h, HAL_COLOUR_RED, 0.0f, 0.5f, 3.0f);
	fake_hal_add_target(&h, HAL_COLOUR_BLUE, 0.0f, 0.45f, 0.75f);
	for (i = 0; i < HAL_CAMERA_MAX_BLOBS; i++)
		fake_hal_add_blob(&h, HAL_COLOUR_GREEN, (uint16_t)(2 * i),
				  (uint16_t)(2 * i));
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 52, 77); /* as near as 0.6 m */
	h.frame.blob_count[HAL_COLOUR_GREEN] = HAL_CAMERA_MAX_BLOBS + 1;
	sense();
	assert_false(pc.robot_in_line_of_sight);
	assert_int_equal(pc.robots_before_object, 0);
}

/* A robot must look nearer than the object to stand before it: as far
 * exactly (here a robot as wide as the object, 20 px, over its span) is
 * not before it; one pixel wider is. */
static void a_robot_as_far_as_the_object_is_not_before_it(void **state)
{
	(void)state;
	p.robot_diameter_m = p.object_diameter_m;
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 50, 69);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 55, 74);
	sense();
	assert_int_equal(pc.robots_before_object, 0);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 50, 69);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 55, 75);
	sense();
	assert_int_equal(pc.robots_before_object, 1);
}

/* IR counts at or below ir_floor (30) are nothing; 4095 (and beyond) is
 * full activation; in between the log scale puts sqrt(30 x 4095) = 350
 * counts about half way. */
static void ir_activation_scale(void **state)
{
	uint16_t ir[HAL_IR_COUNT] = { 30, 31, 350, 4095, 7, 0, 7, 7, 7 };

	(void)state;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_true(pc.ir[0] == 0.0f);
	assert_true(pc.ir[1] > 0.0f && pc.ir[1] < 0.01f);
	assert_true(pc.ir[2] > 0.49f && pc.ir[2] < 0.51f);
	assert_true(pc.ir[3] == 1.0f);
	assert_true(pc.ir[5] == 0.0f);
	/* A floor of 0 is taken as 1 count. */
	p.ir_floor = 0;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_true(pc.ir[5] == 0.0f);
	assert_true(pc.ir[0] > 0.39f && pc.ir[0] < 0.42f);
	assert_true(pc.ir[3] == 1.0f);
}

/* Front contact: either front IR at or above ir_contact (2000). */
static void front_contact_edges(void **state)
{
	uint16_t ir[HAL_IR_COUNT] = { 7, 7, 7, 1999, 7, 7, 7, 7, 7 };

	(void)state;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_false(pc.front_contact);
	ir[HAL_IR_FRONT_LEFT] = 2000;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_true(pc.front_contact);
	ir[HAL_IR_FRONT_LEFT] = 7;
	ir[HAL_IR_FRONT_RIGHT] = 2000;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_true(pc.front_contact);
	/* The side sensors are not the front. */
	ir[HAL_IR_FRONT_RIGHT] = 7;
	ir[HAL_IR_LEFT_45] = 4000;
	ir[HAL_IR_RIGHT_45] = 4000;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_false(pc.front_contact);
}

/* Back contact: any of the three back IRs at or above ir_contact (2000);
 * the front ones are not the back. */
static void back_contact_edges(void **state)
{
	uint16_t ir[HAL_IR_COUNT] = { 7, 7, 7, 4000, 4000, 7, 7, 7, 1999 };
	int back[] = { HAL_IR_BACK_LEFT, HAL_IR_BACK, HAL_IR_BACK_RIGHT };
	unsigned i;

	(void)state;
	percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
	assert_false(pc.back_contact);
	for (i = 0; i < sizeof(back) / sizeof(back[0]); i++) {
		ir[HAL_IR_BACK] = 7;
		ir[back[i]] = 2000;
		percept_update(&pc, &p, ir, no_echo, NULL, 0.0);
		assert_true(pc.back_contact);
		ir[back[i]] = 7;
	}
}

/* The object is reached at object_reached_frac (0.8) of the view: 8 of
 * 10 pixels is, 7 is not. */
static void object_reached_edge(void **state)
{
	(void)state;
	h.frame.width_px = 10;
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 1, 8);
	sense();
	assert_true(pc.object.width_frac == 0.8f);
	assert_true(pc.object_reached);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 1, 7);
	sense();
	assert_true(pc.object.visible);
	assert_false(pc.object_reached);
	/* A red blob that wide is not the object. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 0, 9);
	sense();
	assert_false(pc.object_reached);
	assert_false(pc.object.visible);
}

/* Home is every red blob's span too; its bearing and width. */
static void home_counts_whole(void **state)
{
	(void)state;
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 20, 29);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 40, 49);
	sense();
	assert_int_equal(pc.home.first_px, 20);
	assert_int_equal(pc.home.last_px, 49);
	assert_true(pc.home.width_frac == 30.0f / 128.0f);
	/* Centre 34.5, image centre 63.5: 29 px of 60/128 deg left. */
	assert_true(fabsf(pc.home.bearing_rad - 29.0f * 1.04719755f / 128.0f) <
		    1e-5f);
	assert_true(pc.goal_is_home);
	assert_int_equal(pc.goal.first_px, 20);
	/* Listed right to left, the span is the same. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 40, 49);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 20, 29);
	sense();
	assert_int_equal(pc.home.first_px, 20);
	assert_int_equal(pc.home.last_px, 49);
}

/* Of two equally wide orange blobs the first listed is the guide; a wider
 * later one wins. */
static void guide_is_the_first_widest(void **state)
{
	(void)state;
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 10, 13);
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 100, 103);
	sense();
	assert_int_equal(pc.guide.first_px, 10);
	assert_false(pc.goal_is_home);
	assert_int_equal(pc.goal.first_px, 10);
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 60, 64);
	sense();
	assert_int_equal(pc.guide.first_px, 60);
	h.frame.blob_count[HAL_COLOUR_ORANGE] = 200;
	sense();
	assert_int_equal(pc.guide.first_px, 60);
}

/* Something filling nearly half a turn of view is touching: distance 0. */
static void huge_apparent_width_is_touching(void **state)
{
	(void)state;
	h.frame.fov_rad = 3.0f; /* the whole line: half of it 1.5 rad */
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 0, 127);
	sense();
	assert_true(pc.object.distance_m == 0.0f);
	h.frame.fov_rad = 2.9f;
	sense();
	assert_true(pc.object.distance_m > 0.0f);
}

/* The field of view must be in (0, 6.3) rad and the line wider than 0. */
static void unusable_frames_see_nothing(void **state)
{
	static const float bad_fov[] = { 0.0f, -1.0f, 6.3f, 7.0f };
	size_t i;

	(void)state;
	fake_hal_add_blob(&h, HAL_COLOUR_BLUE, 10, 20);
	for (i = 0; i < sizeof(bad_fov) / sizeof(bad_fov[0]); i++) {
		h.frame.fov_rad = bad_fov[i];
		sense();
		assert_false(pc.image_valid);
		assert_false(pc.object.visible);
	}
	h.frame.fov_rad = 6.2f;
	sense();
	assert_true(pc.image_valid && pc.object.visible);
	percept_update(&pc, &p, h.ir, no_echo, NULL, 0.0);
	assert_false(pc.image_valid);
}

/* In the line of sight: a green blob over the goal's span, widened by
 * los_margin_px (2) on each side, and nearer than the goal: a gap of one
 * pixel between them is within the margin, two are not. */
static void line_of_sight_margin(void **state)
{
	(void)state;
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 50, 59);   /* about 5 m */
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 41, 48); /* 1 px gap */
	sense();
	assert_true(pc.robot_seen);
	assert_true(pc.robot_in_line_of_sight);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 50, 59);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 40, 47); /* 2 px gap */
	sense();
	assert_true(pc.robot_seen);
	assert_false(pc.robot_in_line_of_sight);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 50, 59);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 61, 68); /* 1 px gap */
	sense();
	assert_true(pc.robot_in_line_of_sight);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 50, 59);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 62, 69); /* 2 px gap */
	sense();
	assert_false(pc.robot_in_line_of_sight);
	/* Over the goal but farther (a narrow blob): behind it. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_RED, 40, 79);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 55, 56);
	sense();
	assert_false(pc.robot_in_line_of_sight);
	/* A robot as wide as the guide it stands beside is as far as the
	 * guide: beside it, not in front of it. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 60, 63);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 56, 59);
	sense();
	assert_false(pc.goal_is_home);
	assert_false(pc.robot_in_line_of_sight);
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 60, 63);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 55, 59);
	sense();
	assert_true(pc.robot_in_line_of_sight);
	/* No goal, no line of sight. */
	fake_hal_clear_blobs(&h);
	fake_hal_add_blob(&h, HAL_COLOUR_GREEN, 55, 70);
	sense();
	assert_true(pc.robot_seen);
	assert_false(pc.robot_in_line_of_sight);
	/* The thesis's rule: any robot seen with the goal. */
	p.abandon_on_any_robot = 1;
	fake_hal_add_blob(&h, HAL_COLOUR_ORANGE, 100, 103);
	sense();
	assert_true(pc.robot_in_line_of_sight);
}

/* A failed sonar reads as no echo (< 0); 0 cm is a range. */
static void sonar_zero_is_a_range(void **state)
{
	const int16_t sonar[HAL_SONAR_COUNT] = { 0, 50, -1, -1, -1 };

	(void)state;
	percept_update(&pc, &p, h.ir, sonar, &h.frame, 0.0);
	assert_true(pc.sonar_left_m == 0.0f);
	assert_true(pc.sonar_side_min_m == 0.0f);
	assert_true(pc.sonar_front_m < 0.0f);
	assert_true(pc.sonar_right_m < 0.0f);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(object_cut_by_robots_counts_whole, setup),
		cmocka_unit_test_setup(distance_follows_apparent_width, setup),
		cmocka_unit_test_setup(goal_is_home_before_any_guide, setup),
		cmocka_unit_test_setup(a_guide_at_the_object_is_no_goal, setup),
		cmocka_unit_test_setup(nearest_guide_is_the_widest, setup),
		cmocka_unit_test_setup(sonar_sides_and_nearest, setup),
		cmocka_unit_test_setup(robots_before_the_object, setup),
		cmocka_unit_test_setup(robot_ahead_includes_the_centre_pixel,
				       setup),
		cmocka_unit_test_setup(nearest_robot_is_the_widest, setup),
		cmocka_unit_test_setup(blobs_past_the_count_are_not_seen, setup),
		cmocka_unit_test_setup(only_the_blobs_held_are_read, setup),
		cmocka_unit_test_setup(
			a_robot_as_far_as_the_object_is_not_before_it, setup),
		cmocka_unit_test_setup(ir_activation_scale, setup),
		cmocka_unit_test_setup(front_contact_edges, setup),
		cmocka_unit_test_setup(back_contact_edges, setup),
		cmocka_unit_test_setup(object_reached_edge, setup),
		cmocka_unit_test_setup(home_counts_whole, setup),
		cmocka_unit_test_setup(guide_is_the_first_widest, setup),
		cmocka_unit_test_setup(huge_apparent_width_is_touching, setup),
		cmocka_unit_test_setup(unusable_frames_see_nothing, setup),
		cmocka_unit_test_setup(line_of_sight_margin, setup),
		cmocka_unit_test_setup(sonar_zero_is_a_range, setup),
	};

	return cmocka_run_group_tests_name("perception", tests, NULL, NULL);
}
