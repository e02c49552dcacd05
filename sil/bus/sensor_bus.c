/*
 * sensor_bus.c - the simulator-to-robot sensor link over LCM (sensor_bus.h,
 * docs/lcm.md).
 *
 * Each robot's HAL subscribes to its own channel only, on one of the bus's
 * lcm_t instances. LCM keeps a hash map from channel name to its
 * subscribers, so handing one message over costs the same for 16 robots as
 * for 1024: delivery is O(messages). LCM finds a channel's subscribers by
 * matching it against every subscription of its lcm_t, so with memq:// the
 * robots are spread over instances of ROBOTS_PER_LCM each: set-up grows
 * with robots * ROBOTS_PER_LCM, not robots^2.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>

#include <lcm/eventlog.h>
#include <lcm/lcm.h>

#include "sensor_bus.h"
#include "sensor_msg.h"
#include "sim_hal.h"

/*
 * LCM's provider-facing calls (lcm_internal.h of LCM 1.3.1, exported by
 * liblcm but not in its installed headers): every provider that receives a
 * message hands it to the subscribers with these two. The in-process
 * delivery below is such a provider without the memq:// queue's pipe.
 */
int lcm_try_enqueue_message(lcm_t *lcm, const char *channel);
int lcm_dispatch_handlers(lcm_t *lcm, lcm_recv_buf_t *buf, const char *channel);

/* "KHEPERA" + 20 digits + "/SENSORS" + NUL fits. */
#define CHANNEL_MAX 40
#define ERROR_MAX 256

/* memq:// robots per lcm_t: few enough that matching channels against
 * subscriptions stays cheap, many enough that 4096 robots take 64
 * instances (two descriptors each). */
#define ROBOTS_PER_LCM 64

/* One robot's end of the bus: its channel, subscription and HAL. */
struct bus_port {
	struct sensor_bus *bus;
	struct hal hal;
	lcm_t *lcm; /* the instance the subscription is on */
	lcm_subscription_t *subscription;
	char channel[CHANNEL_MAX];
};

/* A message published in-process and not yet delivered: where its bytes
 * lie in the bus's outbox. */
struct bus_letter {
	size_t robot;
	size_t offset, size;
	int64_t utime;
};

struct sensor_bus {
	lcm_t **lcms; /* memq://: one per ROBOTS_PER_LCM robots; else one */
	size_t lcm_count;
	lcm_eventlog_t *log; /* NULL without --lcm-log */
	struct sim_clock clock;
	struct sim_actuators act;
	size_t robot_count;
	struct bus_port *ports;

	uint8_t *wire; /* encoding buffer, reused for every message */
	size_t wire_cap;

	bool memq;       /* in-process: the bus delivers, no provider */
	bool priming;    /* messages now only resolve channels: drop */
	uint8_t *outbox; /* memq://: the encoded messages, in order */
	size_t outbox_len, outbox_cap;
	struct bus_letter *letters; /* memq://: one per message in outbox */
	size_t letter_count, letter_cap;
	int delivered; /* by the sensor_bus_deliver() under way */
	bool deliver_failed;
	char error[ERROR_MAX];
};

int sensor_bus_channel(size_t robot, char *out, size_t len)
{
	int n;

	if (out == NULL || len == 0)
		return -1;
	n = snprintf(out, len, SENSOR_BUS_CHANNEL_FORMAT, robot);
	if (n < 0 || (size_t)n >= len) {
		out[0] = '\0';
		return -1;
	}
	return 0;
}

const char *sensor_bus_error(const struct sensor_bus *bus)
{
	if (bus == NULL)
		return "no sensor bus";
	return bus->error;
}

static void set_error(struct sensor_bus *bus, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(bus->error, sizeof(bus->error), fmt, ap);
	va_end(ap);
}

/* Decode one message into its robot's HAL. Called by lcm_handle() only;
 * failures are kept for sensor_bus_deliver() to report (the first wins). */
static void on_sensors(const lcm_recv_buf_t *rbuf, const char *channel,
		       void *user)
{
	struct bus_port *port = user;
	struct sensor_bus *bus = port->bus;
	khepera_sensors_t msg;
	struct sensor_sample sample;
	char why[ERROR_MAX];

	if (bus->priming)
		return;
	/* Zeroed, a half-decoded message can be cleaned up like a whole one. */
	memset(&msg, 0, sizeof(msg));
	if (khepera_sensors_t_decode(rbuf->data, 0, (int)rbuf->data_size,
				     &msg) < 0) {
		snprintf(why, sizeof(why), "undecodable message on %s",
			 channel);
		goto fail_decoded;
	}
	if (sensor_msg_to_sample(&msg, port->hal.robot, &sample, why,
				 sizeof(why)) != 0)
		goto fail_decoded;
	if (sim_hal_receive(&port->hal, &sample) != 0) {
		snprintf(why, sizeof(why),
			 "robot %zu: image could not be segmented",
			 port->hal.robot);
		goto fail_decoded;
	}
	khepera_sensors_t_decode_cleanup(&msg);
	bus->delivered++;
	return;

fail_decoded:
	khepera_sensors_t_decode_cleanup(&msg);
	if (!bus->deliver_failed)
		set_error(bus, "%s", why);
	bus->deliver_failed = true;
}

/* lcm_handle_timeout() select()s on LCM's descriptor, which must then be
 * valid and below FD_SETSIZE; some providers (tcpq:// without a server)
 * come up without one, and select() would abort the process. */
static bool lcm_pollable(lcm_t *lcm)
{
	int fd = lcm_get_fileno(lcm);

	return fd >= 0 && fd < FD_SETSIZE;
}

/* LCM's own URL parser only prints to stderr; catch the common mistake
 * early so the caller gets the reason in err. */
static bool url_has_provider(const char *url)
{
	const char *sep = strstr(url, "://");

	return sep != NULL && sep != url;
}

static int open_ports(struct sensor_bus *bus, char *err, size_t len)
{
	size_t i;

	for (i = 0; i < bus->robot_count; i++) {
		struct bus_port *port = &bus->ports[i];

		port->bus = bus;
		port->lcm = bus->lcms[bus->memq ? i / ROBOTS_PER_LCM : 0];
		sim_hal_init(&port->hal, i, &bus->clock, &bus->act);
		if (sensor_bus_channel(i, port->channel,
				       sizeof(port->channel)) != 0) {
			snprintf(err, len, "robot %zu: channel name too long",
				 i);
			return -1;
		}
		port->subscription = lcm_subscribe(port->lcm, port->channel,
						   on_sensors, port);
		if (port->subscription == NULL) {
			snprintf(err, len, "cannot subscribe to LCM channel %s",
				 port->channel);
			return -1;
		}
		/* No limit: every frame published before a delivery reaches
		 * the HAL. memq:// dispatches as it dequeues, so LCM's default
		 * depth (30) only bites providers with a receive thread. */
		lcm_subscription_set_queue_capacity(port->subscription, 0);
	}
	return 0;
}

/* Hand one in-process message to its channel's subscribers through LCM's
 * dispatch, as a provider does on receipt. 0, or -1 when the channel has
 * no subscriber with room (never for the bus's own channels). */
static int dispatch(const struct bus_port *port, const void *data, size_t size,
		    int64_t utime)
{
	lcm_recv_buf_t rbuf;

	if (!lcm_try_enqueue_message(port->lcm, port->channel))
		return -1;
	rbuf.data = (void *)data; /* LCM's type has no const; handlers read */
	rbuf.data_size = (uint32_t)size;
	rbuf.recv_utime = utime;
	rbuf.lcm = port->lcm;
	lcm_dispatch_handlers(port->lcm, &rbuf, port->channel);
	return 0;
}

/*
 * LCM finds a channel's subscribers the first time a message is published
 * on it, by matching the channel against every subscription of its lcm_t
 * (at most ROBOTS_PER_LCM), after which every lookup is a hash. Send one
 * empty message per channel now so that cost is paid here and not in the
 * first simulated step.
 */
static int prime_channels(struct sensor_bus *bus, char *err, size_t len)
{
	static const uint8_t nothing;
	size_t sent;

	if (!bus->memq)
		return 0;
	bus->priming = true;
	for (sent = 0; sent < bus->robot_count; sent++)
		if (dispatch(&bus->ports[sent], &nothing, 0, 0) != 0)
			break;
	bus->priming = false;
	if (sent < bus->robot_count) {
		snprintf(err, len, "sensor bus: LCM failed to set up channels");
		return -1;
	}
	return 0;
}

/* The bus's lcm_t instances, each pollable (see lcm_pollable()). */
static int open_lcms(struct sensor_bus *bus, const char *url, char *err,
		     size_t len)
{
	size_t i;

	for (i = 0; i < bus->lcm_count; i++) {
		bus->lcms[i] = lcm_create(url);
		if (bus->lcms[i] == NULL) {
			snprintf(err, len,
				 "sensor bus: LCM cannot open \"%s\" (unknown provider or bad address)",
				 url);
			return -1;
		}
		if (!lcm_pollable(bus->lcms[i])) {
			snprintf(err, len,
				 "sensor bus: LCM at \"%s\" opened without a usable connection",
				 url);
			return -1;
		}
	}
	return 0;
}

struct sensor_bus *sensor_bus_create(
	const char *url, size_t robot_count, const char *log_path,
	const struct sim_actuators *act, double tick_s, char *err, size_t len)
{
	struct sensor_bus *bus;
	char scratch[ERROR_MAX];

	if (err == NULL || len == 0) {
		err = scratch;
		len = sizeof(scratch);
	}
	err[0] = '\0';
	if (url == NULL)
		url = SENSOR_BUS_DEFAULT_URL;
	if (robot_count == 0 || robot_count > INT32_MAX) {
		snprintf(err, len, "sensor bus: %zu robots is not 1..%ld",
			 robot_count, (long)INT32_MAX);
		return NULL;
	}
	if (!(tick_s > 0.0) || !isfinite(tick_s)) {
		snprintf(err, len,
			 "sensor bus: tick %g s is not a positive time",
			 tick_s);
		return NULL;
	}
	if (!url_has_provider(url)) {
		snprintf(err, len,
			 "sensor bus: LCM URL \"%s\" is not PROVIDER://..., e.g. %s",
			 url, SENSOR_BUS_DEFAULT_URL);
		return NULL;
	}

	bus = calloc(1, sizeof(*bus));
	if (bus == NULL)
		goto fail_alloc;
	bus->robot_count = robot_count;
	bus->clock.tick_s = tick_s;
	if (act != NULL)
		bus->act = *act;
	bus->ports = calloc(robot_count, sizeof(*bus->ports));
	if (bus->ports == NULL)
		goto fail_alloc;

	/* The log first: a bad path fails before LCM's set-up is paid. */
	if (log_path != NULL) {
		errno = 0;
		bus->log = lcm_eventlog_create(log_path, "w");
		if (bus->log == NULL) {
			snprintf(err, len,
				 "sensor bus: cannot write LCM log %s: %s",
				 log_path, errno != 0 ? strerror(errno) : "?");
			goto fail;
		}
	}

	bus->memq = strncmp(url, "memq://", strlen("memq://")) == 0;
	bus->lcm_count = bus->memq ? (robot_count + ROBOTS_PER_LCM - 1) /
					     ROBOTS_PER_LCM :
				     1;
	bus->lcms = calloc(bus->lcm_count, sizeof(*bus->lcms));
	if (bus->lcms == NULL)
		goto fail_alloc;
	if (open_lcms(bus, url, err, len) != 0)
		goto fail;
	if (open_ports(bus, err, len) != 0)
		goto fail;
	if (prime_channels(bus, err, len) != 0)
		goto fail;
	return bus;

fail_alloc:
	snprintf(err, len, "sensor bus: out of memory for %zu robots",
		 robot_count);
fail:
	sensor_bus_destroy(bus);
	return NULL;
}

void sensor_bus_destroy(struct sensor_bus *bus)
{
	size_t i;

	if (bus == NULL)
		return;
	/* lcm_destroy() ends every subscription and drops undelivered
	 * messages. */
	for (i = 0; bus->lcms != NULL && i < bus->lcm_count; i++)
		if (bus->lcms[i] != NULL)
			lcm_destroy(bus->lcms[i]);
	free(bus->lcms);
	if (bus->log != NULL)
		lcm_eventlog_destroy(bus->log);
	free(bus->wire);
	free(bus->outbox);
	free(bus->letters);
	free(bus->ports);
	free(bus);
}

void sensor_bus_set_time(struct sensor_bus *bus, double time_s)
{
	if (bus != NULL)
		bus->clock.time_s = time_s;
}

/* Simulated seconds to the message's whole microseconds. */
static int utime_of(double time_s, int64_t *utime)
{
	double us = round(time_s * 1e6);

	/* 2^62 us is far beyond any run and keeps the cast defined. */
	if (!isfinite(us) || fabs(us) > 4.6e18)
		return -1;
	*utime = (int64_t)us;
	return 0;
}

/* Room for one more message of size bytes: in the outbox (and a letter)
 * for memq://, else in the one reused encoding buffer. */
static int reserve(struct sensor_bus *bus, size_t size)
{
	if (!bus->memq) {
		uint8_t *wire;

		if (size <= bus->wire_cap)
			return 0;
		wire = realloc(bus->wire, size);
		if (wire == NULL)
			return -1;
		bus->wire = wire;
		bus->wire_cap = size;
		return 0;
	}
	if (bus->letter_count == bus->letter_cap) {
		size_t cap = bus->letter_cap ? 2 * bus->letter_cap :
					       bus->robot_count;
		struct bus_letter *l = realloc(bus->letters, cap * sizeof(*l));

		if (l == NULL)
			return -1;
		bus->letters = l;
		bus->letter_cap = cap;
	}
	if (size > bus->outbox_cap - bus->outbox_len) {
		size_t cap = bus->outbox_cap ? bus->outbox_cap : 4096;
		uint8_t *box;

		while (cap - bus->outbox_len < size)
			cap *= 2;
		box = realloc(bus->outbox, cap);
		if (box == NULL)
			return -1;
		bus->outbox = box;
		bus->outbox_cap = cap;
	}
	return 0;
}

static int log_message(struct sensor_bus *bus, const struct bus_port *port,
		       int64_t utime, uint8_t *wire, int size)
{
	lcm_eventlog_event_t event;

	memset(&event, 0, sizeof(event));
	event.timestamp = utime;
	event.channellen = (int32_t)strlen(port->channel);
	event.datalen = size;
	/* The event log API has no const; writing only reads these. */
	event.channel = (char *)port->channel;
	event.data = wire;
	return lcm_eventlog_write_event(bus->log, &event);
}

int sensor_bus_publish(struct sensor_bus *bus, size_t robot,
		       const struct sensor_sample *s)
{
	struct bus_port *port;
	khepera_sensors_t msg;
	uint8_t *wire;
	int64_t utime;
	int size;

	if (bus == NULL)
		return -1;
	bus->error[0] = '\0';
	if (s == NULL) {
		set_error(bus, "publish: no sample for robot %zu", robot);
		return -1;
	}
	if (robot >= bus->robot_count) {
		set_error(bus, "publish: robot %zu is not in 0..%zu", robot,
			  bus->robot_count - 1);
		return -1;
	}
	port = &bus->ports[robot];
	if (utime_of(bus->clock.time_s, &utime) != 0) {
		set_error(bus, "publish: simulated time %g s is not a time",
			  bus->clock.time_s);
		return -1;
	}
	if (sensor_msg_from_sample(s, robot, utime, &msg, bus->error,
				   sizeof(bus->error)) != 0)
		return -1;

	size = khepera_sensors_t_encoded_size(&msg);
	if (size <= 0 || reserve(bus, (size_t)size) != 0) {
		set_error(bus, "publish: no room to encode %d bytes", size);
		return -1;
	}
	wire = bus->memq ? bus->outbox + bus->outbox_len : bus->wire;
	if (khepera_sensors_t_encode(wire, 0, size, &msg) != size) {
		set_error(bus, "publish: robot %zu's frame did not encode",
			  robot);
		return -1;
	}
	if (bus->memq) {
		struct bus_letter *l = &bus->letters[bus->letter_count++];

		l->robot = robot;
		l->offset = bus->outbox_len;
		l->size = (size_t)size;
		l->utime = utime;
		bus->outbox_len += (size_t)size;
	} else if (lcm_publish(port->lcm, port->channel, wire,
			       (unsigned int)size) < 0) {
		set_error(bus, "publish: LCM refused a message on %s",
			  port->channel);
		return -1;
	}
	if (bus->log != NULL &&
	    log_message(bus, port, utime, wire, size) != 0) {
		set_error(bus, "publish: cannot write the LCM log: %s",
			  strerror(errno));
		return -1;
	}
	return 0;
}

/* memq://: every message published since the last delivery, in the order
 * published, straight to LCM's dispatch: no queue copy, no pipe write and
 * read per message (docs/lcm.md). */
static int deliver_letters(struct sensor_bus *bus)
{
	size_t i;
	int rc = 0;

	for (i = 0; i < bus->letter_count; i++) {
		const struct bus_letter *l = &bus->letters[i];

		if (dispatch(&bus->ports[l->robot], bus->outbox + l->offset,
			     l->size, l->utime) != 0)
			rc = -1;
	}
	bus->letter_count = 0;
	bus->outbox_len = 0;
	return rc;
}

/* Other providers: everything that has arrived, never waiting. */
static int handle_arrived(struct sensor_bus *bus)
{
	lcm_t *lcm = bus->lcms[0];
	int status;

	if (!lcm_pollable(lcm)) {
		set_error(bus, "deliver: LCM lost its connection");
		return -1;
	}
	while ((status = lcm_handle_timeout(lcm, 0)) > 0)
		;
	if (status < 0) {
		set_error(bus, "deliver: LCM failed while handling messages");
		return -1;
	}
	return 0;
}

int sensor_bus_deliver(struct sensor_bus *bus)
{
	if (bus == NULL)
		return -1;
	bus->error[0] = '\0';
	bus->delivered = 0;
	bus->deliver_failed = false;
	/* memq://: the bus is the only publisher on its private instances,
	 * so its letters are all there is. */
	if (bus->memq && deliver_letters(bus) != 0) {
		set_error(bus,
			  "deliver: LCM found no subscriber for a message");
		return -1;
	}
	if (!bus->memq && handle_arrived(bus) != 0)
		return -1;
	if (bus->deliver_failed)
		return -1;
	return bus->delivered;
}

int sensor_bus_set_faults(struct sensor_bus *bus, size_t robot,
			  const struct sim_sensor_fault *faults, size_t count)
{
	if (bus == NULL || robot >= bus->robot_count ||
	    (count > 0 && faults == NULL))
		return -1;
	sim_hal_set_faults(&bus->ports[robot].hal, faults, count);
	return 0;
}

hal_t *sensor_bus_hal(struct sensor_bus *bus, size_t robot)
{
	if (bus == NULL || robot >= bus->robot_count)
		return NULL;
	return &bus->ports[robot].hal;
}
