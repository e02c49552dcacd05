/*
 * sil_bench.c - the simulator's benchmark (make bench): real-time factor of
 * exp2 and exp3, and the wall time per robot per simulated second as the
 * swarm grows at the thesis's density. Prints figures; asserts nothing.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario/scenario.h"
#include "sim.h"

#define DENSITY_PER_M2 0.375 /* thesis section 5.3 */

static void usage(void)
{
	puts("usage: sil_bench [--span SIM_SECONDS] [--scale-span SIM_SECONDS]\n"
	     "                 [--max-robots N]\n"
	     "\n"
	     "Runs exp2 and exp3 (default 300 simulated seconds each) and open\n"
	     "arenas of 16, 64, 256 and 1024 robots at 0.375 robots per m^2\n"
	     "(default 20 simulated seconds each), with full physics and every\n"
	     "camera rendered at its frame rate, and prints real-time factors,\n"
	     "the cost per robot per simulated second and where the time went.");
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

static int run(struct scenario *sc, double span, struct sim_summary *sum)
{
	struct sim_options opt = sim_options_default();
	struct sim *sim;
	char err[512];

	opt.until_s = span;
	sim = sim_create(sc, &opt, err, sizeof(err));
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

static int bench_file(const char *name, double span)
{
	struct scenario_error serr;
	struct sim_summary sum;
	struct scenario *sc;
	char path[1024], buf[1024];
	int rc;

	snprintf(path, sizeof(path), "%s/scenarios/%s.yaml", SOURCE_DIR, name);
	sc = scenario_load(path, &serr);
	if (sc == NULL || scenario_place_robots(sc, sc->sim.seed, &serr) != 0) {
		fprintf(stderr, "%s\n",
			scenario_error_format(&serr, buf, sizeof(buf)));
		scenario_free(sc);
		return -1;
	}
	rc = run(sc, span, &sum);
	if (rc == 0) {
		printf("%-5s %4zu robots  %7.1f sim s in %7.2f wall s  "
		       "%8.1fx real time\n",
		       name, sc->robots.count, sum.sim_time_s, sum.wall_time_s,
		       sum.real_time_factor);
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

int main(int argc, char **argv)
{
	static const size_t sizes[] = { 16, 64, 256, 1024 };
	double span = 300.0, scale_span = 20.0, base = 0.0;
	size_t max_robots = 1024, i;
	int a, failed = 0;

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
		} else {
			fprintf(stderr, "sil_bench: unknown argument '%s'\n",
				argv[a]);
			return 2;
		}
	}
	if (!(span > 0.0) || !(scale_span > 0.0)) {
		fprintf(stderr, "sil_bench: spans must be positive\n");
		return 2;
	}

	printf("Thesis scenarios, %.0f simulated seconds each:\n", span);
	failed |= bench_file("exp2", span) != 0;
	failed |= bench_file("exp3", span) != 0;

	printf("\nOpen arenas at %.3f robots/m^2, %.0f simulated seconds each:\n",
	       DENSITY_PER_M2, scale_span);
	printf("robots   arena m^2   wall s   us/robot/sim-s   vs 16\n");
	for (i = 0; i < sizeof(sizes) / sizeof(sizes[0]); i++) {
		struct sim_summary sum;
		struct scenario *sc;
		double cost;

		if (sizes[i] > max_robots)
			break;
		sc = open_arena(sizes[i]);
		if (sc == NULL || run(sc, scale_span, &sum) != 0) {
			scenario_free(sc);
			failed = 1;
			continue;
		}
		cost = 1e6 * sum.wall_time_s /
		       ((double)sizes[i] * sum.sim_time_s);
		if (i == 0)
			base = cost;
		printf("%6zu   %9.1f   %6.2f   %14.1f   %5.2f\n", sizes[i],
		       sc->arena.width * sc->arena.height, sum.wall_time_s,
		       cost, base > 0.0 ? cost / base : 0.0);
		print_phases(&sum);
		scenario_free(sc);
	}
	return failed ? 1 : 0;
}
