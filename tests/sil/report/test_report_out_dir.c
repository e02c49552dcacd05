/*
 * test_report_out_dir.c - report_probe_dir(), report_is_own_file(),
 * report_clean_dir(): the --out folder made ready before a run.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "report/report.h"
#include "report_test_util.h"

static void touch(const char *dir, const char *name)
{
	FILE *f = fopen(path_in(dir, name), "w");

	assert_non_null(f);
	fputs("x\n", f);
	assert_int_equal(fclose(f), 0);
}

static void own_names(void **state)
{
	static const char *const own[] = {
		"result.json",
		"object.csv",
		"overview.png",
		"replay.html",
		"run.gif",
		"robot_0.csv",
		"robot_4095.csv",
		"snapshot_000060.png",
		"snapshot_00000060.300.png",
		"result.json.tmp.1234",
		"robot_3.csv.tmp.7",
		"snapshot_00000001.000.png.tmp.42",
	};
	static const char *const not_own[] = {
		"notes.txt",           "result.json.bak",
		"robot_.csv",          "robot_x.csv",
		"robot_1.csv.old",     "robots.csv",
		"snapshot.png",        "snapshot_1a.png",
		"my_result.json",      "result.json.tmp.",
		"result.json.tmp.12x", "notes.txt.tmp.12",
		"overview.png~",       "object.csv.tmp.1.tmp.2",
		"replay.htm",          "run.gif.old",
	};
	size_t i;

	(void)state;
	for (i = 0; i < sizeof(own) / sizeof(own[0]); i++)
		if (!report_is_own_file(own[i]))
			fail_msg("'%s' should be sil_run's", own[i]);
	for (i = 0; i < sizeof(not_own) / sizeof(not_own[0]); i++)
		if (report_is_own_file(not_own[i]))
			fail_msg("'%s' is not sil_run's", not_own[i]);
}

static void clean_removes_only_own_files(void **state)
{
	const char *dir = scratch_dir("clean");
	char err[256];

	(void)state;
	touch(dir, "result.json");
	touch(dir, "robot_11.csv");
	touch(dir, "snapshot_000060.png");
	touch(dir, "robot_2.csv.tmp.99");
	touch(dir, "notes.txt");
	touch(dir, "robot_notes.csv");
	assert_int_equal(report_clean_dir(dir, err, sizeof(err)), 0);
	assert_int_equal(count_entries(dir), 2);
	assert_int_equal(access(path_in(dir, "notes.txt"), F_OK), 0);
	assert_int_equal(access(path_in(dir, "robot_notes.csv"), F_OK), 0);
}

static void clean_fails_on_a_missing_folder(void **state)
{
	char err[256];

	(void)state;
	assert_int_equal(report_clean_dir(REPORT_SCRATCH_DIR "/no/such", err,
					  sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "cannot read folder"));
	assert_non_null(strstr(err, "No such file or directory"));
}

static void probe_leaves_nothing(void **state)
{
	const char *dir = scratch_dir("probe");
	char err[256];

	(void)state;
	assert_int_equal(report_probe_dir(dir, "snapshot_00000060.300.png", err,
					  sizeof(err)),
			 0);
	assert_int_equal(count_entries(dir), 0);
}

static void probe_fails_where_nothing_can_be_written(void **state)
{
	char err[256];

	(void)state;
	assert_int_equal(report_probe_dir(REPORT_SCRATCH_DIR "/no/such",
					  "result.json", err, sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "cannot create"));
	assert_non_null(strstr(err, "result.json.tmp."));
	assert_int_equal(report_probe_dir("/proc/self", "result.json", err,
					  sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "/proc/self/result.json.tmp."));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(own_names),
		cmocka_unit_test(clean_removes_only_own_files),
		cmocka_unit_test(clean_fails_on_a_missing_folder),
		cmocka_unit_test(probe_leaves_nothing),
		cmocka_unit_test(probe_fails_where_nothing_can_be_written),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
