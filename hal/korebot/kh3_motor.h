/*
 * kh3_motor.h - the Khepera III's two motor controllers (K-Team "KoreMotor"
 * PIC firmware), register-based over I2C.
 *
 * Left wheel: address 0x29 (libkorebot's "Khepera3:mot1"), right wheel:
 * 0x2a ("mot2"). Both run in speed regulation; the left controller has the
 * direction-inversion option set, so a positive set point drives both
 * wheels forward. Multi-byte registers are little-endian and written (or
 * read) one byte per transaction, most significant byte first, the address
 * repeated each time, as libkorebot's KMOT_ORDER_MASK does; the least
 * significant byte goes last, so it is what commits a new set point.
 *
 * Functions return HAL_OK, HAL_ERR_IO (a transaction failed) or
 * HAL_ERR_ARG. C99.
 */
#ifndef KH3_MOTOR_H
#define KH3_MOTOR_H

#include <stdint.h>

#include "hal.h"
#include "kb_transport.h"

#define KH3_MOTOR_LEFT_ADDR 0x29
#define KH3_MOTOR_RIGHT_ADDR 0x2a

/* Registers (libkorebot kmot.h). */
enum kmot_reg {
	KMOT_REG_FW_VERSION = 0x00,
	KMOT_REG_MODE = 0x28,
	KMOT_REG_SETPOINT_SOURCE = 0x29,
	KMOT_REG_HW_OPTIONS = 0x2a,
	KMOT_REG_SW_OPTIONS = 0x2b,
	KMOT_REG_CONTROL_TYPE = 0x2c,
	KMOT_REG_ERROR_FLAGS = 0x2d,
	KMOT_REG_STATUS_FLAGS = 0x2e,
	KMOT_REG_SETPOINT = 0x2f, /* 32 bits, 0x2f..0x32 */
	KMOT_REG_POSITION = 0x34, /* 32 bits, 0x34..0x37 */
	KMOT_REG_SPEED = 0x38,    /* 16 bits on the Khepera III's firmware */
	KMOT_REG_KP_SPEED = 0x3e, /* 16 bits */
	KMOT_REG_KD_SPEED = 0x40, /* 16 bits */
	KMOT_REG_KI_SPEED = 0x42, /* 16 bits */
	KMOT_REG_SAMPLE_TIME_L = 0x44,
	KMOT_REG_SAMPLE_TIME_H = 0x45,
	KMOT_REG_BLOCKED_TIME = 0x46,
	KMOT_REG_NEAR_TARGET_MARGIN = 0x60
};

enum kmot_mode {
	KMOT_MODE_IDLE = 0,
	KMOT_MODE_NORMAL = 1,
	KMOT_MODE_STOP_MOTOR = 2
};

enum kmot_control {
	KMOT_CONTROL_OPEN_LOOP = 0,
	KMOT_CONTROL_POSITION = 1,
	KMOT_CONTROL_SPEED = 3
};

#define KMOT_SETPOINT_SOURCE_I2C 0

enum kmot_sw_option {
	KMOT_SW_ANTI_WINDUP = 1 << 1,
	KMOT_SW_STOP_WHEN_BLOCKED = 1 << 5,
	KMOT_SW_INVERT_DIRECTION = 1 << 7
};

/* Controller tuning K-Team's own programs use on the Khepera III. */
#define KMOT_SAMPLE_TIME 1550
#define KMOT_NEAR_TARGET_MARGIN 6
#define KMOT_BLOCKED_TIME 10
#define KMOT_KP_SPEED 620
#define KMOT_KD_SPEED 3
#define KMOT_KI_SPEED 10

/* Register access on the controller at addr. */
enum hal_status kmot_write8(const struct kb_transport *bus, uint8_t addr,
			    uint8_t reg, uint8_t value);
enum hal_status kmot_write16(const struct kb_transport *bus, uint8_t addr,
			     uint8_t reg, uint16_t value);
enum hal_status kmot_write32(const struct kb_transport *bus, uint8_t addr,
			     uint8_t reg, uint32_t value);
/* Reads leave *value 0 on failure. */
enum hal_status kmot_read8(const struct kb_transport *bus, uint8_t addr,
			   uint8_t reg, uint8_t *value);
enum hal_status kmot_read32(const struct kb_transport *bus, uint8_t addr,
			    uint8_t reg, uint32_t *value);

/*
 * Put the controller at addr into speed regulation with a zero set point:
 * idle, K-Team's sample time, margin, options (direction inverted if
 * invert), cleared errors, blocked time and speed PID, then control type
 * speed, set point 0 from I2C, mode normal. Stops at the first failure.
 */
enum hal_status kmot_init_speed(const struct kb_transport *bus, uint8_t addr,
				int invert);

/*
 * Command speed set point (controller units) on addr. Reads the mode first:
 * a controller that is not in normal mode (it reset, or was stopped) is
 * put back in speed regulation before the set point is written.
 */
enum hal_status kmot_set_speed(const struct kb_transport *bus, uint8_t addr,
			       int32_t setpoint);

/* Set point 0, then mode stop-motor: for leaving the robot at rest. */
enum hal_status kmot_stop(const struct kb_transport *bus, uint8_t addr);

/* The 32-bit encoder position of addr (pulses). */
enum hal_status kmot_read_position(const struct kb_transport *bus, uint8_t addr,
				   int32_t *position);

/*
 * Speed units per mm/s for the dsPIC firmware version the 'B' command
 * reports: 144.01 below version 3, 218.72 from 3 on (K-Team's
 * khepera3_test.c).
 */
double kh3_speed_units_per_mm_s(uint16_t dspic_version);

/*
 * The speed set point for a wheel PWM (clamped to +-HAL_WHEEL_PWM_MAX) when
 * HAL_WHEEL_PWM_MAX means max_speed_mm_s, rounded to nearest.
 */
int32_t kh3_wheel_setpoint(int16_t pwm, double max_speed_mm_s,
			   double units_per_mm_s);

#endif /* KH3_MOTOR_H */
