/*
 * out_dir.c - report_probe_dir(), report_clean_dir(): getting the --out
 * folder ready before a run.
 */
#include "report.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "atomic_file.h"
#include "errmsg.h"

int report_probe_dir(const char *dir, const char *longest_name, char *err,
		     size_t len)
{
	struct report_file f;

	if (report_file_open(&f, dir, longest_name, err, len) != 0)
		return -1;
	report_file_discard(&f);
	return 0;
}

/* s starts with prefix; *rest is what follows. */
static bool starts(const char *s, const char *prefix, const char **rest)
{
	size_t n = strlen(prefix);

	if (strncmp(s, prefix, n) != 0)
		return false;
	*rest = s + n;
	return true;
}

/* s is one or more characters, each a digit (or a '.', when dots). */
static bool all_digits(const char *s, size_t n, bool dots)
{
	size_t i;

	if (n == 0)
		return false;
	for (i = 0; i < n; i++)
		if (!isdigit((unsigned char)s[i]) && !(dots && s[i] == '.'))
			return false;
	return true;
}

/* Between prefix and suffix: digits (and dots, when dots). */
static bool numbered(const char *name, size_t n, const char *prefix,
		     const char *suffix, bool dots)
{
	size_t p = strlen(prefix), q = strlen(suffix);

	return n > p + q && strncmp(name, prefix, p) == 0 &&
	       strncmp(name + n - q, suffix, q) == 0 &&
	       all_digits(name + p, n - p - q, dots);
}

bool report_is_own_file(const char *name)
{
	const char *tmp = strstr(name, ".tmp.");
	size_t n = strlen(name);
	const char *pid;

	/* NAME.tmp.<pid>: a temporary of a run that was killed. */
	if (tmp && starts(tmp, ".tmp.", &pid) &&
	    all_digits(pid, strlen(pid), false))
		n = (size_t)(tmp - name);
	else if (tmp)
		return false;
	if ((n == 11 && strncmp(name, "result.json", n) == 0) ||
	    (n == 10 && strncmp(name, "object.csv", n) == 0) ||
	    (n == 11 && strncmp(name, "replay.html", n) == 0) ||
	    (n == 7 && strncmp(name, "run.gif", n) == 0) ||
	    (n == 12 && strncmp(name, "overview.png", n) == 0))
		return true;
	return numbered(name, n, "robot_", ".csv", false) ||
	       numbered(name, n, "snapshot_", ".png", true);
}

int report_clean_dir(const char *dir, char *err, size_t len)
{
	char path[REPORT_PATH_MAX];
	struct dirent *e;
	DIR *d;
	int ret = 0;

	d = opendir(dir ? dir : "");
	if (!d) {
		report_errf(err, len, "cannot read folder %s: %s",
			    dir ? dir : "", strerror(errno));
		return -1;
	}
	while (ret == 0 && (errno = 0, e = readdir(d)) != NULL) {
		if (!report_is_own_file(e->d_name))
			continue;
		if (snprintf(path, sizeof(path), "%s/%s", dir, e->d_name) >=
		    (int)sizeof(path)) {
			report_errf(err, len,
				    "%s in a %zu-byte folder name: %s",
				    e->d_name, strlen(dir),
				    strerror(ENAMETOOLONG));
			ret = -1;
		} else if (unlink(path) != 0 && errno != ENOENT) {
			report_errf(err, len, "cannot remove %s: %s", path,
				    strerror(errno));
			ret = -1;
		}
	}
	if (ret == 0 && errno != 0) {
		report_errf(err, len, "cannot read folder %s: %s", dir,
			    strerror(errno));
		ret = -1;
	}
	closedir(d);
	return ret;
}
