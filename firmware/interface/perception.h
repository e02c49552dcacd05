/*
 * perception.h - what one tick's raw readings mean to the controller.
 *
 * Turns IR counts, sonar ranges and camera blobs into the few facts the
 * state machines decide on: is the object / Home / a guide in view, at what
 * bearing and roughly how far, is a robot standing in the line of sight,
 * is the robot touching something in front. C99.
 */
#ifndef FW_PERCEPTION_H
#define FW_PERCEPTION_H

#include <stdint.h>

#include "hal.h"
#include "fw_params.h"

struct percept_target {
	uint8_t visible;
	float bearing_rad; /* of the blob's centroid, left positive */
	float width_frac;  /* share of the image's width it covers */
	float distance_m;  /* estimated from its apparent width and true size */
	uint16_t first_px, last_px;
	uint8_t at_edge; /* it reaches the image's edge: maybe wider */
};

struct percept {
	double now_s;
	float ir[HAL_IR_COUNT]; /* 0..1 activation above params.ir_floor */
	uint8_t front_contact;  /* a front IR at or above params.ir_contact */
	uint8_t back_contact;   /* a back IR at or above params.ir_contact */
	float sonar_front_m;    /* < 0: no echo */
	float sonar_left_m;     /* the 90-degree sensors, < 0: no echo */
	float sonar_right_m;
	float sonar_front_left_m; /* the 46-degree sensors, < 0: no echo */
	float sonar_front_right_m;
	float sonar_side_min_m;       /* nearest echo of the four side sonars
				    (90 and 46 degrees), < 0: none */
	uint8_t image_valid;          /* the camera gave a usable frame */
	struct percept_target home;   /* the span of every red blob */
	struct percept_target object; /* the span of every blue blob */
	struct percept_target guide;  /* the nearest (widest) orange blob */
	struct percept_target goal;   /* Home if in view, else that guide */
	struct percept_target robot;  /* the nearest (widest) green blob */
	uint8_t goal_is_home;
	uint8_t robot_seen;             /* any green blob */
	uint8_t robot_in_line_of_sight; /* a green blob over the goal, nearer */
	uint8_t robots_before_object;   /* green blobs over the object's span
					  (with los_margin_px), nearer */
	uint8_t robot_ahead;            /* one of them covers the image's
					  centre: driving into a robot */
	uint8_t object_reached;         /* touching, object centred and wide */
};

/*
 * Fill *pc from one tick's readings. ir values above HAL_IR_MAX are taken
 * as HAL_IR_MAX; a frame with width_px 0 or a non-finite or non-positive
 * field of view makes every camera target invisible. Never fails.
 */
void percept_update(struct percept *pc, const struct fw_params *p,
		    const uint16_t ir[HAL_IR_COUNT],
		    const int16_t sonar_cm[HAL_SONAR_COUNT],
		    const struct hal_camera_frame *frame, double now_s);

#endif /* FW_PERCEPTION_H */
