/*
 * result.c - report_write_result(): result.json.
 */
#include "report.h"

#include <math.h>
#include <stdio.h>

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

static void write_faults(struct json_writer *w, const struct report_result *r)
{
	size_t i;

	json_key(w, "faults");
	json_begin_array(w, false);
	for (i = 0; i < r->fault_count; i++) {
		json_begin_object(w, true);
		json_key(w, "kind");
		json_string(w, r->faults[i].kind);
		json_key(w, "robot");
		json_uint(w, r->faults[i].robot);
		json_key(w, "from_s");
		json_number(w, r->faults[i].from_s);
		json_key(w, "until_s");
		json_number(w, r->faults[i].until_s);
		json_key(w, "state");
		if (r->faults[i].began && r->faults[i].state_at_start != NULL)
			json_string(w, r->faults[i].state_at_start);
		else
			json_null(w);
		json_key(w, "guide");
		if (r->faults[i].began)
			json_bool(w, r->faults[i].guide_at_start);
		else
			json_null(w);
		json_end_object(w);
	}
	json_end_array(w);
}

static void write_param_value(struct json_writer *w,
			      const struct report_param *p, double v)
{
	if (p->single)
		json_float(w, (float)v);
	else
		json_number(w, v);
}

/* firmware_preset and firmware {...}: tables as lists of rows. */
static void write_params(struct json_writer *w, const char *preset,
			 const struct report_param *params, size_t count)
{
	size_t i, row, col;

	json_key(w, "firmware_preset");
	json_string(w, preset);
	json_key(w, "firmware");
	json_begin_object(w, false);
	for (i = 0; i < count; i++) {
		const struct report_param *p = &params[i];

		json_key(w, p->name);
		if (p->rows == 1 && p->cols == 1) {
			write_param_value(w, p, p->values[0]);
			continue;
		}
		json_begin_array(w, false);
		for (row = 0; row < p->rows; row++) {
			json_begin_array(w, true);
			for (col = 0; col < p->cols; col++) {
				size_t at = row * p->cols + col;

				write_param_value(w, p, p->values[at]);
			}
			json_end_array(w);
		}
		json_end_array(w);
	}
	json_end_object(w);
}

/* Every firmware parameter the run used, its time limit and step. */
static void write_firmware(struct json_writer *w, const struct report_result *r)
{
	json_key(w, "time_limit_s");
	json_number(w, r->time_limit_s);
	json_key(w, "physics_step_s");
	json_number(w, r->physics_step_s);
	write_params(w, r->firmware_preset, r->params, r->param_count);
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
	write_firmware(w, r);
	if (r->fault_count > 0)
		write_faults(w, r);
	json_end_object(w);
}

int report_write_result(const char *dir, const struct report_result *r,
			char *err, size_t len)
{
	struct strbuf buf = STRBUF_INIT;
	struct json_writer w;
	int ret = -1;

	if (!dir || !r || (r->guide_count > 0 && !r->guide_positions) ||
	    (r->robots > 0 && !r->robots_final) ||
	    (r->fault_count > 0 && !r->faults)) {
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

int report_print_params(FILE *to, const char *preset,
			const struct report_param *params, size_t count,
			char *err, size_t len)
{
	struct strbuf buf = STRBUF_INIT;
	struct json_writer w;
	int ret = -1;

	if (!to || (count > 0 && !params)) {
		report_errf(err, len, "parameters: missing input");
		return -1;
	}
	json_init(&w, &buf);
	json_begin_object(&w, false);
	write_params(&w, preset, params, count);
	json_end_object(&w);
	if (json_finish(&w) != 0) {
		report_errf(err, len, "parameters: out of memory");
		goto out;
	}
	if (fwrite(buf.data, 1, buf.len, to) != buf.len || fflush(to) != 0) {
		report_errf(err, len, "parameters: cannot write them");
		goto out;
	}
	ret = 0;
out:
	strbuf_free(&buf);
	return ret;
}
