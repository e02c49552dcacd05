/*
 * test_kh3_dspic.c - the dsPIC protocol: byte-exact command frames, reply
 * decoding, and short, garbled and failed replies.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "fake_kh3.h"
#include "kh3_dspic.h"

/* log entry i is a write of exactly the n bytes of want to the dsPIC */
static void assert_frame(const struct fake_kh3 *f, size_t i,
			 const uint8_t *want, size_t n)
{
	assert_true(i < f->log_len);
	assert_int_equal(f->log[i].addr, 0x31);
	assert_int_equal(f->log[i].rx_len, 0);
	assert_int_equal(f->log[i].tx_len, n);
	assert_memory_equal(f->log[i].tx, want, n);
}

/* log entry i is a plain read of n bytes from the dsPIC */
static void assert_read(const struct fake_kh3 *f, size_t i, size_t n)
{
	assert_true(i < f->log_len);
	assert_int_equal(f->log[i].addr, 0x31);
	assert_int_equal(f->log[i].tx_len, 0);
	assert_int_equal(f->log[i].rx_len, n);
}

static void encodes_size_letter_args(void **state)
{
	uint8_t frame[8], args[2] = { 3, 9 };
	const uint8_t n[2] = { 0x02, 'N' };
	const uint8_t g[4] = { 0x04, 'G', 3, 9 };

	(void)state;
	assert_int_equal(kh3_encode(frame, sizeof(frame), 'N', NULL, 0), 2);
	assert_memory_equal(frame, n, 2);
	assert_int_equal(kh3_encode(frame, sizeof(frame), 'G', args, 2), 4);
	assert_memory_equal(frame, g, 4);
	/* does not fit, or arguments missing */
	assert_int_equal(kh3_encode(frame, 3, 'G', args, 2), 0);
	assert_int_equal(kh3_encode(frame, sizeof(frame), 'G', NULL, 2), 0);
	assert_int_equal(kh3_encode(NULL, 8, 'N', NULL, 0), 0);
}

static void proximity_frame_and_reply(void **state)
{
	struct fake_kh3_bus *x = *state;
	const uint8_t want[2] = { 0x02, 'N' };
	uint16_t v[11];
	struct kh3_ir_reading r;
	unsigned i;

	for (i = 0; i < 11; i++)
		v[i] = (uint16_t)(100 * (i + 1) + 7);
	v[3] = 0x0fab; /* both bytes matter */
	fake_kh3_ir(&x->fake, 'N', v, 0x12345678u);

	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_OK);
	assert_int_equal(x->fake.log_len, 3);
	assert_frame(&x->fake, 0, want, 2);
	assert_read(&x->fake, 1, 1);
	assert_read(&x->fake, 2, KH3_IR_REPLY_LEN);
	for (i = 0; i < 11; i++)
		assert_int_equal(r.value[i], v[i]);
	assert_int_equal(r.timestamp, 0x12345678u);
}

static void ambient_uses_letter_o(void **state)
{
	struct fake_kh3_bus *x = *state;
	const uint8_t want[2] = { 0x02, 'O' };
	uint16_t v[11] = { 4000, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 };
	struct kh3_ir_reading r;

	fake_kh3_ir(&x->fake, 'O', v, 99);
	assert_int_equal(kh3_read_ambient(&x->bus, &r), HAL_OK);
	assert_frame(&x->fake, 0, want, 2);
	assert_int_equal(r.value[0], 4000);
	assert_int_equal(r.value[10], 10);
	assert_int_equal(r.timestamp, 99);
}

static void sonar_frame_and_echoes(void **state)
{
	struct fake_kh3_bus *x = *state;
	const uint8_t want[3] = { 0x03, 'G', 3 };
	struct kh3_sonar_reading r;

	fake_kh3_sonar(&x->fake, 3, 2, 27);
	assert_int_equal(kh3_read_sonar(&x->bus, 3, &r), HAL_OK);
	assert_frame(&x->fake, 0, want, 3);
	assert_read(&x->fake, 2, KH3_SONAR_REPLY_LEN);
	assert_int_equal(r.echo_count, 2);
	assert_int_equal(r.echo[0].distance_cm, 27);
	assert_int_equal(r.echo[0].amplitude, 1000);
	assert_int_equal(r.echo[0].time, 100000);
	assert_int_equal(r.echo[1].distance_cm, 77);
	assert_int_equal(r.echo[1].time, 200000);
	assert_int_equal(r.echo[2].distance_cm, 0);
	assert_int_equal(r.noise, 1800);
}

static void revision_configure_and_led_frames(void **state)
{
	struct fake_kh3_bus *x = *state;
	const uint8_t b[2] = { 0x02, 'B' };
	const uint8_t c[5] = { 0x05, 'C', 0, 0, 31 };
	const uint8_t k[4] = { 0x04, 'K', 1, 1 };
	struct kh3_revision rev;

	assert_int_equal(kh3_read_revision(&x->bus, &rev), HAL_OK);
	assert_frame(&x->fake, 0, b, 2);
	assert_int_equal(rev.version, 3);
	assert_int_equal(rev.revision, 7);

	assert_int_equal(kh3_configure(&x->bus, KH3_CONFIG_SONAR_MASK, 31),
			 HAL_OK);
	assert_frame(&x->fake, 3, c, 5);
	assert_read(&x->fake, 5, 1);

	assert_int_equal(kh3_set_led(&x->bus, 1, 7), HAL_OK);
	assert_frame(&x->fake, 6, k, 4);
}

static void short_reply_is_drained_and_refused(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint8_t body[20];
	struct kh3_ir_reading r;

	memset(body, 0x11, sizeof(body));
	body[0] = 'n';
	fake_kh3_reply(&x->fake, 'N', sizeof(body), body, sizeof(body));
	memset(&r, 0xaa, sizeof(r));

	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_ERR_IO);
	/* all 20 announced bytes were read, then refused */
	assert_int_equal(x->fake.log_len, 3);
	assert_read(&x->fake, 2, 20);
	assert_int_equal(r.value[0], 0);
	assert_int_equal(r.timestamp, 0);
}

static void size_byte_lying_about_the_body(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint8_t body[27];
	struct kh3_ir_reading r;

	/* a correct body announced as 30 bytes: three bytes too many */
	memset(body, 0, sizeof(body));
	body[0] = 'n';
	fake_kh3_reply(&x->fake, 'N', 30, body, sizeof(body));
	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_ERR_IO);
	assert_read(&x->fake, 2, 30);
}

static void wrong_letter_is_garbled(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint8_t body[5] = { 'x', 3, 0, 7, 0 };
	struct kh3_revision rev;

	fake_kh3_reply(&x->fake, 'B', 5, body, 5);
	assert_int_equal(kh3_read_revision(&x->bus, &rev), HAL_ERR_IO);
	assert_int_equal(rev.version, 0);
	/* the uppercase letter is no answer either */
	body[0] = 'B';
	fake_kh3_reply(&x->fake, 'B', 5, body, 5);
	assert_int_equal(kh3_read_revision(&x->bus, &rev), HAL_ERR_IO);
}

static void absurd_size_is_not_read_further(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint8_t body[1] = { 'n' };
	struct kh3_ir_reading r;

	fake_kh3_reply(&x->fake, 'N', 0, body, 1);
	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_ERR_IO);
	assert_int_equal(x->fake.log_len, 2);

	fake_kh3_reply(&x->fake, 'N', 200, body, 1);
	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_ERR_IO);
	assert_int_equal(x->fake.log_len, 4);
}

static void unknown_command_answers_nothing(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint8_t frame[2] = { 2, 'Q' }, reply[1];

	/* the double answers size 0 to what it does not know */
	assert_int_equal(kh3_exchange(&x->bus, frame, 2, reply, 1), HAL_ERR_IO);
}

static void too_many_echoes_is_garbled(void **state)
{
	struct fake_kh3_bus *x = *state;
	struct kh3_sonar_reading r;

	fake_kh3_sonar(&x->fake, 1, 2, 40);
	x->fake.sonar[1].body[1] = 9; /* echo count 9 of 5 slots */
	assert_int_equal(kh3_read_sonar(&x->bus, 1, &r), HAL_ERR_IO);
	assert_int_equal(r.echo_count, 0);
	assert_int_equal(r.echo[0].distance_cm, 0);
}

static void each_failed_transfer_fails_the_read(void **state)
{
	struct fake_kh3_bus *x = *state;
	uint16_t v[11] = { 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5 };
	struct kh3_ir_reading r;
	long step;

	fake_kh3_ir(&x->fake, 'N', v, 3);
	/* fail the command write, the size read, then the body read */
	for (step = 0; step < 3; step++) {
		x->fake.log_len = 0;
		x->fake.fail_from = x->fake.transfers + step;
		x->fake.fail_count = 1;
		memset(&r, 0xaa, sizeof(r));
		assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_ERR_IO);
		assert_int_equal(x->fake.log_len, (size_t)step + 1);
		assert_true(x->fake.log[step].failed);
		assert_int_equal(r.value[4], 0);
	}
	/* and the bus recovers */
	x->fake.fail_from = -1;
	assert_int_equal(kh3_read_proximity(&x->bus, &r), HAL_OK);
	assert_int_equal(r.value[4], 5);
}

static void bad_arguments_send_nothing(void **state)
{
	struct fake_kh3_bus *x = *state;
	struct kh3_sonar_reading r;

	assert_int_equal(kh3_read_sonar(&x->bus, 0, &r), HAL_ERR_ARG);
	assert_int_equal(kh3_read_sonar(&x->bus, 6, &r), HAL_ERR_ARG);
	assert_int_equal(kh3_set_led(&x->bus, 2, 1), HAL_ERR_ARG);
	assert_int_equal(kh3_read_proximity(&x->bus, NULL), HAL_ERR_ARG);
	assert_int_equal(kh3_read_revision(NULL, NULL), HAL_ERR_ARG);
	assert_int_equal(x->fake.log_len, 0);
}

static void decoders_check_length_and_letter(void **state)
{
	uint8_t reply[KH3_SONAR_REPLY_LEN];
	struct kh3_ir_reading ir;
	struct kh3_sonar_reading us;
	struct kh3_revision rev;

	(void)state;
	memset(reply, 0, sizeof(reply));
	reply[0] = 'n';
	assert_int_equal(kh3_decode_ir(reply, KH3_IR_REPLY_LEN, 'n', &ir),
			 HAL_OK);
	assert_int_equal(kh3_decode_ir(reply, KH3_IR_REPLY_LEN - 1, 'n', &ir),
			 HAL_ERR_IO);
	assert_int_equal(kh3_decode_ir(reply, KH3_IR_REPLY_LEN, 'o', &ir),
			 HAL_ERR_IO);
	reply[0] = 'g';
	assert_int_equal(kh3_decode_sonar(reply, sizeof(reply), &us), HAL_OK);
	assert_int_equal(kh3_decode_sonar(reply, 44, &us), HAL_ERR_IO);
	reply[0] = 'b';
	assert_int_equal(kh3_decode_revision(reply, 5, &rev), HAL_OK);
	assert_int_equal(kh3_decode_revision(reply, 6, &rev), HAL_ERR_IO);
	assert_int_equal(kh3_decode_revision(NULL, 5, &rev), HAL_ERR_ARG);
}

/* A test on a fresh fake robot (fake_kh3_bus_setup). */
#define BUS_TEST(f) \
	cmocka_unit_test_setup_teardown(f, fake_kh3_bus_setup, \
					fake_kh3_bus_teardown)

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(encodes_size_letter_args),
		BUS_TEST(proximity_frame_and_reply),
		BUS_TEST(ambient_uses_letter_o),
		BUS_TEST(sonar_frame_and_echoes),
		BUS_TEST(revision_configure_and_led_frames),
		BUS_TEST(short_reply_is_drained_and_refused),
		BUS_TEST(size_byte_lying_about_the_body),
		BUS_TEST(wrong_letter_is_garbled),
		BUS_TEST(absurd_size_is_not_read_further),
		BUS_TEST(unknown_command_answers_nothing),
		BUS_TEST(too_many_echoes_is_garbled),
		BUS_TEST(each_failed_transfer_fails_the_read),
		BUS_TEST(bad_arguments_send_nothing),
		cmocka_unit_test(decoders_check_length_and_letter),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
