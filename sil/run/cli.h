/*
 * cli.h - sil_run's command line, parsed and checked before anything runs.
 */
#ifndef SIL_CLI_H
#define SIL_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* --robots at most: the scenario's SCENARIO_MAX_ROBOTS (sil_run.c checks
 * that they agree; cli.c stays free of the scenario library). */
#define CLI_MAX_ROBOTS 4096
/* --until and --snapshot-every at most: the scenario's largest time limit
 * (beyond it the step count would overflow its arithmetic). */
#define CLI_MAX_SECONDS 1e7
/* --snapshot-every at least: snapshots named by the millisecond
 * (report_snapshot_name()) then always get a file each. */
#define CLI_MIN_SNAPSHOT_EVERY_S 0.01
/* Most --set options one command line may give. */
#define CLI_MAX_SETS 128

struct cli {
	const char *scenario_path;
	int has_seed;
	uint32_t seed;
	size_t robots;         /* 0: the scenario's count */
	double until_s;        /* 0: the scenario's limit */
	double physics_step_s; /* 0: the scenario's */
	const char *out_dir;
	double snapshot_every_s;
	const char *lcm_log;
	const char *lcm_url;
	unsigned threads; /* 0: one */
	int quiet;
	int help;
	int print_params;   /* --print-params: print them, run nothing */
	int serve;          /* --serve: runs from stdin (serve.h), alone */
	const char *preset; /* --preset NAME, NULL: the scenario's */
	size_t set_count;   /* --set NAME=VALUE, in order */
	const char *sets[CLI_MAX_SETS];
};

/* --threads allows 1..this. */
#define CLI_MAX_THREADS 256ul

/*
 * Parse argv into *cli (argv's strings are borrowed). Returns 0, or -1 with
 * a one-line message in err naming the option and what is wrong with it.
 * --help sets cli->help and needs no scenario.
 */
int cli_parse(int argc, char **argv, struct cli *cli, char *err, size_t len);

/* The --help text. */
void cli_usage(FILE *to);

#endif /* SIL_CLI_H */
