/*
 * test_kb_loop.c - the robot's control loop on a fake clock: absolute
 * deadlines, fatal faults, signals, and the wheels stopped at every end.
 */
#define _POSIX_C_SOURCE 200112L

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "fake_kh3.h"
#include "kb_loop.h"
#include "kh3_motor.h"
#include "korebot_hal.h"

#define MAX_SLEEPS 64

struct fix {
	struct fake_kh3 fake;
	struct kb_transport bus;
	hal_t *hal;
	volatile sig_atomic_t stop;

	/* the fake clock and what the loop did with it */
	int64_t now_ns;
	int64_t deadline_ns[MAX_SLEEPS];
	int sleeps;
	int eintr_sleeps; /* this many sleeps fail with EINTR first */
	int fail_sleep;   /* sleeps fail with EIO */
	int fail_now_at;  /* the now() call of this number fails; -1 never */
	int now_calls;

	/* the step */
	int steps;
	int64_t step_cost_ns;
	int64_t slow_step_ns; /* extra cost of step number slow_step */
	int slow_step;
	const char *faults; /* per step: 'f' fault, else fine */
	int stop_at_step;   /* set stop during this step; 0 never */
	int drive;          /* the step commands the wheels */
};

static int fake_now(void *ctx, struct timespec *ts)
{
	struct fix *x = ctx;

	if (x->now_calls++ == x->fail_now_at)
		return -1;
	ts->tv_sec = (time_t)(x->now_ns / 1000000000);
	ts->tv_nsec = (long)(x->now_ns % 1000000000);
	return 0;
}

static int fake_sleep_until(void *ctx, const struct timespec *deadline)
{
	struct fix *x = ctx;
	int64_t d = (int64_t)deadline->tv_sec * 1000000000 + deadline->tv_nsec;

	if (x->fail_sleep) {
		errno = EIO;
		return -1;
	}
	if (x->sleeps < MAX_SLEEPS)
		x->deadline_ns[x->sleeps] = d;
	x->sleeps++;
	if (x->eintr_sleeps > 0) {
		x->eintr_sleeps--;
		errno = EINTR;
		return -1;
	}
	if (d > x->now_ns)
		x->now_ns = d;
	return 0;
}

static int fake_step(void *ctx)
{
	struct fix *x = ctx;
	int n = ++x->steps;
	int fault = x->faults && (size_t)(n - 1) < strlen(x->faults) &&
		    x->faults[n - 1] == 'f';

	x->now_ns += x->step_cost_ns;
	if (n == x->slow_step)
		x->now_ns += x->slow_step_ns;
	if (x->drive)
		hal_wheels_set(x->hal, 500, 500);
	if (n == x->stop_at_step)
		x->stop = 1;
	return fault ? -1 : 0;
}

static struct kb_loop_ops ops_of(struct fix *x)
{
	struct kb_loop_ops ops;

	ops.ctx = x;
	ops.step = fake_step;
	ops.now = fake_now;
	ops.sleep_until = fake_sleep_until;
	return ops;
}

static int setup(void **state)
{
	struct korebot_hal_config cfg = korebot_hal_config_default();
	struct fix *x = calloc(1, sizeof(*x));
	char err[128];

	if (!x)
		return -1;
	fake_kh3_init(&x->fake);
	x->bus = fake_kh3_transport(&x->fake);
	x->hal = korebot_hal_create(&cfg, &x->bus, NULL, NULL, err,
				    sizeof(err));
	if (!x->hal) {
		free(x);
		return -1;
	}
	x->now_ns = 10 * (int64_t)1000000000;
	x->fail_now_at = -1;
	*state = x;
	return 0;
}

static int teardown(void **state)
{
	struct fix *x = *state;

	korebot_hal_destroy(x->hal);
	free(x);
	return 0;
}

static struct kb_loop_config config(double tick_s, uint32_t max_faults,
				    uint64_t max_steps)
{
	struct kb_loop_config c;

	c.tick_s = tick_s;
	c.max_faults = max_faults;
	c.max_steps = max_steps;
	return c;
}

/* Both controllers stopped: set point 0, stop-motor mode. */
static void assert_motors_stopped(const struct fix *x)
{
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x2a), 0);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x2a, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);
}

static void deadlines_are_absolute(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 4);
	struct kb_loop_ops ops = ops_of(x);
	int i;

	x->step_cost_ns = 13000000; /* 13 ms of work per step */
	x->drive = 1;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop), KB_LOOP_DONE);
	assert_int_equal(x->steps, 4);
	assert_int_equal(x->sleeps, 4);
	/* 10.05, 10.10, ...: the work does not push the schedule back */
	for (i = 0; i < 4; i++)
		assert_true(x->deadline_ns[i] ==
			    10 * (int64_t)1000000000 + (i + 1) * 50000000);
	assert_motors_stopped(x);
}

static void overrun_restarts_the_schedule(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 4);
	struct kb_loop_ops ops = ops_of(x);
	int64_t t0 = x->now_ns;

	x->slow_step = 2;
	x->slow_step_ns = 200000000; /* step 2 takes 0.2 s */
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop), KB_LOOP_DONE);
	assert_true(x->deadline_ns[0] == t0 + 50000000);
	/* step 2 ended at t0 + 0.25 s: no catch-up burst at 0.10, 0.15 */
	assert_true(x->deadline_ns[1] == t0 + 250000000);
	assert_true(x->deadline_ns[2] == t0 + 300000000);
}

static void faults_in_a_row_are_fatal(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 100);
	struct kb_loop_ops ops = ops_of(x);

	x->drive = 1;
	x->faults = "ff.fff....";
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_FATAL_SENSORS);
	/* a good step in between resets the count */
	assert_int_equal(x->steps, 6);
	assert_motors_stopped(x);
}

static void failing_wheels_are_fatal(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 4, 100);
	struct kb_loop_ops ops = ops_of(x);

	x->drive = 1;
	x->fake.fail_addr = 0x2a;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_FATAL_WHEELS);
	assert_int_equal(x->steps, 4);
	/* the controller that still answers was stopped */
	assert_int_equal(fake_kh3_setpoint(&x->fake, 0x29), 0);
	assert_int_equal(fake_kh3_reg(&x->fake, 0x29, KMOT_REG_MODE),
			 KMOT_MODE_STOP_MOTOR);
}

static void a_signal_ends_the_run(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 0);
	struct kb_loop_ops ops = ops_of(x);

	x->drive = 1;
	x->stop_at_step = 5;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_STOPPED);
	assert_int_equal(x->steps, 5);
	assert_motors_stopped(x);
}

static void interrupted_sleep_resumes_or_stops(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 2);
	struct kb_loop_ops ops = ops_of(x);

	/* an EINTR without a stop request: sleep again, same deadline */
	x->eintr_sleeps = 1;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop), KB_LOOP_DONE);
	assert_int_equal(x->sleeps, 3);
	assert_true(x->deadline_ns[0] == x->deadline_ns[1]);

	/* an EINTR with one: end at once */
	x->steps = x->sleeps = 0;
	x->eintr_sleeps = 1;
	x->stop_at_step = 1;
	c.max_steps = 0;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_STOPPED);
	assert_int_equal(x->steps, 1);
	assert_int_equal(x->sleeps, 1);
}

static void clock_failures_are_fatal(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 10);
	struct kb_loop_ops ops = ops_of(x);

	x->drive = 1;
	x->fail_now_at = 0;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_FATAL_CLOCK);
	assert_int_equal(x->steps, 0);
	assert_motors_stopped(x);

	x->now_calls = 0;
	x->fail_now_at = 2; /* after the second step */
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_FATAL_CLOCK);
	assert_int_equal(x->steps, 2);

	x->steps = 0;
	x->fail_now_at = -1;
	x->fail_sleep = 1;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_FATAL_CLOCK);
	assert_int_equal(x->steps, 1);
	assert_motors_stopped(x);
}

static void bad_arguments_run_nothing(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.05, 3, 10);
	struct kb_loop_ops ops = ops_of(x);

	assert_int_equal(kb_loop_run(NULL, &c, &ops, &x->stop),
			 KB_LOOP_BAD_ARGS);
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, NULL), KB_LOOP_BAD_ARGS);
	c.tick_s = 0.0;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_BAD_ARGS);
	c.tick_s = 11.0;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_BAD_ARGS);
	c.tick_s = 0.05;
	c.max_faults = 0;
	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop),
			 KB_LOOP_BAD_ARGS);
	assert_int_equal(x->steps, 0);
	assert_string_equal(kb_loop_end_name(KB_LOOP_STOPPED),
			    "stopped by a signal");
}

static void real_clock_runs(void **state)
{
	struct fix *x = *state;
	struct kb_loop_config c = config(0.001, 3, 2);
	struct kb_loop_ops ops = kb_loop_ops_monotonic(fake_step, x);

	assert_int_equal(kb_loop_run(x->hal, &c, &ops, &x->stop), KB_LOOP_DONE);
	assert_int_equal(x->steps, 2);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
	const struct CMUnitTest tests[] = {
		T(deadlines_are_absolute),
		T(overrun_restarts_the_schedule),
		T(faults_in_a_row_are_fatal),
		T(failing_wheels_are_fatal),
		T(a_signal_ends_the_run),
		T(interrupted_sleep_resumes_or_stops),
		T(clock_failures_are_fatal),
		T(bad_arguments_run_nothing),
		T(real_clock_runs),
	};
#undef T

	return cmocka_run_group_tests(tests, NULL, NULL);
}
