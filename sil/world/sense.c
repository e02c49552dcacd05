/*
 * sense.c - IR and sonar for every robot, from several threads at once
 * (world.h, "Sensing in parallel").
 *
 * world_read_ir() and world_read_sonar() gather a robot's neighbourhood
 * with an ODE quadtree query, which writes to the space and so cannot run
 * on two threads. Here one serial update per tick copies every geom's box
 * and buckets the robots by the cell of their centre in a uniform grid;
 * each read then gathers from that copy into its thread's own list and
 * casts with its thread's own ray. The nearest hit is a minimum over the
 * list, so neither the list's order nor anything in it that no ray can
 * reach changes a reading: the numbers are those of world_read_ir() and
 * world_read_sonar(), bit for bit.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "world_internal.h"

#define SENSE_CELL_M 1.0
#define SENSE_MAX_CELLS (1u << 20)
/* The height of world_gather_near()'s probe box, from the floor. */
#define SENSE_PROBE_TOP_M 0.1

struct sense_thread {
	dGeomID ray;
	struct world_near *sonar_near; /* within the sonar's reach */
	struct world_near *ir_near;    /* the part within the IR's reach */
};

struct world_sensing {
	struct world *w;
	unsigned thread_count;
	struct sense_thread *threads;
	size_t near_cap;

	double x0, y0, cell;
	uint32_t nx, ny;
	uint32_t *cell_start; /* nx * ny + 1: CSR of robots by cell */
	uint32_t *cell_robots;
	uint32_t *robot_cell;
	struct world_near *robot_box; /* per robot: its geom and box */
	struct world_near *fixed_box; /* object, Home, then every solid */
	size_t fixed_count;
	double half_x, half_y; /* the largest robot box's half sides */
};

int world_thread_begin(void)
{
	/* ODE's mask is an enum constant (~0, an int); the call takes unsigned. */
	const unsigned int all_data = (unsigned int)dAllocateMaskAll;

	return dAllocateODEDataForThread(all_data) ? 0 : -1;
}

void world_thread_end(void)
{
	dCleanupODEAllDataForThread();
}

void world_sensing_destroy(struct world_sensing *s)
{
	unsigned t;

	if (!s)
		return;
	for (t = 0; s->threads && t < s->thread_count; t++) {
		if (s->threads[t].ray)
			dGeomDestroy(s->threads[t].ray);
		free(s->threads[t].sonar_near);
		free(s->threads[t].ir_near);
	}
	free(s->threads);
	free(s->cell_start);
	free(s->cell_robots);
	free(s->robot_cell);
	free(s->robot_box);
	free(s->fixed_box);
	free(s);
}

static int make_grid(struct world_sensing *s)
{
	const struct scenario *sc = s->w->sc;
	double margin = sc->arena.wall_thickness + 1.0;
	double width = sc->arena.width + 2 * margin;
	double height = sc->arena.height + 2 * margin;
	double cell = SENSE_CELL_M;

	while (width / cell * (height / cell) > SENSE_MAX_CELLS)
		cell *= 2.0;
	s->cell = cell;
	s->x0 = -margin;
	s->y0 = -margin;
	s->nx = (uint32_t)ceil(width / cell);
	s->ny = (uint32_t)ceil(height / cell);
	s->cell_start = calloc((size_t)s->nx * s->ny + 1,
			       sizeof(*s->cell_start));
	return s->cell_start ? 0 : -1;
}

struct world_sensing *world_sensing_create(struct world *w,
					   unsigned thread_count)
{
	struct world_sensing *s;
	size_t robots;
	unsigned t;

	if (!w || thread_count == 0)
		return NULL;
	s = calloc(1, sizeof(*s));
	if (!s)
		return NULL;
	s->w = w;
	robots = w->robot_count ? w->robot_count : 1;
	s->fixed_count = 2 + w->solid_count;
	s->near_cap = w->robot_count + s->fixed_count;
	s->thread_count = thread_count;
	s->threads = calloc(thread_count, sizeof(*s->threads));
	s->cell_robots = calloc(robots, sizeof(*s->cell_robots));
	s->robot_cell = calloc(robots, sizeof(*s->robot_cell));
	s->robot_box = calloc(robots, sizeof(*s->robot_box));
	s->fixed_box = calloc(s->fixed_count, sizeof(*s->fixed_box));
	if (!s->threads || !s->cell_robots || !s->robot_cell || !s->robot_box ||
	    !s->fixed_box || make_grid(s))
		goto fail;
	for (t = 0; t < thread_count; t++) {
		struct sense_thread *th = &s->threads[t];

		th->ray = dCreateRay(0, 1.0);
		th->sonar_near = calloc(s->near_cap, sizeof(*th->sonar_near));
		th->ir_near = calloc(s->near_cap, sizeof(*th->ir_near));
		if (!th->ray || !th->sonar_near || !th->ir_near)
			goto fail;
		dGeomSetCategoryBits(th->ray, WORLD_CAT_RAY);
		dGeomSetCollideBits(th->ray, WORLD_CAT_SOLID);
	}
	return s;
fail:
	world_sensing_destroy(s);
	return NULL;
}

static uint32_t cell_of(double v, double origin, double cell, uint32_t n)
{
	double i = floor((v - origin) / cell);

	if (!(i > 0.0))
		return 0; /* also NaN: a lost robot still lands somewhere */
	if (i >= (double)(n - 1))
		return n - 1;
	return (uint32_t)i;
}

static void take_box(struct world_near *n, dGeomID g)
{
	n->geom = g;
	dGeomGetAABB(g, n->aabb);
	n->radius = -1.0;
}

/* An upright cylinder (robot, object, Home): also its footprint, so most
 * rays that pass it need no ODE test (ray.c). */
static void take_cylinder(struct world_near *n, dGeomID g)
{
	const dReal *p = dGeomGetPosition(g);
	dReal radius, length;

	take_box(n, g);
	dGeomCylinderGetParams(g, &radius, &length);
	n->cx = p[0];
	n->cy = p[1];
	n->radius = radius;
}

void world_sensing_update(struct world_sensing *s)
{
	struct world *w;
	size_t cells, i, c;
	uint32_t *start;

	if (!s)
		return;
	w = s->w;
	/* What the first quadtree query of a tick would do: bring every
	 * moved geom's box up to date and file it in the tree. */
	dSpaceClean(w->space);
	take_cylinder(&s->fixed_box[0], w->object.geom);
	take_cylinder(&s->fixed_box[1], w->home);
	for (i = 0; i < w->solid_count; i++)
		take_box(&s->fixed_box[2 + i], w->solids[i]);

	cells = (size_t)s->nx * s->ny;
	start = s->cell_start;
	memset(start, 0, (cells + 1) * sizeof(*start));
	s->half_x = s->half_y = 0.0;
	for (i = 0; i < w->robot_count; i++) {
		struct world_near *n = &s->robot_box[i];

		take_cylinder(n, w->robots[i].geom);
		s->half_x = fmax(s->half_x, 0.5 * (n->aabb[1] - n->aabb[0]));
		s->half_y = fmax(s->half_y, 0.5 * (n->aabb[3] - n->aabb[2]));
		c = (size_t)cell_of(0.5 * (n->aabb[2] + n->aabb[3]), s->y0,
				    s->cell, s->ny) *
			    s->nx +
		    cell_of(0.5 * (n->aabb[0] + n->aabb[1]), s->x0, s->cell,
			    s->nx);
		s->robot_cell[i] = (uint32_t)c;
		start[c + 1]++;
	}
	for (c = 0; c < cells; c++)
		start[c + 1] += start[c];
	for (i = 0; i < w->robot_count; i++)
		s->cell_robots[start[s->robot_cell[i]]++] = (uint32_t)i;
	for (c = cells; c > 0; c--)
		start[c] = start[c - 1];
	start[0] = 0;
}

/* ODE's test of two boxes (collideAABBs()): they overlap or touch. */
static int overlaps(const dReal a[6], const double b[6])
{
	return !(a[0] > b[1] || a[1] < b[0] || a[2] > b[3] || a[3] < b[2] ||
		 a[4] > b[5] || a[5] < b[4]);
}

static void probe_box(const dReal *p, double reach, double box[6])
{
	box[0] = p[0] - reach;
	box[1] = p[0] + reach;
	box[2] = p[1] - reach;
	box[3] = p[1] + reach;
	box[4] = 0.0;
	box[5] = SENSE_PROBE_TOP_M;
}

/* Everything solid but robot's own body whose box meets its sonar reach. */
static size_t gather(const struct world_sensing *s, size_t robot,
		     const double box[6], struct world_near *out)
{
	uint32_t i0, i1, j0, j1, j, k;
	size_t n = 0, f;

	i0 = cell_of(box[0] - s->half_x, s->x0, s->cell, s->nx);
	i1 = cell_of(box[1] + s->half_x, s->x0, s->cell, s->nx);
	j0 = cell_of(box[2] - s->half_y, s->y0, s->cell, s->ny);
	j1 = cell_of(box[3] + s->half_y, s->y0, s->cell, s->ny);
	for (j = j0; j <= j1; j++) {
		const uint32_t *row = s->cell_start + (size_t)j * s->nx;

		for (k = row[i0]; k < row[i1 + 1]; k++) {
			uint32_t r = s->cell_robots[k];

			if (r != robot && overlaps(s->robot_box[r].aabb, box))
				out[n++] = s->robot_box[r];
		}
	}
	for (f = 0; f < s->fixed_count; f++)
		if (overlaps(s->fixed_box[f].aabb, box))
			out[n++] = s->fixed_box[f];
	return n;
}

void world_sensing_read(struct world_sensing *s, unsigned thread, size_t robot,
			struct world_rng *rng, uint16_t ir[HAL_IR_COUNT],
			int16_t sonar_cm[HAL_SONAR_COUNT])
{
	struct sense_thread *th;
	struct world_rays rays;
	double box[6];
	const dReal *p;
	size_t n, k, m = 0;

	if (!s || thread >= s->thread_count || robot >= s->w->robot_count) {
		world_read_ir(NULL, 0, rng, ir);
		world_read_sonar(NULL, 0, rng, sonar_cm);
		return;
	}
	th = &s->threads[thread];
	p = dBodyGetPosition(s->w->robots[robot].body);
	probe_box(p, WORLD_SONAR_REACH_M, box);
	n = gather(s, robot, box, th->sonar_near);
	probe_box(p, WORLD_IR_REACH_M, box);
	for (k = 0; k < n; k++)
		if (overlaps(th->sonar_near[k].aabb, box))
			th->ir_near[m++] = th->sonar_near[k];

	rays.ray = th->ray;
	rays.near = th->ir_near;
	rays.count = m;
	world_ir_cast(s->w, &rays, robot, rng, ir);
	rays.near = th->sonar_near;
	rays.count = n;
	world_sonar_cast(s->w, &rays, robot, rng, sonar_cm);
}
