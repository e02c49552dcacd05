/*
 * kb_v4l2.c - V4L2 memory-mapped capture of the robot's USB camera, one
 * band of each frame reduced to an RGB line.
 */
#define _POSIX_C_SOURCE 200112L

#include "kb_v4l2.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/time.h>
#include <unistd.h>

#include <linux/videodev2.h>

#include "kb_line.h"

#define KB_V4L2_BUFFERS 4

struct kb_v4l2_buffer {
	void *start;
	size_t length;
};

struct kb_v4l2 {
	int fd;
	int streaming;
	unsigned buffer_count;
	struct kb_v4l2_buffer buffers[KB_V4L2_BUFFERS];
	struct kb_frame frame; /* geometry; data points into a buffer */
	uint32_t first_row, rows;
	uint8_t *line; /* last good line, 3 * width bytes */
};

struct kb_v4l2_config kb_v4l2_config_default(void)
{
	struct kb_v4l2_config c;

	c.device = "/dev/video0";
	c.width_px = 160;
	c.height_px = 120;
	c.band_rows = 8;
	c.band_centre_row = -1;
	c.fov_rad = 1.0471976f; /* 60 degrees */
	return c;
}

/* ioctl, retried when a signal interrupts it */
static int xioctl(int fd, unsigned long req, void *arg)
{
	int rc;

	do
		rc = ioctl(fd, req, arg);
	while (rc < 0 && errno == EINTR);
	return rc;
}

void kb_v4l2_close(struct kb_v4l2 *cam)
{
	enum v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
	unsigned i;

	if (!cam)
		return;
	if (cam->streaming)
		xioctl(cam->fd, VIDIOC_STREAMOFF, &type);
	for (i = 0; i < cam->buffer_count; i++)
		munmap(cam->buffers[i].start, cam->buffers[i].length);
	if (cam->fd >= 0)
		close(cam->fd);
	free(cam->line);
	free(cam);
}

static int set_format(struct kb_v4l2 *cam, const struct kb_v4l2_config *cfg,
		      char *err, size_t len)
{
	static const uint32_t wanted[2] = { V4L2_PIX_FMT_YUYV,
					    V4L2_PIX_FMT_RGB24 };
	struct v4l2_format fmt;
	uint32_t bpp;
	unsigned i;

	for (i = 0; i < 2; i++) {
		memset(&fmt, 0, sizeof(fmt));
		fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
		fmt.fmt.pix.width = cfg->width_px;
		fmt.fmt.pix.height = cfg->height_px;
		fmt.fmt.pix.pixelformat = wanted[i];
		fmt.fmt.pix.field = V4L2_FIELD_ANY;
		if (xioctl(cam->fd, VIDIOC_S_FMT, &fmt) == 0 &&
		    fmt.fmt.pix.pixelformat == wanted[i])
			break;
	}
	if (i == 2) {
		snprintf(err, len, "%s: camera gives neither YUYV nor RGB24",
			 cfg->device);
		return -1;
	}
	cam->frame.format = i == 0 ? KB_PIXEL_YUYV : KB_PIXEL_RGB24;
	bpp = i == 0 ? 2 : 3;
	cam->frame.width_px = fmt.fmt.pix.width;
	cam->frame.height_px = fmt.fmt.pix.height;
	/* some old drivers leave bytesperline 0 */
	cam->frame.stride = fmt.fmt.pix.bytesperline ?
				    fmt.fmt.pix.bytesperline :
				    bpp * fmt.fmt.pix.width;
	if (cam->frame.width_px == 0 || cam->frame.height_px == 0 ||
	    cam->frame.width_px > KB_V4L2_MAX_WIDTH ||
	    (cam->frame.format == KB_PIXEL_YUYV && (cam->frame.width_px & 1))) {
		snprintf(err, len, "%s: unusable frame size %ux%u", cfg->device,
			 (unsigned)cam->frame.width_px,
			 (unsigned)cam->frame.height_px);
		return -1;
	}
	return 0;
}

static int choose_band(struct kb_v4l2 *cam, const struct kb_v4l2_config *cfg,
		       char *err, size_t len)
{
	uint32_t h = cam->frame.height_px;
	uint32_t rows = cfg->band_rows;
	int64_t centre = cfg->band_centre_row < 0 ? (int64_t)h / 2 :
						    cfg->band_centre_row;
	int64_t first;

	if (rows == 0 || rows > h || centre >= (int64_t)h) {
		snprintf(err, len,
			 "%s: a band of %u rows at row %ld does "
			 "not fit a %u-row frame",
			 cfg->device, (unsigned)rows, (long)centre,
			 (unsigned)h);
		return -1;
	}
	first = centre - (int64_t)rows / 2;
	if (first < 0)
		first = 0;
	if (first + rows > h)
		first = h - rows;
	cam->first_row = (uint32_t)first;
	cam->rows = rows;
	return 0;
}

static int map_buffers(struct kb_v4l2 *cam, const char *device, char *err,
		       size_t len)
{
	struct v4l2_requestbuffers req;
	struct v4l2_buffer buf;
	enum v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
	unsigned i;

	memset(&req, 0, sizeof(req));
	req.count = KB_V4L2_BUFFERS;
	req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
	req.memory = V4L2_MEMORY_MMAP;
	if (xioctl(cam->fd, VIDIOC_REQBUFS, &req) < 0 || req.count < 2) {
		snprintf(err, len, "%s: no memory-mapped streaming", device);
		return -1;
	}
	if (req.count > KB_V4L2_BUFFERS)
		req.count = KB_V4L2_BUFFERS;

	for (i = 0; i < req.count; i++) {
		memset(&buf, 0, sizeof(buf));
		buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
		buf.memory = V4L2_MEMORY_MMAP;
		buf.index = i;
		if (xioctl(cam->fd, VIDIOC_QUERYBUF, &buf) < 0)
			goto fail;
		cam->buffers[i].length = buf.length;
		cam->buffers[i].start = mmap(NULL, buf.length,
					     PROT_READ | PROT_WRITE, MAP_SHARED,
					     cam->fd, (off_t)buf.m.offset);
		if (cam->buffers[i].start == MAP_FAILED)
			goto fail;
		cam->buffer_count = i + 1;
		if (xioctl(cam->fd, VIDIOC_QBUF, &buf) < 0)
			goto fail;
	}
	if (xioctl(cam->fd, VIDIOC_STREAMON, &type) < 0)
		goto fail;
	cam->streaming = 1;
	return 0;
fail:
	snprintf(err, len, "%s: cannot map capture buffers: %s", device,
		 strerror(errno));
	return -1;
}

/* Give buffer index back to the driver. */
static int requeue(struct kb_v4l2 *cam, uint32_t index)
{
	struct v4l2_buffer buf;

	memset(&buf, 0, sizeof(buf));
	buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
	buf.memory = V4L2_MEMORY_MMAP;
	buf.index = index;
	return xioctl(cam->fd, VIDIOC_QBUF, &buf);
}

static int grab(void *ctx, uint8_t *rgb)
{
	struct kb_v4l2 *cam = ctx;
	struct v4l2_buffer buf;
	int have = 0, rc = 0;
	uint32_t newest = 0;
	size_t line_len;

	if (!cam || !rgb)
		return -1;
	/* drain what is ready, keep only the newest */
	for (;;) {
		memset(&buf, 0, sizeof(buf));
		buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
		buf.memory = V4L2_MEMORY_MMAP;
		if (xioctl(cam->fd, VIDIOC_DQBUF, &buf) < 0) {
			if (errno != EAGAIN)
				rc = -1;
			break;
		}
		if (buf.index >= cam->buffer_count) {
			rc = -1;
			break;
		}
		if (have && requeue(cam, newest) < 0)
			rc = -1;
		newest = buf.index;
		have = 1;
	}
	if (!have)
		return rc;

	line_len = 3 * (size_t)cam->frame.width_px;
	cam->frame.data = cam->buffers[newest].start;
	if (cam->buffers[newest].length <
		    (size_t)cam->frame.stride * cam->frame.height_px ||
	    kb_band_to_line(&cam->frame, cam->first_row, cam->rows, cam->line,
			    line_len) < 0)
		rc = -1;
	cam->frame.data = NULL;
	if (requeue(cam, newest) < 0)
		rc = -1;
	if (rc < 0)
		return -1;
	memcpy(rgb, cam->line, line_len);
	return 1;
}

struct kb_v4l2 *kb_v4l2_open(const struct kb_v4l2_config *cfg,
			     struct kb_line_camera *cam, char *err, size_t len)
{
	struct kb_v4l2 *c;
	struct v4l2_capability cap;

	if (!cfg || !cfg->device || !cam) {
		snprintf(err, len, "kb_v4l2_open: missing argument");
		return NULL;
	}
	c = calloc(1, sizeof(*c));
	if (!c) {
		snprintf(err, len, "out of memory");
		return NULL;
	}
	c->fd = open(cfg->device, O_RDWR | O_NONBLOCK);
	if (c->fd < 0) {
		snprintf(err, len, "%s: %s", cfg->device, strerror(errno));
		goto fail;
	}
	if (xioctl(c->fd, VIDIOC_QUERYCAP, &cap) < 0 ||
	    !(cap.capabilities & V4L2_CAP_VIDEO_CAPTURE) ||
	    !(cap.capabilities & V4L2_CAP_STREAMING)) {
		snprintf(err, len, "%s: not a streaming capture device",
			 cfg->device);
		goto fail;
	}
	if (set_format(c, cfg, err, len) < 0 ||
	    choose_band(c, cfg, err, len) < 0)
		goto fail;
	c->line = malloc(3 * (size_t)c->frame.width_px);
	if (!c->line) {
		snprintf(err, len, "out of memory");
		goto fail;
	}
	if (map_buffers(c, cfg->device, err, len) < 0)
		goto fail;

	cam->ctx = c;
	cam->width_px = (uint16_t)c->frame.width_px;
	cam->fov_rad = cfg->fov_rad;
	cam->grab = grab;
	return c;
fail:
	kb_v4l2_close(c);
	return NULL;
}
