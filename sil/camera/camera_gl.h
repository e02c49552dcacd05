/*
 * camera_gl.h - the rig's one OSMesa context and framebuffer.
 *
 * Fixed-function OpenGL 1.1 only: client vertex arrays already in clip
 * space (identity matrices), flat colours, depth test, one draw call and
 * one glReadPixels per frame.
 */
#ifndef SIL_CAMERA_GL_H
#define SIL_CAMERA_GL_H

#include <stddef.h>
#include <stdint.h>

#include "camera_view.h"

struct camera_gl;

/*
 * Make a context with a width x height RGBA framebuffer and a depth
 * buffer, cleared to background. First sets LP_NUM_THREADS=0 in the
 * environment and glibc's heap trim threshold to 64 MiB, each unless the
 * user set it (docs/camera.md, "Mesa"). NULL with a message in err (len
 * bytes) when OSMesa fails or the size is too big.
 */
struct camera_gl *camera_gl_create(uint32_t width, uint32_t height,
				   const uint8_t background[3], char *err,
				   size_t len);
void camera_gl_destroy(struct camera_gl *gl);

/*
 * Free ours (the framebuffer, the handle) and leave OSMesa's context to
 * the process's exit: in a child forked from the process that made it,
 * destroying it would copy every page it frees, for memory the exit
 * gives back anyway. No context is current afterwards.
 */
void camera_gl_leave(struct camera_gl *gl);

/*
 * Give the context a new width x height framebuffer (the old one is
 * freed) and set its state again, as camera_gl_create() leaves it: what
 * it draws from then on is what a new context of that size would draw.
 * Returns 0, or -1 with a message in err; the context is then unusable
 * and only camera_gl_destroy() is left to do with it.
 */
int camera_gl_resize(struct camera_gl *gl, uint32_t width, uint32_t height,
		     const uint8_t background[3], char *err, size_t len);

/*
 * Clear rows [0, rows) of the framebuffer, draw the count / 3 triangles of
 * v there and read those rows back into pixels (width * rows RGBA, bottom
 * row first). Makes the context current if it is not. Returns 0, or -1 on
 * a GL error.
 */
int camera_gl_draw(struct camera_gl *gl, const struct camera_vertex *v,
		   size_t count, uint32_t rows, uint8_t *pixels);

#endif /* SIL_CAMERA_GL_H */
