/* 03_lightmap: lighting richer than per-vertex lighting, by multiplying the textured frame with
 * light maps drawn on a second, simpler set of geometry.
 *
 *   pass 1 base      the room's walls, floor, ceiling and the picture, textured, unlit
 *   pass 2 lightmap  one fan per surface, built from the base's outline, each carrying its
 *                    monochrome spotlight light map, multiplied in: glBlendFunc(GL_DST_COLOR, GL_ZERO)
 *   pass 4 objects   what is not light-mapped (frame, pedestal, logo), lit as usual, drawn last
 *
 * The light-map fans lie in the planes of the detailed walls but are tessellated differently, so
 * their depths round differently: LEQUAL plus a polygon offset of one slope unit lets them win
 * every tie without reaching through anything (lightmap_draw_multiply); sharing the base's border
 * vertices, they cover exactly its pixels (lightmap_outline_mesh). The singlepass methods
 * (pass 3) multiply in one shader on the base geometry: the reference. */
#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>

#include "sample.h"
#include "lightmap.h"
#include "room.h"
#include "shader.h"
#include "texture.h"

enum { PASS_BASE, PASS_LIGHTMAP, PASS_SINGLE, PASS_OBJECTS };
enum { METHOD_MULTIPASS, METHOD_MULTIPASS_2X, METHOD_SINGLEPASS, METHOD_SINGLEPASS_2X };
enum { SPOTS = LIGHTMAP_ROOM_SPOTS, LIGHTMAP_SIZE = 128 };

static const bl_pass_info passes[] = {
    [PASS_BASE] = {"base", "walls, floor, ceiling and the picture, textured, unlit"},
    [PASS_LIGHTMAP] = {"lightmap", "one fan per surface with its light map, multiplied in: (dst_color, zero)"},
    [PASS_SINGLE] = {"single", "base texture times light map in one shader, on the base geometry"},
    [PASS_OBJECTS] = {"objects", "frame, pedestal and logo, lit as usual, after the multiply"},
};

#define MULTI ((1u << PASS_BASE) | (1u << PASS_LIGHTMAP) | (1u << PASS_OBJECTS))
#define SINGLE ((1u << PASS_SINGLE) | (1u << PASS_OBJECTS))
static const bl_method_info methods[] = {
    [METHOD_MULTIPASS] = {"multipass", "the light map multiplied into the frame by a second pass", .passes = MULTI},
    [METHOD_MULTIPASS_2X] = {"multipass_2x", "the same, doubled: (dst_color, src_color) = min(1, 2 base light)",
                             .passes = MULTI, .against = "singlepass_2x"},
    [METHOD_SINGLEPASS] = {"singlepass", "one shader multiplies base and light map, same geometry", .reference = true,
                           .passes = SINGLE},
    [METHOD_SINGLEPASS_2X] = {"singlepass_2x", "one shader computes min(1, 2 base light): what multipass_2x must equal",
                              .passes = SINGLE},
};

static const char *const depth_fixes[] = {"offset", "lequal", "less", NULL};
static const char *const sets[] = {"outline", "quads", NULL};

static struct {
    int depth_fix;                 /* --depth-fix: lightmap_depth_fix */
    int set;                       /* --lightmap-set: 0 outline, 1 quads */
    float texture_bias;            /* --texture-bias: levels added to the base texture's level of detail */
    int anisotropy;                /* --anisotropy: 1, trilinear; up to 16 texels along a footprint's long axis */
    GLuint trilinear, anisotropic; /* their samplers (anisotropic 0 where the GL has no such filter) */
    float anisotropy_given;
    bl_room room;
    bl_lit lit;
    GLuint program[LIGHTMAP_MODE_COUNT], lightmaps;
    bl_mesh surfaces;
    lightmap_spot spots[SPOTS];
    mat4 logo_model;
} state = {.anisotropy = 1};

static const bl_option options[] = {
    BL_CHOICE("--depth-fix", "offset|lequal|less", "how the light-map pass passes the depth test (offset: the fix)",
              &state.depth_fix, depth_fixes),
    BL_CHOICE("--lightmap-set", "outline|quads",
              "the light-map geometry: the base's outline (the fix) or one quad per surface", &state.set, sets),
    BL_FLOAT("--texture-bias", "B",
             "levels added to the base texture's level of detail (default 0; -1 reads one level finer: sharper, "
             "more aliased); not in the reference, which samples the scene as it is",
             &state.texture_bias, -4, 4),
    BL_INT("--anisotropy", "N",
           "the base texture filtered anisotropically, up to N texels along a footprint's long axis (default 1: "
           "trilinear, as the article's hardware); not in the reference",
           &state.anisotropy, 1, 16),
};

/* The bench's sweep of the base texture's filter (with --method all): the article's multipass at
 * each bias, trilinear and 16x anisotropic; the reference in each setting is the truth, unchanged. */
static float given_bias = NAN;
static int given_anisotropy;
static void filter_apply(double bias, int variant)
{
    if (isnan(given_bias))
        given_bias = state.texture_bias, given_anisotropy = state.anisotropy;
    state.texture_bias = (float)bias, state.anisotropy = variant ? 16 : 1;
}
static void filter_restore(void) { state.texture_bias = given_bias, state.anisotropy = given_anisotropy; }
static const bl_sweep filter_sweep = {.name = "--texture-bias",
                                      .method = METHOD_MULTIPASS,
                                      .count = 3,
                                      .values = {0, -0.5, -1},
                                      .variants = {"trilinear", "anisotropic"},
                                      .apply = filter_apply,
                                      .restore = filter_restore};

/* Before anything starts: an option a build cannot honour is refused, not dropped. */
static bool check(const bl_frame *f)
{
    (void)f;
    if (state.texture_bias != 0 && !bl_texture_sampler_bias_supported()) {
        bl_usage_error("--texture-bias: WebGL 2's samplers have no LOD bias, so the page cannot draw it: "
                       "run 03_lightmap natively to try it");
        return false;
    }
    return true;
}

static bool init(const bl_frame *f)
{
    (void)f;
    bl_room_config config = bl_room_default_config();
    if (!bl_room_init(&state.room, &config) || !bl_lit_init(&state.lit))
        return false;
    if (!lightmap_programs_init(state.program))
        return false;
    /* The baked light: a little ambient and three spots from the ceiling (picture, left wall, floor). */
    lightmap_room_spots(state.spots);
    state.lightmaps = lightmap_room_texture(LIGHTMAP_SIZE);
    float one;
    state.trilinear = bl_texture_sampler(1, &one);
    state.anisotropic = bl_texture_anisotropic_sampler(16, &state.anisotropy_given);
    bl_mesh_data surfaces = state.set ? lightmap_quads_mesh() : lightmap_room_outline(&state.room, LIGHTMAP_ROOM_ALL);
    bool ok = state.lightmaps && surfaces.vertex_count;
    if (ok)
        state.surfaces = bl_mesh_upload(&surfaces, false);
    bl_mesh_data_free(&surfaces);
    return ok;
}

static void update(const bl_frame *f)
{
    glm_translate_make(state.logo_model, state.room.logo_centre);
    glm_rotate_y(state.logo_model, 0.4f * (float)f->time, state.logo_model);
}

static GLuint use_program(int mode, const bl_frame *f)
{
    return lightmap_use(state.program[mode], (float *)f->camera->view_projection, state.lightmaps);
}

static void draw_pass(int pass, const bl_frame *f)
{
    bool doubled = f->method == METHOD_MULTIPASS_2X || f->method == METHOD_SINGLEPASS_2X;
    switch (pass) {
    case PASS_BASE: {
        /* The base texture's filter, the lesson's variable: the reference keeps the trilinear one. */
        /* Natively the bias is the sampler's GL_TEXTURE_LOD_BIAS, beside a supersampled frame's own. */
        GLuint program = use_program(LIGHTMAP_BASE, f);
        bool filtered = f->method != METHOD_SINGLEPASS && (state.texture_bias != 0 || state.anisotropy > 1);
        GLuint sampler = state.anisotropy > 1 && state.anisotropic ? state.anisotropic : state.trilinear;
        if (filtered) {
            bl_texture_sampler_bias(sampler, state.texture_bias);
            if (sampler == state.anisotropic)
                glSamplerParameterf(sampler, 0x84FE /* GL_TEXTURE_MAX_ANISOTROPY */,
                                    fminf((float)state.anisotropy, state.anisotropy_given));
            lightmap_texture_filter(sampler);
        }
        lightmap_draw_room_surfaces(&state.room, program, LIGHTMAP_ROOM_ALL);
        lightmap_texture_filter(0);
        break;
    }
    case PASS_LIGHTMAP:
        use_program(LIGHTMAP_LIGHT, f);
        lightmap_draw_multiply(&state.surfaces, doubled, (lightmap_depth_fix)state.depth_fix);
        break;
    case PASS_SINGLE:
        lightmap_draw_room_surfaces(&state.room, use_program(doubled ? LIGHTMAP_SINGLE_2X : LIGHTMAP_SINGLE, f),
                                    LIGHTMAP_ROOM_ALL);
        break;
    case PASS_OBJECTS: /* lit by the picture's spot, as if it stood in its light */
        bl_lit_begin(&state.lit, (float *)f->camera->view_projection, state.spots[0].position);
        bl_lit_draw(&state.lit, &state.room.mesh[BL_ROOM_FRAME], state.room.texture[BL_ROOM_FRAME], NULL, NULL, 1);
        bl_lit_draw(&state.lit, &state.room.mesh[BL_ROOM_PEDESTAL], state.room.texture[BL_ROOM_PEDESTAL], NULL, NULL,
                    1);
        bl_lit_draw(&state.lit, &state.room.mesh[BL_ROOM_LOGO], state.room.texture[BL_ROOM_LOGO],
                    (float *)state.logo_model, NULL, 1);
        break;
    }
}

static void cleanup(void)
{
    bl_mesh_destroy(&state.surfaces);
    glDeleteTextures(1, &state.lightmaps);
    GLuint samplers[] = {state.trilinear, state.anisotropic};
    glDeleteSamplers(state.anisotropic ? 2 : 1, samplers);
    lightmap_programs_cleanup(state.program);
    bl_lit_cleanup(&state.lit);
    bl_room_cleanup(&state.room);
}

int main(int argc, char **argv)
{
    static const bl_sample sample = {
        .name = "03_lightmap",
        .summary = "light maps on a second, simpler geometry, multiplied into the frame (dst_color, zero)",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        .eye = {2.8f, 1.7f, 3.2f},
        .look = {-0.8f, 1.1f, -2.2f},
        .clear_color = {0.05f, 0.06f, 0.08f, 1.0f},
        .bench = {.sweep = &filter_sweep},
        .check = check,
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
