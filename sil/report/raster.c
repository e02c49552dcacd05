/*
 * raster.c - an RGB image drawn with cairo.
 */
#include "raster.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

/* Largest side accepted, far above the snapshots' 1600 px, so that sizes
 * and byte counts stay well inside int and size_t. */
#define RASTER_MAX_SIDE 16384

int raster_create(struct raster *r, double x0, double y0, double w, double h,
		  double px_per_m, int extra_rows, struct rgb c)
{
	double wp = w * px_per_m, hp = h * px_per_m;

	r->pixels = NULL;
	r->surface = NULL;
	r->cr = NULL;
	if (!isfinite(x0) || !isfinite(y0) || !(wp > 0) || !(hp > 0) ||
	    wp > RASTER_MAX_SIDE || hp > RASTER_MAX_SIDE || extra_rows < 0 ||
	    extra_rows > RASTER_MAX_SIDE) {
		errno = EINVAL;
		return -1;
	}
	/* The tolerance keeps 4.2 m at 50 px/m at 210 px, not 211. */
	r->width = (int)ceil(wp - 1e-6);
	r->map_height = (int)ceil(hp - 1e-6);
	if (r->width < 1)
		r->width = 1;
	if (r->map_height < 1)
		r->map_height = 1;
	r->height = r->map_height + extra_rows;
	r->px_per_m = px_per_m;
	r->origin_x = x0;
	r->origin_y = y0;
	r->pixels = malloc((size_t)r->width * (size_t)r->height * 3);
	r->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, r->width,
						r->height);
	r->cr = cairo_create(r->surface);
	if (!r->pixels || cairo_status(r->cr) != CAIRO_STATUS_SUCCESS) {
		raster_free(r);
		errno = ENOMEM;
		return -1;
	}
	raster_set_colour(r, c);
	cairo_paint(r->cr);
	return 0;
}

void raster_free(struct raster *r)
{
	if (r->cr)
		cairo_destroy(r->cr);
	if (r->surface)
		cairo_surface_destroy(r->surface);
	free(r->pixels);
	r->cr = NULL;
	r->surface = NULL;
	r->pixels = NULL;
}

void raster_to_px(const struct raster *r, double x, double y, double *u,
		  double *v)
{
	*u = (x - r->origin_x) * r->px_per_m;
	*v = r->map_height - (y - r->origin_y) * r->px_per_m;
}

void raster_set_colour(struct raster *r, struct rgb c)
{
	cairo_set_source_rgb(r->cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

int raster_finish(struct raster *r)
{
	const unsigned char *data;
	int stride, i, j;

	if (cairo_status(r->cr) != CAIRO_STATUS_SUCCESS) {
		errno = ENOMEM;
		return -1;
	}
	cairo_surface_flush(r->surface);
	data = cairo_image_surface_get_data(r->surface);
	stride = cairo_image_surface_get_stride(r->surface);
	for (j = 0; j < r->height; j++) {
		const uint32_t *row =
			(const uint32_t *)(const void *)(data +
							 (size_t)j *
								 (size_t)stride);
		uint8_t *out = r->pixels + (size_t)j * (size_t)r->width * 3;

		/* RGB24: one native-endian word per pixel, 0x00RRGGBB. */
		for (i = 0; i < r->width; i++) {
			out[3 * i] = (uint8_t)(row[i] >> 16);
			out[3 * i + 1] = (uint8_t)(row[i] >> 8);
			out[3 * i + 2] = (uint8_t)row[i];
		}
	}
	return 0;
}

struct rgb raster_get(const struct raster *r, int i, int j)
{
	const uint8_t *p = r->pixels +
			   3 * ((size_t)j * (size_t)r->width + (size_t)i);
	struct rgb c = { p[0], p[1], p[2] };

	return c;
}
