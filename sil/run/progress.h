/*
 * progress.h - the live progress line of a long run, on a terminal only:
 * simulated time, real-time factor and how many robots are in each state.
 * The line always fits the terminal's width, so that redrawing it with a
 * carriage return rewrites it instead of scrolling.
 */
#ifndef SIL_PROGRESS_H
#define SIL_PROGRESS_H

#include <stddef.h>

struct fw;

struct progress {
	int enabled;
	double until_s;
	double next_wall_s; /* when the line is redrawn next */
	int drawn;
};

/* How many robots are in one firmware state (name is borrowed). */
struct progress_state_count {
	const char *name;
	size_t count;
};

/* enabled: draw at all (the caller checks isatty and --quiet). */
void progress_init(struct progress *p, int enabled, double until_s);

/* Redraw the line on stderr at most twice a wall-clock second, fitted to
 * the terminal's width (progress_columns()). */
void progress_update(struct progress *p, double sim_s, double wall_s,
		     const struct fw *fw, size_t robots);

/* Clear the line so the summary starts on a clean one. */
void progress_end(struct progress *p);

/*
 * Write the text of the progress line into line (size bytes, always
 * NUL-terminated): "SIM / UNTIL s  SPEEDx" then each state's count, its
 * name abbreviated to the first letter of each word ("push/search-object"
 * is "p/so", "guide/explore-for-object" "g/efo"), e.g.
 *     "  12.5 / 3600 s   30.1x  p/so:4 g/efo:2"
 * At most columns - 1 characters (the last column is left free, so the
 * terminal never wraps): states that do not fit are dropped, and " ..."
 * says so; a line that is too narrow even for the times is cut. Returns
 * the length written. Pure: no terminal, no clock.
 */
size_t progress_format(char *line, size_t size, int columns, double sim_s,
		       double until_s, double speed,
		       const struct progress_state_count *states, size_t n);

/* The terminal's width: TIOCGWINSZ on stderr, else $COLUMNS, else 80. */
int progress_columns(void);

#endif /* SIL_PROGRESS_H */
