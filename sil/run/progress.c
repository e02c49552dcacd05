/*
 * progress.c - see progress.h.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "fw.h"
#include "progress.h"

#define MAX_NAMES 24
#define LINE_MAX_BYTES 1024

void progress_init(struct progress *p, int enabled, double until_s)
{
	memset(p, 0, sizeof(*p));
	p->enabled = enabled;
	p->until_s = until_s;
}

/* "push/search-object" -> "p/so": the first letter of each word. */
static void abbreviate(const char *name, char *out, size_t size)
{
	size_t n = 0;
	int word_start = 1;

	for (; *name != '\0' && n + 1 < size; name++) {
		if (*name == '/') {
			out[n++] = '/';
			word_start = 1;
		} else if (*name == '-' || *name == '_' || *name == ' ') {
			word_start = 1;
		} else if (word_start) {
			out[n++] = *name;
			word_start = 0;
		}
	}
	out[n] = '\0';
}

size_t progress_format(char *line, size_t size, int columns, double sim_s,
		       double until_s, double speed,
		       const struct progress_state_count *states, size_t n)
{
	static const char more[] = " ...";
	size_t max, used, i;
	char item[64], abbr[48];
	int w;

	if (size == 0)
		return 0;
	max = columns > 1 ? (size_t)columns - 1 : 0;
	if (max > size - 1)
		max = size - 1;
	w = snprintf(line, size, "%8.1f / %.0f s  %6.1fx ", sim_s, until_s,
		     speed);
	used = w < 0 ? 0 : (size_t)w;
	if (used > max) {
		line[max] = '\0';
		return max;
	}
	for (i = 0; i < n; i++) {
		size_t len, room;

		abbreviate(states[i].name ? states[i].name : "?", abbr,
			   sizeof(abbr));
		w = snprintf(item, sizeof(item), " %s:%zu", abbr,
			     states[i].count);
		len = w < 0 ? 0 : (size_t)w;
		/* The last item needs no room for " ..." after it. */
		room = i + 1 < n ? len + strlen(more) : len;
		if (used + room > max) {
			if (used + strlen(more) <= max) {
				memcpy(line + used, more, sizeof(more));
				used += strlen(more);
			}
			break;
		}
		memcpy(line + used, item, len + 1);
		used += len;
	}
	return used;
}

int progress_columns(void)
{
	struct winsize ws;
	const char *env;
	long c;

	if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0)
		return ws.ws_col;
	env = getenv("COLUMNS");
	if (env != NULL) {
		c = strtol(env, NULL, 10);
		if (c > 0 && c < 100000)
			return (int)c;
	}
	return 80;
}

void progress_update(struct progress *p, double sim_s, double wall_s,
		     const struct fw *fw, size_t robots)
{
	struct progress_state_count states[MAX_NAMES];
	char line[LINE_MAX_BYTES];
	size_t n = 0, i, j;

	if (!p->enabled || wall_s < p->next_wall_s)
		return;
	p->next_wall_s = wall_s + 0.5;

	/* State names are static strings: the pointer identifies them. */
	for (i = 0; i < robots; i++) {
		const char *name = fw_state_name(&fw[i]);

		for (j = 0; j < n && states[j].name != name; j++)
			;
		if (j == n && n < MAX_NAMES) {
			states[n].name = name;
			states[n++].count = 0;
		}
		if (j < n)
			states[j].count++;
	}
	progress_format(line, sizeof(line), progress_columns(), sim_s,
			p->until_s, wall_s > 0.0 ? sim_s / wall_s : 0.0, states,
			n);
	fprintf(stderr, "\r%s\033[K", line);
	fflush(stderr);
	p->drawn = 1;
}

void progress_end(struct progress *p)
{
	if (p->drawn)
		fprintf(stderr, "\r\033[K");
}
