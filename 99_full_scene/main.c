/* 99_full_scene: the whole bumplogo room, one frame composed of the technique modules of 01-08.
 *
 *   1-3   02: the water's reflected channel, the Fresnel-dimmed surface, the refracted bowl
 *   4-6   01: the room through the floor and the wall mirror (masked by depth), their surfaces
 *   7     the room: walls and ceiling bare, frame, pedestal, bowl lit
 *   8-9   03's light maps (the mirror's aperture a hole in them) and 04's lobes, multiplied in
 *   10-12 05's emboss of the logo in the article's two passes (L.N + h in one, then - h shifted),
 *         and its texture pass: 06's slices with r from the moving texgen plane
 *   13    07: the resized viewport that every pass above drew into, scaled up
 *
 * Every copy of the logo (the water, both mirrors) carries the same slices at the same r, lit one
 * level simpler than the emboss. The water clears the depth buffer, so it goes first; what the
 * light maps multiply is drawn before them; the logo's passes test LEQUAL against its first.
 * `reference` composes each module's reference, each ref_* method one of them alone: the bench's
 * error budget (README). */
#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sample.h"
#include "dvr.h"
#include "emboss.h"
#include "json.h"
#include "lightmap.h"
#include "lobes.h"
#include "logo.h"
#include "mirror.h"
#include "room.h"
#include "texgen.h"
#include "texture.h"
#include "water.h"

enum {
    PASS_WATER_REFLECTION,
    PASS_WATER,
    PASS_REFRACTION,
    PASS_REFLECT_FLOOR,
    PASS_REFLECT_WALL,
    PASS_MIRRORS,
    PASS_ROOM,
    PASS_LIGHTMAP,
    PASS_LOBES,
    PASS_LOGO_LZ_BUMP,
    PASS_LOGO_SHIFTED,
    PASS_LOGO_TEXTURE,
    PASS_LOGO_PER_PIXEL,
    PASS_UPSCALE,
    PASS_COUNT
};
enum {
    METHOD_FULL,
    METHOD_REFERENCE,
    METHOD_REF_GEOMETRY,
    METHOD_REF_MIRRORS,
    METHOD_REF_WATER,
    METHOD_REF_LIGHTMAP,
    METHOD_REF_LOBES,
    METHOD_REF_LOGO,
    METHOD_REF_DVR,
    METHOD_FILTERED,
    METHOD_FINE,
    METHOD_COUNT
};
/* The modules a method draws as their reference does. */
enum {
    EXACT_MIRRORS = 1,
    EXACT_WATER = 2,
    EXACT_LIGHTMAP = 4,
    EXACT_LOBES = 8,
    EXACT_LOGO = 16,
    EXACT_SIZE = 32,
    EXACT_GEOMETRY = 64, /* the logo finer than a pixel in every view: the reference's knot */
    EXACT_ALL = 127,
    FILTERED_SLICES = 128, /* no reference's: the main view's slices mipmapped, as the copies' are */
    FINE_MAIN = 256        /* no reference's: the main view's logo finer than the rule's (480x32) */
};
#define TOUR_SECONDS 48.0 /* one loop of the tour */
/* The views the logo is drawn in, each at its own level of detail (logo_lod.h), and the rule's
 * default: the coarsest level whose facets stray at most LOGO_ERROR_PIXELS from the smooth knot,
 * where it is nearest in that view (the bench's sweep of --lod-error measures the choice: REPORT.md). */
enum { LOGO_MAIN, LOGO_WATER, LOGO_FLOOR, LOGO_WALL, LOGO_VIEWS };
#define LOGO_ERROR_PIXELS 1.0f

static const bl_pass_info passes[] = {
    [PASS_WATER_REFLECTION] = {"water_reflection", "02: the room from the water's reflected channel"},
    [PASS_WATER] = {"water", "02: depth cleared, the surface's Fresnel alpha dims the reflection"},
    [PASS_REFRACTION] = {"refraction", "02: the bowl's inside at its apparent depth, added"},
    [PASS_REFLECT_FLOOR] = {"reflect_floor", "01: the room through the floor, masked by depth"},
    [PASS_REFLECT_WALL] = {"reflect_wall", "01: the room through the wall mirror"},
    [PASS_MIRRORS] = {"mirrors", "01: floor and glass blended over their reflections"},
    [PASS_ROOM] = {"room", "walls and ceiling bare, frame, pedestal and bowl lit"},
    [PASS_LIGHTMAP] = {"lightmap", "03: the walls' light maps multiplied in, the mirror left out"},
    [PASS_LOBES] = {"lobes", "04: the ceiling's lobes plus the lamp's vertex light, multiplied in"},
    [PASS_LOGO_LZ_BUMP] = {"logo_lz_bump", "05: the logo's L.N from the CPU + the height map, in one pass (GL_ADD)"},
    [PASS_LOGO_SHIFTED] = {"logo_bump_shifted", "05: - the height map shifted towards the lamp"},
    [PASS_LOGO_TEXTURE] = {"logo_texture", "05 x 06: x 2 the 3D texture's slices, r from the texgen plane"},
    [PASS_LOGO_PER_PIXEL] = {"logo_per_pixel", "05 x 06 reference: Blinn's bump x the slices, r per fragment"},
    [PASS_UPSCALE] = {"upscale", "07: the resized viewport scaled over the output"},
};

#define PASSES(first, last) (((1u << ((last) + 1)) - 1) & ~((1u << (first)) - 1))
#define LOGO_EMBOSS PASSES(PASS_LOGO_LZ_BUMP, PASS_LOGO_TEXTURE)
#define FULL (PASSES(0, PASS_UPSCALE) & ~(1u << PASS_LOGO_PER_PIXEL))
#define REF_LOGO ((FULL & ~LOGO_EMBOSS) | (1u << PASS_LOGO_PER_PIXEL))
static const bl_method_info methods[] = {
    [METHOD_FULL] = {"full", "every technique, the viewport resized as --dvr says", .passes = FULL},
    [METHOD_REFERENCE] = {"reference", "every module's reference: stencil, exact Fresnel, float light, Blinn, no DVR",
                          .reference = true, .target_format = GL_RGBA32F,
                          .passes = REF_LOGO & ~((1u << PASS_LIGHTMAP) | (1u << PASS_LOBES) | (1u << PASS_UPSCALE))},
    /* The error budget: first the tessellation (full with the reference's knot), then each module
     * swapped for its reference at that knot, each measured from ref_geometry, so that a module's
     * share is not lost under the knot's. */
    [METHOD_REF_GEOMETRY] = {"ref_geometry", "full, the logo finer than a pixel in every view (960x48)",
                             .passes = FULL},
    [METHOD_REF_MIRRORS] = {"ref_mirrors", "ref_geometry, 01's mirrors exact: stencil aperture and clip plane",
                            .passes = FULL, .budget_baseline = "ref_geometry"},
    [METHOD_REF_WATER] = {"ref_water", "ref_geometry, 02's water exact: Fresnel per pixel, weighted sum",
                          .passes = FULL, .budget_baseline = "ref_geometry"},
    [METHOD_REF_LIGHTMAP] = {"ref_lightmap", "ref_geometry, 03's light maps in one pass with the base",
                             .passes = FULL & ~(1u << PASS_LIGHTMAP), .budget_baseline = "ref_geometry"},
    [METHOD_REF_LOBES] = {"ref_lobes", "ref_geometry, 04's lobes in one unclamped pass",
                          .passes = FULL & ~(1u << PASS_LOBES), .budget_baseline = "ref_geometry"},
    [METHOD_REF_LOGO] = {"ref_logo", "ref_geometry, 05 x 06's logo per pixel: Blinn's bump, r per fragment",
                         .passes = REF_LOGO, .budget_baseline = "ref_geometry"},
    [METHOD_REF_DVR] = {"ref_dvr", "ref_geometry, without 07's resize", .passes = FULL & ~(1u << PASS_UPSCALE),
                        .budget_baseline = "ref_geometry"},
    [METHOD_FILTERED] = {"full_filtered", "full, the main view's slices filtered (06's array2d_aniso): no sparkle",
                         .passes = FULL},
    [METHOD_FINE] = {"full_fine",
                     "full_filtered, the main view's logo at 480x32: what the truth sees, for a third more",
                     .passes = FULL},
};
static const unsigned exact_modules[METHOD_COUNT] = {[METHOD_REFERENCE] = EXACT_ALL,
                                                     [METHOD_REF_GEOMETRY] = EXACT_GEOMETRY,
                                                     [METHOD_REF_MIRRORS] = EXACT_GEOMETRY | EXACT_MIRRORS,
                                                     [METHOD_REF_WATER] = EXACT_GEOMETRY | EXACT_WATER,
                                                     [METHOD_REF_LIGHTMAP] = EXACT_GEOMETRY | EXACT_LIGHTMAP,
                                                     [METHOD_REF_LOBES] = EXACT_GEOMETRY | EXACT_LOBES,
                                                     [METHOD_REF_LOGO] = EXACT_GEOMETRY | EXACT_LOGO,
                                                     [METHOD_REF_DVR] = EXACT_GEOMETRY | EXACT_SIZE,
                                                     [METHOD_FILTERED] = FILTERED_SLICES,
                                                     [METHOD_FINE] = FILTERED_SLICES | FINE_MAIN};

static struct {
    float dvr;       /* --dvr F (1: off) */
    bool tour;       /* --tour */
    bl_paths slices; /* --slices */
    unsigned exact;  /* the frame's method's EXACT_ bits */
    bl_room room;
    bl_lit lit;
    water water;
    water_channel main, reflected;
    mirror_room mirrors; /* 01's two: the floor and the back wall's opening */
    GLuint lightmap_program[LIGHTMAP_MODE_COUNT], lightmaps;
    bl_mesh wall_set;
    lobes lobes;
    /* The logo at its levels of detail; the emboss's per-vertex shifts only for the main view's. */
    logo logo;
    int logo_level[LOGO_VIEWS]; /* this frame's, by view (-1: not drawn there): for the HUD and the bench */
    float lod_error;            /* --lod-error: pixels (0: the room's knot everywhere) */
    int samples_across;         /* the frame's: a level is chosen for a sample's pixel, 1/N of one */
    dvr dvr_gl;
    bl_camera camera;
    float lamp[3], key[3], plane[4]; /* 04's lamp for the room; a key light over the eye for the logo */
    double time;
    char hud_dvr[320], hud[400];
} state = {.dvr = 1.0f, .lod_error = LOGO_ERROR_PIXELS};

static const char *const logo_view_names[LOGO_VIEWS] = {"main", "water", "floor", "wall"};

static const bl_option options[] = {
    BL_FLOAT("--dvr", "F", "dynamic video resize: render at F of the size, scale up (default 1: off)", &state.dvr, 0.05,
             1),
    BL_FLAG("--tour",
            "fly the scripted tour (the default headless without --eye, --look, --flybox or --gamepad; in a "
            "window the mouse or Flybox steers)",
            &state.tour),
    TEXGEN_SLICES_OPTION(&state.slices),
    BL_FLOAT("--lod-error", "E",
             "the logo's level of detail: the coarsest whose facets stray at most E pixels from the "
             "smooth knot (0: the room's own knot everywhere)",
             &state.lod_error, 0, 100),
};

/* 03: light maps for the walls, on the walls' outline (which leaves the mirror's aperture out). */
static bool init_lightmaps(void)
{
    state.lightmaps = lightmap_room_texture(128);
    bl_mesh_data walls = lightmap_room_outline(&state.room, (1u << BL_ROOM_SIDE_WALLS) | (1u << BL_ROOM_BACK_WALL));
    bool ok = state.lightmaps && walls.vertex_count;
    if (ok)
        state.wall_set = bl_mesh_upload(&walls, false);
    bl_mesh_data_free(&walls);
    return ok && lightmap_programs_init(state.lightmap_program);
}

/* 05 and 06: the logo, embossed, textured by the slices (--slices, checked as 06 checks them). */
static bool init_logo(void)
{
    char err[1024] = "";
    bool ok = logo_init(&state.logo, state.room.logo_centre, state.slices.path, state.slices.count, err, sizeof err);
    if (!ok && err[0])
        bl_error("%s", err);
    return ok;
}

/* Before anything starts (a device, the GL): options that make no sense together. */
static bool check(const bl_frame *f)
{
    if (state.tour && (f->view_given || f->input_given)) {
        bl_usage_error("--tour flies its own camera: give --tour, or --eye/--look, --flybox or --gamepad to steer");
        return false;
    }
    return true;
}

static bool init(const bl_frame *f)
{
    bl_room_config rc = bl_room_default_config();
    water_config wc = water_default_config();
    if (!bl_room_init(&state.room, &rc) || !bl_lit_init(&state.lit) || !water_init(&state.water, &wc) ||
        !dvr_init(&state.dvr_gl) || !lobes_init(&state.lobes, &state.room, 3, 128) || !init_lightmaps() || !init_logo())
        return false;
    mirror_room_init(&state.mirrors, BL_ROOM_ALL_PARTS); /* 01: the floor and the back wall's opening */
    bl_camera_init(&state.camera, f->camera->eye, f->camera->look, (float)f->width / (float)f->height);
    return true;
}

/* The level the logo is drawn at in a view: bl_lod_pick's for the screen's scale where the logo,
 * moved by mirror (NULL none), is nearest; the reference's where the method asks for exact geometry. */
static int logo_level(int view, const float *view_projection, const float *mirror)
{
    if (view == LOGO_MAIN && (state.exact & FINE_MAIN))
        return state.logo_level[view] = LOGO_FINE_LEVEL;
    return state.logo_level[view] =
               state.exact & EXACT_GEOMETRY
                   ? LOGO_REFERENCE_LEVEL
                   : logo_lod_pick(&state.logo.lod, view_projection, mirror, state.room.hull[BL_ROOM_LOGO],
                                   state.main.viewport, state.lod_error / (float)state.samples_across);
}

/* The tour: one loop round the room in TOUR_SECONDS, rising and falling twice, facing logo and bowl. */
static void tour(double t, bl_camera *c)
{
    float a = 0.8f + (float)(2 * GLM_PI * t / TOUR_SECONDS), bob = (float)(4 * GLM_PI * t / TOUR_SECONDS);
    glm_vec3_copy((vec3){3.4f * cosf(a), 1.75f + 0.35f * sinf(bob), 3.4f * sinf(a)}, c->eye);
    glm_vec3_copy((vec3){0.5f * cosf(a + 2.0f), 0.95f, 0.5f * sinf(a + 2.0f)}, c->look);
    bl_camera_update(c);
}

static void update(const bl_frame *f)
{
    state.exact = exact_modules[f->method];
    state.time = f->time;
    state.samples_across = f->samples_across > 1 ? f->samples_across : 1;
    /* The camera: the tour (asked for, or headless with no view and no device given), or the Flybox /
     * gamepad orbiting, or the run loop's (--eye and --look, the mouse). */
    if (state.tour || (!f->in_window && !f->view_given && !f->input_given)) {
        tour(f->time, &state.camera);
    } else {
        glm_vec3_copy((float *)f->camera->eye, state.camera.eye);
        glm_vec3_copy((float *)f->camera->look, state.camera.look);
        bl_camera_update(&state.camera);
    }
    float factor = state.exact & EXACT_SIZE ? 1.0f : state.dvr;
    int *viewport = state.main.viewport; /* 07: x, y at 0; the resized width and height */
    dvr_viewport(factor, f->width, f->height, &viewport[2], &viewport[3]);
    snprintf(state.hud_dvr, sizeof state.hud_dvr, "DVR F %.2f (%dx%d)%s%s", factor, viewport[2], viewport[3],
             f->input.warning[0] ? "  " : "", f->input.warning);
    lobes_light_position(f->time, state.lamp); /* 04's lamp lights everything */
    glm_mat4_copy(state.camera.view_projection, state.main.view_projection);
    glm_vec3_copy(state.camera.eye, state.main.eye);
    water_reflection_channel(&state.water, &state.main, &state.reflected);
    /* The CPU's per-vertex work (the bench times update()): Fresnel alphas, lamp light, emboss shifts. */
    water_update_alpha(&state.water, state.main.eye, WATER_VERTEX_EXACT);
    lobes_update(&state.lobes, state.lamp);
    /* The emboss has no ambient term: lit from behind, the logo would be black. It takes a key
     * light above and behind the eye, so the side we see is the side that is lit. */
    glm_vec3_copy((vec3){state.main.eye[0] * 1.3f, state.main.eye[1] + 1.0f, state.main.eye[2] * 1.3f}, state.key);
    for (int v = 0; v < LOGO_VIEWS; v++)
        state.logo_level[v] = -1; /* until a view draws it */
    int main_level = logo_level(LOGO_MAIN, (float *)state.main.view_projection, NULL);
    emboss_surface_update(&state.logo.lod.surface[main_level], state.key, 1.0f / 128, 1);
    double base[4] = TEXGEN_DEFAULT_PLANE, plane[4]; /* 06's plane, at 06's speed */
    texgen_animate(base, f->time, TEXGEN_DEFAULT_SPEED, true, plane);
    texgen_shader_plane(plane, true, true, state.plane);
}

/* The room's parts through the lit shader, the other mirror silver (one level of reflection, as in
 * 01); the logo as draw_reflected draws it. */
static void draw_room_parts(unsigned parts)
{
    for (int part = 0; part < BL_ROOM_PART_COUNT; part++)
        if (parts & (1u << part) & ~(1u << BL_ROOM_LOGO))
            bl_lit_draw(&state.lit, &state.room.mesh[part], state.room.texture[part], NULL,
                        part == BL_ROOM_OPENING ? bl_room_silver : NULL, 1.0f);
}

/* A reflection of parts (and the bowl) through its matrix and clip plane (NULL: none), only what the
 * reflector's rectangle can show, nearest first; the logo with its own slices at its own r. */
static void draw_reflected(int view, unsigned parts, const float *view_projection, const float *mirror,
                           const float *clip, const int rect[4], bool bowl)
{
    unsigned seen = bl_room_parts_seen(&state.room, parts, view_projection, mirror, state.main.viewport, rect);
    if (seen & (1u << BL_ROOM_LOGO)) {
        const logo_view v = {.view_projection = view_projection, .light = state.key, .plane = state.plane};
        logo_draw_copy(&state.logo, &v, mirror, clip, logo_level(view, view_projection, mirror));
    }
    if (bowl)
        water_draw_bowl(&state.water, &state.lit, state.main.eye);
    draw_room_parts(seen); /* the lit program bound again: its view, mirror and clip plane as they were */
}

static void draw_water_reflection(void)
{
    float clip[4];
    int rect[4];
    mirror_clip_plane(&state.water.plane, clip);
    if (water_screen_rect(&state.water, &state.reflected, rect))
        draw_reflected(LOGO_WATER, WATER_REFLECTED_PARTS, (float *)state.reflected.view_projection, NULL, clip, rect,
                       false);
}

/* 01's callbacks: mirror m's aperture for the stencil, and the room it reflects (with the bowl). */
static void draw_aperture(void *ctx)
{
    int part = state.mirrors.aperture[*(const int *)ctx];
    bl_lit_begin(&state.lit, (float *)state.main.view_projection, state.lamp);
    bl_lit_draw(&state.lit, &state.room.mesh[part], state.room.texture[part], NULL, NULL, 1.0f);
}

static void draw_reflected_room(const mirror_view *view, void *ctx)
{
    float *view_projection = (float *)state.main.view_projection;
    bl_lit_begin(&state.lit, view_projection, state.lamp);
    if (view->clip_plane)
        bl_lit_set_clip_plane(&state.lit, view->clip_plane);
    bl_lit_set_mirror(&state.lit, view->matrix);
    int m = *(const int *)ctx;
    draw_reflected(m == MIRROR_FLOOR ? LOGO_FLOOR : LOGO_WALL, state.mirrors.reflected_parts[m], view_projection,
                   view->matrix, view->clip_plane, view->scissor, true);
}

/* 01's reflection through mirror m, only where the mirror can be seen (the scissor on its
 * rectangle, what it cannot show culled): masked by depth alone, or (exact) by the stencil marked
 * with the mirror's visible aperture and clipped at its plane, as 01's reference does. */
static void draw_mirror(int m)
{
    int rect[4];
    if (!bl_screen_rect((float *)state.main.view_projection, state.room.hull[state.mirrors.aperture[m]],
                        state.main.viewport, rect))
        return;
    bool exact = state.exact & EXACT_MIRRORS;
    const mirror_reflection r = {.plane = &state.mirrors.plane[m],
                                 .eye = state.main.eye,
                                 .stencil_ref = 1 + m,
                                 .mask = exact ? MIRROR_MASK_STENCIL_CLIPPED : MIRROR_MASK_DEPTH,
                                 .scissor = rect};
    if (exact)
        mirror_mark_aperture(&r, draw_aperture, &m);
    mirror_draw_reflection(&r, draw_reflected_room, &m);
}

/* 03's program in one of its modes, the walls' light maps on unit 1. */
static GLuint use_lightmap_program(int mode)
{
    return lightmap_use(state.lightmap_program[mode], (float *)state.main.view_projection, state.lightmaps);
}

/* The room pass: walls and ceiling bare for the multiply passes to light, or lit in one pass where
 * their module is exact; then frame, pedestal and bowl. */
static void draw_room(void)
{
    const unsigned walls = (1u << BL_ROOM_SIDE_WALLS) | (1u << BL_ROOM_BACK_WALL), ceiling = 1u << BL_ROOM_CEILING;
    bool lit_walls = state.exact & EXACT_LIGHTMAP, lit_ceiling = state.exact & EXACT_LOBES;
    bl_lit_begin(&state.lit, (float *)state.main.view_projection, state.lamp); /* nearest first: less is shaded */
    draw_room_parts((1u << BL_ROOM_FRAME) | (1u << BL_ROOM_PEDESTAL));
    water_draw_bowl(&state.water, &state.lit, state.main.eye);
    lightmap_draw_room_surfaces(&state.room, use_lightmap_program(LIGHTMAP_BASE),
                                (lit_walls ? 0 : walls) | (lit_ceiling ? 0 : ceiling));
    if (lit_walls)
        lightmap_draw_room_surfaces(&state.room, use_lightmap_program(LIGHTMAP_SINGLE), walls);
    if (lit_ceiling)
        lobes_draw(&state.lobes, (float *)state.main.view_projection, LOBES_FLOAT, state.time, 1.0f, LOBES_CEILING);
}

/* 05's passes of the logo: the emboss (logo_lz .. logo_texture), or Blinn's reference per pixel;
 * the texture pass 06's slices. */
static void draw_logo(int pass)
{
    const logo_view view = {.view_projection = (float *)state.main.view_projection,
                            .light = state.key,
                            .plane = state.plane,
                            .filtered_slices = state.exact & FILTERED_SLICES};
    /* The article's two-pass emboss: "the first two passes ... can be drawn in a single pass using a
     * GL_ADD", to the same error as 05's four (05's bench: emboss_two_pass), one pass of the logo less. */
    static const emboss_pass emboss_pass_of[] = {[PASS_LOGO_LZ_BUMP] = EMBOSS_PASS_LZ_PLUS_BUMP,
                                                 [PASS_LOGO_SHIFTED] = EMBOSS_PASS_BUMP_SHIFTED,
                                                 [PASS_LOGO_TEXTURE] = EMBOSS_PASS_TEXTURE,
                                                 [PASS_LOGO_PER_PIXEL] = EMBOSS_PASS_PER_PIXEL};
    logo_draw_pass(&state.logo, emboss_pass_of[pass], &view, state.logo_level[LOGO_MAIN]);
}

/* Which of 02's passes each of ours is. */
static const water_pass water_pass_of[] = {[PASS_WATER_REFLECTION] = WATER_PASS_REFLECTION,
                                           [PASS_WATER] = WATER_PASS_SURFACE,
                                           [PASS_REFRACTION] = WATER_PASS_REFRACTION};

static void draw_pass(int pass, const bl_frame *f)
{
    bool exact_water = state.exact & EXACT_WATER;
    const water_view view = {&state.main,
                             &state.reflected,
                             &state.lit,
                             state.lamp,
                             exact_water ? WATER_PIXEL_EXACT : WATER_VERTEX_EXACT,
                             exact_water,
                             false};
    const int *viewport = state.main.viewport; /* 07: every channel on the resized viewport */
    glViewport(0, 0, viewport[2], viewport[3]);
    switch (pass) {
    case PASS_WATER_REFLECTION:
    case PASS_WATER:
    case PASS_REFRACTION: /* 02's three */
        water_draw_pass(&state.water, water_pass_of[pass], &view, draw_water_reflection);
        break;
    case PASS_REFLECT_FLOOR:
    case PASS_REFLECT_WALL: draw_mirror(pass == PASS_REFLECT_FLOOR ? MIRROR_FLOOR : MIRROR_WALL); break;
    case PASS_MIRRORS: { /* 01's surfaces; the glass is the opening's picture, tinted */
        const bl_room *room = &state.room;
        const mirror_surface surfaces[] = {
            {&room->mesh[BL_ROOM_FLOOR], room->texture[BL_ROOM_FLOOR], NULL, state.mirrors.alpha[MIRROR_FLOOR]},
            {&room->mesh[BL_ROOM_OPENING], room->texture[BL_ROOM_OPENING], bl_room_glass,
             state.mirrors.alpha[MIRROR_WALL]},
        };
        mirror_draw_surfaces(&state.lit, (float *)state.main.view_projection, state.lamp, surfaces, BL_COUNT(surfaces));
        break;
    }
    case PASS_ROOM: draw_room(); break;
    case PASS_LIGHTMAP:
        use_lightmap_program(LIGHTMAP_LIGHT);
        lightmap_draw_multiply(&state.wall_set, false, LIGHTMAP_DEPTH_OFFSET);
        break;
    case PASS_LOBES:
        lobes_draw(&state.lobes, (float *)state.main.view_projection, LOBES_ADD, f->time, 1.0f, LOBES_CEILING);
        break;
    case PASS_UPSCALE:
        dvr_upscale(&state.dvr_gl, f->source_fbo, f->target_fbo, viewport[2], viewport[3], f->width, f->height,
                    DVR_BILINEAR);
        break;
    default: draw_logo(pass); break;
    }
}

/* The HUD's line: the resize, and the knot each view drew the logo as this frame. */
static const char *hud_text(void)
{
    size_t n = strlen(state.hud_dvr);
    snprintf(state.hud, sizeof state.hud, "%s", state.hud_dvr);
    n += (size_t)snprintf(state.hud + n, n < sizeof state.hud ? sizeof state.hud - n : 0, "\nlogo:");
    for (int v = 0; v < LOGO_VIEWS && n < sizeof state.hud; v++) {
        char level[32];
        logo_lod_name(state.logo_level[v], level, sizeof level);
        n += (size_t)snprintf(state.hud + n, sizeof state.hud - n, " %s %s", logo_view_names[v], level);
    }
    if (n < sizeof state.hud && !(state.exact & EXACT_GEOMETRY))
        snprintf(state.hud + n, sizeof state.hud - n, "  (--lod-error %g px)", state.lod_error);
    return state.hud;
}

/* For the bench JSON: the levels, and the level each view drew the logo at last (-1: not drawn;
 * LOGO_LEVELS: the reference's). */
static void bench_json(bl_json *j)
{
    bl_json_object(j, "logo_levels", true);
    logo_lod_json(&state.logo.lod, j);
    bl_json_num(j, "max_pixels", state.lod_error, -9);
    for (int v = 0; v < LOGO_VIEWS; v++)
        bl_json_int(j, logo_view_names[v], state.logo_level[v]);
    bl_json_end(j);
}

/* The bench's pass table: the logo's level and tessellation in each pass that draws it. */
static void pass_detail(int pass, char *text, size_t size)
{
    int view = pass == PASS_WATER_REFLECTION                              ? LOGO_WATER
               : pass == PASS_REFLECT_FLOOR                               ? LOGO_FLOOR
               : pass == PASS_REFLECT_WALL                                ? LOGO_WALL
               : pass >= PASS_LOGO_LZ_BUMP && pass <= PASS_LOGO_PER_PIXEL ? LOGO_MAIN
                                                                          : -1;
    int k = view < 0 ? -1 : state.logo_level[view];
    if (k == LOGO_REFERENCE_LEVEL || k == LOGO_FINE_LEVEL)
        snprintf(text, size, "logo %s: %dx%d", k == LOGO_FINE_LEVEL ? "fine" : "ref", logo_tessellation[k][0],
                 logo_tessellation[k][1]);
    else if (k >= 0)
        snprintf(text, size, "logo level %d: %dx%d", k, logo_tessellation[k][0], logo_tessellation[k][1]);
}

/* The bench's sweep of the rule's parameter (with --method all): full at each --lod-error. */
static float given_lod_error = -1;
static void sweep_apply(double lod_error, int variant)
{
    (void)variant;
    if (given_lod_error < 0)
        given_lod_error = state.lod_error;
    state.lod_error = (float)lod_error;
}
static void sweep_restore(void) { state.lod_error = given_lod_error; }
static const bl_sweep sweep = {.name = "--lod-error",
                               .method = METHOD_FULL,
                               .count = 10,
                               .values = {0, 0.25, 0.5, 0.75, 1, 1.5, 2, 3, 4, 6},
                               .apply = sweep_apply,
                               .restore = sweep_restore};

static void pixel_source(int pass, const bl_frame *f, int x, int y, int at[2]) /* 07's: the resized pixel */
{
    if (pass < PASS_UPSCALE)
        dvr_source_pixel(state.main.viewport[2], state.main.viewport[3], f->width, f->height, x, y, &at[0], &at[1]);
}
static double animation_period(void) { return state.tour ? TOUR_SECONDS : 0; }

static void cleanup(void)
{
    logo_cleanup(&state.logo);
    lobes_cleanup(&state.lobes);
    dvr_cleanup(&state.dvr_gl);
    water_cleanup(&state.water);
    lightmap_programs_cleanup(state.lightmap_program);
    glDeleteTextures(1, &state.lightmaps);
    bl_mesh_destroy(&state.wall_set);
    bl_lit_cleanup(&state.lit);
    bl_room_cleanup(&state.room);
}

int main(int argc, char **argv)
{
    static const bl_sample sample = {
        .name = "99_full_scene",
        .summary = "the whole bumplogo room: mirrors, water, light maps, lobes, emboss, 3D texture, DVR, Flybox",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        .animation_period = animation_period,
        .hud_text = hud_text,
        .bench = {.sweep = &sweep,
                  .budget_baseline = "full",
                  .output_space = 1u << PASS_UPSCALE,
                  .json = bench_json,
                  .pass_detail = pass_detail,
                  /* 8 x 8 samples a pixel in the truth: the knot's stripes, 06's 3D texture without a
                   * mip chain, converge slowly (docs/DESIGN.md, section 6). */
                  .truth_grid = 8},
        .pixel_source = pixel_source,
        .eye = {2.6f, 1.7f, 3.0f},
        .look = {0, 0.9f, 0},
        .clear_color = {0.05f, 0.06f, 0.08f, 1.0f},
        .check = check,
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
