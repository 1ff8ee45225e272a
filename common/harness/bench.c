/* --bench (docs/DESIGN.md section 5): a warm-up, then timed frames each ended with glFinish, per-pass
 * GPU time (timer queries) and covered fragments (occlusion queries), and the frame's error against
 * the truth: the reference method supersampled (N x N jittered frames a pixel, N the sample's), its
 * own convergence measured against 2N x 2N. With --method all every method is a row, and so are
 * the article's method multisampled (--samples 2, 4, 8 as the GL allows) and the reference at 2 x 2
 * (brute force), for the speed against error frontier, and the sample's sweep. The pieces: plan the
 * rows, render the truths, time each row, then print and write what they measured. */
#include "bench_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "files.h"
#include "json.h"
#include "progress.h"
#include "image.h"

/* ---- what is timed: a row a method, in a setting ---- */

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
double bench_sweep_value(const bl_sweep *sw, int setting) { return sw->values[setting / sweep_variants(sw)]; }
static void sweep_apply(const bl_sweep *sw, int setting)
{
    sw->apply(bench_sweep_value(sw, setting), setting % sweep_variants(sw));
}
const char *bench_sweep_label(const bl_sweep *sw, int setting, char *buf, size_t len)
{
    const char *variant = sw->variants[0] ? sw->variants[setting % sweep_variants(sw)] : NULL;
    snprintf(buf, len, "%g%s%s", bench_sweep_value(sw, setting), variant ? " " : "", variant ? variant : "");
    return buf;
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int bench_reference_method(const bl_sample *s)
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
    return bench_reference_method(s);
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
        if (bench_reference_method(s) >= 0 && b->grid > 2)
            add_row(b, bench_reference_method(s), -1, 1, 2);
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
    bool checks = sweep < 0 && method == bench_reference_method(app->sample);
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

double bench_pass_geometry_ms(const bench_row *r, int k, const calibration *c)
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
            r->geometry_bound_ms += bench_pass_geometry_ms(r, k, &b->cal);
    }
}

int bl_bench_run(bl_app *app)
{
    static bench b; /* large: the rows' pass tables and the truths */
    b = (bench){.app = app, .grid = app->sample->bench.truth_grid > 0 ? app->sample->bench.truth_grid : 4};
    /* Every row renders the same frame (the first frame's time), so errors compare like with like. */
    app->frame.index = 0;
    app->frame.time = app->cli.time;
    app->frame.dt = 0;
    b.cal = bench_calibrate(app);
    plan_rows(&b);
    bool ok = time_rows(&b);
    if (ok) {
        bound_rows(&b);
        bench_print_table(&b);
        bool json = !app->cli.bench_json || bench_write_json(&b); /* both written, whether or not one fails */
        bool csv = !app->cli.bench_csv || bench_write_csv(&b);
        ok = json && csv;
    }
    for (int i = 0; i < b.truth_count; i++)
        bl_image_free(&b.truths[i].image), bl_image_free(&b.truths[i].pixel_image);
    return ok ? 0 : 1;
}
