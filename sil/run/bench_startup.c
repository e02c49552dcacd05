/*
 * bench_startup.c - see bench_startup.h.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench_startup.h"

#define MAX_ROUNDS 100

extern char **environ;

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof(*v), cmp_double);
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Spawn argv with stdin from in_fd (-1: /dev/null), stdout to out_fd (-1:
 * /dev/null) and stderr to /dev/null; close_fd (-1: none) and close_fd2
 * are closed in the child (our ends of its pipes). Returns the pid, or
 * -1. */
static pid_t spawn(char **argv, int in_fd, int out_fd, int close_fd,
		   int close_fd2)
{
	posix_spawn_file_actions_t fa;
	pid_t pid;
	int rc;

	posix_spawn_file_actions_init(&fa);
	if (close_fd >= 0)
		posix_spawn_file_actions_addclose(&fa, close_fd);
	if (close_fd2 >= 0)
		posix_spawn_file_actions_addclose(&fa, close_fd2);
	if (in_fd >= 0)
		posix_spawn_file_actions_adddup2(&fa, in_fd, STDIN_FILENO);
	else
		posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null",
						 O_RDONLY, 0);
	if (out_fd >= 0)
		posix_spawn_file_actions_adddup2(&fa, out_fd, STDOUT_FILENO);
	else
		posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO,
						 "/dev/null", O_WRONLY, 0);
	posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null",
					 O_WRONLY, 0);
	rc = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ);
	posix_spawn_file_actions_destroy(&fa);
	if (rc != 0) {
		fprintf(stderr, "sil_bench: cannot start %s: %s\n", argv[0],
			strerror(rc));
		return -1;
	}
	return pid;
}

/* The exit status of pid, or -1 when it did not exit. */
static int wait_exit(pid_t pid)
{
	int st;

	while (waitpid(pid, &st, 0) < 0)
		if (errno != EINTR)
			return -1;
	return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* A finished run ends with 0 (Home) or 1 (the time limit). */
static int finished(int status)
{
	return status == 0 || status == 1;
}

static int time_fresh(const char *sil_run, const char *scenario, int rounds,
		      double *wall)
{
	char *argv[] = { (char *)sil_run, (char *)scenario, "--until",
			 "0.01",          "--quiet",        NULL };
	int i;

	for (i = 0; i < rounds; i++) {
		double t0 = now_s();
		pid_t pid = spawn(argv, -1, -1, -1, -1);

		if (pid < 0)
			return -1;
		if (!finished(wait_exit(pid))) {
			fprintf(stderr, "sil_bench: %s %s failed\n", sil_run,
				scenario);
			return -1;
		}
		wall[i] = now_s() - t0;
	}
	return 0;
}

/* Read one reply line from fd; its number, or -1000 at its end. */
static int read_reply(int fd)
{
	char line[32];
	size_t n = 0;
	ssize_t r;

	while (n + 1 < sizeof(line)) {
		r = read(fd, line + n, 1);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			return -1000;
		if (line[n] == '\n')
			break;
		n++;
	}
	line[n] = '\0';
	return atoi(line);
}

static int time_served(const char *sil_run, const char *scenario, int rounds,
		       double *wall, double *first)
{
	char *argv[] = { (char *)sil_run, "--serve", NULL };
	char request[4096];
	int to[2], from[2], i, rc = 0, len;
	pid_t pid;
	double t0 = now_s();

	len = snprintf(request, sizeof(request),
		       "\t%s\t--until\t0.01\t--quiet\n", scenario);
	if (len <= 0 || (size_t)len >= sizeof(request) || pipe(to) != 0)
		return -1;
	if (pipe(from) != 0) {
		close(to[0]);
		close(to[1]);
		return -1;
	}
	pid = spawn(argv, to[0], from[1], to[1], from[0]);
	close(to[0]);
	close(from[1]);
	for (i = 0; pid > 0 && i <= rounds; i++) {
		double t = now_s();

		if (write(to[1], request, (size_t)len) != len ||
		    !finished(read_reply(from[0]))) {
			fprintf(stderr, "sil_bench: %s --serve failed\n",
				sil_run);
			rc = -1;
			break;
		}
		/* The first request waits for the server's own start. */
		if (i == 0)
			*first = now_s() - t0;
		else
			wall[i - 1] = now_s() - t;
	}
	close(to[1]);
	close(from[0]);
	if (pid < 0 || wait_exit(pid) != 0)
		rc = -1;
	return rc;
}

int bench_startup(const char *sil_run, const char *scenario, int rounds)
{
	double fresh[MAX_ROUNDS], served[MAX_ROUNDS], first = 0.0;

	if (rounds > MAX_ROUNDS)
		rounds = MAX_ROUNDS;
	if (rounds < 1)
		return 0;
	if (time_fresh(sil_run, scenario, rounds, fresh) != 0 ||
	    time_served(sil_run, scenario, rounds, served, &first) != 0)
		return -1;
	printf("sil_run alone            %6.1f ms a run (median of %d)\n",
	       1e3 * median(fresh, rounds), rounds);
	printf("sil_run --serve          %6.1f ms a run (median of %d; the "
	       "server's start and first run %.1f ms, once)\n",
	       1e3 * median(served, rounds), rounds, 1e3 * first);
	return 0;
}
