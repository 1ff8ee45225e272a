/* Rendering one frame of a sample (render.c), shared by the run loop (app.c), the step-through
 * (step.c) and the bench (bench.c). */
#ifndef BL_RENDER_H
#define BL_RENDER_H

#include "run.h"

double bl_now(void); /* seconds, monotonic */
/* The target the frame's method renders into (created on first use); NULL on failure. */
bl_target *bl_render_target(bl_app *app, int method);
/* Every method's target freed, to be made again at the next frame (a new size or sample count). */
void bl_render_drop_targets(bl_app *app);
/* Sets the state every pass starts from, with fbo bound. */
void bl_render_reset_state(GLuint fbo, int width, int height);
void bl_render_clear(const bl_app *app, GLuint fbo);
/* The one loop over a frame's passes (the run loop, the step-through and the bench all render
 * through it): the target cleared, then each pass from the state bl_render_reset_state sets, drawn by
 * the sample; before (ahead of the reset) and after (once drawn, with its blend when captured) are
 * the caller's, either may be NULL; a multisampled target is resolved before the first
 * output-space pass (bl_pass_output_space) and at the end. */
typedef enum { BL_CAPTURE_NONE, BL_CAPTURE_LAST, BL_CAPTURE_ALL } bl_capture;
typedef struct bl_pass_loop {
    bl_target *target; /* NULL: the method's */
    bool limited;      /* only the first count of the method's passes; else up to app->stop */
    int count;
    bl_pass_timing *timing; /* queries around each pass, or NULL */
    double *pass_ms;        /* each pass's wall time (glFinish after each), or NULL */
    bl_capture capture;     /* which passes' blend state is recorded */
    void (*before)(void *ctx, int index, int pass);
    bool (*after)(void *ctx, int index, int pass, const bl_blend_state *blend, int blend_states);
    void *ctx;
} bl_pass_loop;
bool bl_render_passes(bl_app *app, const bl_pass_loop *loop);
/* True for a pass drawn at the output's size after a resize (the sample's bench.output_space). */
bool bl_pass_output_space(const bl_app *app, int pass);
/* Clears and draws the frame's passes up to app->stop; with timing, wraps each in queries. */
bool bl_render_frame(bl_app *app, bl_pass_timing *timing);
/* The same, with glFinish after every pass: each pass's wall time in pass_ms. With --supersample N
 * both render N x N jittered frames into app->average (timing and pass_ms: the last one's). */
bool bl_render_frame_timed(bl_app *app, double pass_ms[BL_MAX_PASSES]);
/* The frame at grid x grid samples a pixel (the truth, for the reference method), into
 * app->average, each sample reading textures at 1 / footprint of a pixel (grid: its own; 1: the
 * pixel's); progress as render.c says, or NULL. */
bool bl_render_truth(bl_app *app, int grid, int footprint, bool (*progress)(void *ctx, int done, int total), void *ctx);
/* What a --supersample N frame's samples read textures and choose levels of detail for: N, or 1
 * with --texture-footprint pixel (bl_accumulator's footprint). */
int bl_footprint(const bl_cli *c);
/* Jittered frames of the frame's method added up, one a call (the point a's count of them so far):
 * begun for grid x grid frames, each reading textures at 1 / footprint of a pixel (bl_footprint);
 * the average of those added so far. */
bool bl_accumulate_begin(bl_app *app, bl_accumulator *a, int grid, int footprint);
bool bl_accumulate_add(bl_app *app, bl_accumulator *a, bl_pass_timing *timing, double *pass_ms);
void bl_accumulate_average(bl_app *app, bl_accumulator *a);
void bl_accumulator_free(bl_accumulator *a);
/* The target that holds the last frame rendered: the method's, or the supersampled average. */
bl_target *bl_render_result(bl_app *app);
/* Point index of the supersampled frame's positions inside a pixel, each coordinate in [0, 1). */
void bl_sample_position(int index, float out[2]);

#endif
