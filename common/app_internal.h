/* The run loop's state (app.c), which rendering (render.c), the step-through (step.c) and the bench
 * (bench.c) work on; samples never include this. app.c calls the other three, step.c and bench.c
 * call render.c, and nothing calls back. */
#ifndef BL_APP_INTERNAL_H
#define BL_APP_INTERNAL_H

#include "app.h"
#include "backend.h"
#include "cli.h"
#include "target.h"
#include "image.h"
#include "files.h"
#include "mesh.h"

typedef struct bl_pass_timing {
    GLuint time_query[BL_MAX_PASSES], samples_query[BL_MAX_PASSES];
    bl_geometry_count geometry[BL_MAX_PASSES]; /* what each pass submitted */
} bl_pass_timing;

typedef struct bl_app {
    const bl_sample *sample;
    bl_cli cli;
    const bl_backend *backend;
    bl_target targets[3]; /* by format: RGBA8, RGBA16F, RGBA32F, created when first used */
    bl_camera camera;
    bl_frame frame;
    int stop;             /* last pass to draw, as an index into the method's pass list; -1 all */
    int option;           /* the sample's option the window's + and - step (O picks it); -1 none */
    bl_animation *animation; /* --out x.gif: the frames so far, encoded */
    bool picked;             /* a Ctrl+click's pixel is marked, its history in pick_text (Esc clears) */
    double pick_at[2];       /* where, in window pixels */
    bl_text pick_text;
} bl_app;

/* The pass to stop after (-1: all of the method's n) once key is pressed: '1'-'9' that pass, '0'
 * all, ']' the next and '[' the previous, through "all" at either end; any other key none. */
int bl_pass_key(int stop, int n, int key);

/* --step DIR (step.c) and --bench (bench.c), called by the run loop; both return an exit status. */
/* --step DIR and --pixel (dir NULL: no files); hud, if not NULL, gets --pixel's history in short. */
int bl_step_write(bl_app *app, const char *dir, bl_text *hud);
/* The window's Ctrl+click: --pixel's history of output pixel x, y for the frame just drawn, printed
 * and, a line per pass that touched it, into hud (replaced). */
int bl_step_pixel(bl_app *app, int x, int y, bl_text *hud);
int bl_bench_run(bl_app *app);

#endif
