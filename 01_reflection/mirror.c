#include "mirror.h"

#include <math.h>
#include <string.h>

#include "gl.h"
#include "mirror_shaders.h"
#include "shader.h"

bool mirror_plane_from_equation(float a, float b, float c, float d, mirror_plane *out)
{
    double len = sqrt((double)a * a + (double)b * b + (double)c * c);
    if (!(len > 1e-20) || !isfinite(len) || !isfinite(d))
        return false;
    out->n[0] = (float)(a / len), out->n[1] = (float)(b / len), out->n[2] = (float)(c / len);
    out->d = (float)(d / len);
    return true;
}

bool mirror_plane_through(const float normal[3], const float point[3], mirror_plane *out)
{
    mirror_plane p;
    if (!mirror_plane_from_equation(normal[0], normal[1], normal[2], 0, &p))
        return false;
    if (!isfinite(point[0]) || !isfinite(point[1]) || !isfinite(point[2]))
        return false;
    p.d = -(p.n[0] * point[0] + p.n[1] * point[1] + p.n[2] * point[2]);
    *out = p;
    return true;
}

float mirror_signed_distance(const mirror_plane *p, const float x[3])
{
    return p->n[0] * x[0] + p->n[1] * x[1] + p->n[2] * x[2] + p->d;
}

bool mirror_faces(const mirror_plane *p, const float eye[3]) { return mirror_signed_distance(p, eye) > 0.0f; }

void mirror_matrix(const mirror_plane *p, float m[16])
{
    const float *n = p->n;
    for (int col = 0; col < 3; col++) {
        for (int row = 0; row < 3; row++)
            m[col * 4 + row] = (row == col ? 1.0f : 0.0f) - 2.0f * n[row] * n[col];
        m[col * 4 + 3] = 0.0f;
    }
    m[12] = -2.0f * p->d * n[0];
    m[13] = -2.0f * p->d * n[1];
    m[14] = -2.0f * p->d * n[2];
    m[15] = 1.0f;
}

void mirror_point(const mirror_plane *p, const float x[3], float out[3])
{
    float s = 2.0f * mirror_signed_distance(p, x);
    for (int k = 0; k < 3; k++)
        out[k] = x[k] - s * p->n[k];
}

void mirror_clip_plane(const mirror_plane *p, float out[4])
{
    out[0] = p->n[0], out[1] = p->n[1], out[2] = p->n[2], out[3] = p->d;
}

bl_mesh_data mirror_mesh(const bl_mesh_data *src, const mirror_plane *p)
{
    float m[16];
    mirror_matrix(p, m);
    bl_mesh_data out = bl_mesh_copy(src);
    bl_mesh_transform(&out, m);    /* positions, normals and tangents through the mirror */
    bl_mesh_reverse_winding(&out); /* the mirror turned every triangle over: turn it back */
    return out;
}

bool mirror_mark_aperture(const mirror_reflection *r, void (*draw_aperture)(void *ctx), void *ctx)
{
    if (!mirror_faces(r->plane, r->eye))
        return false;
    if (r->scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(r->scissor[0], r->scissor[1], r->scissor[2], r->scissor[3]);
    }
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); /* nothing visible: the stencil only */
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LESS); /* only where the aperture itself is seen, not what hides it */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, r->stencil_ref, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0xFF);
    draw_aperture(ctx);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    return true;
}

bool mirror_draw_reflection(const mirror_reflection *r, mirror_draw_fn *draw_scene, void *ctx)
{
    if (!mirror_faces(r->plane, r->eye))
        return false;
    float matrix[16], clip[4];
    mirror_matrix(r->plane, matrix);
    mirror_clip_plane(r->plane, clip);
    const bool stencil = r->mask == MIRROR_MASK_STENCIL || r->mask == MIRROR_MASK_STENCIL_CLIPPED;
    const bool clipped = r->mask == MIRROR_MASK_STENCIL_CLIPPED;
    if (r->scissor) { /* the reflection can land in the mirror's rectangle only */
        glEnable(GL_SCISSOR_TEST);
        glScissor(r->scissor[0], r->scissor[1], r->scissor[2], r->scissor[3]);
    }
    glDisable(GL_BLEND);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (stencil) { /* only where mirror_mark_aperture wrote this mirror's reference */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, r->stencil_ref, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilMask(0);
    }
    if (clipped) /* whatever lies behind the mirror is cut away before it is reflected */
        glEnable(GL_CLIP_DISTANCE0);
    /* The matrix's determinant is -1: every reflected triangle turns over, so its front face is
     * clockwise. Premirrored data was turned back when it was built. */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(r->mask == MIRROR_PREMIRRORED ? GL_CCW : GL_CW);
    const mirror_view view = {.matrix = r->mask == MIRROR_PREMIRRORED ? NULL : matrix,
                              .clip_plane = clipped ? clip : NULL,
                              .scissor = r->scissor};
    draw_scene(&view, ctx);
    glFrontFace(GL_CCW);
    glDisable(GL_CLIP_DISTANCE0);
    glStencilMask(0xFF);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    return true;
}

void mirror_draw_surfaces(const bl_lit *lit, const float view_projection[16], const float light[3],
                          const mirror_surface *surfaces, int count)
{
    glEnable(GL_BLEND); /* colour: src a + dst (1 - a); alpha: the frame's, kept */
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    bl_lit_begin(lit, view_projection, light);
    for (int k = 0; k < count; k++)
        bl_lit_draw(lit, surfaces[k].mesh, surfaces[k].texture, NULL, surfaces[k].tint, surfaces[k].alpha);
    glDisable(GL_BLEND);
}

void mirror_room_init(mirror_room *m, unsigned parts)
{
    *m = (mirror_room){.aperture = {BL_ROOM_FLOOR, BL_ROOM_OPENING}, .alpha = {0.6f, 0.2f}};
    mirror_plane_through((float[]){0, 1, 0}, (float[]){0, 0, 0}, &m->plane[MIRROR_FLOOR]);
    mirror_plane_through((float[]){0, 0, 1}, (float[]){0, 0, -BL_ROOM_HALF_WIDTH}, &m->plane[MIRROR_WALL]);
    m->reflected_parts[MIRROR_FLOOR] = parts & ~(1u << BL_ROOM_FLOOR);
    /* The wall mirror reflects neither the wall it hangs in nor its own glass. */
    m->reflected_parts[MIRROR_WALL] = parts & ~((1u << BL_ROOM_BACK_WALL) | (1u << BL_ROOM_OPENING));
}

bool mirror_texture_init(mirror_texture *t)
{
    *t = (mirror_texture){0};
    t->program = bl_program("01_reflection/mirror.glsl", shader_mirror, NULL);
    return t->program != 0;
}

void mirror_texture_cleanup(mirror_texture *t)
{
    bl_target_destroy(&t->target);
    if (t->program)
        glDeleteProgram(t->program);
    *t = (mirror_texture){0};
}

bool mirror_draw_reflection_to_texture(const mirror_reflection *r, mirror_texture *t, float scale, GLuint target_fbo,
                                       int output_width, int output_height, mirror_draw_fn *draw_scene, void *ctx)
{
    t->drawn = false;
    if (!r->scissor || !mirror_faces(r->plane, r->eye))
        return false;
    int w = (int)ceilf(scale * (float)r->scissor[2]), h = (int)ceilf(scale * (float)r->scissor[3]);
    if (w < 1 || h < 1)
        return false;
    if (t->target.width < w || t->target.height < h) { /* grown, never shrunk: no texture made a frame */
        char err[256];
        int grow_w = w > t->target.width ? w : t->target.width, grow_h = h > t->target.height ? h : t->target.height;
        bl_target_destroy(&t->target);
        if (!bl_target_create(&t->target, grow_w, grow_h, GL_RGBA8, err, sizeof err))
            return false;
        glBindTexture(GL_TEXTURE_2D, t->target.color); /* the edge texel at the texture's edge, not wrapped */
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    t->scale = scale;
    memcpy(t->rect, r->scissor, sizeof t->rect);
    float matrix[16], clip[4];
    mirror_matrix(r->plane, matrix);
    mirror_clip_plane(r->plane, clip);
    glBindFramebuffer(GL_FRAMEBUFFER, t->target.fbo);
    /* The camera's own projection, shifted and scaled so that the rectangle fills the texture. */
    glViewport((int)lroundf(-scale * (float)r->scissor[0]), (int)lroundf(-scale * (float)r->scissor[1]),
               (int)lroundf(scale * (float)output_width), (int)lroundf(scale * (float)output_height));
    glDisable(GL_SCISSOR_TEST);
    /* With the frame's own clear colour (GL's clear colour is still the run loop's): where nothing is
     * reflected, the mirror shows the background, as a reflection drawn into the frame would. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_BLEND);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CLIP_DISTANCE0); /* behind the mirror nothing may come through: no room masks a texture */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW); /* the reflection turns every triangle over */
    const mirror_view view = {.matrix = matrix, .clip_plane = clip, .scissor = r->scissor};
    draw_scene(&view, ctx);
    glFrontFace(GL_CCW);
    glDisable(GL_CLIP_DISTANCE0);
    glBindFramebuffer(GL_FRAMEBUFFER, target_fbo);
    glViewport(0, 0, output_width, output_height);
    t->drawn = true;
    return true;
}

void mirror_draw_textured(const mirror_texture *t, const bl_mesh *aperture, const float view_projection[16],
                          int output_width, int output_height)
{
    if (!t->drawn)
        return;           /* no reflection this frame (the mirror faced away, or was off the screen) */
    glDisable(GL_BLEND);  /* the reflection itself: replace, depth tested but not written, so that the */
    glDepthFunc(GL_LESS); /* mirror's own surface, at this same depth, still passes LESS after it */
    glDepthMask(GL_FALSE);
    glUseProgram(t->program);
    bl_uniform_mat4(t->program, "u_view_projection", view_projection);
    bl_uniform_vec2(t->program, "u_output", (float[]){(float)output_width, (float)output_height});
    bl_uniform_vec2(t->program, "u_origin", (float[]){(float)t->rect[0], (float)t->rect[1]});
    bl_uniform_vec2(t->program, "u_texels",
                    (float[]){t->scale / (float)t->target.width, t->scale / (float)t->target.height});
    bl_uniform_int(t->program, "u_reflection", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t->target.color);
    bl_mesh_draw(aperture);
    glDepthMask(GL_TRUE);
}
