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
	const uint8_t *row = band + (size_t)(rows / 2) * stride_px * 4;
	uint16_t x, r;

	for (x = 0; x < width; x++)
		memcpy(line + (size_t)x * 3, row + (size_t)x * 4, 3);
	/* Row by row from the top, in memory order: the last saturated
	 * pixel written into a column is its lowest. */
	for (r = rows; r-- > 0;) {
		row = band + (size_t)r * stride_px * 4;
		for (x = 0; x < width; x++) {
			const uint8_t *p = row + (size_t)x * 4;

			if (saturated(p))
				memcpy(line + (size_t)x * 3, p, 3);
		}
	}
}
