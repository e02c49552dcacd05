/*
 * khepera_fw.c - the robot program: the firmware on a Khepera III.
 *
 * Opens the korebot HAL, runs fw_init() and then fw_step() every tick on an
 * absolute CLOCK_MONOTONIC schedule, and stops both motors before it exits,
 * whether on SIGINT/SIGTERM or on a fatal HAL error. docs/korebot.md.
 */
#define _POSIX_C_SOURCE 200112L

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fw.h"
#include "kb_loop.h"
#include "kh3_dspic.h"
#include "kh3_motor.h"
#include "korebot_hal.h"

#define DEG_TO_RAD 0.017453292519943295

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
	(void)sig;
	stop_requested = 1;
}

struct options {
	const char *i2c;
	int camera_on;
	struct kb_v4l2_config camera;
	struct korebot_hal_config hal;
	uint32_t seed;
	int seed_given;
	uint32_t max_faults;
	uint64_t max_steps;
	int probe;
	int quiet;
};

static void usage(FILE *f, const char *prog)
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
"  --tick S             control period in seconds (default 0.05)\n"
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
"fatal HAL error stops them too and exits 1.\n", prog);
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

/* FNV-1a of the host name: every robot its own, reproducible seed. */
static uint32_t host_seed(void)
{
	char name[256];
	uint32_t h = 2166136261u;
	size_t i;

	if (gethostname(name, sizeof(name)) != 0)
		return 1;
	name[sizeof(name) - 1] = '\0';
	for (i = 0; name[i]; i++) {
		h ^= (uint8_t)name[i];
		h *= 16777619u;
	}
	return h ? h : 1;
}

/* 0, 1 for --help, -1 on a bad command line. */
static int parse_args(int argc, char **argv, struct options *o)
{
	unsigned long u;
	double d;
	int i;

	o->i2c = "/dev/i2c-0";
	o->camera_on = 1;
	o->camera = kb_v4l2_config_default();
	o->hal = korebot_hal_config_default();
	o->seed = 0;
	o->seed_given = 0;
	o->max_faults = 20;
	o->max_steps = 0;
	o->probe = 0;
	o->quiet = 0;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *v = i + 1 < argc ? argv[i + 1] : NULL;
		int used = 1; /* the option takes a value */

		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			return 1;
		} else if (!strcmp(a, "--no-camera")) {
			o->camera_on = 0;
			used = 0;
		} else if (!strcmp(a, "--probe")) {
			o->probe = 1;
			used = 0;
		} else if (!strcmp(a, "--quiet")) {
			o->quiet = 1;
			used = 0;
		} else if (!v) {
			fprintf(stderr, "%s: %s needs a value\n", argv[0], a);
			return -1;
		} else if (!strcmp(a, "--i2c")) {
			o->i2c = v;
		} else if (!strcmp(a, "--camera")) {
			o->camera.device = v;
		} else if (!strcmp(a, "--camera-size")) {
			if (parse_size(v, &o->camera.width_px,
				       &o->camera.height_px))
				goto bad;
		} else if (!strcmp(a, "--band-row")) {
			if (parse_ulong(v, 4095, &u))
				goto bad;
			o->camera.band_centre_row = (int32_t)u;
		} else if (!strcmp(a, "--band-rows")) {
			if (parse_ulong(v, 4096, &u) || u == 0)
				goto bad;
			o->camera.band_rows = (uint32_t)u;
		} else if (!strcmp(a, "--fov-deg")) {
			if (parse_double(v, 1.0, 179.0, &d))
				goto bad;
			o->camera.fov_rad = (float)(d * DEG_TO_RAD);
		} else if (!strcmp(a, "--tick")) {
			if (parse_double(v, 0.001, 10.0, &d))
				goto bad;
			o->hal.tick_s = d;
		} else if (!strcmp(a, "--seed")) {
			if (parse_ulong(v, 0xffffffffUL, &u))
				goto bad;
			o->seed = (uint32_t)u;
			o->seed_given = 1;
		} else if (!strcmp(a, "--max-faults")) {
			if (parse_ulong(v, 1000000UL, &u) || u == 0)
				goto bad;
			o->max_faults = (uint32_t)u;
		} else if (!strcmp(a, "--max-steps")) {
			if (parse_ulong(v, 0xffffffffUL, &u))
				goto bad;
			o->max_steps = u;
		} else if (!strcmp(a, "--max-speed")) {
			if (parse_double(v, 1.0, 1000.0, &d))
				goto bad;
			o->hal.max_speed_mm_s = d;
		} else if (!strcmp(a, "--sonar-mask")) {
			if (parse_ulong(v, KH3_SONAR_MASK_ALL, &u))
				goto bad;
			o->hal.sonar_mask = (uint8_t)u;
		} else if (!strcmp(a, "--shell-green")) {
			o->hal.shell_green_path = v;
		} else if (!strcmp(a, "--shell-orange")) {
			o->hal.shell_orange_path = v;
		} else {
			fprintf(stderr, "%s: unknown option %s\n", argv[0], a);
			return -1;
		}
		i += used;
		continue;
bad:
		fprintf(stderr, "%s: bad value for %s: %s\n", argv[0], a, v);
		return -1;
	}
	if (!o->seed_given)
		o->seed = host_seed();
	return 0;
}

/* The camera's first image, waiting up to a second for it. */
static enum hal_status camera_first_frame(hal_t *hal,
					  struct hal_camera_frame *frame)
{
	const struct timespec pause = { 0, 50000000 };
	enum hal_status st;
	int i;

	for (i = 0; i < 20; i++) {
		st = hal_camera_read(hal, frame);
		if (st != HAL_OK || frame->sequence > 0)
			return st;
		nanosleep(&pause, NULL);
	}
	return HAL_OK;
}

/* --probe: one reading of everything, for bringing a robot up. */
static int probe(hal_t *hal)
{
	const struct kb_transport *bus = korebot_hal_bus(hal);
	struct korebot_hal_stats stats;
	struct kh3_ir_reading ir, amb;
	struct kh3_sonar_reading us;
	struct hal_camera_frame frame;
	int32_t left = 0, right = 0;
	int failures = 0;
	unsigned i;

	korebot_hal_get_stats(hal, &stats);
	printf("dsPIC firmware: version %u revision %u\n",
	       (unsigned)stats.dspic_version, (unsigned)stats.dspic_revision);
	if (kh3_read_proximity(bus, &ir) == HAL_OK &&
	    kh3_read_ambient(bus, &amb) == HAL_OK) {
		for (i = 0; i < KH3_IR_TOTAL; i++)
			printf("IR %2u: proximity %4u ambient %4u\n", i + 1,
			       (unsigned)ir.value[i], (unsigned)amb.value[i]);
		printf("IR time stamp: %lu\n", (unsigned long)ir.timestamp);
	} else {
		printf("IR: read failed\n");
		failures++;
	}
	for (i = 1; i <= KH3_SONAR_COUNT; i++) {
		if (kh3_read_sonar(bus, i, &us) != HAL_OK) {
			printf("sonar %u: read failed\n", i);
			failures++;
			continue;
		}
		printf("sonar %u: %u echoes, first at %u cm\n", i,
		       (unsigned)us.echo_count,
		       (unsigned)(us.echo_count ? us.echo[0].distance_cm : 0));
	}
	if (kmot_read_position(bus, KH3_MOTOR_LEFT_ADDR, &left) != HAL_OK ||
	    kmot_read_position(bus, KH3_MOTOR_RIGHT_ADDR, &right) != HAL_OK)
		failures++;
	printf("encoders: left %ld right %ld\n", (long)left, (long)right);
	if (camera_first_frame(hal, &frame) == HAL_OK) {
		printf("camera: %u px, blobs red %u blue %u green %u orange "
		       "%u\n",
		       (unsigned)frame.width_px,
		       (unsigned)frame.blob_count[HAL_COLOUR_RED],
		       (unsigned)frame.blob_count[HAL_COLOUR_BLUE],
		       (unsigned)frame.blob_count[HAL_COLOUR_GREEN],
		       (unsigned)frame.blob_count[HAL_COLOUR_ORANGE]);
	} else {
		printf("camera: read failed\n");
		failures++;
	}
	return failures ? 1 : 0;
}

struct run {
	struct fw fw;
	hal_t *hal;
	const char *last_state;
	int quiet;
};

static int run_step(void *ctx)
{
	struct run *r = ctx;
	const char *state;
	int rc = fw_step(&r->fw, r->hal) == FW_OK ? 0 : -1;

	state = fw_state_name(&r->fw);
	if (!r->quiet && state && state != r->last_state) {
		fprintf(stderr, "khepera_fw: %.3f s %s\n", hal_time_s(r->hal),
			state);
		r->last_state = state;
	}
	return rc;
}

static int install_signals(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	/* no SA_RESTART: the tick's sleep must wake up on a signal */
	sa.sa_flags = 0;
	if (sigaction(SIGINT, &sa, NULL) || sigaction(SIGTERM, &sa, NULL))
		return -1;
	return 0;
}

int main(int argc, char **argv)
{
	static struct run run; /* struct fw is large: not on the stack */
	struct options o;
	struct kb_loop_config loop;
	struct kb_loop_ops ops;
	struct korebot_hal_stats stats;
	enum kb_loop_end end;
	char err[256];
	int rc;

	rc = parse_args(argc, argv, &o);
	if (rc > 0) {
		usage(stdout, argv[0]);
		return 0;
	}
	if (rc < 0) {
		fprintf(stderr, "try %s --help\n", argv[0]);
		return 2;
	}
	if (install_signals()) {
		perror("sigaction");
		return 1;
	}
	run.hal = korebot_hal_open(&o.hal, o.i2c,
				   o.camera_on ? &o.camera : NULL, err,
				   sizeof(err));
	if (!run.hal) {
		fprintf(stderr, "khepera_fw: %s\n", err);
		return 1;
	}
	if (o.probe) {
		rc = probe(run.hal);
		korebot_hal_destroy(run.hal);
		return rc;
	}
	if (fw_init(&run.fw, NULL, o.seed, run.hal) != FW_OK) {
		fprintf(stderr, "khepera_fw: fw_init failed\n");
		korebot_hal_destroy(run.hal);
		return 1;
	}
	run.quiet = o.quiet;
	if (!o.quiet)
		fprintf(stderr, "khepera_fw: seed %lu, tick %.3f s\n",
			(unsigned long)o.seed, hal_tick_period_s(run.hal));

	loop.tick_s = hal_tick_period_s(run.hal);
	loop.max_faults = o.max_faults;
	loop.max_steps = o.max_steps;
	ops = kb_loop_ops_monotonic(run_step, &run);
	end = kb_loop_run(run.hal, &loop, &ops, &stop_requested);

	korebot_hal_get_stats(run.hal, &stats);
	fprintf(stderr,
		"khepera_fw: %s after %lu steps (%lu sensor faults, "
		"%lu I/O errors, %lu stale reads); motors stopped\n",
		kb_loop_end_name(end), (unsigned long)run.fw.steps,
		(unsigned long)run.fw.sensor_faults,
		(unsigned long)stats.io_errors,
		(unsigned long)stats.stale_reads);
	korebot_hal_destroy(run.hal);
	return end == KB_LOOP_STOPPED || end == KB_LOOP_DONE ? 0 : 1;
}
