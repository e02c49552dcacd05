/*
 * animation.h - DIR/run.gif: the snapshots of a run as one animated GIF
 * (giflib), for reports and slides. The conventions of report.h hold: the
 * file is written whole (into a temporary until the commit), 0 or -1 with
 * a message in err, inputs borrowed.
 *
 * Each frame is the scene drawn as report_snapshot_write() draws it (time,
 * scale bar, legend), mapped onto a fixed 256-colour palette (the
 * snapshot colours exactly, a 6 x 6 x 6 cube and greys for the
 * anti-aliased edges and text), shown for 0.1 s; the animation loops.
 */
#ifndef SIL_REPORT_ANIMATION_H
#define SIL_REPORT_ANIMATION_H

#include <stddef.h>

#include "scene.h"

struct report_animation;

/* Start dir/run.gif (as a temporary file). NULL with a message on error. */
struct report_animation *report_animation_open(const char *dir, char *err,
					       size_t len);

/*
 * Add *scene as the next frame. Every frame must have the first one's
 * arena size. -1 on a different arena, out of memory or a write error;
 * the animation must then be discarded.
 */
int report_animation_add(struct report_animation *a, const struct scene *scene,
			 char *err, size_t len);

/* Finish the GIF, rename it over dir/run.gif and free a. With no frame
 * added nothing is written (0). a may be NULL (0). */
int report_animation_commit(struct report_animation *a, char *err, size_t len);

/* Drop the temporary file and free a (NULL is fine). */
void report_animation_discard(struct report_animation *a);

#endif /* SIL_REPORT_ANIMATION_H */
