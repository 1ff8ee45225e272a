/* Rendering one frame of a sample (render.c), shared by the run loop (app.c), the step-through
 * (step.c) and the bench (bench.c). */
#ifndef BL_RENDER_H
#define BL_RENDER_H

#include "run.h"

double bl_now(void); /* seconds, monotonic */
/* The target the frame's method renders into (created on first use); NULL on failure. */
bl_target *bl_app_target(bl_app *app, int method);
/* Sets the state every pass starts from, with fbo bound. */
void bl_app_reset_state(GLuint fbo, int width, int height);
void bl_app_clear(const bl_app *app, GLuint fbo);
/* Clears and draws the frame's passes up to app->stop; with timing, wraps each in queries. */
bool bl_app_render(bl_app *app, bl_pass_timing *timing);
/* The same, with glFinish after every pass: each pass's wall time in pass_ms. */
bool bl_app_render_timed(bl_app *app, double pass_ms[BL_MAX_PASSES]);

#endif
