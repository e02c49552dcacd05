/*
 * test_cli.c - sil_run's command line: every option, every mistake.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "cli.h"

static struct cli cli;
static char err[256];

static int parse(int argc, const char **argv)
{
	err[0] = '\0';
	return cli_parse(argc, (char **)argv, &cli, err, sizeof(err));
}

static void every_option(void **state)
{
	const char *argv[] = {
		"sil_run",
		"scenarios/exp2.yaml",
		"--seed",
		"7",
		"--robots",
		"6",
		"--until",
		"90.5",
		"--out",
		"o",
		"--snapshot-every",
		"30",
		"--lcm-log",
		"l.log",
		"--lcm-url",
		"memq://",
		"--quiet"
	};

	(void)state;
	assert_int_equal(parse(17, argv), 0);
	assert_string_equal(cli.scenario_path, "scenarios/exp2.yaml");
	assert_true(cli.has_seed);
	assert_int_equal(cli.seed, 7);
	assert_int_equal(cli.robots, 6);
	assert_true(cli.until_s == 90.5);
	assert_string_equal(cli.out_dir, "o");
	assert_true(cli.snapshot_every_s == 30.0);
	assert_string_equal(cli.lcm_log, "l.log");
	assert_string_equal(cli.lcm_url, "memq://");
	assert_true(cli.quiet);
}

static void defaults(void **state)
{
	const char *argv[] = { "sil_run", "x.yaml" };

	(void)state;
	assert_int_equal(parse(2, argv), 0);
	assert_false(cli.has_seed);
	assert_int_equal(cli.robots, 0);
	assert_true(cli.until_s == 0.0);
	assert_null(cli.out_dir);
	assert_false(cli.quiet);
}

static void help_needs_no_scenario(void **state)
{
	const char *argv[] = { "sil_run", "--help" };

	(void)state;
	assert_int_equal(parse(2, argv), 0);
	assert_true(cli.help);
}

static void expect_error(int argc, const char **argv, const char *needle)
{
	assert_int_equal(parse(argc, argv), -1);
	if (strstr(err, needle) == NULL)
		fail_msg("message '%s' lacks '%s'", err, needle);
}

static void firmware_options(void **state)
{
	const char *argv[] = {
		"sil_run",        "exp.yaml",          "--set",
		"cruise_pwm=300", "--preset",          "thesis",
		"--set",          "guide_spacing_m=3", "--print-params"
	};
	const char *no_value[] = { "sil_run", "exp.yaml", "--set",
				   "cruise_pwm" };
	const char *no_name[] = { "sil_run", "exp.yaml", "--set", "=3" };

	(void)state;
	assert_int_equal(parse(9, argv), 0);
	assert_int_equal(cli.set_count, 2);
	assert_string_equal(cli.sets[0], "cruise_pwm=300");
	assert_string_equal(cli.sets[1], "guide_spacing_m=3");
	assert_string_equal(cli.preset, "thesis");
	assert_int_equal(cli.print_params, 1);
	expect_error(4, no_value,
		     "--set: expected NAME=VALUE, not "
		     "'cruise_pwm'");
	expect_error(4, no_name, "--set: expected NAME=VALUE");
}

static void mistakes_are_named(void **state)
{
	const char *none[] = { "sil_run" };
	const char *two[] = { "sil_run", "a.yaml", "b.yaml" };
	const char *unknown[] = { "sil_run", "a.yaml", "--speed", "2" };
	const char *missing[] = { "sil_run", "a.yaml", "--seed" };
	const char *word[] = { "sil_run", "a.yaml", "--seed", "abc" };
	const char *negative[] = { "sil_run", "a.yaml", "--seed", "-3" };
	const char *zero_robots[] = { "sil_run", "a.yaml", "--robots", "0" };
	const char *bad_until[] = { "sil_run", "a.yaml", "--until", "-1" };
	const char *nan_until[] = { "sil_run", "a.yaml", "--until", "nan" };
	const char *snap_no_out[] = { "sil_run", "a.yaml", "--snapshot-every",
				      "10" };

	(void)state;
	expect_error(1, none, "no scenario");
	expect_error(3, two, "one scenario only");
	expect_error(4, unknown, "unknown option '--speed'");
	expect_error(3, missing, "--seed needs a value");
	expect_error(4, word, "--seed: 'abc'");
	expect_error(4, negative, "--seed: '-3'");
	expect_error(4, zero_robots, "--robots");
	expect_error(4, bad_until, "--until: '-1'");
	expect_error(4, nan_until, "--until: 'nan'");
	expect_error(4, snap_no_out, "--snapshot-every needs --out");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_option),
		cmocka_unit_test(defaults),
		cmocka_unit_test(help_needs_no_scenario),
		cmocka_unit_test(mistakes_are_named),
		cmocka_unit_test(firmware_options),
	};

	return cmocka_run_group_tests_name("sil_run command line", tests, NULL,
					   NULL);
}
