/*
 * rig.h - one robot's firmware on the fake HAL, for the transition tests.
 */
#ifndef TEST_RIG_H
#define TEST_RIG_H

#include "fake_hal.h"
#include "fw.h"

struct rig {
	struct hal hal;
	struct fw fw;
};

/* Firmware fresh from fw_init() at time 0 with default parameters. */
void rig_init(struct rig *r);

/* Skip ahead: the robot is in Push Mode, OBP state s, entered now. */
void rig_put_obp(struct rig *r, enum obp_state s);

/* ... in Guide Mode, guide state s, entered now. */
void rig_put_guide(struct rig *r, enum guide_state s);

/* Advance the clock by dt and run one fw_step (asserts FW_OK). */
void rig_step(struct rig *r, double dt);

/* Set the clock to t_s (absolute) and run one fw_step (asserts FW_OK):
 * for thresholds, which need a step exactly at the boundary. */
void rig_at(struct rig *r, double t_s);

/* Step at the fake HAL's tick for the given seconds. */
void rig_run(struct rig *r, double seconds);

/* Step until rec takes a transition, for at most max_s seconds. */
void rig_run_until_transition(struct rig *r, const struct fsm_record *rec,
			      double max_s);

/* Sensing shortcuts. */
void rig_touch_front(struct rig *r); /* both front IR at contact */
#define RIG_SMALL_OBJECT_M 3.0f      /* object this far: small blob */

/* What the firmware makes of a lone target of colour at bearing_rad,
 * diameter_m wide and distance_m off (with the rig's other sensors as
 * they are): the blobs are cleared before and after. */
void rig_percept_of_target(struct rig *r, int colour, float bearing_rad,
			   float diameter_m, float distance_m,
			   struct percept *pc);

/*
 * Assert that the last step took the transition from --event--> to, where
 * to is what the test expects (the thesis or docs/firmware.md), never read
 * from the table: rec is in state to, and rec->last_transition is the
 * table's row for (from, event). Marks covered[row] so
 * rig_assert_all_covered() can tell untested transitions.
 */
void rig_expect_transition(const struct fsm_table *t,
			   const struct fsm_record *rec, uint8_t from,
			   uint8_t event, uint8_t to, uint8_t *covered);

/* Assert that rec is still in state and took no transition since
 * before (its transition_count then). */
void rig_expect_stay(const struct fsm_table *t, const struct fsm_record *rec,
		     uint8_t state, uint32_t before);

/* Fail, naming them, if any of the table's transitions was never covered. */
void rig_assert_all_covered(const struct fsm_table *t, const uint8_t *covered);
#endif /* TEST_RIG_H */
