/*
 * exec_with.c - run a program in a condition that is hard to bring about
 * on time from outside: a Ctrl-C already pending, or a file size limit.
 *
 * usage: exec_with [--sigint-pending] [--file-size-limit BYTES] PROGRAM
 *                  [ARGS...]
 *
 * --sigint-pending blocks SIGINT and sends it to this process, so that it
 * stays pending, then execs PROGRAM, which inherits the mask and the
 * pending signal: it is delivered the moment PROGRAM unblocks it, at the
 * earliest instant of its start-up, every time, with no race.
 * --file-size-limit sets RLIMIT_FSIZE and ignores SIGXFSZ, so that writing
 * past BYTES in any one file fails with EFBIG, as on a full disk.
 * Exit status: PROGRAM's; 2 bad usage, 125 setting up failed, 127 no exec.
 */
#define _POSIX_C_SOURCE 200809L

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

static int usage(FILE *to, int rc)
{
	fputs("usage: exec_with [--sigint-pending] [--file-size-limit BYTES] "
	      "PROGRAM [ARGS...]\n",
	      to);
	return rc;
}

int main(int argc, char **argv)
{
	int i = 1;

	for (; i < argc && strncmp(argv[i], "--", 2) == 0; i++) {
		if (strcmp(argv[i], "--help") == 0)
			return usage(stdout, 0);
		if (strcmp(argv[i], "--sigint-pending") == 0) {
			sigset_t set;

			sigemptyset(&set);
			sigaddset(&set, SIGINT);
			if (sigprocmask(SIG_BLOCK, &set, NULL) != 0 ||
			    raise(SIGINT) != 0) {
				perror("exec_with: SIGINT");
				return 125;
			}
		} else if (strcmp(argv[i], "--file-size-limit") == 0 &&
			   i + 1 < argc) {
			struct rlimit rl;
			char *end;

			rl.rlim_cur = rl.rlim_max =
				(rlim_t)strtoull(argv[++i], &end, 10);
			if (*end != '\0' || end == argv[i])
				return usage(stderr, 2);
			if (signal(SIGXFSZ, SIG_IGN) == SIG_ERR ||
			    setrlimit(RLIMIT_FSIZE, &rl) != 0) {
				perror("exec_with: RLIMIT_FSIZE");
				return 125;
			}
		} else {
			return usage(stderr, 2);
		}
	}
	if (i >= argc)
		return usage(stderr, 2);
	execv(argv[i], argv + i);
	perror(argv[i]);
	return 127;
}
