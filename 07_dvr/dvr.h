/* Dynamic video resize: render into a smaller viewport, round(F W) x round(F H), and scale that
 * region back up to the whole output with a filter, to control the pixel fill load; every channel
 * that draws into the view shares the resized viewport. The automatic factor is a controller in
 * the manner of Performer's: from the measured frame time it computes the load, keeps a hysteresis
 * band, limits the change per frame, quantises the factor and respects a minimum. */
#ifndef DVR_H
#define DVR_H

#include <stdbool.h>
#include <stddef.h>
#include "gl.h"

/* --- pure C --- */
/* The resized viewport: round(F W) x round(F H), at least 1 x 1. */
void dvr_viewport(float factor, int width, int height, int *out_width, int *out_height);

/* The pixel of the resized region (0, 0, w, h) that output pixel x, y is scaled up from: the texel
 * its centre falls in (the bilinear filter's heaviest). Both from the top left of the whole output. */
void dvr_source_pixel(int w, int h, int out_width, int out_height, int x, int y, int *source_x, int *source_y);

typedef struct dvr_controller {
    float target_ms;  /* the frame time to hold */
    float minimum;    /* the smallest factor, in (0, 1] */
    float low, high;  /* hysteresis band on the load (frame / target): no change inside it */
    float max_change; /* the most F moves in one frame */
    float quantum;    /* F is a multiple of this */
    float smoothing;  /* 0: use each frame's load as it is; towards 1: average over more frames */
    float load;       /* the filtered load */
    float factor;     /* the current F */
} dvr_controller;

/* The defaults: band [0.85, 1.0], 0.1 a frame at most, steps of 1/64, smoothing 0.3. False (with a
 * one-line reason) for target <= 0 or not finite, or a minimum outside (0, 1]. */
bool dvr_controller_init(dvr_controller *c, float target_ms, float minimum, char *err, size_t errlen);
/* One frame: the time the last frame took at the current F; returns the F for the next frame.
 * The fill cost goes with F^2, so the factor that would meet the target is F / sqrt(load). */
float dvr_controller_update(dvr_controller *c, float frame_ms);

/* --- GL --- */
typedef enum { DVR_BILINEAR, DVR_BICUBIC } dvr_filter;

/* dvr.glsl's modes, a program each. */
/* The programs of dvr.glsl, one a mode (it reads MODE == MODE_BICUBIC). */
#define DVR_MODE_LIST(X) X(BILINEAR) X(BICUBIC) X(FLAT) X(LOAD)
#define DVR_MODE(name) DVR_MODE_##name,
enum { DVR_MODE_LIST(DVR_MODE) DVR_MODE_COUNT };
typedef struct dvr {
    GLuint program[DVR_MODE_COUNT]; /* bilinear upscale, bicubic upscale, flat colour, textured load */
    GLuint white;                   /* the load passes' texture */
    GLuint copy_fbo, copy_texture;
    int copy_width, copy_height;
    GLuint vao, vbo; /* scratch vertices for the cursor and the full-screen passes */
} dvr;

bool dvr_init(dvr *d);
void dvr_cleanup(dvr *d);
/* The upscale pass: copies the region (0, 0, w, h) of source into a texture of its size, then
 * scales it over the whole of target (out_width x out_height): bilinear with a scaling blit,
 * bicubic in a shader. The texture clamps at its edge, so nothing outside the region leaks in.
 * At F = 1 there is nothing to do. */
void dvr_upscale(dvr *d, GLuint source_fbo, GLuint target_fbo, int w, int h, int out_width, int out_height,
                 dvr_filter filter);
/* A software cursor: an arrow with its tip at (x, y) pixels from the top left of a viewport of
 * vw x vh, scale times its 20-pixel size. */
void dvr_draw_cursor(dvr *d, int vw, int vh, float x, float y, float scale);
/* Extra fill load: n full-viewport quads that multiply the frame by 1 (it costs, it changes nothing). */
void dvr_draw_load(dvr *d, int n);

#endif
