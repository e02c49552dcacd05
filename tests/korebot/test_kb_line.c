/*
 * test_kb_line.c - a band of a camera frame reduced to the RGB line the
 * blob segmentation gets.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "kb_line.h"

static void yuv_reference_colours(void **state)
{
	uint8_t rgb[3];

	(void)state;
	kb_yuv_to_rgb(16, 128, 128, rgb); /* studio black */
	assert_int_equal(rgb[0], 0);
	assert_int_equal(rgb[1], 0);
	assert_int_equal(rgb[2], 0);
	kb_yuv_to_rgb(235, 128, 128, rgb); /* studio white */
	assert_int_equal(rgb[0], 255);
	assert_int_equal(rgb[1], 255);
	assert_int_equal(rgb[2], 255);
	kb_yuv_to_rgb(81, 90, 240, rgb); /* BT.601 red */
	assert_in_range(rgb[0], 250, 255);
	assert_in_range(rgb[1], 0, 5);
	assert_in_range(rgb[2], 0, 5);
	kb_yuv_to_rgb(41, 240, 110, rgb); /* BT.601 blue */
	assert_in_range(rgb[0], 0, 5);
	assert_in_range(rgb[1], 0, 5);
	assert_in_range(rgb[2], 250, 255);
	kb_yuv_to_rgb(0, 0, 255, rgb); /* out of range clamps */
	assert_int_equal(rgb[2], 0);
}

static void rgb24_band_is_column_mean(void **state)
{
	/* 4 x 3 frame, rows padded to 16 bytes */
	uint8_t data[3 * 16];
	uint8_t line[12];
	struct kb_frame f;
	int x;

	(void)state;
	memset(data, 0xee, sizeof(data));
	for (x = 0; x < 4; x++) {
		data[0 * 16 + 3 * x] = 10; /* row 0 */
		data[1 * 16 + 3 * x] = 20; /* row 1 */
		data[1 * 16 + 3 * x + 1] = (uint8_t)x;
		data[2 * 16 + 3 * x] = 31; /* row 2 */
		data[2 * 16 + 3 * x + 1] = (uint8_t)(x + 1);
		data[2 * 16 + 3 * x + 2] = 200;
		data[1 * 16 + 3 * x + 2] = 100;
	}
	f.data = data;
	f.format = KB_PIXEL_RGB24;
	f.width_px = 4;
	f.height_px = 3;
	f.stride = 16;
	assert_int_equal(kb_band_to_line(&f, 1, 2, line, sizeof(line)), 0);
	/* (20 + 31) / 2 = 25.5 -> 26 */
	assert_int_equal(line[0], 26);
	assert_int_equal(line[1], 1); /* (0 + 1) / 2 rounds up */
	assert_int_equal(line[2], 150);
	assert_int_equal(line[3 * 3 + 1], 4); /* (3 + 4) / 2 -> 4 */
	/* a single row is copied as it is */
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, sizeof(line)), 0);
	assert_int_equal(line[0], 10);
	assert_int_equal(line[2], 0xee);
}

static void yuyv_pairs_share_chroma(void **state)
{
	/* one row of 4 pixels: black, white | red-ish chroma pair */
	uint8_t data[8] = { 16, 128, 235, 128, 81, 90, 81, 240 };
	uint8_t line[12];
	struct kb_frame f;

	(void)state;
	f.data = data;
	f.format = KB_PIXEL_YUYV;
	f.width_px = 4;
	f.height_px = 1;
	f.stride = 8;
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, sizeof(line)), 0);
	assert_int_equal(line[0], 0);
	assert_int_equal(line[3], 255);
	assert_int_equal(line[4], 255);
	assert_in_range(line[6], 250, 255); /* red */
	assert_in_range(line[9], 250, 255);
	assert_in_range(line[11], 0, 5);
}

static void bad_bands_are_refused(void **state)
{
	uint8_t data[64], line[24];
	struct kb_frame f;

	(void)state;
	memset(line, 0x33, sizeof(line));
	f.data = data;
	f.format = KB_PIXEL_YUYV;
	f.width_px = 4;
	f.height_px = 4;
	f.stride = 8;
	assert_int_equal(kb_band_to_line(&f, 3, 2, line, sizeof(line)), -1);
	assert_int_equal(kb_band_to_line(&f, 4, 1, line, sizeof(line)), -1);
	assert_int_equal(kb_band_to_line(&f, 0, 0, line, sizeof(line)), -1);
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, 11), -1);
	f.width_px = 3; /* YUYV needs pixel pairs */
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, sizeof(line)), -1);
	f.width_px = 4;
	f.stride = 7;
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, sizeof(line)), -1);
	f.stride = 8;
	f.data = NULL;
	assert_int_equal(kb_band_to_line(&f, 0, 1, line, sizeof(line)), -1);
	assert_int_equal(kb_band_to_line(NULL, 0, 1, line, sizeof(line)), -1);
	assert_int_equal(line[0], 0x33);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(yuv_reference_colours),
		cmocka_unit_test(rgb24_band_is_column_mean),
		cmocka_unit_test(yuyv_pairs_share_chroma),
		cmocka_unit_test(bad_bands_are_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
