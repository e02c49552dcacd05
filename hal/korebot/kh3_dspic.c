/*
 * kh3_dspic.c - command frames and replies of the Khepera III's dsPIC.
 */
#include "kh3_dspic.h"

#include <string.h>

static uint16_t le16(const uint8_t *p)
{
	return (uint16_t)(p[0] | (p[1] << 8));
}

static uint32_t le32(const uint8_t *p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
	       ((uint32_t)p[3] << 24);
}

static char lower(char c)
{
	return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
}

size_t kh3_encode(uint8_t *frame, size_t cap, char letter, const uint8_t *args,
		  size_t nargs)
{
	size_t len = 2 + nargs;

	if (!frame || (nargs && !args) || len > cap || len > 0xff)
		return 0;
	frame[0] = (uint8_t)len;
	frame[1] = (uint8_t)letter;
	if (nargs)
		memcpy(frame + 2, args, nargs);
	return len;
}

enum hal_status kh3_exchange(const struct kb_transport *bus,
			     const uint8_t *frame, size_t frame_len,
			     uint8_t *reply, size_t reply_len)
{
	uint8_t buf[KH3_REPLY_MAX];
	uint8_t size;

	if (!bus || !bus->transfer || !frame || frame_len < 2 || !reply ||
	    reply_len == 0 || reply_len > KH3_REPLY_MAX)
		return HAL_ERR_ARG;
	memset(reply, 0, reply_len);

	if (bus->transfer(bus->ctx, KH3_DSPIC_ADDR, frame, frame_len, NULL, 0))
		return HAL_ERR_IO;
	if (bus->transfer(bus->ctx, KH3_DSPIC_ADDR, NULL, 0, &size, 1))
		return HAL_ERR_IO;
	/* a size we could not hold is noise: do not clock out more of it */
	if (size == 0 || size > KH3_REPLY_MAX)
		return HAL_ERR_IO;
	/* read all the dsPIC announced, even if it is not what we expect, so
	 * the next command starts on a drained reply */
	if (bus->transfer(bus->ctx, KH3_DSPIC_ADDR, NULL, 0, buf, size))
		return HAL_ERR_IO;
	if (size != reply_len || (char)buf[0] != lower((char)frame[1]))
		return HAL_ERR_IO;
	memcpy(reply, buf, reply_len);
	return HAL_OK;
}

enum hal_status kh3_decode_ir(const uint8_t *reply, size_t len, char letter,
			      struct kh3_ir_reading *out)
{
	size_t i;

	if (!out)
		return HAL_ERR_ARG;
	memset(out, 0, sizeof(*out));
	if (!reply)
		return HAL_ERR_ARG;
	if (len != KH3_IR_REPLY_LEN || (char)reply[0] != letter)
		return HAL_ERR_IO;
	for (i = 0; i < KH3_IR_TOTAL; i++)
		out->value[i] = le16(reply + 1 + 2 * i);
	out->timestamp = le32(reply + 1 + 2 * KH3_IR_TOTAL);
	return HAL_OK;
}

enum hal_status kh3_decode_sonar(const uint8_t *reply, size_t len,
				 struct kh3_sonar_reading *out)
{
	size_t i;
	const uint8_t *p;

	if (!out)
		return HAL_ERR_ARG;
	memset(out, 0, sizeof(*out));
	if (!reply)
		return HAL_ERR_ARG;
	if (len != KH3_SONAR_REPLY_LEN || reply[0] != 'g')
		return HAL_ERR_IO;
	if (le16(reply + 1) > KH3_SONAR_ECHOES)
		return HAL_ERR_IO;
	out->echo_count = le16(reply + 1);
	for (i = 0; i < KH3_SONAR_ECHOES; i++) {
		p = reply + 3 + 8 * i;
		out->echo[i].distance_cm = le16(p);
		out->echo[i].amplitude = le16(p + 2);
		out->echo[i].time = le32(p + 4);
	}
	out->noise = le16(reply + 3 + 8 * KH3_SONAR_ECHOES);
	return HAL_OK;
}

enum hal_status kh3_decode_revision(const uint8_t *reply, size_t len,
				    struct kh3_revision *out)
{
	if (!out)
		return HAL_ERR_ARG;
	memset(out, 0, sizeof(*out));
	if (!reply)
		return HAL_ERR_ARG;
	if (len != KH3_REVISION_REPLY_LEN || reply[0] != 'b')
		return HAL_ERR_IO;
	out->version = le16(reply + 1);
	out->revision = le16(reply + 3);
	return HAL_OK;
}

/* Send letter with args and read a reply of reply_len bytes. */
static enum hal_status command(const struct kb_transport *bus, char letter,
			       const uint8_t *args, size_t nargs,
			       uint8_t *reply, size_t reply_len)
{
	uint8_t frame[KH3_FRAME_MAX];
	size_t n = kh3_encode(frame, sizeof(frame), letter, args, nargs);

	if (!n)
		return HAL_ERR_ARG;
	return kh3_exchange(bus, frame, n, reply, reply_len);
}

static enum hal_status read_ir(const struct kb_transport *bus, char letter,
			       struct kh3_ir_reading *out)
{
	uint8_t reply[KH3_IR_REPLY_LEN];
	enum hal_status st;

	if (!out)
		return HAL_ERR_ARG;
	st = command(bus, letter, NULL, 0, reply, sizeof(reply));
	if (st != HAL_OK) {
		memset(out, 0, sizeof(*out));
		return st;
	}
	return kh3_decode_ir(reply, sizeof(reply), lower(letter), out);
}

enum hal_status kh3_read_proximity(const struct kb_transport *bus,
				   struct kh3_ir_reading *out)
{
	return read_ir(bus, 'N', out);
}

enum hal_status kh3_read_ambient(const struct kb_transport *bus,
				 struct kh3_ir_reading *out)
{
	return read_ir(bus, 'O', out);
}

enum hal_status kh3_read_sonar(const struct kb_transport *bus, unsigned sensor,
			       struct kh3_sonar_reading *out)
{
	uint8_t reply[KH3_SONAR_REPLY_LEN];
	uint8_t arg;
	enum hal_status st;

	if (!out)
		return HAL_ERR_ARG;
	memset(out, 0, sizeof(*out));
	if (sensor < 1 || sensor > KH3_SONAR_COUNT)
		return HAL_ERR_ARG;
	arg = (uint8_t)sensor;
	st = command(bus, 'G', &arg, 1, reply, sizeof(reply));
	if (st != HAL_OK)
		return st;
	return kh3_decode_sonar(reply, sizeof(reply), out);
}

enum hal_status kh3_read_revision(const struct kb_transport *bus,
				  struct kh3_revision *out)
{
	uint8_t reply[KH3_REVISION_REPLY_LEN];
	enum hal_status st;

	if (!out)
		return HAL_ERR_ARG;
	st = command(bus, 'B', NULL, 0, reply, sizeof(reply));
	if (st != HAL_OK) {
		memset(out, 0, sizeof(*out));
		return st;
	}
	return kh3_decode_revision(reply, sizeof(reply), out);
}

enum hal_status kh3_configure(const struct kb_transport *bus, uint8_t index,
			      uint8_t value)
{
	/* libkorebot's layout: index, a zero byte, then the value */
	uint8_t args[3];
	uint8_t reply[1];

	args[0] = index;
	args[1] = 0;
	args[2] = value;
	return command(bus, 'C', args, sizeof(args), reply, sizeof(reply));
}

enum hal_status kh3_set_led(const struct kb_transport *bus, uint8_t led,
			    uint8_t on)
{
	uint8_t args[2];
	uint8_t reply[1];

	if (led > 1)
		return HAL_ERR_ARG;
	args[0] = led;
	args[1] = on ? 1 : 0;
	return command(bus, 'K', args, sizeof(args), reply, sizeof(reply));
}
