/* 07_dvr: dynamic video resize. Every channel renders into a smaller viewport, round(F W) x
 * round(F H), and one pass scales that region back up to the whole output, so the fill load falls
 * with F^2 while the output size stays. Here the room with 02's water: two channels (the
 * reflection and the main view), both resized.
 *
 *   passes 1-4      02_fresnel_water's reflection, water, refraction and scene, in the resized viewport
 *   pass 5 load     --load N extra full-viewport passes (fill, and no change to the image)
 *   pass 6 cursor   the software cursor, drawn into the resized viewport at F times its place and
 *                   size: the upscale then puts it where the mouse is, at its size
 *   pass 7 upscale  the region copied and drawn over the whole output, bilinear or bicubic
 *   pass 8 cursor_native  --cursor-method native: the cursor drawn after the upscale instead (sharp)
 *
 * F is fixed (--dvr F), off (--dvr off: F = 1) or automatic (--dvr auto): a controller holds
 * --target-ms from the measured frame time (dvr_controller_update).
 *
 * The failures the article warns of, on purpose: --cursor-method hardware draws the cursor at its
 * full-size place and size before the resize, so it lands at 1 / F of its place and size;
 * --resize-channels one resizes the main channel alone, so the reflection's viewport no longer
 * matches the one the upscale reads. */
#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sample.h"
#include "dvr.h"
#include "room.h"
#include "water.h"

enum {
    PASS_REFLECTION,
    PASS_WATER,
    PASS_REFRACTION,
    PASS_SCENE,
    PASS_LOAD,
    PASS_CURSOR,
    PASS_UPSCALE,
    PASS_CURSOR_NATIVE
};
enum { METHOD_DVR, METHOD_REFERENCE };
enum { DVR_OFF, DVR_FIXED, DVR_AUTO };

static const bl_pass_info passes[] = {
    [PASS_REFLECTION] = {"reflection", "the reflected channel, in the resized viewport"},
    [PASS_WATER] = {"water", "the water's Fresnel alpha over it (02_fresnel_water)"},
    [PASS_REFRACTION] = {"refraction", "the bowl seen through the water"},
    [PASS_SCENE] = {"scene", "the main channel, in the same resized viewport"},
    [PASS_LOAD] = {"load", "--load N full-viewport passes: fill that changes nothing"},
    [PASS_CURSOR] = {"cursor", "the software cursor, at F times its place and size"},
    [PASS_UPSCALE] = {"upscale", "the resized region scaled over the whole output"},
    [PASS_CURSOR_NATIVE] = {"cursor_native", "--cursor-method native: the cursor after the upscale"},
};

static const bl_method_info methods[] = {
    [METHOD_DVR] = {.name = "dvr", .summary = "the resized viewport, scaled up (as --dvr and --filter say)"},
    [METHOD_REFERENCE] = {"reference", "no resize: every pass at the full size", .reference = true,
                          .passes = (1u << PASS_UPSCALE) - 1u}, /* every pass before the upscale */
};

typedef struct dvr_setting {
    int mode;     /* DVR_OFF, DVR_FIXED, DVR_AUTO */
    float factor; /* for DVR_FIXED */
} dvr_setting;

#define FILTER_NAMES "bilinear", "bicubic" /* dvr_filter's order: the option and the sweep */
static const char *const filters[] = {FILTER_NAMES, NULL};
static const char *const cursor_methods[] = {"resized", "native", "hardware", NULL};
static const char *const channel_choices[] = {"all", "one", NULL};
enum { CURSOR_RESIZED, CURSOR_NATIVE, CURSOR_HARDWARE };
enum { CHANNELS_ALL, CHANNELS_ONE };

static struct {
    dvr_setting dvr;          /* --dvr */
    float target_ms, minimum; /* --target-ms, --min-factor */
    int filter, cursor_method, load;
    int resize_channels; /* --resize-channels all|one */
    float cursor[2];     /* --cursor X,Y in output pixels; negative: none */
    bl_room room;
    bl_lit lit;
    water water;
    dvr dvr_gl;
    dvr_controller control;
    float factor; /* this frame's F */
    int vw, vh;   /* this frame's resized viewport */
    water_channel main, reflected;
    mat4 logo_model;
    char hud[128];
} state = {.dvr = {DVR_FIXED, 0.5f}, .target_ms = 16.7f, .minimum = 0.25f, .cursor = {-1, -1}};

static bool parse_dvr(const char *text, void *value, char *err, size_t errlen)
{
    dvr_setting *s = value;
    double f = 0;
    if (!strcmp(text, "off"))
        *s = (dvr_setting){DVR_OFF, 1};
    else if (!strcmp(text, "auto"))
        *s = (dvr_setting){DVR_AUTO, 1};
    else if (bl_parse_decimal(text, &f) && f > 0 && f <= 1 && !bl_decimal_trouble(text, true)) /* decimal only */
        *s = (dvr_setting){DVR_FIXED, (float)f};
    else if (bl_decimal_trouble(text, true)) { /* 4.9e-324: not out of range, but no factor a float holds */
        snprintf(err, errlen, "'%s' %s", text, bl_decimal_trouble(text, true));
        return false;
    } else {
        static const char *const words[] = {"off", "auto"};
        char hint[64];
        if (*bl_did_you_mean(text, words, 2, hint, sizeof hint))
            snprintf(err, errlen, "expected off, auto or a factor F in (0, 1], got '%s' (%s)", text, hint);
        else
            snprintf(err, errlen, "expected off, auto or a factor F in (0, 1], got '%s'", text);
        return false;
    }
    return true;
}

/* --dvr as the command line writes it, for the page's and the panel's field. */
static void show_dvr(const void *value, char *text, size_t size)
{
    const dvr_setting *s = value;
    if (s->mode == DVR_FIXED)
        snprintf(text, size, "%g", (double)s->factor);
    else
        snprintf(text, size, "%s", s->mode == DVR_OFF ? "off" : "auto");
}

static const bl_option options[] = {
    BL_CUSTOM("--dvr", "off|F|auto", "the resize factor: off (1), F in (0, 1], or auto (default 0.5)", &state.dvr,
              parse_dvr, show_dvr),
    BL_FLOAT("--target-ms", "T", "the frame time auto holds (default 16.7)", &state.target_ms, 0.01, 10000),
    BL_FLOAT("--min-factor", "F", "the smallest factor auto goes to (default 0.25)", &state.minimum, 0.01, 1),
    BL_CHOICE("--filter", "bilinear|bicubic", "the upscale's filter", &state.filter, filters),
    BL_FLOATS("--cursor", "X,Y", "the cursor's place in output pixels (default the centre; in a window the mouse's)",
              state.cursor, 2, 0, 100000),
    BL_CHOICE("--cursor-method", "resized|native|hardware",
              "the cursor before the upscale, scaled (resized); after it (native); or at its full-size place and size "
              "before it, as a cursor plane the resize knows nothing of (hardware: the failure)",
              &state.cursor_method, cursor_methods),
    BL_CHOICE("--resize-channels", "all|one",
              "all: every overlapping channel resized; one: the main alone, the reflection's not (the failure)",
              &state.resize_channels, channel_choices),
    BL_INT("--load", "N", "extra full-viewport passes, to watch auto hold the target", &state.load, 0, 64),
};

static bool init(const bl_frame *f)
{
    (void)f;
    char err[256];
    if (!dvr_controller_init(&state.control, state.target_ms, state.minimum, err, sizeof err)) {
        bl_error("%s", err);
        return false;
    }
    bl_room_config room = bl_room_default_config();
    water_config water = water_default_config();
    return bl_room_init(&state.room, &room) && bl_lit_init(&state.lit) && water_init(&state.water, &water) &&
           dvr_init(&state.dvr_gl);
}

static void update(const bl_frame *f)
{
    bool full = f->method == METHOD_REFERENCE || state.dvr.mode == DVR_OFF;
    if (full)
        state.factor = 1;
    else if (state.dvr.mode == DVR_FIXED)
        state.factor = state.dvr.factor;
    else if (f->frame_ms > 0) /* auto: from the time the last frame took */
        state.factor = dvr_controller_update(&state.control, (float)f->frame_ms);
    else
        state.factor = state.control.factor;
    dvr_viewport(state.factor, f->width, f->height, &state.vw, &state.vh);
    snprintf(state.hud, sizeof state.hud, "DVR F %.3f  %s  %dx%d (+/- F, R auto)", state.factor,
             state.dvr.mode == DVR_AUTO  ? "auto"
             : state.dvr.mode == DVR_OFF ? "off"
                                         : "fixed",
             state.vw, state.vh);

    glm_translate_make(state.logo_model, state.room.logo_centre);
    glm_rotate_y(state.logo_model, 0.4f * (float)f->time, state.logo_model);
    glm_mat4_copy((vec4 *)f->camera->view_projection, state.main.view_projection);
    memcpy(state.main.eye, f->camera->eye, sizeof state.main.eye);
    memcpy(state.main.viewport, (int[]){0, 0, state.vw, state.vh}, sizeof state.main.viewport); /* both channels */
    water_reflection_channel(&state.water, &state.main, &state.reflected);
    if (state.resize_channels == CHANNELS_ONE) /* the reflection forgotten: it keeps the full viewport */
        memcpy(state.reflected.viewport, (int[]){0, 0, f->width, f->height}, sizeof state.reflected.viewport);
    water_update_alpha(&state.water, state.main.eye, WATER_VERTEX_EXACT);
}

static void draw_reflected_room(void)
{
    bl_room_draw(&state.room, &state.lit, WATER_REFLECTED_PARTS, (float *)state.logo_model);
}

/* The cursor: the mouse's while it is over the window, else --cursor's, else the centre of the
 * output (so the cursor passes always show what they do, the same in every backend). */
static void cursor_position(const bl_frame *f, float at[2])
{
    if (f->has_cursor)
        memcpy(at, f->cursor, sizeof f->cursor);
    else if (state.cursor[0] >= 0)
        at[0] = state.cursor[0] * (float)f->output_scale, at[1] = state.cursor[1] * (float)f->output_scale;
    else
        at[0] = 0.5f * (float)f->width, at[1] = 0.5f * (float)f->height;
}

/* Which of 02's passes each of ours is. */
static const water_pass water_pass_of[] = {[PASS_REFLECTION] = WATER_PASS_REFLECTION,
                                           [PASS_WATER] = WATER_PASS_SURFACE,
                                           [PASS_REFRACTION] = WATER_PASS_REFRACTION};

static void draw_pass(int pass, const bl_frame *f)
{
    water *w = &state.water;
    const water_view view = {&state.main, &state.reflected, &state.lit, f->light, WATER_VERTEX_EXACT, false, false};
    float at[2];
    switch (pass) {
    case PASS_REFLECTION:
    case PASS_WATER:
    case PASS_REFRACTION: /* 02's passes, on the channels' resized viewport */
        water_draw_pass(w, water_pass_of[pass], &view, draw_reflected_room);
        break;
    case PASS_SCENE:
        glViewport(0, 0, state.vw, state.vh);
        bl_lit_begin(&state.lit, (float *)state.main.view_projection, f->light);
        bl_room_draw(&state.room, &state.lit, BL_ROOM_ALL_PARTS, (float *)state.logo_model);
        water_draw_bowl(w, &state.lit, state.main.eye);
        break;
    case PASS_LOAD:
        glViewport(0, 0, state.vw, state.vh);
        dvr_draw_load(&state.dvr_gl, state.load);
        break;
    case PASS_CURSOR: /* in the resized space: the upscale will scale it like the scene */
        if (state.cursor_method == CURSOR_NATIVE && f->method != METHOD_REFERENCE)
            break; /* drawn after the upscale instead */
        cursor_position(f, at);
        glViewport(0, 0, state.vw, state.vh);
        if (state.cursor_method == CURSOR_HARDWARE && f->method != METHOD_REFERENCE) {
            /* A cursor plane in the full-size space, scanned out before the resize: its place and
             * size in output pixels, which the upscale then multiplies by 1 / F. */
            dvr_draw_cursor(&state.dvr_gl, state.vw, state.vh, at[0], at[1], (float)f->output_scale);
        } else {
            float sx = (float)state.vw / (float)f->width, sy = (float)state.vh / (float)f->height;
            dvr_draw_cursor(&state.dvr_gl, state.vw, state.vh, at[0] * sx, at[1] * sy, sx * (float)f->output_scale);
        }
        break;
    case PASS_UPSCALE:
        dvr_upscale(&state.dvr_gl, f->source_fbo, f->target_fbo, state.vw, state.vh, f->width, f->height,
                    (dvr_filter)state.filter);
        break;
    case PASS_CURSOR_NATIVE:
        if (state.cursor_method != CURSOR_NATIVE)
            break;
        cursor_position(f, at);
        dvr_draw_cursor(&state.dvr_gl, f->width, f->height, at[0], at[1], (float)f->output_scale);
        break;
    }
}

static bool key(int k)
{
    if (k == '+' || k == '-') {
        float f = state.dvr.mode == DVR_FIXED ? state.dvr.factor : state.factor;
        f = fminf(1, fmaxf(1.0f / 64, f + (k == '+' ? 0.0625f : -0.0625f)));
        state.dvr = (dvr_setting){DVR_FIXED, f};
        return true;
    }
    if (k == 'R') { /* A is the harness's: the next count of samples a pixel */
        state.dvr.mode = state.dvr.mode == DVR_AUTO ? DVR_FIXED : DVR_AUTO;
        state.dvr.factor = state.factor;
        state.control.factor = state.factor;
        return true;
    }
    return false;
}

static const char *hud_text(void) { return state.hud; }

/* A pixel's history: the passes before the upscale drew what an output pixel shows at the pixel of
 * the resized viewport it is scaled up from. */
static void pixel_source(int pass, const bl_frame *f, int x, int y, int at[2])
{
    if (pass < PASS_UPSCALE)
        dvr_source_pixel(state.vw, state.vh, f->width, f->height, x, y, &at[0], &at[1]);
}

/* The bench's sweep: seven factors, each with both filters. */
static dvr_setting given_dvr;
static int given_filter = -1;
static void sweep_apply(double factor, int filter)
{
    if (given_filter < 0)
        given_dvr = state.dvr, given_filter = state.filter;
    state.dvr = (dvr_setting){DVR_FIXED, (float)factor};
    state.filter = filter;
}
static void sweep_restore(void) { state.dvr = given_dvr, state.filter = given_filter; }

static void cleanup(void)
{
    dvr_cleanup(&state.dvr_gl);
    water_cleanup(&state.water);
    bl_lit_cleanup(&state.lit);
    bl_room_cleanup(&state.room);
}

int main(int argc, char **argv)
{
    static const bl_sweep sweep = {.name = "F",
                                   .method = METHOD_DVR,
                                   .count = 7,
                                   .values = {1, 0.875, 0.75, 0.625, 0.5, 0.375, 0.25},
                                   .variants = {FILTER_NAMES},
                                   .apply = sweep_apply,
                                   .restore = sweep_restore};
    static const bl_sample sample = {
        .name = "07_dvr",
        .summary = "dynamic video resize: a smaller viewport for every channel, scaled up, a software cursor",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        /* 8 x 8 samples a pixel in the truth, as 02's water (docs/DESIGN.md, section 6). */
        .bench = {.sweep = &sweep, .output_space = (1u << PASS_UPSCALE) | (1u << PASS_CURSOR_NATIVE), .truth_grid = 8},
        .key = key,
        .keys_help = "+ and - the factor by 1/16 (while no option is picked with O), R auto on or off",
        .hud_text = hud_text,
        .pixel_source = pixel_source,
        .eye = {2.45f, 1.4f, 2.45f},
        .look = {0.2f, 0.75f, 0.2f},
        .has_light = true,
        .light = {1.5f, 2.6f, 1.2f},
        .clear_color = {0.05f, 0.06f, 0.08f, 1.0f},
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
