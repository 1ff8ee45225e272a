/* --step DIR: every pass of the last frame as total, term and mask images (docs/DESIGN.md section 4).
 *
 * The frame is drawn through render.c's one pass loop, with hooks around each pass: before it, the
 * depth, stencil and colour as they were are kept (saved); after it, the frame is read (total_k),
 * and the pass is drawn again alone, blending suppressed, twice: over transparent black and over
 * opaque white, on the depth and stencil the passes before it left. A pixel where the two agree
 * in any channel received a fragment (mask); the black one is the term. No sample code takes part:
 * blend calls and draws are observed through the GL loader.
 *
 * Multisampled (--samples N), each image is the resolved one, and a pixel whose samples do not all
 * agree after a pass (an edge: some covered, some not) is marked in NN_name_samples.png; there the
 * resolved total is the average of each sample's blend, not the blend of the resolved images. The
 * term of a multisampled pass is drawn on the passes before it drawn again (WebGL 2 copies no
 * samples between multisampled framebuffers). */
#include "step_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness_shaders.h"
#include "files.h"
#include "json.h"
#include "image.h"
#include "render.h"
#include "shader.h"

/* ---- the run of one step-through ---- */

static void copy_buffers(const bl_target *from, const bl_target *to, GLbitfield buffers)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from->fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to->fbo);
    glBlitFramebuffer(0, 0, from->width, from->height, 0, 0, to->width, to->height, buffers, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/* The fragment count the stencil holds, as colour: 0 where none drew, n/COUNT_SCALE where n did,
 * up to BL_MAX_FRAGMENTS + 1 (more than the step-through tells apart). */
enum { COUNT_SCALE = 16 };

static void draw_counts(GLuint fbo, const bl_target *into)
{
    static GLuint program, vao;
    if (!program) {
        program = bl_program("common/harness/shaders/fragment_count.glsl", shader_fragment_count, shader_fullscreen);
        glGenVertexArrays(1, &vao);
    }
    if (!program)
        return;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, into->width, into->height);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glEnable(GL_STENCIL_TEST); /* a pass may have turned it off after its draws */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glUseProgram(program);
    glBindVertexArray(vao);
    for (int n = 1; n <= BL_MAX_FRAGMENTS + 1; n++) {
        glStencilFunc(GL_LEQUAL, n, 0xFF); /* where n <= the count */
        bl_uniform_float(program, "u_value", (float)n / COUNT_SCALE);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindVertexArray(0);
}

/* How draw_term treats the stencil: as the passes before it left it (STENCIL_FRAME); cleared, then
 * counting each fragment that passes the depth test (STENCIL_COUNT); or, for k > 0, cleared and
 * counting, with only the first k such fragments drawn, so the colour left is the k-th's. */
enum { STENCIL_FRAME = 0, STENCIL_COUNT = -1 };

/* The stencil cleared for counting (see STENCIL_FRAME): each draw then tests it with the capture's
 * function (bl_gl_capture_count_fragments). */
static void stencil_begin(int stencil)
{
    if (stencil == STENCIL_FRAME)
        return;
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
}

/* The pass alone over a cleared colour, on the depth and stencil the passes before it left: drawn
 * into into, read back into out (NULL: not read). One sample (or a pass drawn at the output's
 * size): the depth and stencil copied from saved. Multisampled: the passes before it drawn again
 * into into first, whose colours the clear then replaces. stencil: see STENCIL_FRAME. */
static bool draw_term_stencil(step_run *r, int i, bl_target *into, float clear, int stencil, bl_image *out);

bool bl_step_draw_term(step_run *r, int i, bl_target *into, float clear, bl_image *out)
{
    return draw_term_stencil(r, i, into, clear, STENCIL_FRAME, out);
}

static bool draw_term_stencil(step_run *r, int i, bl_target *into, float clear, int stencil, bl_image *out)
{
    bl_app *app = r->app;
    int pass = r->passes[i];
    bool multisampled = into->samples > 1 && !bl_pass_output_space(app, pass);
    GLuint draw = multisampled ? into->ms_fbo : into->fbo;
    if (multisampled) {
        bl_pass_loop again = {.target = into, .count = i, .limited = true};
        if (!bl_render_passes(app, &again))
            return false;
    } else {
        copy_buffers(&r->saved, into, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }
    bl_render_reset_state(draw, into->width, into->height);
    glClearColor(clear, clear, clear, clear);
    glClear(GL_COLOR_BUFFER_BIT);
    bl_frame f = app->frame;
    f.target_fbo = draw;
    f.source_fbo = r->saved.fbo;
    stencil_begin(stencil);
    bl_gl_capture_begin_with(true, &app->cli.blend[pass]); /* the term as the frame's pass drew it */
    bl_gl_capture_count_fragments(stencil != STENCIL_FRAME, stencil == STENCIL_COUNT ? GL_ALWAYS : GL_GREATER,
                                  stencil == STENCIL_COUNT ? 0 : stencil);
    char group[96];
    snprintf(group, sizeof group, "%s: the step-through's term", app->sample->passes[pass].name);
    bl_gl_group_push(group);
    app->sample->draw_pass(pass, &f);
    bl_gl_group_pop();
    bl_gl_capture_count_fragments(false, GL_ALWAYS, 0);
    bl_gl_capture_end(NULL);
    if (stencil == STENCIL_COUNT)
        draw_counts(draw, into);
    glDisable(GL_STENCIL_TEST);
    if (multisampled)
        bl_target_resolve(into);
    return !out || bl_target_read(into, out);
}

/* The targets the run draws terms into, as the frame's: its format, its samples. */
static bool make_targets(step_run *r)
{
    const bl_target *f = r->frame;
    char *err = r->err;
    size_t n = sizeof r->err;
    bool ok = bl_target_create(&r->saved, f->width, f->height, f->format, err, n) &&
              bl_target_create_multisampled(&r->term, f->width, f->height, f->format, f->samples, err, n);
    /* An 8-bit frame's term once more into a float target, where nothing clamps it: what the shader
     * wrote (a float frame's term is that already). */
    if (ok && r->pixel && r->fixed_point)
        ok = bl_target_create_multisampled(&r->raw_term, f->width, f->height, GL_RGBA32F, f->samples, err, n);
    if (ok && r->samples > 1) {
        r->agree = malloc(sizeof(float) * (size_t)f->width * (size_t)f->height);
        ok = r->agree != NULL;
        for (size_t p = 0; ok && p < (size_t)f->width * f->height; p++)
            r->agree[p] = 1;
        if (!ok)
            snprintf(err, n, "out of memory");
    }
    return ok;
}

/* ---- around each pass ---- */

/* Before pass i: the frame as it is kept in saved (resolved, where it is multisampled), which a pass
 * that reads the frame back reads, in every run of it. */
static void before_pass(void *ctx, int i, int pass)
{
    step_run *r = ctx;
    bl_app *app = r->app;
    (void)i;
    if (r->samples > 1 && !bl_pass_output_space(app, pass))
        bl_target_resolve(r->frame);
    copy_buffers(r->frame, &r->saved, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    copy_buffers(r->frame, &r->saved, GL_COLOR_BUFFER_BIT);
    app->frame.source_fbo = r->saved.fbo;
}

/* The mask of pass i from its term over black and over white; and where the frame is multisampled,
 * the pixels whose samples still all agree: over black a covered sample shows the term and an
 * uncovered one 0, over white 1, so their difference is the share of the pixel not covered, and a
 * share strictly between none and all is an edge. One sample: a channel equal over both. */
static void mask_of(step_run *r, const bl_image *black, const bl_image *white, bl_image *mask)
{
    const float edge = 0.5f / 255.0f; /* half an 8-bit step */
    for (size_t p = 0; p < (size_t)r->frame->width * r->frame->height; p++) {
        const float *a = black->pixels + 4 * p, *b = white->pixels + 4 * p;
        bool written = a[0] == b[0] || a[1] == b[1] || a[2] == b[2] || a[3] == b[3];
        bool partial = false;
        if (r->samples > 1)
            for (int c = 0; c < 4; c++) {
                float d = b[c] - a[c];
                written = written || d < 1 - edge;
                partial = partial || (d > edge && d < 1 - edge);
            }
        mask->pixels[p] = written ? 1.0f : 0.0f;
        if (r->agree && partial)
            r->agree[p] = 0;
    }
}

/* Where the multisampled ms holds samples that differ, agree is cleared: its samples read one by one
 * by a shader (a multisampled texture: natively only; on WebGL 2 the coverage alone says). */
static bool samples_agree(step_run *r, const bl_target *ms)
{
    static GLuint program, vao;
    if (!ms->ms_color_texture || !r->agree)
        return true;
    if (!program) {
        program = bl_program("common/harness/shaders/samples_differ.glsl", shader_samples_differ, shader_fullscreen);
        glGenVertexArrays(1, &vao);
    }
    bl_target same = {0};
    bl_image read = {0};
    bool ok = program && bl_target_create(&same, ms->width, ms->height, GL_RGBA8, r->err, sizeof r->err);
    if (ok) {
        bl_render_reset_state(same.fbo, same.width, same.height);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glUseProgram(program);
        bl_uniform_int(program, "u_frame", 0);
        bl_uniform_int(program, "u_samples", ms->samples);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms->ms_color);
        glBindVertexArray(vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
        ok = bl_target_read(&same, &read);
    }
    for (size_t p = 0; ok && p < (size_t)ms->width * ms->height; p++)
        if (read.pixels[4 * p] < 0.5f)
            r->agree[p] = 0;
    bl_image_free(&read);
    bl_target_destroy(&same);
    return ok;
}

/* At --pixel: what pass i did to the pixel (where it drew what the pixel shows). */
static bool sample_pixel(step_run *r, int i, const bl_image *mask)
{
    bl_app *app = r->app;
    bl_step_record *rec = &r->rec[i];
    const bl_sample *s = app->sample;
    const int px = app->cli.pixel[0], py = app->cli.pixel[1];
    bl_image raw = {0};
    if (r->fixed_point && !bl_step_draw_term(r, i, &r->raw_term, 0.0f, &raw))
        return false;
    const bl_image *before = i ? &r->rec[i - 1].total_img : &r->cleared;
    int *xy = rec->xy;
    xy[0] = px, xy[1] = py;
    if (s->pixel_source) { /* a resized pass: where it drew what the output pixel shows */
        s->pixel_source(r->passes[i], &app->frame, px, py, xy);
        xy[0] = xy[0] < 0 ? 0 : xy[0] >= r->frame->width ? r->frame->width - 1 : xy[0];
        xy[1] = xy[1] < 0 ? 0 : xy[1] >= r->frame->height ? r->frame->height - 1 : xy[1];
    }
    memcpy(rec->before, bl_image_at(before, xy[0], xy[1]), sizeof rec->before);
    memcpy(rec->at, bl_image_at(&rec->term_img, xy[0], xy[1]), sizeof rec->at);
    memcpy(rec->raw, bl_image_at(r->fixed_point ? &raw : &rec->term_img, xy[0], xy[1]), sizeof rec->raw);
    rec->touched = *bl_image_at(mask, xy[0], xy[1]) > 0;
    rec->agree_at = !r->agree || r->agree[(size_t)xy[1] * r->frame->width + xy[0]] > 0;
    if (s->pixel_parts && rec->touched) {
        bl_pixel_point at = bl_step_pixel_point(&app->frame, r->frame, xy[0], xy[1]);
        int count = s->pixel_parts(r->passes[i], &app->frame, &at, rec->parts);
        rec->part_count = count < 0 ? 0 : count > BL_MAX_PARTS ? BL_MAX_PARTS : count;
    }
    bl_image_free(&raw);
    return true;
}

/* dir/name written, and taken back if the run fails later (the step's files come whole, with their
 * steps.json, or not at all). No directory (--pixel alone): nothing written. */
static bool write_step_file(const step_run *r, const char *name, const bl_image *img, const bl_text *text, char *err,
                            size_t errlen)
{
    if (!r->dir)
        return true;
    char path[4200];
    int n = snprintf(path, sizeof path, "%s/%s", r->dir, name);
    if (n < 0 || (size_t)n >= sizeof path) {
        snprintf(err, errlen, "directory name too long");
        return false;
    }
    bool ok = img ? bl_image_write(path, img, err, errlen) : bl_file_write(path, text->data, text->length, err, errlen);
    if (ok)
        bl_file_cleanup_add(path, false);
    return ok;
}

/* The three images of pass i (four where multisampled: the samples' agreement). */
static bool write_pass_files(step_run *r, int i, const bl_image *mask)
{
    bl_step_record *rec = &r->rec[i];
    bool ok = write_step_file(r, rec->total, &rec->total_img, NULL, r->err, sizeof r->err) &&
              write_step_file(r, rec->term, &rec->term_img, NULL, r->err, sizeof r->err) &&
              write_step_file(r, rec->mask, mask, NULL, r->err, sizeof r->err);
    if (ok && r->agree) {
        bl_image agree = {.width = r->frame->width, .height = r->frame->height, .channels = 1, .pixels = r->agree};
        ok = write_step_file(r, rec->agree, &agree, NULL, r->err, sizeof r->err);
    }
    return ok;
}

/* Pass i's fragments, where it blends: counted, and where more than one drew at a pixel, the first
 * ones apart, each alone (the last is the term); rec's files, and at --pixel its fragments there. */
static bool count_fragments(step_run *r, int i, const bl_image *mask)
{
    bl_step_record *rec = &r->rec[i];
    const char *ext = bl_target_is_float(r->frame) ? "exr" : "png";
    bl_image counts = {0};
    bool ok = draw_term_stencil(r, i, &r->term, 0.0f, STENCIL_COUNT, &counts);
    rec->counted = ok;
    int most = 0, width = r->frame->width;
    for (size_t p = 0; rec->counted && p < (size_t)width * r->frame->height; p++) {
        int n = (int)lroundf(counts.pixels[4 * p] * COUNT_SCALE);
        most = mask->pixels[p] > 0 && n > most ? n : most;
        if (mask->pixels[p] > 0 && n == 0 && (!r->agree || r->agree[p] > 0))
            rec->counted = false; /* a fragment drew uncounted (a pass that writes the stencil too) */
    }
    most = rec->counted ? most : 0;
    if (rec->counted && r->pixel) {
        rec->fragments = (int)lroundf(bl_image_at(&counts, rec->xy[0], rec->xy[1])[0] * COUNT_SCALE);
        int last = rec->fragments < BL_MAX_FRAGMENTS ? rec->fragments : BL_MAX_FRAGMENTS;
        if (last > 0)
            memcpy(rec->fragment_src[last - 1], rec->at, sizeof rec->at);
    }
    if (rec->counted) {
        snprintf(rec->counts_file, sizeof rec->counts_file, "%02d_%s_fragments.png", i + 1, rec->name);
        ok = write_step_file(r, rec->counts_file, &counts, NULL, r->err, sizeof r->err);
        /* Every pixel's apart for the step's directory; --pixel alone, its own. */
        int apart = r->dir ? most : rec->fragments;
        rec->layers = (apart < BL_MAX_FRAGMENTS ? apart : BL_MAX_FRAGMENTS) - 1;
        rec->layers = rec->layers > 0 ? rec->layers : 0;
    }
    for (int k = 1; ok && k <= rec->layers; k++) {
        bl_image layer = {0};
        snprintf(rec->layer_files[k - 1], sizeof rec->layer_files[0], "%02d_%s_fragment_%d.%s", i + 1, rec->name, k,
                 ext);
        ok = draw_term_stencil(r, i, &r->term, 0.0f, k, &layer) &&
             write_step_file(r, rec->layer_files[k - 1], &layer, NULL, r->err, sizeof r->err);
        if (ok && r->pixel && k < rec->fragments)
            memcpy(rec->fragment_src[k - 1], bl_image_at(&layer, rec->xy[0], rec->xy[1]), sizeof rec->at);
        bl_image_free(&layer);
    }
    bl_image_free(&counts);
    return ok;
}

/* After pass i: its total read, its term drawn twice, its mask, the pixel, its files. */
static bool after_pass(void *ctx, int i, int pass, const bl_blend_state *blend, int states)
{
    step_run *r = ctx;
    bl_app *app = r->app;
    bl_step_record *rec = &r->rec[i];
    const char *ext = bl_target_is_float(r->frame) ? "exr" : "png";
    rec->name = app->sample->passes[pass].name;
    snprintf(rec->total, sizeof rec->total, "%02d_%s_total.%s", i + 1, rec->name, ext);
    snprintf(rec->term, sizeof rec->term, "%02d_%s_term.%s", i + 1, rec->name, ext);
    snprintf(rec->mask, sizeof rec->mask, "%02d_%s_mask.png", i + 1, rec->name);
    snprintf(rec->agree, sizeof rec->agree, "%02d_%s_samples.png", i + 1, rec->name);
    rec->blend = *blend, rec->blend_states = states;
    if (states > 1)
        bl_note("--step: pass %s draws with more than one blend state; steps.json lists the first", rec->name);
    if (r->samples > 1 && !bl_pass_output_space(app, pass))
        bl_target_resolve(r->frame);
    bl_image on_white = {0}, mask = {0};
    bool many = r->samples > 1 && !bl_pass_output_space(app, pass);
    bool ok = bl_target_read(r->frame, &rec->total_img) && (!many || samples_agree(r, r->frame)) &&
              bl_step_draw_term(r, i, &r->term, 0.0f, &rec->term_img) && (!many || samples_agree(r, &r->term)) &&
              bl_step_draw_term(r, i, &r->term, 1.0f, &on_white) &&
              bl_image_alloc(&mask, r->frame->width, r->frame->height, 1);
    if (ok) {
        mask_of(r, &rec->term_img, &on_white, &mask);
        ok = (!r->pixel || sample_pixel(r, i, &mask)) && write_pass_files(r, i, &mask) &&
             (!blend->enabled || count_fragments(r, i, &mask));
    } else if (!r->err[0]) {
        snprintf(r->err, sizeof r->err, "cannot read pass %s back", rec->name);
    }
    bl_image_free(&on_white);
    bl_image_free(&mask);
    ok = ok && bl_gl_check(app->sample->name);
    if (!ok && !r->err[0])
        snprintf(r->err, sizeof r->err, "GL error");
    return ok;
}

/* ---- after the passes ---- */

static void json_blend(bl_json *j, const bl_blend_state *b, int states)
{
    bl_json_object(j, "blend", true);
    bl_json_bool(j, "enabled", b->enabled);
    bl_json_str(j, "equation", bl_gl_enum_name(b->equation));
    bl_json_str(j, "src", bl_gl_enum_name(b->src));
    bl_json_str(j, "dst", bl_gl_enum_name(b->dst));
    bl_json_str(j, "equation_alpha", bl_gl_enum_name(b->equation_alpha));
    bl_json_str(j, "src_alpha", bl_gl_enum_name(b->src_alpha));
    bl_json_str(j, "dst_alpha", bl_gl_enum_name(b->dst_alpha));
    bl_json_array(j, "constant", true);
    for (int c = 0; c < 4; c++)
        bl_json_num(j, NULL, b->constant[c], -9);
    bl_json_end(j);
    if (states > 1)
        bl_json_bool(j, "mixed", true);
    bl_json_end(j);
}

/* steps.json: the sample, the method, the frame, and each pass's files and blend. */
static void steps_json(const step_run *r, bl_text *text)
{
    const bl_sample *s = r->app->sample;
    const bl_target *f = r->frame;
    bl_json j;
    bl_json_begin(&j, text);
    bl_json_str(&j, "sample", s->name);
    bl_json_str(&j, "method", s->methods[r->app->frame.method].name);
    bl_json_array(&j, "size", true);
    bl_json_int(&j, NULL, f->width);
    bl_json_int(&j, NULL, f->height);
    bl_json_end(&j);
    bl_json_str(&j, "format", f->format == GL_RGBA8 ? "rgba8" : f->format == GL_RGBA16F ? "rgba16f" : "rgba32f");
    bl_json_int(&j, "samples", r->samples);
    bl_json_array(&j, "clear", true);
    for (int c = 0; c < 4; c++)
        bl_json_num(&j, NULL, s->clear_color[c], -9);
    bl_json_end(&j);
    bl_json_array(&j, "passes", false);
    for (int i = 0; i < r->n; i++) {
        const bl_step_record *rec = &r->rec[i];
        bl_json_object(&j, NULL, true);
        bl_json_int(&j, "index", i + 1);
        bl_json_str(&j, "name", rec->name);
        bl_json_str(&j, "term", rec->term);
        bl_json_str(&j, "total", rec->total);
        bl_json_str(&j, "mask", rec->mask);
        if (r->samples > 1)
            bl_json_str(&j, "samples_agree", rec->agree);
        json_blend(&j, &rec->blend, rec->blend_states);
        if (rec->blend.enabled) { /* how many fragments blended at each pixel, and each apart */
            bl_json_bool(&j, "fragments_counted", rec->counted);
            if (rec->counted) {
                bl_json_object(&j, "fragments", true);
                bl_json_str(&j, "counts", rec->counts_file);
                bl_json_int(&j, "scale", COUNT_SCALE);
                bl_json_array(&j, "first", true);
                for (int k = 0; k < rec->layers; k++)
                    bl_json_str(&j, NULL, rec->layer_files[k]);
                bl_json_end(&j);
                bl_json_end(&j);
            }
        }
        bl_json_end(&j);
    }
    bl_json_finish(&j);
}

/* steps.json, contact.png, and at --pixel the history (and pixel.json). */
static bool write_summaries(step_run *r, bl_text *hud, bl_text *full, bl_text *cells)
{
    bl_text steps = {0}, pixel = {0};
    bl_image sheet = {0};
    steps_json(r, &steps);
    bool ok = steps.data && write_step_file(r, "steps.json", NULL, &steps, r->err, sizeof r->err);
    if (ok && r->dir)
        ok = bl_contact_sheet(r->app, r->rec, r->n, r->samples, &sheet) &&
             write_step_file(r, "contact.png", &sheet, NULL, r->err, sizeof r->err);
    if (ok && r->pixel)
        ok = bl_pixel_history(r->app, r->rec, r->n, r->fixed_point, r->samples, hud, full, cells,
                              r->dir ? &pixel : NULL) &&
             write_step_file(r, "pixel.json", NULL, &pixel, r->err, sizeof r->err);
    if (!ok && !r->err[0])
        snprintf(r->err, sizeof r->err, "out of memory");
    bl_image_free(&sheet);
    bl_text_free(&steps);
    bl_text_free(&pixel);
    return ok;
}

static void free_run(step_run *r)
{
    for (int i = 0; i < r->n; i++) {
        bl_image_free(&r->rec[i].term_img);
        bl_image_free(&r->rec[i].total_img);
    }
    bl_image_free(&r->cleared);
    free(r->agree);
    bl_target_destroy(&r->raw_term);
    bl_target_destroy(&r->saved);
    bl_target_destroy(&r->term);
}

/* A message that names a file in the staging directory names it in the user's directory instead:
 * the staging directory is the run's own business, and is gone once the run ends. */
static void name_the_users_directory(char *text, size_t size, const char *staging, const char *users)
{
    char out[sizeof((step_run *)0)->err];
    size_t at = 0, n = strlen(staging);
    for (const char *p = text; *p && at + 1 < sizeof out;) {
        if (!strncmp(p, staging, n)) {
            at += (size_t)snprintf(out + at, sizeof out - at, "%s", users);
            p += n;
        } else {
            out[at++] = *p++;
        }
    }
    out[at < sizeof out ? at : sizeof out - 1] = '\0';
    snprintf(text, size, "%s", out);
}

int bl_step_write(bl_app *app, const char *dir, bl_text *hud, bl_text *full, bl_text *cells)
{
    static step_run r; /* large: every pass's images */
    r = (step_run){.app = app, .dir = dir, .pixel = app->cli.has_pixel};
    r.frame = bl_render_target(app, app->frame.method);
    if (!r.frame) {
        bl_error("--step: no target");
        return 1;
    }
    r.fixed_point = !bl_target_is_float(r.frame);
    r.samples = r.frame->samples > 1 ? r.frame->samples : 1;
    r.n = bl_method_passes(app->sample, app->frame.method, r.passes);
    if (app->stop >= 0 && app->stop < r.n)
        r.n = app->stop + 1;
    bool ok = make_targets(&r);
    /* The frame before any pass: the clear, as the loop clears it. */
    if (ok && r.pixel) {
        bl_render_clear(app, r.frame->fbo);
        ok = bl_target_read(r.frame, &r.cleared);
        if (!ok)
            snprintf(r.err, sizeof r.err, "cannot read the frame back");
    }
    bl_pass_loop loop = {.capture = BL_CAPTURE_ALL, .before = before_pass, .after = after_pass, .ctx = &r};
    ok = ok && bl_render_passes(app, &loop) && write_summaries(&r, hud, full, cells);
    app->frame.target_fbo = app->frame.source_fbo = r.frame->fbo; /* the frame's own, for --out after --step */
    if (!ok && dir && app->cli.step_dir)
        name_the_users_directory(r.err, sizeof r.err, dir, app->cli.step_dir);
    if (!ok)
        bl_error("%s: %s", r.pixel && !dir ? "--pixel" : "--step", r.err[0] ? r.err : "GL error");
    if (ok && dir) { /* where it will be once the run's outputs are in place */
        char final[4200];
        const char *users = app->cli.step_dir ? app->cli.step_dir : dir;
        snprintf(final, sizeof final, "%s/steps.json", users); /* the record, then the sheet to look at */
        bl_file_announce(final);
        snprintf(final, sizeof final, "%s/contact.png", users);
        bl_file_announce(final);
    }
    free_run(&r);
    return ok ? 0 : 1;
}
