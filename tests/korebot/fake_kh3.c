/*
 * fake_kh3.c - test double of the dsPIC and the two motor controllers.
 */
#include "fake_kh3.h"

#include <stdlib.h>
#include <string.h>

#define DSPIC 0x31
#define MOT_LEFT 0x29
#define MOT_RIGHT 0x2a

static void put16(uint8_t *p, uint16_t v)
{
	p[0] = (uint8_t)v;
	p[1] = (uint8_t)(v >> 8);
}

static void put32(uint8_t *p, uint32_t v)
{
	put16(p, (uint16_t)v);
	put16(p + 2, (uint16_t)(v >> 16));
}

static void set_reply(struct fake_reply *r, uint8_t size, const uint8_t *body,
		      size_t len)
{
	if (len > FAKE_BYTES_MAX)
		len = FAKE_BYTES_MAX;
	r->set = 1;
	r->size = size;
	memcpy(r->body, body, len);
	r->body_len = len;
}

void fake_kh3_reply(struct fake_kh3 *f, char letter, uint8_t size,
		    const uint8_t *body, size_t len)
{
	set_reply(&f->reply[(unsigned char)letter & 0x7f], size, body, len);
}

void fake_kh3_ir(struct fake_kh3 *f, char letter, const uint16_t value[11],
		 uint32_t stamp)
{
	uint8_t b[27];
	unsigned i;

	b[0] = (uint8_t)(letter - 'A' + 'a');
	for (i = 0; i < 11; i++)
		put16(b + 1 + 2 * i, value[i]);
	put32(b + 23, stamp);
	fake_kh3_reply(f, letter, sizeof(b), b, sizeof(b));
}

void fake_kh3_sonar(struct fake_kh3 *f, unsigned sensor, uint16_t echoes,
		    uint16_t first_cm)
{
	uint8_t b[45];
	unsigned i;

	if (sensor < 1 || sensor > 5)
		return;
	memset(b, 0, sizeof(b));
	b[0] = 'g';
	put16(b + 1, echoes);
	for (i = 0; i < echoes && i < 5; i++) {
		put16(b + 3 + 8 * i, (uint16_t)(first_cm + 50 * i));
		put16(b + 5 + 8 * i, (uint16_t)(1000 - 100 * i));
		put32(b + 7 + 8 * i, 100000u * (i + 1));
	}
	put16(b + 43, 1800);
	set_reply(&f->sonar[sensor], sizeof(b), b, sizeof(b));
}

void fake_kh3_init(struct fake_kh3 *f)
{
	static const uint16_t zero[11];
	uint8_t b[5] = { 'b', 3, 0, 7, 0 };
	uint8_t c = 'c', k = 'k';
	unsigned s;

	memset(f, 0, sizeof(*f));
	f->fail_from = -1;
	f->fail_addr = -1;
	fake_kh3_reply(f, 'B', sizeof(b), b, sizeof(b));
	fake_kh3_reply(f, 'C', 1, &c, 1);
	fake_kh3_reply(f, 'K', 1, &k, 1);
	fake_kh3_ir(f, 'N', zero, 1);
	fake_kh3_ir(f, 'O', zero, 1);
	for (s = 1; s <= 5; s++)
		fake_kh3_sonar(f, s, 0, 0);
}

void fake_kh3_fail_next(struct fake_kh3 *f, long count)
{
	f->fail_from = f->transfers;
	f->fail_count = count;
}

static void log_xfer(struct fake_kh3 *f, uint8_t addr, const uint8_t *tx,
		     size_t tx_len, size_t rx_len, int failed)
{
	struct fake_xfer *x;

	if (f->log_len == FAKE_LOG_MAX) {
		f->log_overflow = 1;
		return;
	}
	x = &f->log[f->log_len++];
	x->addr = addr;
	x->tx_len = tx_len;
	x->rx_len = rx_len;
	x->failed = failed;
	memset(x->tx, 0, sizeof(x->tx));
	if (tx_len)
		memcpy(x->tx, tx,
		       tx_len > FAKE_BYTES_MAX ? FAKE_BYTES_MAX : tx_len);
}

/* A command frame arrived: queue its reply ({0} for nonsense). */
static void dspic_command(struct fake_kh3 *f, const uint8_t *tx, size_t len)
{
	const struct fake_reply *r = NULL;

	f->out_pos = 0;
	f->out_len = 1;
	f->out[0] = 0;
	if (len < 2 || tx[0] != len)
		return;
	if (tx[1] == 'G')
		r = (len == 3 && tx[2] >= 1 && tx[2] <= 5) ? &f->sonar[tx[2]] :
							     NULL;
	else
		r = &f->reply[tx[1] & 0x7f];
	if (!r || !r->set)
		return;
	f->out[0] = r->size;
	memcpy(f->out + 1, r->body, r->body_len);
	f->out_len = 1 + r->body_len;
}

static void dspic_read(struct fake_kh3 *f, uint8_t *rx, size_t len)
{
	size_t i;

	for (i = 0; i < len; i++, f->out_pos++)
		rx[i] = f->out_pos < f->out_len ? f->out[f->out_pos] : 0;
}

static int transfer(void *ctx, uint8_t addr, const uint8_t *tx, size_t tx_len,
		    uint8_t *rx, size_t rx_len)
{
	struct fake_kh3 *f = ctx;
	long n = f->transfers++;
	int fail = (f->fail_from >= 0 && n >= f->fail_from &&
		    n < f->fail_from + f->fail_count) ||
		   f->fail_addr == addr;
	uint8_t(*regs)[256];

	log_xfer(f, addr, tx, tx_len, rx_len, fail);
	if (fail)
		return -1;

	if (addr == DSPIC) {
		if (tx_len && !rx_len) {
			dspic_command(f, tx, tx_len);
			return 0;
		}
		if (!tx_len && rx_len) {
			dspic_read(f, rx, rx_len);
			return 0;
		}
		return -1; /* the dsPIC protocol never uses both at once */
	}
	if (addr != MOT_LEFT && addr != MOT_RIGHT)
		return -1; /* nobody acknowledges */
	regs = &f->regs[addr == MOT_RIGHT];
	if (tx_len == 2 && rx_len == 0) {
		(*regs)[tx[0]] = tx[1];
		return 0;
	}
	if (tx_len == 1 && rx_len == 1) {
		rx[0] = (*regs)[tx[0]];
		return 0;
	}
	return -1;
}

struct kb_transport fake_kh3_transport(struct fake_kh3 *f)
{
	struct kb_transport t;

	t.ctx = f;
	t.transfer = transfer;
	return t;
}

uint8_t fake_kh3_reg(const struct fake_kh3 *f, uint8_t addr, uint8_t reg)
{
	return f->regs[addr == MOT_RIGHT][reg];
}

int32_t fake_kh3_setpoint(const struct fake_kh3 *f, uint8_t addr)
{
	const uint8_t *r = f->regs[addr == MOT_RIGHT] + 0x2f;
	uint32_t v = (uint32_t)r[0] | ((uint32_t)r[1] << 8) |
		     ((uint32_t)r[2] << 16) | ((uint32_t)r[3] << 24);

	return (v & 0x80000000u) ? -(int32_t)(~v) - 1 : (int32_t)v;
}

size_t fake_kh3_count(const struct fake_kh3 *f, size_t from, uint8_t addr)
{
	size_t i, n = 0;

	for (i = from; i < f->log_len; i++)
		n += f->log[i].addr == addr;
	return n;
}

int fake_kh3_bus_setup(void **state)
{
	struct fake_kh3_bus *x = calloc(1, sizeof(*x));

	if (!x)
		return -1;
	fake_kh3_init(&x->fake);
	x->bus = fake_kh3_transport(&x->fake);
	*state = x;
	return 0;
}

int fake_kh3_bus_teardown(void **state)
{
	free(*state);
	return 0;
}
