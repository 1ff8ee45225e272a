/* The bench's calibration (bench_parts.h): what a fragment, a vertex and a triangle cost at the
 * bench's size, measured in the same run before any row, so a frame's time can be read against
 * its fill and geometry bounds. */
#include "bench_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "room.h"
#include "shader.h"
#include "texture.h"
#include "harness_shaders.h"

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

calibration bench_calibrate(bl_app *app)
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
