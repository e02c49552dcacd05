/*
 * sensor_bus.h - the simulator-to-robot sensor link over LCM, and the
 * simulator's implementation of hal.h on the robot side of it.
 *
 * Every sensor frame the simulator produces for robot i is encoded as a
 * khepera_sensors_t LCM message (sil/lcm/khepera_sensors_t.lcm) on robot
 * i's own channel ("KHEPERA<i>/SENSORS"); robot i's HAL is the only
 * subscriber of that channel and decodes what it receives. There is no
 * robot-to-robot channel and nothing travels back over LCM: wheel PWM and
 * the shell colour go from the HAL straight into the simulated robot through
 * struct sim_actuators.
 */
#ifndef SIL_SENSOR_BUS_H
#define SIL_SENSOR_BUS_H

#include <stddef.h>
#include <stdint.h>

#include "hal.h"

/* Where the HALs send what the firmware commands. */
struct sim_actuators {
	void (*set_wheels)(void *ctx, size_t robot, int16_t left,
			   int16_t right);
	void (*set_shell)(void *ctx, size_t robot, enum hal_shell colour);
	void *ctx;
};

/* One robot's sensor frame, as the simulator produces it. */
struct sensor_sample {
	uint16_t ir[HAL_IR_COUNT];
	int16_t sonar_cm[HAL_SONAR_COUNT];
	int has_image; /* a new camera image comes with this frame */
	uint32_t image_sequence;
	uint16_t width_px;
	float fov_rad;
	const uint8_t *rgb; /* width_px * 3 bytes; borrowed for the call */
};

/* A sensor fault one robot's HAL applies to what it receives, while
 * from_s <= hal_time_s() < until_s (docs/scenarios.md, faults). */
enum sim_sensor_fault_kind {
	SIM_FAULT_IR_STUCK = 0, /* IR channel reads ir_value */
	SIM_FAULT_SONAR_SILENT, /* sonar channel (-1: all) reads no echo */
	SIM_FAULT_CAMERA_DARK   /* new images hold no blobs */
};

struct sim_sensor_fault {
	enum sim_sensor_fault_kind kind;
	int channel;       /* enum hal_ir_index / hal_sonar_index, or -1 */
	uint16_t ir_value; /* 0..HAL_IR_MAX */
	double from_s, until_s;
};

struct sensor_bus;

/*
 * Open LCM at url (NULL: "memq://", in-process), subscribe one HAL per
 * robot to its channel, and when log_path is not NULL also write every
 * published message to that LCM event log (readable by lcm-logplayer and
 * lcm-spy). tick_s is what hal_tick_period_s() returns. Returns NULL with a
 * message in err (len bytes) on failure.
 *
 * Details (docs/lcm.md): *act is copied; act, or any callback in it, may be
 * NULL, which makes that command a no-op. robot_count >= 1 and tick_s > 0.
 * The lockstep guarantee (deliver hands over everything published) holds
 * for memq:// only. With memq:// the robots are spread over one lcm_t per
 * 64, so set-up (LCM resolves each channel against its instance's
 * subscriptions once, here) grows linearly with the robots; other URLs use
 * one lcm_t. The bus is used by
 * one thread at a time; between deliveries, different robots' HALs may be
 * used on different threads at once (each HAL by one thread), provided the
 * actuator callbacks allow it.
 */
struct sensor_bus *sensor_bus_create(
	const char *url, size_t robot_count, const char *log_path,
	const struct sim_actuators *act, double tick_s, char *err, size_t len);
void sensor_bus_destroy(struct sensor_bus *bus);

/* The simulated time every HAL reports from now on. */
void sensor_bus_set_time(struct sensor_bus *bus, double time_s);

/* Encode s and publish it on robot's channel (and to the log). Returns 0 or
 * -1 on an encoding, publishing or log-writing failure. The message is
 * stamped with the time of sensor_bus_set_time(); a sample with values
 * hal.h does not allow (IR > HAL_IR_MAX, sonar < HAL_SONAR_NO_ECHO, an
 * image without pixels) is refused and nothing is sent. */
int sensor_bus_publish(struct sensor_bus *bus, size_t robot,
		       const struct sensor_sample *s);

/* Hand every message published so far to its robot's HAL, which decodes it
 * and segments the image into blobs. Returns the number delivered, or -1.
 * A message that fails to decode or check changes nothing in its HAL and
 * makes the call return -1 after the others were delivered. */
int sensor_bus_deliver(struct sensor_bus *bus);

/* Robot i's HAL, owned by the bus, for fw_init()/fw_step(). */
hal_t *sensor_bus_hal(struct sensor_bus *bus, size_t robot);

/*
 * Give robot's HAL the sensor faults it applies from its next delivery on
 * (replacing any given before). faults (count entries) is borrowed and
 * must outlive the bus; count 0 clears. The faults act after the bus: the
 * LCM message (and log) holds what the sensors measured, the firmware
 * reads it corrupted. Returns 0, or -1 for a bad robot or argument.
 */
int sensor_bus_set_faults(struct sensor_bus *bus, size_t robot,
			  const struct sim_sensor_fault *faults, size_t count);

/* ---- Additions (docs/lcm.md) ------------------------------------------- */

/* The LCM URL sensor_bus_create() uses when given NULL: in-process. */
#define SENSOR_BUS_DEFAULT_URL "memq://"

/* Robot i's channel name, printf-style: "KHEPERA<i>/SENSORS", i from 0. */
#define SENSOR_BUS_CHANNEL_FORMAT "KHEPERA%zu/SENSORS"

/* Write robot's channel name into out (len bytes, NUL-terminated). Returns
 * 0, or -1 when out is NULL or too short (then out, if len > 0, is ""). */
int sensor_bus_channel(size_t robot, char *out, size_t len);

/* Why the latest sensor_bus_publish() or sensor_bus_deliver() returned -1,
 * or "" if it succeeded. The text is owned by the bus and valid until its
 * next publish, deliver or destroy; never NULL (a NULL bus gets a fixed
 * text). */
const char *sensor_bus_error(const struct sensor_bus *bus);

#endif /* SIL_SENSOR_BUS_H */
