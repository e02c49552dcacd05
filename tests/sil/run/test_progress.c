/*
 * test_progress.c - the progress line fits the terminal and abbreviates
 * the state names.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "run/progress.h"

static const struct progress_state_count exp2_like[] = {
	{ "push/search-object", 4 },
	{ "guide/explore-for-object", 2 },
	{ "push/move-around-object", 3 },
	{ "check-home-object", 1 },
	{ "guide/done", 2 },
};

static void everything_fits(void **state)
{
	char line[256];
	size_t n;

	(void)state;
	n = progress_format(line, sizeof(line), 160, 12.5, 3600, 30.14,
			    exp2_like, 5);
	assert_string_equal(line, "    12.5 / 3600 s    30.1x  p/so:4 g/efo:2 "
				  "p/mao:3 cho:1 g/d:2");
	assert_int_equal(n, strlen(line));
}

/* 40 columns: at most 39 characters; what does not fit is " ...". */
static void narrow_terminal_drops_states(void **state)
{
	char line[256];

	(void)state;
	progress_format(line, sizeof(line), 40, 12.5, 3600, 30.14, exp2_like,
			5);
	assert_string_equal(line, "    12.5 / 3600 s    30.1x  p/so:4 ...");
	assert_true(strlen(line) <= 39);
}

/* The last state needs no room for " ..." after it. */
static void last_state_uses_the_room(void **state)
{
	char line[256];

	(void)state;
	/* "    12.5 / 3600 s    30.1x  p/so:4 g/efo:2" is 42 characters. */
	progress_format(line, sizeof(line), 43, 12.5, 3600, 30.14, exp2_like,
			2);
	assert_string_equal(line, "    12.5 / 3600 s    30.1x  p/so:4 g/efo:2");
	progress_format(line, sizeof(line), 42, 12.5, 3600, 30.14, exp2_like,
			2);
	assert_string_equal(line, "    12.5 / 3600 s    30.1x  p/so:4 ...");
}

static void tiny_terminal_cuts_the_line(void **state)
{
	char line[256];

	(void)state;
	progress_format(line, sizeof(line), 11, 12.5, 3600, 30.14, exp2_like,
			5);
	assert_string_equal(line, "    12.5 /");
	progress_format(line, sizeof(line), 0, 12.5, 3600, 30.14, exp2_like, 5);
	assert_string_equal(line, "");
}

/* A buffer smaller than the terminal is never overrun. */
static void small_buffer(void **state)
{
	char line[8];

	(void)state;
	progress_format(line, sizeof(line), 200, 12.5, 3600, 30.14, exp2_like,
			5);
	assert_string_equal(line, "    12.");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(everything_fits),
		cmocka_unit_test(narrow_terminal_drops_states),
		cmocka_unit_test(last_state_uses_the_room),
		cmocka_unit_test(tiny_terminal_cuts_the_line),
		cmocka_unit_test(small_buffer),
	};

	return cmocka_run_group_tests_name("sil_run progress line", tests, NULL,
					   NULL);
}
