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

/*
 * Each hue band (blob.h: red below 15 or from 330 degrees, orange 15..45,
 * green 75..165, blue 190..260), at its first and last whole degree and
 * one degree outside. The hue is computed in integers, truncated toward
 * zero: with r = 255, b = 0, hue = 60 g / 255, so g = 63 is 14 degrees
 * and g = 64 is 15; the other rows are worked out the same way.
 */
static void hue_bands_hold_at_their_edges(void **state)
{
	static const struct {
		uint8_t r, g, b;
		int hue;
		int colour;
	} px[] = {
		{ 255, 0, 0, 0, HAL_COLOUR_RED },
		{ 255, 63, 0, 14, HAL_COLOUR_RED },
		{ 255, 64, 0, 15, HAL_COLOUR_ORANGE },
		{ 255, 191, 0, 44, HAL_COLOUR_ORANGE },
		{ 255, 192, 0, 45, HAL_COLOUR_COUNT },
		{ 196, 255, 0, 74, HAL_COLOUR_COUNT },
		{ 195, 255, 0, 75, HAL_COLOUR_GREEN },
		{ 0, 255, 191, 164, HAL_COLOUR_GREEN },
		{ 0, 255, 192, 165, HAL_COLOUR_COUNT },
		{ 0, 217, 255, 189, HAL_COLOUR_COUNT },
		{ 0, 216, 255, 190, HAL_COLOUR_BLUE },
		{ 84, 0, 255, 259, HAL_COLOUR_BLUE },
		{ 85, 0, 255, 260, HAL_COLOUR_COUNT },
		{ 255, 0, 132, 329, HAL_COLOUR_COUNT },
		{ 255, 0, 131, 330, HAL_COLOUR_RED },
		{ 255, 0, 5, 359, HAL_COLOUR_RED },
	};
	size_t i;

	(void)state;
	for (i = 0; i < sizeof(px) / sizeof(px[0]); i++) {
		int c = blob_classify_rgb(&params, px[i].r, px[i].g, px[i].b);

		if (c != px[i].colour)
			fail_msg("rgb %u %u %u (hue %d): colour %d, expected %d",
				 px[i].r, px[i].g, px[i].b, px[i].hue, c,
				 px[i].colour);
	}
}

/* Dark (value below min_value 60) or grey (saturation below
 * min_saturation 90) pixels are background; at the limits they count. */
static void value_and_saturation_limits(void **state)
{
	(void)state;
	assert_int_equal(blob_classify_rgb(&params, 60, 0, 0), HAL_COLOUR_RED);
	assert_int_equal(blob_classify_rgb(&params, 59, 0, 0),
			 HAL_COLOUR_COUNT);
	/* delta 90 of 255: saturation exactly 90. */
	assert_int_equal(blob_classify_rgb(&params, 255, 165, 165),
			 HAL_COLOUR_RED);
	assert_int_equal(blob_classify_rgb(&params, 255, 166, 166),
			 HAL_COLOUR_COUNT);
	assert_int_equal(blob_classify_rgb(&params, 0, 0, 0), HAL_COLOUR_COUNT);
	params.min_value = 0;
	params.min_saturation = 0;
	assert_int_equal(blob_classify_rgb(&params, 0, 0, 0), HAL_COLOUR_COUNT);
	assert_int_equal(blob_classify_rgb(&params, 9, 9, 9), HAL_COLOUR_COUNT);
}

/* Runs of min_width_px (2) count, shorter ones are noise; gaps of
 * max_gap_px (1) are bridged, wider ones split. */
static void width_and_gap_limits(void **state)
{
	(void)state;
	paint(10, 11, blue);
	paint(20, 20, red);
	paint(30, 33, green);
	paint(36, 39, green);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][0].width_px, 2);
	assert_int_equal(frame.blob_count[HAL_COLOUR_RED], 0);
	assert_int_equal(frame.blob_count[HAL_COLOUR_GREEN], 2);
	assert_int_equal(frame.blobs[HAL_COLOUR_GREEN][0].last_px, 33);
	assert_int_equal(frame.blobs[HAL_COLOUR_GREEN][1].first_px, 36);
	/* The centroid is the mean of the blob's own pixels, not the gap. */
	setup(NULL);
	paint(10, 12, orange);
	paint(14, 20, orange);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_ORANGE], 1);
	assert_int_equal(frame.blobs[HAL_COLOUR_ORANGE][0].first_px, 10);
	assert_int_equal(frame.blobs[HAL_COLOUR_ORANGE][0].last_px, 20);
	assert_true(
		frame.blobs[HAL_COLOUR_ORANGE][0].centroid_px ==
		(10.0f + 11 + 12 + 14 + 15 + 16 + 17 + 18 + 19 + 20) / 10.0f);
}

/* When more blobs than HAL_CAMERA_MAX_BLOBS (8) come, a new one replaces
 * the narrowest only if wider: of nine equal ones, the first eight stay. */
/* The frame is overwritten whole: blobs past the counts are zero. */
static void unused_blobs_are_zero(void **state)
{
	int c, i;

	(void)state;
	paint(10, 14, red);
	segment();
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		for (i = frame.blob_count[c]; i < HAL_CAMERA_MAX_BLOBS; i++) {
			assert_int_equal(frame.blobs[c][i].width_px, 0);
			assert_int_equal(frame.blobs[c][i].first_px, 0);
		}
}

static void equal_blobs_keep_the_first(void **state)
{
	int i;

	(void)state;
	for (i = 0; i < 9; i++)
		paint(3 + 6 * i, 5 + 6 * i, blue);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 8);
	for (i = 0; i < 8; i++)
		assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][i].first_px,
				 3 + 6 * i);
	/* A wider ninth replaces the narrowest (the third here). */
	setup(NULL);
	for (i = 0; i < 9; i++)
		paint(3 + 6 * i, (i == 2 ? 4 : 5) + 6 * i + (i == 8), blue);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 8);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][2].first_px, 21);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][7].first_px, 51);
	assert_int_equal(frame.blobs[HAL_COLOUR_BLUE][7].width_px, 4);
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

/* Two blobs of one colour (the object split by a robot in front of it):
 * each centroid is the middle of its own pixels, not of both. */
static void each_blob_has_its_own_centroid(void **state)
{
	(void)state;
	paint(10, 21, blue);
	paint(28, 40, blue);
	segment();
	assert_int_equal(frame.blob_count[HAL_COLOUR_BLUE], 2);
	assert_true(frame.blobs[HAL_COLOUR_BLUE][0].centroid_px == 15.5f);
	assert_true(frame.blobs[HAL_COLOUR_BLUE][1].centroid_px == 34.0f);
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
		cmocka_unit_test_setup(hue_bands_hold_at_their_edges, setup),
		cmocka_unit_test_setup(value_and_saturation_limits, setup),
		cmocka_unit_test_setup(width_and_gap_limits, setup),
		cmocka_unit_test_setup(equal_blobs_keep_the_first, setup),
		cmocka_unit_test_setup(unused_blobs_are_zero, setup),
		cmocka_unit_test_setup(one_blob_per_colour_with_span_and_centroid,
				       setup),
		cmocka_unit_test_setup(partial_blobs_at_the_edges, setup),
		cmocka_unit_test_setup(whole_line_one_colour, setup),
		cmocka_unit_test_setup(single_pixel_noise_is_ignored, setup),
		cmocka_unit_test_setup(one_pixel_gap_does_not_split_a_blob,
				       setup),
		cmocka_unit_test_setup(robot_in_front_of_object_splits_it,
				       setup),
		cmocka_unit_test_setup(each_blob_has_its_own_centroid, setup),
		cmocka_unit_test_setup(keeps_the_widest_blobs_in_order, setup),
		cmocka_unit_test_setup(empty_frame_has_no_blobs, setup),
		cmocka_unit_test_setup(bad_arguments_are_refused, setup),
	};

	return cmocka_run_group_tests_name("blob segmentation", tests, NULL,
					   NULL);
}
