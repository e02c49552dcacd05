/*
 * khepera_fw.c - the robot program: the firmware on a Khepera III.
 *
 * The vehicle's main, in the ArduPilot manner: hal/korebot/ supplies the
 * drivers (korebot_hal) and the loop (kb_loop), firmware/ the controller,
 * and this program ties them together. It reads the command line
 * (khepera_fw_args.c), opens the korebot HAL, runs fw_init() and then
 * fw_step() every tick on an absolute CLOCK_MONOTONIC schedule, and stops
 * both motors before it exits, whether on SIGINT/SIGTERM or on a fatal HAL
 * error. docs/korebot.md.
 */
#define _POSIX_C_SOURCE 200112L

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "fw.h"
#include "kb_loop.h"
#include "kh3_dspic.h"
#include "kh3_motor.h"
#include "khepera_fw_args.h"
#include "korebot_hal.h"

/* The camera's first image: asked every 50 ms for up to a second. */
#define FIRST_FRAME_POLL_NS 50000000L
#define FIRST_FRAME_POLLS 20

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
	(void)sig;
	stop_requested = 1;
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

/* The camera's first image, waiting up to a second for it. */
static enum hal_status camera_first_frame(hal_t *hal,
					  struct hal_camera_frame *frame)
{
	const struct timespec pause = { 0, FIRST_FRAME_POLL_NS };
	enum hal_status st;
	int i;

	for (i = 0; i < FIRST_FRAME_POLLS; i++) {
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
	struct khepera_fw_options o;
	struct kb_loop_config loop;
	struct kb_loop_ops ops;
	struct korebot_hal_stats stats;
	enum kb_loop_end end;
	char err[256];
	int rc;

	switch (khepera_fw_args_parse(argc, argv, &o, err, sizeof(err))) {
	case KHEPERA_FW_ARGS_HELP:
		khepera_fw_usage(stdout, argv[0]);
		return 0;
	case KHEPERA_FW_ARGS_BAD:
		fprintf(stderr, "%s: %s\ntry %s --help\n", argv[0], err,
			argv[0]);
		return 2;
	case KHEPERA_FW_ARGS_RUN:
		break;
	}
	if (!o.seed_given)
		o.seed = host_seed();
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
