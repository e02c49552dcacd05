/*
 * raster.h - an 8-bit RGB image of a rectangle of floor with room below
 * it for a legend, drawn with cairo (internal to sil_report).
 *
 * World coordinates are metres with y up; pixel coordinates are columns
 * and rows from the image's top left corner, pixel (i, j) covering
 * [i, i + 1) x [j, j + 1). Drawing goes through cr (cairo, anti-aliased,
 * text with fontconfig's fonts); raster_finish() copies the result into
 * pixels, which is what png_file_write() and the GIF writer read. The same
 * drawing on the same machine gives the same pixels.
 */
#ifndef SIL_REPORT_RASTER_H
#define SIL_REPORT_RASTER_H

#include <cairo.h>
#include <stdint.h>

struct rgb {
	uint8_t r, g, b;
};

struct raster {
	int width, height; /* the whole image */
	int map_height;    /* rows of the floor; the legend below */
	double px_per_m;
	double origin_x, origin_y; /* world point at the map's bottom left */
	cairo_surface_t *surface;
	cairo_t *cr;
	uint8_t *pixels; /* width * height * 3 bytes, rows top down,
				      filled by raster_finish() */
};

/*
 * Allocate an image of the world rectangle [x0, x0 + w] x [y0, y0 + h] at
 * px_per_m pixels per metre (sizes rounded up to whole pixels) with
 * extra_rows more rows below it, filled with c. Returns 0, or -1 with
 * errno EINVAL (sizes not positive and finite, or too large) or ENOMEM.
 * On failure nothing needs freeing.
 */
int raster_create(struct raster *r, double x0, double y0, double w, double h,
		  double px_per_m, int extra_rows, struct rgb c);
void raster_free(struct raster *r);

/* World point to continuous pixel coordinates. */
void raster_to_px(const struct raster *r, double x, double y, double *u,
		  double *v);

/* Copy what cairo drew into pixels. -1 (ENOMEM) when cairo failed. */
int raster_finish(struct raster *r);

/* The colour of pixel (i, j) after raster_finish(); (i, j) inside. */
struct rgb raster_get(const struct raster *r, int i, int j);

/* cairo's source colour from c. */
void raster_set_colour(struct raster *r, struct rgb c);

#endif /* SIL_REPORT_RASTER_H */
