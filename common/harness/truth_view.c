/* The difference view (D in a window, a switch on the page): |frame - truth| at the view, time and
 * options the frame has, scaled so that one 8-bit step shows, with its PSNR. The truth is the
 * sample's reference at its N x N samples a pixel (the bench's), rendered a few jittered frames a
 * display frame, within a budget of time, so the window and the page stay responsive while it
 * grows; the difference is shown against the truth so far, and said to be so. It is rendered again
 * when the view, the time, an option or the size changes: turning the view on pauses the clock. */
#include "render.h"
#include "sample.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "harness_shaders.h"
#include "shader.h"

enum { SCALE = 32 };        /* 1/255 shows as 32/255 */
#define BUDGET_SECONDS 0.04 /* of truth a display frame: the window keeps some 20 frames a second */

static int reference_method(const bl_sample *s)
{
    for (int i = 0; i < s->method_count; i++)
        if (s->methods[i].reference)
            return i;
    return 0;
}

static unsigned mix(unsigned h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 16777619u; /* FNV-1a */
    return h;
}

/* What the truth depends on: the camera, the time, the size, the samples, every option's value. */
static unsigned truth_key(const bl_app *app)
{
    const bl_sample *s = app->sample;
    unsigned h = 2166136261u;
    h = mix(h, app->camera.view_projection, sizeof app->camera.view_projection);
    h = mix(h, &app->frame.time, sizeof app->frame.time);
    h = mix(h, &app->cli.width, sizeof app->cli.width);
    h = mix(h, &app->cli.height, sizeof app->cli.height);
    h = mix(h, &app->cli.samples, sizeof app->cli.samples);
    h = mix(h, app->frame.light, sizeof app->frame.light);
    for (int i = 0; i < s->option_count; i++) {
        const bl_option *o = &s->options[i];
        size_t n = o->type == BL_OPTION_INT || o->type == BL_OPTION_CHOICE ? sizeof(int)
                   : o->type == BL_OPTION_FLOAT                            ? sizeof(float)
                   : o->type == BL_OPTION_FLOATS                           ? sizeof(float) * (size_t)o->count
                   : o->type == BL_OPTION_FLAG                             ? sizeof(bool)
                                                                           : 0;
        h = mix(h, o->value, n);
    }
    return h;
}

void bl_truth_view_toggle(bl_app *app)
{
    bl_truth_view *v = &app->truth_view;
    v->on = !v->on;
    v->key = 0, v->psnr = NAN;
    if (v->on && !app->loop.paused) { /* a truth for a moving frame would never be whole */
        app->loop.paused = true;
        app->loop.paused_at = bl_now();
    }
}

/* PSNR over RGB clamped to [0, 1], as the bench's metrics (image_oiio.cpp), in C: a page has no
 * OpenImageIO. Infinite for equal images. */
static double psnr_of(const bl_image *a, const bl_image *b)
{
    double sum = 0;
    size_t n = (size_t)a->width * a->height;
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) {
            float x = fminf(fmaxf(a->pixels[4 * i + c], 0), 1), y = fminf(fmaxf(b->pixels[4 * i + c], 0), 1);
            sum += (double)(x - y) * (x - y);
        }
    double rmse = sqrt(sum / (3.0 * (double)n));
    return rmse > 1e-6 ? 20 * log10(1 / rmse) : INFINITY;
}

/* A few more of the truth's frames, within the budget: the reference's, then the frame's own method
 * again, so the frame that follows is the frame's. */
bool bl_truth_view_step(bl_app *app)
{
    bl_truth_view *v = &app->truth_view;
    if (!v->on)
        return true;
    unsigned key = truth_key(app);
    int grid = app->sample->bench.truth_grid > 0 ? app->sample->bench.truth_grid : 4;
    if (key != v->key) {
        if (!bl_accumulate_begin(app, &v->truth, grid, grid))
            return false;
        v->key = key, v->psnr = NAN, v->started = bl_now();
    }
    if (v->truth.done == v->truth.total)
        return true;
    int method = app->frame.method, stop = app->stop;
    bool capture = app->capture_blend;
    app->frame.method = reference_method(app->sample), app->stop = -1, app->capture_blend = false;
    app->blend_as_drawn = true; /* the truth is the technique's own, whatever blend a learner tries */
    int samples_across = app->frame.samples_across;
    app->frame.samples_across = grid; /* its level of detail chosen for a sample's pixel */
    app->sample->update(&app->frame);
    bool ok = true;
    for (double t0 = bl_now(); ok && v->truth.done < v->truth.total && bl_now() - t0 < BUDGET_SECONDS;)
        ok = bl_accumulate_add(app, &v->truth, NULL, NULL);
    app->frame.method = method, app->stop = stop, app->capture_blend = capture;
    app->frame.samples_across = samples_across;
    app->blend_as_drawn = false;
    app->sample->update(&app->frame);
    return ok;
}

/* The difference of the frame just rendered from the truth so far, into v->shown; its PSNR once the
 * truth is whole; the words the panel and the page show. */
static bool make_shown(bl_app *app, bl_truth_view *v)
{
    char err[256];
    const bl_cli *c = &app->cli;
    if (!v->program) {
        v->program = bl_program("common/harness/shaders/difference.glsl", shader_difference, shader_fullscreen);
        glGenVertexArrays(1, &v->vao);
    }
    if (v->shown.fbo && (v->shown.width != c->width || v->shown.height != c->height))
        bl_target_destroy(&v->shown);
    if (!v->program || (!v->shown.fbo && !bl_target_create(&v->shown, c->width, c->height, GL_RGBA8, err, sizeof err)))
        return false;
    bl_accumulate_average(app, &v->truth);
    bl_render_reset_state(v->shown.fbo, v->shown.width, v->shown.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(v->program);
    bl_uniform_int(v->program, "u_frame", 0);
    bl_uniform_int(v->program, "u_truth", 1);
    bl_uniform_float(v->program, "u_scale", SCALE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, v->truth.average.color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, bl_render_result(app)->color);
    glBindVertexArray(v->vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    return true;
}

const bl_target *bl_truth_view_shown(bl_app *app)
{
    bl_truth_view *v = &app->truth_view;
    if (!v->on || !v->truth.total || !make_shown(app, v))
        return NULL;
    const bl_sample *s = app->sample;
    int grid = 1;
    while (grid * grid < v->truth.total)
        grid++;
    unsigned frame =
        mix(mix(mix(v->key, &app->frame.method, sizeof(int)), &app->stop, sizeof(int)), &app->cli.samples, sizeof(int));
    if (frame != v->psnr_key)
        v->psnr = NAN;
    if (v->truth.done == v->truth.total && isnan(v->psnr)) {
        v->psnr_key = frame;
        bl_image frame = {0}, truth = {0};
        if (bl_target_read(bl_render_result(app), &frame) && bl_target_read(&v->truth.average, &truth))
            v->psnr = psnr_of(&frame, &truth);
        bl_image_free(&frame);
        bl_image_free(&truth);
    }
    if (v->truth.done < v->truth.total)
        snprintf(v->status, sizeof v->status,
                 "|frame - truth| x %d: computing the truth (%s at %dx%d a pixel), frame %d of %d, %.1f s", SCALE,
                 s->methods[reference_method(s)].name, grid, grid, v->truth.done, v->truth.total,
                 bl_now() - v->started);
    else
        snprintf(v->status, sizeof v->status, "|frame - truth| x %d: PSNR %.2f dB against the truth (%s at %dx%d)",
                 SCALE, v->psnr, s->methods[reference_method(s)].name, grid, grid);
    return &v->shown;
}

void bl_truth_view_free(bl_app *app)
{
    bl_truth_view *v = &app->truth_view;
    bl_accumulator_free(&v->truth);
    bl_target_destroy(&v->shown);
    if (v->program)
        glDeleteProgram(v->program), glDeleteVertexArrays(1, &v->vao);
    *v = (bl_truth_view){0};
}
