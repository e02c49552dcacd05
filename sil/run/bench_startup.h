/*
 * bench_startup.h - sil_bench's start-up figures: what a campaign pays per
 * run before and after the simulation itself.
 */
#ifndef SIL_BENCH_STARTUP_H
#define SIL_BENCH_STARTUP_H

/*
 * Run `sil_run scenario --until 0.01 --quiet` rounds times as processes
 * of their own, then rounds times as requests to one `sil_run --serve`,
 * and print the median wall time of a run each way (and the server's own
 * start, paid once). Output of the runs is discarded. Returns 0, or -1
 * when sil_run cannot be started or a run fails (said on stderr).
 */
int bench_startup(const char *sil_run, const char *scenario, int rounds);

#endif /* SIL_BENCH_STARTUP_H */
