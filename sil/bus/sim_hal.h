/*
 * sim_hal.h - the simulator's struct hal: one robot's side of the sensor
 * bus. Private to sil/bus: the firmware only ever sees hal.h.
 *
 * A HAL holds the latest sensor values delivered to it, remembers which of
 * them the firmware has already read (so a second read without a new
 * delivery reports HAL_ERR_STALE), keeps the newest camera frame as blobs,
 * and forwards what the firmware commands to struct sim_actuators. Sensor
 * faults given to it corrupt what it receives, while they are active.
 */
#ifndef SIL_SIM_HAL_H
#define SIL_SIM_HAL_H

#include <stdbool.h>
#include <stddef.h>

#include "blob.h"
#include "hal.h"
#include "sensor_bus.h"

/* What every HAL of one bus reads its time from. Owned by the bus. */
struct sim_clock {
	double time_s;
	double tick_s;
};

struct hal {
	size_t robot;
	const struct sim_clock *clock;   /* borrowed from the bus */
	const struct sim_actuators *act; /* borrowed from the bus */
	struct blob_params blob_params;

	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar_cm[HAL_SONAR_COUNT];
	bool ir_fresh; /* delivered since the firmware last read it */
	bool sonar_fresh;
	struct hal_camera_frame frame; /* newest image; width 0 before any */
	const struct sim_sensor_fault *faults; /* borrowed; NULL: none */
	size_t fault_count;
};

/* Make hal robot's HAL with nothing delivered yet. clock and act are
 * borrowed and must outlive it; act's callbacks may be NULL (ignored). */
void sim_hal_init(struct hal *hal, size_t robot, const struct sim_clock *clock,
		  const struct sim_actuators *act);

/*
 * Take one delivered frame: IR and sonar become the latest (fresh) values
 * and, when s->has_image, the line is segmented into the new camera frame
 * stamped with s->image_sequence and s->fov_rad. s must already be valid
 * (sensor_msg_to_sample() checked it); s->rgb is only borrowed. Returns 0,
 * or -1 if segmentation failed (then the previous frame is kept).
 */
int sim_hal_receive(struct hal *hal, const struct sensor_sample *s);

/* The sensor faults sim_hal_receive() applies from now on, at the clock's
 * time (see sensor_bus_set_faults()); faults is borrowed. */
void sim_hal_set_faults(struct hal *hal, const struct sim_sensor_fault *faults,
			size_t count);

#endif /* SIL_SIM_HAL_H */
