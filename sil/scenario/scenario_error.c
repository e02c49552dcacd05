/*
 * scenario_error.c - error reporting shared by the loader, the validator
 * and the robot placement.
 */
#include "scenario_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void scenario_copy_string(char *dst, size_t len, const char *src)
{
	size_t n;

	if (!len)
		return;
	n = src ? strlen(src) : 0;
	if (n >= len)
		n = len - 1;
	if (n)
		memcpy(dst, src, n);
	dst[n] = '\0';
}

int scenario_error_set(struct scenario_error *err, const char *file,
		       struct scenario_src src, const char *fmt, ...)
{
	va_list ap;
	char *p;

	if (!err)
		return -1;
	memset(err, 0, sizeof(*err));
	scenario_copy_string(err->file, sizeof(err->file), file);
	err->line = src.line;
	err->column = src.column;
	va_start(ap, fmt);
	vsnprintf(err->message, sizeof(err->message), fmt, ap);
	va_end(ap);
	/* Messages quote the file's text; keep them on one line. */
	for (p = err->message; *p; p++)
		if ((unsigned char)*p < 0x20 || *p == 0x7f)
			*p = '?';
	return -1;
}

const char *scenario_error_format(const struct scenario_error *err, char *buf,
				  size_t len)
{
	const char *file;

	if (!buf || !len)
		return buf;
	if (!err) {
		snprintf(buf, len, "(no error)");
		return buf;
	}
	/* A scenario made in code has no file: still say what failed. */
	file = err->file[0] ? err->file : "(scenario)";
	if (err->line > 0)
		snprintf(buf, len, "%s:%d:%d: %s", file, err->line, err->column,
			 err->message);
	else
		snprintf(buf, len, "%s: %s", file, err->message);
	return buf;
}
