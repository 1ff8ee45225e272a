#include "mirror.h"

#include <math.h>
#include <string.h>

#include "gl.h"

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

bool mirror_faces(const mirror_plane *p, const float eye[3])
{
    return mirror_signed_distance(p, eye) > 0.0f;
}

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
    bl_mesh_transform(&out, m);      /* positions, normals and tangents through the mirror */
    bl_mesh_reverse_winding(&out);   /* the mirror turned every triangle over: turn it back */
    return out;
}

void mirror_begin_reversed_winding(void) { glFrontFace(GL_CW); }

void mirror_end_reversed_winding(void) { glFrontFace(GL_CCW); }

void mirror_stencil_mark(int ref)
{
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, ref, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0xFF);
}

void mirror_stencil_only(int ref)
{
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, ref, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0);
}

void mirror_stencil_mark_aperture(int ref)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    mirror_stencil_mark(ref);
}

void mirror_stencil_end_aperture(void)
{
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

void mirror_begin_surfaces(void)
{
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

bool mirror_begin_scissor(const float view_projection[16], const bl_hull aperture, const int viewport[4], int rect[4])
{
    if (!bl_screen_rect(view_projection, aperture, viewport, rect))
        return false;
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect[0], rect[1], rect[2], rect[3]);
    return true;
}
