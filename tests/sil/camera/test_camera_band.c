/*
 * test_camera_band.c - a camera's band of rows becomes one line: in each
 * column the lowest saturated pixel, else the pixel of row rows / 2
 * (docs/camera.md, "Band").
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "camera/camera_band.h"

#define WIDTH 5
#define STRIDE 7 /* pixels: the band is a strip of a wider framebuffer */
#define ROWS 8

static uint8_t band[ROWS * STRIDE * 4];

static void put(int x, int row, uint8_t r, uint8_t g, uint8_t b)
{
	uint8_t *p = band + ((size_t)row * STRIDE + (size_t)x) * 4;

	p[0] = r;
	p[1] = g;
	p[2] = b;
	p[3] = 255;
}

/* Every pixel a grey of its own (row * 10 + column), so the test sees
 * which row a grey came from. */
static void fill_greys(void)
{
	int x, row;

	memset(band, 0xee, sizeof(band));
	for (row = 0; row < ROWS; row++)
		for (x = 0; x < WIDTH; x++) {
			uint8_t v = (uint8_t)(row * 10 + x);

			put(x, row, v, v, v);
		}
}

static void expect_rgb(const uint8_t *line, int x, uint8_t r, uint8_t g,
		       uint8_t b)
{
	assert_int_equal(line[3 * x], r);
	assert_int_equal(line[3 * x + 1], g);
	assert_int_equal(line[3 * x + 2], b);
}

/* Column 0: greys only, so row 4's grey (40). Column 1: green in row 6
 * and blue in row 2: the blue, the lower. Column 2: red in the bottom
 * row. Column 3: orange in the top row only. Column 4: a dark colour
 * (value under 60) and a pale one (saturation under 90) are no colours:
 * the grey of row 4 (44). */
static void lowest_saturated_pixel_wins(void **state)
{
	uint8_t line[WIDTH * 3];

	(void)state;
	fill_greys();
	put(1, 6, 0, 200, 0);
	put(1, 2, 0, 64, 255);
	put(2, 0, 255, 0, 0);
	put(3, 7, 255, 128, 0);
	put(4, 1, 50, 0, 0);
	put(4, 3, 200, 150, 150);
	memset(line, 0x55, sizeof(line));
	camera_band_reduce(band, STRIDE, WIDTH, ROWS, line);
	expect_rgb(line, 0, 40, 40, 40);
	expect_rgb(line, 1, 0, 64, 255);
	expect_rgb(line, 2, 255, 0, 0);
	expect_rgb(line, 3, 255, 128, 0);
	expect_rgb(line, 4, 44, 44, 44);
}

/* Saturation exactly at the threshold counts: (hi - lo) / hi = 90/255
 * at hi 255 (lo 165); one less does not. */
static void saturation_threshold_is_inclusive(void **state)
{
	uint8_t line[WIDTH * 3];

	(void)state;
	fill_greys();
	put(0, 1, 255, 165, 165);
	put(1, 1, 255, 166, 166);
	camera_band_reduce(band, STRIDE, WIDTH, ROWS, line);
	expect_rgb(line, 0, 255, 165, 165);
	expect_rgb(line, 1, 41, 41, 41);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(lowest_saturated_pixel_wins),
		cmocka_unit_test(saturation_threshold_is_inclusive),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
