/*
 * kh3_motor.c - register access and speed control of the Khepera III's
 * motor controllers.
 */
#include "kh3_motor.h"

#include <math.h>

enum hal_status kmot_write8(const struct kb_transport *bus, uint8_t addr,
			    uint8_t reg, uint8_t value)
{
	uint8_t frame[2];

	if (!bus || !bus->transfer)
		return HAL_ERR_ARG;
	frame[0] = reg;
	frame[1] = value;
	if (bus->transfer(bus->ctx, addr, frame, sizeof(frame), NULL, 0))
		return HAL_ERR_IO;
	return HAL_OK;
}

/* Write bytes bytes of value to reg..reg+bytes-1, most significant first. */
static enum hal_status write_msb_first(const struct kb_transport *bus,
				       uint8_t addr, uint8_t reg,
				       uint32_t value, unsigned bytes)
{
	enum hal_status st = HAL_OK;
	unsigned i;

	for (i = bytes; i-- > 0 && st == HAL_OK;)
		st = kmot_write8(bus, addr, (uint8_t)(reg + i),
				 (uint8_t)(value >> (8 * i)));
	return st;
}

enum hal_status kmot_write16(const struct kb_transport *bus, uint8_t addr,
			     uint8_t reg, uint16_t value)
{
	return write_msb_first(bus, addr, reg, value, 2);
}

enum hal_status kmot_write32(const struct kb_transport *bus, uint8_t addr,
			     uint8_t reg, uint32_t value)
{
	return write_msb_first(bus, addr, reg, value, 4);
}

enum hal_status kmot_read8(const struct kb_transport *bus, uint8_t addr,
			   uint8_t reg, uint8_t *value)
{
	if (!value)
		return HAL_ERR_ARG;
	*value = 0;
	if (!bus || !bus->transfer)
		return HAL_ERR_ARG;
	if (bus->transfer(bus->ctx, addr, &reg, 1, value, 1)) {
		*value = 0;
		return HAL_ERR_IO;
	}
	return HAL_OK;
}

enum hal_status kmot_read32(const struct kb_transport *bus, uint8_t addr,
			    uint8_t reg, uint32_t *value)
{
	uint32_t v = 0;
	uint8_t byte;
	unsigned i;
	enum hal_status st;

	if (!value)
		return HAL_ERR_ARG;
	*value = 0;
	for (i = 4; i-- > 0;) {
		st = kmot_read8(bus, addr, (uint8_t)(reg + i), &byte);
		if (st != HAL_OK)
			return st;
		v |= (uint32_t)byte << (8 * i);
	}
	*value = v;
	return HAL_OK;
}

/* Control type speed, set point, source I2C, mode normal. */
static enum hal_status arm_speed(const struct kb_transport *bus, uint8_t addr,
				 int32_t setpoint)
{
	enum hal_status st;

	st = kmot_write8(bus, addr, KMOT_REG_CONTROL_TYPE, KMOT_CONTROL_SPEED);
	if (st == HAL_OK)
		st = kmot_write32(bus, addr, KMOT_REG_SETPOINT,
				  (uint32_t)setpoint);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_SETPOINT_SOURCE,
				 KMOT_SETPOINT_SOURCE_I2C);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_MODE, KMOT_MODE_NORMAL);
	return st;
}

enum hal_status kmot_init_speed(const struct kb_transport *bus, uint8_t addr,
				int invert)
{
	uint8_t sw = KMOT_SW_ANTI_WINDUP | KMOT_SW_STOP_WHEN_BLOCKED;
	enum hal_status st;

	if (invert)
		sw |= KMOT_SW_INVERT_DIRECTION;

	st = kmot_write8(bus, addr, KMOT_REG_MODE, KMOT_MODE_IDLE);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_SAMPLE_TIME_H,
				 (uint8_t)(KMOT_SAMPLE_TIME >> 8));
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_SAMPLE_TIME_L,
				 (uint8_t)(KMOT_SAMPLE_TIME & 0xff));
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_NEAR_TARGET_MARGIN,
				 KMOT_NEAR_TARGET_MARGIN);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_HW_OPTIONS, 0);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_SW_OPTIONS, sw);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_ERROR_FLAGS, 0);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_BLOCKED_TIME,
				 KMOT_BLOCKED_TIME);
	if (st == HAL_OK)
		st = kmot_write16(bus, addr, KMOT_REG_KP_SPEED, KMOT_KP_SPEED);
	if (st == HAL_OK)
		st = kmot_write16(bus, addr, KMOT_REG_KD_SPEED, KMOT_KD_SPEED);
	if (st == HAL_OK)
		st = kmot_write16(bus, addr, KMOT_REG_KI_SPEED, KMOT_KI_SPEED);
	if (st == HAL_OK)
		st = arm_speed(bus, addr, 0);
	return st;
}

enum hal_status kmot_set_speed(const struct kb_transport *bus, uint8_t addr,
			       int32_t setpoint)
{
	uint8_t mode;
	enum hal_status st;

	st = kmot_read8(bus, addr, KMOT_REG_MODE, &mode);
	if (st != HAL_OK)
		return st;
	if (mode != KMOT_MODE_NORMAL)
		return arm_speed(bus, addr, setpoint);
	return kmot_write32(bus, addr, KMOT_REG_SETPOINT, (uint32_t)setpoint);
}

enum hal_status kmot_stop(const struct kb_transport *bus, uint8_t addr)
{
	enum hal_status st;

	st = kmot_write32(bus, addr, KMOT_REG_SETPOINT, 0);
	if (st == HAL_OK)
		st = kmot_write8(bus, addr, KMOT_REG_MODE,
				 KMOT_MODE_STOP_MOTOR);
	return st;
}

enum hal_status kmot_read_position(const struct kb_transport *bus, uint8_t addr,
				   int32_t *position)
{
	uint32_t raw;
	enum hal_status st;

	if (!position)
		return HAL_ERR_ARG;
	st = kmot_read32(bus, addr, KMOT_REG_POSITION, &raw);
	/* two's complement on the wire; avoid the implementation-defined
	 * unsigned-to-signed conversion */
	if (raw & 0x80000000u)
		*position = -(int32_t)(~raw) - 1;
	else
		*position = (int32_t)raw;
	return st;
}

double kh3_speed_units_per_mm_s(uint16_t dspic_version)
{
	return dspic_version < 3 ? 144.01 : 218.72;
}

int32_t kh3_wheel_setpoint(int16_t pwm, double max_speed_mm_s,
			   double units_per_mm_s)
{
	double sp;

	if (pwm > HAL_WHEEL_PWM_MAX)
		pwm = HAL_WHEEL_PWM_MAX;
	if (pwm < -HAL_WHEEL_PWM_MAX)
		pwm = -HAL_WHEEL_PWM_MAX;
	if (!(max_speed_mm_s > 0.0) || !(units_per_mm_s > 0.0))
		return 0;
	sp = (double)pwm / HAL_WHEEL_PWM_MAX * max_speed_mm_s * units_per_mm_s;
	if (sp > 2147483647.0)
		sp = 2147483647.0;
	if (sp < -2147483647.0)
		sp = -2147483647.0;
	return (int32_t)(sp < 0.0 ? -floor(-sp + 0.5) : floor(sp + 0.5));
}
