/*
 * scenario_read_parts.h - the readers of the list sections of a scenario
 * file (internal to sil/scenario). Each takes the section's value node
 * (robots also the position of its key, for "missing key" messages) and
 * returns 0, or -1 with ctx->err filled. What is read belongs to sc at
 * once, so a failure half way leaves nothing to free but sc itself.
 */
#ifndef SIL_SCENARIO_READ_PARTS_H
#define SIL_SCENARIO_READ_PARTS_H

#include "scenario/scenario.h"
#include "yaml_value.h"

int scenario_read_walls(struct yaml_ctx *ctx, yaml_node_t *node,
			struct scenario *sc);
int scenario_read_blocks(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario *sc);
int scenario_read_robots(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario_src where, struct scenario *sc);
/* where: the faults key. Robot indices are checked against the robot
 * count by scenario_validate(), not here. */
int scenario_read_faults(struct yaml_ctx *ctx, yaml_node_t *node,
			 struct scenario_src where, struct scenario *sc);

/* The firmware section (scenario_read_firmware.c): a mapping of preset
 * and fw_params field names; sc->firmware is changed only when all of it
 * reads. */
int scenario_read_firmware(struct yaml_ctx *ctx, yaml_node_t *node,
			   struct scenario_src where, struct scenario *sc);

#endif /* SIL_SCENARIO_READ_PARTS_H */
