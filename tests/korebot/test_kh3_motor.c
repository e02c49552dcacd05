/*
 * test_kh3_motor.c - the motor controllers: register frames byte for byte,
 * the speed-regulation set-up, set points, stop, and the PWM mapping.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "fake_kh3.h"
#include "kh3_motor.h"

/* log entry i writes {reg, value} to addr */
static void assert_write(const struct fake_kh3 *f, size_t i, uint8_t addr,
			 uint8_t reg, uint8_t value)
{
	assert_true(i < f->log_len);
	assert_int_equal(f->log[i].addr, addr);
	assert_int_equal(f->log[i].tx_len, 2);
	assert_int_equal(f->log[i].rx_len, 0);
	assert_int_equal(f->log[i].tx[0], reg);
	assert_int_equal(f->log[i].tx[1], value);
}

/* log entry i reads one byte of reg from addr with a repeated start */
static void assert_reg_read(const struct fake_kh3 *f, size_t i, uint8_t addr,
			    uint8_t reg)
{
	assert_true(i < f->log_len);
	assert_int_equal(f->log[i].addr, addr);
	assert_int_equal(f->log[i].tx_len, 1);
	assert_int_equal(f->log[i].rx_len, 1);
	assert_int_equal(f->log[i].tx[0], reg);
}

/* the last write of reg to addr in the log, or -1 */
static int last_write(const struct fake_kh3 *f, uint8_t addr, uint8_t reg)
{
	size_t i;

	for (i = f->log_len; i-- > 0;)
		if (f->log[i].addr == addr && f->log[i].tx_len == 2 &&
		    f->log[i].tx[0] == reg)
			return f->log[i].tx[1];
	return -1;
}

static void write32_msb_first_address_repeated(void **state)
{
	struct fake_kh3_bus *x = *state;

	assert_int_equal(kmot_write32(&x->bus, 0x29, KMOT_REG_SETPOINT,
				      0x11223344u),
			 HAL_OK);
	assert_int_equal(x->fake.log_len, 4);
	assert_write(&x->fake, 0, 0x29, 0x32, 0x11);
	assert_write(&x->fake, 1, 0x29, 0x31, 0x22);
	assert_write(&x->fake, 2, 0x29, 0x30, 0x33);
	assert_write(&x->fake, 3, 0x29, 0x2f, 0x44);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0x11223344);
}

static void write16_and_write8(void **state)
{
	struct fake_kh3_bus *x = *state;

	assert_int_equal(kmot_write16(&x->bus, 0x2a, KMOT_REG_KP_SPEED, 620),
			 HAL_OK);
	assert_write(&x->fake, 0, 0x2a, 0x3f, 0x02);
	assert_write(&x->fake, 1, 0x2a, 0x3e, 0x6c);
	assert_int_equal(kmot_write8(&x->bus, 0x2a, KMOT_REG_MODE, 2), HAL_OK);
	assert_write(&x->fake, 2, 0x2a, 0x28, 2);
	assert_int_equal(x->fake.log_len, 3);
}

static void read32_msb_first_and_sign(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint32_t v;
	int32_t pos;

	x->fake.regs[0][0x34] = 0x78;
	x->fake.regs[0][0x35] = 0x56;
	x->fake.regs[0][0x36] = 0x34;
	x->fake.regs[0][0x37] = 0x12;
	assert_int_equal(kmot_read32(&x->bus, 0x29, KMOT_REG_POSITION, &v),
			 HAL_OK);
	assert_int_equal(v, 0x12345678u);
	assert_reg_read(&x->fake, 0, 0x29, 0x37);
	assert_reg_read(&x->fake, 1, 0x29, 0x36);
	assert_reg_read(&x->fake, 2, 0x29, 0x35);
	assert_reg_read(&x->fake, 3, 0x29, 0x34);

	/* -2 on the right wheel */
	x->fake.regs[1][0x34] = 0xfe;
	x->fake.regs[1][0x35] = 0xff;
	x->fake.regs[1][0x36] = 0xff;
	x->fake.regs[1][0x37] = 0xff;
	assert_int_equal(kmot_read_position(&x->bus, 0x2a, &pos), HAL_OK);
	assert_int_equal(pos, -2);
}

static void init_puts_speed_regulation_at_zero(void **state)
{
	struct fake_kh3_bus *x = *state;

	x->fake.regs[0][KMOT_REG_SETPOINT] = 0x55; /* a stale set point */
	assert_int_equal(kmot_init_speed(&x->bus, KH3_MOTOR_LEFT_ADDR, 1),
			 HAL_OK);
	/* first idle, last normal */
	assert_write(&x->fake, 0, 0x29, KMOT_REG_MODE, KMOT_MODE_IDLE);
	assert_write(&x->fake, x->fake.log_len - 1, 0x29, KMOT_REG_MODE,
		     KMOT_MODE_NORMAL);
	/* anti-windup, stop when blocked, and the left wheel inverted */
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_SW_OPTIONS),
			 0xa2);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_HW_OPTIONS), 0);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_SAMPLE_TIME_H),
			 0x06);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_SAMPLE_TIME_L),
			 0x0e);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_KP_SPEED), 0x6c);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_KP_SPEED + 1),
			 0x02);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_KI_SPEED), 10);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_CONTROL_TYPE),
			 KMOT_CONTROL_SPEED);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_SETPOINT_SOURCE),
			 0);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_equal(fake_kh3_count(&x->fake, 0, 0x2a), 0);

	/* the right wheel is not inverted */
	assert_int_equal(kmot_init_speed(&x->bus, KH3_MOTOR_RIGHT_ADDR, 0),
			 HAL_OK);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_SW_OPTIONS),
			 0x22);
}

static void set_speed_in_normal_mode(void **state)
{
	struct fake_kh3_bus *x = *state;

	x->fake.regs[1][KMOT_REG_MODE] = KMOT_MODE_NORMAL;
	assert_int_equal(kmot_set_speed(&x->bus, 0x2a, -300), HAL_OK);
	assert_int_equal(x->fake.log_len, 5);
	assert_reg_read(&x->fake, 0, 0x2a, KMOT_REG_MODE);
	/* -300 = 0xfffffed4 */
	assert_write(&x->fake, 1, 0x2a, 0x32, 0xff);
	assert_write(&x->fake, 2, 0x2a, 0x31, 0xff);
	assert_write(&x->fake, 3, 0x2a, 0x30, 0xfe);
	assert_write(&x->fake, 4, 0x2a, 0x2f, 0xd4);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x2a), -300);
}

static void set_speed_rearms_a_reset_controller(void **state)
{
	struct fake_kh3_bus *x = *state;

	x->fake.regs[0][KMOT_REG_MODE] = KMOT_MODE_IDLE; /* it rebooted */
	assert_int_equal(kmot_set_speed(&x->bus, 0x29, 4000), HAL_OK);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_MODE),
			 KMOT_MODE_NORMAL);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_CONTROL_TYPE),
			 KMOT_CONTROL_SPEED);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 4000);
	/* the set point is in place before the mode goes normal */
	assert_write(&x->fake, x->fake.log_len - 1, 0x29, KMOT_REG_MODE,
		     KMOT_MODE_NORMAL);
}

static void stop_zeroes_then_stops(void **state)
{
	struct fake_kh3_bus *x = *state;

	x->fake.regs[0][KMOT_REG_SETPOINT] = 0x40;
	assert_int_equal(kmot_stop(&x->bus, 0x29), HAL_OK);
	assert_int_equal(x->fake.log_len, 5);
	assert_write(&x->fake, 3, 0x29, 0x2f, 0);
	assert_write(&x->fake, 4, 0x29, KMOT_REG_MODE, KMOT_MODE_STOP_MOTOR);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
}

static void failures_stop_at_the_first_transaction(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint32_t v = 0xdead;

	/* the mode read fails: nothing is written */
	fake_kh3_fail_next(&x->fake, 1);
	assert_int_equal(kmot_set_speed(&x->bus, 0x29, 100), HAL_ERR_IO);
	assert_int_equal(x->fake.log_len, 1);
	assert_int_equal(last_write(&x->fake, 0x29, 0x2f), -1);

	/* a failed byte of a 32-bit write ends it there */
	x->fake.log_len = 0;
	fake_kh3_fail_next(&x->fake, 1);
	assert_int_equal(kmot_write32(&x->bus, 0x2a, 0x2f, 5), HAL_ERR_IO);
	assert_int_equal(x->fake.log_len, 1);

	fake_kh3_fail_next(&x->fake, 1);
	assert_int_equal(kmot_read32(&x->bus, 0x2a, 0x34, &v), HAL_ERR_IO);
	assert_int_equal(v, 0);

	/* a controller that does not answer at all */
	x->fake.fail_addr = 0x2a;
	assert_int_equal(kmot_init_speed(&x->bus, 0x2a, 0), HAL_ERR_IO);
}

static void pwm_maps_to_speed_units(void **state)
{
	(void)state;
	assert_true(kh3_speed_units_per_mm_s(2) == 144.01);
	assert_true(kh3_speed_units_per_mm_s(3) == 218.72);
	assert_true(kh3_speed_units_per_mm_s(4) == 218.72);
	/* full PWM = 300 mm/s */
	assert_int_equal(kh3_wheel_setpoint(1000, 300.0, 218.72), 65616);
	assert_int_equal(kh3_wheel_setpoint(-1000, 300.0, 218.72), -65616);
	/* out of range is clamped */
	assert_int_equal(kh3_wheel_setpoint(2000, 300.0, 218.72), 65616);
	assert_int_equal(kh3_wheel_setpoint(-32768, 300.0, 218.72), -65616);
	/* halves round away from zero */
	assert_int_equal(kh3_wheel_setpoint(500, 300.0, 144.01), 21602);
	assert_int_equal(kh3_wheel_setpoint(-500, 300.0, 144.01), -21602);
	assert_int_equal(kh3_wheel_setpoint(0, 300.0, 144.01), 0);
	/* nonsense scales give no motion */
	assert_int_equal(kh3_wheel_setpoint(1000, 0.0, 144.01), 0);
	assert_int_equal(kh3_wheel_setpoint(1000, 300.0, -1.0), 0);
}

/* A test on a fresh fake robot (fake_kh3_bus_setup). */
#define BUS_TEST(f) \
	cmocka_unit_test_setup_teardown(f, fake_kh3_bus_setup, \
					fake_kh3_bus_teardown)

int main(void)
{
	const struct CMUnitTest tests[] = {
		BUS_TEST(write32_msb_first_address_repeated),
		BUS_TEST(write16_and_write8),
		BUS_TEST(read32_msb_first_and_sign),
		BUS_TEST(init_puts_speed_regulation_at_zero),
		BUS_TEST(set_speed_in_normal_mode),
		BUS_TEST(set_speed_rearms_a_reset_controller),
		BUS_TEST(stop_zeroes_then_stops),
		BUS_TEST(failures_stop_at_the_first_transaction),
		cmocka_unit_test(pwm_maps_to_speed_units),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
