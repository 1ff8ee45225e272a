/* The command line of every sample (docs/DESIGN.md section 3), parsed without side effects so the
 * parser can be tested and fuzzed on its own. */
#ifndef BL_CLI_H
#define BL_CLI_H

#include <stdbool.h>
#include <stddef.h>
#include "sample.h"

enum { BL_SIZE_MAX = 8192, BL_FRAMES_MAX = 1000000, BL_SUPERSAMPLE_MAX = 16 };
#define BL_TIME_LIMIT 1e6
#define BL_COORD_LIMIT 1e4

typedef enum { BL_BACKEND_AUTO, BL_BACKEND_GLFW, BL_BACKEND_OSMESA, BL_BACKEND_EGL } bl_backend_choice;
typedef enum { BL_CLI_RUN, BL_CLI_EXIT_OK, BL_CLI_USAGE_ERROR } bl_cli_status;

typedef struct bl_cli {
    bool headless, verbose, hud, bench;
    bl_backend_choice backend;
    int width, height;
    int frames; /* 0: the default (1 headless, until closed in a window) */
    double time;
    bool has_eye, has_look, has_light;
    float eye[3], look[3], light[3];
    int method;                 /* index, or -1 for "all" */
    int stop_pass;              /* index into the method's pass list (0-based), or -1 for all */
    const char *stop_pass_name; /* --pass NAME with --method all: resolved per method by the bench */
    int stop_pass_number;       /* --pass N (1-based), 0 if a name or none */
    const char *out, *step_dir, *compare, *bench_json, *bench_csv;
    bool has_pixel;   /* --pixel X,Y: the last frame's history at that output pixel */
    int pixel[2];     /* x, y from the top left */
    int bench_frames; /* 0: by time */
    double bench_seconds, bench_warmup;
    bool list_methods, list_passes, help, version;
    const char *flybox;   /* --flybox DEV|sim, or NULL */
    int flybox_rate;      /* --flybox-rate, default 19200 */
    float deadzone;       /* --deadzone, default 0.1 */
    bool gamepad;         /* --gamepad */
    int samples;          /* --samples N: multisampling, 1 (none), 2, 4 or 8 a pixel */
    int supersample;      /* --supersample N: N x N jittered frames averaged (1: one) */
    bool pixel_footprint; /* --texture-footprint pixel: each of them reads textures at the pixel's */
    /* --blend PASS=EQUATION:SRC:DST[,...]: a pass's colour blend replaced, by the sample's pass index. */
    bl_blend_override blend[BL_MAX_PASSES];
} bl_cli;

/* Parses argv into cli and the sample's own option values. On a usage error, a one-line message
 * (without the program name) is in err. Checks only syntax and ranges, not files. */
bl_cli_status bl_cli_parse(const bl_sample *s, int argc, char **argv, bl_cli *cli, char *err, size_t errlen);

/* "AsepB": two whole numbers in [lo, hi] around the separator (--size's WxH, --pixel's X,Y) into
 * out; false for anything else. */
bool bl_parse_pair(const char *s, char separator, long lo, long hi, int out[2]);
/* A page's keys: its query's form of the options a running page takes (web.c's page, after an
 * unknown key). */
void bl_cli_print_page_keys(const bl_sample *s);
void bl_cli_print_help(const bl_sample *s, const char *program);

/* The window's live controls, from the option table alone: which options a key can step (INT,
 * FLOAT, CHOICE, FLAG), one step up (dir 1) or down (-1) within the option's range (an INT by 1, a
 * FLOAT by bl_option_step_size, onto a multiple of that step; a CHOICE to the next or previous,
 * round; a FLAG toggled), and the option with its value as text for the HUD. */
bool bl_option_adjustable(const bl_option *o);
/* The window's O: the next option after option that + and - can step (-1: none after it). */
int bl_option_next_adjustable(const bl_sample *s, int option);
/* The name of names nearest given, where given is a slip of it (an edit or two: a third of its
 * letters at most); NULL where none is near. "Did you mean" in the command line's messages. */

/* --blend's value into blend (by the sample's pass index): "PASS=EQUATION:SRC:DST", comma-separated,
 * each PASS a pass name of the sample, EQUATION and the factors GL's own names without GL_ and in
 * lower case ("bump_shifted=add:one:one"); "" clears them all. A usage error with the reason and
 * the allowed names in err. */
bl_cli_status bl_blend_parse(const bl_sample *s, const char *value, bl_blend_override blend[BL_MAX_PASSES], char *err,
                             size_t errlen);
/* One value of a sample's option, parsed and checked as on the command line (a flag: set). */
bl_cli_status bl_option_parse(const bl_option *o, const char *value, char *err, size_t errlen);
void bl_option_step(const bl_option *o, int dir);
/* The step + and - (and the panel's buttons) take for a FLOAT option at its current value: a round
 * number, 1, 2 or 5 times a power of ten; 1 for the other types. */
double bl_option_step_size(const bl_option *o);
void bl_option_text(const bl_option *o, char *out, size_t size);

#endif
