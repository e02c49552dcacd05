/*
 * test_khepera_fw_args.c - khepera_fw's command line: defaults, every
 * option read into its field, values on both sides of each range, and a
 * message naming what is wrong.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "khepera_fw_args.h"

static struct khepera_fw_options o;
static char err[128];

#define ARGV(...) ((char *[]){ "khepera_fw", __VA_ARGS__ })
#define ARGC(...) ((int)(sizeof(ARGV(__VA_ARGS__)) / sizeof(char *)))
#define PARSE(...) \
	khepera_fw_args_parse(ARGC(__VA_ARGS__), ARGV(__VA_ARGS__), &o, err, \
			      sizeof(err))

static void nothing_given_means_the_documented_defaults(void **state)
{
	char *argv[] = { "khepera_fw" };

	(void)state;
	assert_int_equal(khepera_fw_args_parse(1, argv, &o, err, sizeof(err)),
			 KHEPERA_FW_ARGS_RUN);
	assert_string_equal(o.i2c, "/dev/i2c-0");
	assert_int_equal(o.camera_on, 1);
	assert_string_equal(o.camera.device, "/dev/video0");
	assert_int_equal(o.camera.width_px, 160);
	assert_int_equal(o.camera.height_px, 120);
	assert_int_equal(o.camera.band_rows, 8);
	assert_true(o.hal.tick_s == 0.05);
	assert_int_equal(o.seed_given, 0);
	assert_int_equal(o.max_faults, 20);
	assert_int_equal(o.max_steps, 0);
	assert_int_equal(o.hal.sonar_mask, 31);
	assert_true(o.hal.max_speed_mm_s == 300.0);
	assert_int_equal(o.probe, 0);
	assert_int_equal(o.quiet, 0);
}

static void every_option_lands_in_its_field(void **state)
{
	(void)state;
	assert_int_equal(PARSE("--i2c", "/dev/i2c-3", "--camera", "/dev/v1",
			       "--camera-size", "320x240", "--band-row", "17",
			       "--band-rows", "4", "--fov-deg", "90", "--tick",
			       "0.1", "--seed", "0x10", "--max-faults", "5",
			       "--max-steps", "1000", "--max-speed", "250",
			       "--sonar-mask", "4", "--shell-green", "/g",
			       "--shell-orange", "/o", "--probe", "--quiet",
			       "--no-camera"),
			 KHEPERA_FW_ARGS_RUN);
	assert_string_equal(o.i2c, "/dev/i2c-3");
	assert_string_equal(o.camera.device, "/dev/v1");
	assert_int_equal(o.camera.width_px, 320);
	assert_int_equal(o.camera.height_px, 240);
	assert_int_equal(o.camera.band_centre_row, 17);
	assert_int_equal(o.camera.band_rows, 4);
	assert_true(o.camera.fov_rad > 1.5707f && o.camera.fov_rad < 1.5709f);
	assert_true(o.hal.tick_s == 0.1);
	assert_int_equal(o.seed, 16);
	assert_int_equal(o.seed_given, 1);
	assert_int_equal(o.max_faults, 5);
	assert_int_equal(o.max_steps, 1000);
	assert_true(o.hal.max_speed_mm_s == 250.0);
	assert_int_equal(o.hal.sonar_mask, 4);
	assert_string_equal(o.hal.shell_green_path, "/g");
	assert_string_equal(o.hal.shell_orange_path, "/o");
	assert_int_equal(o.probe, 1);
	assert_int_equal(o.quiet, 1);
	assert_int_equal(o.camera_on, 0);
}

static void help_wins_wherever_it_is(void **state)
{
	(void)state;
	assert_int_equal(PARSE("--help"), KHEPERA_FW_ARGS_HELP);
	assert_int_equal(PARSE("--quiet", "-h"), KHEPERA_FW_ARGS_HELP);
}

/* Each range's ends are accepted, one step beyond them refused. */
static void ranges_hold_at_both_ends(void **state)
{
	(void)state;
	assert_int_equal(PARSE("--tick", "0.001"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--tick", "10"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--tick", "0.0009"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--tick", "10.01"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--fov-deg", "1"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--fov-deg", "179"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--fov-deg", "180"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--max-faults", "1"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--max-faults", "0"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--max-faults", "1000000"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--max-faults", "1000001"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--sonar-mask", "31"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--sonar-mask", "32"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--band-rows", "0"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--band-row", "4095"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--band-row", "4096"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--seed", "4294967295"), KHEPERA_FW_ARGS_RUN);
	assert_int_equal(o.seed, 4294967295u);
	assert_int_equal(PARSE("--seed", "4294967296"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--camera-size", "1280x4096"),
			 KHEPERA_FW_ARGS_RUN);
	assert_int_equal(PARSE("--camera-size", "1281x10"),
			 KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--camera-size", "0x10"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--camera-size", "10x0"), KHEPERA_FW_ARGS_BAD);
}

static void malformed_values_are_refused(void **state)
{
	(void)state;
	assert_int_equal(PARSE("--seed", "-1"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--seed", "12abc"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--tick", ""), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--tick", "nan"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--camera-size", "160"), KHEPERA_FW_ARGS_BAD);
	assert_int_equal(PARSE("--camera-size",
			       "1000000000000000000000000000000x1"),
			 KHEPERA_FW_ARGS_BAD);
}

static void errors_say_what_is_wrong(void **state)
{
	(void)state;
	assert_int_equal(PARSE("--tick", "0"), KHEPERA_FW_ARGS_BAD);
	assert_string_equal(err, "bad value for --tick: 0");
	assert_int_equal(PARSE("--quiet", "--seed"), KHEPERA_FW_ARGS_BAD);
	assert_string_equal(err, "--seed needs a value");
	assert_int_equal(PARSE("--bogus", "1"), KHEPERA_FW_ARGS_BAD);
	assert_string_equal(err, "unknown option --bogus");
	assert_int_equal(PARSE("--bogus"), KHEPERA_FW_ARGS_BAD);
	assert_string_equal(err, "unknown option --bogus");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(nothing_given_means_the_documented_defaults),
		cmocka_unit_test(every_option_lands_in_its_field),
		cmocka_unit_test(help_wins_wherever_it_is),
		cmocka_unit_test(ranges_hold_at_both_ends),
		cmocka_unit_test(malformed_values_are_refused),
		cmocka_unit_test(errors_say_what_is_wrong),
	};

	return cmocka_run_group_tests_name("khepera_fw args", tests, NULL,
					   NULL);
}
