/*
 * camera_band.h - one camera's band of rows reduced to its line.
 *
 * Rule (docs/camera.md, "Band"): each column becomes its lowest saturated
 * pixel (everything stands on the floor and the band looks down, so the
 * lowest saturated surface is the nearest one in that column), or, when
 * the column has none, its pixel in row rows / 2 counted from the bottom.
 */
#ifndef SIL_CAMERA_BAND_H
#define SIL_CAMERA_BAND_H

#include <stddef.h>
#include <stdint.h>

/*
 * band: rows rows of width RGBA pixels, bottom row first, stride_px pixels
 * apart; line: width RGB pixels, written whole.
 */
void camera_band_reduce(const uint8_t *band, size_t stride_px, uint16_t width,
			uint16_t rows, uint8_t *line);

#endif /* SIL_CAMERA_BAND_H */
