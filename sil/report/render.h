/*
 * render.h - drawing a scene top-down (internal to sil_report). Colours
 * and sizes are those documented in report.h.
 */
#ifndef SIL_REPORT_RENDER_H
#define SIL_REPORT_RENDER_H

#include <stdbool.h>
#include <stddef.h>

#include "raster.h"
#include "report.h"
#include "traj_internal.h"

/*
 * Allocate *r for scene's arena (margin, scale and legend strip as in
 * report.h) and draw the background: outside, floor, Home, walls and
 * blocks. Returns 0, or -1 with errno EINVAL (arena not positive and
 * finite) or ENOMEM; on failure *r needs no raster_free().
 */
int render_begin(struct raster *r, const struct scene *scene);

/* The object's path through n samples, as a polyline. */
void render_path(struct raster *r, const struct traj_object_sample *samples,
		 size_t n);

/* The object and every robot (guides with their ring), on top. */
void render_bodies(struct raster *r, const struct scene *scene);

/* A guide ring at each point. */
void render_guide_marks(struct raster *r, const struct report_point *points,
			size_t n);

/*
 * The strip below the floor: simulated time, a scale bar and the legend
 * (with the object's path and the guides' places when overview), then the
 * pixels made ready for png_file_write(). -1 (ENOMEM) when cairo failed.
 */
int render_end(struct raster *r, const struct scene *scene, bool overview);

#endif /* SIL_REPORT_RENDER_H */
