/*
 * fw_param_table.h - every field of struct fw_params by name, type and
 * allowed range, and the named presets (docs/firmware.md). One row per
 * field: the scenario reader (the firmware: section), sil_run --set and
 * result.json all walk this table, so a new parameter is one row here.
 */
#ifndef SIL_FW_PARAM_TABLE_H
#define SIL_FW_PARAM_TABLE_H

#include <stddef.h>

#include "fw_params.h"
#include "scenario/scenario_limits.h"

enum fw_param_type {
	FW_PARAM_INT16,
	FW_PARAM_UINT16,
	FW_PARAM_UINT8,
	FW_PARAM_FLOAT,
	FW_PARAM_WEIGHTS /* float[FW_BRAITENBERG_ROWS][2] */
};

struct fw_param_desc {
	const char *name; /* the field's name in fw_params.h */
	enum fw_param_type type;
	size_t offset;               /* offsetof(struct fw_params, field) */
	struct scenario_range range; /* of the value (of each weight) */
};

/* Room for a mask over the table (a static check keeps the table within). */
#define FW_PARAM_MAX 96

/* Elements of a weights field: 9 rows of 2. */
#define FW_PARAM_WEIGHT_COUNT (FW_BRAITENBERG_ROWS * 2)

extern const struct fw_param_desc fw_param_table[];
extern const size_t fw_param_count;

/* The row named name, or NULL. */
const struct fw_param_desc *fw_param_find(const char *name);

/* 1 for a number, FW_PARAM_WEIGHT_COUNT for the weights. */
size_t fw_param_elements(const struct fw_param_desc *d);

/* Element i (row-major for the weights) of d's field in *p, as a double. */
double fw_param_get(const struct fw_params *p, const struct fw_param_desc *d,
		    size_t i);

/* Store v (already checked against d->range, whole for integer types) as
 * element i of d's field in *p. */
void fw_param_put(struct fw_params *p, const struct fw_param_desc *d, size_t i,
		  double v);

/* Copy d's whole field from *from into *to. */
void fw_param_copy(struct fw_params *to, const struct fw_params *from,
		   const struct fw_param_desc *d);

/* The preset names, NULL-terminated: "default", "thesis". */
extern const char *const fw_param_preset_names[];

/*
 * Fill *out with the preset called name: "default" is fw_params_default(),
 * "thesis" every rule as the thesis states it (docs/firmware.md lists
 * each). Returns 0, or -1 (and *out untouched) for an unknown name.
 */
int fw_param_preset(const char *name, struct fw_params *out);

#endif /* SIL_FW_PARAM_TABLE_H */
