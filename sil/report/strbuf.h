/*
 * strbuf.h - a growable byte buffer that remembers running out of memory
 * (internal to sil_report), so that a writer checks once at the end.
 */
#ifndef SIL_REPORT_STRBUF_H
#define SIL_REPORT_STRBUF_H

#include <stdbool.h>
#include <stddef.h>

struct strbuf {
	char *data; /* NUL-terminated once anything was appended */
	size_t len; /* bytes in data, without the NUL */
	size_t cap;
	bool failed; /* an append ran out of memory; data is then incomplete */
};

#define STRBUF_INIT \
	{ \
		NULL, 0, 0, false \
	}

void strbuf_append(struct strbuf *b, const char *bytes, size_t n);
void strbuf_puts(struct strbuf *b, const char *s);
void strbuf_putc(struct strbuf *b, char c);
void strbuf_free(struct strbuf *b);

#endif /* SIL_REPORT_STRBUF_H */
