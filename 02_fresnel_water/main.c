/* 02_fresnel_water: the room reflected in a bowl of water, the reflection as bright as Fresnel's
 * law says, and the bowl's inside seen through the water, raised to its apparent depth.
 *
 *   pass 1 reflection  the room from the reflected view (a second channel on the same viewport):
 *                      mirrored through the water plane, winding reversed, clipped at the water
 *   pass 2 water       the water plane in black, per-vertex alpha 1 - F from the eye's angle of
 *                      incidence, recomputed on the CPU every frame: leaves F times the reflection
 *   pass 3 refraction  the bowl's inside scaled to 1/n of its depth, added on top (not dimmed by
 *                      the reflection term: the article's refracted bowl "remains unattenuated")
 *   pass 4 scene       the room and the bowl's outside, which cover the reflection elsewhere
 *
 * The reference computes exact Fresnel per pixel and weights the refraction by 1 - F, which pass 2
 * leaves in the framebuffer's alpha for pass 3's GL_DST_ALPHA, in a float target. snell is the
 * reference with the refraction by Snell's law per vertex: its difference from the reference is
 * the error of the 1 / n squash, which both the article and the reference use. */
#include <cglm/cglm.h>
#include <stdio.h>
#include <string.h>

#include "sample.h"
#include "json.h"
#include "fresnel.h"
#include "room.h"
#include "water.h"

enum { PASS_REFLECTION, PASS_WATER, PASS_REFRACTION, PASS_SCENE };
enum { METHOD_VERTEX_FRESNEL, METHOD_VERTEX_SCHLICK, METHOD_PIXEL_SCHLICK, METHOD_REFERENCE, METHOD_SNELL };

static const bl_pass_info passes[] = {
    [PASS_REFLECTION] = {"reflection", "the room from the reflected view, clipped at the water, winding reversed"},
    [PASS_WATER] = {"water", "black water plane, alpha 1 - F per vertex: F times the reflection"},
    [PASS_REFRACTION] = {"refraction", "the bowl's inside at its apparent depth (scaled by 1/n), added"},
    [PASS_SCENE] = {"scene", "the room and the bowl's outside: cover the reflection elsewhere"},
};

static const bl_method_info methods[] = {
    [METHOD_VERTEX_FRESNEL] = {.name = "vertex_fresnel", .summary = "exact Fresnel per vertex on the CPU, every frame"},
    [METHOD_VERTEX_SCHLICK] = {.name = "vertex_schlick", .summary = "Schlick's approximation per vertex on the CPU"},
    [METHOD_PIXEL_SCHLICK] = {.name = "pixel_schlick", .summary = "the modern way: Schlick per pixel in the shader"},
    [METHOD_REFERENCE] = {"reference", "exact Fresnel per pixel, F * reflection + (1 - F) * refraction, float",
                          .reference = true, .target_format = GL_RGBA32F},
    [METHOD_SNELL] = {"snell", "the reference with the refraction by Snell's law per vertex, not the 1/n squash",
                      .target_format = GL_RGBA32F},
};
static const water_fresnel fresnel_of[] = {WATER_VERTEX_EXACT, WATER_VERTEX_SCHLICK, WATER_PIXEL_SCHLICK,
                                           WATER_PIXEL_EXACT, WATER_PIXEL_EXACT};

static struct {
    int grid; /* --grid: the water surface is grid x grid quads */
    bl_room room;
    bl_lit lit;
    water water;
    water_channel main, reflected;
    mat4 logo_model;
} state = {.grid = 8};

static const bl_option options[] = {
    BL_INT("--grid", "N", "the water surface is N x N quads (default 8)", &state.grid, 1, 1024),
};

static bool init(const bl_frame *f)
{
    (void)f;
    bl_room_config room = bl_room_default_config();
    water_config water = water_default_config();
    water.grid = state.grid;
    return bl_room_init(&state.room, &room) && bl_lit_init(&state.lit) && water_init(&state.water, &water);
}

static void update(const bl_frame *f)
{
    /* The bench's grid sweep changes --grid between runs: rebuild the surface when it does. */
    if (state.grid != state.water.config.grid && !water_set_grid(&state.water, state.grid)) {
        fprintf(stderr, "02_fresnel_water: out of memory for a %d x %d grid, keeping %d\n", state.grid, state.grid,
                state.water.config.grid);
        state.grid = state.water.config.grid;
    }
    glm_translate_make(state.logo_model, state.room.logo_centre);
    glm_rotate_y(state.logo_model, 0.4f * (float)f->time, state.logo_model);

    glm_mat4_copy((vec4 *)f->camera->view_projection, state.main.view_projection);
    memcpy(state.main.eye, f->camera->eye, sizeof state.main.eye);
    memcpy(state.main.viewport, (int[]){0, 0, f->width, f->height}, sizeof state.main.viewport);
    water_reflection_channel(&state.water, &state.main, &state.reflected);
    if (fresnel_of[f->method] == WATER_VERTEX_EXACT || fresnel_of[f->method] == WATER_VERTEX_SCHLICK)
        water_update_alpha(&state.water, state.main.eye, fresnel_of[f->method]); /* the CPU's per-frame work */
    if (f->method == METHOD_SNELL) /* where each vertex of the bowl is seen through the surface */
        water_update_snell(&state.water, state.main.eye);
}

static void draw_reflected_room(void)
{
    bl_room_draw(&state.room, &state.lit, WATER_REFLECTED_PARTS, (float *)state.logo_model);
}

static void draw_pass(int pass, const bl_frame *f)
{
    water *w = &state.water;
    /* One of the article's three passes: the reflection (the room, through draw_reflected_room),
     * the surface, the refraction. */
    const water_view view = {&state.main,
                             &state.reflected,
                             &state.lit,
                             f->light,
                             fresnel_of[f->method],
                             f->method == METHOD_REFERENCE || f->method == METHOD_SNELL,
                             f->method == METHOD_SNELL};
    switch (pass) {
    case PASS_REFLECTION: water_draw_pass(w, WATER_PASS_REFLECTION, &view, draw_reflected_room); break;
    case PASS_WATER: water_draw_pass(w, WATER_PASS_SURFACE, &view, NULL); break;
    case PASS_REFRACTION: water_draw_pass(w, WATER_PASS_REFRACTION, &view, NULL); break;
    case PASS_SCENE:
        bl_lit_begin(&state.lit, (float *)state.main.view_projection, f->light);
        bl_room_draw(&state.room, &state.lit, BL_ROOM_ALL_PARTS, (float *)state.logo_model);
        water_draw_bowl(w, &state.lit, state.main.eye);
        break;
    }
}

/* The bench's sweep over the surface's tessellation (update() rebuilds it). */
static int given_grid = -1;
static void sweep_grid(double grid, int variant)
{
    (void)variant;
    if (given_grid < 0)
        given_grid = state.grid;
    state.grid = (int)grid;
}
static void sweep_grid_restore(void) { state.grid = given_grid; }

/* For a pixel's history: F where the pixel sees the water (the surface pass's term is 1 - F). */
static int pixel_parts(int pass, const bl_frame *f, const bl_pixel_point *at, bl_pixel_part *parts)
{
    (void)f;
    return pass == PASS_WATER ? water_pixel_parts(&state.water, at, parts) : 0;
}

static void cleanup(void)
{
    water_cleanup(&state.water);
    bl_lit_cleanup(&state.lit);
    bl_room_cleanup(&state.room);
}

/* The bench JSON carries the curves the tutorial's plot draws, from the same functions the water uses. */
static void bench_json(bl_json *j)
{
    const float n = FRESNEL_WATER;
    bl_json_object(j, "fresnel", false);
    bl_json_num(j, "n", n, 4);
    bl_json_num(j, "r0", fresnel_r0(n), 6);
    bl_json_num(j, "brewster_deg", atan(n) * 180 / GLM_PI, 4);
    bl_json_array(j, "curves", false);
    for (int k = 0; k <= 180; k++) { /* every half degree of incidence */
        float degrees = 0.5f * (float)k, cos_i = cosf(glm_rad(degrees));
        bl_json_object(j, NULL, true);
        bl_json_num(j, "deg", degrees, 1);
        bl_json_num(j, "exact", fresnel_exact(cos_i, n), 6);
        bl_json_num(j, "s", fresnel_s(cos_i, n), 6);
        bl_json_num(j, "p", fresnel_p(cos_i, n), 6);
        bl_json_num(j, "schlick", fresnel_schlick(cos_i, n), 6);
        bl_json_end(j);
    }
    bl_json_end(j);
    bl_json_end(j);
}

int main(int argc, char **argv)
{
    static const bl_sweep grid_sweep = {.name = "--grid",
                                        .method = METHOD_VERTEX_FRESNEL,
                                        .count = 6,
                                        .values = {2, 4, 8, 16, 32, 64},
                                        .apply = sweep_grid,
                                        .restore = sweep_grid_restore};
    static const bl_sample sample = {
        .name = "02_fresnel_water",
        .summary = "water that reflects by Fresnel's law, per vertex, with the bowl seen refracted",
        .passes = passes,
        .pass_count = BL_COUNT(passes),
        .methods = methods,
        .method_count = BL_COUNT(methods),
        .options = options,
        .option_count = BL_COUNT(options),
        /* 8 x 8 samples a pixel in the truth: at 4 x 4 the water's reflected edges leave it short of
         * the same image at twice the size (docs/DESIGN.md, section 6). */
        .bench = {.sweep = &grid_sweep, .json = bench_json, .truth_grid = 8},
        .eye = {2.45f, 1.4f, 2.45f},
        .look = {0.2f, 0.75f, 0.2f},
        .has_light = true,
        .light = {1.5f, 2.6f, 1.2f},
        .clear_color = {0.05f, 0.06f, 0.08f, 1.0f},
        .init = init,
        .update = update,
        .draw_pass = draw_pass,
        .pixel_parts = pixel_parts,
        .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
