/* 99_full_scene: the whole bumplogo room, one frame composed of the technique modules of 01-08.
 *
 *   1-3   02's water: the reflected room (its own channel), the Fresnel-dimmed surface (which
 *         clears the depth the reflection left), the bowl's inside at its apparent depth
 *   4-6   01's mirrors: the room through the floor and through the wall mirror, then the two mirror
 *         surfaces blended over them; each reflection is masked by depth alone
 *   7     the room itself: walls and ceiling with their bare textures, the frame, pedestal, bowl lit
 *   8     03: the walls' spotlight light maps multiplied in, (dst_color, zero)
 *   9     04: the ceiling's lobes added to the moving lamp's vertex light, multiplied in
 *   10-13 05: the logo embossed (Lz, + height, - shifted height, x 2 texture), the texture being
 *         06's 3D texture of slices with r from the moving texgen plane
 *   14    07: the resized viewport that every pass above drew into, scaled up
 *
 * Why this order: the water's pass clears the depth buffer (02), so it goes first, and the mirrors
 * after it mask themselves against its refraction; everything the light maps and lobes multiply
 * must be drawn (7) before they are (8, 9); the logo comes last because its four passes test
 * LEQUAL against its own first pass. The camera flies a tour (--tour, the default headless), the
 * Flybox or gamepad (--flybox, --gamepad), or follows the mouse. */
#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app.h"
#include "dvr.h"
#include "emboss.h"
#include "lightmap.h"
#include "lobes.h"
#include "mirror.h"
#include "room.h"
#include "shader.h"
#include "texgen.h"
#include "texture.h"
#include "water.h"
#include "full_shaders.h"

enum { PASS_WATER_REFLECTION, PASS_WATER, PASS_REFRACTION, PASS_REFLECT_FLOOR, PASS_REFLECT_WALL, PASS_MIRRORS,
       PASS_ROOM, PASS_LIGHTMAP, PASS_LOBES, PASS_LOGO_LZ, PASS_LOGO_BUMP, PASS_LOGO_SHIFTED, PASS_LOGO_TEXTURE,
       PASS_UPSCALE, PASS_COUNT };
enum { METHOD_FULL, METHOD_REFERENCE };
enum { FLOOR_MIRROR, WALL_MIRROR };

static const bl_pass_info passes[] = {
    [PASS_WATER_REFLECTION] = {"water_reflection", "02: the room from the water's reflected channel"},
    [PASS_WATER] = {"water", "02: depth cleared, the surface's Fresnel alpha dims the reflection"},
    [PASS_REFRACTION] = {"refraction", "02: the bowl's inside at its apparent depth, added"},
    [PASS_REFLECT_FLOOR] = {"reflect_floor", "01: the room through the floor, masked by depth"},
    [PASS_REFLECT_WALL] = {"reflect_wall", "01: the room through the wall mirror"},
    [PASS_MIRRORS] = {"mirrors", "01: floor and glass blended over their reflections"},
    [PASS_ROOM] = {"room", "walls and ceiling bare, frame, pedestal and bowl lit"},
    [PASS_LIGHTMAP] = {"lightmap", "03: the walls' light maps multiplied in"},
    [PASS_LOBES] = {"lobes", "04: the ceiling's lobes plus the lamp's vertex light, multiplied in"},
    [PASS_LOGO_LZ] = {"logo_lz", "05: the logo's diffuse term from the CPU"},
    [PASS_LOGO_BUMP] = {"logo_bump", "05: + the height map"},
    [PASS_LOGO_SHIFTED] = {"logo_bump_shifted", "05: - the height map shifted towards the lamp"},
    [PASS_LOGO_TEXTURE] = {"logo_texture", "05 x 06: x 2 the 3D texture's slices, r from the texgen plane"},
    [PASS_UPSCALE] = {"upscale", "07: the resized viewport scaled over the output"},
};

static const bl_method_info methods[] = {
    [METHOD_FULL] = {"full", "every technique, the viewport resized as --dvr says"},
    [METHOD_REFERENCE] = {"reference", "the same at the full size", .reference = true, .passes = (1u << PASS_UPSCALE) - 1},
};

static struct {
    float dvr;              /* --dvr F (1: off) */
    bool tour;              /* --tour */
    bl_room room;
    bl_lit lit;
    water water;
    water_channel main, reflected;
    mirror_plane mirror[2];
    unsigned reflected_parts[2];
    GLuint lightmap_program[LIGHTMAP_MODES], lightmaps;
    bl_mesh wall_set;
    lobes lobes;
    emboss_surface logo;
    GLuint bump_program[3], heights, volume, slice_program;
    dvr dvr_gl;
    bl_camera camera;
    float lamp[3], key[3], plane[4]; /* 04's lamp for the room; a key light over the eye for the logo */
    int vw, vh;
    char hud[320];
    double vertex_ms;        /* the CPU's per-vertex work, summed over frames */
    long vertex_frames;
} state = {.dvr = 1.0f};

static const bl_option options[] = {
    BL_FLOAT("--dvr", "F", "dynamic video resize: render at F of the size, scale up (default 1: off)", &state.dvr, 0.05, 1),
    BL_FLAG("--tour", "fly the scripted tour (the default headless; in a window the mouse or Flybox steers)", &state.tour),
};

static float spot_light(int surface, const float p[3], const float n[3], void *spots)
{
    (void)surface;
    return lightmap_irradiance(0.12f, spots, LIGHTMAP_ROOM_SPOTS, p, n);
}

static bool init(const bl_frame *f)
{
    bl_room_config rc = bl_room_default_config();
    water_config wc = water_default_config();
    if (!bl_room_init(&state.room, &rc) || !bl_lit_init(&state.lit) || !water_init(&state.water, &wc) ||
        !dvr_init(&state.dvr_gl) || !lobes_init(&state.lobes, &state.room, 3, 128))
        return false;
    /* 01: the floor and the back wall's opening are mirrors. */
    mirror_plane_through((float[]){0, 1, 0}, (float[]){0, 0, 0}, &state.mirror[FLOOR_MIRROR]);
    mirror_plane_through((float[]){0, 0, 1}, (float[]){0, 0, -4}, &state.mirror[WALL_MIRROR]);
    state.reflected_parts[FLOOR_MIRROR] = BL_ROOM_ALL_PARTS & ~(1u << BL_ROOM_FLOOR);
    state.reflected_parts[WALL_MIRROR] = BL_ROOM_ALL_PARTS & ~((1u << BL_ROOM_BACK_WALL) | (1u << BL_ROOM_OPENING));
    /* 03: light maps for the walls, on the walls' outline. */
    lightmap_spot spots[LIGHTMAP_ROOM_SPOTS];
    lightmap_room_spots(spots);
    float *maps = lightmap_bake(128, spot_light, spots);
    bl_mesh_data walls = lightmap_room_outline(&state.room, (1u << BL_ROOM_SIDE_WALLS) | (1u << BL_ROOM_BACK_WALL));
    bool ok = maps && walls.vertex_count;
    if (ok) {
        state.lightmaps = bl_texture_array_gray(128, 128, LIGHTMAP_SURFACES, maps, GL_R8);
        state.wall_set = bl_mesh_upload(&walls, false);
    }
    free(maps);
    bl_mesh_data_free(&walls);
    for (int m = 0; ok && m < LIGHTMAP_MODES; m++)
        ok = (state.lightmap_program[m] = lightmap_program(m)) != 0;
    /* 05 and 06: the logo, embossed, textured by the slices. */
    bl_mesh_data logo = bl_mesh_copy(&state.room.data[BL_ROOM_LOGO]);
    for (int i = 0; i < logo.vertex_count; i++)
        logo.vertices[i].texcoord[0] *= 12;
    bl_mesh_compute_tangents(&logo);
    mat4 place;
    glm_translate_make(place, state.room.logo_centre);
    bl_mesh_transform(&logo, (float *)place);
    ok = ok && logo.vertex_count && emboss_surface_init(&state.logo, &logo, 0);
    bl_mesh_data_free(&logo);
    float *h = emboss_heights(128);
    ok = ok && h;
    if (h)
        state.heights = bl_texture_gray(128, 128, h, GL_R8, GL_REPEAT);
    free(h);
    for (int m = 0; ok && m < 3; m++) {
        char define[32];
        snprintf(define, sizeof define, "#define MODE %d\n", m);
        ok = (state.bump_program[m] = bl_program("05_bumpmap/bump.glsl", shader_bump, define)) != 0;
    }
    int w, hh, n;
    char err[1024];
    float *volume = ok ? texgen_load_slices(NULL, &w, &hh, &n, err, sizeof err) : NULL;
    if (ok && !volume) {
        bl_error("%s", err);
        return false;
    }
    if (volume)
        state.volume = texgen_texture_3d(volume, w, hh, n, GL_RGBA8, true);
    free(volume);
    ok = ok && (state.slice_program = bl_program("06_texture3d/texture3d.glsl", shader_texture3d, "#define MODE 0\n"));
    bl_camera_init(&state.camera, f->camera->eye, f->camera->look, (float)f->width / (float)f->height);
    return ok;
}

/* The tour: a slow loop round the room at changing heights, looking at the logo and the bowl. */
static void tour(double t, bl_camera *c)
{
    float a = 0.8f + 0.12f * (float)t;
    glm_vec3_copy((vec3){3.4f * cosf(a), 1.75f + 0.35f * sinf(0.31f * (float)t), 3.4f * sinf(a)}, c->eye);
    glm_vec3_copy((vec3){0.5f * cosf(a + 2.0f), 0.95f, 0.5f * sinf(a + 2.0f)}, c->look);
    bl_camera_update(c);
}

static void update(const bl_frame *f)
{
    /* The camera: the tour, or the Flybox / gamepad orbiting, or the run loop's (the mouse). */
    if (state.tour || !f->in_window) {
        tour(f->time, &state.camera);
    } else {
        glm_vec3_copy((float *)f->camera->eye, state.camera.eye);
        glm_vec3_copy((float *)f->camera->look, state.camera.look);
        if (f->input.connected)
            bl_camera_orbit(&state.camera, -0.03f * f->input.x, 0.02f * f->input.y, 1.0f - 0.02f * f->input.lever1);
        else
            bl_camera_update(&state.camera);
    }
    float factor = f->method == METHOD_REFERENCE ? 1.0f : state.dvr;
    dvr_viewport(factor, f->width, f->height, &state.vw, &state.vh);
    snprintf(state.hud, sizeof state.hud, "DVR F %.2f (%dx%d)%s%s", factor, state.vw, state.vh,
             f->input.warning[0] ? "  " : "", f->input.warning);

    lobes_light_position(f->time, state.lamp); /* 04's lamp lights everything */
    glm_mat4_copy(state.camera.view_projection, state.main.view_projection);
    glm_vec3_copy(state.camera.eye, state.main.eye);
    memcpy(state.main.viewport, (int[]){0, 0, state.vw, state.vh}, sizeof state.main.viewport);
    water_reflection_channel(&state.water, &state.main, &state.reflected);
    /* The CPU's per-vertex work of the frame: Fresnel alphas, lamp light, emboss shifts. */
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    water_update_alpha(&state.water, state.main.eye, WATER_VERTEX_EXACT);
    lobes_update(&state.lobes, state.lamp);
    /* The emboss has no ambient term: lit from behind, the logo would be black. It takes a key
     * light above and behind the eye, so the side we see is the side that is lit. */
    glm_vec3_copy((vec3){state.main.eye[0] * 1.3f, state.main.eye[1] + 1.0f, state.main.eye[2] * 1.3f}, state.key);
    emboss_surface_update(&state.logo, state.key, 1.0f / 128, 1);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    state.vertex_ms += 1e3 * (double)(t1.tv_sec - t0.tv_sec) + 1e-6 * (double)(t1.tv_nsec - t0.tv_nsec);
    state.vertex_frames++;
    double base[4] = {0.2, 0.6, 0, 0}, plane[4];
    texgen_animate(base, f->time, 0.1, true, plane);
    texgen_shader_plane(plane, true, true, state.plane);
}

/* The room's parts through the lit shader (in the reflections the logo is plainly lit, and the
 * other mirror is silver: one level of reflection, as in 01). */
static void draw_room_lit(unsigned parts)
{
    mat4 logo;
    glm_translate_make(logo, state.room.logo_centre);
    for (int part = 0; part < BL_ROOM_PART_COUNT; part++)
        if (parts & (1u << part))
            bl_lit_draw(&state.lit, &state.room.mesh[part], state.room.texture[part],
                        part == BL_ROOM_LOGO ? (float *)logo : NULL,
                        part == BL_ROOM_OPENING ? (float[]){0.55f, 0.58f, 0.62f, 1} : NULL, 1.0f);
}

static void draw_reflected_room(void)
{
    draw_room_lit(WATER_REFLECTED_PARTS);
}

static void draw_mirror(int m)
{
    if (!mirror_faces(&state.mirror[m], state.main.eye))
        return;
    mat4 reflect;
    mirror_matrix(&state.mirror[m], (float *)reflect);
    bl_lit_begin(&state.lit, (float *)state.main.view_projection, state.lamp);
    bl_lit_set_mirror(&state.lit, (float *)reflect);
    mirror_begin_reversed_winding();
    draw_room_lit(state.reflected_parts[m]);
    water_draw_bowl(&state.water, &state.lit, state.main.eye);
    mirror_end_reversed_winding();
}

/* 03's program in one of its modes, the walls' light maps on unit 1. */
static GLuint use_lightmap_program(int mode)
{
    GLuint p = state.lightmap_program[mode];
    glUseProgram(p);
    bl_uniform_mat4(p, "u_view_projection", (float *)state.main.view_projection);
    bl_uniform_int(p, "u_texture", 0);
    bl_uniform_int(p, "u_lightmap", 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, state.lightmaps);
    glActiveTexture(GL_TEXTURE0);
    return p;
}

static void use_bump(int mode)
{
    GLuint p = state.bump_program[mode];
    glUseProgram(p);
    bl_uniform_mat4(p, "u_view_projection", (float *)state.main.view_projection);
    bl_uniform_int(p, "u_gpu", 0);
    bl_uniform_vec3(p, "u_light", state.key);
    bl_uniform_float(p, "u_bump_scale", 0.4f);
    bl_uniform_int(p, "u_heights", 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, state.heights);
    glActiveTexture(GL_TEXTURE0);
}

static void draw_pass(int pass, const bl_frame *f)
{
    water *w = &state.water;
    const water_view view = {&state.main, &state.reflected, &state.lit, state.lamp, WATER_VERTEX_EXACT, false};
    glViewport(0, 0, state.vw, state.vh); /* 07: every channel on the resized viewport */
    switch (pass) {
    case PASS_WATER_REFLECTION:
    case PASS_WATER:
    case PASS_REFRACTION:
        water_draw_pass(w, (water_pass)(pass - PASS_WATER_REFLECTION), &view, draw_reflected_room);
        break;
    case PASS_REFLECT_FLOOR:
        draw_mirror(FLOOR_MIRROR);
        break;
    case PASS_REFLECT_WALL:
        draw_mirror(WALL_MIRROR);
        break;
    case PASS_MIRRORS:
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        bl_lit_begin(&state.lit, (float *)state.main.view_projection, state.lamp);
        bl_lit_draw(&state.lit, &state.room.mesh[BL_ROOM_FLOOR], state.room.texture[BL_ROOM_FLOOR], NULL, NULL, 0.6f);
        bl_lit_draw(&state.lit, &state.room.mesh[BL_ROOM_OPENING], state.room.texture[BL_ROOM_OPENING], NULL,
                    (float[]){0.75f, 0.82f, 0.88f, 1}, 0.2f);
        break;
    case PASS_ROOM: {
        GLuint p = use_lightmap_program(LIGHTMAP_BASE);
        lightmap_draw_room_surfaces(&state.room, p, (1u << BL_ROOM_CEILING) | (1u << BL_ROOM_SIDE_WALLS) | (1u << BL_ROOM_BACK_WALL));
        bl_lit_begin(&state.lit, (float *)state.main.view_projection, state.lamp);
        draw_room_lit((1u << BL_ROOM_FRAME) | (1u << BL_ROOM_PEDESTAL));
        water_draw_bowl(w, &state.lit, state.main.eye);
        break;
    }
    case PASS_LIGHTMAP: {
        use_lightmap_program(LIGHTMAP_LIGHT);
        lightmap_begin_multiply(false, LIGHTMAP_DEPTH_OFFSET);
        bl_mesh_draw(&state.wall_set);
        lightmap_end_multiply();
        break;
    }
    case PASS_LOBES:
        lightmap_begin_multiply(false, LIGHTMAP_DEPTH_OFFSET);
        lobes_draw(&state.lobes, (float *)state.main.view_projection, LOBES_ADD, f->time, 1.0f, LOBES_CEILING);
        lightmap_end_multiply();
        break;
    case PASS_LOGO_LZ:
    case PASS_LOGO_BUMP:
    case PASS_LOGO_SHIFTED:
        use_bump(pass - PASS_LOGO_LZ);
        emboss_begin_pass((emboss_pass)(pass - PASS_LOGO_LZ));
        bl_mesh_draw(pass == PASS_LOGO_BUMP ? &state.logo.mesh : &state.logo.shifted);
        emboss_end_pass();
        break;
    case PASS_LOGO_TEXTURE: {
        GLuint p = state.slice_program;
        glUseProgram(p);
        bl_uniform_mat4(p, "u_view_projection", (float *)state.main.view_projection);
        bl_uniform_vec4(p, "u_plane", state.plane);
        bl_uniform_int(p, "u_shaded", 0);
        bl_uniform_int(p, "u_volume", 0);
        bl_uniform_int(p, "u_slice_texture", 1);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_3D, state.volume);
        emboss_begin_pass(EMBOSS_TEXTURE);
        bl_mesh_draw(&state.logo.mesh);
        emboss_end_pass();
        break;
    }
    case PASS_UPSCALE:
        dvr_upscale(&state.dvr_gl, f->source_fbo, f->target_fbo, state.vw, state.vh, f->width, f->height, DVR_BILINEAR);
        break;
    }
}

static const char *hud_text(void) { return state.hud; }

static void bench_summary(const bl_bench_row *rows, int count)
{
    (void)rows, (void)count;
    printf("\nCPU per-vertex work (Fresnel alphas, lamp light, emboss shifts, their uploads): %.3f ms a frame "
           "(goal: under 0.5)\n", state.vertex_frames ? state.vertex_ms / (double)state.vertex_frames : 0.0);
}

static void cleanup(void)
{
    emboss_surface_cleanup(&state.logo);
    lobes_cleanup(&state.lobes);
    dvr_cleanup(&state.dvr_gl);
    water_cleanup(&state.water);
    for (int m = 0; m < LIGHTMAP_MODES; m++)
        if (state.lightmap_program[m])
            glDeleteProgram(state.lightmap_program[m]);
    for (int m = 0; m < 3; m++)
        if (state.bump_program[m])
            glDeleteProgram(state.bump_program[m]);
    if (state.slice_program)
        glDeleteProgram(state.slice_program);
    GLuint t[] = {state.lightmaps, state.heights, state.volume};
    glDeleteTextures(3, t);
    bl_mesh_destroy(&state.wall_set);
    bl_lit_cleanup(&state.lit);
    bl_room_cleanup(&state.room);
}

int main(int argc, char **argv)
{
    static const bl_sample sample = {
        .name = "99_full_scene",
        .summary = "the whole bumplogo room: mirrors, water, light maps, lobes, emboss, 3D texture, DVR, Flybox",
        .passes = passes, .pass_count = PASS_COUNT,
        .methods = methods, .method_count = 2,
        .options = options, .option_count = 2,
        .own_input = true, .hud_text = hud_text, .bench_summary = bench_summary,
        .eye = {2.6f, 1.7f, 3.0f}, .look = {0, 0.9f, 0},
        .clear_color = {0.05f, 0.06f, 0.08f, 1.0f},
        .init = init, .update = update, .draw_pass = draw_pass, .cleanup = cleanup,
    };
    return bl_run(&sample, argc, argv);
}
