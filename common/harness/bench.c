/* --bench (docs/DESIGN.md section 5): a warm-up, then timed frames each ended with glFinish, per-pass
 * GPU time (timer queries) and covered fragments (occlusion queries), and the frame's error against
 * the truth: the reference method supersampled (N x N jittered frames a pixel, N the sample's), its
 * own convergence measured against 2N x 2N. With --method all every method is a row, and so are
 * the article's method multisampled (--samples 2, 4, 8 as the GL allows) and the reference at 2 x 2
 * (brute force), for the speed against error frontier, and the sample's sweep. The pieces: plan the
 * rows, render the truths, time each row, then print and write what they measured. */
#include "render.h"
#include "sample.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "files.h"
#include "json.h"
#include "progress.h"
#include "room.h"
#include "image.h"
#include "shader.h"
#include "texture.h"
#include "harness_shaders.h"

/* What the bench explains a frame by, measured at the bench's size in the same run:
 * - the time one fragment costs, from full-screen textured passes each ended with glFinish:
 *   the fill-rate bound of a frame is its fragments (occlusion queries) times this;
 * - the time one vertex and one triangle cost beyond that, from closed meshes (a knot, as the
 *   room's logo is, half its triangles facing away and culled) drawn through the room's lit program:
 *   one of 32768 triangles collapsed to a point (every vertex shaded, no triangle with an area)
 *   gives a vertex's cost; then the same knot and one of 512 triangles over the same third of the
 *   target (near enough the same fragments, counted and charged at a fragment's cost), whose difference
 *   less the vertices' gives a submitted triangle's. The geometry bound of a pass is what it submits
 *   times these.
 * Frame = fill + geometry + what neither explains (draw calls, state, clears, waits). */
typedef struct calibration {
    double ms_per_fragment, fullscreen_pass_ms, ms_per_vertex, ms_per_triangle;
    double ms_per_lit_fragment; /* the same full-screen pass through the room's lit program */
} calibration;

/* Draws mesh (or, without one, the full-screen triangle) repeatedly; milliseconds a draw, the best
 * of three runs (a shared machine's noise only ever adds). */
static double time_draws_once(const bl_mesh *mesh, GLuint fragments_query, unsigned long long *fragments)
{
    enum { DRAWS = 8 };
    if (mesh)
        bl_mesh_draw(mesh);
    else
        glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish(); /* once to warm up */
    if (fragments)
        glBeginQuery(GL_SAMPLES_PASSED, fragments_query); /* counts the fragments that pass */
    double t0 = bl_now();
    for (int i = 0; i < DRAWS; i++)
        if (mesh)
            bl_mesh_draw(mesh);
        else
            glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    double ms = 1000.0 * (bl_now() - t0) / DRAWS;
    if (fragments) {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 n = 0;
        glGetQueryObjectui64v(fragments_query, GL_QUERY_RESULT, &n);
        *fragments = n / DRAWS;
    }
    return ms;
}

static double time_draws(const bl_mesh *mesh, GLuint fragments_query, unsigned long long *fragments)
{
    double best = INFINITY;
    for (int run = 0; run < 3; run++)
        best = fmin(best, time_draws_once(mesh, fragments_query, fragments));
    return best;
}

static void calibrate_fill(bl_app *app, GLuint tex, calibration *c)
{
    bl_target *t = bl_render_target(app, 0);
    GLuint program = bl_program("common/harness/shaders/fill.glsl", shader_fill, shader_fullscreen), vao;
    if (!t || !program)
        return;
    glGenVertexArrays(1, &vao);
    bl_render_reset_state(t->fbo, t->width, t->height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program);
    bl_uniform_int(program, "u_texture", 0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glBindVertexArray(vao);
    c->fullscreen_pass_ms = time_draws(NULL, 0, NULL);
    c->ms_per_fragment = c->fullscreen_pass_ms / ((double)t->width * t->height);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
}

static bl_mesh knot(int segments, int sides)
{
    bl_mesh_data d = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, segments, sides);
    bl_mesh m = bl_mesh_upload(&d, false);
    bl_mesh_data_free(&d);
    return m;
}

static void calibrate_geometry(bl_app *app, GLuint tex, calibration *c)
{
    bl_target *t = bl_render_target(app, 0);
    bl_lit lit;
    if (!t || !bl_lit_init(&lit))
        return;
    bl_mesh fine = knot(256, 32), coarse = knot(32, 4); /* 16384 and 256 triangles */
    bl_mesh_data d = bl_mesh_grid((float[]){-1, -1, 0}, (float[]){2, 0, 0}, (float[]){0, 2, 0}, 1, 1, (float[]){8, 8});
    bl_mesh screen = bl_mesh_upload(&d, false);
    bl_mesh_data_free(&d);
    GLuint query;
    glGenQueries(1, &query);
    bl_render_reset_state(t->fbo, t->width, t->height);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LEQUAL); /* every repeat draws again */
    mat4 view_projection, point = GLM_MAT4_ZERO_INIT, identity = GLM_MAT4_IDENTITY_INIT;
    bl_lit_begin(&lit, (float *)identity, (float[]){0, 0, 3});
    bl_lit_draw(&lit, &screen, tex, NULL, NULL, 1.0f);
    c->ms_per_lit_fragment = time_draws(&screen, 0, NULL) / ((double)t->width * t->height);
    glm_scale_make(view_projection, (vec3){0.8f / ((float)t->width / (float)t->height), 0.8f, 0.4f});
    point[3][3] = 1; /* every vertex at the origin: shaded, and no triangle with an area */
    bl_lit_begin(&lit, (float *)view_projection, (float[]){0, 0, 3});
    bl_lit_draw(&lit, &fine, tex, (float *)point, NULL, 1.0f);
    double collapsed = time_draws(&fine, 0, NULL);
    unsigned long long fine_fragments = 0, coarse_fragments = 0;
    bl_lit_draw(&lit, &fine, tex, NULL, NULL, 1.0f);
    double fine_ms = time_draws(&fine, query, &fine_fragments),
           coarse_ms = time_draws(&coarse, query, &coarse_fragments);
    int more_triangles = (fine.index_count - coarse.index_count) / 3;
    if (fine.vertex_count && more_triangles > 0) {
        c->ms_per_vertex = collapsed / fine.vertex_count;
        double beyond = fine_ms - coarse_ms - (fine.vertex_count - coarse.vertex_count) * c->ms_per_vertex -
                        ((double)fine_fragments - (double)coarse_fragments) * c->ms_per_fragment;
        c->ms_per_triangle = beyond > 0 ? beyond / more_triangles : 0;
    }
    glDeleteQueries(1, &query);
    bl_mesh_destroy(&fine);
    bl_mesh_destroy(&coarse);
    bl_mesh_destroy(&screen);
    bl_lit_cleanup(&lit);
    glDepthFunc(GL_LESS);
}

static calibration calibrate(bl_app *app)
{
    calibration c = {0};
    bl_pixels noise = bl_pixels_new(64, 64);
    bl_fill_noise(&noise, (float[]){0.5f, 0.5f, 0.5f, 1}, 0.3f, 4, 3);
    GLuint tex = bl_texture_from_pixels(&noise, GL_REPEAT);
    bl_pixels_free(&noise);
    calibrate_fill(app, tex, &c);
    calibrate_geometry(app, tex, &c);
    glDeleteTextures(1, &tex);
    return c;
}

/* ---- what is timed: a row a method, in a setting ---- */

enum { SETTINGS_MAX = BL_MAX_SWEEP * BL_MAX_SWEEP_VARIANTS };
enum { ROWS_MAX = BL_MAX_METHODS + SETTINGS_MAX + 8, TRUTHS_MAX = SETTINGS_MAX + 4 };

/* A sweep's settings: each value once per variant (once where it names none). */
static int sweep_variants(const bl_sweep *sw)
{
    int n = 0;
    while (n < BL_MAX_SWEEP_VARIANTS && sw->variants[n])
        n++;
    return n ? n : 1;
}
static int sweep_settings(const bl_sweep *sw)
{
    return (sw->count < BL_MAX_SWEEP ? sw->count : BL_MAX_SWEEP) * sweep_variants(sw);
}
static double sweep_value(const bl_sweep *sw, int setting) { return sw->values[setting / sweep_variants(sw)]; }
static void sweep_apply(const bl_sweep *sw, int setting)
{
    sw->apply(sweep_value(sw, setting), setting % sweep_variants(sw));
}
/* "8", "0.5 bicubic" */
static const char *sweep_label(const bl_sweep *sw, int setting, char *buf, size_t len)
{
    const char *variant = sw->variants[0] ? sw->variants[setting % sweep_variants(sw)] : NULL;
    snprintf(buf, len, "%g%s%s", sweep_value(sw, setting), variant ? " " : "", variant ? variant : "");
    return buf;
}

typedef struct bench_row {
    int method, sweep;        /* the sweep's setting, or -1 */
    int samples, supersample; /* --samples and --supersample it is rendered with */
    int against;              /* the method whose truth it is compared with */
    int frames;
    double min_ms, p5_ms, median_ms, p95_ms;
    double gpu_ms[BL_MAX_PASSES], wall_ms[BL_MAX_PASSES];
    unsigned long long fragments_drawn[BL_MAX_PASSES]; /* fragments that passed, by occlusion query */
    int pass_count;
    bool has_error, has_own_error, has_edges_error;
    bl_metrics error; /* against the truth */
    /* against the truth's samples reading textures at the pixel's footprint: its error with the
     * texture filter's part left out (its edges, and its own approximation) */
    bl_metrics edges_error;
    bl_metrics own_error; /* against its reference rendered alike (the same samples a pixel): the
                           * technique's approximation alone, the aliasing both share left out */
    double fill_bound_ms, geometry_bound_ms;
    bl_geometry_count geometry[BL_MAX_PASSES]; /* what each pass submits a frame */
    char detail[BL_MAX_PASSES][64];            /* the sample's pass_detail, of the last timed frame */
    double update_ms; /* the sample's update(): its CPU work a frame (per-vertex Fresnel, emboss shifts, ...) */
} bench_row;

/* A truth: a method (the reference, or the one another method is compared with) in a sweep's
 * setting, at grid x grid samples a pixel. */
typedef struct bench_truth {
    int method, sweep;
    bl_image image;
    double ms;            /* the time it took to render */
    bool has_convergence; /* against 2 grid x 2 grid, for the sample's own reference */
    bl_metrics convergence;
    bool has_scale; /* against the truth at twice the size reduced 2 x 2: the same image at any size */
    bl_metrics scale;
    /* The same samples reading textures at the output pixel's footprint, and how far that is from
     * the truth: the part of an error that is the texture filter's. */
    bool has_pixel_footprint;
    bl_image pixel_image;
    bl_metrics pixel_footprint;
} bench_truth;

typedef struct bench {
    bl_app *app;
    calibration cal;
    int grid; /* the truth's N: N x N samples a pixel */
    bench_row rows[ROWS_MAX];
    int count;
    bench_truth truths[TRUTHS_MAX];
    int truth_count;
} bench;

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int reference_method(const bl_sample *s)
{
    for (int i = 0; i < s->method_count; i++)
        if (s->methods[i].reference)
            return i;
    return -1;
}

/* What method is compared with: its own "against" (03's multipass_2x against singlepass_2x, the
 * same arithmetic in one pass), else the reference. */
static int against_method(const bl_sample *s, int method)
{
    const char *name = s->methods[method].against;
    for (int i = 0; name && i < s->method_count; i++)
        if (!strcmp(s->methods[i].name, name))
            return i;
    return reference_method(s);
}

static void add_row(bench *b, int method, int sweep, int samples, int supersample)
{
    if (b->count == ROWS_MAX)
        return;
    b->rows[b->count++] = (bench_row){.method = method,
                                      .sweep = sweep,
                                      .samples = samples,
                                      .supersample = supersample,
                                      .against = against_method(b->app->sample, method)};
}

/* The rows: the method asked for, or every method; with every method, the article's (the first)
 * multisampled at each count the GL allows and the reference at 2 x 2, the frontier's points that
 * cost more for less error; then the sample's sweep. */
static void plan_rows(bench *b)
{
    const bl_sample *s = b->app->sample;
    const bl_cli *c = &b->app->cli;
    if (c->method >= 0) {
        add_row(b, c->method, -1, c->samples, c->supersample);
        return;
    }
    for (int m = 0; m < s->method_count; m++)
        add_row(b, m, -1, c->samples, c->supersample);
    if (c->samples == 1 && c->supersample == 1) {
        GLenum format = s->methods[0].target_format;
        for (int n = 2, last = 1; n <= 8 && n <= bl_target_max_samples(); n *= 2) {
            int given = bl_target_samples_given(format, n); /* each count the GL really has, once */
            if (given > last)
                add_row(b, 0, -1, given, 1);
            last = given > last ? given : last;
        }
        if (reference_method(s) >= 0 && b->grid > 2)
            add_row(b, reference_method(s), -1, 1, 2);
    }
    const bl_sweep *sw = s->bench.sweep;
    for (int v = 0; sw && v < sweep_settings(sw); v++)
        add_row(b, sw->method, v, c->samples, c->supersample);
}

/* --pass NAME with --method all: each method stops after its pass of that name. */
static void stop_for(bl_app *app, int method)
{
    if (!app->cli.stop_pass_name)
        return;
    int passes[BL_MAX_PASSES], n = bl_method_passes(app->sample, method, passes);
    for (int k = 0; k < n; k++)
        if (!strcmp(app->sample->passes[passes[k]].name, app->cli.stop_pass_name))
            app->stop = k;
}

/* The run rendered with samples and supersample from here on: the targets made again for another
 * count of samples. */
static void set_quality(bl_app *app, int samples, int supersample)
{
    if (app->cli.samples != samples) {
        bl_render_drop_targets(app);
        app->cli.samples = samples;
    }
    app->cli.supersample = supersample;
    app->frame.samples_across = bl_footprint(&app->cli);
}

/* ---- the truths ---- */

/* The progress of the truth's frames, counted over all the renders it takes. */
typedef struct truth_progress {
    bl_progress progress;
    int before; /* frames of the renders already done */
} truth_progress;

static bool truth_step(void *ctx, int done, int total)
{
    truth_progress *t = ctx;
    bl_progress_step(&t->progress, t->before + done);
    t->before += done == total ? total : 0;
    return true;
}

/* The frame at grid x grid samples a pixel, each at 1 / footprint of a pixel (grid: the truth; 1: at
 * the pixel's), at the run's size times scale (1, or 2 for the truth's scale check: every target
 * made anew at that size, and the sample's update() told of it), into out. */
static bool truth_image(bl_app *app, int grid, int footprint, int scale, truth_progress *progress, bl_image *out)
{
    bl_cli *c = &app->cli;
    int width = c->width, height = c->height;
    if (scale != 1) {
        bl_render_drop_targets(app);
        c->width *= scale, c->height *= scale;
        app->frame.width = c->width, app->frame.height = c->height, app->frame.output_scale = scale;
    }
    app->frame.samples_across = footprint; /* its level of detail chosen for a sample's pixel */
    app->sample->update(&app->frame);
    app->blend_as_drawn = true; /* the truth is the technique's own, whatever --blend changed */
    bool ok = bl_render_truth(app, grid, footprint, progress ? truth_step : NULL, progress) &&
              bl_target_read(bl_render_result(app), out);
    app->blend_as_drawn = false;
    if (scale != 1) {
        bl_render_drop_targets(app);
        c->width = width, c->height = height;
        app->frame.width = width, app->frame.height = height, app->frame.output_scale = 1;
        app->sample->update(&app->frame); /* what depends on the size, as it was */
    }
    return ok;
}

/* The image of scale x scale pixels averaged into one (a box). */
static bool box_reduce(const bl_image *big, int scale, bl_image *out)
{
    int w = big->width / scale, h = big->height / scale, ch = big->channels;
    if (!bl_image_alloc(out, w, h, ch))
        return false;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < ch; k++) {
                double sum = 0;
                for (int dy = 0; dy < scale; dy++)
                    for (int dx = 0; dx < scale; dx++)
                        sum += bl_image_at(big, scale * x + dx, scale * y + dy)[k];
                bl_image_at(out, x, y)[k] = (float)(sum / (scale * scale));
            }
    return true;
}

/* The truth of method in setting sweep: grid x grid samples a pixel. For the sample's reference in
 * its own setting, two checks that it is the scene's box-filtered image and not the pixel grid's:
 * its convergence (against 2 grid x 2 grid, each read at its own footprint) and its scale (against
 * the truth at twice the size, 2 x 2 averaged into one). NULL when it cannot be rendered. */
static const bench_truth *truth_of(bench *b, int method, int sweep)
{
    bl_app *app = b->app;
    for (int i = 0; i < b->truth_count; i++)
        if (b->truths[i].method == method && b->truths[i].sweep == sweep)
            return &b->truths[i];
    if (method < 0 || b->truth_count == TRUTHS_MAX)
        return NULL;
    bench_truth *t = &b->truths[b->truth_count];
    *t = (bench_truth){.method = method, .sweep = sweep};
    bool checks = sweep < 0 && method == reference_method(app->sample);
    int saved_samples = app->cli.samples, saved_supersample = app->cli.supersample;
    set_quality(app, 1, 1);
    app->stop = app->cli.stop_pass;
    stop_for(app, method);
    app->frame.method = method;
    truth_progress progress = {0};
    char what[200];
    /* The checks: 2N x 2N, N x N at 4 x the pixels, N x N at the pixel's footprint. */
    int frames = b->grid * b->grid * (checks ? 1 + 4 + 4 + 1 : 1);
    snprintf(what, sizeof what, "the truth (%s at %dx%d samples a pixel%s): frame", app->sample->methods[method].name,
             b->grid, b->grid, checks ? ", and its checks" : "");
    bl_progress_begin(&progress.progress, app->sample->name, what, frames);
    double t0 = bl_now();
    bl_image finer = {0}, larger = {0}, reduced = {0};
    bool ok = truth_image(app, b->grid, b->grid, 1, &progress, &t->image);
    t->ms = 1000.0 * (bl_now() - t0);
    char err[256];
    if (ok && checks) {
        t->has_convergence = truth_image(app, 2 * b->grid, 2 * b->grid, 1, &progress, &finer) &&
                             bl_image_compare(&t->image, &finer, &t->convergence, err, sizeof err);
        t->has_scale = truth_image(app, b->grid, b->grid, 2, &progress, &larger) && box_reduce(&larger, 2, &reduced) &&
                       bl_image_compare(&t->image, &reduced, &t->scale, err, sizeof err);
        /* The texture filter's part: the same samples, each reading textures at the pixel's footprint
         * (the pixel grid's filter, averaged). Each row is measured against it too (edges_error). */
        t->has_pixel_footprint = truth_image(app, b->grid, 1, 1, &progress, &t->pixel_image) &&
                                 bl_image_compare(&t->pixel_image, &t->image, &t->pixel_footprint, err, sizeof err);
    }
    bl_progress_end(&progress.progress);
    set_quality(app, saved_samples, saved_supersample);
    bl_image_free(&finer);
    bl_image_free(&larger);
    bl_image_free(&reduced);
    if (!ok || !t->image.pixels) {
        bl_image_free(&t->image);
        bl_image_free(&t->pixel_image);
        return NULL;
    }
    b->truth_count++;
    return t;
}

/* ---- timing one row ---- */

static bool timed_frames(bl_app *app, bench_row *r, double **ms_out, int *n_out)
{
    const bl_cli *c = &app->cli;
    bl_pass_timing timing;
    glGenQueries(BL_MAX_PASSES, timing.time_query);
    glGenQueries(BL_MAX_PASSES, timing.samples_query);
    size_t capacity = 1024;
    double *ms = malloc(capacity * sizeof *ms);
    int n = 0;
    bool ok = ms != NULL;
    for (double start = bl_now();
         ok && (n < 1 || (c->bench_frames ? n < c->bench_frames : bl_now() - start < c->bench_seconds));) {
        double t0 = bl_now();
        app->sample->update(&app->frame); /* the CPU's per-frame work, timed on its own too */
        r->update_ms += 1000.0 * (bl_now() - t0);
        ok = bl_render_frame(app, &timing);
        glFinish();
        if ((size_t)n == capacity) {
            double *grown = ok ? realloc(ms, 2 * capacity * sizeof *ms) : NULL;
            ok = grown != NULL;
            ms = grown ? grown : ms, capacity *= 2;
        }
        if (!ok)
            break;
        ms[n++] = 1000.0 * (bl_now() - t0);
        for (int k = 0; k < r->pass_count; k++) {
            GLuint64 ns = 0, fragments = 0;
            glGetQueryObjectui64v(timing.time_query[k], GL_QUERY_RESULT, &ns);
            glGetQueryObjectui64v(timing.samples_query[k], GL_QUERY_RESULT, &fragments);
            r->gpu_ms[k] += 1e-6 * (double)ns;
            r->fragments_drawn[k] = fragments;
            r->geometry[k] = timing.geometry[k];
        }
    }
    glDeleteQueries(BL_MAX_PASSES, timing.time_query);
    glDeleteQueries(BL_MAX_PASSES, timing.samples_query);
    *ms_out = ms, *n_out = n;
    return ok;
}

/* Wall time per pass, from a few more frames with glFinish after every pass (apart from the timed
 * ones, which this would slow): what the passes cost where timer queries say nothing. */
static bool wall_times(bl_app *app, bench_row *r)
{
    enum { WALL_FRAMES = 5 };
    for (int f = 0; f < WALL_FRAMES; f++) {
        double pass_ms[BL_MAX_PASSES];
        app->sample->update(&app->frame);
        if (!bl_render_frame_timed(app, pass_ms))
            return false;
        for (int k = 0; k < r->pass_count; k++)
            r->wall_ms[k] += pass_ms[k] / WALL_FRAMES;
    }
    return true;
}

static void frame_statistics(bench_row *r, double *ms, int n)
{
    qsort(ms, (size_t)n, sizeof *ms, compare_double);
    r->frames = n;
    r->min_ms = ms[0];
    r->median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    r->p5_ms = ms[(int)ceil(0.05 * n) - 1];
    r->p95_ms = ms[(int)ceil(0.95 * n) - 1];
    for (int k = 0; k < r->pass_count; k++)
        r->gpu_ms[k] /= n;
    r->update_ms /= n;
}

/* A row: its warm-up, its timed frames, the wall time of its passes, its error against truth. */
static bool time_row(bench *b, bench_row *r, const bench_truth *truth)
{
    bl_app *app = b->app;
    int passes[BL_MAX_PASSES];
    set_quality(app, r->samples, r->supersample);
    app->stop = app->cli.stop_pass;
    stop_for(app, r->method);
    r->pass_count = bl_method_passes(app->sample, r->method, passes);
    if (app->stop >= 0 && app->stop < r->pass_count)
        r->pass_count = app->stop + 1;
    app->frame.method = r->method;
    for (double start = bl_now(); bl_now() - start < app->cli.bench_warmup;) {
        app->sample->update(&app->frame);
        if (!bl_render_frame(app, NULL))
            return false;
        glFinish();
    }
    double *ms = NULL;
    int n = 0;
    bool ok = timed_frames(app, r, &ms, &n) && n > 0;
    if (ok)
        frame_statistics(r, ms, n);
    free(ms);
    for (int k = 0; ok && k < r->pass_count; k++)
        if (app->sample->bench.pass_detail)
            app->sample->bench.pass_detail(passes[k], r->detail[k], sizeof r->detail[k]);
    ok = ok && wall_times(app, r);
    bl_image img = {0};
    if (ok && truth) {
        char err[256];
        app->sample->update(&app->frame); /* the timed frame once more, whole, to be read */
        ok = bl_render_frame(app, NULL) && bl_target_read(bl_render_result(app), &img);
        r->has_error = ok && bl_image_compare(&img, &truth->image, &r->error, err, sizeof err);
        r->has_edges_error = r->has_error && truth->has_pixel_footprint &&
                             bl_image_compare(&img, &truth->pixel_image, &r->edges_error, err, sizeof err);
        /* The same frame of its reference, sampled alike: the method's own error. */
        bl_image alike = {0};
        app->frame.method = r->against;
        app->stop = app->cli.stop_pass;
        stop_for(app, r->against);
        app->sample->update(&app->frame);
        ok = ok && bl_render_frame(app, NULL) && bl_target_read(bl_render_result(app), &alike);
        r->has_own_error = ok && bl_image_compare(&img, &alike, &r->own_error, err, sizeof err);
        bl_image_free(&alike);
        app->frame.method = r->method;
    }
    bl_image_free(&img);
    return ok && bl_gl_check(app->sample->name);
}

/* Every row timed, each against its truth (rendered first, once, in the row's setting). */
static bool time_rows(bench *b)
{
    bl_app *app = b->app;
    const bl_sample *s = app->sample;
    bl_progress progress;
    bl_progress_begin(&progress, s->name, "the bench's rows", b->count);
    bool ok = true;
    for (int i = 0; i < b->count && ok; i++) {
        bench_row *r = &b->rows[i];
        if (r->sweep >= 0)
            sweep_apply(s->bench.sweep, r->sweep);
        const bench_truth *truth = truth_of(b, r->against, r->sweep);
        ok = time_row(b, r, truth);
        if (r->sweep >= 0)
            s->bench.sweep->restore();
        bl_progress_step(&progress, i + 1);
    }
    bl_progress_end(&progress);
    set_quality(app, app->cli.samples, app->cli.supersample);
    return ok;
}

static double pass_geometry_ms(const bench_row *r, int k, const calibration *c)
{
    return (double)r->geometry[k].vertices * c->ms_per_vertex + (double)r->geometry[k].triangles * c->ms_per_triangle;
}

/* Each row's fill and geometry bounds, from the calibration. */
static void bound_rows(bench *b)
{
    for (int i = 0; i < b->count; i++) {
        bench_row *r = &b->rows[i];
        double fragments = 0;
        for (int k = 0; k < r->pass_count; k++)
            fragments += (double)r->fragments_drawn[k];
        r->fill_bound_ms = fragments * b->cal.ms_per_fragment;
        for (int k = 0; k < r->pass_count; k++)
            r->geometry_bound_ms += pass_geometry_ms(r, k, &b->cal);
    }
}

/* ---- what the rows say ---- */

/* "emboss", "vertex_fresnel --grid 16", "emboss --samples 4", "reference --supersample 2". */
static const char *label(const bl_sample *s, const bench_row *r, char *buf, size_t len)
{
    int n = snprintf(buf, len, "%s", s->methods[r->method].name);
    char setting[64];
    if (r->sweep >= 0 && n > 0 && (size_t)n < len)
        n += snprintf(buf + n, len - (size_t)n, " %s %s", s->bench.sweep->name,
                      sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
    if (r->samples > 1 && n > 0 && (size_t)n < len)
        n += snprintf(buf + n, len - (size_t)n, " --samples %d", r->samples);
    if (r->supersample > 1 && n > 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, " --supersample %d", r->supersample);
    return buf;
}

/* A plain row (no sweep, one sample, one frame) of the method named, with an error, or -1. */
static int method_row(const bench *b, const char *name)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; name && i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        if (r->sweep < 0 && r->samples == 1 && r->supersample == 1 && r->has_error &&
            !strcmp(s->methods[r->method].name, name))
            return i;
    }
    return -1;
}

/* The error budget's rows: every plain row but the reference's, each against its baseline (its
 * method's budget_baseline where that ran, else the sample's); -1 where the row is none. */
static int budget_baseline_of(const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    int base = method_row(b, s->bench.budget_baseline);
    if (base < 0 || r->sweep >= 0 || r->samples > 1 || r->supersample > 1 || !r->has_error ||
        r->method == reference_method(s))
        return -1;
    int own = method_row(b, s->methods[r->method].budget_baseline);
    return own >= 0 ? own : base;
}

/* What of the baseline's error (against the truth) a row removes: 1 - rmse / baseline rmse. */
static double removed(const bench_row *row, const bench_row *base)
{
    return base->error.rmse > 0 ? 1 - row->error.rmse / base->error.rmse : 0;
}

/* The frame's fragments at the lit program's cost: the fill bound of shaders like the scene's own. */
static double lit_bound_ms(const bench_row *r, const calibration *c)
{
    return c->ms_per_fragment > 0 ? r->fill_bound_ms / c->ms_per_fragment * c->ms_per_lit_fragment : 0;
}

static void print_truth(const bench *b)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; i < b->truth_count; i++) {
        const bench_truth *t = &b->truths[i];
        if (!t->has_convergence)
            continue;
        printf("truth: %s at %dx%d samples a pixel, each at its own footprint (%d jittered frames, %.0f ms): "
               "%.2f dB from %dx%d, %.2f dB from itself at %dx%d reduced 2x2; its samples read at the pixel's "
               "footprint: %.2f dB from it\n",
               s->methods[t->method].name, b->grid, b->grid, b->grid * b->grid, t->ms, t->convergence.psnr, 2 * b->grid,
               2 * b->grid, t->has_scale ? t->scale.psnr : NAN, 2 * b->app->cli.width, 2 * b->app->cli.height,
               t->has_pixel_footprint ? t->pixel_footprint.psnr : NAN);
    }
}

static void print_row(const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    const calibration *cal = &b->cal;
    char error[200] = "-", name[120];
    if (r->has_error)
        snprintf(error, sizeof error, "%s%s%spsnr %.2f rmse %.5f max %.4f >1lsb %.3f%%; alike psnr %.2f",
                 r->against != reference_method(s) ? "vs " : "",
                 r->against != reference_method(s) ? s->methods[r->against].name : "",
                 r->against != reference_method(s) ? ": " : "", r->error.psnr, r->error.rmse, r->error.max_abs,
                 r->error.pct_over_1lsb, r->has_own_error ? r->own_error.psnr : NAN);
    printf("%-34s %7d %9.3f %9.3f %9.3f %8.1f   %s\n", label(s, r, name, sizeof name), r->frames, r->min_ms,
           r->median_ms, r->p95_ms, 1000.0 / r->median_ms, error);
    int passes[BL_MAX_PASSES];
    bl_method_passes(s, r->method, passes);
    for (int k = 0; k < r->pass_count; k++) {
        /* What the pass took beyond its fill and its geometry; negative where the two overlapped
         * (a rasteriser shades one triangle while it sets up the next): an overlap, not a time. */
        double fill = (double)r->fragments_drawn[k] * cal->ms_per_fragment, geometry = pass_geometry_ms(r, k, cal);
        double rest = r->wall_ms[k] - fill - geometry;
        printf("    %-18s gpu %7.3f ms  wall %7.3f ms = fill %6.3f + geometry %6.3f %s %6.3f  %8llu fragments "
               "%6llu vertices %6llu triangles%s%s\n",
               s->passes[passes[k]].name, r->gpu_ms[k], r->wall_ms[k], fill, geometry,
               rest >= 0 ? "+ other" : "- overlap", fabs(rest), r->fragments_drawn[k], r->geometry[k].vertices,
               r->geometry[k].triangles, r->detail[k][0] ? "  " : "", r->detail[k]);
    }
    double rest = r->median_ms - r->fill_bound_ms - r->geometry_bound_ms;
    printf("    update (the CPU's per-frame work) %.3f ms a frame\n", r->update_ms);
    printf("    fill-rate bound %.3f ms (%.3f ns a fragment): the median frame is %.2fx it\n", r->fill_bound_ms,
           1e6 * cal->ms_per_fragment, r->fill_bound_ms > 0 ? r->median_ms / r->fill_bound_ms : 0.0);
    printf("    geometry bound %.3f ms (%.1f ns a vertex, %.1f ns a triangle); fill + geometry %.3f ms, %s %.3f ms\n",
           r->geometry_bound_ms, 1e6 * cal->ms_per_vertex, 1e6 * cal->ms_per_triangle,
           r->fill_bound_ms + r->geometry_bound_ms, rest >= 0 ? "the rest" : "overlapping by", fabs(rest));
    printf("    the median frame takes as long as %.2f passes over the whole screen (one takes %.3f ms); "
           "shading its fragments\n    with the room's lit program (%.3f ns a fragment) would take %.3f ms, and "
           "the frame takes %.2f times that\n",
           cal->fullscreen_pass_ms > 0 ? r->median_ms / cal->fullscreen_pass_ms : 0.0, cal->fullscreen_pass_ms,
           1e6 * cal->ms_per_lit_fragment, lit_bound_ms(r, cal),
           lit_bound_ms(r, cal) > 0 ? r->median_ms / lit_bound_ms(r, cal) : 0.0);
}

static void print_budget(const bench *b)
{
    const bl_sample *s = b->app->sample;
    if (method_row(b, s->bench.budget_baseline) < 0)
        return;
    printf("\nError budget (from %s; errors against the truth, %s at %dx%d a pixel):\n", s->bench.budget_baseline,
           s->methods[reference_method(s)].name, b->grid, b->grid);
    printf("%-16s %10s %10s %10s %10s %14s  %s\n", "method", "median ms", "vs base", "PSNR dB", "RMSE", "RMSE removed",
           "base");
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int base = budget_baseline_of(b, r);
        if (base < 0)
            continue;
        const bench_row *from = &b->rows[base];
        printf("%-16s %10.3f %+9.1f%% %10.2f %10.5f %13.0f%%  %s\n", s->methods[r->method].name, r->median_ms,
               100.0 * (r->median_ms / from->median_ms - 1), r->error.psnr, r->error.rmse, 100.0 * removed(r, from),
               s->methods[from->method].name);
    }
}

static void print_table(const bench *b)
{
    const bl_sample *s = b->app->sample;
    printf("%s  %dx%d  %s\n", s->name, b->app->cli.width, b->app->cli.height, b->app->backend->describe());
    print_truth(b);
    printf("%-34s %7s %9s %9s %9s %8s   %-26s\n", "method", "frames", "min ms", "median", "p95", "fps",
           "error against the truth; alike: against its reference sampled alike");
    for (int i = 0; i < b->count; i++)
        print_row(b, &b->rows[i]);
    print_budget(b);
}

/* ---- the reports ---- */

/* The metrics' members, into the object open. */
static void json_metrics(bl_json *j, const bl_metrics *m)
{
    bl_json_num(j, "rmse", m->rmse, -6);
    bl_json_num(j, "psnr", m->psnr, -6);
    bl_json_num(j, "max_abs", m->max_abs, -6);
    bl_json_num(j, "pct_over_1lsb", m->pct_over_1lsb, -6);
}

static void json_truth(bl_json *j, const bench *b)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; i < b->truth_count; i++) {
        const bench_truth *t = &b->truths[i];
        if (!t->has_convergence)
            continue;
        bl_json_object(j, "truth", false);
        bl_json_str(j, "method", s->methods[t->method].name);
        bl_json_int(j, "grid", b->grid);
        bl_json_int(j, "frames", b->grid * b->grid);
        bl_json_num(j, "ms", t->ms, 3);
        bl_json_object(j, "convergence", true);
        bl_json_int(j, "grid", 2 * b->grid);
        json_metrics(j, &t->convergence);
        bl_json_end(j);
        if (t->has_pixel_footprint) { /* its samples reading textures at the pixel's footprint */
            bl_json_object(j, "pixel_footprint", true);
            json_metrics(j, &t->pixel_footprint);
            bl_json_end(j);
        }
        if (t->has_scale) { /* the truth at twice the size, each 2 x 2 of its pixels averaged into one */
            bl_json_object(j, "scale", true);
            bl_json_array(j, "size", true);
            bl_json_int(j, NULL, 2 * b->app->cli.width);
            bl_json_int(j, NULL, 2 * b->app->cli.height);
            bl_json_end(j);
            json_metrics(j, &t->scale);
            bl_json_end(j);
        }
        bl_json_end(j);
    }
}

static void json_passes(bl_json *j, const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    int passes[BL_MAX_PASSES];
    bl_method_passes(s, r->method, passes);
    bl_json_array(j, "passes", false);
    for (int k = 0; k < r->pass_count; k++) {
        bl_json_object(j, NULL, true);
        bl_json_str(j, "name", s->passes[passes[k]].name);
        bl_json_bool(j, "output_space", s->bench.output_space & (1u << passes[k]));
        bl_json_num(j, "gpu_ms", r->gpu_ms[k], 4);
        bl_json_num(j, "wall_ms", r->wall_ms[k], 4);
        bl_json_int(j, "fragments", (long long)r->fragments_drawn[k]);
        bl_json_int(j, "vertices", (long long)r->geometry[k].vertices);
        bl_json_int(j, "triangles", (long long)r->geometry[k].triangles);
        bl_json_num(j, "fill_ms", (double)r->fragments_drawn[k] * b->cal.ms_per_fragment, 4);
        bl_json_num(j, "geometry_ms", pass_geometry_ms(r, k, &b->cal), 4);
        if (r->detail[k][0])
            bl_json_str(j, "detail", r->detail[k]);
        bl_json_end(j);
    }
    bl_json_end(j);
}

static void json_row(bl_json *j, const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    const calibration *cal = &b->cal;
    bl_json_object(j, NULL, false);
    bl_json_str(j, "method", s->methods[r->method].name);
    if (r->sweep >= 0) {
        bl_json_object(j, "sweep", true);
        bl_json_str(j, "name", s->bench.sweep->name);
        char setting[64];
        bl_json_str(j, "label", sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
        bl_json_num(j, "value", sweep_value(s->bench.sweep, r->sweep), -9);
        bl_json_end(j);
    }
    bl_json_bool(j, "default", r->method == 0 && r->sweep < 0 && r->samples == 1 && r->supersample == 1);
    bl_json_int(j, "samples", r->samples);
    bl_json_int(j, "supersample", r->supersample);
    bl_json_int(j, "frames", r->frames);
    bl_json_object(j, "frame_ms", true);
    bl_json_num(j, "min", r->min_ms, 4);
    bl_json_num(j, "p5", r->p5_ms, 4);
    bl_json_num(j, "median", r->median_ms, 4);
    bl_json_num(j, "p95", r->p95_ms, 4);
    bl_json_end(j);
    bl_json_num(j, "fill_bound_ms", r->fill_bound_ms, 4);
    bl_json_num(j, "geometry_bound_ms", r->geometry_bound_ms, 4);
    bl_json_num(j, "fullscreen_passes", cal->fullscreen_pass_ms > 0 ? r->median_ms / cal->fullscreen_pass_ms : 0, 3);
    bl_json_num(j, "lit_bound_ms", lit_bound_ms(r, cal), 4);
    bl_json_num(j, "update_ms", r->update_ms, 4);
    json_passes(j, b, r);
    if (r->has_own_error) {
        bl_json_object(j, "own_error", true);
        bl_json_str(j, "against", s->methods[r->against].name);
        json_metrics(j, &r->own_error);
        bl_json_end(j);
    }
    if (r->has_error) {
        bl_json_object(j, "error", true);
        bl_json_str(j, "against", s->methods[r->against].name);
        bl_json_int(j, "truth_grid", b->grid);
        json_metrics(j, &r->error);
        bl_json_end(j);
        if (r->has_edges_error) {
            bl_json_object(j, "edges_error", true);
            json_metrics(j, &r->edges_error);
            bl_json_end(j);
        }
    } else {
        bl_json_null(j, "error");
    }
    bl_json_end(j);
}

static void json_budget(bl_json *j, const bench *b)
{
    const bl_sample *s = b->app->sample;
    if (method_row(b, s->bench.budget_baseline) < 0)
        return;
    bl_json_object(j, "error_budget", false);
    bl_json_str(j, "baseline", s->bench.budget_baseline);
    bl_json_array(j, "rows", false);
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int base = budget_baseline_of(b, r);
        if (base < 0)
            continue;
        const bench_row *from = &b->rows[base];
        bl_json_object(j, NULL, true);
        bl_json_str(j, "method", s->methods[r->method].name);
        bl_json_str(j, "baseline", s->methods[from->method].name);
        bl_json_num(j, "median_ms", r->median_ms, 4);
        bl_json_num(j, "vs_baseline", r->median_ms / from->median_ms - 1, 4);
        bl_json_num(j, "psnr", r->error.psnr, -6);
        bl_json_num(j, "rmse", r->error.rmse, -6);
        bl_json_num(j, "rmse_removed", removed(r, from), 4);
        bl_json_end(j);
    }
    bl_json_end(j);
    bl_json_end(j);
}

static bool write_json(const bench *b)
{
    const bl_app *app = b->app;
    const bl_sample *s = app->sample;
    const calibration *cal = &b->cal;
    bl_text text = {0};
    bl_json j;
    bl_json_begin(&j, &text);
    bl_json_str(&j, "sample", s->name);
    bl_json_str(&j, "device", app->backend->describe()); /* the driver's words: quotes and all */
    bl_json_array(&j, "size", true);
    bl_json_int(&j, NULL, app->cli.width);
    bl_json_int(&j, NULL, app->cli.height);
    bl_json_end(&j);
    bl_json_int(&j, "frames", b->count ? b->rows[0].frames : 0);
    bl_json_int(&j, "max_samples", bl_target_max_samples());
    bl_json_num(&j, "fullscreen_pass_ms", cal->fullscreen_pass_ms, 4);
    bl_json_object(&j, "calibration", true);
    bl_json_num(&j, "ns_per_fragment", 1e6 * cal->ms_per_fragment, 4);
    bl_json_num(&j, "ns_per_vertex", 1e6 * cal->ms_per_vertex, 3);
    bl_json_num(&j, "ns_per_triangle", 1e6 * cal->ms_per_triangle, 3);
    bl_json_num(&j, "ns_per_lit_fragment", 1e6 * cal->ms_per_lit_fragment, 4);
    bl_json_end(&j);
    json_truth(&j, b);
    bl_json_array(&j, "methods", false);
    for (int i = 0; i < b->count; i++)
        json_row(&j, b, &b->rows[i]);
    bl_json_end(&j);
    json_budget(&j, b);
    if (s->bench.json)
        s->bench.json(&j);
    bl_json_finish(&j);
    char err[512];
    bool ok = text.data && bl_file_write(app->cli.bench_json, text.data, text.length, err, sizeof err);
    if (!ok)
        bl_error("%s", text.data ? err : "out of memory");
    bl_text_free(&text);
    return ok;
}

static bool write_csv(const bench *b)
{
    const bl_sample *s = b->app->sample;
    bl_text t = {0};
    bl_text_printf(&t, "sample,method,sweep,samples,supersample,pass,frames,frame_ms_min,frame_ms_median,frame_ms_p95,"
                       "gpu_ms,fragments,against,rmse,psnr,max_abs,pct_over_1lsb\n");
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int passes[BL_MAX_PASSES];
        bl_method_passes(s, r->method, passes);
        for (int k = -1; k < r->pass_count; k++) {
            char sweep[96] = "", setting[64];
            if (r->sweep >= 0)
                snprintf(sweep, sizeof sweep, "%s=%s", s->bench.sweep->name,
                         sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
            bl_text_printf(&t, "%s,%s,%s,%d,%d,%s,%d,%.4f,%.4f,%.4f,", s->name, s->methods[r->method].name, sweep,
                           r->samples, r->supersample, k < 0 ? "" : s->passes[passes[k]].name, r->frames, r->min_ms,
                           r->median_ms, r->p95_ms);
            if (k < 0)
                bl_text_printf(&t, ",,");
            else
                bl_text_printf(&t, "%.4f,%llu,", r->gpu_ms[k], r->fragments_drawn[k]);
            if (r->has_error)
                bl_text_printf(&t, "%s,%.6g,%.6g,%.6g,%.6g\n", s->methods[r->against].name, r->error.rmse,
                               r->error.psnr, r->error.max_abs, r->error.pct_over_1lsb);
            else
                bl_text_printf(&t, ",,,,\n");
        }
    }
    char err[512];
    bool ok = t.data && bl_file_write(b->app->cli.bench_csv, t.data, t.length, err, sizeof err);
    if (!ok)
        bl_error("%s", t.data ? err : "out of memory");
    bl_text_free(&t);
    return ok;
}

int bl_bench_run(bl_app *app)
{
    static bench b; /* large: the rows' pass tables and the truths */
    b = (bench){.app = app, .grid = app->sample->bench.truth_grid > 0 ? app->sample->bench.truth_grid : 4};
    /* Every row renders the same frame (the first frame's time), so errors compare like with like. */
    app->frame.index = 0;
    app->frame.time = app->cli.time;
    app->frame.dt = 0;
    b.cal = calibrate(app);
    plan_rows(&b);
    bool ok = time_rows(&b);
    if (ok) {
        bound_rows(&b);
        print_table(&b);
        bool json = !app->cli.bench_json || write_json(&b); /* both written, whether or not one fails */
        bool csv = !app->cli.bench_csv || write_csv(&b);
        ok = json && csv;
    }
    for (int i = 0; i < b.truth_count; i++)
        bl_image_free(&b.truths[i].image), bl_image_free(&b.truths[i].pixel_image);
    return ok ? 0 : 1;
}
