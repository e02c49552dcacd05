/*
 * kh3_dspic.h - the Khepera III's dsPIC sensor controller at I2C 0x31.
 *
 * A command is one I2C write of {size, letter, args...}, where size counts
 * every byte of the write, itself included. The reply is then read in two
 * I2C reads: one byte giving the size n of what follows, then n bytes
 * {lowercase letter, little-endian payload...}. This is what libkorebot's
 * kb_khepera3.c puts on the wire (docs/korebot.md lists what was confirmed
 * and against what).
 *
 * Every function returns HAL_OK, HAL_ERR_IO (the transport failed, or the
 * reply was short, too long or garbled) or HAL_ERR_ARG, and on anything but
 * HAL_OK leaves its output zeroed. C99.
 */
#ifndef KH3_DSPIC_H
#define KH3_DSPIC_H

#include <stddef.h>
#include <stdint.h>

#include "hal.h"
#include "kb_transport.h"

#define KH3_DSPIC_ADDR 0x31

#define KH3_FRAME_MAX 16 /* longest command frame we send */
#define KH3_REPLY_MAX 64 /* longest reply we accept, letter included */

/* 'N' and 'O': 9 sensors around the body (hal.h's order) then 2 ground
 * sensors, each a 16-bit count, then a 32-bit timestamp. */
#define KH3_IR_AROUND 9
#define KH3_IR_TOTAL 11
#define KH3_IR_GROUND_RIGHT 9
#define KH3_IR_GROUND_LEFT 10
#define KH3_IR_REPLY_LEN (1 + 2 * KH3_IR_TOTAL + 4)

/* 'G': echo count, 5 x {distance cm, amplitude, time}, noise level. */
#define KH3_SONAR_COUNT 5
#define KH3_SONAR_ECHOES 5
#define KH3_SONAR_REPLY_LEN (1 + 2 + KH3_SONAR_ECHOES * 8 + 2)

/* 'B': firmware version and revision, 16 bits each. */
#define KH3_REVISION_REPLY_LEN 5

/* 'C' configuration indexes (Khepera III manual, command C). */
enum kh3_config_index {
	KH3_CONFIG_SONAR_MASK = 0,  /* bit i: ultrasonic sensor i+1 fires */
	KH3_CONFIG_SONAR_ECHOES = 1 /* most echoes reported per sensor */
};
#define KH3_SONAR_MASK_ALL 0x1f

struct kh3_ir_reading {
	uint16_t value[KH3_IR_TOTAL];
	uint32_t timestamp; /* the dsPIC's own relative time stamp */
};

struct kh3_sonar_echo {
	uint16_t distance_cm;
	uint16_t amplitude;
	uint32_t time;
};

struct kh3_sonar_reading {
	uint16_t echo_count; /* 0..KH3_SONAR_ECHOES, nearest echo first */
	struct kh3_sonar_echo echo[KH3_SONAR_ECHOES];
	uint16_t noise;
};

struct kh3_revision {
	uint16_t version;
	uint16_t revision;
};

/*
 * Build the frame {size, letter, args[0..nargs-1]} into frame (cap bytes).
 * Returns its length, or 0 if an argument is NULL or it does not fit.
 */
size_t kh3_encode(uint8_t *frame, size_t cap, char letter, const uint8_t *args,
		  size_t nargs);

/*
 * Send frame (frame_len bytes, frame[1] the command letter) and read the
 * reply into reply, which must hold reply_len bytes: the reply must be
 * exactly reply_len bytes and start with the lowercase letter. A reply
 * whose size byte is 0 or above KH3_REPLY_MAX is not read further.
 */
enum hal_status kh3_exchange(const struct kb_transport *bus,
			     const uint8_t *frame, size_t frame_len,
			     uint8_t *reply, size_t reply_len);

/* Decode a reply (letter first, len bytes) to 'N' (letter 'n') or 'O'
 * (letter 'o'). */
enum hal_status kh3_decode_ir(const uint8_t *reply, size_t len, char letter,
			      struct kh3_ir_reading *out);

/* Decode a reply to 'G'; more echoes than KH3_SONAR_ECHOES is garbled. */
enum hal_status kh3_decode_sonar(const uint8_t *reply, size_t len,
				 struct kh3_sonar_reading *out);

/* Decode a reply to 'B'. */
enum hal_status kh3_decode_revision(const uint8_t *reply, size_t len,
				    struct kh3_revision *out);

/* 'N': proximity (reflected IR) of the 11 sensors. */
enum hal_status kh3_read_proximity(const struct kb_transport *bus,
				   struct kh3_ir_reading *out);

/* 'O': ambient IR light of the 11 sensors. */
enum hal_status kh3_read_ambient(const struct kb_transport *bus,
				 struct kh3_ir_reading *out);

/* 'G': the last measure of ultrasonic sensor 1..KH3_SONAR_COUNT
 * (1 = left 90 deg ... 5 = right 90 deg, hal.h's order). */
enum hal_status kh3_read_sonar(const struct kb_transport *bus, unsigned sensor,
			       struct kh3_sonar_reading *out);

/* 'B': the dsPIC firmware's version and revision. */
enum hal_status kh3_read_revision(const struct kb_transport *bus,
				  struct kh3_revision *out);

/*
 * 'C': set configuration entry index to value. The manual gives the value
 * 16 bits; libkorebot sends {5, 'C', index, 0, value}, which we copy, so
 * only values up to 255 are sent (see docs/korebot.md).
 */
enum hal_status kh3_configure(const struct kb_transport *bus, uint8_t index,
			      uint8_t value);

/* 'K': switch the robot's user LED led (0 or 1) on (1) or off (0). */
enum hal_status kh3_set_led(const struct kb_transport *bus, uint8_t led,
			    uint8_t on);

#endif /* KH3_DSPIC_H */
