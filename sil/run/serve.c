/*
 * serve.c - the request loop of sil_run --serve (serve.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "serve.h"

enum { STATUS_USAGE = 2, STATUS_FAILED = 3 };

struct line_reader {
	int fd;
	char buf[SERVE_MAX_LINE];
	size_t have; /* bytes in buf */
	size_t used; /* of them, the line handed out last, newline included */
};

/*
 * The next line, its newline replaced by '\0', in r->buf. Returns its
 * length, -1 at the end of input, -2 on a read error or a stop, -3 for a
 * line longer than SERVE_MAX_LINE (skipped up to its newline).
 */
static long next_line(struct line_reader *r, volatile sig_atomic_t *stop)
{
	int too_long = 0;
	char *nl;
	ssize_t n;

	memmove(r->buf, r->buf + r->used, r->have - r->used);
	r->have -= r->used;
	r->used = 0;
	for (;;) {
		nl = memchr(r->buf, '\n', r->have);
		if (nl != NULL) {
			*nl = '\0';
			r->used = (size_t)(nl - r->buf) + 1;
			return too_long ? -3 : (long)(nl - r->buf);
		}
		if (r->have == sizeof(r->buf)) {
			too_long = 1; /* drop what we have, find the end */
			r->have = 0;
		}
		n = read(r->fd, r->buf + r->have, sizeof(r->buf) - r->have);
		if (n < 0 && errno == EINTR && !*stop)
			continue;
		if (n < 0)
			return -2;
		if (n == 0)
			return r->have == 0 && !too_long ? -1 : -3;
		r->have += (size_t)n;
	}
}

/* Split line at tabs into fields (at most max). Returns the count, or -1
 * when there are more. */
static int split_tabs(char *line, char **fields, int max)
{
	int n = 0;

	for (;;) {
		if (n == max)
			return -1;
		fields[n++] = line;
		line = strchr(line, '\t');
		if (line == NULL)
			return n;
		*line++ = '\0';
	}
}

/* In the child: stdin from /dev/null, stdout and stderr to log. */
static int redirect(const char *log)
{
	int null_fd = open("/dev/null", O_RDONLY);
	int fd;

	if (null_fd < 0 || dup2(null_fd, STDIN_FILENO) < 0)
		return -1;
	if (null_fd != STDIN_FILENO)
		close(null_fd);
	if (log[0] == '\0')
		return dup2(STDERR_FILENO, STDOUT_FILENO) < 0 ? -1 : 0;
	fd = open(log, O_WRONLY | O_APPEND | O_CREAT, 0644);
	if (fd < 0)
		return -1;
	if (dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0)
		return -1;
	if (fd > STDERR_FILENO)
		close(fd);
	return 0;
}

static int reply(int out, int status)
{
	char text[32];
	int n = snprintf(text, sizeof(text), "%d\n", status);
	ssize_t done = 0, w;

	while (done < n) {
		w = write(out, text + done, (size_t)(n - done));
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return -1;
		done += w;
	}
	return 0;
}

static void run_child(int in, int out, char **fields, int count,
		      serve_run_fn run, void *ctx)
{
	const char *log = fields[0];
	int rc;

	signal(SIGPIPE, SIG_DFL);
	/* The server's pipes go: on 0 and 1 (the usual case) replaced by
	 * /dev/null and the log, elsewhere closed. */
	if (redirect(log) != 0) {
		fprintf(stderr,
			"sil_run --serve: cannot write the log '%s': %s\n", log,
			strerror(errno));
		_exit(STATUS_FAILED);
	}
	if (in > STDERR_FILENO)
		close(in);
	if (out > STDERR_FILENO)
		close(out);
	fields[0] = "sil_run";
	rc = run(count, fields, ctx);
	fflush(NULL);
	_exit(rc & 0xff);
}

/* Wait for pid; its status as a reply carries it. */
static int wait_child(pid_t pid)
{
	int st;

	while (waitpid(pid, &st, 0) < 0)
		if (errno != EINTR)
			return -STATUS_FAILED;
	if (WIFSIGNALED(st))
		return -WTERMSIG(st);
	return WEXITSTATUS(st);
}

int serve_requests(int in, int out, serve_run_fn run, void *ctx,
		   volatile pid_t *child, volatile sig_atomic_t *stop)
{
	struct line_reader *r = calloc(1, sizeof(*r)); /* 64 KiB */
	char *fields[SERVE_MAX_ARGS + 1];
	int count, status, rc = 0;
	long n;
	pid_t pid;

	if (r == NULL) {
		fprintf(stderr, "sil_run --serve: out of memory\n");
		return -1;
	}
	r->fd = in;
	signal(SIGPIPE, SIG_IGN);
	while (!*stop) {
		n = next_line(r, stop);
		if (n == -1 || (n == -2 && *stop))
			break;
		if (n == -2) {
			rc = -1;
			break;
		}
		count = n == -3 ? -1 :
				  split_tabs(r->buf, fields, SERVE_MAX_ARGS);
		if (count < 0) {
			fprintf(stderr,
				"sil_run --serve: a request of more than %d "
				"bytes or %d arguments: not run\n",
				SERVE_MAX_LINE, SERVE_MAX_ARGS);
			if (reply(out, STATUS_USAGE) != 0) {
				rc = -1;
				break;
			}
			continue;
		}
		fields[count] = NULL;
		/* Buffered output would be written again by the child. */
		fflush(NULL);
		pid = fork();
		if (pid == 0)
			run_child(in, out, fields, count, run, ctx);
		if (pid < 0) {
			fprintf(stderr, "sil_run --serve: cannot fork: %s\n",
				strerror(errno));
			status = STATUS_FAILED;
		} else {
			*child = pid;
			if (*stop)
				kill(pid, SIGINT);
			status = wait_child(pid);
			*child = 0;
		}
		if (reply(out, status) != 0) {
			rc = -1;
			break;
		}
	}
	free(r);
	return rc;
}
