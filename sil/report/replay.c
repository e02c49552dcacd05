/*
 * replay.c - the state history of every robot and DIR/replay.html
 * (replay.h). The encoding is documented in docs/replay.md and read by
 * sil/report/replay/replay.js; change both together.
 */
#include "replay.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "errmsg.h"
#include "json.h"
#include "strbuf.h"
#include "traj_internal.h"

#define REPLAY_FORMAT 1
#define YAW_UNITS_PER_TURN 4096
#define PI 3.14159265358979323846
#define NO_NAME UINT16_MAX

struct replay_event {
	uint32_t tick;
	uint16_t state; /* index into names */
	uint16_t cause; /* index into names, or NO_NAME */
	uint8_t guide;
	uint8_t has_pose;
	int32_t x_mm, y_mm;
};

struct replay_robot {
	struct replay_event *events;
	size_t count, cap;
	const char *last_state; /* the caller's pointer, for a fast compare */
};

struct report_replay {
	size_t robot_count;
	double tick_s;
	struct replay_robot *robots;
	char **names; /* states and causes, in order of first use, owned */
	size_t name_count, name_cap;
};

struct report_replay *report_replay_create(size_t robot_count, double tick_s)
{
	struct report_replay *rp;

	if (!isfinite(tick_s) || !(tick_s > 0))
		return NULL;
	rp = calloc(1, sizeof(*rp));
	if (!rp)
		return NULL;
	rp->robot_count = robot_count;
	rp->tick_s = tick_s;
	if (robot_count > 0) {
		rp->robots = calloc(robot_count, sizeof(*rp->robots));
		if (!rp->robots) {
			free(rp);
			return NULL;
		}
	}
	return rp;
}

void report_replay_destroy(struct report_replay *rp)
{
	size_t i;

	if (!rp)
		return;
	for (i = 0; i < rp->robot_count; i++)
		free(rp->robots[i].events);
	free(rp->robots);
	for (i = 0; i < rp->name_count; i++)
		free(rp->names[i]);
	free(rp->names);
	free(rp);
}

/* Room for one more item of size elem in *items (capacity *cap). */
static int reserve_one(void **items, size_t *cap, size_t used, size_t elem)
{
	size_t new_cap;
	void *p;

	if (used < *cap)
		return 0;
	new_cap = *cap ? *cap * 2 : 32;
	if (new_cap < *cap || new_cap > SIZE_MAX / elem)
		return -1;
	p = realloc(*items, new_cap * elem);
	if (!p)
		return -1;
	*items = p;
	*cap = new_cap;
	return 0;
}

/* The index of name, added when new. A few dozen names: a linear search,
 * and only when something changed. */
static int intern(struct report_replay *rp, const char *name, uint16_t *index)
{
	size_t i, n;
	char *copy;

	for (i = 0; i < rp->name_count; i++) {
		if (strcmp(rp->names[i], name) == 0) {
			*index = (uint16_t)i;
			return 0;
		}
	}
	if (rp->name_count >= NO_NAME ||
	    reserve_one((void **)&rp->names, &rp->name_cap, rp->name_count,
			sizeof(*rp->names)) != 0)
		return -1;
	n = strlen(name);
	copy = malloc(n + 1);
	if (!copy)
		return -1;
	memcpy(copy, name, n + 1);
	rp->names[rp->name_count] = copy;
	*index = (uint16_t)rp->name_count++;
	return 0;
}

static int32_t to_mm(double v)
{
	if (!isfinite(v))
		return 0;
	v = fmax(fmin(v * 1000.0, 1e9), -1e9);
	return (int32_t)lround(v);
}

int report_replay_note(struct report_replay *rp, size_t robot, uint32_t tick,
		       const char *state, const char *cause, bool guide,
		       double x, double y)
{
	struct replay_robot *r;
	struct replay_event *last = NULL, e;

	if (!rp || robot >= rp->robot_count)
		return -1;
	r = &rp->robots[robot];
	if (!state)
		state = "?";
	if (r->count > 0) {
		last = &r->events[r->count - 1];
		if (tick < last->tick)
			return -1;
		if (!cause && last->guide == (uint8_t)guide &&
		    (state == r->last_state ||
		     strcmp(state, rp->names[last->state]) == 0)) {
			r->last_state = state;
			return 0;
		}
	}
	memset(&e, 0, sizeof(e));
	e.tick = tick;
	e.guide = guide ? 1 : 0;
	e.cause = NO_NAME;
	if (intern(rp, state, &e.state) != 0 ||
	    (cause && intern(rp, cause, &e.cause) != 0))
		return -1;
	if (guide && (!last || !last->guide)) {
		e.has_pose = 1;
		e.x_mm = to_mm(x);
		e.y_mm = to_mm(y);
	}
	if (reserve_one((void **)&r->events, &r->cap, r->count,
			sizeof(*r->events)) != 0)
		return -1;
	r->events[r->count++] = e;
	r->last_state = state;
	return 0;
}

/* ---- Encoding ---------------------------------------------------------- */

static void put_varint(struct strbuf *b, uint64_t v)
{
	char bytes[10];
	size_t n = 0;

	do {
		uint8_t byte = v & 0x7f;

		v >>= 7;
		if (v)
			byte |= 0x80;
		bytes[n++] = (char)byte;
	} while (v);
	strbuf_append(b, bytes, n);
}

/* Small magnitudes of either sign in few bytes: 0, -1, 1, -2 ... */
static uint64_t zigzag(int64_t v)
{
	return v < 0 ? ((uint64_t)(-(v + 1)) << 1) | 1 : (uint64_t)v << 1;
}

static void put_base64(struct strbuf *out, const struct strbuf *in)
{
	static const char digits[] =
		"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
		"0123456789+/";
	const uint8_t *p = (const uint8_t *)in->data;
	size_t i, n = in->len;
	char quad[4];

	for (i = 0; i + 2 < n; i += 3) {
		uint32_t v = (uint32_t)p[i] << 16 | (uint32_t)p[i + 1] << 8 |
			     p[i + 2];

		quad[0] = digits[v >> 18];
		quad[1] = digits[(v >> 12) & 63];
		quad[2] = digits[(v >> 6) & 63];
		quad[3] = digits[v & 63];
		strbuf_append(out, quad, 4);
	}
	if (i < n) {
		uint32_t v = (uint32_t)p[i] << 16;

		if (i + 1 < n)
			v |= (uint32_t)p[i + 1] << 8;
		quad[0] = digits[v >> 18];
		quad[1] = digits[(v >> 12) & 63];
		quad[2] = i + 1 < n ? digits[(v >> 6) & 63] : '=';
		quad[3] = '=';
		strbuf_append(out, quad, 4);
	}
}

/* A JSON string member holding bytes in base64. */
static void json_base64(struct json_writer *w, const char *key,
			const struct strbuf *bytes)
{
	struct strbuf b64 = STRBUF_INIT;

	put_base64(&b64, bytes);
	json_key(w, key);
	json_string(w, b64.failed ? NULL : (b64.data ? b64.data : ""));
	if (b64.failed)
		w->failed = true;
	strbuf_free(&b64);
}

static int32_t to_yaw_units(float yaw)
{
	double turns;

	if (!isfinite(yaw))
		return 0;
	turns = fmod((double)yaw / (2 * PI), 1.0);
	return (int32_t)lround(turns * YAW_UNITS_PER_TURN);
}

/* The shortest way from a to b on the circle of yaw units. */
static int32_t yaw_delta(int32_t a, int32_t b)
{
	int32_t d = (b - a) % YAW_UNITS_PER_TURN;

	if (d >= YAW_UNITS_PER_TURN / 2)
		d -= YAW_UNITS_PER_TURN;
	else if (d < -YAW_UNITS_PER_TURN / 2)
		d += YAW_UNITS_PER_TURN;
	return d;
}

/*
 * One robot's path: per sample a varint u; odd u is a run of u >> 1
 * samples that repeat the previous one; even u is dx = unzigzag(u >> 1)
 * followed by varints zigzag(dy) and zigzag(dyaw). The start is (0, 0, 0).
 * A non-finite coordinate repeats the previous value.
 */
static void encode_path(struct strbuf *b, const struct traj_robot_series *s)
{
	int32_t x = 0, y = 0, yaw = 0;
	uint64_t run = 0;
	size_t i;

	for (i = 0; i < s->count; i++) {
		const struct traj_robot_sample *p = &s->samples[i];
		int32_t nx = isfinite(p->x) ? to_mm(p->x) : x;
		int32_t ny = isfinite(p->y) ? to_mm(p->y) : y;
		int32_t nyaw = isfinite(p->yaw) ? to_yaw_units(p->yaw) : yaw;
		int32_t dyaw = yaw_delta(yaw, nyaw);

		if (nx == x && ny == y && dyaw == 0) {
			run++;
			continue;
		}
		if (run) {
			put_varint(b, run << 1 | 1);
			run = 0;
		}
		put_varint(b, zigzag((int64_t)nx - x) << 1);
		put_varint(b, zigzag((int64_t)ny - y));
		put_varint(b, zigzag(dyaw));
		x = nx;
		y = ny;
		yaw = nyaw;
	}
	if (run)
		put_varint(b, run << 1 | 1);
}

/* The object: varints zigzag(dx), zigzag(dy) in mm per sample. */
static void encode_object(struct strbuf *b, const struct report_traj *traj)
{
	int32_t x = 0, y = 0;
	size_t i;

	for (i = 0; i < traj->object_count; i++) {
		const struct traj_object_sample *p = &traj->object[i];
		int32_t nx = isfinite(p->x) ? to_mm(p->x) : x;
		int32_t ny = isfinite(p->y) ? to_mm(p->y) : y;

		put_varint(b, zigzag((int64_t)nx - x));
		put_varint(b, zigzag((int64_t)ny - y));
		x = nx;
		y = ny;
	}
}

/* Sample times: varint deltas in milliseconds. */
static void encode_times(struct strbuf *b, const struct report_traj *traj)
{
	int64_t last = 0;
	size_t i;

	for (i = 0; i < traj->object_count; i++) {
		double t = traj->object[i].t;
		int64_t ms = isfinite(t) && t > 0 ?
				     llround(fmin(t, 1e12) * 1000.0) :
				     0;

		put_varint(b, ms >= last ? (uint64_t)(ms - last) : 0);
		if (ms > last)
			last = ms;
	}
}

/*
 * One robot's events: varint dtick (from the previous event, the first
 * from tick 0), varint state << 2 | guide << 1 | has_pose, varint cause
 * (0: none, else name index + 1), then when has_pose zigzag x and y in mm.
 */
static void encode_events(struct strbuf *b, const struct replay_robot *r)
{
	uint32_t tick = 0;
	size_t i;

	for (i = 0; i < r->count; i++) {
		const struct replay_event *e = &r->events[i];

		put_varint(b, e->tick - tick);
		put_varint(b, (uint64_t)e->state << 2 |
				      (uint64_t)e->guide << 1 | e->has_pose);
		put_varint(b, e->cause == NO_NAME ? 0 : (uint64_t)e->cause + 1);
		if (e->has_pose) {
			put_varint(b, zigzag(e->x_mm));
			put_varint(b, zigzag(e->y_mm));
		}
		tick = e->tick;
	}
}

/* Four decimals (0.1 mm) are plenty for drawing and keep the header short. */
static void json_fixed(struct json_writer *w, double v)
{
	json_number(w, isfinite(v) ? round(v * 1e4) / 1e4 : v);
}

static void write_header(struct json_writer *w, const struct scene *scene,
			 const struct report_replay *rp,
			 const struct report_replay_info *info)
{
	size_t i;

	json_key(w, "format");
	json_uint(w, REPLAY_FORMAT);
	json_key(w, "scenario");
	json_string(w, info->scenario);
	json_key(w, "seed");
	json_uint(w, info->seed);
	json_key(w, "outcome");
	json_string(w, info->outcome);
	json_key(w, "sim_time_s");
	json_number(w, info->sim_time_s);
	json_key(w, "time_to_home_s");
	json_number(w, info->time_to_home_s >= 0 ? info->time_to_home_s : NAN);
	json_key(w, "tick_s");
	json_number(w, rp->tick_s);
	json_key(w, "yaw_units_per_turn");
	json_uint(w, YAW_UNITS_PER_TURN);
	json_key(w, "arena");
	json_begin_array(w, true);
	json_fixed(w, scene->arena_width);
	json_fixed(w, scene->arena_height);
	json_end_array(w);
	json_key(w, "home");
	json_begin_array(w, true);
	json_fixed(w, scene->home.x);
	json_fixed(w, scene->home.y);
	json_fixed(w, scene->home.radius);
	json_end_array(w);
	json_key(w, "object_radius");
	json_fixed(w, scene->object.radius);
	json_key(w, "robot_radius");
	json_fixed(w, scene->robot_count ? scene->robots[0].radius : 0.0);
	json_key(w, "walls");
	json_begin_array(w, true);
	for (i = 0; i < scene->box_count; i++) {
		const struct scene_box *b = &scene->boxes[i];

		json_begin_array(w, true);
		json_fixed(w, b->cx);
		json_fixed(w, b->cy);
		json_fixed(w, b->sx);
		json_fixed(w, b->sy);
		json_fixed(w, b->yaw);
		json_end_array(w);
	}
	json_end_array(w);
	json_key(w, "names");
	json_begin_array(w, true);
	for (i = 0; i < rp->name_count; i++)
		json_string(w, rp->names[i]);
	json_end_array(w);
}

/* Every robot sampled at the object's times, as sil_run samples them. */
static bool same_times(const struct report_traj *traj)
{
	size_t i, k;

	for (i = 0; i < traj->robot_count; i++) {
		const struct traj_robot_series *s = &traj->robots[i];

		if (s->count != traj->object_count)
			return false;
		for (k = 0; k < s->count; k++) {
			if (s->samples[k].t != traj->object[k].t &&
			    !(isnan(s->samples[k].t) &&
			      isnan(traj->object[k].t)))
				return false;
		}
	}
	return true;
}

static void write_data(struct json_writer *w, const struct scene *scene,
		       const struct report_traj *traj,
		       const struct report_replay *rp,
		       const struct report_replay_info *info)
{
	struct strbuf bytes = STRBUF_INIT;
	size_t i;

	json_begin_object(w, true);
	write_header(w, scene, rp, info);
	json_key(w, "samples");
	json_uint(w, traj->object_count);
	encode_times(&bytes, traj);
	json_base64(w, "times", &bytes);
	bytes.len = 0;
	encode_object(&bytes, traj);
	json_base64(w, "object", &bytes);
	json_key(w, "robots");
	json_begin_array(w, true);
	for (i = 0; i < rp->robot_count; i++) {
		json_begin_object(w, true);
		bytes.len = 0;
		encode_path(&bytes, &traj->robots[i]);
		json_base64(w, "path", &bytes);
		bytes.len = 0;
		encode_events(&bytes, &rp->robots[i]);
		json_base64(w, "events", &bytes);
		json_end_object(w);
	}
	json_end_array(w);
	json_end_object(w);
	if (bytes.failed)
		w->failed = true;
	strbuf_free(&bytes);
}

/* Write s to fp with every '<' as \u003c, so that no "</script>" in a
 * name can end the data block early ('<' only occurs inside strings). */
static void put_html_safe_json(FILE *fp, const char *s, size_t n)
{
	const char *p = s, *end = s + n, *lt;

	while ((lt = memchr(p, '<', (size_t)(end - p))) != NULL) {
		fwrite(p, 1, (size_t)(lt - p), fp);
		fputs("\\u003c", fp);
		p = lt + 1;
	}
	fwrite(p, 1, (size_t)(end - p), fp);
}

/* The template up to the next marker; NULL when the marker is missing. */
static const char *put_until(FILE *fp, const char *tpl, const char *marker)
{
	const char *m = strstr(tpl, marker);

	if (!m)
		return NULL;
	fwrite(tpl, 1, (size_t)(m - tpl), fp);
	return m + strlen(marker);
}

int report_replay_write(const char *dir, const struct scene *scene,
			const struct report_traj *traj,
			const struct report_replay *rp,
			const struct report_replay_info *info, char *err,
			size_t len)
{
	static const char name[] = "replay.html";
	struct strbuf json = STRBUF_INIT;
	struct json_writer w;
	struct report_file f;
	const char *tpl;
	int ret = -1;

	if (!dir || !scene || !traj || !rp || !info ||
	    (scene->box_count && !scene->boxes) ||
	    (scene->robot_count && !scene->robots)) {
		report_errf(err, len, "%s: missing input", name);
		return -1;
	}
	if (traj->robot_count != rp->robot_count ||
	    scene->robot_count != rp->robot_count || !same_times(traj)) {
		report_errf(err, len,
			    "%s: robots or their sample times "
			    "differ between inputs",
			    name);
		return -1;
	}
	json_init(&w, &json);
	write_data(&w, scene, traj, rp, info);
	if (json_finish(&w) != 0) {
		report_errf(err, len, "%s: out of memory", name);
		goto out;
	}
	if (report_file_open(&f, dir, name, err, len) != 0)
		goto out;
	tpl = report_replay_html;
	if (!(tpl = put_until(f.fp, tpl, "/*@REPLAY_CSS@*/")) ||
	    fputs(report_replay_css, f.fp) < 0 ||
	    !(tpl = put_until(f.fp, tpl, "@REPLAY_DATA@")) ||
	    (put_html_safe_json(f.fp, json.data, json.len), 0) ||
	    !(tpl = put_until(f.fp, tpl, "/*@REPLAY_JS@*/")) ||
	    fputs(report_replay_js, f.fp) < 0 || fputs(tpl, f.fp) < 0) {
		report_file_discard(&f);
		report_errf(err, len,
			    "%s: the built-in page template lacks "
			    "a marker or could not be written",
			    name);
		goto out;
	}
	ret = report_file_commit(&f, err, len);
out:
	strbuf_free(&json);
	return ret;
}
