/*
 * numfmt.c - shortest round-trip printing of doubles.
 */
#include "numfmt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

bool numfmt_double(char buf[NUMFMT_MAX], double v)
{
	int digits;

	buf[0] = '\0';
	if (!isfinite(v))
		return false;
	/* 17 significant digits always round-trip; fewer usually do and read
	 * better (0.1 rather than 0.10000000000000001). */
	for (digits = 15; digits < 17; digits++) {
		snprintf(buf, NUMFMT_MAX, "%.*g", digits, v);
		if (strtod(buf, NULL) == v)
			return true;
	}
	snprintf(buf, NUMFMT_MAX, "%.17g", v);
	return true;
}

bool numfmt_float(char buf[NUMFMT_MAX], float v)
{
	int digits;

	buf[0] = '\0';
	if (!isfinite(v))
		return false;
	/* Whole numbers as such: 500, not 5e+02. */
	if (fabsf(v) < 1e9f && v == truncf(v)) {
		snprintf(buf, NUMFMT_MAX, "%.0f", (double)v);
		return true;
	}
	/* 9 significant digits always round-trip a float. */
	for (digits = 1; digits < 9; digits++) {
		snprintf(buf, NUMFMT_MAX, "%.*g", digits, (double)v);
		if (strtof(buf, NULL) == v)
			return true;
	}
	snprintf(buf, NUMFMT_MAX, "%.9g", (double)v);
	return true;
}
