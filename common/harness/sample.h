/* The sample descriptor, in the manner of sokol_app: a sample fills a bl_sample (its passes,
 * methods, options and callbacks) and hands it to bl_run. This is the one header of the harness a
 * lesson includes (its main.c, its module): what it fills, what it is given each frame (bl_frame),
 * and the few calls it makes back (bl_run, bl_error, the numbers of its own option parsers). The
 * command line (cli.c), the pass loop (render.c), the step-through (step.c) and the bench
 * (bench.c) read the descriptor (docs/DESIGN.md sections 2 to 7). */
#ifndef BL_SAMPLE_H
#define BL_SAMPLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "camera.h"
#include "gl.h"
#include "pixel_parts.h"

enum { BL_MAX_PASSES = 16, BL_MAX_METHODS = 16, BL_MAX_OPTIONS = 16 };

/* The Flybox or a gamepad, polled once a frame onto one state (--flybox, --gamepad: the harness
 * reads the device through 08_flybox's module, the protocol 08 teaches). */
/* A lever's rest end is pulled fully back, -1 (a gamepad's trigger released): "stop". Its
 * throttle runs from 0 there to 1 pushed fully forward. A neutral state (no device, a device lost)
 * has the stick and twist centred and both levers at rest: nothing moves. */
#define BL_LEVER_REST (-1.0f)
static inline float bl_lever_throttle(float lever) { return 0.5f * (lever - BL_LEVER_REST); }

typedef struct bl_input_state {
    bool active;    /* a device was asked for */
    bool connected; /* and answers now (otherwise the state is neutral: see BL_LEVER_REST) */
    float x, y, twist, lever1, lever2;
    uint16_t buttons;
    char warning[256]; /* why it is not connected, for the HUD */
    double poll_ms;    /* the last poll's round trip */
    unsigned long polls, dropped;
} bl_input_state;

#define BL_COUNT(array) ((int)(sizeof(array) / sizeof((array)[0]))) /* the entries of a table */

typedef struct bl_pass_info {
    const char *name;    /* the --pass NAME and the step-through file names */
    const char *summary; /* one line: what the pass draws and how it combines */
} bl_pass_info;

typedef struct bl_method_info {
    const char *name, *summary;
    bool reference;       /* the accuracy reference the bench compares against */
    unsigned passes;      /* bit k: the method runs pass k; 0: every pass */
    GLenum target_format; /* 0 (GL_RGBA8), GL_RGBA16F or GL_RGBA32F */
    const char *against;  /* the method the bench compares it with: NULL for the reference */
    /* Its row of the error budget measured from this method, not the sample's budget_baseline
     * (99: each module swapped for its reference at the reference's geometry, against that
     * geometry alone); NULL: the sample's. */
    const char *budget_baseline;
} bl_method_info;

/* Options of one sample, parsed and range-checked like the common ones. */
typedef enum {
    BL_OPTION_INT,
    BL_OPTION_FLOAT,
    BL_OPTION_CHOICE,
    BL_OPTION_FLAG,
    BL_OPTION_FLOATS, /* count comma-separated numbers, each in [min, max], into float[count] */
    BL_OPTION_PATHS,  /* 1 to count file names, the arguments that follow up to the next option */
    BL_OPTION_CUSTOM, /* parsed by the option's own parse(): for values like "off|F|auto" */
} bl_option_type;

enum { BL_MAX_PATHS = 8 };
typedef struct bl_paths {
    int count;
    const char *path[BL_MAX_PATHS];
} bl_paths;
typedef struct bl_option {
    const char *name; /* "--grid" */
    const char *arg;  /* "N", shown in --help */
    const char *help;
    bl_option_type type;
    void *value;                /* int *, float *, int * (index into choices), bool *, float[count], bl_paths * */
    double min, max;            /* inclusive, for INT, FLOAT and FLOATS */
    const char *const *choices; /* NULL-terminated, for CHOICE */
    int count;                  /* FLOATS: how many numbers; PATHS: at most how many files */
    /* CUSTOM: stores the value, or writes a one-line reason (with the allowed values) and fails. */
    bool (*parse)(const char *text, void *value, char *err, size_t errlen);
    /* CUSTOM: the value as the command line writes it ("auto", "0.5"), so the page and the panel
     * can show it and take another; NULL: the command line's only. (count: the value's size.) */
    void (*show)(const void *value, char *text, size_t size);
} bl_option;

/* A bench sweep: with --method all, the bench also times one method at each of count values, each
 * once per variant where variants are named (07: every factor with both filters). apply sets one
 * (update() sees the change and rebuilds what depends on it); restore puts back the command line's.
 * Each row is compared with the reference rendered in the same setting; its label is the value
 * ("%g") and the variant's name. */
enum { BL_MAX_SWEEP = 16, BL_MAX_SWEEP_VARIANTS = 2 };
typedef struct bl_sweep {
    const char *name; /* what is swept, "--grid" */
    int method;
    int count;
    double values[BL_MAX_SWEEP];
    const char *variants[BL_MAX_SWEEP_VARIANTS]; /* "bilinear", "bicubic"; or none */
    void (*apply)(double value, int variant);
    void (*restore)(void);
} bl_sweep;

/* Option table entries, e.g. BL_INT("--grid", "N", "the surface is N x N quads", &state.grid, 1, 1024). */
#define BL_INT(name, arg, help, ptr, lo, hi)                                                                           \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_INT, ptr, lo, hi, NULL, 0, NULL, NULL                                               \
    }
#define BL_FLOAT(name, arg, help, ptr, lo, hi)                                                                         \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_FLOAT, ptr, lo, hi, NULL, 0, NULL, NULL                                             \
    }
#define BL_CHOICE(name, arg, help, ptr, choices)                                                                       \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_CHOICE, ptr, 0, 0, choices, 0, NULL, NULL                                           \
    }
#define BL_FLAG(name, help, ptr)                                                                                       \
    {                                                                                                                  \
        name, NULL, help, BL_OPTION_FLAG, ptr, 0, 0, NULL, 0, NULL, NULL                                               \
    }
#define BL_FLOATS(name, arg, help, ptr, n, lo, hi)                                                                     \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_FLOATS, ptr, lo, hi, NULL, n, NULL, NULL                                            \
    }
#define BL_PATHS(name, arg, help, ptr, n)                                                                              \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_PATHS, ptr, 0, 0, NULL, n, NULL, NULL                                               \
    }
#define BL_CUSTOM(name, arg, help, ptr, parse, show)                                                                   \
    {                                                                                                                  \
        name, arg, help, BL_OPTION_CUSTOM, ptr, 0, 0, NULL, (int)sizeof(*(ptr)), parse, show                           \
    }

struct bl_json; /* json.h */

/* What only the bench reads of a sample. */
typedef struct bl_sample_bench {
    const bl_sweep *sweep; /* or NULL */
    /* The method an error budget is read from, or NULL: with --method all the bench then prints (and
     * writes to the JSON as "error_budget") every other method but the reference against it, its time
     * and how much of the baseline's error it removes (99: each module swapped for its reference). */
    const char *budget_baseline;
    /* Top-level keys of the sample's own for the bench JSON, written through the JSON writer into
     * the report's top-level object (02: its Fresnel curves, for the plot), or NULL. */
    void (*json)(struct bl_json *json);
    /* The passes (bit k: pass k) drawn at the output's size after a resize (07's upscale, its native
     * cursor): work that does not shrink with the resized viewport, marked so in the JSON for the
     * plots' ideal curve. */
    unsigned output_space;
    /* What pass drew in the last frame, in a few words for its row of the pass table and the JSON's
     * "detail" (99: the level of detail its logo was drawn at), or NULL; an empty string says nothing. */
    void (*pass_detail)(int pass, char *text, size_t size);
    /* The truth's N: the reference is rendered at N x N samples a pixel (jittered frames averaged,
     * each sample reading its textures at its own footprint) for every error the bench reports, N
     * chosen so that, at the tests' size, N x N and 2N x 2N agree to 45 dB and the truth at twice
     * the size, reduced 2 x 2, to 50 dB; 0: 4. A power of 2: the first N x N of the positions are
     * then stratified. */
    int truth_grid;
} bl_sample_bench;

typedef struct bl_frame {
    int index;         /* frame number, from 0 */
    double time, dt;   /* animation time in seconds */
    int width, height; /* the render target */
    /* 1, or N while a frame is sampled N x N times a pixel (the truth, --supersample N): each sample
     * is then 1/N of a pixel across, and whatever a sample chooses by a pixel's size (a level of
     * detail in pixels) chooses it for a pixel N times finer. The LOD bias of its texture reads and
     * its jitter are the shaders' (bl_lod_bias, bl_jitter: shader.h). */
    int samples_across;
    /* The frame's pixels per output pixel: 1, but 2 while the truth's scale check renders the frame at
     * twice its size. What is drawn in output pixels by design (07's cursor) is drawn this many times
     * larger, so that it keeps its size in the output's pixels. */
    int output_scale;
    int method; /* index into the sample's methods */
    const bl_camera *camera;
    float light[3];
    bool light_given;     /* --light was on the command line (a sample may animate it otherwise) */
    bool view_given;      /* --eye or --look was (a sample that flies its own camera keeps off it) */
    bool input_given;     /* --flybox or --gamepad was: the device steers, headless too */
    bool in_window;       /* shown in a window (false: headless) */
    double frame_ms;      /* the wall time of the previous frame (0 on the first) */
    bool has_cursor;      /* in a window: the mouse is over it */
    float cursor[2];      /* the mouse in output pixels, origin top left */
    bl_input_state input; /* --flybox / --gamepad, polled once a frame */
    GLuint target_fbo;    /* the framebuffer a pass draws into (bound when it starts) */
    GLuint source_fbo;    /* the frame as it was before this pass, for a pass that reads it back
                            * (a post-process): the same as target_fbo, except in --step */
} bl_frame;

typedef struct bl_sample {
    const char *name, *summary;
    const bl_pass_info *passes;
    int pass_count;
    const bl_method_info *methods;
    int method_count;
    const bl_option *options;
    int option_count;
    bl_sample_bench bench;
    /* Window keys the run loop does not use ('+', '-', letters); true if the sample used it. */
    bool (*key)(int key);
    /* What those keys do, one line ("R the automatic factor on or off"): --help, the panel and
     * the page say it, each in these words. */
    const char *keys_help;
    /* True: the sample steers with frame.input itself (the run loop's orbit keeps off). */
    bool own_input;
    /* True when the sample's own options ask it to write something each frame (08's
     * --print-state): a headless run with nothing else to write is then not refused. NULL: never. */
    bool (*writes)(void);
    /* For a pixel's history (--pixel, a click): the pixel where pass k wrote what output pixel x, y
     * finally shows, into at (07's and 99's resized passes: the pixel the upscale reads); NULL, or
     * at left as it is: x, y itself. */
    void (*pixel_source)(int pass, const bl_frame *f, int x, int y, int at[2]);
    /* For a pixel's history: the parts of pass k's term at the pixel, into parts; how many (at
     * most BL_MAX_PARTS; NULL or 0: none). Computed on the CPU as the pass's shader does. */
    int (*pixel_parts)(int pass, const bl_frame *f, const bl_pixel_point *at, bl_pixel_part *parts);
    /* A line of the sample's own for the HUD (its state), or NULL. */
    const char *(*hud_text)(void);
    /* The length of one loop of the sample's animation in seconds, for an animated --out to span:
     * its --frames are spread evenly over the loop (0, or NULL: frames keep their 1/60 s step). */
    double (*animation_period)(void);
    float eye[3], look[3]; /* default camera */
    double time;           /* default --time: a moment that shows what the sample teaches (0 if unset) */
    bool has_light;
    float light[3]; /* default light position, if has_light */
    float clear_color[4];
    /* Before anything starts (input devices, the GL), with the frame's *_given known: options of the
     * sample's that make no sense together. False after bl_usage_error (exit 2); NULL: none. */
    bool (*check)(const bl_frame *f);
    /* After GL is up, for every method at once. False: run-time failure (it said why). */
    bool (*init)(const bl_frame *f);
    /* Once per frame before the passes: animation and per-frame CPU work. */
    void (*update)(const bl_frame *f);
    /* Draws pass k. The run loop has bound the target and reset the state first: viewport full,
     * depth test LESS with writes, back faces culled (CCW front), no blending, no stencil. */
    void (*draw_pass)(int pass, const bl_frame *f);
    void (*cleanup)(void);
} bl_sample;

/* The passes method runs, in order: fills passes with indices into s->passes, returns their count. */
static inline int bl_method_passes(const bl_sample *s, int method, int *passes)
{
    unsigned mask = method >= 0 ? s->methods[method].passes : 0;
    int n = 0;
    for (int k = 0; k < s->pass_count; k++)
        if (!mask || (mask & (1u << k)))
            passes[n++] = k;
    return n;
}

/* Runs the sample with the command line of docs/DESIGN.md section 3; returns the exit status
 * (0 ok, 1 run-time failure, 2 bad usage). */
int bl_run(const bl_sample *sample, int argc, char **argv);
/* A run-time error in one line, "<sample>: message" on stderr; the run loop then adds no line of
 * its own (a bad input gets exactly one line). A control character in it is escaped. */
void bl_error(const char *format, ...) __attribute__((format(printf, 1, 2)));
/* The same for options that make no sense together, found by a sample's init: the run's exit
 * status is then 2 (bad usage), as the command line's own checks give. */
void bl_usage_error(const char *format, ...) __attribute__((format(printf, 1, 2)));
/* A line that is no error, in the same form: what -v says, the bench's progress. */
void bl_note(const char *format, ...) __attribute__((format(printf, 1, 2)));

/* For a sample's own option parser (BL_OPTION_CUSTOM): a decimal number, finite, and nothing else:
 * [+-] digits [. digits] [e [+-] digits] (strtod would also take "0x.8", " 0.5", "inf"); and why a
 * well-formed one still is no value an option can take (too large or too small to represent, or
 * subnormal, as a double or as_float as the float an option holds), or NULL. */
bool bl_parse_decimal(const char *s, double *out);
/* For a sample's own option parser too: "did you mean X?" (or "X or Y", every name as near as the
 * nearest) where given is a slip of one of names, else ""; into buf, which it returns. */
const char *bl_did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size);
const char *bl_decimal_trouble(const char *s, bool as_float);

#endif
