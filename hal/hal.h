/*
 * hal.h - the only door between the firmware and a robot.
 *
 * One handle per robot. The firmware never knows whether the handle is
 * backed by the simulator (sil/bus/sim_hal.c) or by the Khepera III
 * (hal/korebot/), so the same firmware object runs in both.
 *
 * Conventions for every call:
 *  - The handle is owned by whoever created it (the simulator or the robot's
 *    main program); the firmware only borrows it for the duration of a call.
 *  - Output buffers are owned by the caller; the HAL fills them completely
 *    on HAL_OK and leaves them zeroed on failure, so a failed read can never
 *    be mistaken for old data.
 *  - Functions returning enum hal_status never block longer than one
 *    sensor transaction.
 *
 * C99: this header is compiled by the robot's old toolchain.
 */
#ifndef HAL_H
#define HAL_H

#include <stdint.h>

typedef struct hal hal_t;

enum hal_status {
	HAL_OK = 0,
	HAL_ERR_IO = -1, /* the transaction failed (bus error, short reply) */
	HAL_ERR_STALE = -2, /* no fresh data since the last read */
	HAL_ERR_ARG = -3    /* a NULL handle or buffer */
};

/* ---- Infrared proximity -------------------------------------------------
 * Nine sensors in the Khepera III's own order. Values are 12-bit ADC counts,
 * 0..HAL_IR_MAX, larger means closer (about 3980 at contact, 7 at 45 cm).
 */
#define HAL_IR_COUNT 9
#define HAL_IR_MAX 4095

enum hal_ir_index {
	HAL_IR_BACK_LEFT = 0, /* +129 deg (0 = forward, left positive) */
	HAL_IR_LEFT_90,       /* +77 deg */
	HAL_IR_LEFT_45,       /* +43 deg */
	HAL_IR_FRONT_LEFT,    /* +13 deg */
	HAL_IR_FRONT_RIGHT,   /* -13 deg */
	HAL_IR_RIGHT_45,      /* -43 deg */
	HAL_IR_RIGHT_90,      /* -77 deg */
	HAL_IR_BACK_RIGHT,    /* -129 deg */
	HAL_IR_BACK           /* 180 deg */
};

/* Fill out[HAL_IR_COUNT] with the latest proximity readings. */
enum hal_status hal_ir_read(hal_t *hal, uint16_t out[HAL_IR_COUNT]);

/* ---- Ultrasonic ---------------------------------------------------------
 * Five sensors, ranges in whole centimetres. HAL_SONAR_NO_ECHO means
 * nothing answered within the sensor's range (about 4 m); it is distinct
 * from every real range.
 */
#define HAL_SONAR_COUNT 5
#define HAL_SONAR_NO_ECHO (-1)

enum hal_sonar_index {
	HAL_SONAR_LEFT_90 = 0, /* +90 deg */
	HAL_SONAR_FRONT_LEFT,  /* +46 deg */
	HAL_SONAR_FRONT,       /* 0 deg: the one Guide Mode uses */
	HAL_SONAR_FRONT_RIGHT, /* -46 deg */
	HAL_SONAR_RIGHT_90     /* -90 deg */
};

/* Fill out_cm[HAL_SONAR_COUNT] with ranges in cm or HAL_SONAR_NO_ECHO. */
enum hal_status hal_sonar_read(hal_t *hal, int16_t out_cm[HAL_SONAR_COUNT]);

/* ---- Line camera --------------------------------------------------------
 * A forward camera whose image is one horizontal line of pixels. The HAL
 * segments that line into colour blobs (hal/blob.h, shared by every HAL)
 * and hands the firmware only the blobs.
 */
enum hal_colour {
	HAL_COLOUR_RED = 0, /* Home */
	HAL_COLOUR_BLUE,    /* the object */
	HAL_COLOUR_GREEN,   /* a robot */
	HAL_COLOUR_ORANGE,  /* a guide robot */
	HAL_COLOUR_COUNT
};

#define HAL_CAMERA_MAX_BLOBS 8 /* per colour; the widest are kept */

struct hal_blob {
	uint16_t first_px; /* leftmost pixel of the blob, 0 = image's left edge */
	uint16_t last_px;  /* rightmost pixel, inclusive */
	uint16_t width_px; /* last_px - first_px + 1 */
	float centroid_px; /* mean pixel index of the blob's pixels */
};

struct hal_camera_frame {
	uint32_t sequence; /* increases by one per new image */
	uint16_t width_px; /* pixels across the line; 0 means no image */
	float fov_rad;     /* horizontal field of view */
	uint8_t blob_count[HAL_COLOUR_COUNT];
	struct hal_blob blobs[HAL_COLOUR_COUNT][HAL_CAMERA_MAX_BLOBS];
};

/*
 * Fill *out with the newest frame's blobs. Pixel 0 is the image's left
 * edge, i.e. the robot's left. Returns HAL_OK with the same sequence as
 * before when no new image has arrived (the camera is slower than the
 * firmware's tick): that is not an error.
 */
enum hal_status hal_camera_read(hal_t *hal, struct hal_camera_frame *out);

/* ---- Wheels ------------------------------------------------------------
 * Signed PWM duty per wheel, -HAL_WHEEL_PWM_MAX..HAL_WHEEL_PWM_MAX, where
 * HAL_WHEEL_PWM_MAX is full forward (about 0.3 m/s on the Khepera III).
 * Values outside the range are clamped by the HAL.
 */
#define HAL_WHEEL_PWM_MAX 1000

enum hal_status hal_wheels_set(hal_t *hal, int16_t left, int16_t right);

/* ---- Shell LED ---------------------------------------------------------
 * The colour other robots see on this robot's shell through their cameras.
 */
enum hal_shell {
	HAL_SHELL_GREEN = 0, /* an ordinary robot */
	HAL_SHELL_ORANGE     /* a guide */
};

enum hal_status hal_shell_set(hal_t *hal, enum hal_shell colour);

/* ---- Time --------------------------------------------------------------
 * All time the firmware sees. In the simulator it is simulated time
 * (lockstep); on the robot CLOCK_MONOTONIC. Seconds since an arbitrary
 * origin. A HAL may return a non-finite value only on a fault; the
 * firmware treats it as "no time has passed".
 */
double hal_time_s(hal_t *hal);

/* The period at which the caller runs fw_step(), in seconds (> 0). */
double hal_tick_period_s(hal_t *hal);

/* The firmware's control period unless told otherwise: 20 Hz (ours; it is
 * V-REP's default 50 ms simulation step, the thesis gives no rate). The
 * simulator's lockstep tick, the robot HAL's default and khepera_fw's
 * --tick default are this one constant. */
#define HAL_TICK_DEFAULT_S 0.05

#endif /* HAL_H */
