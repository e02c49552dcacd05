/*
 * scenario_fixture.h - helpers shared by the scenario tests: write a YAML
 * text to a file of the test's own build folder, and an independent check
 * that placed robots collide with nothing.
 */
#ifndef TEST_SCENARIO_FIXTURE_H
#define TEST_SCENARIO_FIXTURE_H

#include <stddef.h>

#include "scenario/scenario.h"

/* Strict C11 has no M_PI. */
#define FIXTURE_PI 3.14159265358979323846

/* Write text to SCENARIO_TEST_TMP/<name>.yaml and put that path into path
 * (len bytes). Fails the running test when the file cannot be written. */
void fixture_write(char *path, size_t len, const char *name, const char *text);

/* Load text (written as <name>.yaml) and fail the test unless it loads. */
struct scenario *fixture_load(const char *name, const char *text);

/* Fail the running test unless loading path fails at line:column with a
 * message containing needle, naming path as the file. */
void fixture_expect_error_at_path(const char *path, int line, int column,
				  const char *needle);

/* The same for text written as <name>.yaml (fixture_write()). */
void fixture_expect_error(const char *name, const char *yaml, int line,
			  int column, const char *needle);

/* Fail the running test unless every robot pose lies inside the arena and
 * keeps at least gap metres from walls, blocks, Home, the object and the
 * other robots. The geometry is worked out here again, independently of
 * the library. */
void fixture_assert_clear(const struct scenario *sc, double gap);

/* Fail the running test unless every robot lies wholly in the start area. */
void fixture_assert_in_start_area(const struct scenario *sc);

#endif /* TEST_SCENARIO_FIXTURE_H */
