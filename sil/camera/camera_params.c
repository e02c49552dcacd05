/*
 * camera_params.c - the default line camera of a Khepera III (camera.h,
 * docs/camera.md).
 */
#include <math.h>

#include "camera/camera.h"
#include "camera_view.h"

#define CAMERA_HEIGHT_M 0.085 /* on top of the 0.07 m shell */
#define CAMERA_BAND_ROWS 8
#define CAMERA_BAND_DEG 8.0

struct camera_params camera_params_default(uint16_t width_px, double fov_rad,
					   double range_m)
{
	struct camera_params p;
	double band = CAMERA_BAND_DEG * CAMERA_PI / 180.0;

	p.width_px = width_px;
	p.fov_rad = fov_rad;
	p.range_m = range_m;
	p.height_m = CAMERA_HEIGHT_M;
	/*
	 * The band's top edge lies on the horizon: the top row then catches
	 * a shell out to about 9.8 m and the bottom row one 0.13 m away.
	 */
	p.pitch_rad = band / 2.0;
	p.band_rad = band;
	p.band_rows = CAMERA_BAND_ROWS;
	return p;
}
