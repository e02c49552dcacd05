/*
 * cli.c - see cli.h.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_usage(FILE *to)
{
	fputs("usage: sil_run SCENARIO.yaml [options]\n"
	      "       sil_run --serve\n"
	      "\n"
	      "Runs the Guide-Based OBP firmware, one instance per robot, in the\n"
	      "scenario's ODE world with rendered line cameras and an LCM sensor\n"
	      "bus, until the object touches Home or the time limit.\n"
	      "\n"
	      "options:\n"
	      "  --seed N             random seed (default: the scenario's)\n"
	      "  --robots N           number of robots, 1 to 4096\n"
	      "                       (default: the scenario's)\n"
	      "  --until SIM_SECONDS  stop at this simulated time, at most\n"
	      "                       1e7 s (default: the scenario's limit)\n"
	      "  --out DIR            write per-robot CSV trajectories,\n"
	      "                       object.csv, replay.html (open it in a\n"
	      "                       browser to watch the run) and, last,\n"
	      "                       result.json into DIR (removing the files\n"
	      "                       of an earlier run there, nothing else)\n"
	      "  --snapshot-every S   with --out: a top-down PNG every S\n"
	      "                       simulated seconds (0.01 to 1e7),\n"
	      "                       DIR/run.gif of them all, and\n"
	      "                       DIR/overview.png at the end\n"
	      "  --lcm-log FILE       also write every sensor message to an LCM\n"
	      "                       event log (lcm-logplayer, lcm-spy)\n"
	      "  --lcm-url URL        LCM provider (default memq://, in-process)\n"
	      "  --preset NAME        firmware parameters start from preset NAME\n"
	      "                       (default, thesis; see docs/firmware.md)\n"
	      "                       instead of the scenario's; fields the\n"
	      "                       scenario sets are kept\n"
	      "  --set NAME=VALUE     set one firmware parameter (a field of\n"
	      "                       struct fw_params), after the scenario's\n"
	      "                       firmware section; repeatable. The weights:\n"
	      "                       braitenberg_weights=[[m1,m2],...] (9 rows)\n"
	      "  --print-params       print the firmware parameters the run would\n"
	      "                       use, as result.json records them (JSON),\n"
	      "                       and exit without running\n"
	      "  --physics-step S     physics step in seconds instead of the\n"
	      "                       scenario's sim.physics_step_s; it must\n"
	      "                       divide the 0.05 s firmware tick (0.05,\n"
	      "                       0.025, 0.01, ...). It changes the run\n"
	      "                       (docs/performance.md)\n"
	      "  --threads N          sense, draw the cameras' geometry and run\n"
	      "                       the firmware on N threads (default 1);\n"
	      "                       the result is the same for every N; pays\n"
	      "                       from a few hundred robots\n"
	      "  --quiet              no progress line\n"
	      "  --serve              run one run per line of stdin, each line\n"
	      "                       LOG, then the run's arguments, separated\n"
	      "                       by tabs; each runs in a child forked from\n"
	      "                       one process that loaded OSMesa once, its\n"
	      "                       output appended to LOG (empty: stderr),\n"
	      "                       with the result it would have alone; one\n"
	      "                       line on stdout per run: its exit status,\n"
	      "                       or minus the signal that ended it\n"
	      "                       (sil_campaign's warm start)\n"
	      "  --help               this text\n"
	      "\n"
	      "exit status: 0 the object reached Home, 1 the time limit came\n"
	      "first, 2 bad usage or a bad scenario, 3 the run failed (rendering,\n"
	      "LCM or output files), 130 interrupted (results still written).\n",
	      to);
}

/* strtoul() and strtod() skip leading blanks and take a sign: a value
 * must start with a digit (or a '.') to be read as what it looks like. */
static int starts_as_number(const char *s)
{
	return isdigit((unsigned char)s[0]) ||
	       (s[0] == '.' && isdigit((unsigned char)s[1]));
}

static int parse_count(const char *opt, const char *s, unsigned long lo,
		       unsigned long hi, unsigned long *out, char *err,
		       size_t len)
{
	char *end;
	unsigned long v;

	errno = 0;
	v = strtoul(s, &end, 10);
	if (!isdigit((unsigned char)s[0]) || *end != '\0' || errno != 0 ||
	    v < lo || v > hi) {
		snprintf(err, len,
			 "%s: '%s' is not a whole number from %lu to %lu", opt,
			 s, lo, hi);
		return -1;
	}
	*out = v;
	return 0;
}

static int parse_seconds(const char *opt, const char *s, double lo, double hi,
			 double *out, char *err, size_t len)
{
	char *end;
	double v;

	errno = 0;
	v = strtod(s, &end);
	if (!starts_as_number(s) || *end != '\0' || errno != 0 ||
	    !isfinite(v) || v <= 0.0) {
		snprintf(err, len,
			 "%s: '%s' is not a positive number of seconds", opt,
			 s);
		return -1;
	}
	if (v < lo || v > hi) {
		snprintf(err, len, "%s: '%s' is %s than %g s, the %s allowed",
			 opt, s, v < lo ? "less" : "more", v < lo ? lo : hi,
			 v < lo ? "least" : "most");
		return -1;
	}
	*out = v;
	return 0;
}

int cli_parse(int argc, char **argv, struct cli *cli, char *err, size_t len)
{
	unsigned long n;
	int i;

	memset(cli, 0, sizeof(*cli));
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *v = i + 1 < argc ? argv[i + 1] : NULL;

		if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
			cli->help = 1;
			return 0;
		}
		if (strcmp(a, "--print-params") == 0) {
			cli->print_params = 1;
			continue;
		}
		if (strcmp(a, "--quiet") == 0) {
			cli->quiet = 1;
			continue;
		}
		if (strcmp(a, "--serve") == 0) {
			cli->serve = 1;
			continue;
		}
		/* "-" alone may name a file; any other dash is an option. */
		if (a[0] != '-' || a[1] == '\0') {
			if (cli->scenario_path != NULL) {
				snprintf(err, len,
					 "one scenario only: '%s' and "
					 "'%s'",
					 cli->scenario_path, a);
				return -1;
			}
			cli->scenario_path = a;
			continue;
		}
		if (strcmp(a, "--seed") && strcmp(a, "--robots") &&
		    strcmp(a, "--until") && strcmp(a, "--out") &&
		    strcmp(a, "--snapshot-every") && strcmp(a, "--lcm-log") &&
		    strcmp(a, "--lcm-url") && strcmp(a, "--set") &&
		    strcmp(a, "--preset") && strcmp(a, "--threads") &&
		    strcmp(a, "--physics-step")) {
			snprintf(err, len, "unknown option '%s' (see --help)",
				 a);
			return -1;
		}
		if (v == NULL) {
			snprintf(err, len, "%s needs a value", a);
			return -1;
		}
		i++;
		if (strcmp(a, "--seed") == 0) {
			if (parse_count(a, v, 0, 4294967295ul, &n, err, len))
				return -1;
			cli->has_seed = 1;
			cli->seed = (uint32_t)n;
		} else if (strcmp(a, "--robots") == 0) {
			if (parse_count(a, v, 1, CLI_MAX_ROBOTS, &n, err, len))
				return -1;
			cli->robots = n;
		} else if (strcmp(a, "--threads") == 0) {
			if (parse_count(a, v, 1, CLI_MAX_THREADS, &n, err, len))
				return -1;
			cli->threads = (unsigned)n;
		} else if (strcmp(a, "--until") == 0) {
			if (parse_seconds(a, v, 0.0, CLI_MAX_SECONDS,
					  &cli->until_s, err, len))
				return -1;
		} else if (strcmp(a, "--physics-step") == 0) {
			if (parse_seconds(a, v, 0.0, 0.1, &cli->physics_step_s,
					  err, len))
				return -1;
		} else if (strcmp(a, "--snapshot-every") == 0) {
			if (parse_seconds(a, v, CLI_MIN_SNAPSHOT_EVERY_S,
					  CLI_MAX_SECONDS,
					  &cli->snapshot_every_s, err, len))
				return -1;
		} else if (strcmp(a, "--out") == 0) {
			cli->out_dir = v;
		} else if (strcmp(a, "--set") == 0) {
			if (cli->set_count == CLI_MAX_SETS) {
				snprintf(err, len, "--set: at most %d",
					 CLI_MAX_SETS);
				return -1;
			}
			if (strchr(v, '=') == NULL || v[0] == '=') {
				snprintf(err, len,
					 "--set: expected NAME=VALUE, "
					 "not '%s'",
					 v);
				return -1;
			}
			cli->sets[cli->set_count++] = v;
		} else if (strcmp(a, "--preset") == 0) {
			cli->preset = v;
		} else if (strcmp(a, "--lcm-log") == 0) {
			cli->lcm_log = v;
		} else {
			cli->lcm_url = v;
		}
	}
	if (cli->serve) {
		if (argc != 2) {
			snprintf(err, len,
				 "--serve takes nothing else: each line of "
				 "stdin gives a run's arguments");
			return -1;
		}
		return 0;
	}
	if (cli->scenario_path == NULL) {
		snprintf(err, len, "no scenario file given (see --help)");
		return -1;
	}
	if (cli->snapshot_every_s > 0.0 && cli->out_dir == NULL) {
		snprintf(err, len, "--snapshot-every needs --out DIR");
		return -1;
	}
	return 0;
}
