/*
 * khepera_fw_args.h - khepera_fw's command line, apart from the program so
 * that it can be tested (tests/korebot/test_khepera_fw_args.c). C99.
 */
#ifndef KHEPERA_FW_ARGS_H
#define KHEPERA_FW_ARGS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "kb_v4l2.h"
#include "korebot_hal.h"

struct khepera_fw_options {
	const char *i2c; /* I2C bus device */
	int camera_on;   /* 0: --no-camera */
	struct kb_v4l2_config camera;
	struct korebot_hal_config hal; /* tick, sonar mask, speed, shell */
	uint32_t seed;
	int seed_given;      /* 0: the caller picks a seed */
	uint32_t max_faults; /* faulty steps in a row that end it */
	uint64_t max_steps;  /* 0: run until a signal */
	int probe;
	int quiet;
};

enum khepera_fw_args_result {
	KHEPERA_FW_ARGS_RUN = 0,  /* *o holds a full set of options */
	KHEPERA_FW_ARGS_HELP = 1, /* --help or -h: print the usage, exit 0 */
	KHEPERA_FW_ARGS_BAD = -1  /* err says what is wrong */
};

/* The defaults every option has before the command line is read. */
struct khepera_fw_options khepera_fw_options_default(void);

/*
 * Read argv[1..argc-1] into *o, starting from the defaults. Strings in *o
 * point into argv (borrowed). On KHEPERA_FW_ARGS_BAD, err (len bytes) holds
 * one line naming the option and, if any, the value ("bad value for --tick:
 * 0"), and *o is unspecified. Numbers must be whole and in range: --tick
 * 0.001..10 s, --fov-deg 1..179, --max-speed 1..1000 mm/s, --seed and
 * --max-steps 0..2^32-1, --max-faults 1..10^6, --band-rows 1..4096,
 * --band-row 0..4095, --sonar-mask 0..31, --camera-size WxH (W up to
 * KB_V4L2_MAX_WIDTH, H up to 4096, neither 0).
 */
enum khepera_fw_args_result khepera_fw_args_parse(int argc, char **argv,
						  struct khepera_fw_options *o,
						  char *err, size_t len);

/* Print the usage text for program prog to f. */
void khepera_fw_usage(FILE *f, const char *prog);

#endif /* KHEPERA_FW_ARGS_H */
