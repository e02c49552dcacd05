/*
 * json.h - a small JSON writer into a strbuf (internal to sil_report).
 *
 * Calls describe the document in order; the writer adds commas, line
 * breaks and two-space indentation. A container opened "compact" is kept on
 * one line, and so is everything inside it. Misuse (a value in an object
 * without its key, too deep, unbalanced ends) and running out of memory are
 * remembered and reported once by json_finish().
 */
#ifndef SIL_REPORT_JSON_H
#define SIL_REPORT_JSON_H

#include <stdbool.h>
#include <stdint.h>

#include "strbuf.h"

#define JSON_MAX_DEPTH 16

struct json_writer {
	struct strbuf *out;                 /* borrowed */
	int depth;                          /* open containers */
	bool is_object[JSON_MAX_DEPTH + 1]; /* [d]: container at depth d */
	bool compact[JSON_MAX_DEPTH + 1];
	bool has_items[JSON_MAX_DEPTH + 1];
	bool after_key; /* the next value is a member's */
	bool done;      /* the top-level value is written */
	bool failed;
};

/* Start one document (a single top-level value) appended to out. */
void json_init(struct json_writer *w, struct strbuf *out);

void json_begin_object(struct json_writer *w, bool compact);
void json_end_object(struct json_writer *w);
void json_begin_array(struct json_writer *w, bool compact);
void json_end_array(struct json_writer *w);

/* The name of the next member of the open object. */
void json_key(struct json_writer *w, const char *key);

/* Values. json_string(NULL) and a non-finite json_number() write null. */
void json_string(struct json_writer *w, const char *s);
void json_number(struct json_writer *w, double v);
void json_uint(struct json_writer *w, uint64_t v);
/* A float with the fewest digits that read back as the same float. */
void json_float(struct json_writer *w, float v);
void json_bool(struct json_writer *w, bool v);
void json_null(struct json_writer *w);

/*
 * End the document with a newline. Returns 0 when it is complete and well
 * formed and nothing ran out of memory, -1 otherwise.
 */
int json_finish(struct json_writer *w);

/*
 * Append s to b as a quoted JSON string: '"' and '\\' escaped, control
 * characters as \b \f \n \r \t or \u00XX, and every byte that is not part
 * of valid UTF-8 replaced by \ufffd.
 */
void json_quote(struct strbuf *b, const char *s);

#endif /* SIL_REPORT_JSON_H */
