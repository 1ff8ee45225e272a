/* 06_texture3d: four 2D slices read from disk make one 3D texture; its r coordinate comes from a
 * plane equation over the logo's own coordinates (texgen, object-linear), moved every frame, so the
 * logo blends smoothly through the slices over time, in a single texturing pass.
 *
 *   pass 1 texture3d   the logo, (s, t) from its mesh, r = a x + b y + c z + d in the vertex shader:
 *                      the 3D texture's linear filter mixes the two slices nearest r
 *
 * multipass_2d shows what it takes without 3D textures: one additive pass per slice, each a 2D
 * texture weighted per vertex by the hat function of r (passes 2 to 5). array2d is the modern way:
 * the slices as a 2D array texture, mipmapped slice by slice, two fetches blended by r in the shader
 * (a 3D texture has no mipmaps here: each of its levels would halve r too and mix the slices). The
 * reference computes r per fragment into a float 3D texture. */
#include <cglm/cglm.h>
#include <stdio.h>
#include <stdlib.h>

#include "sample.h"
#include "image.h"
#include "mesh.h"
#include "texgen.h"

enum { PASS_TEXTURE3D, PASS_SLICE_1, PASS_SLICE_2, PASS_SLICE_3, PASS_SLICE_4, PASS_ARRAY, PASS_REFERENCE };
enum { METHOD_TEXTURE3D, METHOD_MULTIPASS_2D, METHOD_ARRAY2D, METHOD_REFERENCE, METHOD_ANISOTROPIC };

static const bl_pass_info passes[] = {
    [PASS_TEXTURE3D] = {"texture3d", "one pass: the 3D texture at (s, t, r), r from the texgen plane"},
    [PASS_SLICE_1] = {"slice_1", "slice 1 as a 2D texture, times its per-vertex hat weight"},
    [PASS_SLICE_2] = {"slice_2", "+ slice 2 times its weight: (one, one)"},
    [PASS_SLICE_3] = {"slice_3", "+ slice 3 times its weight"},
    [PASS_SLICE_4] = {"slice_4", "+ slice 4 times its weight"},
    [PASS_ARRAY] = {"array", "one pass: a 2D array texture, mipmapped per slice, the two slices nearest r blended"},
    [PASS_REFERENCE] = {"reference", "r per fragment into a float 3D texture"},
};

static const bl_method_info methods[] = {
    [METHOD_TEXTURE3D] = {"texture3d", "the technique: one pass through the 3D texture",
                          .passes = 1u << PASS_TEXTURE3D},
    [METHOD_MULTIPASS_2D] = {"multipass_2d", "without 3D textures: a pass per slice, per-vertex hat weights",
                             .passes = 0xfu << PASS_SLICE_1},
    [METHOD_ARRAY2D] = {"array2d", "the modern way: a 2D array texture, two fetches blended by r, mipmaps per slice",
                        .passes = 1u << PASS_ARRAY},
    [METHOD_REFERENCE] = {"reference", "r per fragment, float 3D texture, float target", .reference = true,
                          .passes = 1u << PASS_REFERENCE, .target_format = GL_RGBA32F},
    [METHOD_ANISOTROPIC] = {"array2d_aniso", "array2d through 16x anisotropic filtering: a slanted pixel's footprint",
                            .passes = 1u << PASS_ARRAY},
};

static const char *const wraps[] = {"repeat", "clamp", NULL};
static const char *const guards[] = {"on", "off", NULL};

static struct {
    bl_paths slices;   /* --slices: the user's files, or none for the shipped ones */
    int wrap, guard;   /* --wrap repeat|clamp, --guard on|off */
    int array_mipmaps; /* --array-mipmaps on|off (array2d) */
    float plane[4];    /* --plane: the plane at time 0 */
    float speed;       /* --speed: r per second */
    int n;             /* slices loaded */
    texgen_programs programs;
    texgen_volume volume;
    GLuint slice[TEXGEN_MAX_SLICES];
    GLuint array; /* the slices as a 2D array texture, for array2d */
    bl_mesh logo;
    float shader_plane[4];
} state = {.plane = TEXGEN_DEFAULT_PLANE, .speed = (float)TEXGEN_DEFAULT_SPEED};

static const bl_option options[] = {
    TEXGEN_SLICES_OPTION(&state.slices),
    BL_CHOICE("--wrap", "repeat|clamp", "along r: repeat loops the cycle, clamp holds the end slices", &state.wrap,
              wraps),
    BL_FLOATS("--plane", "A,B,C,D", "the texgen plane at time 0 (default 0.2,0.6,0,0)", state.plane, 4, -1e6, 1e6),
    BL_FLOAT("--speed", "S", "how fast the plane's offset runs, in r per second (default 0.1)", &state.speed, -100,
             100),
    BL_CHOICE("--guard", "on|off", "keep the plane's offset wrapped into [0, 1) (repeat only)", &state.guard, guards),
    BL_CHOICE("--array-mipmaps", "on|off", "array2d: mipmaps per slice (off: level 0 alone, as the 3D texture)",
              &state.array_mipmaps, guards),
};

static bool init(const bl_frame *f)
{
    (void)f;
    char err[1024];
    texgen_volume *v = &state.volume;
    if (!texgen_volume_load(v, state.slices.path, state.slices.count, state.wrap == 0, true, err, sizeof err)) {
        bl_error("%s", err);
        return false;
    }
    state.n = v->slices;
    for (int k = 0; k < state.n; k++) /* the multipass method's 2D slices */
        state.slice[k] = texgen_texture_slice(v->data, v->width, v->height, k);
    state.array = texgen_texture_array(v->data, v->width, v->height, v->slices, state.array_mipmaps == 0);
    if (!texgen_programs_init(&state.programs))
        return false;
    bl_mesh_data logo = bl_mesh_torus_knot(2, 3, 0.75f, 0.2f, 240, 20);
    bl_mesh_scale_texcoords(&logo, 12, 1); /* the slices repeat twelve times along the knot */
    state.logo = bl_mesh_upload(&logo, false);
    bl_mesh_data_free(&logo);
    return state.logo.vao != 0;
}

static void update(const bl_frame *f)
{
    /* The plane is animated in double and handed to the shader in float: the guard wraps its
     * offset first, which keeps r's fraction exact however long the demo runs. */
    double base[4] = {state.plane[0], state.plane[1], state.plane[2], state.plane[3]}, plane[4];
    texgen_animate(base, f->time, state.speed, state.wrap == 0, plane);
    texgen_shader_plane(plane, state.guard == 0, state.wrap == 0, state.shader_plane);
}

static void draw_pass(int pass, const bl_frame *f)
{
    texgen_draw_mode mode = pass == PASS_TEXTURE3D   ? TEXGEN_DRAW_MODE_3D
                            : pass == PASS_ARRAY     ? TEXGEN_DRAW_MODE_ARRAY
                            : pass == PASS_REFERENCE ? TEXGEN_DRAW_MODE_REFERENCE
                                                     : TEXGEN_DRAW_MODE_SLICE;
    int k = pass - PASS_SLICE_1;
    if (mode == TEXGEN_DRAW_MODE_SLICE && k >= state.n)
        return; /* fewer slices than passes */
    const texgen_view view = {.view_projection = (float *)f->camera->view_projection,
                              .plane = state.shader_plane,
                              .slice = k,
                              .slices = state.n,
                              .repeat = state.wrap == 0,
                              .shaded = true,
                              .anisotropic = f->method == METHOD_ANISOTROPIC};
    GLuint texture = mode == TEXGEN_DRAW_MODE_REFERENCE ? state.volume.texture_float
                     : mode == TEXGEN_DRAW_MODE_ARRAY   ? state.array
                                                        : state.volume.texture8;
    texgen_draw_pass(&state.programs, mode, &view, texture, mode == TEXGEN_DRAW_MODE_SLICE ? state.slice[k] : 0,
                     &state.logo);
}

/* For a pixel's history: r where the pixel sees the logo, and the slices' weights there. */
static int pixel_parts(int pass, const bl_frame *f, const bl_pixel_point *at, bl_pixel_part *parts)
{
    (void)pass, (void)f;
    return at->has_surface ? texgen_pixel_parts(state.shader_plane, state.n, state.wrap == 0, at->surface, parts) : 0;
}

static void cleanup(void)
{
    bl_mesh_destroy(&state.logo);
    texgen_programs_cleanup(&state.programs);
    glDeleteTextures(TEXGEN_MAX_SLICES, state.slice);
    glDeleteTextures(1, &state.array);
    texgen_volume_cleanup(&state.volume);
}

int main(int argc, char **argv)
{
    static const bl_sample sample = {
        .name = "06_texture3d",
        .summary = "four slices as one 3D texture, blended by an animated texgen plane in one pass",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        .eye = {0.0f, 0.9f, 1.9f},
        .look = {0.0f, -0.05f, 0.0f},
        .time = 4.0, /* every slice has weight somewhere on the logo (at 0, slice 3 almost none) */
        .clear_color = {0.04f, 0.04f, 0.05f, 1.0f},
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .pixel_parts = pixel_parts,
        /* 8 x 8 samples a pixel in the truth: the slices, a 3D texture without a mip chain, converge
         * slowly at 4 x 4 (docs/DESIGN.md, section 6). */
        .bench = {.truth_grid = 8},
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
