/* The run loop: bl_run parses the command line, starts the run (paths, devices, backend, the
 * sample's init), loops frame_once (input, update, render, present) and ends the run (outputs,
 * cleanup). Its parts are in controls.c, outputs.c, overlay.c, render.c, step.c and bench.c. */
#include "render.h"
#include "sample.h"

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

#include "controls.h"
#include "files.h"
#include "app_checks.h"
#include "report.h"
#include "run_limits.h"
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

/* The first backend of the candidates that opens, or NULL with *status the run's exit status (it
 * said why): 1 when none could, 2 when a backend's own settings are bad usage. */
static const bl_backend *open_backend(bl_app *app, int *status)
{
    static const char *const names[] = {
        [BL_BACKEND_GLFW] = "glfw", [BL_BACKEND_OSMESA] = "osmesa", [BL_BACKEND_EGL] = "egl"};
    const bl_cli *c = &app->cli;
    char err[512] = "";
    const bl_backend *order[3];
    int n = bl_backend_candidates(c->backend == BL_BACKEND_AUTO ? NULL : names[c->backend], bl_app_wants_window(c),
                                  order, err, sizeof err);
    *status = 1;
    if (!n)
        bl_error("%s", err);
    for (int i = 0; i < n; i++) {
        if (order[i]->check && !order[i]->check(c->width, c->height, err, sizeof err)) {
            bl_error("%s", err); /* a usage error of this run's, whichever backend would take it */
            *status = 2;
            return NULL;
        }
        if (order[i]->open(c->width, c->height, app->sample->name, err, sizeof err)) {
            char loader_err[256];
            if (!bl_gl_load(order[i]->getproc, loader_err, sizeof loader_err)) {
                bl_error("%s: %s", order[i]->name, loader_err);
                order[i]->close();
                continue;
            }
            if (c->verbose)
                bl_note("backend %s", order[i]->describe());
            return order[i];
        }
        char memory[128]; /* a GL that cannot start for want of memory says so, not only the driver's words */
        if (i + 1 == n && bl_limit_memory(memory, sizeof memory))
            snprintf(err + strlen(err), sizeof err - strlen(err), " (%s: too little to start the GL?)", memory);
        if (c->verbose || i + 1 == n)
            (i + 1 < n ? bl_note : bl_error)("%s%s", err, i + 1 < n ? " (trying the next backend)" : "");
    }
    return NULL;
}

static void begin_frames(bl_app *app)
{
    const bl_cli *c = &app->cli;
    bool window = app->frame.in_window; /* not with --headless, even on a backend with a window (a page's dump) */
    bl_frame_loop *loop = &app->loop;
    *loop = (bl_frame_loop){.frames = c->frames ? c->frames : window ? 0 : 1};
    /* An animated output of a looping animation spans the loop: its frames spread evenly over it. */
    double period =
        !window && bl_image_is_animation(c->out) && app->sample->animation_period ? app->sample->animation_period() : 0;
    loop->step = period > 0 ? period / loop->frames : 1.0 / 60.0;
    /* A window shows the HUD unless H hides it; a page (its backend runs the loop) has the HUD's
     * facts beside the canvas, and draws it only with --hud. */
    loop->hud = (window && !app->backend->run_loop) || c->hud;
    loop->start = loop->last = bl_now();
    app->capture_blend = window || c->hud; /* the blend of the pass shown: the HUD, the page, --hud */
    bl_controls_attach(app);
}

/* A frame's input: the window's keys and mouse, the page's requests, the clock (paused or not),
 * the orbit; headless, only the clock's fixed step. False: the run is to end. */
static bool frame_input(bl_app *app, int i, bl_input *in)
{
    const bl_cli *c = &app->cli;
    bl_frame_loop *loop = &app->loop;
    if (!app->frame.in_window) {
        set_frame_time(app, i, c->time + i * loop->step, loop->step);
        return true;
    }
    app->backend->poll(in);
    bool was_paused = loop->paused;
    if (!bl_controls_apply(app, in))
        return false;
    if (i == 0) /* the first frame is exactly at --time, as headless (a pause there holds it) */
        loop->start = loop->last = bl_now();
    if (loop->paused && !was_paused)
        loop->paused_at = bl_now();
    if (!loop->paused && was_paused)
        loop->paused_total += bl_now() - loop->paused_at;
    if (in->drag_dx != 0 || in->drag_dy != 0 || in->scroll != 0)
        bl_camera_orbit(&app->camera, (float)in->drag_dx * 0.005f, (float)in->drag_dy * 0.005f,
                        powf(0.9f, (float)in->scroll));
    /* The mouse in output pixels: the window shows the frame scaled to its size. */
    app->frame.has_cursor = in->window_width > 0 && in->window_height > 0 && in->mouse_x >= 0 && in->mouse_y >= 0 &&
                            in->mouse_x < in->window_width && in->mouse_y < in->window_height;
    if (app->frame.has_cursor) {
        app->frame.cursor[0] = (float)(in->mouse_x * c->width / in->window_width);
        app->frame.cursor[1] = (float)(in->mouse_y * c->height / in->window_height);
    }
    double now = loop->paused ? loop->paused_at : bl_now();
    /* The first frame's step is the headless one too, so frame 0 is the same frame anywhere. */
    set_frame_time(app, i, i == 0 ? c->time : c->time + (now - loop->start - loop->paused_total),
                   i == 0         ? 1.0 / 60.0
                   : loop->paused ? 0.0
                                  : now - loop->last);
    return true;
}

/* The frame's update: the Flybox or gamepad polled (its stick orbits unless the sample steers
 * itself), then the sample's own. */
static void frame_update(bl_app *app)
{
    app->frame.frame_ms = app->loop.frame_ms;
    if (app->cli.flybox || app->cli.gamepad) {
        bl_input_poll(&app->frame.input);
        const bl_input_state *d = &app->frame.input;
        /* The stick orbits; lever 1 pushed forward flies in, lever 2 out; both at rest: still. */
        if (!app->sample->own_input && d->connected)
            bl_camera_orbit(&app->camera, -0.03f * d->x, 0.02f * d->y,
                            1.0f - 0.02f * (bl_lever_throttle(d->lever1) - bl_lever_throttle(d->lever2)));
    }
    app->frame.samples_across = bl_footprint(&app->cli); /* what the frame's level of detail is chosen for */
    app->sample->update(&app->frame);
}

/* After the passes: a Ctrl+click's pixel history, and headless --hud into the image itself. */
static void frame_inspect(bl_app *app, const bl_input *in)
{
    const bl_cli *c = &app->cli;
    bool clicked = app->frame.in_window && in->pick && in->window_width > 0 && in->window_height > 0;
    if (clicked) {
        int x = (int)(in->pick_x * c->width / in->window_width), y = (int)(in->pick_y * c->height / in->window_height);
        app->pick_pixel[0] = x < 0 ? 0 : x >= c->width ? c->width - 1 : x;
        app->pick_pixel[1] = y < 0 ? 0 : y >= c->height ? c->height - 1 : y;
    }
    bool asked = app->frame.in_window && app->pick_asked; /* --pixel, or a live link's */
    if (asked) {
        app->pick_asked = false;
        for (int k = 0; k < 2; k++) {
            int size = k ? c->height : c->width;
            app->pick_pixel[k] = app->pick_pixel[k] >= size ? size - 1 : app->pick_pixel[k];
        }
    }
    /* The marked pixel's history follows what the frame shows: made again when the method, the pass
     * it stops at or a pass's blend changes (the table listed passes 1-2 after pass 7 was chosen). */
    unsigned shown = (unsigned)app->frame.method * 131u + (unsigned)(app->stop + 1) * 7u;
    for (int k = 0; k < BL_MAX_PASSES; k++)
        if (app->cli.blend[k].on)
            shown = shown * 31u + (unsigned)k + app->cli.blend[k].equation * 3u + app->cli.blend[k].src * 5u +
                    app->cli.blend[k].dst * 7u;
    if (clicked || asked || (app->picked && shown != app->pick_shown)) {
        app->picked = bl_step_pixel(app, app->pick_pixel[0], app->pick_pixel[1], &app->pick_text, &app->pick_full,
                                    &app->pick_cells) == 0;
        app->pick_shown = shown;
    }
    if (app->loop.hud && !app->frame.in_window) {
        bl_run_view view;
        bl_run_view_of(app, &view);
        bl_overlay_draw(&view, app->frame.target_fbo, c->width, c->height);
    }
}

/* In a window: the frame (or with T the shown pass's term alone, as --step writes it), the HUD over
 * it, swapped. False on a GL error (a resized or minimised window). */
static bool frame_present(bl_app *app, const bl_input *in)
{
    if (!app->frame.in_window)
        return true;
    const bl_cli *c = &app->cli;
    const bl_target *shown = bl_truth_view_shown(app);
    if (!shown)
        shown = app->show_term && app->stop >= 0 ? bl_step_term(app) : NULL;
    app->backend->present(shown ? shown->fbo : app->frame.target_fbo, c->width, c->height);
    if (app->loop.hud && !(app->backend->panel && app->backend->panel())) { /* the panel, or the HUD's text */
        bl_run_view view;
        bl_run_view_of(app, &view);
        bl_overlay_draw(&view, 0, in->window_width, in->window_height);
    }
    app->backend->swap();
    return bl_gl_check(app->sample->name);
}

/* One frame: input, update, render, present; false when the loop is over (loop.status says how). */
static bool frame_once(void *ctx)
{
    bl_app *app = ctx;
    bl_frame_loop *loop = &app->loop;
    if (loop->frames && loop->index >= loop->frames)
        return false;
    bl_input in = {0};
    if (!frame_input(app, loop->index++, &in))
        return false;
    double t0 = bl_now();
    frame_update(app);
    bool ok = bl_truth_view_step(app) && bl_render_frame(app, NULL);
    if (ok)
        frame_inspect(app, &in);
    ok = ok && frame_present(app, &in);
    /* In a browser the frame's GL runs after it returns, in the GPU's process: the time from one
     * frame's start to the next is what a frame costs there, not the time to issue its calls. */
    loop->frame_ms =
        1000.0 * (app->backend->run_loop && loop->frame_began > 0 ? t0 - loop->frame_began : bl_now() - t0);
    loop->frame_began = t0;
    loop->last = bl_now();
    /* In a window too: every frame shown goes into an animated --out. */
    ok = ok && (!bl_image_is_animation(app->cli.out) || bl_frame_add_to_animation(app));
    if (ok && loop->screenshot_due) /* F12, pressed before this frame: the frame as shown */
        bl_frame_screenshot(app);
    loop->screenshot_due = false;
    if (!ok)
        loop->status = 1;
    return ok;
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

/* Whether a run is under way (for a library that ends the process from inside it), and its step
 * directory as the user named it. (What a run says: report.c.) */
static struct {
    const char *step_dir;
    bool running;
} errors;

/* A failed run takes back what it made: a step directory, its files, temporary files. */
static int fail(int status)
{
    bl_file_cleanup_run();
    errors.running = false;
    return status;
}

/* A library that calls exit() in the middle of a run (Xlib's default handler when the display goes)
 * still takes back what the run made, and says so in a line of ours. */
static void on_exit_during_run(void)
{
    if (!errors.running)
        return;
    errors.running = false;
    fflush(stdout);
    fprintf(stderr, "%s: the run was ended from inside a library before it finished: nothing written\n",
            bl_report_name());
    bl_file_cleanup_run();
}

/* A run that succeeded keeps its files; what it printed must have reached standard output (a full
 * disk, a closed pipe), or it did not succeed. The outputs go in place together after the last
 * thing that can fail; their paths are printed once they are there, and if that fails too they
 * are taken back. */
static int finish(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        bl_error("cannot write to standard output: %s", strerror(errno ? errno : EIO));
        return fail(1);
    }
    char err[4800];
    if (!bl_file_place_all(err, sizeof err)) {
        bl_error("%s", err);
        return fail(1);
    }
    fputs(bl_file_announcements(), stdout);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        int why = errno ? errno : EIO;
        bl_file_take_back_all();
        bl_error("cannot write to standard output: %s (nothing was replaced)", strerror(why));
        return fail(1);
    }
    const char *carried = bl_file_settle_all();
    if (carried)
        bl_note("%s: kept %s, saved there during the run", errors.step_dir, carried);
    bl_file_cleanup_keep_all();
    errors.running = false;
    return 0;
}

/* The run's one state: static, as the browser's frame loop outlives bl_run's call. */
static bl_app run;

/* After the frames (or instead of them, when setting up failed): the outputs, then everything
 * taken down. Returns the run's exit status. */
static int end_run(int status, bool outputs)
{
    bl_app *app = &run;
    char err[512];
    if (status == 0 && outputs && (app->cli.step_dir || app->cli.has_pixel)) /* --pixel alone: no files */
        status = bl_step_write(app, app->cli.step_dir ? app->step_staging : NULL, NULL, NULL, NULL);
    if (status == 0 && outputs)
        status = bl_run_outputs(app);
    /* -v: the last frame's HUD, each of its lines as one of ours: with --hud all that it drew,
     * else the sample's own line. */
    char hud[1536];
    const char *line = NULL;
    if (status == 0 && outputs && app->cli.verbose && app->cli.hud) {
        bl_run_view view;
        bl_run_view_of(app, &view);
        line = bl_overlay_text(&view, hud, sizeof hud);
    } else if (status == 0 && outputs && app->cli.verbose && app->sample->hud_text) {
        line = app->sample->hud_text();
    }
    for (const char *at = line; at && *at;) {
        const char *end = strchr(at, '\n');
        int length = end ? (int)(end - at) : (int)strlen(at);
        bl_note("HUD: %.*s", length, at);
        at = end ? end + 1 : at + length;
    }
    if (app->initialised)
        app->sample->cleanup();
    if (app->animation) /* a run that ended before writing it */
        bl_animation_end(app->animation, false, err, sizeof err);
    bl_controls_attach(NULL);
    bl_image_free(&app->reference);
    bl_text_free(&app->pick_text);
    bl_text_free(&app->pick_full);
    bl_text_free(&app->pick_cells);
    bl_step_term_free(app);
    bl_truth_view_free(app);
    bl_hud_cleanup();
    bl_render_drop_targets(app);
    bl_accumulator_free(&app->supersampled);
    if (app->accumulate_program)
        glDeleteProgram(app->accumulate_program), glDeleteVertexArrays(1, &app->accumulate_vao);
    app->backend->close();
    bl_input_close();
    return status ? fail(status) : finish();
}

/* The browser's loop ended (a dump's frames are done, or an error): the outputs, then the backend
 * hears how it ended (the page is told). */
static void frame_loop_done(void *ctx)
{
    (void)ctx;
    int status = end_run(run.loop.status, true);
    if (run.backend->finished)
        run.backend->finished(status);
}

/* What the command line gave the frame: the sample's check and its init both see it. */
static void what_was_given(bl_app *app)
{
    const bl_cli *c = &app->cli;
    app->frame.light_given = c->has_light;
    app->frame.view_given = c->has_eye || c->has_look;
    app->frame.input_given = c->flybox || c->gamepad;
}

/* The frame the first draw sees: camera, light, size, method and time from the command line or
 * the sample's defaults. */
static void first_frame(bl_app *app)
{
    const bl_sample *s = app->sample;
    const bl_cli *c = &app->cli;
    app->stop = c->stop_pass;
    app->option = -1;
    app->frame.method = c->method >= 0 ? c->method : 0;
    bl_camera_init(&app->camera, c->has_eye ? c->eye : s->eye, c->has_look ? c->look : s->look,
                   (float)c->width / (float)c->height);
    app->frame.camera = &app->camera;
    memcpy(app->frame.light, c->has_light ? c->light : s->light, sizeof app->frame.light);
    what_was_given(app);
    app->frame.in_window = app->backend->has_window && !c->headless;
    app->frame.width = c->width, app->frame.height = c->height, app->frame.samples_across = 1,
    app->frame.output_scale = 1;
    set_frame_time(app, 0, c->time, 1.0 / 60.0);
}

/* What needs no context: --help, --version, the lists. -1: none of them, go on. */
static int answer_queries(const bl_sample *s, const bl_cli *c)
{
    if (c->help)
        bl_cli_print_help(s, s->name);
    else if (c->version)
        printf("%s %s\n", s->name, BL_VERSION);
    else if (c->list_methods || c->list_passes)
        bl_app_print_lists(s, c);
    else
        return -1;
    return finish();
}

/* Everything before the first frame: paths, the reference, input devices, the backend, the
 * sample's init. 0, or the exit status of a run that cannot start (it said why). */
static int start_run(bl_app *app)
{
    const bl_sample *s = app->sample;
    const bl_cli *c = &app->cli;
    char err[512];
    bl_file_cleanup_on_signals(); /* from here on, files may be made: a signal takes them back */
    bl_limits_on_faults(s->name); /* and a fault (the GL driver's, short of memory) says so, in one line */
    static bool registered;
    if (!registered)
        registered = atexit(on_exit_during_run) == 0;
    errors.running = true, errors.step_dir = c->step_dir;
    what_was_given(app); /* a usage error is exit 2 whatever backend or device would run */
    if (s->check && !s->check(&app->frame))
        return fail(2);
    if (!bl_limits_check(c->width, c->height, c->samples, c->supersample > 1 || c->bench, err, sizeof err)) {
        bl_error("%s", err);
        return fail(1);
    }
    int status = bl_app_check_paths(app);
    if (status)
        return fail(status);
    /* The reference's size from its header, before it is decoded. */
    if (c->compare && !bl_image_read_sized(c->compare, c->width, c->height, &app->reference, err, sizeof err)) {
        bl_error("--compare: %s", err);
        return fail(1);
    }
    const bl_input_config input = {c->flybox, c->flybox_rate, c->deadzone, c->gamepad};
    if ((c->flybox || c->gamepad) && !bl_input_open(&input, err, sizeof err)) {
        bl_error("%s", err);
        bl_image_free(&app->reference);
        return fail(1);
    }
    if (!(app->backend = open_backend(app, &status))) {
        bl_image_free(&app->reference);
        bl_input_close();
        return fail(status);
    }
    first_frame(app);
    if (c->samples > bl_target_max_samples()) { /* known only now: what this context's GL allows */
        if (bl_target_max_samples() > 1)
            bl_error("--samples %d: this GL allows at most %d samples a pixel (GL_MAX_SAMPLES)", c->samples,
                     bl_target_max_samples());
        else
            bl_error("--samples %d: this GL has no multisampling (GL_MAX_SAMPLES is 1)", c->samples);
        return end_run(2, false);
    }
    /* A count the GL rounds (llvmpipe gives 4 for 2) would be labelled with the number asked and
     * drawn with another: refused, naming the count it gives. */
    for (int m = 0; m < s->method_count && c->samples > 1; m++) {
        if (c->method >= 0 && m != c->method)
            continue;
        int given = bl_target_samples_given(s->methods[m].target_format, c->samples);
        if (given != c->samples) {
            bl_error("--samples %d: this GL multisamples %d samples a pixel, not %d (GL_RENDERBUFFER_SAMPLES): "
                     "ask for %d",
                     c->samples, given, c->samples, given);
            return end_run(2, false);
        }
    }
    if (!bl_render_target(app, app->frame.method) || !bl_hud_init()) {
        bl_error("cannot set up rendering");
        return end_run(1, false);
    }
    if (!s->init(&app->frame)) {
        if (!bl_report_said())
            bl_error("initialisation failed");
        return end_run(bl_report_usage() ? 2 : 1, false);
    }
    app->initialised = true;
    if (!bl_gl_check(s->name)) {
        bl_error("GL error during initialisation");
        return end_run(1, false);
    }
    if (app->backend->allows && !app->backend->allows(c->bench, err, sizeof err)) {
        bl_error("%s", err);
        return end_run(2, false);
    }
    /* Last of the checks: what the run was given (files, devices) is said first when it is wrong. */
    if (!app->frame.in_window && !bl_app_writes_something(app)) {
        bl_error("nothing to write: %s, so give --out FILE, --step DIR, --pixel X,Y, --bench or --compare REF",
                 c->headless ? "--headless shows no frame" : "no display to show the frame on");
        return end_run(2, false);
    }
    return 0;
}

int bl_run(const bl_sample *s, int argc, char **argv)
{
    bl_report_begin(s->name);
    keep_frame_memory();
    run = (bl_app){.sample = s};
    bl_app *app = &run;
    char err[512];
    if (bl_cli_parse(s, argc, argv, &app->cli, err, sizeof err) == BL_CLI_USAGE_ERROR) {
        bl_error("%s", err);
#ifdef __EMSCRIPTEN__
        if (strstr(err, "unknown option")) /* a page's unknown query key: the list it takes, for the page to show */
            bl_cli_print_page_keys(s);
#endif
        return 2;
    }
    int status = answer_queries(s, &app->cli);
    if (status >= 0)
        return status;
    if ((status = start_run(app)))
        return status;
    if (app->cli.bench)
        return end_run(bl_bench_run(app), false);
    /* --pixel in a window or on a page: the pixel marked from the first frame, its history shown, as
     * a click would (and printed again at the end, as headless). */
    app->pick_asked = app->cli.has_pixel;
    memcpy(app->pick_pixel, app->cli.pixel, sizeof app->pick_pixel);
    begin_frames(app);
    if (app->backend->started)
        app->backend->started();
    if (app->backend->run_loop) /* the browser's: this call does not return */
        app->backend->run_loop(frame_once, frame_loop_done, app);
    while (frame_once(app))
        ;
    return end_run(app->loop.status, true);
}
