/*
 * yaml_value.h - typed, checked access to the nodes of a libyaml document
 * (internal to sil/scenario). Every reader reports through ctx->err with
 * the offending node's line and column and returns -1; on success it
 * returns 0. "what" names the value in messages, e.g. "object.mass".
 */
#ifndef SIL_SCENARIO_YAML_VALUE_H
#define SIL_SCENARIO_YAML_VALUE_H

#include <stddef.h>
#include <yaml.h>

#include "scenario/scenario.h"
#include "scenario_limits.h"

struct yaml_ctx {
	yaml_document_t *doc;
	const char *file;
	struct scenario_error *err;
};

/* One key of a mapping section: both NULL when the key is absent. */
struct yaml_entry {
	yaml_node_t *key;
	yaml_node_t *value;
};

/* The position (from 1) where node starts. */
struct scenario_src yaml_src(const yaml_node_t *node);

/*
 * Check that map is a mapping whose keys are all scalars from keys[]
 * (key_count of them), none twice, and set out[i] to the entry of keys[i].
 * Unknown keys are reported with the valid ones (and the nearest, when one
 * is close).
 */
int yaml_map_read(struct yaml_ctx *ctx, yaml_node_t *map, const char *what,
		  const char *const *keys, size_t key_count,
		  struct yaml_entry *out);

/* Fail with "WHAT: missing required key 'KEY'" at where if e is absent. */
int yaml_require(struct yaml_ctx *ctx, const struct yaml_entry *e,
		 const char *what, const char *key, struct scenario_src where);

/* A plain scalar number inside range (NULL: any finite number). */
int yaml_read_number(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		     const struct scenario_range *range, double *out);

/* A plain scalar whole number inside range. */
int yaml_read_integer(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		      const struct scenario_range *range, long long *out);

/* A list of exactly two finite numbers, [x, y]. */
int yaml_read_point(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		    double out[2]);

/* A non-empty scalar of at most len - 1 bytes without control
 * characters, copied into buf. */
int yaml_read_text(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		   char *buf, size_t len);

/* A list (possibly empty): *count items, fetched with yaml_list_item(). */
int yaml_read_list(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		   size_t *count);

/* Item i of the list node (i < the count yaml_read_list() gave). */
yaml_node_t *yaml_list_item(struct yaml_ctx *ctx, yaml_node_t *list, size_t i);

/* Levenshtein distance of a and b, capped at 99 (only "is it close?"
 * matters, for "did you mean" hints). */
size_t yaml_edit_distance(const char *a, const char *b);

#endif /* SIL_SCENARIO_YAML_VALUE_H */
