#include "logo.h"

#include <stdlib.h>

bool logo_init(logo *l, const float centre[3], const char *const *paths, int count, char *err, size_t err_size)
{
    *l = (logo){0};
    /* The slices repeat twelve times along the knot, as in 06. */
    if (!logo_lod_init(&l->lod, centre, 12) || !emboss_height_textures(128, &l->heights8, &l->heights_float) ||
        !emboss_programs_init(&l->bump, texgen_surface_glsl) || !texgen_programs_init(&l->slice_programs))
        return false;
    if (!texgen_volume_load(&l->volume, paths, count, true, true, err, err_size))
        return false;
    /* The copies in the reflections read 06's mipmapped array: without mipmaps the slices' fine
     * lines aliased into moire in the wall mirror, farther away, and a 3D texture's own mipmaps would
     * average the slices themselves (each level halves r too). The main view keeps the 3D texture,
     * the technique 06 teaches, its lines a pixel or two wide there. */
    l->slice_array = texgen_texture_array(l->volume.data, l->volume.width, l->volume.height, l->volume.slices, true);
    free(l->volume.data);
    l->volume.data = NULL;
    return l->slice_array != 0;
}

void logo_cleanup(logo *l)
{
    logo_lod_cleanup(&l->lod);
    emboss_programs_cleanup(&l->bump);
    texgen_programs_cleanup(&l->slice_programs);
    texgen_volume_cleanup(&l->volume);
    GLuint t[] = {l->slice_array, l->heights8, l->heights_float};
    glDeleteTextures(3, t);
    *l = (logo){0};
}

typedef struct slices_ctx {
    const logo *logo;
    const logo_view *view;
} slices_ctx;

/* 06 inside 05: T is the slices. The texture pass draws them with 06's own program (r per vertex
 * from the texgen plane); the per-pixel reference reads them in emboss's program at r per fragment. */
static void bind_slices(GLuint program, emboss_pass pass, const void *ctx)
{
    const logo *l = ((const slices_ctx *)ctx)->logo;
    const logo_view *lv = ((const slices_ctx *)ctx)->view;
    if (pass == EMBOSS_PASS_TEXTURE && lv->filtered_slices) {
        /* The same slices mipmapped one by one (06's array2d): each slice's fine lines filtered to the
         * pixel, where the 3D texture's r is never minified and its lines sparkle. */
        const texgen_view v = {.view_projection = lv->view_projection,
                               .plane = lv->plane,
                               .repeat = true,
                               .slices = l->volume.slices,
                               .anisotropic = true};
        texgen_use(&l->slice_programs, TEXGEN_DRAW_MODE_ARRAY, &v, l->slice_array, 0);
    } else if (pass == EMBOSS_PASS_TEXTURE) {
        const texgen_view v = {.view_projection = lv->view_projection, .plane = lv->plane, .repeat = true};
        texgen_use(&l->slice_programs, TEXGEN_DRAW_MODE_3D, &v, l->volume.texture8, 0);
    } else {
        texgen_bind_surface(program, lv->plane, pass == EMBOSS_PASS_PER_PIXEL ? l->volume.texture_float : 0);
    }
}

void logo_draw_pass(const logo *l, emboss_pass pass, const logo_view *v, int level)
{
    bool blinn = pass == EMBOSS_PASS_PER_PIXEL;
    const slices_ctx ctx = {l, v};
    const emboss_view view = {.view_projection = v->view_projection,
                              .light = v->light,
                              .bump_scale = 0.4f,
                              .texel = 1.0f / 128,
                              .shift_texels = 1,
                              .blinn = blinn,
                              .heights = blinn ? l->heights_float : l->heights8,
                              .bind_texture = bind_slices,
                              .texture_ctx = &ctx};
    emboss_draw_pass(&l->bump, pass, &view, &l->lod.surface[level], 1);
}

void logo_draw_copy(const logo *l, const logo_view *v, const float *mirror, const float *clip, int level)
{
    const texgen_view tv = {.view_projection = v->view_projection,
                            .mirror = mirror,
                            .clip_plane = clip,
                            .plane = v->plane,
                            .light = v->light,
                            .slices = l->volume.slices,
                            .repeat = true};
    texgen_use(&l->slice_programs, TEXGEN_DRAW_MODE_LIT_ARRAY, &tv, l->slice_array, 0);
    bl_mesh_draw(&l->lod.surface[level].mesh);
}
