/*
 * numfmt.h - printing doubles so that they read back exactly (internal to
 * sil_report).
 */
#ifndef SIL_REPORT_NUMFMT_H
#define SIL_REPORT_NUMFMT_H

#include <stdbool.h>

/* Room for any double printed by numfmt_double(), with the NUL. */
#define NUMFMT_MAX 32

/*
 * Print v into buf with the fewest significant digits (15, 16 or 17, "%g"
 * style) that strtod() reads back as exactly v. Returns false, leaving buf
 * "", when v is NaN or infinite.
 */
bool numfmt_double(char buf[NUMFMT_MAX], double v);

/* The same for a float: the fewest digits (1 to 9) that strtof() reads
 * back as exactly v (0.3, not 0.30000001192092896). */
bool numfmt_float(char buf[NUMFMT_MAX], float v);

#endif /* SIL_REPORT_NUMFMT_H */
