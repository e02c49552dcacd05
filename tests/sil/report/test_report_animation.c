/*
 * test_report_animation.c - run.gif: read back with giflib, one frame per
 * scene added, the snapshot's size, looping, nothing written without a
 * frame, errors on a frame of another size.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "report/animation.h"
#include "report_test_util.h"

static struct scene_cylinder test_robots[] = {
	{ 2.0, 1.0, 0.064, 0.07, 0, SCENE_GREEN },
	{ 1.5, 2.0, 0.064, 0.07, 1.5, SCENE_ORANGE },
};

static struct scene test_scene(void)
{
	struct scene s = {
		.arena_width = 4,
		.arena_height = 4,
		.home = { 0.5, 0.5, 0.25, 0.1, 0, SCENE_RED },
		.object = { 3.0, 2.5, 0.225, 0.2, 0, SCENE_BLUE },
		.robots = test_robots,
		.robot_count = 2,
		.time_s = 0,
	};

	return s;
}

static void test_frames(void **state)
{
	const char *dir = scratch_dir("frames");
	struct report_animation *a;
	struct scene s = test_scene();
	char err[256] = "";
	GifFileType *gif;
	int code = 0, loops = 0, i;

	(void)state;
	a = report_animation_open(dir, err, sizeof(err));
	assert_non_null(a);
	for (i = 0; i < 3; i++) {
		s.time_s = 10.0 * i;
		test_robots[0].x = 2.0 + 0.2 * i;
		assert_int_equal(report_animation_add(a, &s, err, sizeof(err)),
				 0);
	}
	test_robots[0].x = 2.0;
	assert_int_equal(report_animation_commit(a, err, sizeof(err)), 0);
	assert_string_equal(err, "");
	assert_int_equal(count_entries(dir), 1);

	gif = DGifOpenFileName(path_in(dir, "run.gif"), &code);
	assert_non_null(gif);
	assert_int_equal(DGifSlurp(gif), GIF_OK);
	assert_int_equal(gif->ImageCount, 3);
	assert_int_equal(gif->SWidth, 800); /* as the snapshot of this arena */
	assert_true(gif->SHeight > 800);    /* and its legend strip */
	/* The first frame says to loop: NETSCAPE2.0, then 1, 0, 0. */
	for (i = 0; i < gif->SavedImages[0].ExtensionBlockCount; i++) {
		ExtensionBlock *e = &gif->SavedImages[0].ExtensionBlocks[i];

		if (e->Function == APPLICATION_EXT_FUNC_CODE &&
		    e->ByteCount == 11 &&
		    memcmp(e->Bytes, "NETSCAPE2.0", 11) == 0)
			loops = 1;
	}
	if (!loops) {
		/* giflib keeps the screen's extensions apart. */
		for (i = 0; i < gif->ExtensionBlockCount; i++)
			if (gif->ExtensionBlocks[i].ByteCount == 11 &&
			    memcmp(gif->ExtensionBlocks[i].Bytes, "NETSCAPE2.0",
				   11) == 0)
				loops = 1;
	}
	assert_true(loops);
	/* Frames differ: the robot moved and the clock went on. */
	assert_true(memcmp(gif->SavedImages[0].RasterBits,
			   gif->SavedImages[1].RasterBits,
			   (size_t)gif->SWidth * (size_t)gif->SHeight) != 0);
	DGifCloseFile(gif, &code);
}

static void test_no_frame_no_file(void **state)
{
	const char *dir = scratch_dir("empty");
	struct report_animation *a;
	char err[256] = "";

	(void)state;
	a = report_animation_open(dir, err, sizeof(err));
	assert_non_null(a);
	assert_int_equal(report_animation_commit(a, err, sizeof(err)), 0);
	assert_int_equal(count_entries(dir), 0);
	assert_int_equal(report_animation_commit(NULL, err, sizeof(err)), 0);
	report_animation_discard(NULL);
}

static void test_errors(void **state)
{
	const char *dir = scratch_dir("errors");
	struct report_animation *a;
	struct scene s = test_scene();
	char err[256] = "";

	(void)state;
	assert_null(report_animation_open(path_in(dir, "absent"), err,
					  sizeof(err)));
	assert_non_null(strstr(err, "No such file or directory"));
	a = report_animation_open(dir, err, sizeof(err));
	assert_non_null(a);
	assert_int_equal(report_animation_add(a, &s, err, sizeof(err)), 0);
	s.arena_width = 8; /* another size of frame */
	assert_int_equal(report_animation_add(a, &s, err, sizeof(err)), -1);
	assert_non_null(strstr(err, "not 800x"));
	s.arena_width = 0;
	assert_int_equal(report_animation_add(a, &s, err, sizeof(err)), -1);
	assert_int_equal(report_animation_add(a, NULL, err, sizeof(err)), -1);
	report_animation_discard(a);
	assert_int_equal(count_entries(dir), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_frames),
		cmocka_unit_test(test_no_frame_no_file),
		cmocka_unit_test(test_errors),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
