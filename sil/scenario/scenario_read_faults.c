/*
 * scenario_read_faults.c - the faults list: robots that die, sensors that
 * stick or go blind, wheels that slip, and "N robots die at random times".
 * Every item names its kind; the keys it may use depend on the kind, and a
 * key of another kind is refused at the key.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario_error.h"
#include "scenario_read_parts.h"

#define ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

enum fault_key {
	KEY_KIND,
	KEY_ROBOT,
	KEY_AT,
	KEY_FROM,
	KEY_UNTIL,
	KEY_CHANNEL,
	KEY_VALUE,
	KEY_WHEEL,
	KEY_FACTOR,
	KEY_COUNT,
	KEY_BETWEEN,
	FAULT_KEY_COUNT
};

static const char *const fault_keys[FAULT_KEY_COUNT] = {
	"kind",  "robot", "at",     "from",  "until",  "channel",
	"value", "wheel", "factor", "count", "between"
};

#define BIT(k) (1u << (k))
#define WINDOW (BIT(KEY_FROM) | BIT(KEY_UNTIL))

/* The kinds as written in the file: the five of enum scenario_fault_kind,
 * then random_deaths, which only scenario_fault_schedule() turns into
 * deaths. allowed: the keys an item of the kind may give; required: those
 * it must. */
#define KIND_RANDOM_DEATHS SCENARIO_FAULT_KIND_COUNT
static const struct {
	const char *name;
	unsigned allowed, required;
} kinds[] = {
	[SCENARIO_FAULT_DEATH] = { "death", BIT(KEY_ROBOT) | BIT(KEY_AT),
				   BIT(KEY_ROBOT) | BIT(KEY_AT) },
	[SCENARIO_FAULT_IR_STUCK] = { "ir_stuck",
				      BIT(KEY_ROBOT) | BIT(KEY_CHANNEL) |
					      BIT(KEY_VALUE) | WINDOW,
				      BIT(KEY_ROBOT) | BIT(KEY_CHANNEL) |
					      BIT(KEY_VALUE) },
	[SCENARIO_FAULT_SONAR_SILENT] = { "sonar_silent",
					  BIT(KEY_ROBOT) | BIT(KEY_CHANNEL) |
						  WINDOW,
					  BIT(KEY_ROBOT) },
	[SCENARIO_FAULT_CAMERA_DARK] = { "camera_dark", BIT(KEY_ROBOT) | WINDOW,
					 BIT(KEY_ROBOT) },
	[SCENARIO_FAULT_WHEEL_SLIP] = { "wheel_slip",
					BIT(KEY_ROBOT) | BIT(KEY_WHEEL) |
						BIT(KEY_FACTOR) | WINDOW,
					BIT(KEY_ROBOT) | BIT(KEY_WHEEL) |
						BIT(KEY_FACTOR) },
	[KIND_RANDOM_DEATHS] = { "random_deaths",
				 BIT(KEY_COUNT) | BIT(KEY_BETWEEN),
				 BIT(KEY_COUNT) | BIT(KEY_BETWEEN) },
};

const char *scenario_fault_kind_name(enum scenario_fault_kind kind)
{
	if ((unsigned)kind >= SCENARIO_FAULT_KIND_COUNT)
		return "?";
	return kinds[kind].name;
}

/* "death, ir_stuck, ..." for messages. */
static void kind_list(char *buf, size_t len)
{
	size_t i, used = 0;

	buf[0] = '\0';
	for (i = 0; i < ARRAY_SIZE(kinds) && used < len; i++)
		used += (size_t)snprintf(buf + used, len - used, "%s%s",
					 i ? ", " : "", kinds[i].name);
}

/* "kind, robot, at" for messages: the keys in mask. */
static void key_list(unsigned mask, char *buf, size_t len)
{
	size_t i, used = 0;

	used = (size_t)snprintf(buf, len, "kind");
	for (i = 1; i < FAULT_KEY_COUNT && used < len; i++)
		if (mask & BIT(i))
			used += (size_t)snprintf(buf + used, len - used, ", %s",
						 fault_keys[i]);
}

static int read_kind(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		     unsigned *kind)
{
	char name[32], list[128], key_what[64];
	unsigned i;

	snprintf(key_what, sizeof(key_what), "%s.kind", what);
	if (yaml_read_text(ctx, node, key_what, name, sizeof(name)) == 0)
		for (i = 0; i < ARRAY_SIZE(kinds); i++)
			if (!strcmp(name, kinds[i].name)) {
				*kind = i;
				return 0;
			}
	kind_list(list, sizeof(list));
	return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
				  "%s must be one of %s", key_what, list);
}

/* Refuse keys the kind does not use, then require those it needs. */
static int check_keys(struct yaml_ctx *ctx, const struct yaml_entry *e,
		      yaml_node_t *item, const char *what, unsigned kind)
{
	char list[128];
	unsigned k;

	key_list(kinds[kind].allowed, list, sizeof(list));
	for (k = KEY_ROBOT; k < FAULT_KEY_COUNT; k++)
		if (e[k].key && !(kinds[kind].allowed & BIT(k)))
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(e[k].key),
						  "%s: '%s' does not apply to "
						  "a %s fault (its keys: %s)",
						  what, fault_keys[k],
						  kinds[kind].name, list);
	for (k = KEY_ROBOT; k < FAULT_KEY_COUNT; k++)
		if ((kinds[kind].required & BIT(k)) &&
		    yaml_require(ctx, &e[k], what, fault_keys[k],
				 yaml_src(item)))
			return -1;
	return 0;
}

static int read_int(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		    const char *key, const struct scenario_range *range,
		    long long *out)
{
	char key_what[64];

	snprintf(key_what, sizeof(key_what), "%s.%s", what, key);
	return yaml_read_integer(ctx, node, key_what, range, out);
}

static int read_num(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		    const char *key, const struct scenario_range *range,
		    double *out)
{
	char key_what[64];

	snprintf(key_what, sizeof(key_what), "%s.%s", what, key);
	return yaml_read_number(ctx, node, key_what, range, out);
}

static int read_wheel(struct yaml_ctx *ctx, yaml_node_t *node, const char *what,
		      int *wheel)
{
	char name[16], key_what[64];

	snprintf(key_what, sizeof(key_what), "%s.wheel", what);
	if (yaml_read_text(ctx, node, key_what, name, sizeof(name)) == 0) {
		if (!strcmp(name, "left")) {
			*wheel = SCENARIO_FAULT_WHEEL_LEFT;
			return 0;
		}
		if (!strcmp(name, "right")) {
			*wheel = SCENARIO_FAULT_WHEEL_RIGHT;
			return 0;
		}
	}
	return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
				  "%s must be left or right", key_what);
}

/* from (default 0) and until (default: to the end), until after from. */
static int read_window(struct yaml_ctx *ctx, const struct yaml_entry *e,
		       const char *what, struct scenario_fault *f)
{
	f->from_s = 0.0;
	f->until_s = HUGE_VAL;
	if (e[KEY_FROM].value &&
	    read_num(ctx, e[KEY_FROM].value, what, "from",
		     &scenario_range_fault_time, &f->from_s))
		return -1;
	if (e[KEY_UNTIL].value) {
		if (read_num(ctx, e[KEY_UNTIL].value, what, "until",
			     &scenario_range_fault_time, &f->until_s))
			return -1;
		if (!(f->until_s > f->from_s))
			return scenario_error_set(ctx->err, ctx->file,
						  yaml_src(e[KEY_UNTIL].value),
						  "%s.until (%g s) must be "
						  "later than from (%g s)",
						  what, f->until_s, f->from_s);
	}
	return 0;
}

static int read_random_deaths(struct yaml_ctx *ctx, const struct yaml_entry *e,
			      yaml_node_t *item, const char *what,
			      struct scenario *sc)
{
	char key_what[64];
	double between[2];
	long long count;

	if (sc->faults.random_deaths)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(item),
					  "%s: a second random_deaths item "
					  "(the first is at line %d): give "
					  "one, with the total count",
					  what, sc->faults.random_src.line);
	snprintf(key_what, sizeof(key_what), "%s.between", what);
	if (read_int(ctx, e[KEY_COUNT].value, what, "count",
		     &scenario_range_robots, &count) ||
	    yaml_read_point(ctx, e[KEY_BETWEEN].value, key_what, between))
		return -1;
	if (!scenario_range_contains(&scenario_range_fault_time, between[0]) ||
	    !scenario_range_contains(&scenario_range_fault_time, between[1]) ||
	    between[1] < between[0])
		return scenario_error_set(ctx->err, ctx->file,
					  yaml_src(e[KEY_BETWEEN].value),
					  "%s must be [a, b] with 0 <= a <= b "
					  "<= 1e+07 s, not [%g, %g]",
					  key_what, between[0], between[1]);
	sc->faults.random_deaths = (size_t)count;
	sc->faults.random_from_s = between[0];
	sc->faults.random_until_s = between[1];
	sc->faults.random_src = yaml_src(item);
	return 0;
}

/* One item; *is_fault is 0 for random_deaths (nothing added to the list). */
static int read_fault(struct yaml_ctx *ctx, yaml_node_t *item, size_t index,
		      struct scenario *sc, struct scenario_fault *f,
		      int *is_fault)
{
	struct yaml_entry e[FAULT_KEY_COUNT];
	char what[32];
	long long n;
	unsigned kind = 0;

	snprintf(what, sizeof(what), "faults[%zu]", index);
	*is_fault = 0;
	if (yaml_map_read(ctx, item, what, fault_keys, FAULT_KEY_COUNT, e) ||
	    yaml_require(ctx, &e[KEY_KIND], what, "kind", yaml_src(item)) ||
	    read_kind(ctx, e[KEY_KIND].value, what, &kind) ||
	    check_keys(ctx, e, item, what, kind))
		return -1;
	if (kind == KIND_RANDOM_DEATHS)
		return read_random_deaths(ctx, e, item, what, sc);

	memset(f, 0, sizeof(*f));
	f->kind = (enum scenario_fault_kind)kind;
	f->src = yaml_src(item);
	if (read_int(ctx, e[KEY_ROBOT].value, what, "robot",
		     &scenario_range_fault_robot, &n))
		return -1;
	f->robot = (size_t)n;
	switch (f->kind) {
	case SCENARIO_FAULT_DEATH:
		if (read_num(ctx, e[KEY_AT].value, what, "at",
			     &scenario_range_fault_time, &f->from_s))
			return -1;
		f->until_s = HUGE_VAL;
		break;
	case SCENARIO_FAULT_IR_STUCK:
		if (read_int(ctx, e[KEY_CHANNEL].value, what, "channel",
			     &scenario_range_ir_channel, &n))
			return -1;
		f->channel = (int)n;
		if (read_int(ctx, e[KEY_VALUE].value, what, "value",
			     &scenario_range_ir_counts, &n))
			return -1;
		f->value = (double)n;
		break;
	case SCENARIO_FAULT_SONAR_SILENT:
		f->channel = SCENARIO_FAULT_ALL_CHANNELS;
		if (e[KEY_CHANNEL].value) {
			if (read_int(ctx, e[KEY_CHANNEL].value, what, "channel",
				     &scenario_range_sonar_channel, &n))
				return -1;
			f->channel = (int)n;
		}
		break;
	case SCENARIO_FAULT_CAMERA_DARK:
		break;
	case SCENARIO_FAULT_WHEEL_SLIP:
		if (read_wheel(ctx, e[KEY_WHEEL].value, what, &f->channel) ||
		    read_num(ctx, e[KEY_FACTOR].value, what, "factor",
			     &scenario_range_slip, &f->value))
			return -1;
		break;
	case SCENARIO_FAULT_KIND_COUNT:
		break;
	}
	if (f->kind != SCENARIO_FAULT_DEATH && read_window(ctx, e, what, f))
		return -1;
	*is_fault = 1;
	return 0;
}

int scenario_read_faults(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario_src where, struct scenario *sc)
{
	struct scenario_fault *list;
	size_t count, i;
	int is_fault;

	sc->faults.src = where;
	if (yaml_read_list(ctx, node, "faults", &count))
		return -1;
	if (count > SCENARIO_MAX_FAULTS)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "faults: more than %d faults",
					  SCENARIO_MAX_FAULTS);
	if (!count)
		return 0;
	list = calloc(count, sizeof(*list));
	if (!list)
		return scenario_error_set(ctx->err, ctx->file, yaml_src(node),
					  "out of memory");
	/* Owned by sc from here on, so a failure below frees it too. */
	sc->faults.list = list;
	for (i = 0; i < count; i++) {
		if (read_fault(ctx, yaml_list_item(ctx, node, i), i, sc,
			       &list[sc->faults.count], &is_fault))
			return -1;
		if (is_fault)
			sc->faults.count++;
	}
	return 0;
}
