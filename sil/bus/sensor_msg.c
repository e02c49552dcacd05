/*
 * sensor_msg.c - struct sensor_sample <-> khepera_sensors_t (sensor_msg.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sensor_msg.h"

/* The wire has no unsigned 32-bit type: the sequence travels as the same 32
 * bits in an int32 (memcpy keeps that exact, with no implementation-defined
 * conversion). */
static int32_t sequence_to_wire(uint32_t sequence)
{
	int32_t wire;

	memcpy(&wire, &sequence, sizeof(wire));
	return wire;
}

static uint32_t sequence_from_wire(int32_t wire)
{
	uint32_t sequence;

	memcpy(&sequence, &wire, sizeof(sequence));
	return sequence;
}

/* The range checks both directions share: what hal.h lets a sensor read. */
static int check_ir(int sensor, long value, char *err, size_t len)
{
	if (value >= 0 && value <= HAL_IR_MAX)
		return 0;
	snprintf(err, len, "IR sensor %d reads %ld, outside 0..%d", sensor,
		 value, HAL_IR_MAX);
	return -1;
}

static int check_sonar(const int16_t sonar_cm[HAL_SONAR_COUNT], char *err,
		       size_t len)
{
	int i;

	for (i = 0; i < HAL_SONAR_COUNT; i++) {
		if (sonar_cm[i] < HAL_SONAR_NO_ECHO) {
			snprintf(err, len,
				 "sonar %d reads %d cm, below %d (no echo)", i,
				 sonar_cm[i], HAL_SONAR_NO_ECHO);
			return -1;
		}
	}
	return 0;
}

int sensor_msg_from_sample(const struct sensor_sample *s, size_t robot,
			   int64_t utime, khepera_sensors_t *msg, char *err,
			   size_t len)
{
	int i;

	memset(msg, 0, sizeof(*msg));
	if (robot > INT32_MAX) {
		snprintf(err, len, "robot %zu does not fit the message", robot);
		return -1;
	}
	for (i = 0; i < HAL_IR_COUNT; i++)
		if (check_ir(i, s->ir[i], err, len) != 0)
			return -1;
	if (check_sonar(s->sonar_cm, err, len) != 0)
		return -1;
	if (s->has_image && s->width_px > 0 && s->rgb == NULL) {
		snprintf(err, len,
			 "robot %zu: an image of %u px without pixels", robot,
			 (unsigned)s->width_px);
		return -1;
	}
	if (s->has_image && !isfinite(s->fov_rad)) {
		snprintf(err, len,
			 "robot %zu: image field of view is not finite", robot);
		return -1;
	}

	msg->utime = utime;
	msg->robot = (int32_t)robot;
	for (i = 0; i < HAL_IR_COUNT; i++)
		msg->ir[i] = (int16_t)s->ir[i];
	memcpy(msg->sonar_cm, s->sonar_cm, sizeof(msg->sonar_cm));
	msg->has_image = s->has_image ? 1 : 0;
	msg->image_sequence = sequence_to_wire(s->image_sequence);
	msg->width_px = s->width_px;
	msg->fov_rad = s->fov_rad;
	if (s->has_image && s->width_px > 0) {
		msg->rgb_len = 3 * (int32_t)s->width_px;
		/* The generated struct has no const; encoding only reads. */
		msg->rgb = (uint8_t *)s->rgb;
	}
	return 0;
}

int sensor_msg_to_sample(const khepera_sensors_t *msg, size_t robot,
			 struct sensor_sample *s, char *err, size_t len)
{
	int i;

	memset(s, 0, sizeof(*s));
	if (msg->robot < 0 || (size_t)msg->robot != robot) {
		snprintf(err, len,
			 "a message for robot %d on robot %zu's channel",
			 (int)msg->robot, robot);
		return -1;
	}
	for (i = 0; i < HAL_IR_COUNT; i++)
		if (check_ir(i, msg->ir[i], err, len) != 0)
			return -1;
	if (check_sonar(msg->sonar_cm, err, len) != 0)
		return -1;
	if (msg->width_px < 0 || msg->width_px > UINT16_MAX) {
		snprintf(err, len, "robot %zu: image width %d px out of range",
			 robot, (int)msg->width_px);
		return -1;
	}
	if (msg->has_image && msg->rgb_len != 3 * msg->width_px) {
		snprintf(err, len, "robot %zu: %d RGB bytes for %d px", robot,
			 (int)msg->rgb_len, (int)msg->width_px);
		return -1;
	}
	if (msg->has_image && !isfinite(msg->fov_rad)) {
		snprintf(err, len,
			 "robot %zu: image field of view is not finite", robot);
		return -1;
	}

	for (i = 0; i < HAL_IR_COUNT; i++)
		s->ir[i] = (uint16_t)msg->ir[i];
	memcpy(s->sonar_cm, msg->sonar_cm, sizeof(s->sonar_cm));
	s->has_image = msg->has_image != 0;
	s->image_sequence = sequence_from_wire(msg->image_sequence);
	s->width_px = (uint16_t)msg->width_px;
	s->fov_rad = msg->fov_rad;
	s->rgb = msg->has_image ? msg->rgb : NULL;
	return 0;
}
