/* The run's one state (bl_app, owned by app.c) and what the parts of the run loop share: rendering
 * (render.c), the step-through (step.c), the bench (bench.c), the controls (controls.c: the
 * window's keys, the page's requests, option changes), the outputs (outputs.c) and the HUD's text
 * (overlay.c). Samples never include this (they have sample.h); the page's interface (web.c) sees
 * the run through controls.h only. app.c calls the others; step.c and bench.c call render.c;
 * nothing calls back into app.c. */
#ifndef BL_RUN_H
#define BL_RUN_H

#include "sample.h"
#include "backend.h"
#include "controls.h"
#include "cli.h"
#include "target.h"
#include "image.h"
#include "image_out.h"
#include "files.h"
#include "mesh.h"

/* Jittered frames added up (render.c): a sum and, when asked, their average. */
typedef struct bl_accumulator {
    bl_target sum, average;
    int done, total; /* frames added so far, of how many */
    int footprint;   /* each sample reads textures at 1 / footprint of a pixel (grid, as begun; 1: the pixel's) */
} bl_accumulator;

/* The difference view (truth_view.c): the truth at the view, time and options the frame has,
 * accumulated a few frames a display frame, and |frame - truth| shown, scaled. */
typedef struct bl_truth_view {
    bool on;
    bl_accumulator truth;
    unsigned key;    /* what the truth was rendered for: view, time, options, size */
    bl_target shown; /* the difference, as shown */
    GLuint program, vao;
    double psnr;       /* once the truth is whole; NAN before */
    unsigned psnr_key; /* the frame it was computed for: method, pass, samples */
    double started;    /* when this truth began */
    char status[200];  /* "computing the truth: 5 of 16, 0.4 s so far" or its PSNR */
} bl_truth_view;

typedef struct bl_pass_timing {
    GLuint time_query[BL_MAX_PASSES], samples_query[BL_MAX_PASSES];
    bl_geometry_count geometry[BL_MAX_PASSES]; /* what each pass submitted */
} bl_pass_timing;

/* The frame loop's clock and switches: one frame a call of app.c's frame_once, so that a browser
 * can call it from its own loop as well as the native while loop. */
typedef struct bl_frame_loop {
    bool paused, hud;
    bool screenshot_due; /* F12: the frame is written once it is rendered */
    int frames, index, status;
    double step, start, paused_at, paused_total, last, frame_ms;
    double frame_began; /* the last frame's start (the browser's frame time: one start to the next) */
} bl_frame_loop;

/* What the page (or any panel) asked for since the last frame: applied with the keys. */
typedef struct bl_requests {
    int method;       /* 1 + the method picked (0: none) */
    int stop;         /* 2 + the pass to stop after (1: all passes; 0: none) */
    char option[160]; /* "--name value" ("" none) */
    int keys[8];      /* keys as the window's, pressed in a panel (' ' pause, 'T' term) */
    int key_count;
    int samples;       /* --samples for the next frame (0: as it is) */
    char command[600]; /* a page's live link: the run set as this command line would start it */
    char blend[200];   /* "PASS=EQUATION:SRC:DST" a pass's blend tried, "PASS=" its own again */
    bool has_time;     /* the clock set to time and held there (the page's time slider) */
    double time;
} bl_requests;

typedef struct bl_app {
    const bl_sample *sample;
    bl_cli cli;
    const bl_backend *backend;
    bl_target targets[3]; /* by format: RGBA8, RGBA16F, RGBA32F, created when first used */
    /* --supersample N: the jittered frames' sum and their average, the frame everything reads;
     * accumulated says whether the last frame rendered went there. */
    bl_accumulator supersampled;
    bool accumulated;
    GLuint accumulate_program, accumulate_vao;
    bl_truth_view truth_view; /* the window's and the page's difference from the truth (D) */
    bl_camera camera;
    bl_frame frame;
    int stop;                /* last pass to draw, as an index into the method's pass list; -1 all */
    int option;              /* the sample's option the window's + and - step (O picks it); -1 none */
    bl_animation *animation; /* --out x.gif: the frames so far, encoded */
    bool picked;             /* a Ctrl+click's pixel is marked, its history in pick_text (Esc clears) */
    bl_text pick_text;
    bl_text pick_full;             /* the whole history, as printed */
    bl_text pick_cells;            /* the same as a table's cells (step.c: tabs between them), for page and panel */
    int pick_pixel[2];             /* the marked pixel, in output pixels */
    bool pick_asked;               /* pick_pixel asked for (--pixel, a live link's): marked at the next frame */
    unsigned pick_shown;           /* what the frame showed when its history was made (method, pass, blends) */
    bool show_term;                /* T: the pass shown alone (its term), not the total so far */
    bl_target term_targets[3];     /* for it: the frame before the pass, the pass alone, it over a checkerboard */
    GLuint term_program, term_vao; /* the checkerboard's */
    bool capture_blend;            /* record the blend of the last pass drawn (in a window: HUD, page) */
    bool blend_as_drawn;           /* the truth renders: every pass's own blend, cli.blend aside */
    bl_blend_state shown_blend;
    int shown_blend_states;   /* 0: the pass drew nothing; more than 1: mixed */
    const char *step_staging; /* --step DIR's files are written here, beside DIR, until the run's end */
    bl_frame_loop loop;
    bl_requests requests;
    bl_image reference; /* --compare's, read before the frames */
    char notice[320];   /* a moment's word for the HUD and the page (F12: where it wrote) */
    double notice_until;
    bool initialised; /* the sample's init succeeded: its cleanup is due */
} bl_app;

/* controls.c: the window's keys and the page's requests, applied once a frame (false: quit). */
bool bl_controls_apply(bl_app *app, const bl_input *in);
/* The pass to stop after (-1: all of the method's n) once key is pressed: '1'-'9' that pass, '0'
 * all, ']' the next and '[' the previous, through "all" at either end; any other key none. */
int bl_pass_key(int stop, int n, int key);
/* What the HUD, the page and the panel show of the run now: the one place their facts come from. */
void bl_run_view_of(const bl_app *app, bl_run_view *view);
/* The page's option field: "--name value", parsed and checked as on the command line, then the
 * sample made again; a bad value is said in one line and changes nothing. False: the sample could
 * not be made again at all. */
bool bl_controls_set_option(bl_app *app, const char *text);
/* The page sees this run (controls.h) from the first frame on; NULL: none. */
void bl_controls_attach(bl_app *app);

/* outputs.c: --out (a still, or the animation's last frame ended), --compare, a window's F12. */
int bl_frame_write(bl_app *app, const char *path);
int bl_frame_compare(bl_app *app);
/* --out x.gif: each frame goes into the encoder as it is rendered (memory stays one frame). */
bool bl_frame_add_to_animation(bl_app *app);
/* After the frames (and --step's): --out, then --compare; the first failure's status. */
int bl_run_outputs(bl_app *app);
void bl_frame_screenshot(bl_app *app);

/* truth_view.c: the difference view. D toggles it (and pauses the clock); step renders some of the
 * truth before the frame's own render; shown is what a window shows instead of the frame (NULL:
 * off), and fills truth_view.status. */
void bl_truth_view_toggle(bl_app *app);
bool bl_truth_view_step(bl_app *app);
const bl_target *bl_truth_view_shown(bl_app *app);
void bl_truth_view_free(bl_app *app);

/* overlay.c: the HUD's text for view, into text; and drawn over the frame in fbo (width x height),
 * in output space. */
const char *bl_overlay_text(const bl_run_view *view, char *text, size_t size);
void bl_overlay_draw(const bl_run_view *view, GLuint fbo, int width, int height);

/* --step DIR (step.c) and --bench (bench.c), called by the run loop; both return an exit status. */
/* --step DIR and --pixel (dir NULL: no files); hud, if not NULL, gets --pixel's history in short, full
 * (if not NULL) every line of it as printed. */
int bl_step_write(bl_app *app, const char *dir, bl_text *hud, bl_text *full, bl_text *cells);
/* The window's Ctrl+click: --pixel's history of output pixel x, y for the frame just drawn, printed
 * and, a line per pass that touched it, into hud (replaced). */
int bl_step_pixel(bl_app *app, int x, int y, bl_text *hud, bl_text *full, bl_text *cells);
int bl_bench_run(bl_app *app);
/* The term of the pass the window stops at, drawn alone over black on the frame before it (--step's
 * term image), in a target of its own: NULL if it cannot be made. */
const bl_target *bl_step_term(bl_app *app);
void bl_step_term_free(bl_app *app);
/* The blend written out as the contact sheet shows it: "add\nterm * one\n+ total * one". */
const char *bl_step_operation_text(const bl_blend_state *b, char *buf, size_t size);

#endif
