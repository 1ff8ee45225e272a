/* The run loop: command line, backend, frames, outputs. */
#include "render.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "files.h"
#include "hud.h"
#include "image.h"
#include "input.h"

#ifndef BL_VERSION
#define BL_VERSION "0.1.0"
#endif

static void set_frame_time(bl_app *app, int index, double time, double dt)
{
    app->frame.index = index;
    app->frame.time = time;
    app->frame.dt = dt;
}

static int print_lists(const bl_sample *s, const bl_cli *cli)
{
    int method_w = 0, pass_w = 0; /* columns as wide as the longest name */
    for (int i = 0; i < s->method_count; i++)
        method_w = (int)strlen(s->methods[i].name) > method_w ? (int)strlen(s->methods[i].name) : method_w;
    for (int i = 0; i < s->pass_count; i++)
        pass_w = (int)strlen(s->passes[i].name) > pass_w ? (int)strlen(s->passes[i].name) : pass_w;
    if (cli->list_methods)
        for (int i = 0; i < s->method_count; i++)
            printf("%-*s  %s%s\n", method_w, s->methods[i].name, s->methods[i].summary,
                   s->methods[i].reference ? " [reference]" : "");
    if (cli->list_passes) {
        int methods = cli->method >= 0 ? 1 : s->method_count;
        for (int m = 0; m < methods; m++) {
            int method = cli->method >= 0 ? cli->method : m;
            int passes[BL_MAX_PASSES], n = bl_method_passes(s, method, passes);
            if (cli->list_methods || methods > 1 || cli->method >= 0)
                printf("%s:\n", s->methods[method].name);
            for (int i = 0; i < n; i++)
                printf("  %2d %-*s  %s\n", i + 1, pass_w, s->passes[passes[i]].name, s->passes[passes[i]].summary);
        }
    }
    return 0;
}

/* No output may be an input or another output: --out r.png --compare r.png would replace the
 * reference it compares with, equal --bench-json and --bench-csv paths would lose one report. */
static bool paths_distinct(const bl_app *app, char *err, size_t errlen)
{
    const bl_cli *c = &app->cli;
    const char *outputs[][2] = {{"--out", c->out}, {"--bench-json", c->bench_json}, {"--bench-csv", c->bench_csv}};
    const char *inputs[1 + BL_MAX_OPTIONS * BL_MAX_PATHS][2] = {{"--compare", c->compare}};
    int n_in = 1;
    for (int i = 0; i < app->sample->option_count; i++) {
        const bl_option *o = &app->sample->options[i];
        if (o->type == BL_OPTION_PATHS)
            for (int k = 0; k < ((const bl_paths *)o->value)->count; k++) {
                inputs[n_in][0] = o->name;
                inputs[n_in++][1] = ((const bl_paths *)o->value)->path[k];
            }
    }
    for (int i = 0; i < BL_COUNT(outputs); i++) {
        if (!outputs[i][1])
            continue;
        if (c->step_dir && bl_path_inside(outputs[i][1], c->step_dir)) {
            snprintf(err, errlen, "%s %s is inside --step %s, which the step run replaces whole", outputs[i][0],
                     outputs[i][1], c->step_dir);
            return false;
        }
        for (int k = 0; k < n_in; k++)
            if (inputs[k][1] && bl_same_file(outputs[i][1], inputs[k][1])) {
                snprintf(err, errlen, "%s %s is also %s: it would be replaced by what it is read for", outputs[i][0],
                         outputs[i][1], inputs[k][0]);
                return false;
            }
        for (int k = i + 1; k < BL_COUNT(outputs); k++)
            if (outputs[k][1] && bl_same_file(outputs[i][1], outputs[k][1])) {
                snprintf(err, errlen, "%s and %s name the same file %s: one would replace the other", outputs[i][0],
                         outputs[k][0], outputs[i][1]);
                return false;
            }
    }
    return true;
}

/* Everything the command line names is checked before a context is made: nothing is rendered
 * for a run that would fail at its end. From here on every output waits under a temporary name
 * until the run's end (bl_outputs_hold), and a step directory is staged beside its target: a run
 * that fails takes back all of it (bl_cleanup_run) and leaves every old output as it was. */
/* Whether the run will draw in a window: glfw asked for, or found by auto with a display. */
static bool wants_window(const bl_cli *c)
{
    return !c->headless && (c->backend == BL_BACKEND_GLFW || (c->backend == BL_BACKEND_AUTO && bl_display_available()));
}

static int check_paths(bl_app *app)
{
    const bl_cli *c = &app->cli;
    char err[512];
    /* The frames an animated --out gets: --frames, or one headless, or a window's until it is closed (0). */
    int frames = c->frames ? c->frames : wants_window(c) ? 0 : 1;
    int out_status = c->out ? bl_image_check_output(c->out, c->width, c->height, frames, err, sizeof err) : 0;
    if (out_status) {
        fprintf(stderr, "%s: %s\n", app->sample->name, err);
        return out_status;
    }
    if ((c->bench_json && !bl_check_output_file(c->bench_json, err, sizeof err)) ||
        (c->bench_csv && !bl_check_output_file(c->bench_csv, err, sizeof err)) || !paths_distinct(app, err, sizeof err) ||
        (c->step_dir && !(app->step_staging = bl_stage_directory(c->step_dir, err, sizeof err)))) {
        fprintf(stderr, "%s: %s\n", app->sample->name, err);
        return 2;
    }
    bl_outputs_hold(true);
    return 0;
}

static const bl_backend *open_backend(bl_app *app)
{
    const bl_cli *c = &app->cli;
    char err[512] = "";
    const bl_backend *order[3];
    int n = 0;
#ifdef __EMSCRIPTEN__
    if (c->backend != BL_BACKEND_AUTO) { /* the page has the canvas alone */
        fprintf(stderr, "%s: --backend: a web page has only its canvas's WebGL 2 (drop the option)\n", app->sample->name);
        return NULL;
    }
    order[n++] = &bl_backend_web;
#else
    switch (c->backend) {
    case BL_BACKEND_GLFW: order[n++] = &bl_backend_glfw; break;
    case BL_BACKEND_OSMESA: order[n++] = &bl_backend_osmesa; break;
    case BL_BACKEND_EGL: order[n++] = &bl_backend_egl; break;
    case BL_BACKEND_AUTO:
        if (wants_window(c))
            order[n++] = &bl_backend_glfw;
        order[n++] = &bl_backend_osmesa;
        order[n++] = &bl_backend_egl;
        break;
    }
#endif
    for (int i = 0; i < n; i++) {
        if (order[i]->open(c->width, c->height, app->sample->name, err, sizeof err)) {
            char loader_err[256];
            if (!bl_gl_load(order[i]->getproc, loader_err, sizeof loader_err)) {
                fprintf(stderr, "%s: %s: %s\n", app->sample->name, order[i]->name, loader_err);
                order[i]->close();
                continue;
            }
            if (c->verbose)
                fprintf(stderr, "%s: backend %s\n", app->sample->name, order[i]->describe());
            return order[i];
        }
        if (c->verbose || i + 1 == n)
            fprintf(stderr, "%s: %s%s\n", app->sample->name, err, i + 1 < n ? " (trying the next backend)" : "");
    }
    return NULL;
}

static int next_option(const bl_sample *s, int option);

/* "(1-9, [ ] step, 0 all)": the keys that reach every pass of the method, as they are. */
static void pass_keys_hint(int n, char *out, size_t size)
{
    if (n <= 1)
        snprintf(out, size, "(its only pass)");
    else
        snprintf(out, size, "(1-%d%s, 0 all)", n < 9 ? n : 9, n > 1 ? ", [ ] step" : "");
}

/* The overlays, in output space: after every pass (an upscale included), with the state reset to
 * the whole target, whatever viewport the last pass left. */
static void draw_hud(bl_app *app, GLuint fbo, int width, int height, double frame_ms, bool paused)
{
    const bl_sample *s = app->sample;
    int passes[BL_MAX_PASSES], n = bl_method_passes(s, app->frame.method, passes);
    bool one = app->stop >= 0 && app->stop < n;
    char pass[256], keys[64];
    pass_keys_hint(n, keys, sizeof keys);
    if (one) {
        char blend[160] = "";
        if (app->capture_blend && app->shown_blend_states > 0) { /* in a window: what the pass's blend does */
            bl_step_operation_text(&app->shown_blend, blend, sizeof blend);
            for (char *c = blend; *c; c++)
                *c = *c == '\n' ? ' ' : *c;
        }
        char view[240] = ""; /* in a window (where T works): what is shown, and the blend */
        if (app->capture_blend)
            snprintf(view, sizeof view, "\n  %s (T)%s%s", app->show_term ? "its term alone" : "the total so far",
                     blend[0] ? ", blend: " : "", blend);
        snprintf(pass, sizeof pass, "pass %d/%d %s %s\n  %s%s", app->stop + 1, n, s->passes[passes[app->stop]].name,
                 keys, s->passes[passes[app->stop]].summary, view);
    }
    else
        snprintf(pass, sizeof pass, "pass all %d %s", n, keys);
    char option[256] = "";
    if (app->option >= 0) {
        char value[200];
        bl_option_text(&s->options[app->option], value, sizeof value);
        snprintf(option, sizeof option, "\noption %s (+/- step, O next)", value);
    } else if (next_option(s, -1) >= 0) {
        snprintf(option, sizeof option, "\noptions: O picks one, +/- steps it");
    }
    char text[1024];
    const char *own = s->hud_text ? s->hud_text() : app->frame.input.warning[0] ? app->frame.input.warning : NULL;
    snprintf(text, sizeof text, "%s  %.2f ms%s\nmethod %s (M)   %s%s\n%s%s%s", s->name, frame_ms,
             paused ? "  [paused]" : "", s->methods[app->frame.method].name, pass, option, app->backend->describe(),
             own ? "\n" : "", own ? own : "");
    bl_app_reset_state(fbo, width, height);
    bl_hud_draw(width, height, 9, 9, 2, (float[]){0, 0, 0, 0.8f}, text);
    bl_hud_draw(width, height, 8, 8, 2, (float[]){1, 1, 0.6f, 1}, text);
    if (app->picked && app->pick_text.data) { /* the Ctrl+click's pixel: marked, its history below the HUD */
        /* where it is shown: the frame is scaled to the window */
        float mx = (app->pick_pixel[0] + 0.5f) * (float)width / (float)app->cli.width;
        float my = (app->pick_pixel[1] + 0.5f) * (float)height / (float)app->cli.height;
        bl_hud_draw(width, height, mx - 5, my - 7, 2, (float[]){0, 0, 0, 1}, "+");
        bl_hud_draw(width, height, mx - 6, my - 8, 2, (float[]){1, 0.3f, 0.3f, 1}, "+");
        char head[96];
        snprintf(head, sizeof head, "pixel history (Ctrl+click another, Esc clears):\n");
        bl_hud_draw(width, height, 9, (float)height * 0.55f + 1, 1, (float[]){0, 0, 0, 0.8f}, head);
        bl_hud_draw(width, height, 8, (float)height * 0.55f, 1, (float[]){0.6f, 1, 1, 1}, head);
        bl_hud_draw(width, height, 9, (float)height * 0.55f + 13, 1, (float[]){0, 0, 0, 0.8f}, app->pick_text.data);
        bl_hud_draw(width, height, 8, (float)height * 0.55f + 12, 1, (float[]){0.6f, 1, 1, 1}, app->pick_text.data);
    }
}

static int write_output(bl_app *app, const char *path)
{
    bl_image img;
    char err[512];
    if (app->animation) { /* every frame is in it already */
        bool ok = bl_animation_end(app->animation, true, err, sizeof err);
        app->animation = NULL;
        if (!ok) {
            fprintf(stderr, "%s: %s\n", app->sample->name, err);
            return 1;
        }
        return 0;
    }
    bl_target *t = bl_app_target(app, app->frame.method);
    if (!t || !bl_target_read(t, &img)) {
        fprintf(stderr, "%s: cannot read the frame back\n", app->sample->name);
        return 1;
    }
    bool ok = bl_image_write(path, &img, err, sizeof err);
    bl_image_free(&img);
    if (!ok) {
        fprintf(stderr, "%s: %s\n", app->sample->name, err);
        return 1;
    }
    return 0;
}

static int compare_output(bl_app *app, const bl_image *reference)
{
    bl_image img;
    bl_metrics m;
    char err[512];
    bl_target *t = bl_app_target(app, app->frame.method);
    if (!t || !bl_target_read(t, &img))
        return 1;
    bool ok = bl_image_compare(&img, reference, &m, err, sizeof err);
    bl_image_free(&img);
    if (!ok) {
        fprintf(stderr, "%s: --compare %s: %s\n", app->sample->name, app->cli.compare, err);
        return 1;
    }
    printf("compare %s: rmse=%.6f psnr=%.2f max_abs=%.6f pct_over_1lsb=%.4f\n", app->cli.compare,
           m.rmse, m.psnr, m.max_abs, m.pct_over_1lsb);
    return 0;
}

int bl_pass_key(int stop, int n, int key)
{
    if (key >= '1' && key <= '9')
        return key - '1' < n ? key - '1' : stop;
    if (key == '0')
        return -1;
    if (key == ']') /* the next pass; after the last, all of them */
        return stop < 0 ? 0 : stop + 1 < n ? stop + 1 : -1;
    if (key == '[') /* the previous pass; before the first, all of them */
        return stop < 0 ? n - 1 : stop - 1;
    return stop;
}

/* O: the next option that + and - can step, after the last none. */
static int next_option(const bl_sample *s, int option)
{
    for (int i = option + 1; i < s->option_count; i++)
        if (bl_option_adjustable(&s->options[i]))
            return i;
    return -1;
}

/* The sample made again after its option o changed (init sees every option: no sample needs code
 * of its own for this); a value its init refuses is taken back (undo). */
static bool remake(bl_app *app, const bl_option *o, void (*undo)(const bl_option *o, const void *ctx), const void *ctx)
{
    const bl_sample *s = app->sample;
    if (s->init(&app->frame))
        return true;
    s->cleanup();
    undo(o, ctx);
    if (s->init(&app->frame))
        return true;
    fprintf(stderr, "%s: cannot initialise again after changing %s\n", s->name, o->name);
    return false;
}

static void step_back(const bl_option *o, const void *dir) { bl_option_step(o, -*(const int *)dir); }

/* + or -: the option stepped. */
static bool change_option(bl_app *app, int dir)
{
    const bl_option *o = &app->sample->options[app->option];
    app->sample->cleanup();
    bl_option_step(o, dir);
    return remake(app, o, step_back, &dir);
}

typedef union option_value {
    int i;
    float f[16];
    bool b;
} option_value;

static size_t option_size(const bl_option *o)
{
    switch (o->type) {
    case BL_OPTION_INT: case BL_OPTION_CHOICE: return sizeof(int);
    case BL_OPTION_FLOAT: return sizeof(float);
    case BL_OPTION_FLOATS: return sizeof(float) * (size_t)(o->count < 16 ? o->count : 16);
    case BL_OPTION_FLAG: return sizeof(bool);
    default: return 0; /* files and custom values: the command line's only */
    }
}

static void restore(const bl_option *o, const void *saved) { memcpy(o->value, saved, option_size(o)); }

bool bl_app_set_option(bl_app *app, const char *text)
{
    const bl_sample *s = app->sample;
    const char *space = strchr(text, ' ');
    const char *value = space ? space + 1 : "";
    size_t name_len = space ? (size_t)(space - text) : strlen(text);
    const bl_option *o = NULL;
    for (int i = 0; i < s->option_count && !o; i++)
        if (strlen(s->options[i].name) == name_len && !strncmp(s->options[i].name, text, name_len))
            o = &s->options[i];
    if (!o || !option_size(o)) {
        fprintf(stderr, "%s: %.*s: not an option the page can change (give it in the query)\n", s->name, (int)name_len, text);
        return true;
    }
    /* Parsed into a copy first: a bad value changes nothing, and the sample is taken down with the
     * value it was made with. */
    char err[400];
    option_value saved, changed;
    bl_option probe = *o;
    probe.value = &changed;
    memcpy(&changed, o->value, option_size(o));
    if (o->type == BL_OPTION_FLAG) {
        changed.b = strcmp(value, "0") && strcmp(value, "off");
    } else if (bl_option_parse(&probe, value, err, sizeof err) != BL_CLI_RUN) {
        fprintf(stderr, "%s: %s\n", s->name, err);
        return true;
    }
    memcpy(&saved, o->value, option_size(o));
    s->cleanup();
    memcpy(o->value, &changed, option_size(o));
    return remake(app, o, restore, &saved);
}

/* Handles the window's keys; returns false to quit. */
static bool handle_keys(bl_app *app, const bl_input *in, bool *paused, bool *hud)
{
    const bl_sample *s = app->sample;
    for (int i = 0; i < in->key_count; i++) {
        int k = in->keys[i];
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, app->frame.method, passes);
        if (k == BL_KEY_ESCAPE && app->picked) {
            app->picked = false; /* Esc first clears the marked pixel */
            continue;
        }
        if (k == BL_KEY_ESCAPE && !app->backend->run_loop) /* a page is not quit by a key */
            return false;
        if ((k >= '0' && k <= '9') || k == '[' || k == ']')
            app->stop = bl_pass_key(app->stop, n, k);
        else if (k == 'M') {
            app->frame.method = (app->frame.method + 1) % s->method_count;
            n = bl_method_passes(s, app->frame.method, passes);
            if (app->stop >= n)
                app->stop = -1;
        } else if (k == ' ') {
            *paused = !*paused;
        } else if (k == 'H') {
            *hud = !*hud;
        } else if (k == 'T') {
            app->show_term = !app->show_term;
        } else if (k == 'O') {
            app->option = next_option(s, app->option);
        } else if ((k == '+' || k == '-') && app->option >= 0) {
            if (!change_option(app, k == '+' ? 1 : -1))
                return false;
        } else if (s->key && s->key(k)) {
            continue;
        } else if (k == BL_KEY_F12) {
            static int shot;
            char path[256];
            snprintf(path, sizeof path, "%s-screenshot-%d.png", s->name, ++shot);
            bl_outputs_hold(false); /* a screenshot is there when it is taken */
            if (write_output(app, path) == 0)
                printf("%s\n", path);
            bl_outputs_hold(true);
        }
    }
    return !in->close_requested;
}

/* --out x.gif: each frame goes into the encoder as it is rendered (memory stays one frame). */
static bool add_animation_frame(bl_app *app)
{
    char err[512];
    bl_image img;
    bl_target *t = bl_app_target(app, app->frame.method);
    if (!app->animation &&
        !(app->animation = bl_animation_begin(app->cli.out, t->width, t->height, 30, err, sizeof err))) {
        fprintf(stderr, "%s: %s\n", app->sample->name, err);
        return false;
    }
    if (!bl_target_read(t, &img)) {
        fprintf(stderr, "%s: out of memory for the animation's frame\n", app->sample->name);
        return false;
    }
    bool ok = bl_animation_add(app->animation, &img, err, sizeof err);
    bl_image_free(&img);
    if (!ok)
        fprintf(stderr, "%s: %s\n", app->sample->name, err);
    return ok;
}

/* The frame loop's state: the loop is a function a frame, so that a browser can call it from its
 * own loop (the web backend's run_loop) as well as the native while loop below. */
static struct frame_loop {
    bool paused, hud;
    int frames, index, status;
    double step, start, paused_at, paused_total, last, frame_ms;
} loop;

static void begin_frames(bl_app *app)
{
    const bl_cli *c = &app->cli;
    bool window = app->frame.in_window; /* not with --headless, even on a backend with a window (a page's dump) */
    loop = (struct frame_loop){.frames = c->frames ? c->frames : window ? 0 : 1};
    /* An animated output of a looping animation spans the loop: its frames spread evenly over it. */
    double period = !window && bl_image_is_animation(c->out) && app->sample->animation_period ? app->sample->animation_period() : 0;
    loop.step = period > 0 ? period / loop.frames : 1.0 / 60.0;
    /* A window shows the HUD unless H hides it; a page (its backend runs the loop) has the HUD's
     * facts beside the canvas, and draws it only with --hud. */
    loop.hud = (window && !app->backend->run_loop) || c->hud;
    loop.start = loop.last = bl_now();
    app->capture_blend = window; /* the blend of the pass shown, for the HUD and the page */
}

/* The page's method selector and option fields (web.c), through the same input as the keys. */
static bool apply_page_input(bl_app *app, const bl_input *in)
{
    const bl_sample *s = app->sample;
    if (in->set_method > 0 && in->set_method <= s->method_count) {
        app->frame.method = in->set_method - 1;
        int passes[BL_MAX_PASSES];
        if (app->stop >= bl_method_passes(s, app->frame.method, passes))
            app->stop = -1;
    }
    return !in->set_option[0] || bl_app_set_option(app, in->set_option);
}

/* One frame; false when the loop is over (loop.status says how it ended). */
static bool frame_once(void *ctx)
{
    bl_app *app = ctx;
    const bl_cli *c = &app->cli;
    if (loop.frames && loop.index >= loop.frames)
        return false;
    int i = loop.index++;
    const bool window = app->frame.in_window;
    bl_input in = {0};
    if (window) {
        app->backend->poll(&in);
        bool was_paused = loop.paused;
        if (!handle_keys(app, &in, &loop.paused, &loop.hud) || !apply_page_input(app, &in))
            return false;
        if (i == 0) /* the first frame is exactly at --time, as headless (a pause there holds it) */
            loop.start = loop.last = bl_now();
        if (loop.paused && !was_paused)
            loop.paused_at = bl_now();
        if (!loop.paused && was_paused)
            loop.paused_total += bl_now() - loop.paused_at;
        if (in.drag_dx != 0 || in.drag_dy != 0 || in.scroll != 0)
            bl_camera_orbit(&app->camera, (float)in.drag_dx * 0.005f, (float)in.drag_dy * 0.005f,
                            powf(0.9f, (float)in.scroll));
        /* The mouse in output pixels: the window shows the frame scaled to its size. */
        app->frame.has_cursor = in.window_width > 0 && in.window_height > 0 && in.mouse_x >= 0 &&
                                in.mouse_y >= 0 && in.mouse_x < in.window_width && in.mouse_y < in.window_height;
        if (app->frame.has_cursor) {
            app->frame.cursor[0] = (float)(in.mouse_x * c->width / in.window_width);
            app->frame.cursor[1] = (float)(in.mouse_y * c->height / in.window_height);
        }
        double now = loop.paused ? loop.paused_at : bl_now();
        /* The first frame's step is the headless one too, so frame 0 is the same frame anywhere. */
        set_frame_time(app, i, i == 0 ? c->time : c->time + (now - loop.start - loop.paused_total),
                       i == 0 ? 1.0 / 60.0 : loop.paused ? 0.0 : now - loop.last);
    } else {
        set_frame_time(app, i, c->time + i * loop.step, loop.step);
    }
    double t0 = bl_now();
    app->frame.frame_ms = loop.frame_ms;
    if (c->flybox || c->gamepad) {
        bl_input_poll(&app->frame.input);
        const bl_input_state *d = &app->frame.input;
        /* The stick orbits; lever 1 pushed forward flies in, lever 2 out; both at rest: still. */
        if (!app->sample->own_input && d->connected)
            bl_camera_orbit(&app->camera, -0.03f * d->x, 0.02f * d->y,
                            1.0f - 0.02f * (bl_lever_throttle(d->lever1) - bl_lever_throttle(d->lever2)));
    }
    app->sample->update(&app->frame);
    if (!bl_app_render(app, NULL)) {
        loop.status = 1;
        return false;
    }
    if (window && in.pick && in.window_width > 0 && in.window_height > 0) { /* Ctrl+click: the pixel's history */
        int x = (int)(in.pick_x * c->width / in.window_width), y = (int)(in.pick_y * c->height / in.window_height);
        x = x < 0 ? 0 : x >= c->width ? c->width - 1 : x, y = y < 0 ? 0 : y >= c->height ? c->height - 1 : y;
        app->picked = bl_step_pixel(app, x, y, &app->pick_text, &app->pick_full) == 0;
        app->pick_pixel[0] = x, app->pick_pixel[1] = y;
    }
    if (loop.hud && !window) /* headless --hud: into the image itself */
        draw_hud(app, app->frame.target_fbo, c->width, c->height, loop.frame_ms, loop.paused);
    if (window) {
        /* T: the pass shown alone (its term, as --step writes it) instead of the total so far. */
        const bl_target *shown = app->show_term && app->stop >= 0 ? bl_step_term(app) : NULL;
        app->backend->present(shown ? shown->fbo : app->frame.target_fbo, c->width, c->height);
        if (loop.hud)
            draw_hud(app, 0, in.window_width, in.window_height, loop.frame_ms, loop.paused);
        app->backend->swap();
        if (!bl_gl_check(app->sample->name)) { /* presenting too: a resized or minimised window */
            loop.status = 1;
            return false;
        }
    }
    loop.frame_ms = 1000.0 * (bl_now() - t0);
    loop.last = bl_now();
    if (bl_image_is_animation(c->out) && !add_animation_frame(app)) { /* in a window too: every frame shown */
        loop.status = 1;
        return false;
    }
    return true;
}

/* glibc serves blocks over its mmap threshold (128 KiB until a big block is freed) with fresh
 * mappings, and gives them back on free: a software rasteriser that allocates its frame's bins
 * anew each frame then pays page faults and zeroing on every frame, about a third of the frame
 * time of llvmpipe at 1280x720 here, and any big free (an image compared) raises the threshold and
 * speeds up whatever runs after it. Fixed thresholds make every frame, and every method in a
 * bench, pay the same. */
static void keep_frame_memory(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
}

static struct {
    const char *sample;
    bool reported;
} errors;

void bl_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    fprintf(stderr, "%s: ", errors.sample ? errors.sample : "bumplogo");
    vfprintf(stderr, format, ap);
    fputc('\n', stderr);
    va_end(ap);
    errors.reported = true;
}

/* A failed run takes back what it made: a step directory, its files, temporary files. */
static int fail(int status)
{
    bl_cleanup_run();
    return status;
}

/* A run that succeeded keeps its files; what it printed must have reached standard output (a full
 * disk, a closed pipe), or it did not succeed. */
static int finish(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: cannot write to standard output: %s\n", errors.sample, strerror(errno ? errno : EIO));
        return fail(1);
    }
    char err[512];
    if (!bl_outputs_publish(err, sizeof err)) { /* the outputs, together, after the last thing that can fail */
        fprintf(stderr, "%s: %s\n", errors.sample, err);
        return fail(1);
    }
    bl_cleanup_keep_all();
    return 0;
}

/* The run's state: static, as the browser's frame loop outlives bl_run's call. */
static struct {
    bl_app app;
    bl_image reference;
    bool initialised; /* the sample's init succeeded: its cleanup is due */
} run;

/* After the frames (or instead of them, when setting up failed): the outputs, then everything
 * taken down. Returns the run's exit status. */
static int end_run(int status, bool outputs)
{
    bl_app *app = &run.app;
    const bl_sample *s = app->sample;
    char err[512];
    if (status == 0 && outputs) {
        if (app->cli.step_dir || app->cli.has_pixel) /* --pixel: --step's capture, no files without a DIR */
            status = bl_step_write(app, app->cli.step_dir ? app->step_staging : NULL, NULL, NULL);
        if (!status && app->cli.out && (status = write_output(app, app->cli.out)) == 0)
            printf("%s\n", app->cli.out);
        if (!status && run.reference.pixels)
            status = compare_output(app, &run.reference);
    }
    if (run.initialised)
        s->cleanup();
    if (app->animation) /* a run that ended before writing it */
        bl_animation_end(app->animation, false, err, sizeof err);
    bl_image_free(&run.reference);
    bl_text_free(&app->pick_text);
    bl_text_free(&app->pick_full);
    bl_step_term_free(app);
    bl_hud_cleanup();
    for (int i = 0; i < 3; i++)
        bl_target_destroy(&app->targets[i]);
    app->backend->close();
    bl_input_close();
    return status ? fail(status) : finish();
}

/* The browser's loop ended (a dump's frames are done, or an error): the outputs, then the page
 * hears how it ended. */
static void frame_loop_done(void *ctx)
{
    (void)ctx;
    int status = end_run(loop.status, true);
#ifdef __EMSCRIPTEN__
    bl_web_finished(status);
#else
    (void)status;
#endif
}

int bl_run(const bl_sample *s, int argc, char **argv)
{
    errors.sample = s->name;
    keep_frame_memory();
    run.app = (bl_app){.sample = s};
    run.reference = (bl_image){0};
    run.initialised = false;
    bl_app *app = &run.app;
    char err[512];
    bl_cli_status st = bl_cli_parse(s, argc, argv, &app->cli, err, sizeof err);
    if (st == BL_CLI_USAGE_ERROR) {
        fprintf(stderr, "%s: %s\n", s->name, err);
        return 2;
    }
    if (app->cli.help) {
        bl_cli_print_help(s, s->name);
        return finish();
    }
    if (app->cli.version) {
        printf("%s %s\n", s->name, BL_VERSION);
        return finish();
    }
    if (app->cli.list_methods || app->cli.list_passes) {
        print_lists(s, &app->cli);
        return finish();
    }
    bl_cleanup_on_signals(); /* from here on, files may be made: a signal takes them back */
    int status = check_paths(app);
    if (status)
        return fail(status);
    /* The reference's size from its header, before it is decoded. */
    if (app->cli.compare &&
        !bl_image_read_sized(app->cli.compare, app->cli.width, app->cli.height, &run.reference, err, sizeof err)) {
        fprintf(stderr, "%s: --compare: %s\n", s->name, err);
        return fail(1);
    }
    if ((app->cli.flybox || app->cli.gamepad) && !bl_input_open(&app->cli, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", s->name, err);
        bl_image_free(&run.reference);
        return fail(1);
    }
    app->backend = open_backend(app);
    if (!app->backend) {
        bl_image_free(&run.reference);
        bl_input_close();
        return fail(1);
    }
    app->stop = app->cli.stop_pass;
    app->option = -1;
    app->frame.method = app->cli.method >= 0 ? app->cli.method : 0;
    bl_camera_init(&app->camera, app->cli.has_eye ? app->cli.eye : s->eye, app->cli.has_look ? app->cli.look : s->look,
                   (float)app->cli.width / (float)app->cli.height);
    app->frame.camera = &app->camera;
    memcpy(app->frame.light, app->cli.has_light ? app->cli.light : s->light, sizeof app->frame.light);
    app->frame.light_given = app->cli.has_light;
    app->frame.in_window = app->backend->has_window && !app->cli.headless;
    app->frame.width = app->cli.width, app->frame.height = app->cli.height;
    set_frame_time(app, 0, app->cli.time, 1.0 / 60.0);

    if (!bl_app_target(app, app->frame.method) || !bl_hud_init()) {
        fprintf(stderr, "%s: cannot set up rendering\n", s->name);
        return end_run(1, false);
    }
    if (!s->init(&app->frame)) {
        if (!errors.reported)
            fprintf(stderr, "%s: initialisation failed\n", s->name);
        return end_run(1, false);
    }
    run.initialised = true;
    if (!bl_gl_check(s->name)) {
        fprintf(stderr, "%s: GL error during initialisation\n", s->name);
        return end_run(1, false);
    }
#ifdef __EMSCRIPTEN__
    if (app->cli.bench) { /* WebGL 2 counts no samples and times nothing reliably */
        fprintf(stderr, "%s: --bench: a web page has no sample counts or timer queries; the bench runs native only\n", s->name);
        return end_run(2, false);
    }
#endif
    if (app->cli.bench)
        return end_run(bl_bench_run(app), false);
    begin_frames(app);
#ifdef __EMSCRIPTEN__
    bl_web_started(app);
#endif
    if (app->backend->run_loop) /* the browser's: this call does not return */
        app->backend->run_loop(frame_once, frame_loop_done, app);
    while (frame_once(app))
        ;
    return end_run(loop.status, true);
}
