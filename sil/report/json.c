/*
 * json.c - a small JSON writer.
 */
#include "json.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"

void json_init(struct json_writer *w, struct strbuf *out)
{
	memset(w, 0, sizeof(*w));
	w->out = out;
}

static void indent(struct json_writer *w, int depth)
{
	int i;

	strbuf_putc(w->out, '\n');
	for (i = 0; i < depth; i++)
		strbuf_append(w->out, "  ", 2);
}

/* What goes before a value or a key: a comma and a break or a space. */
static void separate(struct json_writer *w)
{
	int d = w->depth;

	if (d == 0)
		return;
	if (w->has_items[d])
		strbuf_putc(w->out, ',');
	if (!w->compact[d])
		indent(w, d);
	else if (w->has_items[d])
		strbuf_putc(w->out, ' ');
	w->has_items[d] = true;
}

/* Check that a value may come now and write what precedes it. */
static bool begin_value(struct json_writer *w)
{
	if (w->failed)
		return false;
	if (w->depth == 0) {
		if (w->done)
			goto misuse;
		return true;
	}
	if (w->is_object[w->depth]) {
		if (!w->after_key)
			goto misuse;
		w->after_key = false;
		return true;
	}
	separate(w);
	return true;
misuse:
	w->failed = true;
	return false;
}

static void end_value(struct json_writer *w)
{
	if (w->depth == 0)
		w->done = true;
}

static void begin_container(struct json_writer *w, bool object, bool compact,
			    char opener)
{
	int d;

	if (!begin_value(w))
		return;
	if (w->depth >= JSON_MAX_DEPTH) {
		w->failed = true;
		return;
	}
	/* Inside a one-line container everything stays on the line. */
	if (w->depth > 0 && w->compact[w->depth])
		compact = true;
	d = ++w->depth;
	w->is_object[d] = object;
	w->compact[d] = compact;
	w->has_items[d] = false;
	strbuf_putc(w->out, opener);
}

static void end_container(struct json_writer *w, bool object, char closer)
{
	int d = w->depth;

	if (w->failed)
		return;
	if (d == 0 || w->is_object[d] != object || w->after_key) {
		w->failed = true;
		return;
	}
	if (!w->compact[d] && w->has_items[d])
		indent(w, d - 1);
	strbuf_putc(w->out, closer);
	w->depth--;
	end_value(w);
}

void json_begin_object(struct json_writer *w, bool compact)
{
	begin_container(w, true, compact, '{');
}

void json_end_object(struct json_writer *w)
{
	end_container(w, true, '}');
}

void json_begin_array(struct json_writer *w, bool compact)
{
	begin_container(w, false, compact, '[');
}

void json_end_array(struct json_writer *w)
{
	end_container(w, false, ']');
}

void json_key(struct json_writer *w, const char *key)
{
	if (w->failed)
		return;
	if (w->depth == 0 || !w->is_object[w->depth] || w->after_key || !key) {
		w->failed = true;
		return;
	}
	separate(w);
	json_quote(w->out, key);
	strbuf_append(w->out, ": ", 2);
	w->after_key = true;
}

static void raw_value(struct json_writer *w, const char *text)
{
	if (!begin_value(w))
		return;
	strbuf_puts(w->out, text);
	end_value(w);
}

void json_string(struct json_writer *w, const char *s)
{
	if (!s) {
		json_null(w);
		return;
	}
	if (!begin_value(w))
		return;
	json_quote(w->out, s);
	end_value(w);
}

void json_number(struct json_writer *w, double v)
{
	char buf[NUMFMT_MAX];

	raw_value(w, numfmt_double(buf, v) ? buf : "null");
}

void json_float(struct json_writer *w, float v)
{
	char buf[NUMFMT_MAX];

	raw_value(w, numfmt_float(buf, v) ? buf : "null");
}

void json_uint(struct json_writer *w, uint64_t v)
{
	char buf[24];

	snprintf(buf, sizeof(buf), "%" PRIu64, v);
	raw_value(w, buf);
}

void json_bool(struct json_writer *w, bool v)
{
	raw_value(w, v ? "true" : "false");
}

void json_null(struct json_writer *w)
{
	raw_value(w, "null");
}

int json_finish(struct json_writer *w)
{
	if (w->failed || w->depth != 0 || !w->done)
		return -1;
	strbuf_putc(w->out, '\n');
	return w->out->failed ? -1 : 0;
}

static bool is_cont(unsigned char c)
{
	return (c & 0xC0) == 0x80;
}

/* Length of the valid UTF-8 sequence starting at p (RFC 3629: no overlong
 * forms, no surrogates, nothing above U+10FFFF), or 0 if it is not one. */
static size_t utf8_len(const unsigned char *p)
{
	unsigned char c = p[0];

	if (c < 0x80)
		return 1;
	if (c >= 0xC2 && c <= 0xDF)
		return is_cont(p[1]) ? 2 : 0;
	if (c >= 0xE0 && c <= 0xEF) {
		unsigned char lo = c == 0xE0 ? 0xA0 : 0x80;
		unsigned char hi = c == 0xED ? 0x9F : 0xBF;

		if (p[1] < lo || p[1] > hi || !is_cont(p[2]))
			return 0;
		return 3;
	}
	if (c >= 0xF0 && c <= 0xF4) {
		unsigned char lo = c == 0xF0 ? 0x90 : 0x80;
		unsigned char hi = c == 0xF4 ? 0x8F : 0xBF;

		if (p[1] < lo || p[1] > hi || !is_cont(p[2]) || !is_cont(p[3]))
			return 0;
		return 4;
	}
	return 0;
}

void json_quote(struct strbuf *b, const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	char esc[8];

	strbuf_putc(b, '"');
	while (*p) {
		size_t n = utf8_len(p);

		if (n == 0) {
			strbuf_puts(b, "\\ufffd");
			p++;
			continue;
		}
		if (n > 1) {
			strbuf_append(b, (const char *)p, n);
			p += n;
			continue;
		}
		switch (*p) {
		case '"':
			strbuf_puts(b, "\\\"");
			break;
		case '\\':
			strbuf_puts(b, "\\\\");
			break;
		case '\b':
			strbuf_puts(b, "\\b");
			break;
		case '\f':
			strbuf_puts(b, "\\f");
			break;
		case '\n':
			strbuf_puts(b, "\\n");
			break;
		case '\r':
			strbuf_puts(b, "\\r");
			break;
		case '\t':
			strbuf_puts(b, "\\t");
			break;
		default:
			if (*p < 0x20) {
				snprintf(esc, sizeof(esc), "\\u%04x", *p);
				strbuf_puts(b, esc);
			} else {
				strbuf_putc(b, (char)*p);
			}
		}
		p++;
	}
	strbuf_putc(b, '"');
}
