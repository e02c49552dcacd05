/*
 * replay_watch.c - which state, since when and why, per robot and tick
 * (replay_watch.h).
 */
#include "replay_watch.h"

#include <stdio.h>
#include <stdlib.h>

/* How many transitions each of a robot's machines had taken, last tick. */
struct machine_counts {
	uint32_t mode, obp, guide;
};

struct replay_watch {
	size_t robot_count;
	struct report_replay *history;
	struct machine_counts *seen; /* robot_count entries */
};

struct replay_watch *replay_watch_create(size_t robot_count, double tick_s)
{
	struct replay_watch *w = calloc(1, sizeof(*w));

	if (!w)
		return NULL;
	w->robot_count = robot_count;
	w->history = report_replay_create(robot_count, tick_s);
	w->seen = calloc(robot_count ? robot_count : 1, sizeof(*w->seen));
	if (!w->history || !w->seen) {
		replay_watch_destroy(w);
		return NULL;
	}
	return w;
}

void replay_watch_destroy(struct replay_watch *w)
{
	if (!w)
		return;
	report_replay_destroy(w->history);
	free(w->seen);
	free(w);
}

/* "obp: timeout": the table's name and the event of rec's last
 * transition. */
static const char *describe(const struct fsm_table *table,
			    const struct fsm_record *rec, char *buf, size_t len)
{
	const struct fsm_transition *t;

	if (rec->last_transition < 0 ||
	    (size_t)rec->last_transition >= table->transition_count)
		return NULL;
	t = &table->transitions[rec->last_transition];
	snprintf(buf, len, "%s: %s", table->name,
		 fsm_event_name(table, t->event));
	return buf;
}

/*
 * The transition this tick took, if any. A change of mode comes first: it
 * also resets the machine of the new mode, which is a consequence, not a
 * cause. A machine's count changes (up by a transition, to 0 by a reset),
 * so any difference counts.
 */
static const char *cause_of(const struct fw *fw, struct machine_counts *seen,
			    char *buf, size_t len)
{
	const char *cause = NULL;

	if (fw->mode.rec.transition_count != seen->mode)
		cause = describe(&mode_table, &fw->mode.rec, buf, len);
	else if (fw->mode.rec.state == MODE_PUSH &&
		 fw->obp.rec.transition_count != seen->obp)
		cause = describe(&obp_table, &fw->obp.rec, buf, len);
	else if (fw->mode.rec.state == MODE_GUIDE &&
		 fw->guide.rec.transition_count != seen->guide)
		cause = describe(&guide_table, &fw->guide.rec, buf, len);
	seen->mode = fw->mode.rec.transition_count;
	seen->obp = fw->obp.rec.transition_count;
	seen->guide = fw->guide.rec.transition_count;
	return cause;
}

int replay_watch_tick(struct replay_watch *w, uint32_t tick,
		      const struct fw *fw, const struct world *world)
{
	char buf[96];
	size_t i;

	for (i = 0; i < w->robot_count; i++) {
		const char *cause = cause_of(&fw[i], &w->seen[i], buf,
					     sizeof(buf));
		int guide = fw_is_guide(&fw[i]);
		struct world_pose p = { 0, 0, 0 };

		if (guide)
			p = world_robot_pose(world, i);
		if (report_replay_note(w->history, i, tick,
				       fw_state_name(&fw[i]), cause, guide, p.x,
				       p.y) != 0)
			return -1;
	}
	return 0;
}

const struct report_replay *replay_watch_history(const struct replay_watch *w)
{
	return w->history;
}
