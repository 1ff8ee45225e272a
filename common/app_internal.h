/* What the run loop's parts (app.c, step.c, bench.c) share; samples never include this. */
#ifndef BL_APP_INTERNAL_H
#define BL_APP_INTERNAL_H

#include "app.h"
#include "backend.h"
#include "cli.h"
#include "target.h"
#include "image.h"

typedef struct bl_pass_timing {
    GLuint time_query[BL_MAX_PASSES], samples_query[BL_MAX_PASSES];
} bl_pass_timing;

typedef struct bl_app {
    const bl_sample *sample;
    bl_cli cli;
    const bl_backend *backend;
    bl_target targets[3]; /* by format: RGBA8, RGBA16F, RGBA32F, created when first used */
    bl_camera camera;
    bl_frame frame;
    int stop;             /* last pass to draw, as an index into the method's pass list; -1 all */
    bl_animation *animation; /* --out x.gif: the frames so far, encoded */
} bl_app;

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

/* The pass to stop after (-1: all of the method's n) once key is pressed: '1'-'9' that pass, '0'
 * all, ']' the next and '[' the previous, through "all" at either end; any other key none. */
int bl_pass_key(int stop, int n, int key);

/* --step DIR (step.c) and --bench (bench.c); both return an exit status. */
int bl_step_write(bl_app *app, const char *dir);
int bl_bench_run(bl_app *app);

#endif
