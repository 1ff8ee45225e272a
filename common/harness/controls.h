/* What the page (web.c), or any panel, sees of a run and may ask of it, without the run's insides:
 * a view of the moment, and requests that the run applies at its next frame, together with the
 * window's keys (controls.c), so keys, page and panel cannot disagree. */
#ifndef BL_CONTROLS_H
#define BL_CONTROLS_H

#include <stdbool.h>
#include "input.h"
#include "sample.h"

typedef struct bl_run_view {
    const bl_sample *sample;
    int width, height; /* the output */
    int method;
    int stop;       /* the pass the frame stops after, an index into the method's passes; -1 all */
    bool show_term; /* the pass shown alone (its term), not the total so far */
    double time, frame_ms;
    const char *blend;  /* the shown pass's blend as the contact sheet writes it; "" for all passes */
    bool mixed;         /* the pass draws with more than one blend state (the first is shown) */
    const char *status; /* the sample's own HUD line, or the input's warning, or "" */
    bool picked;        /* a clicked pixel is marked: */
    int pixel[2];
    const char *history;       /* its history, every line as printed */
    const char *history_table; /* the same as a table: a row a line, tabs between cells (step.c) */
    bool shown;                /* the HUD (or the panel, in its place) is shown: H toggles it */
    bool paused;
    const bl_input_state *input; /* the Flybox or gamepad, when one was asked for; else NULL */
    int samples, max_samples;    /* multisampling now (--samples), and the most the GL allows */
    bool truth;                  /* the difference from the truth is shown (D): */
    const char *truth_status;    /* how far its truth has come, or its PSNR */
    int option;                  /* the option + and - step (key O picks it); -1 none */
    bool blend_known;            /* the shown pass's blend is recorded (a window, a page, --hud) */
    bool in_window;              /* a window or a page: the keys work (T) */
    const char *backend;         /* what renders: the backend and its GL */
    const char *history_short;   /* the clicked pixel's history in short, a line per pass that touched it */
    bool blend_changed;          /* the shown pass draws with a blend tried in its place (--blend) */
    /* The shown pass's colour blend by GL's names ("add", "one", "zero"; replace is add, one, zero). */
    const char *blend_equation, *blend_src, *blend_dst;
} bl_run_view;

/* The run as it is now; false when no run has started its frames. */
bool bl_controls_view(bl_run_view *view);
/* Asked for the next frame: a method (its index); an option as "--name value". */
void bl_controls_request_method(int method);
void bl_controls_request_option(const char *text);
/* The pass to stop after, an index into the method's passes (-1: all of them). */
void bl_controls_request_pass(int stop);
/* Multisampling at samples a pixel (1, 2, 4, 8 as the GL allows), from the next frame. */
void bl_controls_request_samples(int samples);
/* Whether a page's or the panel's field can change the option live (the sample made again with it):
 * every one but file lists and custom values the sample cannot show. */
bool bl_option_live(const bl_option *o);
/* A page's live link: the run set as the command line text would start it (its method, pass,
 * time, camera, options and blends), from the state the page began in. */
void bl_controls_request_command(const char *text);
/* The clock set to seconds and held there (as --time starts it), until ' ' plays on from there. */
void bl_controls_request_time(double seconds);
/* "PASS=EQUATION:SRC:DST": that pass drawn with another colour blend (--blend's form); "PASS=" its own. */
void bl_controls_request_blend(const char *spec);
/* A key as the window has them (' ' pause, 'T' term or total, 'H' the HUD, 'D' the difference
 * from the truth, 'A' the next count of samples), as if pressed. */
void bl_controls_request_key(int key);

#endif
