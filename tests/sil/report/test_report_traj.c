/*
 * test_report_traj.c - trajectory samples kept in memory and written as
 * CSV files, whole.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report.h"
#include "report_test_util.h"

static void assert_file(const char *dir, const char *name, const char *expected)
{
	size_t size;
	char *text = read_whole(path_in(dir, name), &size);

	assert_non_null(text);
	assert_int_equal(size, strlen(expected));
	assert_string_equal(text, expected);
	free(text);
}

static void test_csv_content(void **state)
{
	const char *dir = scratch_dir("content");
	struct report_traj *traj = report_traj_create(3);
	char err[256] = "";
	char state_name[16];

	(void)state;
	assert_non_null(traj);
	/* The name is copied: changing the caller's buffer afterwards must
	 * not change the file. */
	snprintf(state_name, sizeof(state_name), "search");
	assert_int_equal(report_traj_add_robot(traj, 0, 0, 1.25, 2.5, 0.5,
					       state_name, false),
			 0);
	snprintf(state_name, sizeof(state_name), "XXXXXX");
	assert_int_equal(report_traj_add_robot(traj, 0, 0.1, 1.3, 2.5, -3.125,
					       "guide", true),
			 0);
	assert_int_equal(report_traj_add_robot(traj, 0, 0.2, NAN, 1, 0, NULL,
					       true),
			 0);
	assert_int_equal(report_traj_add_robot(traj, 2, 1.0 / 3.0, -0.5, 1e-7,
					       0, "odd,\"name\"", false),
			 0);
	assert_int_equal(report_traj_add_robot(traj, 2, 2, 1e39, 0, 0, "search",
					       false),
			 0);
	assert_int_equal(report_traj_add_object(traj, 0, 3, 4), 0);
	assert_int_equal(report_traj_add_object(traj, 0.5, 3.0625, INFINITY),
			 0);

	assert_int_equal(report_traj_write(traj, dir, err, sizeof(err)), 0);
	assert_string_equal(err, "");
	assert_file(dir, "robot_0.csv",
		    "t,x,y,yaw,state,guide\n"
		    "0,1.250000,2.500000,0.500000,search,0\n"
		    "0.1,1.300000,2.500000,-3.125000,guide,1\n"
		    "0.2,,1.000000,0.000000,,1\n");
	assert_file(dir, "robot_1.csv", "t,x,y,yaw,state,guide\n");
	/* A too large x becomes infinite, hence empty. */
	assert_file(dir, "robot_2.csv",
		    "t,x,y,yaw,state,guide\n"
		    "0.3333333333333333,-0.500000,0.000000,0.000000,"
		    "\"odd,\"\"name\"\"\",0\n"
		    "2,,0.000000,0.000000,search,0\n");
	assert_file(dir, "object.csv",
		    "t,x,y\n"
		    "0,3.000000,4.000000\n"
		    "0.5,3.062500,\n");
	assert_int_equal(count_entries(dir), 4);
	report_traj_destroy(traj);
}

/* Many samples grow the arrays; every one is written, in order. */
static void test_many_samples(void **state)
{
	const char *dir = scratch_dir("many");
	struct report_traj *traj = report_traj_create(1);
	const int n = 5000;
	char err[256] = "", expect[64];
	size_t size;
	char *text, *line;
	int i, rows = 0;

	(void)state;
	assert_non_null(traj);
	for (i = 0; i < n; i++) {
		assert_int_equal(report_traj_add_robot(traj, 0, i, i * 0.5, 0,
						       0, i % 2 ? "a" : "b",
						       i % 3 == 0),
				 0);
		assert_int_equal(report_traj_add_object(traj, i, 0, i), 0);
	}
	assert_int_equal(report_traj_write(traj, dir, err, sizeof(err)), 0);
	text = read_whole(path_in(dir, "robot_0.csv"), &size);
	assert_non_null(text);
	/* Lines after the header. */
	for (line = strchr(text, '\n'); line && line[1];
	     line = strchr(line + 1, '\n'))
		rows++;
	assert_int_equal(rows, n);
	snprintf(expect, sizeof(expect), "\n%d,%.6f,0.000000,0.000000,a,0\n",
		 n - 1, (n - 1) * 0.5);
	assert_non_null(strstr(text, expect));
	free(text);
	report_traj_destroy(traj);
}

/* Writing again (an interrupt after an earlier write) rewrites whole. */
static void test_rewrite(void **state)
{
	const char *dir = scratch_dir("rewrite");
	struct report_traj *traj = report_traj_create(1);
	char err[256] = "";

	(void)state;
	assert_non_null(traj);
	assert_int_equal(report_traj_add_robot(traj, 0, 0, 0, 0, 0, "s", false),
			 0);
	assert_int_equal(report_traj_write(traj, dir, err, sizeof(err)), 0);
	assert_int_equal(report_traj_add_robot(traj, 0, 1, 1, 0, 0, "s", false),
			 0);
	assert_int_equal(report_traj_write(traj, dir, err, sizeof(err)), 0);
	assert_file(dir, "robot_0.csv",
		    "t,x,y,yaw,state,guide\n"
		    "0,0.000000,0.000000,0.000000,s,0\n"
		    "1,1.000000,0.000000,0.000000,s,0\n");
	assert_file(dir, "object.csv", "t,x,y\n");
	assert_int_equal(count_entries(dir), 2);
	report_traj_destroy(traj);
}

static void test_errors(void **state)
{
	const char *dir = scratch_dir("errors");
	struct report_traj *traj = report_traj_create(2);
	char err[256] = "";

	(void)state;
	assert_non_null(traj);
	assert_int_equal(report_traj_add_robot(traj, 2, 0, 0, 0, 0, "s", false),
			 -1);
	assert_int_equal(report_traj_add_robot(NULL, 0, 0, 0, 0, 0, "s", false),
			 -1);
	assert_int_equal(report_traj_add_object(NULL, 0, 0, 0), -1);
	assert_int_equal(report_traj_write(traj, path_in(dir, "absent"), err,
					   sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "No such file or directory"));
	assert_int_equal(report_traj_write(NULL, dir, NULL, 0), -1);
	assert_int_equal(count_entries(dir), 0);
	report_traj_destroy(traj);
	report_traj_destroy(NULL);

	/* No robots at all still gives object.csv. */
	traj = report_traj_create(0);
	assert_non_null(traj);
	assert_int_equal(report_traj_write(traj, dir, err, sizeof(err)), 0);
	assert_file(dir, "object.csv", "t,x,y\n");
	report_traj_destroy(traj);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_csv_content),
		cmocka_unit_test(test_many_samples),
		cmocka_unit_test(test_rewrite),
		cmocka_unit_test(test_errors),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
