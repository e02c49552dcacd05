/*
 * fake_kh3.h - a test double of the Khepera III's I2C devices behind a
 * struct kb_transport: the dsPIC at 0x31 and the motor controllers at 0x29
 * and 0x2a.
 *
 * It logs every transaction byte for byte, answers dsPIC commands with
 * replies the test sets (or garbles), keeps a register file per motor
 * controller and fails chosen transactions. No global state: one struct per
 * test. C99.
 */
#ifndef FAKE_KH3_H
#define FAKE_KH3_H

#include <stddef.h>
#include <stdint.h>

#include "kb_transport.h"

#define FAKE_LOG_MAX 1024
#define FAKE_BYTES_MAX 64

struct fake_xfer {
	uint8_t addr;
	uint8_t tx[FAKE_BYTES_MAX];
	size_t tx_len;
	size_t rx_len;
	int failed; /* the double made this transfer fail */
};

struct fake_reply {
	int set;
	uint8_t size;                 /* the size byte, read first */
	uint8_t body[FAKE_BYTES_MAX]; /* what the following reads return */
	size_t body_len;
};

struct fake_kh3 {
	struct fake_xfer log[FAKE_LOG_MAX];
	size_t log_len;
	int log_overflow;
	long transfers; /* every transfer so far, failed ones included */

	/* failures: transfers number fail_from .. fail_from+fail_count-1 */
	long fail_from;
	long fail_count;
	int fail_addr; /* every transfer to this address fails; -1 none */

	/* dsPIC: replies per command letter, 'G' per sensor 1..5 */
	struct fake_reply reply[128];
	struct fake_reply sonar[6];
	uint8_t out[1 + FAKE_BYTES_MAX]; /* the reply being read out */
	size_t out_len, out_pos;

	/* motor controllers: [0] = 0x29, [1] = 0x2a */
	uint8_t regs[2][256];
};

/* A fresh double: no failures; replies for 'B' (version 3 revision 7),
 * 'C', 'K', 'N' and 'O' (all zero, time stamp 1), 'G' (no echo); motor
 * registers zero. */
void fake_kh3_init(struct fake_kh3 *f);

/* The transport of f, which must outlive it. */
struct kb_transport fake_kh3_transport(struct fake_kh3 *f);

/* Reply body (letter first) to letter, announced with size byte size
 * (normally len; anything else makes a short or long reply). */
void fake_kh3_reply(struct fake_kh3 *f, char letter, uint8_t size,
		    const uint8_t *body, size_t len);

/* A well-formed 'n'/'o' reply with the 11 values and time stamp. */
void fake_kh3_ir(struct fake_kh3 *f, char letter, const uint16_t value[11],
		 uint32_t stamp);

/* A well-formed 'g' reply for sensor 1..5: echoes echoes, the first at
 * first_cm, the others 50 cm further each. */
void fake_kh3_sonar(struct fake_kh3 *f, unsigned sensor, uint16_t echoes,
		    uint16_t first_cm);

/* Fail count transfers starting with the next one. */
void fake_kh3_fail_next(struct fake_kh3 *f, long count);

/* A motor register, and the 32-bit set point, of 0x29 or 0x2a. */
uint8_t fake_kh3_reg(const struct fake_kh3 *f, uint8_t addr, uint8_t reg);
int32_t fake_kh3_setpoint(const struct fake_kh3 *f, uint8_t addr);

/* Transfers logged to addr since log entry from. */
size_t fake_kh3_count(const struct fake_kh3 *f, size_t from, uint8_t addr);

/* The fixture the protocol tests share: a fake robot and a transport to it. */
struct fake_kh3_bus {
	struct fake_kh3 fake;
	struct kb_transport bus;
};

/* CMocka setup and teardown: *state becomes a fresh struct fake_kh3_bus
 * (setup returns -1 when out of memory); teardown frees it. */
int fake_kh3_bus_setup(void **state);
int fake_kh3_bus_teardown(void **state);

#endif /* FAKE_KH3_H */
