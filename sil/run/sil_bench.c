/*
 * sil_bench.c - the simulator's benchmark (make bench): real-time factor of
 * exp2 and exp3, and the wall time per robot per simulated second as the
 * swarm grows at the thesis's density, beside a peer simulator's figures
 * and, when given, a baseline's. Prints figures; asserts nothing.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <unistd.h>

#include "bench_startup.h"
#include "scenario/scenario.h"
#include "sim.h"

#define DENSITY_PER_M2 0.375 /* thesis section 5.3 */

static const size_t sizes[] = { 16, 64, 256, 1024, 4096 };
#define SIZE_COUNT (sizeof(sizes) / sizeof(sizes[0]))

/*
 * Enki (enki-community/enki, commit bb486bf), the 2-D swarm simulator of
 * the e-puck and Thymio work, as issue #11 measured it on this project's
 * 2-core machine: Khepera III-sized robots at 0.375 robots/m^2, 9 IR and 5
 * range sensors at 20 Hz, a 128-pixel line camera at 10 Hz, 10 ms physics,
 * a Braitenberg random walk; medians of 3 alternating rounds. 0: not
 * measured.
 */
static const double enki_us[SIZE_COUNT] = { 328, 602, 1483, 4429, 0 };

/* Figures read from another sil_bench's output (--baseline). */
struct baseline {
	double exp_rtf[2];           /* exp2, exp3; 0: none */
	double arena_us[SIZE_COUNT]; /* 0: none */
};

static unsigned bench_threads = 1;

static void usage(void)
{
	puts("usage: sil_bench [--span SIM_SECONDS] [--scale-span SIM_SECONDS]\n"
	     "                 [--max-robots N] [--threads N] [--baseline FILE]\n"
	     "                 [--startup-runs N] [--sil-run PATH]\n"
	     "\n"
	     "Runs exp2 and exp3 (default 300 simulated seconds each) and open\n"
	     "arenas of 16, 64, 256, 1024 and 4096 robots at 0.375 robots per\n"
	     "m^2 (default 20 simulated seconds each, up to --max-robots, default\n"
	     "4096), with full physics and every camera rendered at its frame\n"
	     "rate, and prints real-time factors, set-up times, the cost per\n"
	     "robot per simulated second, where the time went, and Enki's cost\n"
	     "from issue #11 beside ours. --threads N runs sensing, the cameras'\n"
	     "geometry and the firmware on N threads (sil_run --threads).\n"
	     "--baseline FILE\n"
	     "reads the printed output of another sil_bench (e.g. one built from\n"
	     "an older commit, run just before) and adds our speed-up over it.\n"
	     "First it times sil_run's start-up on exp3, --startup-runs times\n"
	     "(default 10; 0: not) as a process of its own and as a request to\n"
	     "sil_run --serve (the sil_run beside sil_bench, or --sil-run).");
}

static double wall_clock_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Lines this program prints (and printed before): "exp3   16 robots
 * ... 119.0x real time" and the arena table's rows "  16  42.7  0.18
 * 572.0 ...". Unreadable lines are skipped. */
static int read_baseline(const char *path, struct baseline *b)
{
	char line[512];
	FILE *f = fopen(path, "r");

	memset(b, 0, sizeof(*b));
	if (f == NULL) {
		perror(path);
		return -1;
	}
	while (fgets(line, sizeof(line), f) != NULL) {
		char name[16];
		size_t robots, k;
		double a, wall, us, rtf;

		if (sscanf(line, "%15s %zu robots %*f sim s in %lf wall s %lfx",
			   name, &robots, &wall, &rtf) == 4) {
			if (strcmp(name, "exp2") == 0)
				b->exp_rtf[0] = rtf;
			else if (strcmp(name, "exp3") == 0)
				b->exp_rtf[1] = rtf;
			continue;
		}
		if (sscanf(line, " %zu %lf %lf %lf", &robots, &a, &wall, &us) !=
		    4)
			continue;
		for (k = 0; k < SIZE_COUNT; k++)
			if (sizes[k] == robots)
				b->arena_us[k] = us;
	}
	fclose(f);
	return 0;
}

static void print_phases(const struct sim_summary *s)
{
	double total = 0.0;
	int p;

	for (p = 0; p < SIM_PHASE_COUNT; p++)
		total += s->phase_wall_s[p];
	printf("    time:");
	for (p = 0; p < SIM_PHASE_COUNT; p++)
		printf(" %s %.0f%%", sim_phase_names[p],
		       total > 0.0 ? 100.0 * s->phase_wall_s[p] / total : 0.0);
	printf(" (other %.0f%%)\n",
	       s->wall_time_s > 0.0 ?
		       100.0 * (s->wall_time_s - total) / s->wall_time_s :
		       0.0);
}

/* One run of span simulated seconds; *setup_s is sim_create()'s wall. */
static int run(struct scenario *sc, double span, struct sim_summary *sum,
	       double *setup_s)
{
	struct sim_options opt = sim_options_default();
	struct sim *sim;
	char err[512];
	double t0 = wall_clock_s();

	opt.until_s = span;
	opt.threads = bench_threads;
	sim = sim_create(sc, &opt, err, sizeof(err));
	*setup_s = wall_clock_s() - t0;
	if (sim == NULL) {
		fprintf(stderr, "sil_bench: %s\n", err);
		return -1;
	}
	sim_run(sim, NULL, sum, err, sizeof(err));
	sim_destroy(sim);
	if (sum->outcome == SIM_FAILED) {
		fprintf(stderr, "sil_bench: %s\n", err);
		return -1;
	}
	return 0;
}

static int bench_file(const char *name, double span, double baseline_rtf)
{
	struct scenario_error serr;
	struct sim_summary sum;
	struct scenario *sc;
	char path[1024], buf[1024];
	double setup;
	int rc;

	snprintf(path, sizeof(path), "%s/scenarios/%s.yaml", SOURCE_DIR, name);
	sc = scenario_load(path, &serr);
	if (sc == NULL || scenario_place_robots(sc, sc->sim.seed, &serr) != 0) {
		fprintf(stderr, "%s\n",
			scenario_error_format(&serr, buf, sizeof(buf)));
		scenario_free(sc);
		return -1;
	}
	rc = run(sc, span, &sum, &setup);
	if (rc == 0) {
		printf("%-5s %4zu robots  %7.1f sim s in %7.2f wall s  "
		       "%8.1fx real time  (set-up %.3f s)",
		       name, sc->robots.count, sum.sim_time_s, sum.wall_time_s,
		       sum.real_time_factor, setup);
		if (baseline_rtf > 0.0)
			printf("  %.2fx the baseline's %.1fx",
			       sum.real_time_factor / baseline_rtf,
			       baseline_rtf);
		printf("\n");
		print_phases(&sum);
	}
	scenario_free(sc);
	return rc;
}

/* An open square arena holding n robots at the thesis's density. */
static struct scenario *open_arena(size_t n)
{
	struct scenario_error serr;
	struct scenario *sc = scenario_new();
	double side = sqrt((double)n / DENSITY_PER_M2);
	char buf[512];

	if (sc == NULL)
		return NULL;
	snprintf(sc->name, sizeof(sc->name), "open-%zu", n);
	sc->arena.width = side;
	sc->arena.height = side;
	sc->home.x = 0.6;
	sc->home.y = 0.6;
	sc->object.x = side - 0.6;
	sc->object.y = side - 0.6;
	sc->robots.start_area.x0 = 0.1;
	sc->robots.start_area.y0 = 0.1;
	sc->robots.start_area.x1 = side - 0.1;
	sc->robots.start_area.y1 = side - 0.1;
	if (scenario_set_robot_count(sc, n, &serr) != 0 ||
	    scenario_place_robots(sc, 1, &serr) != 0) {
		fprintf(stderr, "sil_bench: open arena of %zu robots: %s\n", n,
			scenario_error_format(&serr, buf, sizeof(buf)));
		scenario_free(sc);
		return NULL;
	}
	return sc;
}

static void print_peer_note(void)
{
	printf("\nEnki: enki-community/enki commit bb486bf, as measured in "
	       "issue #11 on this\nproject's 2-core machine (same robots, "
	       "density, sensors, 128-px camera, 10 ms\nphysics; kinematic 2-D, "
	       "analytic camera, no firmware, no bus). Compare ratios\nmeasured "
	       "in one sitting, not absolute figures across machines.\n");
}

int main(int argc, char **argv)
{
	double span = 300.0, scale_span = 20.0, base = 0.0;
	size_t max_robots = 4096, i;
	struct baseline bl;
	const char *baseline_path = NULL;
	char sil_run[4096], exp3[1024];
	int a, failed = 0, startup_runs = 10;
	ssize_t n;

	/* The sil_run built beside this sil_bench. */
	n = readlink("/proc/self/exe", sil_run, sizeof(sil_run) - 1);
	sil_run[n > 0 ? n : 0] = '\0';
	if (strrchr(sil_run, '/') != NULL &&
	    (size_t)(strrchr(sil_run, '/') - sil_run) + 9 < sizeof(sil_run))
		strcpy(strrchr(sil_run, '/') + 1, "sil_run");
	else
		snprintf(sil_run, sizeof(sil_run), "sil_run");

	for (a = 1; a < argc; a++) {
		if (strcmp(argv[a], "--help") == 0) {
			usage();
			return 0;
		} else if (a + 1 < argc && strcmp(argv[a], "--span") == 0) {
			span = atof(argv[++a]);
		} else if (a + 1 < argc &&
			   strcmp(argv[a], "--scale-span") == 0) {
			scale_span = atof(argv[++a]);
		} else if (a + 1 < argc &&
			   strcmp(argv[a], "--max-robots") == 0) {
			max_robots = (size_t)atol(argv[++a]);
		} else if (a + 1 < argc && strcmp(argv[a], "--threads") == 0) {
			bench_threads = (unsigned)atoi(argv[++a]);
		} else if (a + 1 < argc && strcmp(argv[a], "--baseline") == 0) {
			baseline_path = argv[++a];
		} else if (a + 1 < argc &&
			   strcmp(argv[a], "--startup-runs") == 0) {
			startup_runs = atoi(argv[++a]);
		} else if (a + 1 < argc && strcmp(argv[a], "--sil-run") == 0) {
			snprintf(sil_run, sizeof(sil_run), "%s", argv[++a]);
		} else {
			fprintf(stderr, "sil_bench: unknown argument '%s'\n",
				argv[a]);
			return 2;
		}
	}
	if (!(span > 0.0) || !(scale_span > 0.0) || bench_threads < 1 ||
	    bench_threads > 256) {
		fprintf(stderr, "sil_bench: spans must be positive, threads "
				"1..256\n");
		return 2;
	}
	memset(&bl, 0, sizeof(bl));
	if (baseline_path != NULL && read_baseline(baseline_path, &bl) != 0)
		return 2;

	if (startup_runs > 0) {
		snprintf(exp3, sizeof(exp3), "%s/scenarios/exp3.yaml",
			 SOURCE_DIR);
		printf("Start-up, exp3 for 0.01 simulated s (%s):\n", sil_run);
		fflush(stdout);
		failed |= bench_startup(sil_run, exp3, startup_runs) != 0;
		printf("\n");
	}
	printf("Thesis scenarios, %.0f simulated seconds each, %u thread%s:\n",
	       span, bench_threads, bench_threads > 1 ? "s" : "");
	failed |= bench_file("exp2", span, bl.exp_rtf[0]) != 0;
	failed |= bench_file("exp3", span, bl.exp_rtf[1]) != 0;

	printf("\nOpen arenas at %.3f robots/m^2, %.0f simulated seconds each:\n",
	       DENSITY_PER_M2, scale_span);
	printf("robots   arena m^2   wall s   us/robot/sim-s   vs 16   set-up s"
	       "   Enki us   Enki/ours%s\n",
	       baseline_path ? "   baseline us   speed-up" : "");
	for (i = 0; i < SIZE_COUNT; i++) {
		struct sim_summary sum;
		struct scenario *sc;
		double cost, setup;

		if (sizes[i] > max_robots)
			break;
		sc = open_arena(sizes[i]);
		if (sc == NULL || run(sc, scale_span, &sum, &setup) != 0) {
			scenario_free(sc);
			failed = 1;
			continue;
		}
		cost = 1e6 * sum.wall_time_s /
		       ((double)sizes[i] * sum.sim_time_s);
		if (i == 0)
			base = cost;
		printf("%6zu   %9.1f   %6.2f   %14.1f   %5.2f   %8.3f",
		       sizes[i], sc->arena.width * sc->arena.height,
		       sum.wall_time_s, cost, base > 0.0 ? cost / base : 0.0,
		       setup);
		if (enki_us[i] > 0.0)
			printf("   %7.0f   %9.2f", enki_us[i],
			       enki_us[i] / cost);
		else
			printf("   %7s   %9s", "-", "-");
		if (baseline_path != NULL && bl.arena_us[i] > 0.0)
			printf("   %11.1f   %8.2f", bl.arena_us[i],
			       bl.arena_us[i] / cost);
		printf("\n");
		print_phases(&sum);
		scenario_free(sc);
	}
	print_peer_note();
	return failed ? 1 : 0;
}
