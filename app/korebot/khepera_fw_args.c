/*
 * khepera_fw_args.c - khepera_fw's command line (khepera_fw_args.h).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "hal.h"
#include "kh3_dspic.h"
#include "khepera_fw_args.h"

#define DEG_TO_RAD 0.017453292519943295

struct khepera_fw_options khepera_fw_options_default(void)
{
	struct khepera_fw_options o;

	o.i2c = "/dev/i2c-0";
	o.camera_on = 1;
	o.camera = kb_v4l2_config_default();
	o.hal = korebot_hal_config_default();
	o.seed = 0;
	o.seed_given = 0;
	o.max_faults = 20;
	o.max_steps = 0;
	o.probe = 0;
	o.quiet = 0;
	return o;
}

void khepera_fw_usage(FILE *f, const char *prog)
{
	/* The help text is laid out as it prints: */
	/* clang-format off */
	fprintf(f,
"usage: %s [options]\n"
"Run the Guide-Based OBP firmware on this Khepera III (KoreBot II).\n"
"\n"
"  --i2c DEV            I2C bus of the robot (default /dev/i2c-0)\n"
"  --camera DEV         V4L2 camera (default /dev/video0)\n"
"  --no-camera          run without a camera (the firmware sees nothing)\n"
"  --camera-size WxH    capture size asked of the camera (default 160x120)\n"
"  --band-row N         centre row of the band made into the line\n"
"                       (default: the middle row)\n"
"  --band-rows N        rows averaged into the line (default 8)\n"
"  --fov-deg D          camera's horizontal field of view (default 60)\n"
"  --tick S             control period in seconds (default %g)\n"
"  --seed N             random seed (default: from the host name)\n"
"  --max-faults N       faulty steps in a row that end the run (default 20)\n"
"  --max-steps N        stop after N steps (default 0: run until a signal)\n"
"  --max-speed MM_S     wheel speed at full PWM (default 300)\n"
"  --sonar-mask M       ultrasonic sensors to fire, bit 0 = left 90 deg\n"
"                       ... bit 4 = right 90 deg (default 31: all)\n"
"  --shell-green PATH   sysfs file switching the shell's green light\n"
"  --shell-orange PATH  sysfs file switching the shell's orange light\n"
"  --probe              print one reading of every sensor, then exit\n"
"  --quiet              no state changes on stderr\n"
"  --help               this text\n"
"\n"
"SIGINT or SIGTERM stops both motors and ends the program (exit 0); a\n"
"fatal HAL error stops them too and exits 1.\n", prog, HAL_TICK_DEFAULT_S);
	/* clang-format on */
}

static int parse_ulong(const char *s, unsigned long max, unsigned long *out)
{
	char *end;
	unsigned long v;

	if (!s || !*s || *s == '-')
		return -1;
	errno = 0;
	v = strtoul(s, &end, 0);
	if (errno || *end || v > max)
		return -1;
	*out = v;
	return 0;
}

static int parse_double(const char *s, double lo, double hi, double *out)
{
	char *end;
	double v;

	if (!s || !*s)
		return -1;
	errno = 0;
	v = strtod(s, &end);
	if (errno || *end || !(v >= lo && v <= hi))
		return -1;
	*out = v;
	return 0;
}

static int parse_size(const char *s, uint32_t *w, uint32_t *h)
{
	unsigned long a, b;
	char buf[32];
	char *x;

	if (!s || strlen(s) >= sizeof(buf))
		return -1;
	strcpy(buf, s);
	x = strchr(buf, 'x');
	if (!x)
		return -1;
	*x = '\0';
	if (parse_ulong(buf, KB_V4L2_MAX_WIDTH, &a) || a == 0 ||
	    parse_ulong(x + 1, 4096, &b) || b == 0)
		return -1;
	*w = (uint32_t)a;
	*h = (uint32_t)b;
	return 0;
}

/* An option with a value: 0 if it was a, -1 if its value is bad, 1 if a
 * is not one of these options. */
static int parse_valued(const char *a, const char *v,
			struct khepera_fw_options *o)
{
	unsigned long u;
	double d;

	if (!strcmp(a, "--i2c")) {
		o->i2c = v;
	} else if (!strcmp(a, "--camera")) {
		o->camera.device = v;
	} else if (!strcmp(a, "--camera-size")) {
		return parse_size(v, &o->camera.width_px, &o->camera.height_px);
	} else if (!strcmp(a, "--band-row")) {
		if (parse_ulong(v, 4095, &u))
			return -1;
		o->camera.band_centre_row = (int32_t)u;
	} else if (!strcmp(a, "--band-rows")) {
		if (parse_ulong(v, 4096, &u) || u == 0)
			return -1;
		o->camera.band_rows = (uint32_t)u;
	} else if (!strcmp(a, "--fov-deg")) {
		if (parse_double(v, 1.0, 179.0, &d))
			return -1;
		o->camera.fov_rad = (float)(d * DEG_TO_RAD);
	} else if (!strcmp(a, "--tick")) {
		if (parse_double(v, 0.001, 10.0, &d))
			return -1;
		o->hal.tick_s = d;
	} else if (!strcmp(a, "--seed")) {
		if (parse_ulong(v, 0xffffffffUL, &u))
			return -1;
		o->seed = (uint32_t)u;
		o->seed_given = 1;
	} else if (!strcmp(a, "--max-faults")) {
		if (parse_ulong(v, 1000000UL, &u) || u == 0)
			return -1;
		o->max_faults = (uint32_t)u;
	} else if (!strcmp(a, "--max-steps")) {
		if (parse_ulong(v, 0xffffffffUL, &u))
			return -1;
		o->max_steps = u;
	} else if (!strcmp(a, "--max-speed")) {
		if (parse_double(v, 1.0, 1000.0, &d))
			return -1;
		o->hal.max_speed_mm_s = d;
	} else if (!strcmp(a, "--sonar-mask")) {
		if (parse_ulong(v, KH3_SONAR_MASK_ALL, &u))
			return -1;
		o->hal.sonar_mask = (uint8_t)u;
	} else if (!strcmp(a, "--shell-green")) {
		o->hal.shell_green_path = v;
	} else if (!strcmp(a, "--shell-orange")) {
		o->hal.shell_orange_path = v;
	} else {
		return 1;
	}
	return 0;
}

enum khepera_fw_args_result khepera_fw_args_parse(int argc, char **argv,
						  struct khepera_fw_options *o,
						  char *err, size_t len)
{
	int i;

	*o = khepera_fw_options_default();
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *v = i + 1 < argc ? argv[i + 1] : NULL;
		int rc;

		if (!strcmp(a, "--help") || !strcmp(a, "-h"))
			return KHEPERA_FW_ARGS_HELP;
		if (!strcmp(a, "--no-camera")) {
			o->camera_on = 0;
			continue;
		}
		if (!strcmp(a, "--probe")) {
			o->probe = 1;
			continue;
		}
		if (!strcmp(a, "--quiet")) {
			o->quiet = 1;
			continue;
		}
		rc = v ? parse_valued(a, v, o) : 1;
		/* Last on the line: is it an option that wanted a value? (o
		 * is unspecified on failure, so trying one may change it.) */
		if (rc == 1 && !v && parse_valued(a, "", o) != 1) {
			snprintf(err, len, "%s needs a value", a);
			return KHEPERA_FW_ARGS_BAD;
		}
		if (rc == 1) {
			snprintf(err, len, "unknown option %s", a);
			return KHEPERA_FW_ARGS_BAD;
		}
		if (rc < 0) {
			snprintf(err, len, "bad value for %s: %s", a, v);
			return KHEPERA_FW_ARGS_BAD;
		}
		i++;
	}
	return KHEPERA_FW_ARGS_RUN;
}
