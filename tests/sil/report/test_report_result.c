/*
 * test_report_result.c - result.json for known inputs, nulls where values
 * are missing, and errors instead of crashes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "report/report.h"
#include "report_test_util.h"

static const struct report_point guide_points[] = {
	{ 1.5, 2.25 },
	{ 7.125, 0.5 },
};

static const struct report_robot_final finals[] = {
	{ 0, "guide", 1.5, 2.25, -1.5707963267948966, true },
	{ 1, "push", 3.0000000000000004, 0.1, 0, false },
	{ 2, NULL, NAN, 4, INFINITY, false },
};

static const double spacing[] = { 0.3 };
static const double pwm[] = { 440 };
static const double table[] = { -20000, 40000, 0.1, 2.5 };
static const struct report_param params[] = {
	{ "guide_spacing_m", 1, 1, spacing, true },
	{ "cruise_pwm", 1, 1, pwm, false },
	{ "weights", 2, 2, table, true },
};

static struct report_result known_result(void)
{
	struct report_result r = {
		.scenario = "scenarios/exp\"2\".yaml",
		.seed = 4294967295u,
		.robots = 3,
		.success = true,
		.interrupted = false,
		.sim_time_s = 812.5,
		.time_to_home_s = 812.5,
		.guide_phase_s = 300.25,
		.guide_count = 2,
		.guide_positions = guide_points,
		.wall_time_s = 4.5,
		.real_time_factor = 812.5 / 4.5,
		.robots_final = finals,
		.time_limit_s = 900,
		.physics_step_s = 0.025,
		.firmware_preset = "thesis",
		.param_count = 3,
		.params = params,
	};

	return r;
}

static const char known_json[] =
	"{\n"
	"  \"scenario\": \"scenarios/exp\\\"2\\\".yaml\",\n"
	"  \"seed\": 4294967295,\n"
	"  \"robots\": 3,\n"
	"  \"success\": true,\n"
	"  \"interrupted\": false,\n"
	"  \"sim_time_s\": 812.5,\n"
	"  \"time_to_home_s\": 812.5,\n"
	"  \"guide_phase_s\": 300.25,\n"
	"  \"guides\": {\n"
	"    \"count\": 2,\n"
	"    \"positions\": [[1.5, 2.25], [7.125, 0.5]]\n"
	"  },\n"
	"  \"wall_time_s\": 4.5,\n"
	"  \"real_time_factor\": 180.55555555555554,\n"
	"  \"robots_final\": [\n"
	"    {\"id\": 0, \"state\": \"guide\", \"x\": 1.5, \"y\": 2.25, "
	"\"yaw\": -1.5707963267948966, \"guide\": true},\n"
	"    {\"id\": 1, \"state\": \"push\", \"x\": 3.0000000000000004, "
	"\"y\": 0.1, \"yaw\": 0, \"guide\": false},\n"
	"    {\"id\": 2, \"state\": null, \"x\": null, \"y\": 4, "
	"\"yaw\": null, \"guide\": false}\n"
	"  ],\n"
	"  \"time_limit_s\": 900,\n"
	"  \"physics_step_s\": 0.025,\n"
	"  \"firmware_preset\": \"thesis\",\n"
	"  \"firmware\": {\n"
	"    \"guide_spacing_m\": 0.3,\n"
	"    \"cruise_pwm\": 440,\n"
	"    \"weights\": [\n"
	"      [-20000, 40000],\n"
	"      [0.1, 2.5]\n"
	"    ]\n"
	"  }\n"
	"}\n";

static char *write_and_read(const char *dir, const struct report_result *r)
{
	char err[256] = "";
	size_t size;
	char *text;

	assert_int_equal(report_write_result(dir, r, err, sizeof(err)), 0);
	assert_string_equal(err, "");
	text = read_whole(path_in(dir, "result.json"), &size);
	assert_non_null(text);
	assert_int_equal(strlen(text), size);
	return text;
}

static void test_known_result(void **state)
{
	const char *dir = scratch_dir("known");
	struct report_result r = known_result();
	char *text;

	(void)state;
	text = write_and_read(dir, &r);
	assert_string_equal(text, known_json);
	free(text);
	/* Only result.json, no temporary left behind. */
	assert_int_equal(count_entries(dir), 1);
}

/* The faults, last (after the firmware), only when there are some, each
 * with what its robot was doing as it began; one the run never reached
 * has nulls there. */
static void test_faults_listed(void **state)
{
	static const struct report_fault faults[] = {
		{ "death", 3, 612.25, INFINITY, true, "guide/light-and-turn",
		  true },
		{ "camera_dark", 0, 10, 20.5, true, "push/push-object", false },
		{ "death", 5, 4000, INFINITY, false, NULL, false },
	};
	const char *dir = scratch_dir("faults");
	struct report_result r = known_result();
	char *text;

	(void)state;
	r.fault_count = 3;
	r.faults = faults;
	text = write_and_read(dir, &r);
	assert_non_null(strstr(
		text,
		"\n"
		"  },\n"
		"  \"faults\": [\n"
		"    {\"kind\": \"death\", \"robot\": 3, \"from_s\": 612.25, "
		"\"until_s\": null, \"state\": \"guide/light-and-turn\", "
		"\"guide\": true},\n"
		"    {\"kind\": \"camera_dark\", \"robot\": 0, \"from_s\": 10, "
		"\"until_s\": 20.5, \"state\": \"push/push-object\", "
		"\"guide\": false},\n"
		"    {\"kind\": \"death\", \"robot\": 5, \"from_s\": 4000, "
		"\"until_s\": null, \"state\": null, \"guide\": null}\n"
		"  ]\n"
		"}\n"));
	free(text);
	r.faults = NULL; /* announced but missing: refused */
	assert_int_equal(report_write_result(dir, &r, NULL, 0), -1);
}

static void test_nulls_when_not_reached(void **state)
{
	const char *dir = scratch_dir("nulls");
	struct report_result r = {
		.scenario = "s.yaml",
		.seed = 1,
		.robots = 0,
		.success = false,
		.interrupted = true,
		.sim_time_s = 10,
		.time_to_home_s = 10, /* ignored: not a success */
		.guide_phase_s = 3,   /* ignored: no guides */
		.guide_count = 0,
		.wall_time_s = NAN,
		.real_time_factor = INFINITY,
		.time_limit_s = 10,
		.physics_step_s = 0.01,
	};
	char *text;

	(void)state;
	text = write_and_read(dir, &r);
	assert_string_equal(text,
			    "{\n"
			    "  \"scenario\": \"s.yaml\",\n"
			    "  \"seed\": 1,\n"
			    "  \"robots\": 0,\n"
			    "  \"success\": false,\n"
			    "  \"interrupted\": true,\n"
			    "  \"sim_time_s\": 10,\n"
			    "  \"time_to_home_s\": null,\n"
			    "  \"guide_phase_s\": null,\n"
			    "  \"guides\": {\n"
			    "    \"count\": 0,\n"
			    "    \"positions\": []\n"
			    "  },\n"
			    "  \"wall_time_s\": null,\n"
			    "  \"real_time_factor\": null,\n"
			    "  \"robots_final\": [],\n"
			    "  \"time_limit_s\": 10,\n"
			    "  \"physics_step_s\": 0.01,\n"
			    "  \"firmware_preset\": null,\n"
			    "  \"firmware\": {}\n"
			    "}\n");
	free(text);

	/* A success whose time is not finite is null as well. */
	r.success = true;
	r.time_to_home_s = NAN;
	text = write_and_read(dir, &r);
	assert_non_null(strstr(text, "\"time_to_home_s\": null,\n"));
	free(text);
}

/* Same inputs but wall time: only the two wall-time lines may differ. */
static void test_only_wall_time_varies(void **state)
{
	const char *dir = scratch_dir("determinism");
	struct report_result r = known_result();
	char *a, *b, *la, *lb;

	(void)state;
	a = write_and_read(dir, &r);
	r.wall_time_s = 9.25;
	r.real_time_factor = r.sim_time_s / r.wall_time_s;
	b = write_and_read(dir, &r);
	assert_string_not_equal(a, b);
	la = strstr(a, "  \"wall_time_s\"");
	lb = strstr(b, "  \"wall_time_s\"");
	assert_non_null(la);
	assert_non_null(lb);
	/* Everything before the wall time and from robots_final on agrees. */
	assert_int_equal(la - a, lb - b);
	assert_memory_equal(a, b, (size_t)(la - a));
	assert_string_equal(strstr(a, "  \"robots_final\""),
			    strstr(b, "  \"robots_final\""));
	free(a);
	free(b);
}

static void test_missing_folder(void **state)
{
	const char *dir = scratch_dir("missing");
	struct report_result r = known_result();
	char err[256] = "";

	(void)state;
	assert_int_equal(report_write_result(path_in(dir, "no/such"), &r, err,
					     sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "No such file or directory"));
	assert_int_equal(count_entries(dir), 0);
}

static void test_bad_arguments(void **state)
{
	const char *dir = scratch_dir("bad");
	struct report_result r = known_result();
	char err[256] = "";

	(void)state;
	assert_int_equal(report_write_result(dir, NULL, err, sizeof(err)), -1);
	assert_string_not_equal(err, "");
	assert_int_equal(report_write_result(NULL, &r, NULL, 0), -1);
	r.robots_final = NULL;
	assert_int_equal(report_write_result(dir, &r, NULL, 0), -1);
	r = known_result();
	r.guide_positions = NULL;
	assert_int_equal(report_write_result(dir, &r, NULL, 0), -1);
	assert_int_equal(count_entries(dir), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_known_result),
		cmocka_unit_test(test_faults_listed),
		cmocka_unit_test(test_nulls_when_not_reached),
		cmocka_unit_test(test_only_wall_time_varies),
		cmocka_unit_test(test_missing_folder),
		cmocka_unit_test(test_bad_arguments),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
