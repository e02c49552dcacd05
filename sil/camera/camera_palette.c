/*
 * camera_palette.c - the flat colours the cameras render (camera.h).
 *
 * Pure hues in the middle of the segmentation's bands (hal/blob.h: red
 * < 15 or >= 330 deg, orange 15..45, green 75..165, blue 190..260, with
 * saturation and value well above 90 and 60 of 255); greys have none.
 */
#include <string.h>

#include "camera/camera.h"

static const uint8_t palette[][3] = {
	[SCENE_GREY] = { 140, 140, 140 }, /* walls, blocks */
	[SCENE_RED] = { 255, 0, 0 },      /* Home: hue 0 */
	[SCENE_BLUE] = { 0, 64, 255 },    /* the object: hue 225 */
	[SCENE_GREEN] = { 0, 200, 0 },    /* a robot: hue 120 */
	[SCENE_ORANGE] = { 255, 128, 0 }, /* a guide: hue 30 */
};

/* Floor and sky alike: dark and unsaturated (docs/camera.md, "Floor"). */
static const uint8_t background[3] = { 48, 48, 48 };

void camera_colour_rgb(enum scene_colour colour, uint8_t rgb[3])
{
	if ((unsigned)colour < sizeof(palette) / sizeof(palette[0]))
		memcpy(rgb, palette[colour], 3);
	else
		memcpy(rgb, background, 3);
}

void camera_background_rgb(uint8_t rgb[3])
{
	memcpy(rgb, background, 3);
}
