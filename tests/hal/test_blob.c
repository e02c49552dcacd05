/*
 * test_blob.c - the line camera's colour segmentation, shared by every HAL.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "blob.h"

#define W 64

static uint8_t line[W * 3];
static struct hal_camera_frame frame;
static struct blob_params params;

static const uint8_t red[3] = { 220, 30, 30 };
static const uint8_t blue[3] = { 30, 40, 220 };
static const uint8_t green[3] = { 30, 200, 40 };
static const uint8_t orange[3] = { 240, 140, 20 };
static const uint8_t grey[3] = { 128, 128, 128 };

static int setup(void **state)
{
	int x;

	(void)state;
	params = blob_params_default();
	for (x = 0; x < W; x++)
		memcpy(line + 3 * x, grey, 3);
	memset(&frame, 0xa5, sizeof(frame));
	return 0;
}

static void paint(int first, int last, const uint8_t rgb[3])
{
	int x;

	for (x = first; x <= last; x++)
		memcpy(line + 3 * x, rgb, 3);
}

static void segment(void)
{
	assert_int_equal(blob_segment_line(&params, line, W, &frame), 0);
}

static void classifies_the_four_colours(void **state)
{
	(void)state;
	assert_int_equal(blob_classify_rgb(&params, 220, 30, 30),
			 HAL_COLOUR_RED);
	assert_int_equal(blob_classify_rgb(&params, 30, 40, 220),
			 HAL_COLOUR_BLUE);
	assert_int_equal(blob_classify_rgb(&params, 30, 200, 40),
			 HAL_COLOUR_GREEN);
	assert_int_equal(blob_classify_rgb(&params, 240, 140, 20),
			 HAL_COLOUR_ORANGE);
	/* Grey, black, white and dark colours are background. */
	assert_int_equal(blob_classify_rgb(&params, 128, 128, 128),
			 HAL_COLOUR_COUNT);
	assert_int_equal(blob_classify_rgb(&params, 0, 0, 0), HAL_COLOUR_COUNT);
	assert_int_equal(blob_classify_rgb(&params, 255, 255, 255),
			 HAL_COLOUR_COUNT);
	assert_int_equal(blob_classify_rgb(&params, 40, 0, 0),
			 HAL_COLOUR_COUNT);
	/* Magenta-ish red (hue > 330) is still red; yellow is nothing. */
	assert_int_equal(blob_classify_rgb(&params, 230, 20, 60),
			 HAL_COLOUR_RED);
	assert_int_equal(blob_classify_rgb(&params, 230, 230, 20),
			 HAL_COLOUR_COUNT);
}

static void one_blob_per_colour_with_span_and_centroid(void **state)
{
	(void)state;
	paint(10, 19, blue);
	paint(30, 33, red);
	paint(40, 42, green);
	paint(50, 51, orange);
	segment();
	assert_int_equal(frame.width_px, W);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].first_px, 10);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].last_px, 19);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].width_px, 10);
	assert_true(frame.blobs[HAL_COLOUR_BLUE][0].centroid_px == 14.5f);
	assert_int_equal(frame.blob_count[HAL_COLOUR_RED], 1);
	assert_int_equal(frame.blob_count[HAL_COLOUR_GREEN], 1);
	assert_int_equal(frame.blob_count[HAL_COLOUR_ORANGE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_ORANGE][0].first_px, 50);
}

static void partial_blobs_at_the_edges(void **state)
{
	(void)state;
	paint(0, 5, blue);
	paint(W - 4, W - 1, red);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].first_px, 0);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].last_px, 5);
	assert_int_equal(frame.blob_count[HAL_COLOUR_RED], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_RED][0].last_px, W - 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_RED][0].width_px, 4);
}

static void whole_line_one_colour(void **state)
{
	(void)state;
	paint(0, W - 1, blue);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].width_px, W);
}

static void single_pixel_noise_is_ignored(void **state)
{
	(void)state;
	paint(7, 7, red);
	paint(20, 20, green);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_RED], 0);
	assert_int_equal(frame.blob_count[HAL_COLOUR_GREEN], 0);
}

static void one_pixel_gap_does_not_split_a_blob(void **state)
{
	(void)state;
	paint(10, 30, blue);
	paint(20, 20, grey);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].width_px, 21);
	/* Two pixels of gap do. */
	paint(21, 21, grey);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 2);
}

static void robot_in_front_of_object_splits_it(void **state)
{
	(void)state;
	paint(10, 40, blue);
	paint(22, 27, green);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 2);
	assert_int_equal(frame.blob_count[HAL_COLOUR_GREEN], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_GREEN][0].first_px, 22);
}

static void keeps_the_widest_blobs_in_order(void **state)
{
	int i;

	(void)state;
	/* Ten green blobs 6 px apart, 2 px wide but the 4th and 8th 4 px. */
	for (i = 0; i < 10; i++)
		paint(i * 6, i * 6 + 1 + (i % 4 == 3 ? 2 : 0), green);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_GREEN],
			 HAL_CAMERA_MAX_BLOBS);
	for (i = 1; i < HAL_CAMERA_MAX_BLOBS; i++)
		assert_true(frame.blobs[HAL_COLOUR_GREEN][i].first_px >
			    frame.blobs[HAL_COLOUR_GREEN][i - 1].first_px);
	/* Both 4-px blobs survived. */
	{
		int wide = 0;

		for (i = 0; i < HAL_CAMERA_MAX_BLOBS; i++)
			wide += frame.blobs[HAL_COLOUR_GREEN][i].width_px == 4;
		assert_int_equal(wide, 2);
	}
}

static void empty_frame_has_no_blobs(void **state)
{
	int c;

	(void)state;
	assert_int_equal(blob_segment_line(&params, NULL, 0, &frame), 0);
	assert_int_equal(frame.width_px, 0);
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		assert_int_equal(frame.blob_count[c], 0);
	/* A grey line has none either. */
	segment();
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		assert_int_equal(frame.blob_count[c], 0);
}

static void bad_arguments_are_refused(void **state)
{
	(void)state;
	assert_int_equal(blob_segment_line(&params, NULL, W, &frame), -1);
	assert_int_equal(frame.width_px, 0);
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 0);
	assert_int_equal(blob_segment_line(NULL, line, W, &frame), -1);
	assert_int_equal(blob_segment_line(&params, line, W, NULL), -1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(classifies_the_four_colours, setup),
		cmocka_unit_test_setup(one_blob_per_colour_with_span_and_centroid,
				       setup),
		cmocka_unit_test_setup(partial_blobs_at_the_edges, setup),
		cmocka_unit_test_setup(whole_line_one_colour, setup),
		cmocka_unit_test_setup(single_pixel_noise_is_ignored, setup),
		cmocka_unit_test_setup(one_pixel_gap_does_not_split_a_blob,
				       setup),
		cmocka_unit_test_setup(robot_in_front_of_object_splits_it,
				       setup),
		cmocka_unit_test_setup(keeps_the_widest_blobs_in_order, setup),
		cmocka_unit_test_setup(empty_frame_has_no_blobs, setup),
		cmocka_unit_test_setup(bad_arguments_are_refused, setup),
	};

	return cmocka_run_group_tests_name("blob segmentation", tests, NULL,
					   NULL);
}
