/*
 * blob.c - colour segmentation of a line image (see blob.h).
 *
 * A pixel is classified by hue once it is saturated and bright enough;
 * runs of one class become blobs. Short runs of anything else inside a
 * blob (noise, a thin edge) are bridged so one object gives one blob.
 */
#include <string.h>

#include "blob.h"

struct blob_params blob_params_default(void)
{
	struct blob_params p;

	p.min_saturation = 90;
	p.min_value = 60;
	p.min_width_px = 2;
	p.max_gap_px = 1;
	return p;
}

/* Hue in degrees [0, 360) of a saturated pixel, computed in integers. */
static int hue_degrees(int r, int g, int b, int max, int delta)
{
	int h;

	if (max == r)
		h = (60 * (g - b)) / delta;
	else if (max == g)
		h = 120 + (60 * (b - r)) / delta;
	else
		h = 240 + (60 * (r - g)) / delta;
	if (h < 0)
		h += 360;
	return h;
}

int blob_classify_rgb(const struct blob_params *p, uint8_t r, uint8_t g,
		      uint8_t b)
{
	int max = r, min = r, delta, sat, h;

	if (g > max)
		max = g;
	if (b > max)
		max = b;
	if (g < min)
		min = g;
	if (b < min)
		min = b;
	delta = max - min;
	if (max == 0 || max < p->min_value)
		return HAL_COLOUR_COUNT;
	sat = (255 * delta) / max;
	if (sat < p->min_saturation || delta == 0)
		return HAL_COLOUR_COUNT;

	h = hue_degrees(r, g, b, max, delta);
	if (h < 15 || h >= 330)
		return HAL_COLOUR_RED;
	if (h < 45)
		return HAL_COLOUR_ORANGE;
	if (h >= 75 && h < 165)
		return HAL_COLOUR_GREEN;
	if (h >= 190 && h < 260)
		return HAL_COLOUR_BLUE;
	return HAL_COLOUR_COUNT;
}

/* Keep the widest HAL_CAMERA_MAX_BLOBS of a colour, in left-to-right
 * order: when full, a new blob replaces the narrowest if it is wider. */
static void keep_blob(struct hal_camera_frame *out, int colour, uint16_t first,
		      uint16_t last, uint32_t px_sum, uint32_t px_count)
{
	struct hal_blob blob;
	struct hal_blob *list = out->blobs[colour];
	uint8_t *n = &out->blob_count[colour];
	int narrowest = 0, i;

	blob.first_px = first;
	blob.last_px = last;
	blob.width_px = (uint16_t)(last - first + 1);
	blob.centroid_px = (float)px_sum / (float)px_count;

	if (*n < HAL_CAMERA_MAX_BLOBS) {
		list[(*n)++] = blob;
		return;
	}
	for (i = 1; i < HAL_CAMERA_MAX_BLOBS; i++)
		if (list[i].width_px < list[narrowest].width_px)
			narrowest = i;
	if (blob.width_px <= list[narrowest].width_px)
		return;
	/* Drop the narrowest, append the new one: order stays left to right
	 * because blobs arrive left to right. */
	memmove(&list[narrowest], &list[narrowest + 1],
		(size_t)(HAL_CAMERA_MAX_BLOBS - 1 - narrowest) * sizeof(*list));
	list[HAL_CAMERA_MAX_BLOBS - 1] = blob;
}

/* An open run of one colour while scanning. */
struct run {
	int open;
	uint16_t first, last;
	uint32_t px_sum, px_count;
};

static void close_run(const struct blob_params *p, struct hal_camera_frame *out,
		      int colour, struct run *run)
{
	if (run->open && run->last - run->first + 1 >= p->min_width_px)
		keep_blob(out, colour, run->first, run->last, run->px_sum,
			  run->px_count);
	run->open = 0;
}

int blob_segment_line(const struct blob_params *p, const uint8_t *rgb,
		      uint16_t width_px, struct hal_camera_frame *out)
{
	struct run runs[HAL_COLOUR_COUNT];
	uint16_t x;
	int c;

	if (out == NULL)
		return -1;
	memset(out->blob_count, 0, sizeof(out->blob_count));
	memset(out->blobs, 0, sizeof(out->blobs));
	out->width_px = width_px;
	if (p == NULL || (rgb == NULL && width_px > 0)) {
		out->width_px = 0;
		return -1;
	}

	memset(runs, 0, sizeof(runs));
	for (x = 0; x < width_px; x++) {
		const uint8_t *px = rgb + 3 * (size_t)x;
		int cls = blob_classify_rgb(p, px[0], px[1], px[2]);

		for (c = 0; c < HAL_COLOUR_COUNT; c++) {
			struct run *run = &runs[c];

			if (c == cls) {
				if (!run->open) {
					run->open = 1;
					run->first = x;
					run->px_sum = 0;
					run->px_count = 0;
				}
				run->last = x;
				run->px_sum += x;
				run->px_count++;
			} else if (run->open && x - run->last > p->max_gap_px) {
				close_run(p, out, c, run);
			}
		}
	}
	for (c = 0; c < HAL_COLOUR_COUNT; c++)
		close_run(p, out, c, &runs[c]);
	return 0;
}
