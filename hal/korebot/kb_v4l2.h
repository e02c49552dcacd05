/*
 * kb_v4l2.h - the robot's USB camera through V4L2 (/dev/video0) as a line
 * source: a horizontal band of each frame becomes one RGB line (kb_line.h).
 *
 * Memory-mapped streaming, non-blocking: a grab takes the newest frame the
 * driver has finished, if any. Frames must come as YUYV or RGB24 (cameras
 * that only give MJPEG are not supported). C99.
 */
#ifndef KB_V4L2_H
#define KB_V4L2_H

#include <stddef.h>
#include <stdint.h>

#include "kb_camera.h"

#define KB_V4L2_MAX_WIDTH 1280

struct kb_v4l2_config {
	const char *device; /* e.g. "/dev/video0" */
	uint32_t width_px;  /* requested size; the driver may change it */
	uint32_t height_px;
	uint32_t band_rows;      /* rows averaged into the line, >= 1 */
	int32_t band_centre_row; /* centre of the band; < 0: the middle row */
	float fov_rad;           /* the lens's horizontal field of view */
};

/* 160 x 120 (the KoreBot's USB 1.1 bandwidth), a band of 8 rows at the
 * middle, 60 degrees field of view: measure yours (docs/korebot.md). */
struct kb_v4l2_config kb_v4l2_config_default(void);

struct kb_v4l2;

/*
 * Open and start the camera of cfg, and describe it in *cam (whose ctx is
 * the returned handle). Returns NULL with a message in err (len bytes) on
 * failure. The caller owns the handle: kb_v4l2_close() it.
 */
struct kb_v4l2 *kb_v4l2_open(const struct kb_v4l2_config *cfg,
			     struct kb_line_camera *cam, char *err, size_t len);

/* Stop streaming, unmap and close; NULL is a no-op. */
void kb_v4l2_close(struct kb_v4l2 *cam);

#endif /* KB_V4L2_H */
