/* The step-through's views (step_parts.h): what a pixel sees (the rays through it and the surface
 * there, for a pixel's parts), the window's and the page's term view, a click's history. */
#include "step_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness_shaders.h"
#include "render.h"
#include "shader.h"

/* ---- what a pixel sees ---- */

/* The world point at pixel (x, y) (from the top left, its centre at + 0.5) of target, at window depth
 * depth (0 near, 1 far), through the inverse of the camera's view-projection. */
static void unproject(const mat4 inverse, const bl_target *target, float x, float y, float depth, float out[3])
{
    vec4 clip = {(x + 0.5f) / target->width * 2 - 1, 1 - (y + 0.5f) / target->height * 2, 2 * depth - 1, 1}, world;
    glm_mat4_mulv((vec4 *)inverse, clip, world);
    glm_vec3_scale(world, 1 / world[3], out);
}

/* The unit direction from the camera's eye through pixel (x, y) of target. */
static void pixel_ray(const bl_camera *c, const mat4 inverse, const bl_target *target, float x, float y, float out[3])
{
    unproject(inverse, target, x, y, 1, out);
    glm_vec3_sub(out, (float *)c->eye, out);
    glm_vec3_normalize(out);
}

/* What the pixel x, y (from the top left) of target sees through the frame's camera: the rays, and
 * the nearest surface in the depth buffer. The depth is read back where GL allows it: WebGL 2 reads
 * no depth (GL_DEPTH_COMPONENT is an invalid format there, which the browser's console would show
 * at every click), so a page's pixel has no surface. */
bl_pixel_point bl_step_pixel_point(const bl_frame *f, const bl_target *target, int x, int y)
{
    bl_pixel_point at = {0};
    const bl_camera *c = f->camera;
    mat4 inverse;
    glm_mat4_inv((vec4 *)c->view_projection, inverse);
    glm_vec3_copy((float *)c->eye, at.eye);
    pixel_ray(c, inverse, target, (float)x, (float)y, at.ray);
    pixel_ray(c, inverse, target, (float)x + 1, (float)y, at.next_ray[0]);
    pixel_ray(c, inverse, target, (float)x, (float)y + 1, at.next_ray[1]);
    float depth = 1;
#ifndef __EMSCRIPTEN__
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target->fbo);
    glReadPixels(x, target->height - 1 - y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
#endif
    if (glGetError() == GL_NO_ERROR && depth < 1) {
        unproject(inverse, target, (float)x, (float)y, depth, at.surface);
        at.has_surface = true;
    }
    return at;
}

/* ---- the window's and the page's term view, and a click's history ---- */

/* The term as the contact sheet shows it, over a checkerboard by its alpha (term_shown.glsl). */
static const bl_target *over_checkerboard(bl_app *app, const bl_target *term)
{
    bl_target *shown = &app->term_targets[2];
    char err[256];
    if (!app->term_program) {
        app->term_program = bl_program("common/harness/shaders/term_shown.glsl", shader_term_shown, shader_fullscreen);
        glGenVertexArrays(1, &app->term_vao);
    }
    if (shown->fbo && (shown->width != term->width || shown->height != term->height))
        bl_target_destroy(shown);
    if (!app->term_program ||
        (!shown->fbo && !bl_target_create(shown, term->width, term->height, GL_RGBA8, err, sizeof err)))
        return term;
    bl_render_reset_state(shown->fbo, shown->width, shown->height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUseProgram(app->term_program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, term->color);
    bl_uniform_int(app->term_program, "u_term", 0);
    glBindVertexArray(app->term_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    return shown;
}

const bl_target *bl_step_term(bl_app *app)
{
    static step_run r;
    bl_target *frame = bl_render_target(app, app->frame.method), *saved = &app->term_targets[0],
              *term = &app->term_targets[1];
    int passes[BL_MAX_PASSES], n = bl_method_passes(app->sample, app->frame.method, passes);
    if (!frame || app->stop < 0 || app->stop >= n)
        return NULL;
    char err[256];
    for (int k = 0; k < 2; k++)
        if (app->term_targets[k].fbo && (app->term_targets[k].format != frame->format ||
                                         (k == 1 && app->term_targets[k].samples != frame->samples)))
            bl_target_destroy(&app->term_targets[k]); /* another method's, or another count of samples */
    bool ok = (saved->fbo || bl_target_create(saved, frame->width, frame->height, frame->format, err, sizeof err)) &&
              (term->fbo || bl_target_create_multisampled(term, frame->width, frame->height, frame->format,
                                                          frame->samples, err, sizeof err));
    if (!ok) {
        bl_error("the term view: %s", err);
        return NULL;
    }
    /* The frame as it was before the pass, into saved (its depth and stencil for the term); the pass
     * alone over it, into term. */
    r = (step_run){.app = app, .frame = saved, .saved = *saved, .samples = frame->samples};
    memcpy(r.passes, passes, sizeof passes);
    bl_pass_loop before = {.target = saved, .count = app->stop, .limited = true};
    ok = bl_render_passes(app, &before) && bl_step_draw_term(&r, app->stop, term, 0.0f, NULL);
    app->frame.target_fbo = app->frame.source_fbo = frame->fbo;
    return ok ? over_checkerboard(app, term) : NULL;
}

void bl_step_term_free(bl_app *app)
{
    for (int k = 0; k < 3; k++)
        bl_target_destroy(&app->term_targets[k]);
    if (app->term_program)
        glDeleteProgram(app->term_program);
    if (app->term_vao)
        glDeleteVertexArrays(1, &app->term_vao);
    app->term_program = app->term_vao = 0;
}

static void empty(bl_text *t)
{
    if (t && t->data)
        t->data[0] = '\0';
    if (t)
        t->length = 0;
}

int bl_step_pixel(bl_app *app, int x, int y, bl_text *hud, bl_text *full, bl_text *cells)
{
    bl_cli saved = app->cli;
    app->cli.has_pixel = true, app->cli.pixel[0] = x, app->cli.pixel[1] = y;
    empty(hud);
    empty(full);
    empty(cells);
    int status = bl_step_write(app, NULL, hud, full, cells);
    app->cli = saved;
    return status;
}
