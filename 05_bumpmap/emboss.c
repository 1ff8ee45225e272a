#include "emboss.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "shader.h"
#include "texture.h"
#include "bump_shaders.h"

float emboss_wind_down(float lz)
{
    float x = lz / 0.3f;
    if (!(x > 0))
        return 0.0f;
    return x >= 1 ? 1.0f : x * x * (3 - 2 * x);
}

static bool finite3(const float v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

void emboss_vertex(const float position[3], const float normal[3], const float tangent[4], const float light[3],
                   float texel, float texels, emboss_shift *out)
{
    *out = (emboss_shift){0};
    vec3 l, n;
    glm_vec3_sub((float *)light, (float *)position, l);
    /* Scaled by its largest component first, so a light far away (1e30) still gives a direction
     * where squaring its distance would overflow. */
    float big = glm_max(fabsf(l[0]), glm_max(fabsf(l[1]), fabsf(l[2])));
    if (!finite3(position) || !finite3(light) || !finite3(normal) || !(big > 0) || !isfinite(big))
        return; /* no direction to the light (it sits on the vertex), or nothing sane to work with */
    glm_vec3_scale(l, 1.0f / big, l);
    float len = glm_vec3_norm(l), nlen = glm_vec3_norm((float *)normal);
    if (!(nlen > 0))
        return;
    glm_vec3_scale(l, 1.0f / len, l);
    glm_vec3_scale((float *)normal, 1.0f / nlen, n);
    float lz = glm_vec3_dot(l, n);
    if (!(lz > 0))
        return; /* behind the surface or in its plane: unlit, and no bumps either */
    out->lz = lz;
    /* The tangent frame, orthonormalised; a degenerate tangent falls back to any basis. */
    vec3 t, b;
    glm_vec3_copy((float *)tangent, t);
    glm_vec3_muladds(n, -glm_vec3_dot(n, t), t); /* t -= n (n.t) */
    float tlen = glm_vec3_norm(t);
    if (!(tlen > 1e-6f) || !isfinite(tlen)) {
        vec3 a = {1, 0, 0};
        if (fabsf(n[0]) > 0.9f)
            glm_vec3_copy((vec3){0, 1, 0}, a);
        glm_vec3_crossn(a, n, t);
        glm_vec3_cross(n, t, t);
        glm_vec3_normalize(t);
    } else {
        glm_vec3_scale(t, 1.0f / tlen, t);
    }
    glm_vec3_cross(n, t, b);
    if (tangent[3] < 0)
        glm_vec3_negate(b);
    /* L projected onto the surface is l - lz n; its components along t and b are l.t and l.b. */
    float k = texel * texels * emboss_wind_down(lz);
    out->shift[0] = glm_vec3_dot(l, t) * k;
    out->shift[1] = glm_vec3_dot(l, b) * k;
}

float *emboss_heights(int size)
{
    float *h = malloc((size_t)size * (size_t)size * sizeof *h);
    if (!h)
        return NULL;
    const int cell = size / 16 > 2 ? size / 16 : 2;
    const float radius = 0.42f * (float)cell;
    for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++) {
            float dx = (float)(x % cell) + 0.5f - 0.5f * (float)cell,
                  dy = (float)(y % cell) + 0.5f - 0.5f * (float)cell;
            float r2 = (dx * dx + dy * dy) / (radius * radius);
            float dome = r2 < 1 ? (1 - r2) * (1 - r2) : 0; /* smooth at the rim */
            h[y * size + x] = dome;
        }
    return h;
}

void emboss_tangent_normal(const float *heights, int size, float scale, int x, int y, float out[3])
{
    int xm = (x + size - 1) % size, xp = (x + 1) % size, ym = (y + size - 1) % size, yp = (y + 1) % size;
    float ds = 0.5f * (heights[y * size + xp] - heights[y * size + xm]);
    float dt = 0.5f * (heights[yp * size + x] - heights[ym * size + x]);
    vec3 n = {-scale * ds, -scale * dt, 1};
    glm_vec3_normalize(n);
    glm_vec3_copy(n, out);
}

bool emboss_surface_init(emboss_surface *s, const bl_mesh_data *mesh, GLuint texture)
{
    memset(s, 0, sizeof *s);
    s->data = bl_mesh_copy(mesh);
    s->shifted_data = bl_mesh_copy(mesh);
    s->texture = texture;
    if (!s->data.vertex_count || !s->shifted_data.vertex_count)
        return false;
    s->mesh = bl_mesh_upload(&s->data, false);
    s->shifted = bl_mesh_upload(&s->shifted_data, true);
    return true;
}

bool emboss_height_textures(int size, GLuint *heights8, GLuint *heights_float)
{
    float *h = emboss_heights(size);
    if (!h)
        return false;
    *heights8 = bl_texture_gray(size, size, h, GL_R8, GL_REPEAT);
    *heights_float = bl_texture_gray(size, size, h, GL_R32F, GL_REPEAT);
    free(h);
    return true;
}

void emboss_surface_update(emboss_surface *s, const float light[3], float texel, float texels)
{
    for (int i = 0; i < s->data.vertex_count; i++) {
        const bl_vertex *v = &s->data.vertices[i];
        bl_vertex *out = &s->shifted_data.vertices[i];
        emboss_shift e;
        emboss_vertex(v->position, v->normal, v->tangent, light, texel, texels, &e);
        /* Lz, and the shift itself for the variants that read h at both coordinates in one pass. */
        out->color[0] = e.lz, out->color[1] = e.shift[0], out->color[2] = e.shift[1], out->color[3] = 1;
        out->texcoord[0] = v->texcoord[0] + e.shift[0];
        out->texcoord[1] = v->texcoord[1] + e.shift[1];
    }
    bl_mesh_update_vertices(&s->shifted, &s->shifted_data);
}

/* The 8-bit height map as GL_LINEAR with GL_REPEAT reads it at (s, t). */
static float height_at(const float *heights, int size, float s, float t)
{
    float x = s * size - 0.5f, y = t * size - 0.5f, fx = x - floorf(x), fy = y - floorf(y);
    int x0 = (int)floorf(x), y0 = (int)floorf(y);
    float h[2][2];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int xi = ((x0 + i) % size + size) % size, yj = ((y0 + j) % size + size) % size;
            h[j][i] = roundf(heights[yj * size + xi] * 255) / 255;
        }
    return (h[0][0] * (1 - fx) + h[0][1] * fx) * (1 - fy) + (h[1][0] * (1 - fx) + h[1][1] * fx) * fy;
}

int emboss_pixel_parts(const emboss_surface *surfaces, int count, const float *heights, int size, const float light[3],
                       float bump_scale, float shift_texels, const float eye[3], const float ray_next[2][3],
                       const float p[3], bl_pixel_part *parts)
{
    for (int i = 0; i < count; i++) {
        const bl_mesh_data *m = &surfaces[i].data;
        int triangle;
        float w[3];
        if (!bl_mesh_locate(m, p, 2e-3f, &triangle, w))
            continue;
        float lz = 0, shift[2] = {0, 0}, st[2] = {0, 0};
        for (int k = 0; k < 3; k++) { /* what the passes interpolate: each vertex's Lz, shift and (s, t) */
            const bl_vertex *corner = &m->vertices[m->indices[3 * triangle + k]];
            emboss_shift e;
            emboss_vertex(corner->position, corner->normal, corner->tangent, light, 1.0f / size, shift_texels, &e);
            lz += w[k] * e.lz;
            for (int c = 0; c < 2; c++)
                shift[c] += w[k] * e.shift[c], st[c] += w[k] * corner->texcoord[c];
        }
        /* The texture's footprint: where the next pixels' rays meet this triangle's plane, their (s, t). */
        const bl_vertex *v[3];
        for (int k = 0; k < 3; k++)
            v[k] = &m->vertices[m->indices[3 * triangle + k]];
        vec3 ab, ac, normal, to_plane;
        glm_vec3_sub((float *)v[1]->position, (float *)v[0]->position, ab);
        glm_vec3_sub((float *)v[2]->position, (float *)v[0]->position, ac);
        glm_vec3_cross(ab, ac, normal);
        glm_vec3_sub((float *)v[0]->position, (float *)eye, to_plane);
        float footprint = 0;
        for (int r = 0; r < 2; r++) {
            float *ray = (float *)ray_next[r], along = glm_vec3_dot(ray, normal), q[3], wq[3];
            if (fabsf(along) < 1e-9f)
                continue;
            glm_vec3_scale(ray, glm_vec3_dot(to_plane, normal) / along, q);
            glm_vec3_add(q, (float *)eye, q);
            if (!bl_triangle_weights(v[0]->position, v[1]->position, v[2]->position, q, wq))
                continue;
            float d[2] = {-st[0], -st[1]};
            for (int k = 0; k < 3; k++)
                d[0] += wq[k] * v[k]->texcoord[0], d[1] += wq[k] * v[k]->texcoord[1];
            footprint = fmaxf(footprint, hypotf(d[0], d[1]) * size);
        }
        float h = height_at(heights, size, st[0], st[1]),
              shifted = height_at(heights, size, st[0] + shift[0], st[1] + shift[1]);
        parts[0] = (bl_pixel_part){"Lz", lz};
        parts[1] = (bl_pixel_part){"shift Ls (texels)", shift[0] * size};
        parts[2] = (bl_pixel_part){"Lt (texels)", shift[1] * size};
        /* Minified (more than a texel a pixel), GL reads a smaller mipmap than these base-level heights. */
        parts[3] = (bl_pixel_part){"texels a pixel", footprint};
        parts[4] = (bl_pixel_part){.value = h};
        parts[5] = (bl_pixel_part){.value = shifted};
        snprintf(parts[4].name, sizeof parts[4].name, "%s", footprint > 1 ? "h at the base level" : "h");
        snprintf(parts[5].name, sizeof parts[5].name, "%s",
                 footprint > 1 ? "h shifted at the base level" : "h shifted");
        parts[6] = (bl_pixel_part){"k", bump_scale};
        parts[7] = (bl_pixel_part){"k (h - h shifted)", bump_scale * (h - shifted)};
        return 8;
    }
    return 0;
}

void emboss_surface_cleanup(emboss_surface *s)
{
    bl_mesh_destroy(&s->mesh);
    bl_mesh_destroy(&s->shifted);
    bl_mesh_data_free(&s->data);
    bl_mesh_data_free(&s->shifted_data);
    memset(s, 0, sizeof *s);
}

/* The shader's modes (bump.glsl's MODE), by name: what a program draws. */
static const char *const mode_names[] = {EMBOSS_MODE_LIST(BL_MODE_NAME)};

bool emboss_programs_init(emboss_programs *p, const char *surface_glsl)
{
    return bl_programs_by_mode(p->program, EMBOSS_MODE_COUNT, mode_names, "05_bumpmap/bump.glsl", shader_bump,
                               surface_glsl);
}

void emboss_programs_cleanup(emboss_programs *p) { bl_programs_delete(p->program, EMBOSS_MODE_COUNT); }

/* Binds a mode's program with every uniform set: T on unit 0, the heights on unit 1, the normal
 * map on unit 2. */
static void use_program(const emboss_programs *p, int mode, emboss_pass pass, const emboss_view *v,
                        const emboss_surface *s)
{
    GLuint program = p->program[mode];
    glUseProgram(program);
    bl_uniform_mat4(program, "u_view_projection", v->view_projection);
    bl_uniform_int(program, "u_gpu", v->gpu);
    bl_uniform_vec3(program, "u_light", v->light);
    bl_uniform_float(program, "u_bump_scale", v->bump_scale);
    bl_uniform_float(program, "u_texel", v->texel);
    bl_uniform_float(program, "u_shift_texels", v->shift_texels);
    bl_uniform_int(program, "u_texture", 0);
    bl_uniform_int(program, "u_heights", 1);
    bl_uniform_int(program, "u_normals", 2);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, v->heights);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, v->normals);
    glActiveTexture(GL_TEXTURE0);
    if (v->bind_texture)
        v->bind_texture(program, pass, v->texture_ctx);
    else
        glBindTexture(GL_TEXTURE_2D, s->texture);
}

/* Each pass's GL state and program, in the article's order: its four passes, then its two-pass form,
 * then the variants. A row is what the pass writes before it draws: blending (its equation and
 * colour factors; alpha keeps the first pass's 1: GL_ZERO, GL_ONE), the depth test (GL_LESS with
 * writes, the first pass's; GL_LEQUAL without, every later pass drawing the same triangles again),
 * the program, and whether Lz and the shifted coordinates come from the CPU's per-frame copy of the
 * mesh (unless the vertex shader computes them: emboss_gpu). */
typedef struct pass_state {
    bool blend;
    GLenum equation, src, dst;
    GLenum depth;
    int mode;
    bool per_frame_copy;
} pass_state;

static const pass_state passes[EMBOSS_PASS_COUNT] = {
    /* The article's emboss: Lz; + k h; - k h shifted towards the light (EXT_blend_subtract's reverse
     * subtract); x 2 T (dst T + T dst, the doubling modulate). */
    [EMBOSS_PASS_LZ] = {false, GL_FUNC_ADD, GL_ONE, GL_ZERO, GL_LESS, EMBOSS_MODE_LZ, true},
    [EMBOSS_PASS_BUMP] = {true, GL_FUNC_ADD, GL_ONE, GL_ONE, GL_LEQUAL, EMBOSS_MODE_HEIGHT, false},
    [EMBOSS_PASS_BUMP_SHIFTED] = {true, GL_FUNC_REVERSE_SUBTRACT, GL_ONE, GL_ONE, GL_LEQUAL, EMBOSS_MODE_HEIGHT_SHIFTED,
                                  true},
    [EMBOSS_PASS_TEXTURE] = {true, GL_FUNC_ADD, GL_DST_COLOR, GL_SRC_COLOR, GL_LEQUAL, EMBOSS_MODE_TEXTURE, false},
    /* Its two-pass form: "the first two passes ... can be drawn in a single pass using a GL_ADD". */
    [EMBOSS_PASS_LZ_PLUS_BUMP] = {false, GL_FUNC_ADD, GL_ONE, GL_ZERO, GL_LESS, EMBOSS_MODE_LZ_PLUS_HEIGHT, true},
    /* A GL 1.3 combiner form of the subtract: Lz + k h - k h' on two texture units, in one pass. */
    [EMBOSS_PASS_COMBINE] = {false, GL_FUNC_ADD, GL_ONE, GL_ZERO, GL_LESS, EMBOSS_MODE_COMBINE, true},
    /* Without a subtractive equation (NeHe's lesson 22): the neutral 1/2 plus half the bump, plus the
     * inverted shifted height k (1 - h') / 2, then the lit texture multiplied in, doubled. */
    [EMBOSS_PASS_HALF_BUMP] = {false, GL_FUNC_ADD, GL_ONE, GL_ZERO, GL_LESS, EMBOSS_MODE_HALF_HEIGHT, true},
    [EMBOSS_PASS_HALF_INVERTED_SHIFTED] = {true, GL_FUNC_ADD, GL_ONE, GL_ONE, GL_LEQUAL,
                                           EMBOSS_MODE_HALF_INVERTED_SHIFTED, true},
    [EMBOSS_PASS_LIT_TEXTURE] = {true, GL_FUNC_ADD, GL_DST_COLOR, GL_SRC_COLOR, GL_LEQUAL, EMBOSS_MODE_LIT_TEXTURE,
                                 true},
    /* Per pixel, one pass: the normal map, or Blinn's normal from the heights (the view says). */
    [EMBOSS_PASS_PER_PIXEL] = {false, GL_FUNC_ADD, GL_ONE, GL_ZERO, GL_LESS, EMBOSS_MODE_NORMALMAP, false},
};

void emboss_draw_pass(const emboss_programs *p, emboss_pass pass, const emboss_view *v, const emboss_surface *surfaces,
                      int count)
{
    const pass_state *s = &passes[pass < EMBOSS_PASS_COUNT ? pass : EMBOSS_PASS_PER_PIXEL];
    if (s->blend) {
        glEnable(GL_BLEND);
        glBlendEquation(s->equation);
        glBlendFuncSeparate(s->src, s->dst, GL_ZERO, GL_ONE); /* colour only: alpha stays 1 */
    } else {
        glDisable(GL_BLEND);
    }
    glDepthFunc(s->depth);
    glDepthMask(s->depth == GL_LESS ? GL_TRUE : GL_FALSE);
    int mode = s->mode == EMBOSS_MODE_NORMALMAP && v->blinn ? EMBOSS_MODE_BLINN : s->mode;
    for (int i = 0; i < count; i++) {
        use_program(p, mode, pass, v, &surfaces[i]);
        bl_mesh_draw(s->per_frame_copy && !v->gpu ? &surfaces[i].shifted : &surfaces[i].mesh);
    }
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}
