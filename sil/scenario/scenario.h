/*
 * scenario.h - one experiment's world, read from YAML (docs/scenarios.md).
 *
 * Coordinates: metres, x to the right, y up, origin at the arena's lower
 * left corner; yaw in radians, counter-clockwise from +x. The loader turns
 * degrees in the file into radians here.
 */
#ifndef SIL_SCENARIO_H
#define SIL_SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "scenario/fw_param_table.h"

/* Where in the YAML file a value came from, for error messages. 0 = made in
 * code (defaults, --robots). Lines and columns count from 1. */
struct scenario_src {
	int line;
	int column;
};

/* A straight wall from (x0,y0) to (x1,y1) of the given thickness (centred
 * on the segment) and height. */
struct scenario_wall {
	double x0, y0, x1, y1;
	double thickness, height;
	struct scenario_src src;
};

/* A solid axis-aligned block (e.g. exp2's 5 m x 5 m corner). */
struct scenario_block {
	double x0, y0, x1, y1; /* x0 < x1, y0 < y1 */
	double height;
	struct scenario_src src;
};

struct scenario_pose {
	double x, y, yaw;
	struct scenario_src src;
};

struct scenario_camera {
	uint16_t width_px;       /* pixels across the line; default 128 */
	double fov_rad;          /* horizontal field of view; default 60 deg */
	double frame_rate_hz;    /* default 10 */
	double range_m;          /* nothing farther is seen; default 6 */
	struct scenario_src src; /* the sensors.camera section */
};

/* What a fault does to one robot (docs/scenarios.md, section faults). */
enum scenario_fault_kind {
	SCENARIO_FAULT_DEATH = 0,    /* for good from from_s: wheels stop, the
					firmware stops, the shell keeps its
					colour, the body stays an obstacle */
	SCENARIO_FAULT_IR_STUCK,     /* IR channel reads value */
	SCENARIO_FAULT_SONAR_SILENT, /* sonar channel (or all) reads no echo */
	SCENARIO_FAULT_CAMERA_DARK,  /* camera images hold no blobs */
	SCENARIO_FAULT_WHEEL_SLIP,   /* wheel channel's speed times value */
	SCENARIO_FAULT_KIND_COUNT
};

/* channel of a sonar fault that silences all five sonars */
#define SCENARIO_FAULT_ALL_CHANNELS (-1)
/* the wheels of a slip fault's channel */
#define SCENARIO_FAULT_WHEEL_LEFT 0
#define SCENARIO_FAULT_WHEEL_RIGHT 1

/* One fault of one robot, active while from_s <= t < until_s (until_s is
 * HUGE_VAL for "to the end"; a death never ends). */
struct scenario_fault {
	enum scenario_fault_kind kind;
	size_t robot;            /* 0 = the first robot */
	double from_s, until_s;  /* simulated seconds */
	int channel;             /* IR 0..8 (enum hal_ir_index), sonar 0..4
				   or SCENARIO_FAULT_ALL_CHANNELS, wheel
				   SCENARIO_FAULT_WHEEL_*; else 0 */
	double value;            /* IR counts (stuck), slip factor; else 0 */
	struct scenario_src src; /* the list item */
};

/* The most faults a file may list. */
#define SCENARIO_MAX_FAULTS 4096

struct scenario {
	char path[512]; /* the file it came from ("" if made in code) */
	char name[64];  /* default: the file's name without .yaml */

	struct {
		double width, height;  /* boundary walls are made from these */
		double wall_height;    /* default 0.2 */
		double wall_thickness; /* default 0.05 */
		/* The free floor is [0,width] x [0,height]; the boundary
		 * walls stand outside it, wall_thickness thick. */
		struct scenario_src src; /* the arena section */
	} arena;

	size_t wall_count;
	struct scenario_wall *walls; /* interior walls, owned */
	size_t block_count;
	struct scenario_block *blocks; /* owned */

	struct {
		double x, y, radius,
			height; /* default radius 0.25, height 0.1 */
		struct scenario_src src;
	} home;

	struct {
		double x, y;
		double radius;   /* default 0.225 (0.45 m across) */
		double height;   /* default 0.2 */
		double mass;     /* kg, default 2 */
		double friction; /* Coulomb coefficient against the floor,
				    default 0.4 */
		struct scenario_src src;
	} object;

	struct {
		size_t count;
		/* Either explicit poses (count of them) or a start area in
		 * which scenario_place_robots() scatters them. */
		int explicit_poses;
		struct scenario_pose *poses; /* count entries once placed */
		struct {
			double x0, y0, x1, y1;
			struct scenario_src src;
		} start_area;
		struct scenario_src count_src;
	} robots;

	struct {
		double ir_noise; /* relative s.d. of IR counts, default 0.05 */
		double sonar_noise_cm; /* s.d. of sonar range, default 1 */
		struct scenario_camera camera;
		struct scenario_src src; /* the sensors section */
	} sensors;

	struct {
		double physics_step_s;   /* default 0.01 */
		double time_limit_s;     /* default 3600 */
		uint32_t seed;           /* default 1 */
		struct scenario_src src; /* the sim section */
	} sim;

	/* What every robot's firmware runs with: the preset (default
	 * "default"), then the file's firmware section, then --set. */
	struct {
		struct fw_params params;
		char preset[16];
		/* given[i]: fw_param_table[i] was set by the file or --set
		 * (kept when another preset is chosen). */
		unsigned char given[FW_PARAM_MAX];
		struct scenario_src src; /* the firmware section */
	} firmware;

	struct {
		size_t count;                /* explicit faults */
		struct scenario_fault *list; /* owned, count entries */
		/* "random_deaths robots die at times uniform in [random_
		 * from_s, random_until_s]", drawn from the run's seed by
		 * scenario_fault_schedule(); 0 = none. */
		size_t random_deaths;
		double random_from_s, random_until_s;
		struct scenario_src random_src; /* its list item */
		struct scenario_src src;        /* the faults key */
	} faults;
};

/* Where a loading or validation error was found and what is wrong. */
struct scenario_error {
	char file[512];
	int line, column; /* 0 when the whole file is at fault (missing) */
	char message[256];
};

/*
 * Print err as "FILE:LINE:COLUMN: message" (or "FILE: message" without a
 * position) into buf. Returns buf.
 */
const char *scenario_error_format(const struct scenario_error *err, char *buf,
				  size_t len);

/* A scenario with every default filled in, no walls and zero robots;
 * caller frees with scenario_free(). NULL only when out of memory.
 * Made in code, it has a 4 m x 4 m arena, Home at (1, 1) and the object
 * at (3, 3) so that it validates once robots are given. walls, blocks and
 * robots.poses are malloc()ed arrays that scenario_free() frees. */
struct scenario *scenario_new(void);

/*
 * Read and validate the YAML file at path. On success returns a scenario
 * that the caller owns (scenario_free()); the robots are not placed yet
 * unless the file gives explicit poses. On failure returns NULL and fills
 * *err: the file cannot be read, does not parse, has an unknown key, a
 * missing field or an impossible value.
 * err may be NULL. Nothing is allocated on failure. Source positions:
 * home.src and object.src are their position values, walls, blocks and
 * poses their list items, start_area.src and the section srcs the keys.
 */
struct scenario *scenario_load(const char *path, struct scenario_error *err);

/*
 * Check every value and every geometric constraint (robots, object and
 * Home inside the arena and out of walls and blocks, no overlaps). Fills
 * *err with the offending value's source position. Returns 0 or -1.
 * Robot poses are checked whenever there are any (explicit or placed);
 * without them the start area must lie in the arena and could hold the
 * robots. The object must not touch Home. A physics step that does not
 * divide the firmware's 50 ms tick into whole steps, or a camera frame
 * rate that does not divide its 20 Hz, is refused.
 */
int scenario_validate(const struct scenario *sc, struct scenario_error *err);

/*
 * Set the physics step to step_s (the --physics-step option). Returns 0,
 * or -1 with *err, the scenario as it was, when the step is out of (0,
 * 0.1] s or does not divide the 50 ms tick into whole steps.
 */
int scenario_set_physics_step(struct scenario *sc, double step_s,
			      struct scenario_error *err);

/*
 * Set the robot count to n (the --robots option) and drop explicit poses
 * beyond n. Returns 0, or -1 with *err when n is 0, too large, or more than
 * the explicit poses given.
 * With a start area, "too large" also means more than the start area can
 * hold (error at the start area's line), and poses placed for the old
 * count are freed: call scenario_place_robots() again. On failure the
 * scenario is left as it was.
 */
int scenario_set_robot_count(struct scenario *sc, size_t n,
			     struct scenario_error *err);

/*
 * Give every robot a pose: inside the start area, clear of walls, blocks,
 * Home, the object and each other, yaw uniform; the same seed always gives
 * the same poses. Keeps explicit poses. Returns 0, or -1 with *err when
 * the robots do not fit.
 * Each robot's whole body lies in the start area, at least
 * SCENARIO_PLACE_CLEARANCE_M from everything else; rejection sampling from
 * splitmix64 seeded by seed alone, at most SCENARIO_PLACE_ATTEMPTS tries
 * per robot. The first k poses of a seed are the same whatever the count.
 * Placing again replaces the old poses; on failure they are left as they
 * were and the error names the start area's line.
 */
int scenario_place_robots(struct scenario *sc, uint32_t seed,
			  struct scenario_error *err);

/*
 * Make preset name (fw_param_preset_names) the base of sc's firmware
 * parameters, keeping every field the file or --set gave (the
 * --preset option). Returns 0, or -1 with *err (no position) for an
 * unknown name, leaving sc as it was.
 */
int scenario_firmware_preset(struct scenario *sc, const char *name,
			     struct scenario_error *err);

/*
 * Set one firmware parameter from "NAME=VALUE" (the --set option), VALUE
 * written as in the firmware section (a number, or the weights as
 * [[m1, m2], ...] of 9 rows). Returns 0, or -1 with *err (file "--set",
 * no position) for an unknown name, a wrong type or a value out of range,
 * leaving sc as it was.
 */
int scenario_firmware_set(struct scenario *sc, const char *assignment,
			  struct scenario_error *err);

/*
 * Every fault of the run with the given seed (normally sc->sim.seed after
 * --seed): the explicit ones in file order, then the random deaths, each a
 * SCENARIO_FAULT_DEATH of a distinct robot (distinct from each other, not
 * from the explicit faults) at a time uniform in [random_from_s,
 * random_until_s]. Robots and times come from splitmix64 seeded by the seed
 * alone: same seed and robot count, same schedule, bit for bit. On success
 * *out is a malloc()ed array the caller frees (NULL when *count is 0) and
 * 0 is returned; -1 when out of memory or the scenario asks for more
 * random deaths than it has robots (then *out is NULL).
 */
int scenario_fault_schedule(const struct scenario *sc, uint32_t seed,
			    struct scenario_fault **out, size_t *count);

/* The name of a fault kind as written in the file ("death", ...). */
const char *scenario_fault_kind_name(enum scenario_fault_kind kind);

void scenario_free(struct scenario *sc);

/* Physical constants of the Khepera III used for placement and physics. */
#define KHEPERA_RADIUS_M 0.064
#define KHEPERA_HEIGHT_M 0.07

/* The most robots a scenario may hold (file, --robots or code). */
#define SCENARIO_MAX_ROBOTS 4096

/* scenario_place_robots() leaves at least this gap between a placed
 * robot's body and walls, blocks, Home, the object and other robots. */
#define SCENARIO_PLACE_CLEARANCE_M 0.03

/* Random tries per robot before scenario_place_robots() gives up. */
#define SCENARIO_PLACE_ATTEMPTS 5000

#endif /* SIL_SCENARIO_H */
