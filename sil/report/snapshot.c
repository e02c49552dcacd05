/*
 * snapshot.c - report_snapshot_write() and report_overview_write().
 */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atomic_file.h"
#include "errmsg.h"
#include "png_file.h"
#include "render.h"

const char *report_snapshot_name(double time_s,
				 char name[REPORT_SNAPSHOT_NAME_MAX])
{
	long long seconds = 0;

	/* Above 1e15 s a double no longer holds whole seconds anyway. */
	if (isfinite(time_s) && time_s > 0)
		seconds = llround(fmin(time_s, 1e15));
	snprintf(name, REPORT_SNAPSHOT_NAME_MAX, "snapshot_%06lld.png",
		 seconds);
	return name;
}

static bool scene_ok(const struct scene *scene)
{
	return scene && (scene->box_count == 0 || scene->boxes) &&
	       (scene->robot_count == 0 || scene->robots);
}

static int begin(struct raster *r, const char *dir, const struct scene *scene,
		 const char *name, char *err, size_t len)
{
	if (!dir || !scene_ok(scene)) {
		report_errf(err, len, "%s: missing input", name);
		return -1;
	}
	if (render_begin(r, scene) != 0) {
		report_errf(err, len, "%s: %s", name,
			    errno == EINVAL ? "arena size not positive" :
					      strerror(errno));
		return -1;
	}
	return 0;
}

/* Time, scale bar and legend, and the pixels out of cairo. */
static int finish(struct raster *r, const struct scene *scene, bool overview,
		  const char *name, char *err, size_t len)
{
	if (render_end(r, scene, overview) != 0) {
		report_errf(err, len, "%s: %s", name, strerror(errno));
		return -1;
	}
	return 0;
}

/* Encode r into dir/name, whole. */
static int write_png(const char *dir, const char *name, const struct raster *r,
		     char *err, size_t len)
{
	struct report_file f;
	char why[200];

	if (report_file_open(&f, dir, name, err, len) != 0)
		return -1;
	if (png_file_write(f.fp, r, why, sizeof(why)) != 0) {
		report_file_discard(&f);
		report_errf(err, len, "%s: %s", f.path, why);
		return -1;
	}
	return report_file_commit(&f, err, len);
}

int report_snapshot_write(const char *dir, const struct scene *scene, char *err,
			  size_t len)
{
	char name[REPORT_SNAPSHOT_NAME_MAX];
	struct raster r;
	int ret;

	report_snapshot_name(scene ? scene->time_s : 0, name);
	if (begin(&r, dir, scene, name, err, len) != 0)
		return -1;
	render_bodies(&r, scene);
	ret = finish(&r, scene, false, name, err, len);
	if (ret == 0)
		ret = write_png(dir, name, &r, err, len);
	raster_free(&r);
	return ret;
}

int report_overview_write(const char *dir, const struct scene *scene,
			  const struct report_traj *traj,
			  const struct report_point *guides, size_t guide_count,
			  char *err, size_t len)
{
	static const char name[] = "overview.png";
	struct raster r;
	int ret;

	if (guide_count > 0 && !guides) {
		report_errf(err, len, "%s: missing input", name);
		return -1;
	}
	if (begin(&r, dir, scene, name, err, len) != 0)
		return -1;
	if (traj)
		render_path(&r, traj->object, traj->object_count);
	render_bodies(&r, scene);
	render_guide_marks(&r, guides, guide_count);
	ret = finish(&r, scene, true, name, err, len);
	if (ret == 0)
		ret = write_png(dir, name, &r, err, len);
	raster_free(&r);
	return ret;
}
