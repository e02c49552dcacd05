/*
 * camera_gl.c - the OSMesa context (camera_gl.h).
 *
 * The gl* entry points come from libOSMesa itself: linking libGL (GLVND)
 * as well would route them to a GLX dispatch with no current context.
 */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <limits.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>

#include "camera_gl.h"

struct camera_gl {
	OSMesaContext ctx;
	void *colour; /* OSMesa's colour buffer, ours to own */
	uint32_t width, height;
};

static int make_current(struct camera_gl *gl)
{
	if (OSMesaGetCurrentContext() == gl->ctx)
		return 0;
	return OSMesaMakeCurrent(gl->ctx, gl->colour, GL_UNSIGNED_BYTE,
				 (GLsizei)gl->width, (GLsizei)gl->height) ?
		       0 :
		       -1;
}

static void set_state(const struct camera_gl *gl, const uint8_t background[3])
{
	glViewport(0, 0, (GLsizei)gl->width, (GLsizei)gl->height);
	glDisable(GL_DITHER);
	glDisable(GL_LIGHTING);
	glDisable(GL_CULL_FACE);
	glEnable(GL_DEPTH_TEST);
	glDepthFunc(GL_LESS);
	glShadeModel(GL_FLAT);
	glEnable(GL_SCISSOR_TEST);
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glMatrixMode(GL_MODELVIEW);
	glLoadIdentity();
	glClearColor(background[0] / 255.0f, background[1] / 255.0f,
		     background[2] / 255.0f, 1.0f);
	glClearDepth(1.0);
	glPixelStorei(GL_PACK_ALIGNMENT, 1);
	glEnableClientState(GL_VERTEX_ARRAY);
	glEnableClientState(GL_COLOR_ARRAY);
}

static int check_size(uint32_t width, uint32_t height, char *err, size_t len)
{
	if (width == 0 || height == 0 || width > INT_MAX / 4 / height) {
		snprintf(err, len, "camera: framebuffer %ux%u is impossible",
			 (unsigned)width, (unsigned)height);
		return -1;
	}
	return 0;
}

/* Bind a width x height colour buffer of our own to the context, then
 * set the state every frame relies on. gl->colour is replaced. */
static int bind_buffer(struct camera_gl *gl, uint32_t width, uint32_t height,
		       const uint8_t background[3], char *err, size_t len)
{
	GLint dims[2] = { 0, 0 };
	void *colour = calloc((size_t)width * height, 4);

	if (colour == NULL) {
		snprintf(err, len, "camera: out of memory");
		return -1;
	}
	if (!OSMesaMakeCurrent(gl->ctx, colour, GL_UNSIGNED_BYTE,
			       (GLsizei)width, (GLsizei)height)) {
		snprintf(err, len, "camera: OSMesa cannot draw into %ux%u",
			 (unsigned)width, (unsigned)height);
		free(colour);
		return -1;
	}
	free(gl->colour);
	gl->colour = colour;
	gl->width = width;
	gl->height = height;
	glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
	if ((GLint)width > dims[0] || (GLint)height > dims[1]) {
		snprintf(err, len, "camera: framebuffer %ux%u exceeds %dx%d",
			 (unsigned)width, (unsigned)height, dims[0], dims[1]);
		return -1;
	}
	set_state(gl, background);
	if (glGetError() != GL_NO_ERROR) {
		snprintf(err, len, "camera: OpenGL refused the set-up");
		return -1;
	}
	return 0;
}

struct camera_gl *camera_gl_create(uint32_t width, uint32_t height,
				   const uint8_t background[3], char *err,
				   size_t len)
{
	struct camera_gl *gl;

	if (check_size(width, height, err, len) != 0)
		return NULL;
	/* llvmpipe rasterizes on the caller's thread (an LP_NUM_THREADS
	 * already set wins): its workers cost more than these tiny frames
	 * take, on one core and beside sil_run's own threads alike
	 * (docs/performance.md, change 7). */
	setenv("LP_NUM_THREADS", "0", 0);
	/*
	 * llvmpipe mallocs and frees its binning memory every frame (about
	 * 200 bytes a triangle); glibc's default trimming gave those pages
	 * back and faulted them in again each frame, which tripled the cost
	 * per camera at 1024 robots. Keep up to 64 MiB of free heap instead.
	 */
	if (getenv("MALLOC_TRIM_THRESHOLD_") == NULL)
		mallopt(M_TRIM_THRESHOLD, 64 << 20);
	gl = calloc(1, sizeof(*gl));
	if (gl == NULL) {
		snprintf(err, len, "camera: out of memory");
		return NULL;
	}
	gl->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
	if (gl->ctx == NULL) {
		snprintf(err, len, "camera: OSMesa cannot make a context");
		goto fail;
	}
	if (bind_buffer(gl, width, height, background, err, len) != 0)
		goto fail;
	return gl;
fail:
	camera_gl_destroy(gl);
	return NULL;
}

int camera_gl_resize(struct camera_gl *gl, uint32_t width, uint32_t height,
		     const uint8_t background[3], char *err, size_t len)
{
	if (check_size(width, height, err, len) != 0)
		return -1;
	return bind_buffer(gl, width, height, background, err, len);
}

void camera_gl_destroy(struct camera_gl *gl)
{
	if (gl == NULL)
		return;
	if (gl->ctx != NULL) {
		if (OSMesaGetCurrentContext() == gl->ctx)
			OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
		OSMesaDestroyContext(gl->ctx);
	}
	free(gl->colour);
	free(gl);
}

void camera_gl_leave(struct camera_gl *gl)
{
	if (gl == NULL)
		return;
	/* Unbound first: a current context would still draw into (and
	 * flush to) the buffer freed here. */
	if (gl->ctx != NULL && OSMesaGetCurrentContext() == gl->ctx)
		OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
	free(gl->colour);
	free(gl);
}

int camera_gl_draw(struct camera_gl *gl, const struct camera_vertex *v,
		   size_t count, uint32_t rows, uint8_t *pixels)
{
	if (rows == 0 || rows > gl->height || count > INT_MAX ||
	    make_current(gl) != 0)
		return -1;
	glScissor(0, 0, (GLsizei)gl->width, (GLsizei)rows);
	glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
	if (count >= 3) {
		glVertexPointer(4, GL_FLOAT, sizeof(*v), &v->x);
		glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(*v), v->rgba);
		glDrawArrays(GL_TRIANGLES, 0, (GLsizei)count);
	}
	glReadPixels(0, 0, (GLsizei)gl->width, (GLsizei)rows, GL_RGBA,
		     GL_UNSIGNED_BYTE, pixels);
	return glGetError() == GL_NO_ERROR ? 0 : -1;
}
