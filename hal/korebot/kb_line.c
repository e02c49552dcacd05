/*
 * kb_line.c - reduce a band of a camera frame to one RGB line.
 */
#include "kb_line.h"

/* An 8.8 fixed-point value to 0..255 (no shift of negative numbers, whose
 * result C leaves to the implementation). */
static uint8_t fixed_to_u8(int32_t v)
{
	if (v < 0)
		return 0;
	v >>= 8;
	return v > 255 ? 255 : (uint8_t)v;
}

void kb_yuv_to_rgb(uint8_t y, uint8_t u, uint8_t v, uint8_t rgb[3])
{
	/* BT.601 in 8.8 fixed point: R = 1.164(Y-16) + 1.596(V-128) ... */
	int32_t c = (int32_t)y - 16;
	int32_t d = (int32_t)u - 128;
	int32_t e = (int32_t)v - 128;

	if (c < 0)
		c = 0;
	rgb[0] = fixed_to_u8(298 * c + 409 * e + 128);
	rgb[1] = fixed_to_u8(298 * c - 100 * d - 208 * e + 128);
	rgb[2] = fixed_to_u8(298 * c + 516 * d + 128);
}

/* The RGB of pixel x of a row. */
static void pixel_rgb(const struct kb_frame *f, const uint8_t *row, uint32_t x,
		      uint8_t rgb[3])
{
	const uint8_t *p;

	if (f->format == KB_PIXEL_RGB24) {
		p = row + 3 * x;
		rgb[0] = p[0];
		rgb[1] = p[1];
		rgb[2] = p[2];
		return;
	}
	p = row + 4 * (x / 2);
	kb_yuv_to_rgb((x & 1) ? p[2] : p[0], p[1], p[3], rgb);
}

int kb_band_to_line(const struct kb_frame *frame, uint32_t first_row,
		    uint32_t rows, uint8_t *rgb, size_t rgb_len)
{
	const uint8_t *row;
	uint32_t x, r, row_bytes;
	uint32_t sum[3];
	uint8_t px[3];
	unsigned c;

	if (!frame || !frame->data || !rgb || rows == 0)
		return -1;
	if (frame->width_px == 0 || first_row >= frame->height_px ||
	    rows > frame->height_px - first_row)
		return -1;
	if (frame->format == KB_PIXEL_YUYV) {
		if (frame->width_px & 1)
			return -1;
		row_bytes = 2 * frame->width_px;
	} else if (frame->format == KB_PIXEL_RGB24) {
		row_bytes = 3 * frame->width_px;
	} else {
		return -1;
	}
	if (frame->stride < row_bytes || rgb_len < 3 * (size_t)frame->width_px)
		return -1;

	for (x = 0; x < frame->width_px; x++) {
		sum[0] = sum[1] = sum[2] = 0;
		for (r = 0; r < rows; r++) {
			row = frame->data +
			      (size_t)(first_row + r) * frame->stride;
			pixel_rgb(frame, row, x, px);
			for (c = 0; c < 3; c++)
				sum[c] += px[c];
		}
		/* rounded mean */
		for (c = 0; c < 3; c++)
			rgb[3 * x + c] = (uint8_t)((sum[c] + rows / 2) / rows);
	}
	return 0;
}
