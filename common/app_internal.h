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
    bl_text pick_text;
    bl_text pick_full;       /* the whole history, as printed (the web page shows it) */
    int pick_pixel[2];       /* the marked pixel, in output pixels */
    bool show_term;          /* T: the pass shown alone (its term), not the total so far */
    bl_target term_targets[2]; /* for it: the frame before the pass, the pass alone */
    bool capture_blend;      /* record the blend of the last pass drawn (in a window: HUD, page) */
    bl_blend_state shown_blend;
    int shown_blend_states;  /* 0: the pass drew nothing; more than 1: mixed */
    const char *step_staging; /* --step DIR's files are written here, beside DIR, until the run's end */
} bl_app;

/* The pass to stop after (-1: all of the method's n) once key is pressed: '1'-'9' that pass, '0'
 * all, ']' the next and '[' the previous, through "all" at either end; any other key none. */
int bl_pass_key(int stop, int n, int key);

/* --step DIR (step.c) and --bench (bench.c), called by the run loop; both return an exit status. */
/* --step DIR and --pixel (dir NULL: no files); hud, if not NULL, gets --pixel's history in short, full
 * (if not NULL) every line of it as printed. */
int bl_step_write(bl_app *app, const char *dir, bl_text *hud, bl_text *full);
/* The window's Ctrl+click: --pixel's history of output pixel x, y for the frame just drawn, printed
 * and, a line per pass that touched it, into hud (replaced). */
int bl_step_pixel(bl_app *app, int x, int y, bl_text *hud, bl_text *full);
int bl_bench_run(bl_app *app);
/* The term of the pass the window stops at, drawn alone over black on the frame before it (--step's
 * term image), in a target of its own: NULL if it cannot be made. */
const bl_target *bl_step_term(bl_app *app);
void bl_step_term_free(bl_app *app);
/* The blend written out as the contact sheet shows it: "add\nterm * one\n+ total * one". */
const char *bl_step_operation_text(const bl_blend_state *b, char *buf, size_t size);
/* The page's option field: "--name value", parsed and checked as on the command line, then the
 * sample made again; a bad value is said in one line and changes nothing. False: the sample could
 * not be made again at all. */
bool bl_app_set_option(bl_app *app, const char *text);

#ifdef __EMSCRIPTEN__
/* web.c: the page's side of a run. */
void bl_web_started(bl_app *app);
void bl_web_finished(int status);
#endif

#endif
