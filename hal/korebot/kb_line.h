/*
 * kb_line.h - a horizontal band of a camera frame reduced to one line.
 *
 * The simulator's camera renders a band of rows and reduces it to a single
 * line of RGB pixels (sil/camera); the robot does the same with its USB
 * camera's frame: each output pixel is the mean colour of its column over
 * the band's rows. Pure functions over caller-owned buffers. C99.
 */
#ifndef KB_LINE_H
#define KB_LINE_H

#include <stddef.h>
#include <stdint.h>

/* Pixel layouts the robot's camera code accepts. */
enum kb_pixel_format {
	KB_PIXEL_YUYV = 0, /* Y0 U Y1 V per 2 pixels (V4L2_PIX_FMT_YUYV) */
	KB_PIXEL_RGB24     /* R G B per pixel (V4L2_PIX_FMT_RGB24) */
};

struct kb_frame {
	const uint8_t *data;
	enum kb_pixel_format format;
	uint32_t width_px;
	uint32_t height_px;
	uint32_t stride; /* bytes from one row to the next */
};

/* One YUV (ITU-R BT.601, studio range) pixel to RGB, in rgb[0..2]. */
void kb_yuv_to_rgb(uint8_t y, uint8_t u, uint8_t v, uint8_t rgb[3]);

/*
 * Write frame's rows first_row..first_row+rows-1, column-averaged, as
 * frame->width_px RGB pixels (3 bytes each, left to right) into rgb, which
 * holds rgb_len bytes. Returns 0, or -1 if an argument is NULL, the band is
 * empty or leaves the frame, a YUYV width is odd, the stride is too small
 * or rgb is too short (rgb is then untouched).
 */
int kb_band_to_line(const struct kb_frame *frame, uint32_t first_row,
		    uint32_t rows, uint8_t *rgb, size_t rgb_len);

#endif /* KB_LINE_H */
