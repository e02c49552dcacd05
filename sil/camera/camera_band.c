/*
 * camera_band.c - band reduction (camera_band.h).
 */
#include <string.h>

#include "camera_band.h"

/* The segmentation's own defaults (hal/blob.h): saturation and value. */
#define SATURATED_MIN_S 90
#define SATURATED_MIN_V 60

static int saturated(const uint8_t *p)
{
	int hi = p[0], lo = p[0], i;

	if (p[0] == p[1] && p[1] == p[2])
		return 0; /* a grey: walls and background, most pixels */
	for (i = 1; i < 3; i++) {
		hi = p[i] > hi ? p[i] : hi;
		lo = p[i] < lo ? p[i] : lo;
	}
	/* HSV saturation (hi - lo) / hi on the 0..255 scale. */
	return hi >= SATURATED_MIN_V && (hi - lo) * 255 >= SATURATED_MIN_S * hi;
}

void camera_band_reduce(const uint8_t *band, size_t stride_px, uint16_t width,
			uint16_t rows, uint8_t *line)
{
	size_t stride = stride_px * 4;
	const uint8_t *mid = band + (size_t)(rows / 2) * stride;
	uint16_t x, r;

	/* Column by column from the bottom row: the first saturated pixel
	 * is the lowest, and nothing above it need be looked at. */
	for (x = 0; x < width; x++) {
		const uint8_t *p = band + (size_t)x * 4;
		const uint8_t *pick = mid + (size_t)x * 4;

		for (r = 0; r < rows; r++, p += stride) {
			if (saturated(p)) {
				pick = p;
				break;
			}
		}
		memcpy(line + (size_t)x * 3, pick, 3);
	}
}
