/*
 * animation.c - run.gif with giflib (animation.h).
 */
#include "animation.h"

#include <errno.h>
#include <gif_lib.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "errmsg.h"
#include "render.h"

#define FRAME_DELAY_CS 10 /* hundredths of a second per frame */
#define LUT_BITS 5        /* per channel, for the nearest palette colour */

/* The snapshot colours (render.c, report.h), kept exact. */
static const struct rgb exact[] = {
	{ 255, 255, 255 }, { 220, 220, 220 }, { 80, 80, 80 },   { 220, 30, 30 },
	{ 30, 80, 220 },   { 40, 170, 60 },   { 255, 150, 20 }, { 170, 90, 0 },
	{ 20, 20, 20 },    { 0, 0, 120 },     { 0, 0, 0 },
};

#define EXACT_COUNT (sizeof(exact) / sizeof(exact[0]))

struct report_animation {
	struct report_file file;
	GifFileType *gif;
	int width, height;
	size_t frames;
	GifColorType palette[256];
	uint8_t *lut; /* nearest palette entry per 5-bit colour */
	GifPixelType *line;
};

static void make_palette(GifColorType *p)
{
	int i = 0, r, g, b, k;

	for (k = 0; k < (int)EXACT_COUNT; k++, i++) {
		p[i].Red = exact[k].r;
		p[i].Green = exact[k].g;
		p[i].Blue = exact[k].b;
	}
	for (r = 0; r < 6; r++)
		for (g = 0; g < 6; g++)
			for (b = 0; b < 6; b++, i++) {
				p[i].Red = (GifByteType)(r * 51);
				p[i].Green = (GifByteType)(g * 51);
				p[i].Blue = (GifByteType)(b * 51);
			}
	/* The rest: greys between the cube's, for text edges. */
	for (k = 0; i < 256; k++, i++) {
		int v = 8 + k * 8;
		GifByteType grey = (GifByteType)(v > 255 ? 255 : v);

		p[i].Red = p[i].Green = p[i].Blue = grey;
	}
}

static int nearest(const GifColorType *p, int r, int g, int b)
{
	long best = -1;
	int i, at = 0;

	for (i = 0; i < 256; i++) {
		long dr = r - p[i].Red, dg = g - p[i].Green, db = b - p[i].Blue;
		long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;

		if (best < 0 || d < best) {
			best = d;
			at = i;
		}
	}
	return at;
}

/* The centre of 5-bit level k on the 8-bit scale. */
static int level(int k)
{
	return (k << (8 - LUT_BITS)) + (1 << (7 - LUT_BITS));
}

static int make_lut(struct report_animation *a)
{
	int n = 1 << LUT_BITS, r, g, b;

	a->lut = malloc((size_t)n * (size_t)n * (size_t)n);
	if (!a->lut)
		return -1;
	for (r = 0; r < n; r++)
		for (g = 0; g < n; g++)
			for (b = 0; b < n; b++)
				a->lut[(r * n + g) * n + b] =
					(uint8_t)nearest(a->palette, level(r),
							 level(g), level(b));
	return 0;
}

static int palette_index(const struct report_animation *a, const uint8_t *px)
{
	size_t k;

	for (k = 0; k < EXACT_COUNT; k++)
		if (px[0] == exact[k].r && px[1] == exact[k].g &&
		    px[2] == exact[k].b)
			return (int)k;
	return a->lut[((px[0] >> (8 - LUT_BITS)) << (2 * LUT_BITS)) |
		      ((px[1] >> (8 - LUT_BITS)) << LUT_BITS) |
		      (px[2] >> (8 - LUT_BITS))];
}

static int put_bytes(GifFileType *gif, const GifByteType *buf, int n)
{
	FILE *fp = gif->UserData;

	return (int)fwrite(buf, 1, (size_t)n, fp);
}

struct report_animation *report_animation_open(const char *dir, char *err,
					       size_t len)
{
	struct report_animation *a;

	a = calloc(1, sizeof(*a));
	if (!a) {
		report_errf(err, len, "run.gif: out of memory");
		return NULL;
	}
	make_palette(a->palette);
	if (make_lut(a) != 0) {
		free(a);
		report_errf(err, len, "run.gif: out of memory");
		return NULL;
	}
	if (report_file_open(&a->file, dir, "run.gif", err, len) != 0) {
		free(a->lut);
		free(a);
		return NULL;
	}
	return a;
}

static int fail_gif(struct report_animation *a, int code, char *err, size_t len)
{
	report_errf(err, len, "%s: giflib: %s", a->file.path,
		    GifErrorString(code));
	return -1;
}

/* Screen, palette and the loop, once the first frame gives the size. */
static int start_gif(struct report_animation *a, char *err, size_t len)
{
	static const GifByteType loop[3] = { 1, 0, 0 }; /* forever */
	ColorMapObject *map;
	int code = 0;

	a->gif = EGifOpen(a->file.fp, put_bytes, &code);
	if (!a->gif)
		return fail_gif(a, code, err, len);
	EGifSetGifVersion(a->gif, true);
	map = GifMakeMapObject(256, a->palette);
	if (!map) {
		report_errf(err, len, "run.gif: out of memory");
		return -1;
	}
	if (EGifPutScreenDesc(a->gif, a->width, a->height, 8, 0, map) ==
		    GIF_ERROR ||
	    EGifPutExtensionLeader(a->gif, APPLICATION_EXT_FUNC_CODE) ==
		    GIF_ERROR ||
	    EGifPutExtensionBlock(a->gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
	    EGifPutExtensionBlock(a->gif, 3, loop) == GIF_ERROR ||
	    EGifPutExtensionTrailer(a->gif) == GIF_ERROR) {
		GifFreeMapObject(map);
		return fail_gif(a, a->gif->Error, err, len);
	}
	GifFreeMapObject(map);
	a->line = malloc((size_t)a->width);
	if (!a->line) {
		report_errf(err, len, "run.gif: out of memory");
		return -1;
	}
	return 0;
}

static int put_frame(struct report_animation *a, const struct raster *r,
		     char *err, size_t len)
{
	GraphicsControlBlock gcb = { DISPOSAL_UNSPECIFIED, false,
				     FRAME_DELAY_CS, NO_TRANSPARENT_COLOR };
	GifByteType ext[4];
	int i, j;

	EGifGCBToExtension(&gcb, ext);
	if (EGifPutExtension(a->gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) ==
		    GIF_ERROR ||
	    EGifPutImageDesc(a->gif, 0, 0, a->width, a->height, false, NULL) ==
		    GIF_ERROR)
		return fail_gif(a, a->gif->Error, err, len);
	for (j = 0; j < a->height; j++) {
		const uint8_t *row = r->pixels +
				     (size_t)j * (size_t)a->width * 3;

		for (i = 0; i < a->width; i++)
			a->line[i] =
				(GifPixelType)palette_index(a, row + 3 * i);
		if (EGifPutLine(a->gif, a->line, a->width) == GIF_ERROR)
			return fail_gif(a, a->gif->Error, err, len);
	}
	return 0;
}

int report_animation_add(struct report_animation *a, const struct scene *scene,
			 char *err, size_t len)
{
	struct raster r;
	int ret;

	if (!a || !scene || (scene->box_count && !scene->boxes) ||
	    (scene->robot_count && !scene->robots)) {
		report_errf(err, len, "run.gif: missing input");
		return -1;
	}
	if (render_begin(&r, scene) != 0) {
		report_errf(err, len, "run.gif: %s",
			    errno == EINVAL ? "arena size not positive" :
					      strerror(errno));
		return -1;
	}
	render_bodies(&r, scene);
	if (render_end(&r, scene, false) != 0) {
		raster_free(&r);
		report_errf(err, len, "run.gif: %s", strerror(errno));
		return -1;
	}
	if (a->frames == 0) {
		a->width = r.width;
		a->height = r.height;
		ret = start_gif(a, err, len);
	} else if (r.width != a->width || r.height != a->height) {
		report_errf(err, len, "run.gif: frame %zu is %dx%d, not %dx%d",
			    a->frames, r.width, r.height, a->width, a->height);
		ret = -1;
	} else {
		ret = 0;
	}
	if (ret == 0)
		ret = put_frame(a, &r, err, len);
	if (ret == 0)
		a->frames++;
	raster_free(&r);
	return ret;
}

static void free_animation(struct report_animation *a)
{
	free(a->line);
	free(a->lut);
	free(a);
}

int report_animation_commit(struct report_animation *a, char *err, size_t len)
{
	int code = 0, ret;

	if (!a)
		return 0;
	if (a->frames == 0) {
		report_file_discard(&a->file);
		free_animation(a);
		return 0;
	}
	/* EGifCloseFile writes the trailer and frees the GifFileType; the
	 * FILE stays ours (giflib was given no file descriptor). */
	if (EGifCloseFile(a->gif, &code) == GIF_ERROR) {
		a->gif = NULL;
		report_file_discard(&a->file);
		report_errf(err, len, "%s: giflib: %s", a->file.path,
			    GifErrorString(code));
		free_animation(a);
		return -1;
	}
	a->gif = NULL;
	ret = report_file_commit(&a->file, err, len);
	free_animation(a);
	return ret;
}

void report_animation_discard(struct report_animation *a)
{
	int code;

	if (!a)
		return;
	if (a->gif)
		EGifCloseFile(a->gif, &code);
	report_file_discard(&a->file);
	free_animation(a);
}
