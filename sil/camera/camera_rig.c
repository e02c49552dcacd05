/*
 * camera_rig.c - every robot's line camera in one OSMesa framebuffer
 * (camera.h, docs/camera.md).
 *
 * A render call: bucket the robots in the culling grid; give each wanted
 * camera the next strip of the framebuffer; for each, make what its wedge
 * can see as triangles already clipped into its strip; hand them all to
 * OSMesa in one draw; read the used rows back once; reduce each strip's
 * band to the camera's line.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "camera/camera.h"
#include "camera_band.h"
#include "camera_cull.h"
#include "camera_gl.h"
#include "camera_shapes.h"
#include "camera_view.h"

/* The framebuffer stays within this on each side (llvmpipe allows more). */
#define MAX_SIDE_PX 8192u
/* The near plane, inside the camera's own shell: the own body is never
 * drawn, and something touching the shell is only a radius away. */
#define NEAR_PLANE_M 0.01
#define COLOURS 5

/* One part's scratch: its cameras' triangles and culling lists. */
struct rig_part {
	struct camera_vbuf vbuf;
	uint32_t *cand_robots; /* robot_count */
	uint32_t *cand_boxes;  /* box_count + 1 */
	uint32_t *box_seen;    /* box_count + 1, with its stamp */
	uint32_t stamp;
	size_t items;
	uint32_t first, end; /* its strips */
};

struct camera_rig {
	struct camera_params p;
	size_t robot_count;
	uint32_t cols, rows; /* strips across and down */
	uint32_t fb_width;   /* framebuffer width, pixels */
	struct camera_gl *gl;
	int gl_inherited;       /* gl came warm from a parent process */
	uint8_t *pixels;        /* read back: fb_width x used rows, RGBA */
	uint32_t *slot_robot;   /* the robot in each strip this frame */
	struct rig_part *parts; /* part_cap of them, made as needed */
	unsigned part_cap;
	size_t parts_box_count;  /* what their box arrays hold */
	struct camera_vbuf vbuf; /* every part's triangles, in order */
	struct camera_grid grid;
	int have_static; /* the copy below matches the grid */
	double arena_width, arena_height;
	struct scene_box *boxes; /* copy of the static boxes */
	struct camera_box_corners *corners;
	size_t box_count;
	uint8_t rgba[COLOURS][4];
	struct camera_rig_stats stats;
};

static void free_parts(struct camera_rig *rig);

/* Strips across: about as wide as tall a framebuffer, at most N. */
static int layout(const struct camera_params *p, size_t n, uint32_t *cols,
		  uint32_t *rows)
{
	double across = ceil(sqrt((double)n * p->band_rows / p->width_px));
	uint32_t most = MAX_SIDE_PX / p->width_px;

	if (most == 0)
		return -1;
	if (across < 1.0)
		across = 1.0;
	if (across > (double)n)
		across = (double)n;
	*cols = across > most ? most : (uint32_t)across;
	if ((n + *cols - 1) / *cols > MAX_SIDE_PX / p->band_rows)
		return -1;
	*rows = (uint32_t)((n + *cols - 1) / *cols);
	return 0;
}

struct camera_gl *camera_context_warm(char *err, size_t len)
{
	/* One camera's strip with one triangle in the rig's state and
	 * vertex layout: the shader variants every later frame uses. */
	struct camera_params p = camera_params_default(128, 1.0, 1.0);
	struct camera_vertex tri[3];
	uint8_t bg[3], *pixels;
	struct camera_gl *gl;
	int i;

	setenv("LP_NUM_THREADS", "0", 1);
	camera_background_rgb(bg);
	gl = camera_gl_create(p.width_px, p.band_rows, bg, err, len);
	if (gl == NULL)
		return NULL;
	memset(tri, 0, sizeof(tri));
	for (i = 0; i < 3; i++) {
		tri[i].x = i == 1 ? 0.5f : -0.5f;
		tri[i].y = i == 2 ? 0.5f : -0.5f;
		tri[i].w = 1.0f;
		camera_colour_rgb(SCENE_BLUE, tri[i].rgba);
		tri[i].rgba[3] = 255;
	}
	pixels = malloc((size_t)p.width_px * p.band_rows * 4);
	if (pixels == NULL ||
	    camera_gl_draw(gl, tri, 3, p.band_rows, pixels) != 0) {
		snprintf(err, len, "camera: the first frame failed");
		free(pixels);
		camera_gl_destroy(gl);
		return NULL;
	}
	free(pixels);
	return gl;
}

void camera_context_free(struct camera_gl *gl)
{
	camera_gl_destroy(gl);
}

void camera_context_leave(struct camera_gl *gl)
{
	camera_gl_leave(gl);
}

struct camera_rig *camera_rig_create(const struct camera_params *p,
				     size_t robot_count, char *err, size_t len)
{
	return camera_rig_create_warm(p, robot_count, NULL, err, len);
}

struct camera_rig *camera_rig_create_warm(
	const struct camera_params *p, size_t robot_count,
	struct camera_gl *warm, char *err, size_t len)
{
	struct camera_rig *rig;
	uint8_t bg[3];
	int c;

	if (!camera_params_valid(p) || robot_count == 0 ||
	    robot_count > UINT32_MAX / 2) {
		snprintf(err, len, "camera: impossible parameters or count");
		camera_gl_leave(warm);
		return NULL;
	}
	rig = calloc(1, sizeof(*rig));
	if (rig == NULL) {
		camera_gl_leave(warm);
		goto out_of_memory;
	}
	rig->gl = warm;
	rig->gl_inherited = warm != NULL;
	rig->p = *p;
	rig->robot_count = robot_count;
	if (layout(p, robot_count, &rig->cols, &rig->rows) != 0) {
		snprintf(err, len,
			 "camera: %zu cameras of %ux%u do not fit "
			 "one framebuffer",
			 robot_count, (unsigned)p->width_px,
			 (unsigned)p->band_rows);
		goto fail;
	}
	rig->fb_width = rig->cols * p->width_px;
	rig->pixels = malloc(
		(size_t)rig->fb_width * rig->rows * p->band_rows * 4);
	rig->slot_robot = calloc(robot_count, sizeof(*rig->slot_robot));
	if (!rig->pixels || !rig->slot_robot)
		goto out_of_memory;
	for (c = 0; c < COLOURS; c++) {
		camera_colour_rgb((enum scene_colour)c, rig->rgba[c]);
		rig->rgba[c][3] = 255;
	}
	camera_background_rgb(bg);
	if (rig->gl == NULL)
		rig->gl = camera_gl_create(rig->fb_width,
					   rig->rows * p->band_rows, bg, err,
					   len);
	else if (camera_gl_resize(rig->gl, rig->fb_width,
				  rig->rows * p->band_rows, bg, err, len) != 0)
		goto fail;
	if (rig->gl == NULL)
		goto fail;
	return rig;
out_of_memory:
	snprintf(err, len, "camera: out of memory");
fail:
	camera_rig_destroy(rig);
	return NULL;
}

void camera_rig_destroy(struct camera_rig *rig)
{
	if (rig == NULL)
		return;
	if (rig->gl_inherited)
		camera_gl_leave(rig->gl);
	else
		camera_gl_destroy(rig->gl);
	camera_grid_free(&rig->grid);
	camera_vbuf_free(&rig->vbuf);
	free_parts(rig);
	free(rig->pixels);
	free(rig->slot_robot);
	free(rig->boxes);
	free(rig->corners);
	free(rig);
}

static void free_parts(struct camera_rig *rig)
{
	unsigned k;

	for (k = 0; k < rig->part_cap; k++) {
		camera_vbuf_free(&rig->parts[k].vbuf);
		free(rig->parts[k].cand_robots);
		free(rig->parts[k].cand_boxes);
		free(rig->parts[k].box_seen);
	}
	free(rig->parts);
	rig->parts = NULL;
	rig->part_cap = 0;
}

/* n parts, each with room for the current static boxes; 0 or -1. */
static int make_parts(struct camera_rig *rig, unsigned n)
{
	size_t boxes = rig->box_count + 1;
	unsigned k;

	if (rig->part_cap >= n && rig->parts_box_count == rig->box_count)
		return 0;
	free_parts(rig);
	rig->parts = calloc(n, sizeof(*rig->parts));
	if (rig->parts == NULL)
		return -1;
	rig->part_cap = n;
	rig->parts_box_count = rig->box_count;
	for (k = 0; k < n; k++) {
		struct rig_part *pt = &rig->parts[k];

		pt->cand_robots = calloc(rig->robot_count,
					 sizeof(*pt->cand_robots));
		pt->cand_boxes = calloc(boxes, sizeof(*pt->cand_boxes));
		pt->box_seen = calloc(boxes, sizeof(*pt->box_seen));
		if (!pt->cand_robots || !pt->cand_boxes || !pt->box_seen) {
			free_parts(rig);
			return -1;
		}
	}
	return 0;
}

static int same_static(const struct camera_rig *rig, const struct scene *s)
{
	return rig->have_static && rig->box_count == s->box_count &&
	       rig->arena_width == s->arena_width &&
	       rig->arena_height == s->arena_height &&
	       (s->box_count == 0 ||
		memcmp(rig->boxes, s->boxes,
		       s->box_count * sizeof(*s->boxes)) == 0);
}

/* Keep a copy of the static boxes and their grid; rebuild on change. */
static int sync_static(struct camera_rig *rig, const struct scene *s)
{
	size_t n = s->box_count, b;

	if (same_static(rig, s))
		return 0;
	rig->have_static = 0;
	free_parts(rig); /* their box arrays and marks are for the old boxes */
	free(rig->boxes);
	free(rig->corners);
	rig->boxes = malloc((n + 1) * sizeof(*rig->boxes));
	rig->corners = malloc((n + 1) * sizeof(*rig->corners));
	if (!rig->boxes || !rig->corners)
		return -1;
	if (n > 0)
		memcpy(rig->boxes, s->boxes, n * sizeof(*s->boxes));
	for (b = 0; b < n; b++)
		camera_box_corners_init(&rig->corners[b], &s->boxes[b]);
	if (camera_grid_build(&rig->grid, s->arena_width, s->arena_height,
			      rig->corners, n, rig->robot_count,
			      rig->p.range_m) != 0)
		return -1;
	rig->box_count = n;
	rig->arena_width = s->arena_width;
	rig->arena_height = s->arena_height;
	rig->have_static = 1;
	return 0;
}

static const uint8_t *colour_of(const struct camera_rig *rig,
				enum scene_colour c)
{
	return rig->rgba[(unsigned)c < COLOURS ? (unsigned)c : SCENE_GREY];
}

/* Make robot i's view into strip slot with part pt's scratch; returns the
 * items it considered. */
static size_t make_camera(const struct camera_rig *rig, const struct scene *s,
			  size_t i, uint32_t slot, struct rig_part *pt)
{
	const struct scene_cylinder *self = &s->robots[i];
	const struct scene_cylinder *fixed[2] = { &s->home, &s->object };
	double near = NEAR_PLANE_M;
	struct camera_view v;
	struct camera_wedge w;
	size_t nr, nb, k, items;

	if (near > rig->p.range_m / 2.0)
		near = rig->p.range_m / 2.0;
	camera_view_init(&v, &rig->p, self, near, slot % rig->cols,
			 slot / rig->cols, rig->cols, rig->rows);
	camera_wedge_init(&w, &v);
	camera_grid_query_marked(&rig->grid, pt->box_seen, &pt->stamp, &w,
				 s->robots, i, pt->cand_robots, &nr,
				 pt->cand_boxes, &nb);
	items = nr + nb;
	for (k = 0; k < 2; k++) {
		const struct scene_cylinder *c = fixed[k];

		if (!camera_wedge_hits_circle(&w, c->x, c->y, c->radius))
			continue;
		camera_shape_cylinder(&v, c, colour_of(rig, c->colour),
				      &pt->vbuf);
		items++;
	}
	for (k = 0; k < nb; k++)
		camera_shape_box(&v, &rig->corners[pt->cand_boxes[k]],
				 rig->rgba[SCENE_GREY], &pt->vbuf);
	for (k = 0; k < nr; k++) {
		const struct scene_cylinder *r;

		r = &s->robots[pt->cand_robots[k]];
		camera_shape_cylinder(&v, r, colour_of(rig, r->colour),
				      &pt->vbuf);
	}
	return items;
}

struct render_job {
	struct camera_rig *rig;
	const struct scene *scene;
	uint8_t *lines;
};

/* Part k's cameras' triangles, into its own buffer. */
static void build_part(void *arg, unsigned k)
{
	const struct render_job *job = arg;
	struct camera_rig *rig = job->rig;
	struct rig_part *pt = &rig->parts[k];
	uint32_t slot;

	camera_vbuf_clear(&pt->vbuf);
	pt->items = 0;
	for (slot = pt->first; slot < pt->end; slot++)
		pt->items += make_camera(rig, job->scene, rig->slot_robot[slot],
					 slot, pt);
}

/* Part k's strips, each reduced to its camera's line. */
static void reduce_part(void *arg, unsigned k)
{
	const struct render_job *job = arg;
	const struct camera_rig *rig = job->rig;
	const struct camera_params *p = &rig->p;
	const struct rig_part *pt = &rig->parts[k];
	size_t line_bytes = (size_t)p->width_px * 3;
	uint32_t s;

	for (s = pt->first; s < pt->end; s++) {
		size_t x0 = (size_t)(s % rig->cols) * p->width_px;
		size_t y0 = (size_t)(s / rig->cols) * p->band_rows;

		camera_band_reduce(rig->pixels + (y0 * rig->fb_width + x0) * 4,
				   rig->fb_width, p->width_px, p->band_rows,
				   job->lines +
					   rig->slot_robot[s] * line_bytes);
	}
}

static void run_serially(unsigned parts, camera_part_fn *fn, void *arg)
{
	unsigned k;

	for (k = 0; k < parts; k++)
		fn(arg, k);
}

/* Every part's triangles after one another, in part order, into the
 * rig's buffer: the stream one part would have made. */
static int gather_parts(struct camera_rig *rig, unsigned parts)
{
	struct camera_vbuf *all = &rig->vbuf;
	size_t total = 0, at = 0;
	unsigned k;

	for (k = 0; k < parts; k++) {
		if (rig->parts[k].vbuf.failed)
			return -1;
		total += rig->parts[k].vbuf.count;
	}
	if (total > all->cap) {
		struct camera_vertex *v = realloc(all->v, total * sizeof(*v));

		if (v == NULL)
			return -1;
		all->v = v;
		all->cap = total;
	}
	for (k = 0; k < parts; k++) {
		const struct camera_vbuf *b = &rig->parts[k].vbuf;

		if (b->count > 0)
			memcpy(all->v + at, b->v, b->count * sizeof(*b->v));
		at += b->count;
	}
	all->count = total;
	all->failed = 0;
	return 0;
}

int camera_rig_render_parts(struct camera_rig *rig, const struct scene *scene,
			    const uint8_t *want, uint8_t *lines, unsigned parts,
			    camera_runner *run, void *ctx)
{
	const struct camera_params *p;
	const struct camera_vbuf *tris;
	struct render_job job;
	size_t i, items = 0;
	uint32_t slots = 0, used_rows;
	unsigned k;

	if (rig == NULL || scene == NULL || lines == NULL ||
	    scene->robot_count > rig->robot_count ||
	    (scene->robot_count > 0 && scene->robots == NULL) ||
	    (scene->box_count > 0 && scene->boxes == NULL) || parts == 0 ||
	    parts > CAMERA_MAX_PARTS)
		return -1;
	p = &rig->p;
	memset(&rig->stats, 0, sizeof(rig->stats));
	if (sync_static(rig, scene) != 0 || make_parts(rig, parts) != 0)
		return -1;
	camera_grid_place_robots(&rig->grid, scene->robots, scene->robot_count);
	for (i = 0; i < scene->robot_count; i++) {
		if (want != NULL && !want[i])
			continue;
		rig->slot_robot[slots++] = (uint32_t)i;
	}
	if (slots == 0)
		return 0;
	for (k = 0; k < parts; k++) {
		rig->parts[k].first = (uint32_t)((uint64_t)slots * k / parts);
		rig->parts[k].end =
			(uint32_t)((uint64_t)slots * (k + 1) / parts);
	}
	job.rig = rig;
	job.scene = scene;
	job.lines = lines;
	if (run != NULL && parts > 1)
		run(ctx, parts, build_part, &job);
	else
		run_serially(parts, build_part, &job);
	/* One part's buffer is the stream itself. */
	if (parts == 1)
		tris = &rig->parts[0].vbuf;
	else if (gather_parts(rig, parts) == 0)
		tris = &rig->vbuf;
	else
		return -1;
	if (tris->failed)
		return -1;
	for (k = 0; k < parts; k++)
		items += rig->parts[k].items;
	used_rows = (slots + rig->cols - 1) / rig->cols;
	if (camera_gl_draw(rig->gl, tris->v, tris->count,
			   used_rows * p->band_rows, rig->pixels) != 0)
		return -1;
	if (run != NULL && parts > 1)
		run(ctx, parts, reduce_part, &job);
	else
		run_serially(parts, reduce_part, &job);
	rig->stats.cameras = slots;
	rig->stats.candidates = items;
	rig->stats.triangles = tris->count / 3;
	return 0;
}

int camera_rig_render(struct camera_rig *rig, const struct scene *scene,
		      const uint8_t *want, uint8_t *lines)
{
	return camera_rig_render_parts(rig, scene, want, lines, 1, NULL, NULL);
}

void camera_rig_stats(const struct camera_rig *rig,
		      struct camera_rig_stats *out)
{
	if (out == NULL)
		return;
	if (rig == NULL)
		memset(out, 0, sizeof(*out));
	else
		*out = rig->stats;
}
