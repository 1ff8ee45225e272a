/* Rendering one frame: the target of a method, the state every pass starts from, the frame's passes
 * in order (plain, wrapped in queries, or each ended with glFinish and timed). The run loop, the
 * step-through and the bench all render through here; none of them calls another. */
#include "render.h"
#include "sample.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <time.h>

#include "harness_shaders.h"
#include "progress.h"
#include "shader.h"
#include "texture.h"

double bl_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int format_slot(GLenum format) { return format == GL_RGBA16F ? 1 : format == GL_RGBA32F ? 2 : 0; }

bl_target *bl_render_target(bl_app *app, int method)
{
    GLenum format = app->sample->methods[method].target_format;
    bl_target *t = &app->targets[format_slot(format)];
    if (!t->fbo) {
        char err[256];
        if (!bl_target_create_multisampled(t, app->cli.width, app->cli.height, format ? format : GL_RGBA8,
                                           app->cli.samples, err, sizeof err)) {
            bl_error("%s", err);
            return NULL;
        }
    }
    return t;
}

void bl_render_drop_targets(bl_app *app)
{
    for (int i = 0; i < BL_COUNT(app->targets); i++)
        bl_target_destroy(&app->targets[i]);
}

void bl_render_reset_state(GLuint fbo, int width, int height)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendColor(0, 0, 0, 0);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_CLIP_DISTANCE1);
    glActiveTexture(GL_TEXTURE0);
}

void bl_render_clear(const bl_app *app, GLuint fbo)
{
    const float *c = app->sample->clear_color;
    bl_render_reset_state(fbo, app->cli.width, app->cli.height);
    glClearColor(c[0], c[1], c[2], c[3]);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

static bool render_supersampled(bl_app *app, bl_pass_timing *timing, double *pass_ms, int grid, int footprint,
                                bool (*progress)(void *ctx, int done, int total), void *ctx);

/* The frame's own loop: timing and the window's capture of the last pass's blend. */
typedef struct frame_hooks {
    bl_app *app;
    int last;
} frame_hooks;

static bool keep_shown_blend(void *ctx, int index, int pass, const bl_blend_state *blend, int states)
{
    frame_hooks *h = ctx;
    (void)pass;
    if (index == h->last) {
        h->app->shown_blend = *blend;
        h->app->shown_blend_states = states;
    }
    return true;
}

static bool render(bl_app *app, bl_pass_timing *timing, double *pass_ms)
{
    int passes[BL_MAX_PASSES], n = bl_method_passes(app->sample, app->frame.method, passes);
    frame_hooks hooks = {app, app->stop >= 0 && app->stop < n ? app->stop : n - 1};
    bl_pass_loop loop = {.timing = timing,
                         .pass_ms = pass_ms,
                         .capture = app->capture_blend ? BL_CAPTURE_LAST : BL_CAPTURE_NONE,
                         .after = app->capture_blend ? keep_shown_blend : NULL,
                         .ctx = &hooks};
    return bl_render_passes(app, &loop);
}

bool bl_render_frame(bl_app *app, bl_pass_timing *timing)
{
    return app->cli.supersample > 1
               ? render_supersampled(app, timing, NULL, app->cli.supersample, bl_footprint(&app->cli), NULL, NULL)
               : render(app, timing, NULL);
}

bool bl_render_frame_timed(bl_app *app, double pass_ms[BL_MAX_PASSES])
{
    return app->cli.supersample > 1
               ? render_supersampled(app, NULL, pass_ms, app->cli.supersample, bl_footprint(&app->cli), NULL, NULL)
               : render(app, NULL, pass_ms);
}

bool bl_render_truth(bl_app *app, int grid, int footprint, bool (*progress)(void *ctx, int done, int total), void *ctx)
{
    return render_supersampled(app, NULL, NULL, grid, footprint, progress, ctx);
}

bl_target *bl_render_result(bl_app *app)
{
    return app->accumulated ? &app->supersampled.average : bl_render_target(app, app->frame.method);
}

/* The passes after which the frame is drawn at the output's size (07's and 99's upscale): a
 * multisampled frame is resolved before the first of them, which then draw into the resolved one
 * (a blit cannot scale into a multisampled framebuffer, nor should the upscale be multisampled). */
bool bl_pass_output_space(const bl_app *app, int pass) { return app->sample->bench.output_space & (1u << pass); }

/* One pass of the loop: its target bound, the state every pass starts from, the hooks and the
 * measurements around the sample's draw. */
static bool draw_one(bl_app *app, const bl_pass_loop *loop, bl_target *t, GLuint draw, int i, int pass, bool last)
{
    if (loop->before)
        loop->before(loop->ctx, i, pass);
    bl_render_reset_state(draw, t->width, t->height);
    if (loop->timing) {
        glBeginQuery(GL_TIME_ELAPSED, loop->timing->time_query[i]);
        glBeginQuery(GL_SAMPLES_PASSED, loop->timing->samples_query[i]);
    }
    double t0 = loop->pass_ms ? bl_now() : 0;
    bl_geometry_count before = bl_mesh_submitted();
    /* --blend (or the page's and the panel's blend fields): this pass drawn with another colour blend,
     * which only a capture can put in its draws. */
    const bl_blend_override *override = app->blend_as_drawn ? NULL : &app->cli.blend[pass];
    bool capture =
        loop->capture == BL_CAPTURE_ALL || (loop->capture == BL_CAPTURE_LAST && last) || (override && override->on);
    bl_blend_state blend = {0};
    int states = 0;
    if (capture)
        bl_gl_capture_begin_with(false, override);
    bl_gl_group_push(app->sample->passes[pass].name); /* the pass, by name, in apitrace and RenderDoc */
    app->sample->draw_pass(pass, &app->frame);
    bl_gl_group_pop();
    if (capture)
        states = bl_gl_capture_end(&blend);
    if (loop->timing) {
        glEndQuery(GL_SAMPLES_PASSED);
        glEndQuery(GL_TIME_ELAPSED);
        bl_geometry_count after = bl_mesh_submitted();
        loop->timing->geometry[i] =
            (bl_geometry_count){after.vertices - before.vertices, after.triangles - before.triangles};
    }
    if (loop->pass_ms) {
        glFinish();
        loop->pass_ms[i] = 1000.0 * (bl_now() - t0);
    }
    return !loop->after || loop->after(loop->ctx, i, pass, &blend, states);
}

bool bl_render_passes(bl_app *app, const bl_pass_loop *loop)
{
    bl_target *t = loop->target ? loop->target : bl_render_target(app, app->frame.method);
    if (!t)
        return false;
    app->accumulated = false;
    GLuint draw = bl_target_draw_fbo(t);
    app->frame.target_fbo = app->frame.source_fbo = draw;
    app->frame.width = t->width, app->frame.height = t->height;
    bl_render_clear(app, draw);
    int passes[BL_MAX_PASSES];
    int n = bl_method_passes(app->sample, app->frame.method, passes);
    if (loop->limited && loop->count < n)
        n = loop->count;
    else if (!loop->limited && app->stop >= 0 && app->stop < n)
        n = app->stop + 1;
    bool ok = true;
    for (int i = 0; i < n && ok; i++) {
        if (draw != t->fbo && bl_pass_output_space(app, passes[i])) {
            bl_target_resolve(t);
            draw = app->frame.target_fbo = app->frame.source_fbo = t->fbo;
        }
        ok = draw_one(app, loop, t, draw, i, passes[i], i == n - 1);
        app->frame.target_fbo = draw; /* a hook may have drawn elsewhere */
    }
    if (draw != t->fbo)
        bl_target_resolve(t); /* everything after the passes reads the resolved frame */
    app->frame.target_fbo = app->frame.source_fbo = t->fbo;
    return ok && bl_gl_check(app->sample->name);
}

void bl_sample_position(int index, float out[2])
{
    /* Sobol's first two dimensions: the bits of index reversed (van der Corput), and the second
     * dimension's generator (polynomial x + 1). The first 4^k points put one point in each cell of a
     * 2^k x 2^k grid, so the first N x N of 2N x 2N are a stratified set themselves. A small fixed
     * shift keeps every point off a pixel's edge, where edge rules would decide. */
    uint32_t i = (uint32_t)index, x = 0, y = 0;
    for (uint32_t bit = 1u << 31, v = 1u << 31; i; i >>= 1, bit >>= 1, v ^= v >> 1)
        if (i & 1)
            x |= bit, y ^= v;
    out[0] = fmodf((float)(x / 4294967296.0) + 1.0f / 256, 1.0f);
    out[1] = fmodf((float)(y / 4294967296.0) + 1.0f / 256, 1.0f);
}

int bl_footprint(const bl_cli *c) { return c->pixel_footprint ? 1 : c->supersample; }

/* The program that adds a frame into a sum and divides a sum into an average. */
static bool accumulate_program(bl_app *app)
{
    if (!app->accumulate_program) {
        app->accumulate_program =
            bl_program("common/harness/shaders/accumulate.glsl", shader_accumulate, shader_fullscreen);
        glGenVertexArrays(1, &app->accumulate_vao);
    }
    return app->accumulate_program != 0;
}

/* into's pixels: source's colour texture times weight, added (blend) or written. */
static void weigh_into(bl_app *app, const bl_target *into, GLuint source, float weight, bool add)
{
    bl_render_reset_state(into->fbo, into->width, into->height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    if (add) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glUseProgram(app->accumulate_program);
    bl_uniform_int(app->accumulate_program, "u_source", 0);
    bl_uniform_float(app->accumulate_program, "u_weight", weight);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, source);
    glBindVertexArray(app->accumulate_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

/* Float natively; on a page half float, which WebGL 2 blends where 32-bit float needs an extension
 * (EXT_float_blend) SwiftShader lacks: each frame is added at its share of the whole (1 / total), so
 * the sum stays under 1, where half float holds an eighth of an 8-bit step. */
#ifdef __EMSCRIPTEN__
#define ACCUMULATOR_FORMAT GL_RGBA16F
#else
#define ACCUMULATOR_FORMAT GL_RGBA32F
#endif

bool bl_accumulate_begin(bl_app *app, bl_accumulator *a, int grid, int footprint)
{
    const bl_cli *c = &app->cli;
    char err[256];
    for (int k = 0; k < 2; k++) {
        bl_target *t = k ? &a->average : &a->sum;
        if (t->fbo && (t->width != c->width || t->height != c->height))
            bl_target_destroy(t);
        if (!t->fbo && !bl_target_create(t, c->width, c->height, ACCUMULATOR_FORMAT, err, sizeof err)) {
            bl_error("%s", err);
            return false;
        }
    }
    /* The bias is clamped to GL_MAX_TEXTURE_LOD_BIAS (at least 2 by the specs: 4 x 4 samples): a GL
     * that cannot read a texture at a sample's footprint cannot make this frame. */
    GLfloat most = 0;
    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &most);
    if (log2f((float)footprint) > most) {
        bl_error("%dx%d samples a pixel read textures at a level of detail %g finer, and this GL allows at most %g "
                 "(GL_MAX_TEXTURE_LOD_BIAS)",
                 footprint, footprint, (double)log2f((float)footprint), (double)most);
        return false;
    }
    bl_render_reset_state(a->sum.fbo, a->sum.width, a->sum.height);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    a->done = 0, a->total = grid * grid, a->footprint = footprint;
    return accumulate_program(app);
}

bool bl_accumulate_add(bl_app *app, bl_accumulator *a, bl_pass_timing *timing, double *pass_ms)
{
    const bl_cli *c = &app->cli;
    float at[2];
    bl_sample_position(a->done, at);
    /* Each sample moved to its point (a clip-space offset of 2 / size is one pixel), its textures
     * read at its footprint (an LOD bias of -log2 footprint: a grid-th of a pixel, or the pixel's),
     * its level of detail chosen for it (frame.samples_across, as the caller set it for update()). */
    bl_shader_set_footprint((2 * at[0] - 1) / (float)c->width, (2 * at[1] - 1) / (float)c->height,
                            -log2f((float)a->footprint));
    bl_texture_set_frame_lod_bias(-log2f((float)a->footprint));
    int samples_across = app->frame.samples_across;
    app->frame.samples_across = a->footprint; /* as update() was told (the caller's) */
    bool ok = render(app, timing, pass_ms);
    app->frame.samples_across = samples_across;
    bl_shader_set_footprint(0, 0, 0);
    bl_texture_set_frame_lod_bias(0);
    if (ok)
        weigh_into(app, &a->sum, bl_render_target(app, app->frame.method)->color, 1.0f / (float)a->total, true);
    a->done += ok;
    return ok;
}

void bl_accumulate_average(bl_app *app, bl_accumulator *a)
{
    weigh_into(app, &a->average, a->sum.color, a->done ? (float)a->total / (float)a->done : 0.0f, false);
}

void bl_accumulator_free(bl_accumulator *a)
{
    bl_target_destroy(&a->sum);
    bl_target_destroy(&a->average);
    *a = (bl_accumulator){0};
}

/* grid x grid frames of the method, each moved inside the pixel to one of bl_sample_position's
 * points (the jitter of every vertex shader) and sampled at its own footprint (the LOD bias of every
 * texture read, the level of detail for a pixel grid times finer), averaged in float: the scene's
 * box-filtered image. Only what is drawn in output pixels by design (07's cursor) keeps their size.
 * progress, if given, hears each frame added and may stop it. */
static bool render_supersampled(bl_app *app, bl_pass_timing *timing, double *pass_ms, int grid, int footprint,
                                bool (*progress)(void *ctx, int done, int total), void *ctx)
{
    bl_accumulator *a = &app->supersampled;
    bool ok = bl_accumulate_begin(app, a, grid, footprint);
    bl_progress said; /* on a terminal, when it takes a while (headless --supersample 8 of 99: seconds) */
    char what[96];
    snprintf(what, sizeof what, "%s at %dx%d samples a pixel: frame", app->sample->methods[app->frame.method].name,
             grid, grid);
    bl_progress_begin(&said, app->sample->name, what, grid * grid);
    while (ok && a->done < a->total) {
        bool last = a->done == a->total - 1;
        ok = bl_accumulate_add(app, a, last ? timing : NULL, last ? pass_ms : NULL);
        if (!progress && !app->frame.in_window)
            bl_progress_step(&said, a->done);
        if (ok && progress)
            ok = progress(ctx, a->done, a->total);
    }
    bl_progress_end(&said);
    if (ok)
        bl_accumulate_average(app, a);
    app->accumulated = ok;
    app->frame.target_fbo = app->frame.source_fbo = a->average.fbo;
    return ok && bl_gl_check(app->sample->name);
}
