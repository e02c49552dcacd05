/*
 * yaml_value.c - numbers, points, text and mapping sections out of libyaml
 * nodes, strictly: a quoted "4" is text, not a number, and every key of a
 * section must be one the schema knows.
 */
#include "yaml_value.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario_error.h"

struct scenario_src yaml_src(const yaml_node_t *node)
{
	struct scenario_src src = { 0, 0 };

	if (node) {
		src.line = (int)node->start_mark.line + 1;
		src.column = (int)node->start_mark.column + 1;
	}
	return src;
}

static const char *scalar_text(const yaml_node_t *node)
{
	return (const char *)node->data.scalar.value;
}

static int is_plain(const yaml_node_t *node)
{
	return node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

/* The YAML core schema's spellings of null, and the empty value. */
static int is_null(const yaml_node_t *node)
{
	static const char *const nulls[] = { "", "~", "null", "Null", "NULL" };
	size_t i;

	if (node->type != YAML_SCALAR_NODE || !is_plain(node))
		return 0;
	for (i = 0; i < sizeof(nulls) / sizeof(nulls[0]); i++)
		if (!strcmp(scalar_text(node), nulls[i]))
			return 1;
	return 0;
}

/* "a list", "a mapping", "nothing", "the text 'abc'" for messages. */
static void describe(const yaml_node_t *node, char *buf, size_t len)
{
	const char *text;

	if (node->type == YAML_SEQUENCE_NODE) {
		snprintf(buf, len, "a list");
		return;
	}
	if (node->type == YAML_MAPPING_NODE) {
		snprintf(buf, len, "a mapping");
		return;
	}
	if (is_null(node)) {
		snprintf(buf, len, "nothing");
		return;
	}
	text = scalar_text(node);
	if (strlen(text) > 24) {
		int cut = 21;

		/* Do not split a UTF-8 character. */
		while (cut > 0 && ((unsigned char)text[cut] & 0xc0) == 0x80)
			cut--;
		snprintf(buf, len, "the text '%.*s...'", cut, text);
	} else
		snprintf(buf, len, "the %stext '%s'",
			 is_plain(node) ? "" : "quoted ", text);
}

static int type_error(struct yaml_ctx *ctx, const yaml_node_t *node,
		      const char *what, const char *expected)
{
	char found[48];

	describe(node, found, sizeof(found));
	return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
				  "%s: expected %s, found %s", what, expected,
				  found);
}

static int range_error(struct yaml_ctx *ctx, const yaml_node_t *node,
		       const char *what, const struct scenario_range *range,
		       double v)
{
	char msg[sizeof(ctx->err->message)];

	scenario_range_explain(range, v, what, msg, sizeof(msg));
	return scenario_error_set(ctx->err, ctx->file, yaml_src(node), "%s",
				  msg);
}

/* YAML's own spellings of infinity and not-a-number. */
static int yaml_special_float(const char *text, double *out)
{
	static const char *const infs[] = { ".inf", ".Inf", ".INF" };
	static const char *const nans[] = { ".nan", ".NaN", ".NAN" };
	const char *body = text;
	double sign = 1.0;
	size_t i;

	if (*body == '+' || *body == '-') {
		sign = *body == '-' ? -1.0 : 1.0;
		body++;
	}
	for (i = 0; i < 3; i++) {
		if (!strcmp(body, infs[i])) {
			*out = sign * HUGE_VAL;
			return 1;
		}
		if (body == text && !strcmp(body, nans[i])) {
			*out = NAN;
			return 1;
		}
	}
	return 0;
}

/* Parse the whole of text as a number; 0 on success. */
static int parse_double(const char *text, double *out)
{
	char *end;

	if (yaml_special_float(text, out))
		return 0;
	/* strtod would skip leading blanks; plain scalars have none, but a
	 * stray one means the text was not a number as written. */
	if (!*text || *text == ' ' || *text == '\t')
		return -1;
	*out = strtod(text, &end);
	if (*end)
		return -1;
	return 0;
}

int yaml_read_number(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		     const struct scenario_range *range, double *out)
{
	double v;

	if (node->type != YAML_SCALAR_NODE || !is_plain(node) ||
	    is_null(node) || parse_double(scalar_text(node), &v))
		return type_error(ctx, node, what, "a number");
	if (range ? !scenario_range_contains(range, v) : !isfinite(v)) {
		if (!range) {
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(node),
						  "%s must be a finite number",
						  what);
		}
		return range_error(ctx, node, what, range, v);
	}
	*out = v;
	return 0;
}

static int is_whole_number_text(const char *text)
{
	if (*text == '+' || *text == '-')
		text++;
	if (!*text)
		return 0;
	for (; *text; text++)
		if (*text < '0' || *text > '9')
			return 0;
	return 1;
}

int yaml_read_integer(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		      const struct scenario_range *range, long long *out)
{
	const char *text;
	long long v;
	double as_double;

	if (node->type != YAML_SCALAR_NODE || !is_plain(node) || is_null(node))
		return type_error(ctx, node, what, "a whole number");
	text = scalar_text(node);
	if (!is_whole_number_text(text)) {
		if (!parse_double(text, &as_double))
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(node),
						  "%s: expected a whole number, "
						  "found %s",
						  what, text);
		return type_error(ctx, node, what, "a whole number");
	}
	errno = 0;
	v = strtoll(text, NULL, 10);
	as_double = errno == ERANGE ? (v < 0 ? -HUGE_VAL : HUGE_VAL) :
				      (double)v;
	if (!scenario_range_contains(range, as_double)) {
		if (errno == ERANGE)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(node),
						  "%s: %s is far too large",
						  what, text);
		return range_error(ctx, node, what, range, as_double);
	}
	*out = v;
	return 0;
}

int yaml_read_point(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		    double out[2])
{
	char item_what[96];
	double xy[2];
	size_t count, i;

	if (node->type != YAML_SEQUENCE_NODE)
		return type_error(ctx, node, what, "a point [x, y]");
	count = (size_t)(node->data.sequence.items.top -
			 node->data.sequence.items.start);
	if (count != 2)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "%s: expected a point [x, y] of 2 "
					  "numbers, found a list of %zu",
					  what, count);
	for (i = 0; i < 2; i++) {
		snprintf(item_what, sizeof(item_what), "%s[%zu]", what, i);
		if (yaml_read_number(ctx, yaml_list_item(ctx, node, i),
				     item_what, NULL, &xy[i]))
			return -1;
	}
	out[0] = xy[0];
	out[1] = xy[1];
	return 0;
}

int yaml_read_text(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		   char *buf, size_t len)
{
	const unsigned char *p;
	size_t n;

	if (node->type != YAML_SCALAR_NODE || is_null(node))
		return type_error(ctx, node, what, "a text");
	n = node->data.scalar.length;
	if (!n)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "%s must not be empty", what);
	if (n >= len)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "%s is longer than %zu bytes", what,
					  len - 1);
	for (p = node->data.scalar.value; *p; p++)
		if (*p < 0x20 || *p == 0x7f)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(node),
						  "%s must be one line without "
						  "control characters",
						  what);
	memcpy(buf, node->data.scalar.value, n);
	buf[n] = '\0';
	return 0;
}

int yaml_read_list(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		   size_t *count)
{
	if (node->type != YAML_SEQUENCE_NODE)
		return type_error(ctx, node, what, "a list");
	*count = (size_t)(node->data.sequence.items.top -
			  node->data.sequence.items.start);
	return 0;
}

yaml_node_t *yaml_list_item(struct yaml_ctx *ctx, yaml_node_t *list, size_t i)
{
	return yaml_document_get_node(ctx->doc,
				      list->data.sequence.items.start[i]);
}

size_t yaml_edit_distance(const char *a, const char *b)
{
	size_t row[64], la = strlen(a), lb = strlen(b), i, j;

	if (la >= 63 || lb >= 63)
		return 99;
	for (j = 0; j <= lb; j++)
		row[j] = j;
	for (i = 1; i <= la; i++) {
		size_t diag = row[0], best;

		row[0] = i;
		for (j = 1; j <= lb; j++) {
			size_t up = row[j];

			best = diag + (a[i - 1] != b[j - 1]);
			if (up + 1 < best)
				best = up + 1;
			if (row[j - 1] + 1 < best)
				best = row[j - 1] + 1;
			diag = up;
			row[j] = best;
		}
	}
	return row[lb];
}

static int unknown_key(struct yaml_ctx *ctx, const yaml_node_t *key,
		       const char *what, const char *const *keys,
		       size_t key_count)
{
	char valid[160] = "", hint[64] = "";
	size_t used = 0, i, best = 3, best_i = key_count;

	for (i = 0; i < key_count; i++) {
		size_t d = yaml_edit_distance(scalar_text(key), keys[i]);

		if (d < best) {
			best = d;
			best_i = i;
		}
		used += (size_t)snprintf(valid + used,
					 used < sizeof(valid) ?
						 sizeof(valid) - used :
						 0,
					 "%s%s", i ? ", " : "", keys[i]);
		if (used >= sizeof(valid))
			used = sizeof(valid);
	}
	if (best_i < key_count)
		snprintf(hint, sizeof(hint), " (did you mean '%s'?)",
			 keys[best_i]);
	return scenario_error_set(ctx->err, ctx->file, yaml_src(key),
				  "unknown key '%s' in %s%s; valid keys: %s",
				  scalar_text(key), what, hint, valid);
}

int yaml_map_read(struct yaml_ctx *ctx, yaml_node_t *map, const char *what,
		  const char *const *keys, size_t key_count,
		  struct yaml_entry *out)
{
	yaml_node_pair_t *pair;
	size_t i;

	if (map->type != YAML_MAPPING_NODE)
		return type_error(ctx, map, what, "a mapping of keys");
	for (i = 0; i < key_count; i++)
		out[i].key = out[i].value = NULL;

	for (pair = map->data.mapping.pairs.start;
	     pair < map->data.mapping.pairs.top; pair++) {
		yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
		yaml_node_t *value =
			yaml_document_get_node(ctx->doc, pair->value);

		/* Quoted keys are fine: JSON is YAML too. */
		if (key->type != YAML_SCALAR_NODE)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(key),
						  "keys in %s must be words, "
						  "not lists or mappings",
						  what);
		for (i = 0; i < key_count; i++)
			if (!strcmp(scalar_text(key), keys[i]))
				break;
		if (i == key_count)
			return unknown_key(ctx, key, what, keys, key_count);
		if (out[i].key)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(key),
						  "duplicate key '%s' in %s "
						  "(first given at line %d)",
						  keys[i], what,
						  yaml_src(out[i].key).line);
		out[i].key = key;
		out[i].value = value;
	}
	return 0;
}

int yaml_require(struct yaml_ctx *ctx, const struct yaml_entry *e,
		 const char *what, const char *key, struct scenario_src where)
{
	if (e->value)
		return 0;
	return scenario_error_set(ctx->err, ctx->file, where,
				  "%s: missing required key '%s'", what, key);
}
