/*
 * camera.h - every robot's forward line camera, rendered with OSMesa from
 * the 3D scene (docs/camera.md).
 *
 * One rig renders all the robots' cameras of a run into one off-screen
 * framebuffer and reduces each camera's band of rows to a single line of
 * RGB pixels, the raw image the HAL then segments into blobs. A camera
 * draws only what can fall in its view (within range and field of view).
 * The rig owns its OSMesa context; one rig per thread.
 */
#ifndef SIL_CAMERA_H
#define SIL_CAMERA_H

#include <stddef.h>
#include <stdint.h>

#include "scene.h"

struct camera_params {
	uint16_t width_px;  /* pixels across the line */
	double fov_rad;     /* horizontal field of view */
	double range_m;     /* far clipping distance */
	double height_m;    /* camera above the floor, default 0.085 */
	double pitch_rad;   /* downward tilt of the band's centre */
	double band_rad;    /* vertical field of view of the band */
	uint16_t band_rows; /* rows rendered per camera, reduced to one */
};

/* Defaults for a Khepera III camera on top of the shell, given the line's
 * width, field of view and range. */
struct camera_params camera_params_default(uint16_t width_px, double fov_rad,
					   double range_m);

struct camera_rig;

/* Make a rig for robot_count cameras. NULL with a message in err (len bytes)
 * when OSMesa cannot make a context or the sizes are impossible. */
struct camera_rig *camera_rig_create(const struct camera_params *p,
				     size_t robot_count, char *err, size_t len);

/* An OSMesa context (camera_gl.h), for camera_rig_create_warm(). */
struct camera_gl;

/*
 * A context made ahead of any rig and drawn with once, so that llvmpipe
 * has compiled its shaders: a process that makes one and then forks
 * (sil_run --serve) hands every child a context whose first frame costs
 * no start-up. Sets LP_NUM_THREADS=0 first, whatever the environment
 * says: a context with rasterizer threads would not survive fork(). NULL
 * with a message in err. The caller owns it, to give to
 * camera_rig_create_warm() or to free with camera_context_free().
 */
struct camera_gl *camera_context_warm(char *err, size_t len);
/* In the process that made it: destroy it whole. */
void camera_context_free(struct camera_gl *gl);
/* In a child forked after it was made: free the child's handle and
 * leave OSMesa's context to the child's exit (camera_gl_leave()). */
void camera_context_leave(struct camera_gl *gl);

/*
 * camera_rig_create() in a child forked after camera_context_warm(), with
 * that context (warm, the child's copy) instead of a new one. The rig
 * renders the same pixels as with a new context, on one thread. It owns
 * warm from this call on, even when it fails, and frees it without
 * destroying OSMesa's part, which the child's exit gives back (a
 * process that did not fork would keep it to its end). NULL warm:
 * camera_rig_create() itself.
 */
struct camera_rig *camera_rig_create_warm(
	const struct camera_params *p, size_t robot_count,
	struct camera_gl *warm, char *err, size_t len);
void camera_rig_destroy(struct camera_rig *rig);

/*
 * Render robot i's camera for each i in 0..scene->robot_count-1 with
 * want[i] != 0 (want may be NULL: all), from the robot's pose in the scene,
 * and write its line (width_px * 3 bytes, left of the image first) to
 * lines + i * width_px * 3. The robot's own body is not seen. The lines of
 * robots not wanted are left untouched. The scene may hold fewer robots
 * than the rig was made for, never more. Returns 0, or -1 when rendering
 * failed.
 */
int camera_rig_render(struct camera_rig *rig, const struct scene *scene,
		      const uint8_t *want, uint8_t *lines);

/* How camera_rig_render_parts() gets its parts run: call fn(arg, p) once
 * for every p in 0..parts-1, on any threads, and return when all are
 * done. */
typedef void camera_part_fn(void *arg, unsigned part);
typedef void camera_runner(void *ctx, unsigned parts, camera_part_fn *fn,
			   void *arg);

/*
 * camera_rig_render(), with the cameras' geometry (culling, clipping) and
 * band reduction split into parts (1..CAMERA_MAX_PARTS) of consecutive
 * cameras that run(ctx, ...) may run on threads at once; the draw stays on
 * the caller's. run NULL: the parts one after the other. The triangles,
 * their order and so the lines are those of camera_rig_render().
 */
#define CAMERA_MAX_PARTS 256u
int camera_rig_render_parts(struct camera_rig *rig, const struct scene *scene,
			    const uint8_t *want, uint8_t *lines, unsigned parts,
			    camera_runner *run, void *ctx);

/*
 * The flat, unlit colour (RGB) every camera renders for a scene colour:
 * SCENE_GREY is what walls and blocks are drawn in. Unknown values give the
 * background. Always succeeds.
 */
void camera_colour_rgb(enum scene_colour colour, uint8_t rgb[3]);

/* The background's colour (RGB): the floor, and the sky beyond range_m. */
void camera_background_rgb(uint8_t rgb[3]);

/* What the last camera_rig_render() call drew, for benchmarks. */
struct camera_rig_stats {
	size_t cameras;    /* cameras rendered */
	size_t candidates; /* items (robots, boxes, Home, object) sent to
			      the geometry stage, summed over cameras */
	size_t triangles;  /* triangles handed to OSMesa */
};

/* Fill *out from the rig's last render (zeros before the first). */
void camera_rig_stats(const struct camera_rig *rig,
		      struct camera_rig_stats *out);

#endif /* SIL_CAMERA_H */
