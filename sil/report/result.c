/*
 * result.c - report_write_result(): result.json.
 */
#include "report.h"

#include <math.h>

#include "atomic_file.h"
#include "errmsg.h"
#include "json.h"
#include "strbuf.h"

static void write_guides(struct json_writer *w, const struct report_result *r)
{
	size_t i;

	json_key(w, "guides");
	json_begin_object(w, false);
	json_key(w, "count");
	json_uint(w, r->guide_count);
	json_key(w, "positions");
	json_begin_array(w, true);
	for (i = 0; i < r->guide_count; i++) {
		json_begin_array(w, true);
		json_number(w, r->guide_positions[i].x);
		json_number(w, r->guide_positions[i].y);
		json_end_array(w);
	}
	json_end_array(w);
	json_end_object(w);
}

static void write_robot(struct json_writer *w,
			const struct report_robot_final *rb)
{
	json_begin_object(w, true);
	json_key(w, "id");
	json_uint(w, rb->id);
	json_key(w, "state");
	json_string(w, rb->state);
	json_key(w, "x");
	json_number(w, rb->x);
	json_key(w, "y");
	json_number(w, rb->y);
	json_key(w, "yaw");
	json_number(w, rb->yaw);
	json_key(w, "guide");
	json_bool(w, rb->guide);
	json_end_object(w);
}

/* Build the document; the caller checks json_finish(). */
static void write_document(struct json_writer *w, const struct report_result *r)
{
	size_t i;

	json_begin_object(w, false);
	json_key(w, "scenario");
	json_string(w, r->scenario);
	json_key(w, "seed");
	json_uint(w, r->seed);
	json_key(w, "robots");
	json_uint(w, r->robots);
	json_key(w, "success");
	json_bool(w, r->success);
	json_key(w, "interrupted");
	json_bool(w, r->interrupted);
	json_key(w, "sim_time_s");
	json_number(w, r->sim_time_s);
	json_key(w, "time_to_home_s");
	json_number(w, r->success ? r->time_to_home_s : NAN);
	json_key(w, "guide_phase_s");
	json_number(w, r->guide_count > 0 ? r->guide_phase_s : NAN);
	write_guides(w, r);
	json_key(w, "wall_time_s");
	json_number(w, r->wall_time_s);
	json_key(w, "real_time_factor");
	json_number(w, r->real_time_factor);
	json_key(w, "robots_final");
	json_begin_array(w, false);
	for (i = 0; i < r->robots; i++)
		write_robot(w, &r->robots_final[i]);
	json_end_array(w);
	json_end_object(w);
}

int report_write_result(const char *dir, const struct report_result *r,
			char *err, size_t len)
{
	struct strbuf buf = STRBUF_INIT;
	struct json_writer w;
	int ret = -1;

	if (!dir || !r || (r->guide_count > 0 && !r->guide_positions) ||
	    (r->robots > 0 && !r->robots_final)) {
		report_errf(err, len, "result.json: missing input");
		return -1;
	}
	json_init(&w, &buf);
	write_document(&w, r);
	if (json_finish(&w) != 0) {
		report_errf(err, len, "result.json: out of memory");
		goto out;
	}
	ret = report_file_write_all(dir, "result.json", buf.data, buf.len, err,
				    len);
out:
	strbuf_free(&buf);
	return ret;
}
