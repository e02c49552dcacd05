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
		"--physics-step",
		"0.025",
		"--quiet"
	};

	(void)state;
	assert_int_equal(parse(19, argv), 0);
	assert_true(cli.physics_step_s == 0.025);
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
	assert_true(cli.physics_step_s == 0.0);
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
	const char *big_step[] = { "sil_run", "a.yaml", "--physics-step",
				   "0.2" };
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
	/* 0.1 s at most, as sim.physics_step_s (whether it divides the
	 * 50 ms tick is the scenario's check, test_scenario_errors). */
	expect_error(4, big_step, "--physics-step: '0.2' is more than 0.1 s");
	expect_error(4, snap_no_out, "--snapshot-every needs --out");
}

/* What a user types by mistake, and what the message must say. */
static void mistakes_say_what_is_allowed(void **state)
{
	const char *dash_x[] = { "sil_run", "a.yaml", "-x" };
	const char *dash_x_first[] = { "sil_run", "-x", "a.yaml" };
	const char *space_minus_seed[] = { "sil_run", "a.yaml", "--seed",
					   " -18446744073709551615" };
	const char *space_seed[] = { "sil_run", "a.yaml", "--seed", " 5" };
	const char *space_minus_robots[] = { "sil_run", "a.yaml", "--robots",
					     " -4" };
	const char *plus_robots[] = { "sil_run", "a.yaml", "--robots", "+4" };
	const char *space_until[] = { "sil_run", "a.yaml", "--until", " 5" };
	const char *minus_zero[] = { "sil_run", "a.yaml", "--until", "-0" };
	const char *many_robots[] = { "sil_run", "a.yaml", "--robots", "4097" };
	const char *huge_until[] = { "sil_run", "a.yaml", "--until", "1e17" };
	const char *huge_snap[] = { "sil_run", "a.yaml",           "--out",
				    "o",       "--snapshot-every", "1e308" };
	const char *tiny_snap[] = { "sil_run", "a.yaml",           "--out",
				    "o",       "--snapshot-every", "0.001" };

	(void)state;
	expect_error(3, dash_x, "unknown option '-x'");
	expect_error(3, dash_x_first, "unknown option '-x'");
	expect_error(4, space_minus_seed,
		     "--seed: ' -18446744073709551615' "
		     "is not a whole number from 0 to 4294967295");
	expect_error(4, space_seed, "--seed: ' 5'");
	expect_error(4, space_minus_robots, "--robots: ' -4'");
	expect_error(4, plus_robots, "--robots: '+4'");
	expect_error(4, space_until, "--until: ' 5'");
	expect_error(4, minus_zero, "--until: '-0'");
	expect_error(4, many_robots,
		     "--robots: '4097' is not a whole number "
		     "from 1 to 4096");
	expect_error(4, huge_until, "--until: '1e17' is more than 1e+07 s");
	expect_error(6, huge_snap,
		     "--snapshot-every: '1e308' is more than "
		     "1e+07 s");
	expect_error(6, tiny_snap,
		     "--snapshot-every: '0.001' is less than "
		     "0.01 s");
}

/* The largest values allowed are taken. */
static void limits_are_allowed(void **state)
{
	const char *argv[] = { "sil_run", "a.yaml",  "--robots",
			       "4096",    "--until", "1e7",
			       "--out",   "o",       "--snapshot-every",
			       "0.01",    "--seed",  "4294967295",
			       "-" };

	(void)state;
	assert_int_equal(parse(13, argv), -1); /* "-" is a second path */
	assert_int_equal(parse(12, argv), 0);
	assert_int_equal(cli.robots, 4096);
	assert_true(cli.until_s == 1e7);
	assert_true(cli.snapshot_every_s == 0.01);
	assert_int_equal(cli.seed, 4294967295u);
}

/* --serve stands alone: a request line gives a run's arguments. */
static void serve_stands_alone(void **state)
{
	const char *alone[] = { "sil_run", "--serve" };
	const char *with_scenario[] = { "sil_run", "--serve", "a.yaml" };
	const char *after_scenario[] = { "sil_run", "a.yaml", "--serve" };

	(void)state;
	assert_int_equal(parse(2, alone), 0);
	assert_true(cli.serve);
	assert_null(cli.scenario_path);
	expect_error(3, with_scenario, "--serve takes nothing else");
	expect_error(3, after_scenario, "--serve takes nothing else");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_option),
		cmocka_unit_test(defaults),
		cmocka_unit_test(help_needs_no_scenario),
		cmocka_unit_test(mistakes_are_named),
		cmocka_unit_test(mistakes_say_what_is_allowed),
		cmocka_unit_test(limits_are_allowed),
		cmocka_unit_test(firmware_options),
		cmocka_unit_test(serve_stands_alone),
	};

	return cmocka_run_group_tests_name("sil_run command line", tests, NULL,
					   NULL);
}
