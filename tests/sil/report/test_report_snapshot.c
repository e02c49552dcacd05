/*
 * test_report_snapshot.c - top-down PNG snapshots and the overview: read
 * back with libpng, sizes, colours at known places, same scene same bytes,
 * errors on the way out of libpng.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "report/png_file.h"
#include "report/render.h"
#include "report/report.h"
#include "report_test_util.h"

/* The colours report.h documents. */
#define OUTSIDE 255, 255, 255
#define FLOOR 220, 220, 220
#define WALL 80, 80, 80
#define HOME 220, 30, 30
#define OBJECT 30, 80, 220
#define ROBOT 40, 170, 60
#define GUIDE 255, 150, 20
#define RING 170, 90, 0
#define TICK 20, 20, 20
#define PATH 0, 0, 120

#define PI 3.14159265358979323846

struct image {
	unsigned width, height;
	uint8_t *rgb;
};

static const struct scene_box test_boxes[] = {
	{ 2.0, 3.5, 1.0, 0.1, 0.2, 0 },      /* a straight wall */
	{ 3.5, 1.0, 0.6, 0.1, 0.2, PI / 4 }, /* a diagonal one */
};

static struct scene_cylinder test_robots[] = {
	{ 2.0, 1.0, 0.064, 0.07, 0, SCENE_GREEN },
	{ 1.5, 2.0, 0.064, 0.07, PI / 2, SCENE_ORANGE },
};

/*
 * A 4 m x 4 m arena. With 0.1 m margins it is 4.2 m across, drawn 800 px
 * wide (the least width), so 800 / 4.2 px per metre: world (x, y) falls in
 * pixel ((x + 0.1) * S, 800 - (y + 0.1) * S), and the legend strip starts
 * at row 800.
 */
#define S (800.0 / 4.2)
#define U(x) ((unsigned)(((x) + 0.1) * S))
#define V(y) ((unsigned)(800 - ((y) + 0.1) * S))

static struct scene test_scene(void)
{
	struct scene s = {
		.arena_width = 4,
		.arena_height = 4,
		.boxes = test_boxes,
		.box_count = 2,
		.home = { 0.5, 0.5, 0.25, 0.1, 0, SCENE_RED },
		.object = { 3.0, 2.5, 0.225, 0.2, 0, SCENE_BLUE },
		.robots = test_robots,
		.robot_count = 2,
		.time_s = 12.4,
	};

	return s;
}

static struct image read_png(const char *path)
{
	struct image im = { 0, 0, NULL };
	png_image png;

	memset(&png, 0, sizeof(png));
	png.version = PNG_IMAGE_VERSION;
	assert_true(png_image_begin_read_from_file(&png, path));
	/* The file itself is 8-bit RGB, nothing to convert. */
	assert_int_equal(png.format, PNG_FORMAT_RGB);
	im.width = png.width;
	im.height = png.height;
	im.rgb = malloc(PNG_IMAGE_SIZE(png));
	assert_non_null(im.rgb);
	assert_true(png_image_finish_read(&png, NULL, im.rgb, 0, NULL));
	return im;
}

static void assert_pixel(const struct image *im, unsigned i, unsigned j, int r,
			 int g, int b)
{
	const uint8_t *p;

	assert_true(i < im->width && j < im->height);
	p = im->rgb + 3 * ((size_t)j * im->width + i);
	if (p[0] != r || p[1] != g || p[2] != b)
		fail_msg("pixel (%u, %u) is (%d, %d, %d), not (%d, %d, %d)", i,
			 j, p[0], p[1], p[2], r, g, b);
}

/* Pixels of colour r, g, b in the rectangle [i0, i1) x [j0, j1). */
static unsigned count_colour(const struct image *im, unsigned i0, unsigned j0,
			     unsigned i1, unsigned j1, int r, int g, int b)
{
	unsigned i, j, n = 0;

	for (j = j0; j < j1 && j < im->height; j++) {
		for (i = i0; i < i1 && i < im->width; i++) {
			const uint8_t *p = im->rgb +
					   3 * ((size_t)j * im->width + i);

			n += p[0] == r && p[1] == g && p[2] == b;
		}
	}
	return n;
}

static void test_snapshot_content(void **state)
{
	const char *dir = scratch_dir("content");
	struct scene s = test_scene();
	char err[256] = "";
	struct image im;

	(void)state;
	assert_int_equal(report_snapshot_write(dir, &s, err, sizeof(err)), 0);
	assert_string_equal(err, "");
	assert_int_equal(count_entries(dir), 1);
	im = read_png(path_in(dir, "snapshot_000012.png"));
	assert_int_equal(im.width, 800);
	/* The floor, then a strip of at least time and one legend row. */
	assert_true(im.height >= 800 + 2 * 24);

	assert_pixel(&im, U(0.5), V(0.5), HOME);
	assert_pixel(&im, U(3.0), V(2.5), OBJECT);
	assert_pixel(&im, 2, 2, OUTSIDE); /* the margin */
	assert_pixel(&im, 797, 797, OUTSIDE);
	assert_pixel(&im, U(1.0), V(3.0), FLOOR);
	assert_pixel(&im, U(2.0), V(3.5), WALL);
	assert_pixel(&im, U(3.7), V(1.2), WALL);  /* on the diagonal */
	assert_pixel(&im, U(3.7), V(0.8), FLOOR); /* beside it */

	/* The robot at (2, 1), 12 px in radius, heads along +x: the tick
	 * runs from its centre to the right, not to the left. */
	assert_pixel(&im, U(2.0) - 6, V(1.0), ROBOT);
	assert_pixel(&im, U(2.0) + 6, V(1.0), TICK);
	assert_pixel(&im, U(2.0) + 13, V(1.0), TICK); /* beyond the rim */
	assert_pixel(&im, U(2.0) - 15, V(1.0), FLOOR);

	/* The guide at (1.5, 2) heads along +y (up), inside its ring. */
	assert_pixel(&im, U(1.5) - 6, V(2.0), GUIDE);
	assert_pixel(&im, U(1.5), V(2.0) - 8, TICK);
	assert_pixel(&im, U(1.5), V(2.0) + 6, GUIDE); /* behind: no tick */
	assert_pixel(&im, U(1.5) + 15, V(2.0), RING);

	/* The strip: text (black) in the time's place on the left, the
	 * scale bar on the right, the legend's robot and guide below. */
	assert_true(count_colour(&im, 0, 800, 300, 830, 0, 0, 0) > 50);
	assert_true(count_colour(&im, 600, 800, 800, 830, 0, 0, 0) > 100);
	assert_true(count_colour(&im, 0, 830, 800, im.height, ROBOT) > 20);
	assert_true(count_colour(&im, 0, 830, 800, im.height, GUIDE) > 20);
	/* No path in the legend of a snapshot (nothing drew one). */
	assert_int_equal(count_colour(&im, 0, 800, 800, im.height, PATH), 0);
	free(im.rgb);
}

static void test_same_scene_same_bytes(void **state)
{
	char a_dir[4096], b_dir[4096], err[256] = "";
	struct scene s = test_scene();
	size_t a_size, b_size, c_size;
	char *a, *b, *c;

	(void)state;
	snprintf(a_dir, sizeof(a_dir), "%s", scratch_dir("same_a"));
	snprintf(b_dir, sizeof(b_dir), "%s", scratch_dir("same_b"));
	assert_int_equal(report_snapshot_write(a_dir, &s, err, sizeof(err)), 0);
	assert_int_equal(report_snapshot_write(b_dir, &s, err, sizeof(err)), 0);
	a = read_whole(path_in(a_dir, "snapshot_000012.png"), &a_size);
	b = read_whole(path_in(b_dir, "snapshot_000012.png"), &b_size);
	assert_non_null(a);
	assert_non_null(b);
	assert_int_equal(a_size, b_size);
	assert_memory_equal(a, b, a_size);

	/* A robot turned a little is a different picture. */
	test_robots[0].yaw = 0.5;
	assert_int_equal(report_snapshot_write(b_dir, &s, err, sizeof(err)), 0);
	test_robots[0].yaw = 0;
	c = read_whole(path_in(b_dir, "snapshot_000012.png"), &c_size);
	assert_non_null(c);
	assert_true(c_size != a_size || memcmp(a, c, a_size) != 0);
	free(a);
	free(b);
	free(c);
}

/* A large arena is scaled down so that its longer side is 1600 px. */
static void test_size_cap(void **state)
{
	const char *dir = scratch_dir("cap");
	struct scene s = test_scene();
	char err[256] = "";
	struct image im;

	(void)state;
	s.arena_width = 30;
	s.arena_height = 20;
	s.time_s = 3599.6;
	assert_int_equal(report_snapshot_write(dir, &s, err, sizeof(err)), 0);
	im = read_png(path_in(dir, "snapshot_003600.png"));
	assert_int_equal(im.width, 1600);
	/* 20.2 m * 1600 / 30.2 m = 1070.2, up, then the strip. */
	assert_true(im.height > 1071 + 2 * 24);
	assert_pixel(&im, 800, 1070, OUTSIDE); /* the bottom margin */
	assert_pixel(&im, 800, 1071, WALL);    /* the strip's top rule */
	free(im.rgb);
}

static void test_overview(void **state)
{
	const char *dir = scratch_dir("overview");
	struct report_traj *traj = report_traj_create(0);
	const struct report_point guides[] = { { 1.0, 1.0 } };
	struct scene s = test_scene();
	char err[256] = "";
	struct image im;
	int k;

	(void)state;
	assert_non_null(traj);
	/* The object went along y = 3 from x = 0.6 to 2.6 (steps below a
	 * pixel included). */
	for (k = 0; k <= 200; k++)
		assert_int_equal(report_traj_add_object(traj, k, 0.6 + k * 0.01,
							3.0),
				 0);
	assert_int_equal(report_overview_write(dir, &s, traj, guides, 1, err,
					       sizeof(err)),
			 0);
	assert_int_equal(count_entries(dir), 1);
	im = read_png(path_in(dir, "overview.png"));
	assert_int_equal(im.width, 800);
	assert_pixel(&im, U(1.6), V(3.0), PATH);
	assert_pixel(&im, U(0.6) + 1, V(3.0), PATH); /* the start */
	assert_pixel(&im, U(2.6) - 1, V(3.0), PATH); /* the end */
	assert_pixel(&im, U(1.6), V(3.0) + 4, FLOOR);
	assert_pixel(&im, U(2.6) + 4, V(3.0), FLOOR); /* not beyond the end */
	assert_pixel(&im, U(1.0) + 15, V(1.0), RING); /* guide mark at (1, 1) */
	assert_pixel(&im, U(1.0), V(1.0), FLOOR);
	assert_pixel(&im, U(3.0), V(2.5), OBJECT); /* the scene on top */
	assert_pixel(&im, U(0.5), V(0.5), HOME);
	/* The overview's legend has the path. */
	assert_true(count_colour(&im, 0, 830, 800, im.height, PATH) > 10);
	free(im.rgb);

	/* Without trajectory or guides it is just the scene. */
	assert_int_equal(report_overview_write(dir, &s, NULL, NULL, 0, err,
					       sizeof(err)),
			 0);
	report_traj_destroy(traj);
}

static void test_names(void **state)
{
	char name[REPORT_SNAPSHOT_NAME_MAX];

	(void)state;
	assert_string_equal(report_snapshot_name(0, name),
			    "snapshot_000000.png");
	assert_string_equal(report_snapshot_name(59.6, name),
			    "snapshot_000060.png");
	assert_string_equal(report_snapshot_name(119.999999, name),
			    "snapshot_000120.png");
	assert_string_equal(report_snapshot_name(-3, name),
			    "snapshot_000000.png");
	assert_string_equal(report_snapshot_name(NAN, name),
			    "snapshot_000000.png");
	assert_string_equal(report_snapshot_name(1234567, name),
			    "snapshot_1234567.png");
	assert_string_equal(report_snapshot_name(INFINITY, name),
			    "snapshot_000000.png");
	assert_string_equal(report_snapshot_name(1e300, name),
			    "snapshot_1000000000000000.png");
}

static void test_errors(void **state)
{
	const char *dir = scratch_dir("errors");
	struct scene s = test_scene();
	char err[256] = "";

	(void)state;
	assert_int_equal(report_snapshot_write(path_in(dir, "absent"), &s, err,
					       sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "No such file or directory"));

	s.arena_width = 0;
	assert_int_equal(report_snapshot_write(dir, &s, err, sizeof(err)), -1);
	s.arena_width = NAN;
	assert_int_equal(report_snapshot_write(dir, &s, err, sizeof(err)), -1);
	s = test_scene();
	s.robots = NULL;
	assert_int_equal(report_snapshot_write(dir, &s, err, sizeof(err)), -1);
	assert_int_equal(report_snapshot_write(dir, NULL, err, sizeof(err)),
			 -1);
	s = test_scene();
	assert_int_equal(report_overview_write(dir, &s, NULL, NULL, 1, err,
					       sizeof(err)),
			 -1);
	assert_int_equal(count_entries(dir), 0);
}

/* libpng's own write error (every write to /dev/full fails) comes back
 * through its longjmp as an error; under ASan this also shows that the
 * jump leaks nothing. */
static void test_libpng_write_error(void **state)
{
	struct scene s = test_scene();
	char err[256] = "";
	struct raster r;
	FILE *fp;

	(void)state;
	fp = fopen("/dev/full", "wb");
	if (!fp)
		skip();
	assert_int_equal(setvbuf(fp, NULL, _IONBF, 0), 0);
	assert_int_equal(render_begin(&r, &s), 0);
	render_bodies(&r, &s);
	assert_int_equal(render_end(&r, &s, false), 0);
	assert_int_equal(png_file_write(fp, &r, err, sizeof(err)), -1);
	assert_non_null(strstr(err, "libpng: Write Error"));
	raster_free(&r);
	fclose(fp);
}

/* A full disk while the PNG is written: an error, no file, no temporary. */
static void test_snapshot_short_write(void **state)
{
	const char *dir = scratch_dir("short");
	struct scene s = test_scene();
	struct rlimit saved, small;
	void (*old_handler)(int);
	char err[256] = "";
	int ret;

	(void)state;
	assert_int_equal(getrlimit(RLIMIT_FSIZE, &saved), 0);
	small = saved;
	small.rlim_cur = 100;
	old_handler = signal(SIGXFSZ, SIG_IGN);
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
	ret = report_snapshot_write(dir, &s, err, sizeof(err));
	assert_int_equal(setrlimit(RLIMIT_FSIZE, &saved), 0);
	signal(SIGXFSZ, old_handler);
	assert_int_equal(ret, -1);
	assert_non_null(strstr(err, "snapshot_000012.png"));
	assert_int_equal(count_entries(dir), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_snapshot_content),
		cmocka_unit_test(test_same_scene_same_bytes),
		cmocka_unit_test(test_size_cap),
		cmocka_unit_test(test_overview),
		cmocka_unit_test(test_names),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_libpng_write_error),
		cmocka_unit_test(test_snapshot_short_write),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
