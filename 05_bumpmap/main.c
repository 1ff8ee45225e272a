/* 05_bumpmap: emboss bump mapping, the original's way: no per-pixel normals, only blending.
 *
 *   pass 1 lz            the diffuse term Lz = L.N as a vertex colour, computed on the CPU
 *   pass 2 bump          + k h(s, t): the height map added, (GL_ONE, GL_ONE)
 *   pass 3 bump_shifted  - k h(s + Ls, t + Lt): the same map, its coordinates shifted per vertex
 *                        towards the light by about a texel, subtracted with
 *                        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT)
 *   pass 4 texture       x 2T: the texture multiplied in and doubled, (GL_DST_COLOR, GL_SRC_COLOR)
 *
 * Passes 2 and 3 leave the slope of the bumps along the light: the sides that face it come out
 * brighter. The shift (Ls, Lt) is L projected onto the surface, in the tangent frame, wound down as
 * Lz goes to 0 (emboss_vertex). The per-pixel methods (per_pixel) are what it approximates.
 *
 * The article's variants replace the first passes: emboss_two_pass draws Lz + k h in one pass (the
 * texture environment's add), emboss_multitexture the whole difference on two texture units (a GL
 * 1.3 combiner form of the subtract), and emboss_no_subtract (NeHe's lesson 22), for hardware
 * without EXT_blend_subtract, the subtract as an add of
 * the inverted height about a neutral 1/2 (halved to stay in [0, 1]), which then multiplies the lit
 * texture: lit (1 + k (h - h')). */
#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sample.h"
#include "emboss.h"
#include "texture.h"

enum {
    METHOD_EMBOSS,
    METHOD_EMBOSS_FLOAT,
    METHOD_EMBOSS_GPU,
    METHOD_EMBOSS_TWO_PASS,
    METHOD_EMBOSS_MULTITEXTURE,
    METHOD_EMBOSS_NO_SUBTRACT,
    METHOD_NORMALMAP,
    METHOD_REFERENCE
};
enum { TILE, SPHERE, LOGO, OBJECTS, HEIGHT_SIZE = 128 };

static const bl_pass_info passes[] = {
    [EMBOSS_PASS_LZ] = {"lz", "the diffuse term L.N, a per-vertex colour from the CPU"},
    [EMBOSS_PASS_BUMP] = {"bump", "+ the height map: (one, one)"},
    [EMBOSS_PASS_LZ_PLUS_BUMP] = {"lz_bump", "L.N + the height map in one pass: the texture environment's GL_ADD"},
    [EMBOSS_PASS_COMBINE] = {"combine", "L.N + h - shifted h on two texture units (GL_COMBINE), one pass"},
    [EMBOSS_PASS_HALF_BUMP] = {"half_bump", "1/2 + (h - 1) / 2: the neutral grey, halved to leave room"},
    [EMBOSS_PASS_HALF_INVERTED_SHIFTED] = {"half_inverted_shifted", "+ (1 - shifted h) / 2: the subtract as an add"},
    [EMBOSS_PASS_BUMP_SHIFTED] = {"bump_shifted", "- the height map shifted towards the light: reverse subtract"},
    [EMBOSS_PASS_TEXTURE] = {"texture", "x 2 texture: (dst_color, src_color)"},
    [EMBOSS_PASS_LIT_TEXTURE] = {"lit_texture",
                                 "x 2 the lit texture 2 T L.N: (dst_color, src_color), the bump multiplies"},
    [EMBOSS_PASS_PER_PIXEL] = {"per_pixel", "2 texture max(0, L.N') with a per-pixel normal, one pass"},
};

static const bl_method_info methods[] = {
    [METHOD_EMBOSS] = {"emboss", "the original: CPU shifts, RGBA8, clamps between passes",
                       .passes = EMBOSS_PASSES_EMBOSS},
    [METHOD_EMBOSS_FLOAT] = {"emboss_float", "the same passes into RGBA16F: nothing clamps",
                             .passes = EMBOSS_PASSES_EMBOSS, .target_format = GL_RGBA16F},
    [METHOD_EMBOSS_GPU] = {"emboss_gpu", "the shift computed in the vertex shader", .passes = EMBOSS_PASSES_EMBOSS},
    [METHOD_EMBOSS_TWO_PASS] = {"emboss_two_pass", "the article's two: L.N + h by GL_ADD in one pass, then the rest",
                                .passes = EMBOSS_PASSES_TWO_PASS},
    [METHOD_EMBOSS_MULTITEXTURE] = {"emboss_multitexture",
                                    "a GL 1.3 combiner: the difference on two texture units, one pass",
                                    .passes = EMBOSS_PASSES_MULTITEXTURE},
    [METHOD_EMBOSS_NO_SUBTRACT] = {"emboss_no_subtract", "NeHe 22, without EXT_blend_subtract: 1 - h' added, halved",
                                   .passes = EMBOSS_PASSES_NO_SUBTRACT},
    [METHOD_NORMALMAP] = {"normalmap", "the modern way: a normal map from the same heights, per pixel",
                          .passes = 1u << EMBOSS_PASS_PER_PIXEL},
    [METHOD_REFERENCE] = {"reference", "Blinn exactly: the normal from the float heights per pixel, renormalised",
                          .reference = true, .passes = 1u << EMBOSS_PASS_PER_PIXEL, .target_format = GL_RGBA32F},
};

static const char *const tile_texcoords[] = {"fine", "collinear", "zero", NULL};

static struct {
    float bump_scale, shift_texels, elevation;
    int tile_texcoords; /* --tile-texcoords: a degenerate tangent frame on purpose */
    emboss_surface surface[OBJECTS];
    emboss_programs programs;
    float *heights; /* the height map as uploaded, HEIGHT_SIZE squared: a pixel's history reads it */
    GLuint heights8, heights_float, normals, textures[OBJECTS];
    float light[3];
} state = {.bump_scale = 0.4f, .shift_texels = 1.0f, .elevation = 35.0f};

static const bl_option options[] = {
    BL_FLOAT("--bump-scale", "K", "height scale in texel widths (0: flat Lambert)", &state.bump_scale, 0, 8),
    BL_FLOAT("--shift-texels", "K", "the emboss shift at grazing light, in texels (default 1)", &state.shift_texels, 0,
             16),
    BL_FLOAT("--light-elevation", "DEG", "the circling light's height above the tile, in degrees (without --light)",
             &state.elevation, -90, 90),
    BL_CHOICE("--tile-texcoords", "fine|collinear|zero",
              "the tile's texture coordinates (collinear, zero: no tangent frame)", &state.tile_texcoords,
              tile_texcoords),
};

static void fill_tile(bl_pixels *p)
{
    bl_fill_marble(p, (float[]){0.55f, 0.50f, 0.45f, 1}, (float[]){0.85f, 0.80f, 0.72f, 1}, 2, 41);
}
static void fill_sphere(bl_pixels *p) { bl_fill_noise(p, (float[]){0.45f, 0.60f, 0.75f, 1}, 0.05f, 4, 43); }
static void fill_logo(bl_pixels *p)
{
    bl_fill_stripes(p, 4, (float[]){0.85f, 0.20f, 0.12f, 1}, (float[]){0.95f, 0.80f, 0.30f, 1});
}

static bool init(const bl_frame *f)
{
    (void)f;
    bool built = emboss_programs_init(&state.programs, NULL);
    float *heights = emboss_heights(HEIGHT_SIZE);
    float *normals = malloc(sizeof(float) * 4 * HEIGHT_SIZE * HEIGHT_SIZE);
    if (!built || !heights || !normals) {
        free(heights), free(normals);
        return false;
    }
    for (int y = 0; y < HEIGHT_SIZE; y++)
        for (int x = 0; x < HEIGHT_SIZE; x++) {
            float *n = &normals[4 * (y * HEIGHT_SIZE + x)];
            emboss_tangent_normal(heights, HEIGHT_SIZE, state.bump_scale, x, y, n);
            for (int k = 0; k < 3; k++)
                n[k] = 0.5f * n[k] + 0.5f; /* [-1, 1] stored as [0, 1] */
            n[3] = 1;
        }
    state.heights8 = bl_texture_gray(HEIGHT_SIZE, HEIGHT_SIZE, heights, GL_R8, GL_REPEAT);
    state.heights_float = bl_texture_gray(HEIGHT_SIZE, HEIGHT_SIZE, heights, GL_R32F, GL_REPEAT);
    state.normals = bl_texture_rgba_floats(HEIGHT_SIZE, HEIGHT_SIZE, normals, GL_RGBA8, GL_REPEAT);
    free(normals);
    state.heights = heights;

    bl_mesh_data mesh[OBJECTS];
    mesh[TILE] =
        bl_mesh_grid((float[]){-0.8f, 0, 0.8f}, (float[]){1.6f, 0, 0}, (float[]){0, 0, -1.6f}, 8, 8, (float[]){1, 1});
    for (int i = 0; state.tile_texcoords && i < mesh[TILE].vertex_count; i++) {
        float *uv = mesh[TILE].vertices[i].texcoord;
        uv[1] = state.tile_texcoords == 1 ? uv[0] : 0.0f; /* on a line, or all in one point */
        uv[0] = state.tile_texcoords == 1 ? uv[0] : 0.0f;
    }
    bl_mesh_compute_tangents(&mesh[TILE]); /* falls back to a basis around the normal */
    mesh[SPHERE] = bl_mesh_sphere((float[]){-1.55f, 0.7f, -0.2f}, 0.7f, 48, 24);
    bl_mesh_scale_texcoords(&mesh[SPHERE], 2, 1);
    mesh[LOGO] = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, 240, 16);
    bl_mesh_scale_texcoords(&mesh[LOGO], 8, 1);
    mat4 place;
    glm_translate_make(place, (vec3){1.6f, 0.75f, -0.2f});
    glm_scale_uni(place, 0.75f);
    bl_mesh_transform(&mesh[LOGO], (float *)place);
    void (*fills[OBJECTS])(bl_pixels *) = {fill_tile, fill_sphere, fill_logo};
    bool ok = true;
    for (int i = 0; i < OBJECTS; i++) {
        state.textures[i] = bl_texture_procedural(fills[i]);
        ok = ok && mesh[i].vertex_count && emboss_surface_init(&state.surface[i], &mesh[i], state.textures[i]);
        bl_mesh_data_free(&mesh[i]);
    }
    return ok;
}

static void update(const bl_frame *f)
{
    if (f->light_given) {
        glm_vec3_copy((float *)f->light, state.light);
    } else { /* circling the objects at the chosen elevation above the tile */
        float el = glm_rad(state.elevation), az = 0.6f * (float)f->time;
        state.light[0] = 3 * cosf(el) * cosf(az), state.light[1] = 3 * sinf(el),
        state.light[2] = 3 * cosf(el) * sinf(az);
    }
    bool cpu_shifts = f->method != METHOD_EMBOSS_GPU && f->method != METHOD_NORMALMAP && f->method != METHOD_REFERENCE;
    if (cpu_shifts) /* the CPU's per-frame work */
        for (int i = 0; i < OBJECTS; i++)
            emboss_surface_update(&state.surface[i], state.light, 1.0f / HEIGHT_SIZE, state.shift_texels);
}

/* Each pass of every object, its blend and depth written in emboss_draw_pass (emboss.c). */
static void draw_pass(int pass, const bl_frame *f)
{
    const emboss_view view = {.view_projection = (float *)f->camera->view_projection,
                              .light = state.light,
                              .bump_scale = state.bump_scale,
                              .texel = 1.0f / HEIGHT_SIZE,
                              .shift_texels = state.shift_texels,
                              .gpu = f->method == METHOD_EMBOSS_GPU,
                              .blinn = f->method == METHOD_REFERENCE,
                              .normals = state.normals,
                              .heights = f->method == METHOD_REFERENCE ? state.heights_float : state.heights8};
    emboss_draw_pass(&state.programs, (emboss_pass)pass, &view, state.surface, OBJECTS);
}

/* For a pixel's history: Lz, the shift and the two heights where the pixel sees a surface. */
static int pixel_parts(int pass, const bl_frame *f, const bl_pixel_point *at, bl_pixel_part *parts)
{
    (void)f;
    if (!at->has_surface || pass == EMBOSS_PASS_PER_PIXEL || pass == EMBOSS_PASS_TEXTURE ||
        pass == EMBOSS_PASS_LIT_TEXTURE)
        return 0;
    return emboss_pixel_parts(state.surface, OBJECTS, state.heights, HEIGHT_SIZE, state.light, state.bump_scale,
                              state.shift_texels, at->eye, at->next_ray, at->surface, parts);
}

static void cleanup(void)
{
    for (int i = 0; i < OBJECTS; i++)
        emboss_surface_cleanup(&state.surface[i]);
    free(state.heights);
    state.heights = NULL;
    GLuint t[] = {state.heights8,    state.heights_float, state.normals,
                  state.textures[0], state.textures[1],   state.textures[2]};
    glDeleteTextures(6, t);
    emboss_programs_cleanup(&state.programs);
}

int main(int argc, char **argv)
{
    static const bl_sample sample = {
        .name = "05_bumpmap",
        .summary = "emboss bump mapping: L.N + height - shifted height (reverse subtract), then 2x texture",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        .eye = {0.0f, 1.55f, 2.35f},
        .look = {0.0f, 0.45f, -0.1f},
        .has_light = true,
        .light = {2.0f, 2.0f, 1.5f},
        .clear_color = {0.04f, 0.04f, 0.05f, 1.0f},
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .pixel_parts = pixel_parts,
        /* 8 x 8 samples a pixel in the truth: the bumps' fine heights converge slowly at 4 x 4
         * (docs/DESIGN.md, section 6). */
        .bench = {.truth_grid = 8},
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
