/*
 * perception.c - from raw readings to the facts the behaviours use.
 */
#include <math.h>
#include <string.h>

#include "perception.h"

/* A field of view of a full turn (2 pi = 6.283 rad) or more is no lens:
 * such a frame is garbage. */
#define FOV_MAX_RAD 6.3f

/* Half an apparent width this near a right angle (86 degrees) is a thing
 * touching the lens: distance 0 rather than tan()'s blow-up. */
#define HALF_WIDTH_TOUCHING_RAD 1.5f

/* Log scale: the IR counts fall off steeply with distance, their log
 * about linearly, which is what the Braitenberg weights expect. */
static float ir_activation(const struct fw_params *p, uint16_t raw)
{
	float floor_counts = p->ir_floor > 0 ? (float)p->ir_floor : 1.0f;
	float v = raw > HAL_IR_MAX ? (float)HAL_IR_MAX : (float)raw;
	float a;

	if (v <= floor_counts)
		return 0.0f;
	a = logf(v / floor_counts) / logf((float)HAL_IR_MAX / floor_counts);
	return a > 1.0f ? 1.0f : a;
}

static float sonar_m(int16_t cm)
{
	return cm < 0 ? -1.0f : 0.01f * (float)cm;
}

static int widest_blob(const struct hal_camera_frame *f, int colour)
{
	int best = -1, i;

	for (i = 0; i < f->blob_count[colour] && i < HAL_CAMERA_MAX_BLOBS; i++)
		if (best < 0 || f->blobs[colour][i].width_px >
					f->blobs[colour][best].width_px)
			best = i;
	return best;
}

static void fill_target(struct percept_target *t,
			const struct hal_camera_frame *f,
			const struct hal_blob *b, float diameter_m);

/* A guide standing at the object: its span within los_margin_px of the
 * object's, and no farther than the object plus guide_at_object_m. */
static int guide_at_object(const struct fw_params *p,
			   const struct hal_camera_frame *f,
			   const struct hal_blob *b,
			   const struct percept_target *object)
{
	struct percept_target g;

	if (p->guide_at_object_m <= 0.0f || !object->visible ||
	    (int)b->last_px + p->los_margin_px < (int)object->first_px ||
	    (int)b->first_px > (int)object->last_px + p->los_margin_px)
		return 0;
	fill_target(&g, f, b, p->robot_diameter_m);
	return g.distance_m <= object->distance_m + p->guide_at_object_m;
}

/* The widest orange blob, the nearest guide, but none standing at the
 * object: a live guide there is joining the pushers or leading the object
 * on, and one that died stays orange there for ever. -1: none. */
static int goal_guide_blob(const struct fw_params *p,
			   const struct hal_camera_frame *f,
			   const struct percept_target *object)
{
	int best = -1, i;

	for (i = 0;
	     i < f->blob_count[HAL_COLOUR_ORANGE] && i < HAL_CAMERA_MAX_BLOBS;
	     i++) {
		const struct hal_blob *b = &f->blobs[HAL_COLOUR_ORANGE][i];

		if (guide_at_object(p, f, b, object))
			continue;
		if (best < 0 ||
		    b->width_px > f->blobs[HAL_COLOUR_ORANGE][best].width_px)
			best = i;
	}
	return best;
}

/* Distance to a thing of the given diameter that spans width_rad. */
static float distance_from_width(float diameter_m, float width_rad)
{
	float half = 0.5f * width_rad;

	if (half <= 0.0f)
		return INFINITY;
	if (half >= HALF_WIDTH_TOUCHING_RAD)
		return 0.0f;
	return 0.5f * diameter_m / tanf(half);
}

/*
 * There is one Home and one object: every blob of their colour is a piece
 * of it, cut by robots standing in front. The whole span counts, so a
 * crowd around the object does not hide how near it is.
 */
static int whole_span(const struct hal_camera_frame *f, int colour,
		      struct hal_blob *out)
{
	int n = f->blob_count[colour], i;

	if (n > HAL_CAMERA_MAX_BLOBS)
		n = HAL_CAMERA_MAX_BLOBS;
	if (n == 0)
		return 0;
	*out = f->blobs[colour][0];
	for (i = 1; i < n; i++) {
		const struct hal_blob *b = &f->blobs[colour][i];

		if (b->first_px < out->first_px)
			out->first_px = b->first_px;
		if (b->last_px > out->last_px)
			out->last_px = b->last_px;
	}
	out->width_px = (uint16_t)(out->last_px - out->first_px + 1);
	out->centroid_px = 0.5f * (float)(out->first_px + out->last_px);
	return 1;
}

static void fill_target(struct percept_target *t,
			const struct hal_camera_frame *f,
			const struct hal_blob *b, float diameter_m)
{
	float px_rad = f->fov_rad / (float)f->width_px;
	float centre = 0.5f * (float)(f->width_px - 1);

	t->visible = 1;
	t->first_px = b->first_px;
	t->last_px = b->last_px;
	t->at_edge = b->first_px == 0 ||
		     (int)b->last_px + 1 >= (int)f->width_px;
	t->width_frac = (float)b->width_px / (float)f->width_px;
	/* Pixel 0 is the robot's left: left of centre is a positive bearing. */
	t->bearing_rad = (centre - b->centroid_px) * px_rad;
	t->distance_m = distance_from_width(diameter_m,
					    (float)b->width_px * px_rad);
}

static int frame_usable(const struct hal_camera_frame *f)
{
	return f != NULL && f->width_px > 0 && isfinite(f->fov_rad) &&
	       f->fov_rad > 0.0f && f->fov_rad < FOV_MAX_RAD;
}

/* A green blob over the goal's span (with margin) that looks nearer. */
static int robot_blocks_goal(const struct fw_params *p,
			     const struct hal_camera_frame *f,
			     const struct percept_target *goal)
{
	int i;

	for (i = 0;
	     i < f->blob_count[HAL_COLOUR_GREEN] && i < HAL_CAMERA_MAX_BLOBS;
	     i++) {
		const struct hal_blob *b = &f->blobs[HAL_COLOUR_GREEN][i];
		struct percept_target r;

		if ((int)b->last_px + p->los_margin_px < (int)goal->first_px ||
		    (int)b->first_px > (int)goal->last_px + p->los_margin_px)
			continue;
		fill_target(&r, f, b, p->robot_diameter_m);
		if (r.distance_m < goal->distance_m)
			return 1;
	}
	return 0;
}

/* The robots standing between this one and the object: how many, and
 * whether one covers the centre of the view (what a pusher drives into). */
static void robots_before(struct percept *pc, const struct fw_params *p,
			  const struct hal_camera_frame *f)
{
	float centre = 0.5f * (float)(f->width_px - 1);
	int i;

	for (i = 0;
	     i < f->blob_count[HAL_COLOUR_GREEN] && i < HAL_CAMERA_MAX_BLOBS;
	     i++) {
		const struct hal_blob *b = &f->blobs[HAL_COLOUR_GREEN][i];
		struct percept_target r;

		if ((int)b->last_px + p->los_margin_px <
			    (int)pc->object.first_px ||
		    (int)b->first_px >
			    (int)pc->object.last_px + p->los_margin_px)
			continue;
		fill_target(&r, f, b, p->robot_diameter_m);
		if (!(r.distance_m < pc->object.distance_m))
			continue;
		pc->robots_before_object++;
		if ((float)b->first_px <= centre && (float)b->last_px >= centre)
			pc->robot_ahead = 1;
	}
}

void percept_update(struct percept *pc, const struct fw_params *p,
		    const uint16_t ir[HAL_IR_COUNT],
		    const int16_t sonar_cm[HAL_SONAR_COUNT],
		    const struct hal_camera_frame *frame, double now_s)
{
	struct hal_blob span;
	int i, b;

	memset(pc, 0, sizeof(*pc));
	pc->now_s = now_s;
	for (i = 0; i < HAL_IR_COUNT; i++)
		pc->ir[i] = ir_activation(p, ir[i]);
	pc->front_contact = ir[HAL_IR_FRONT_LEFT] >= p->ir_contact ||
			    ir[HAL_IR_FRONT_RIGHT] >= p->ir_contact;
	pc->back_contact = ir[HAL_IR_BACK_LEFT] >= p->ir_contact ||
			   ir[HAL_IR_BACK] >= p->ir_contact ||
			   ir[HAL_IR_BACK_RIGHT] >= p->ir_contact;
	pc->sonar_front_m = sonar_m(sonar_cm[HAL_SONAR_FRONT]);
	pc->sonar_left_m = sonar_m(sonar_cm[HAL_SONAR_LEFT_90]);
	pc->sonar_right_m = sonar_m(sonar_cm[HAL_SONAR_RIGHT_90]);
	pc->sonar_front_left_m = sonar_m(sonar_cm[HAL_SONAR_FRONT_LEFT]);
	pc->sonar_front_right_m = sonar_m(sonar_cm[HAL_SONAR_FRONT_RIGHT]);
	pc->sonar_side_min_m = -1.0f;
	for (i = 0; i < HAL_SONAR_COUNT; i++) {
		float m = sonar_m(sonar_cm[i]);

		if (i != HAL_SONAR_FRONT && m >= 0.0f &&
		    (pc->sonar_side_min_m < 0.0f || m < pc->sonar_side_min_m))
			pc->sonar_side_min_m = m;
	}

	if (!frame_usable(frame))
		return;
	pc->image_valid = 1;

	if (whole_span(frame, HAL_COLOUR_RED, &span))
		fill_target(&pc->home, frame, &span, p->home_diameter_m);
	if (whole_span(frame, HAL_COLOUR_BLUE, &span))
		fill_target(&pc->object, frame, &span, p->object_diameter_m);
	b = goal_guide_blob(p, frame, &pc->object);
	if (b >= 0)
		fill_target(&pc->guide, frame,
			    &frame->blobs[HAL_COLOUR_ORANGE][b],
			    p->robot_diameter_m);
	b = widest_blob(frame, HAL_COLOUR_GREEN);
	if (b >= 0)
		fill_target(&pc->robot, frame,
			    &frame->blobs[HAL_COLOUR_GREEN][b],
			    p->robot_diameter_m);
	pc->robot_seen = pc->robot.visible;

	if (pc->home.visible) {
		pc->goal = pc->home;
		pc->goal_is_home = 1;
	} else if (pc->guide.visible) {
		pc->goal = pc->guide;
	}
	if (pc->goal.visible)
		pc->robot_in_line_of_sight =
			p->abandon_on_any_robot ?
				pc->robot_seen :
				(uint8_t)robot_blocks_goal(p, frame, &pc->goal);

	if (pc->object.visible)
		robots_before(pc, p, frame);

	/* Reached a short way off, before touching: a robot on the goal's
	 * side that touched the object would already be pushing it the
	 * wrong way. */
	pc->object_reached = pc->object.visible &&
			     pc->object.width_frac >= p->object_reached_frac;
}
