/*
 * scenario_read_firmware.c - the firmware: section of a scenario file, and
 * the --preset and --set options that act on the same parameters. Every
 * parameter is a row of fw_param_table (fw_param_table.h): its name, type
 * and range come from there, so this file never changes for a new one.
 */
#include <stdio.h>
#include <string.h>

#include "scenario_error.h"
#include "scenario_read_parts.h"
#include "yaml_file.h"

/* The firmware parameters being read, committed to sc only when whole. */
struct fw_reading {
	struct fw_params params;
	char preset[sizeof(((struct scenario *)0)->firmware.preset)];
	unsigned char given[FW_PARAM_MAX];
};

static int unknown_param(struct yaml_ctx *ctx, yaml_node_t *key)
{
	const char *name = (const char *)key->data.scalar.value;
	size_t i, best = 4, best_i = fw_param_count;
	char hint[80] = "";

	for (i = 0; i < fw_param_count; i++) {
		size_t d = yaml_edit_distance(name, fw_param_table[i].name);

		if (d < best) {
			best = d;
			best_i = i;
		}
	}
	if (best_i < fw_param_count)
		snprintf(hint, sizeof(hint), " (did you mean '%s'?)",
			 fw_param_table[best_i].name);
	return scenario_error_set(ctx->err, ctx->file, yaml_src(key),
				  "unknown firmware parameter '%s'%s; "
				  "'preset' and the fields of struct "
				  "fw_params are valid (docs/firmware.md)",
				  name, hint);
}

static int read_preset(struct yaml_ctx *ctx, yaml_node_t *node,
		       struct fw_reading *r)
{
	char name[sizeof(r->preset)];
	char known[64] = "";
	size_t i, used = 0;

	if (yaml_read_text(ctx, node, "firmware.preset", name, sizeof(name)))
		return -1;
	if (fw_param_preset(name, &r->params) == 0) {
		memcpy(r->preset, name, sizeof(name));
		return 0;
	}
	for (i = 0; fw_param_preset_names[i]; i++)
		used += (size_t)snprintf(known + used, sizeof(known) - used,
					 "%s%s", i ? ", " : "",
					 fw_param_preset_names[i]);
	return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
				  "firmware.preset: unknown preset '%s'; "
				  "known: %s",
				  name, known);
}

/* The 9 x 2 Braitenberg weights: a list of 9 rows [motor 1, motor 2]. */
static int read_weights(struct yaml_ctx *ctx, yaml_node_t *node,
			const struct fw_param_desc *d, struct fw_reading *r)
{
	char what[96];
	size_t rows, cols, i, j;
	double v[FW_PARAM_WEIGHT_COUNT];

	snprintf(what, sizeof(what), "firmware.%s", d->name);
	if (yaml_read_list(ctx, node, what, &rows))
		return -1;
	if (rows != FW_BRAITENBERG_ROWS)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "%s: expected %d rows (IR1..IR9) of "
					  "[motor 1, motor 2], found %zu",
					  what, FW_BRAITENBERG_ROWS, rows);
	for (i = 0; i < rows; i++) {
		yaml_node_t *row = yaml_list_item(ctx, node, i);

		snprintf(what, sizeof(what), "firmware.%s[%zu]", d->name, i);
		if (yaml_read_list(ctx, row, what, &cols))
			return -1;
		if (cols != 2)
			return scenario_error_set(
				ctx->err, ctx->file, yaml_src(row),
				"%s: expected [motor 1, motor 2], found a "
				"list of %zu",
				what, cols);
		for (j = 0; j < 2; j++) {
			snprintf(what, sizeof(what), "firmware.%s[%zu][%zu]",
				 d->name, i, j);
			if (yaml_read_number(ctx, yaml_list_item(ctx, row, j),
					     what, &d->range, &v[2 * i + j]))
				return -1;
		}
	}
	for (i = 0; i < FW_PARAM_WEIGHT_COUNT; i++)
		fw_param_put(&r->params, d, i, v[i]);
	return 0;
}

static int read_param(struct yaml_ctx *ctx, yaml_node_t *node,
		      const struct fw_param_desc *d, struct fw_reading *r)
{
	char what[96];
	long long whole;
	double v;

	snprintf(what, sizeof(what), "firmware.%s", d->name);
	switch (d->type) {
	case FW_PARAM_WEIGHTS:
		return read_weights(ctx, node, d, r);
	case FW_PARAM_FLOAT:
		if (yaml_read_number(ctx, node, what, &d->range, &v))
			return -1;
		break;
	default:
		if (yaml_read_integer(ctx, node, what, &d->range, &whole))
			return -1;
		v = (double)whole;
		break;
	}
	fw_param_put(&r->params, d, 0, v);
	return 0;
}

/* Read the mapping node into *r, which holds the parameters it changes. */
static int read_section(struct yaml_ctx *ctx, yaml_node_t *node,
			struct fw_reading *r, const struct scenario *sc)
{
	yaml_node_pair_t *pair;
	yaml_node_t *preset_key = NULL;
	unsigned char seen[FW_PARAM_MAX] = { 0 };
	size_t i;

	if (node->type != YAML_MAPPING_NODE)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "firmware: expected a mapping of "
					  "parameter names to values");
	/* The preset first, wherever it stands: the fields change it. */
	for (pair = node->data.mapping.pairs.start;
	     pair < node->data.mapping.pairs.top; pair++) {
		yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);

		if (key->type != YAML_SCALAR_NODE)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(key),
						  "keys in firmware must be "
						  "words, not lists or "
						  "mappings");
		if (strcmp((const char *)key->data.scalar.value, "preset"))
			continue;
		if (preset_key)
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(key),
						  "duplicate key 'preset' in "
						  "firmware (first given at "
						  "line %d)",
						  yaml_src(preset_key).line);
		preset_key = key;
		if (read_preset(ctx,
				yaml_document_get_node(ctx->doc, pair->value),
				r))
			return -1;
		/* Fields given earlier (--set after the file) stay. */
		for (i = 0; i < fw_param_count; i++)
			if (r->given[i])
				fw_param_copy(&r->params, &sc->firmware.params,
					      &fw_param_table[i]);
	}
	for (pair = node->data.mapping.pairs.start;
	     pair < node->data.mapping.pairs.top; pair++) {
		yaml_node_t *key = yaml_document_get_node(ctx->doc, pair->key);
		yaml_node_t *value =
			yaml_document_get_node(ctx->doc, pair->value);
		const struct fw_param_desc *d;

		if (key == preset_key)
			continue;
		d = fw_param_find((const char *)key->data.scalar.value);
		if (!d)
			return unknown_param(ctx, key);
		i = (size_t)(d - fw_param_table);
		if (seen[i])
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(key),
						  "duplicate key '%s' in "
						  "firmware",
						  d->name);
		seen[i] = 1;
		if (read_param(ctx, value, d, r))
			return -1;
		r->given[i] = 1;
	}
	return 0;
}

static void reading_start(struct fw_reading *r, const struct scenario *sc)
{
	r->params = sc->firmware.params;
	memcpy(r->preset, sc->firmware.preset, sizeof(r->preset));
	memcpy(r->given, sc->firmware.given, sizeof(r->given));
}

static void reading_commit(const struct fw_reading *r, struct scenario *sc)
{
	sc->firmware.params = r->params;
	memcpy(sc->firmware.preset, r->preset, sizeof(r->preset));
	memcpy(sc->firmware.given, r->given, sizeof(r->given));
}

int scenario_read_firmware(struct yaml_ctx *ctx, yaml_node_t *node,
			   struct scenario_src where, struct scenario *sc)
{
	struct fw_reading r;

	reading_start(&r, sc);
	if (read_section(ctx, node, &r, sc))
		return -1;
	reading_commit(&r, sc);
	sc->firmware.src = where;
	return 0;
}

int scenario_firmware_preset(struct scenario *sc, const char *name,
			     struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	struct fw_params base;
	size_t i;

	if (!sc || !name || strlen(name) >= sizeof(sc->firmware.preset) ||
	    fw_param_preset(name, &base) != 0)
		return scenario_error_set(err, "--preset", nowhere,
					  "unknown preset '%s'; known: "
					  "default, thesis",
					  name ? name : "(none)");
	for (i = 0; i < fw_param_count; i++)
		if (sc->firmware.given[i])
			fw_param_copy(&base, &sc->firmware.params,
				      &fw_param_table[i]);
	sc->firmware.params = base;
	scenario_copy_string(sc->firmware.preset, sizeof(sc->firmware.preset),
			     name);
	return 0;
}

int scenario_firmware_set(struct scenario *sc, const char *assignment,
			  struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	const char *eq = assignment ? strchr(assignment, '=') : NULL;
	unsigned char text[1024];
	struct scenario_error scratch;
	struct fw_reading r;
	yaml_document_t doc;
	yaml_node_t *root;
	struct yaml_ctx ctx;
	size_t name_len;
	char name[65];
	const unsigned char *p;
	int n, rc = -1;

	if (!err)
		err = &scratch;
	if (!sc || !eq || eq == assignment)
		return scenario_error_set(err, "--set", nowhere,
					  "expected NAME=VALUE, not '%s'",
					  assignment ? assignment : "");
	for (p = (const unsigned char *)assignment; *p; p++)
		if (*p < 0x20 || *p == 0x7f)
			return scenario_error_set(err, "--set", nowhere,
						  "'%s' must be one line",
						  assignment);
	name_len = (size_t)(eq - assignment);
	if (name_len < sizeof(name)) {
		memcpy(name, assignment, name_len);
		name[name_len] = '\0';
	}
	if (name_len >= sizeof(name) ||
	    (strcmp(name, "preset") && !fw_param_find(name)))
		return scenario_error_set(err, "--set", nowhere,
					  "unknown firmware parameter '%.*s' "
					  "(docs/firmware.md lists them)",
					  (int)(name_len > 64 ? 64 : name_len),
					  assignment);
	/* "NAME: VALUE" is the firmware section of one line. */
	n = snprintf((char *)text, sizeof(text), "%.*s: %s", (int)name_len,
		     assignment, eq + 1);
	if (n < 0 || (size_t)n >= sizeof(text))
		return scenario_error_set(err, "--set", nowhere,
					  "'%.40s...' is too long", assignment);
	if (yaml_text_load("--set", text, (size_t)n, &doc, err)) {
		err->line = err->column = 0;
		return -1;
	}
	root = yaml_document_get_root_node(&doc);
	ctx.doc = &doc;
	ctx.file = "--set";
	ctx.err = err;
	reading_start(&r, sc);
	if (root->type != YAML_MAPPING_NODE ||
	    root->data.mapping.pairs.top - root->data.mapping.pairs.start != 1)
		scenario_error_set(err, "--set", nowhere,
				   "expected NAME=VALUE, not '%s'", assignment);
	else if (read_section(&ctx, root, &r, sc) == 0)
		rc = 0;
	yaml_document_delete(&doc);
	if (rc) {
		/* "--set NAME=VALUE: message" says which of several. */
		err->line = err->column = 0;
		snprintf(err->file, sizeof(err->file), "--set %s", assignment);
		return -1;
	}
	reading_commit(&r, sc);
	return 0;
}
