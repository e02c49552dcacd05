/*
 * test_report_replay.c - the state history and replay.html: only changes
 * kept, ticks in order, the page's template filled in, the data encoded
 * as docs/replay.md says, errors on inconsistent input.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/replay.h"
#include "report/report.h"
#include "report_test_util.h"

static const struct scene_box test_boxes[] = {
	{ 2.0, 3.5, 1.0, 0.1, 0.2, 0 },
};

static struct scene_cylinder test_robots[] = {
	{ 2.0, 1.0, 0.064, 0.07, 0, SCENE_GREEN },
};

static struct scene test_scene(void)
{
	struct scene s = {
		.arena_width = 4,
		.arena_height = 3,
		.boxes = test_boxes,
		.box_count = 1,
		.home = { 0.5, 0.5, 0.25, 0.1, 0, SCENE_RED },
		.object = { 3.0, 2.5, 0.225, 0.2, 0, SCENE_BLUE },
		.robots = test_robots,
		.robot_count = 1,
		.time_s = 1.0,
	};

	return s;
}

static const struct report_replay_info info = { "unit</script>", 7,
						"time limit", 1.0, -1.0 };

/* replay.html of one robot with the given history; its text, malloc()ed. */
static char *write_page(const char *dir, struct report_traj *traj,
			struct report_replay *rp)
{
	struct scene s = test_scene();
	char err[256] = "";
	size_t size;

	assert_int_equal(report_replay_write(dir, &s, traj, rp, &info, err,
					     sizeof(err)),
			 0);
	assert_string_equal(err, "");
	return read_whole(path_in(dir, "replay.html"), &size);
}

static void test_page_holds_the_data(void **state)
{
	const char *dir = scratch_dir("page");
	struct report_traj *traj = report_traj_create(1);
	struct report_replay *rp = report_replay_create(1, 0.05);
	char *page;

	(void)state;
	assert_non_null(traj);
	assert_non_null(rp);
	/* Standing at the origin, 1 mm to the right, standing there. */
	assert_int_equal(report_traj_add_robot(traj, 0, 0.0, 0, 0, 0, "a",
					       false),
			 0);
	assert_int_equal(report_traj_add_robot(traj, 0, 0.5, 0.001, 0, 0, "a",
					       false),
			 0);
	assert_int_equal(report_traj_add_robot(traj, 0, 1.0, 0.001, 0, 0, "a",
					       false),
			 0);
	assert_int_equal(report_traj_add_object(traj, 0.0, 3, 2.5), 0);
	assert_int_equal(report_traj_add_object(traj, 0.5, 3, 2.5), 0);
	assert_int_equal(report_traj_add_object(traj, 1.0, 3, 2.5), 0);
	/* Tick 0 "a"; tick 1 "a" again (kept out); tick 3 "b" by "go". */
	assert_int_equal(report_replay_note(rp, 0, 0, "a", NULL, false, 0, 0),
			 0);
	assert_int_equal(report_replay_note(rp, 0, 1, "a", NULL, false, 0, 0),
			 0);
	assert_int_equal(report_replay_note(rp, 0, 3, "b", "m: go", false, 0, 0),
			 0);
	page = write_page(dir, traj, rp);
	assert_non_null(page);

	/* The template around the data, CSS and script in place. */
	assert_non_null(strstr(page, "<!DOCTYPE html>"));
	assert_non_null(strstr(page, "<pre id=\"replay-state\""));
	assert_null(strstr(page, "/*@REPLAY_CSS@*/"));
	assert_null(strstr(page, "/*@REPLAY_JS@*/"));
	assert_non_null(strstr(page, "function decodePath"));
	assert_non_null(strstr(page, "#controls {"));
	/* A '<' in a name cannot end the data block. */
	assert_non_null(strstr(page, "\"scenario\": \"unit\\u003c/script>\""));
	assert_non_null(strstr(page, "\"names\": [\"a\", \"b\", \"m: go\"]"));
	assert_non_null(strstr(page, "\"samples\": 3"));
	/* Times 0, 500, 1000 ms as deltas 0, 500 (0xf4 0x03), 500. */
	assert_non_null(strstr(page, "\"times\": \"APQD9AM=\""));
	/* Path: run of 1 (u = 3), dx = 1 mm (u = 4), dy 0, dyaw 0, run of 1:
	 * bytes 03 04 00 00 03. */
	assert_non_null(strstr(page, "\"path\": \"AwQAAAM=\""));
	/* Events: tick 0 state 0 (code 0) cause none; +3 state 1 (code 4)
	 * cause "m: go" (index 2, written 3): 00 00 00 03 04 03. */
	assert_non_null(strstr(page, "\"events\": \"AAAAAwQD\""));
	/* Object: (3000, 2500) mm, zigzag 6000 (f0 2e), 5000 (88 27), then
	 * no move (00 00, twice). */
	assert_non_null(strstr(page, "\"object\": \"8C6IJwAAAAA=\""));
	free(page);
	report_traj_destroy(traj);
	report_replay_destroy(rp);
}

static void test_only_changes_are_kept(void **state)
{
	const char *dir = scratch_dir("changes");
	struct report_traj *traj = report_traj_create(1);
	struct report_replay *rp = report_replay_create(1, 0.05);
	char *page;

	(void)state;
	assert_non_null(rp);
	assert_int_equal(report_replay_note(rp, 0, 0, "a", NULL, false, 0, 0),
			 0);
	/* Same state, same shell: nothing; a new shell colour: an event,
	 * with where the guide stands (1.5 m, -0.25 m). */
	assert_int_equal(report_replay_note(rp, 0, 2, "a", NULL, false, 0, 0),
			 0);
	assert_int_equal(report_replay_note(rp, 0, 5, "a", NULL, true, 1.5,
					    -0.25),
			 0);
	/* A transition back into the same state is an event too. */
	assert_int_equal(report_replay_note(rp, 0, 6, "a", "m: again", true,
					    1.5, -0.25),
			 0);
	/* Ticks never go back. */
	assert_int_equal(report_replay_note(rp, 0, 4, "b", NULL, true, 0, 0),
			 -1);
	assert_int_equal(report_replay_note(rp, 1, 7, "b", NULL, true, 0, 0),
			 -1);
	assert_int_equal(report_traj_add_robot(traj, 0, 0, 0, 0, 0, "a", false),
			 0);
	assert_int_equal(report_traj_add_object(traj, 0, 0, 0), 0);
	page = write_page(dir, traj, rp);
	/* 00 00 00 | +5: 05, code 0 << 2 | guide 2 | pose 1 = 03, cause 00,
	 * x zigzag(1500) = 3000 = b8 17, y zigzag(-250) = 499 = f3 03 |
	 * +1: 01, code 02, cause "m: again" (index 1) 02. */
	assert_non_null(strstr(page, "\"events\": \"AAAABQMAuBfzAwECAg==\""));
	free(page);
	report_traj_destroy(traj);
	report_replay_destroy(rp);
}

static void test_errors(void **state)
{
	const char *dir = scratch_dir("errors");
	struct report_traj *traj = report_traj_create(1);
	struct report_traj *two = report_traj_create(2);
	struct report_replay *rp = report_replay_create(1, 0.05);
	struct scene s = test_scene();
	char err[256] = "";

	(void)state;
	assert_null(report_replay_create(1, 0));
	assert_int_equal(report_replay_note(NULL, 0, 0, "a", NULL, false, 0, 0),
			 -1);
	/* Robot counts that differ. */
	assert_int_equal(report_replay_write(dir, &s, two, rp, &info, err,
					     sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "replay.html"));
	/* A robot sampled at other times than the object. */
	assert_int_equal(report_traj_add_robot(traj, 0, 0.5, 0, 0, 0, "a",
					       false),
			 0);
	assert_int_equal(report_traj_add_object(traj, 0.0, 0, 0), 0);
	assert_int_equal(report_replay_write(dir, &s, traj, rp, &info, err,
					     sizeof(err)),
			 -1);
	assert_int_equal(report_replay_write(dir, NULL, traj, rp, &info, err,
					     sizeof(err)),
			 -1);
	assert_int_equal(count_entries(dir), 0);
	/* A folder that is not there. */
	report_traj_destroy(traj);
	traj = report_traj_create(1);
	assert_int_equal(report_replay_write(path_in(dir, "absent"), &s, traj,
					     rp, &info, err, sizeof(err)),
			 -1);
	assert_non_null(strstr(err, "No such file or directory"));
	report_traj_destroy(traj);
	report_traj_destroy(two);
	report_replay_destroy(rp);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_page_holds_the_data),
		cmocka_unit_test(test_only_changes_are_kept),
		cmocka_unit_test(test_errors),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
