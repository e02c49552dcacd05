/*
 * serve.h - sil_run --serve: many runs from one process that paid the
 * start-up once.
 *
 * Loading OSMesa (libLLVM's relocations and constructors), making its
 * context and compiling its shaders is most of a short run's wall time
 * (docs/performance.md, "Start-up"). A server does that once; each run is
 * a child forked from it, so it starts with all of that done and leaves
 * nothing behind in the server: every run gives the result it gives
 * alone, bit for bit.
 */
#ifndef SIL_SERVE_H
#define SIL_SERVE_H

#include <signal.h>
#include <sys/types.h>

/* A request line's longest (bytes, newline included) and most fields. */
#define SERVE_MAX_LINE 65536
#define SERVE_MAX_ARGS 512

/* One run in the child: argv[0] is "sil_run", argv[1..] the request's
 * arguments; returns the exit status. */
typedef int (*serve_run_fn)(int argc, char **argv, void *ctx);

/*
 * Read requests from fd in until end of input, one a line: LOG, a tab,
 * then the run's arguments separated by tabs. For each, fork; the child
 * reads /dev/null, appends its stdout and stderr to LOG (created if need
 * be; an empty LOG: both to the server's stderr), no longer holds in and
 * out, calls run() and exits with what it returns. When the child has ended,
 * write one line to fd out: its exit status, or minus the signal that
 * ended it. A request that cannot run (a line too long, no LOG, a LOG
 * that cannot be opened, fork failing) gets status 2 or 3 and a message
 * in LOG or on stderr, and the server goes on.
 *
 * *child is the running child's pid, 0 between runs, for the caller's
 * signal handler to forward a stop to (the handler sets *stop when
 * *child is 0). *stop, set between runs or during one, ends the loop
 * after that run. Signals should interrupt system calls (no SA_RESTART).
 *
 * Returns 0 at the end of input or on a stop, -1 when reading in or
 * writing out fails (the caller's pipe is gone).
 */
int serve_requests(int in, int out, serve_run_fn run, void *ctx,
		   volatile pid_t *child, volatile sig_atomic_t *stop);

#endif /* SIL_SERVE_H */
