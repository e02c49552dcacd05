/*
 * rig.c - see rig.h.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "perception.h"
#include "rig.h"

void rig_init(struct rig *r)
{
	fake_hal_init(&r->hal);
	assert_int_equal(fw_init(&r->fw, NULL, 42, &r->hal), FW_OK);
}

void rig_put_obp(struct rig *r, enum obp_state s)
{
	fsm_reset(&r->fw.mode.rec, MODE_PUSH, r->hal.time_s);
	obp_reset(&r->fw.obp, &r->fw.rng, &r->fw.params, r->hal.time_s);
	fsm_reset(&r->fw.obp.rec, (uint8_t)s, r->hal.time_s);
	r->fw.obp.state_limit_s = r->fw.params.move_around_max_s;
}

void rig_put_guide(struct rig *r, enum guide_state s)
{
	fsm_reset(&r->fw.mode.rec, MODE_GUIDE, r->hal.time_s);
	guide_reset(&r->fw.guide, &r->fw.rng, &r->fw.params, r->hal.time_s);
	fsm_reset(&r->fw.guide.rec, (uint8_t)s, r->hal.time_s);
}

void rig_step(struct rig *r, double dt)
{
	r->hal.time_s += dt;
	assert_int_equal(fw_step(&r->fw, &r->hal), FW_OK);
}

void rig_at(struct rig *r, double t_s)
{
	r->hal.time_s = t_s;
	assert_int_equal(fw_step(&r->fw, &r->hal), FW_OK);
}

void rig_run(struct rig *r, double seconds)
{
	double end = r->hal.time_s + seconds;

	while (r->hal.time_s < end)
		rig_step(r, r->hal.tick_s);
}

void rig_run_until_transition(struct rig *r, const struct fsm_record *rec,
			      double max_s)
{
	double end = r->hal.time_s + max_s;
	uint32_t before = rec->transition_count;

	while (r->hal.time_s < end && rec->transition_count == before)
		rig_step(r, r->hal.tick_s);
}

void rig_touch_front(struct rig *r)
{
	r->hal.ir[HAL_IR_FRONT_LEFT] = 3900;
	r->hal.ir[HAL_IR_FRONT_RIGHT] = 3900;
}

void rig_percept_of_target(struct rig *r, int colour, float bearing_rad,
			   float diameter_m, float distance_m,
			   struct percept *pc)
{
	fake_hal_clear_blobs(&r->hal);
	fake_hal_add_target(&r->hal, colour, bearing_rad, diameter_m,
			    distance_m);
	percept_update(pc, &r->fw.params, r->hal.ir, r->hal.sonar_cm,
		       &r->hal.frame, 0.0);
	fake_hal_clear_blobs(&r->hal);
}

void rig_expect_transition(const struct fsm_table *t,
			   const struct fsm_record *rec, uint8_t from,
			   uint8_t event, uint8_t to, uint8_t *covered)
{
	size_t i;

	for (i = 0; i < t->transition_count; i++)
		if (t->transitions[i].from == from &&
		    t->transitions[i].event == event)
			break;
	if (i == t->transition_count)
		fail_msg("%s has no transition %s --%s-->", t->name,
			 fsm_state_name(t, from), fsm_event_name(t, event));
	if (rec->last_transition != (int16_t)i || rec->state != to)
		fail_msg("%s: expected %s --%s--> %s, but the robot is in %s "
			 "(last transition %d, the table's row %d)",
			 t->name, fsm_state_name(t, from),
			 fsm_event_name(t, event), fsm_state_name(t, to),
			 fsm_state_name(t, rec->state), rec->last_transition,
			 (int)i);
	covered[i] = 1;
}

void rig_expect_stay(const struct fsm_table *t, const struct fsm_record *rec,
		     uint8_t state, uint32_t before)
{
	if (rec->state != state || rec->transition_count != before)
		fail_msg("%s: expected to stay in %s, but the robot is in %s "
			 "after %u transitions",
			 t->name, fsm_state_name(t, state),
			 fsm_state_name(t, rec->state),
			 (unsigned)(rec->transition_count - before));
}

void rig_assert_all_covered(const struct fsm_table *t, const uint8_t *covered)
{
	size_t i, missing = 0;

	for (i = 0; i < t->transition_count; i++) {
		if (covered[i])
			continue;
		missing++;
		print_error("%s: no test takes %s --%s--> %s\n", t->name,
			    fsm_state_name(t, t->transitions[i].from),
			    fsm_event_name(t, t->transitions[i].event),
			    fsm_state_name(t, t->transitions[i].to));
	}
	assert_int_equal(missing, 0);
}
