/*
 * sil_run.c - the simulator's command: load a scenario, run it, report.
 */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "camera/camera.h"
#include "cli.h"
#include "scenario/scenario.h"
#include "serve.h"
#include "sim.h"

enum {
	EXIT_HOME = 0,
	EXIT_TIME_LIMIT = 1,
	EXIT_USAGE = 2,
	EXIT_RUN_FAILED = 3,
	EXIT_INTERRUPTED = 130
};

_Static_assert(CLI_MAX_ROBOTS == SCENARIO_MAX_ROBOTS,
	       "--robots must take what a scenario takes");

static volatile sig_atomic_t stop_requested;
/* --serve: the run in progress, which a stop is passed on to. */
static volatile pid_t serving_child;

static void on_signal(int sig)
{
	if (serving_child > 0)
		kill(serving_child, sig);
	stop_requested = 1;
}

/*
 * Ctrl-C and kill only set a flag, from the first instruction on: a signal
 * during start-up (scenario, OSMesa, LCM) is seen before the run and ends
 * it cleanly, never by the default action. In a run (restart 1)
 * SA_RESTART keeps the libraries' system calls from failing with EINTR;
 * the --serve loop (restart 0) wants its wait for a request cut short. In
 * --serve the flag is also passed on to the run in progress. A parent may
 * have blocked them; unblock them so a run can always be stopped.
 */
static void catch_stop_signals(int restart)
{
	struct sigaction sa;
	sigset_t set;

	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_signal;
	sa.sa_flags = restart ? SA_RESTART : 0;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigemptyset(&set);
	sigaddset(&set, SIGINT);
	sigaddset(&set, SIGTERM);
	sigprocmask(SIG_UNBLOCK, &set, NULL);
}

static void print_summary(const struct scenario *sc,
			  const struct sim_summary *s)
{
	const char *what = s->outcome == SIM_REACHED_HOME ? "success" :
			   s->outcome == SIM_INTERRUPTED  ? "interrupted" :
			   s->outcome == SIM_FAILED       ? "failed" :
							    "time limit";

	printf("%s: %s", sc->name, what);
	if (s->outcome == SIM_REACHED_HOME)
		printf(", object at Home after %.1f s", s->time_to_home_s);
	else
		printf(" after %.1f s, object not at Home", s->sim_time_s);
	if (s->guides > 0)
		printf(", guide phase %.1f s (%zu guides)", s->guide_phase_s,
		       s->guides);
	else
		printf(", no guides");
	printf(", %zu robots, seed %u, wall %.2f s, %.1fx real time\n",
	       sc->robots.count, sc->sim.seed, s->wall_time_s,
	       s->real_time_factor);
}

/* --print-params: what result.json would record, on stdout. */
static int print_params(const struct scenario *sc)
{
	struct report_param params[FW_PARAM_MAX];
	double values[FW_PARAM_MAX * FW_PARAM_WEIGHT_COUNT];
	size_t n = sim_firmware_params(&sc->firmware.params, params, values);
	char err[256];

	if (report_print_params(stdout, sc->firmware.preset, params, n, err,
				sizeof(err)) != 0) {
		fprintf(stderr, "sil_run: %s\n", err);
		return EXIT_RUN_FAILED;
	}
	return 0;
}

/*
 * One run as the command line says. warm: NULL, or a camera context
 * (camera_context_warm()) the run takes, even when it fails or does not
 * run. Returns sil_run's exit status.
 */
static int run_command(int argc, char **argv, struct camera_gl *warm)
{
	struct scenario_error serr;
	struct sim_options opt;
	struct sim_summary sum;
	struct scenario *sc = NULL;
	struct sim *sim = NULL;
	struct cli cli;
	char err[1024], buf[1024];
	int rc = EXIT_USAGE;
	size_t i;

	if (cli_parse(argc, argv, &cli, err, sizeof(err)) != 0) {
		fprintf(stderr, "sil_run: %s\n", err);
		goto out;
	}
	if (cli.serve) {
		fprintf(stderr, "sil_run: --serve cannot be a request\n");
		goto out;
	}
	if (cli.help) {
		cli_usage(stdout);
		rc = 0;
		goto out;
	}

	sc = scenario_load(cli.scenario_path, &serr);
	if (sc == NULL)
		goto bad_scenario;
	if (cli.preset && scenario_firmware_preset(sc, cli.preset, &serr) != 0)
		goto bad_scenario;
	for (i = 0; i < cli.set_count; i++)
		if (scenario_firmware_set(sc, cli.sets[i], &serr) != 0)
			goto bad_scenario;
	/* Before --print-params, so that a campaign's check of its variants
	 * meets a bad step too. */
	if (cli.physics_step_s > 0.0 &&
	    scenario_set_physics_step(sc, cli.physics_step_s, &serr) != 0)
		goto bad_scenario;
	if (cli.print_params) {
		rc = print_params(sc);
		goto out;
	}
	if (cli.has_seed)
		sc->sim.seed = cli.seed;
	if (cli.robots > 0 &&
	    scenario_set_robot_count(sc, cli.robots, &serr) != 0)
		goto bad_scenario;
	if (scenario_place_robots(sc, sc->sim.seed, &serr) != 0)
		goto bad_scenario;

	/* Stopped before the run: nothing to write, so no --out folder. */
	if (stop_requested) {
		memset(&sum, 0, sizeof(sum));
		sum.outcome = SIM_INTERRUPTED;
		print_summary(sc, &sum);
		rc = EXIT_INTERRUPTED;
		goto out;
	}

	opt = sim_options_default();
	opt.until_s = cli.until_s;
	opt.lcm_url = cli.lcm_url;
	opt.lcm_log = cli.lcm_log;
	opt.out_dir = cli.out_dir;
	opt.snapshot_every_s = cli.snapshot_every_s;
	opt.threads = cli.threads;
	opt.progress = !cli.quiet && isatty(STDERR_FILENO);
	opt.warm_camera = warm;
	warm = NULL;

	sim = sim_create(sc, &opt, err, sizeof(err));
	if (sim == NULL) {
		fprintf(stderr, "sil_run: %s\n", err);
		rc = EXIT_RUN_FAILED;
		goto out;
	}
	err[0] = '\0';
	sim_run(sim, &stop_requested, &sum, err, sizeof(err));
	if (sum.outcome == SIM_FAILED)
		fprintf(stderr, "sil_run: %s\n", err);
	print_summary(sc, &sum);
	rc = sum.outcome == SIM_REACHED_HOME ? EXIT_HOME :
	     sum.outcome == SIM_TIME_LIMIT   ? EXIT_TIME_LIMIT :
	     sum.outcome == SIM_INTERRUPTED  ? EXIT_INTERRUPTED :
					       EXIT_RUN_FAILED;
	goto out;

bad_scenario:
	fprintf(stderr, "%s\n", scenario_error_format(&serr, buf, sizeof(buf)));
out:
	camera_context_leave(warm);
	sim_destroy(sim);
	scenario_free(sc);
	return rc;
}

static int run_request(int argc, char **argv, void *warm)
{
	catch_stop_signals(1);
	return run_command(argc, argv, warm);
}

/*
 * --serve: load everything and warm a camera context once, then fork a
 * run per request (serve.h). The children inherit the warm context; the
 * server never draws again, so every child starts from the same state.
 */
static int serve(void)
{
	struct camera_gl *warm;
	char err[256];
	int rc;

	catch_stop_signals(0);
	warm = camera_context_warm(err, sizeof(err));
	if (warm == NULL) {
		fprintf(stderr, "sil_run --serve: %s\n", err);
		return EXIT_RUN_FAILED;
	}
	rc = serve_requests(STDIN_FILENO, STDOUT_FILENO, run_request, warm,
			    &serving_child, &stop_requested);
	camera_context_free(warm);
	if (rc != 0)
		return EXIT_RUN_FAILED;
	return stop_requested ? EXIT_INTERRUPTED : 0;
}

int main(int argc, char **argv)
{
	if (argc == 2 && strcmp(argv[1], "--serve") == 0)
		return serve();
	catch_stop_signals(1);
	return run_command(argc, argv, NULL);
}
