#include "lightmap.h"
#include "texture.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "shader.h"
#include "lightmap_shaders.h"

void lightmap_room_surface(int surface, lightmap_surface *out)
{
    const float L = BL_ROOM_HALF_WIDTH, H = BL_ROOM_HEIGHT;
    /* The frames of room.c's own grids, so s and t run the way the room's textures do. */
    static const float frames[LIGHTMAP_SURFACES][4][3] = {
        [LIGHTMAP_FLOOR] = {{-1, 0, 1}, {2, 0, 0}, {0, 0, -2}, {0, 1, 0}},
        [LIGHTMAP_CEILING] = {{-1, 1, -1}, {2, 0, 0}, {0, 0, 2}, {0, -1, 0}},
        [LIGHTMAP_WALL_WEST] = {{-1, 0, 1}, {0, 0, -2}, {0, 1, 0}, {1, 0, 0}},
        [LIGHTMAP_WALL_EAST] = {{1, 0, -1}, {0, 0, 2}, {0, 1, 0}, {-1, 0, 0}},
        [LIGHTMAP_WALL_BACK] = {{-1, 0, -1}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        [LIGHTMAP_WALL_FRONT] = {{1, 0, 1}, {-2, 0, 0}, {0, 1, 0}, {0, 0, -1}},
    };
    const float(*f)[3] = frames[surface];
    for (int k = 0; k < 3; k++) {
        float scale = k == 1 ? H : L; /* y spans the height, x and z the half width */
        out->origin[k] = f[0][k] * scale;
        out->u[k] = f[1][k] * scale;
        out->v[k] = f[2][k] * scale;
        out->normal[k] = f[3][k];
    }
}

void lightmap_surface_point(const lightmap_surface *s, float si, float ti, float out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = s->origin[k] + si * s->u[k] + ti * s->v[k];
}

int lightmap_surface_of(const float n[3])
{
    float ax = fabsf(n[0]), ay = fabsf(n[1]), az = fabsf(n[2]);
    if (ay >= ax && ay >= az)
        return n[1] > 0 ? LIGHTMAP_FLOOR : LIGHTMAP_CEILING;
    if (ax >= az)
        return n[0] > 0 ? LIGHTMAP_WALL_WEST : LIGHTMAP_WALL_EAST;
    return n[2] > 0 ? LIGHTMAP_WALL_BACK : LIGHTMAP_WALL_FRONT;
}

static bool finite3(const float v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

bool lightmap_spot_aim(lightmap_spot *s, const float position[3], const float target[3], float outer_degrees,
                       float inner_degrees, float intensity)
{
    vec3 d;
    glm_vec3_sub((float *)target, (float *)position, d);
    float len = glm_vec3_norm(d);
    if (!finite3(position) || !finite3(target) || !(len > 0) || !isfinite(len) || !isfinite(intensity) ||
        !(inner_degrees >= 0 && inner_degrees < outer_degrees && outer_degrees < 90))
        return false;
    glm_vec3_copy((float *)position, s->position);
    glm_vec3_scale(d, 1.0f / len, s->direction);
    s->cos_outer = cosf(glm_rad(outer_degrees));
    s->cos_inner = cosf(glm_rad(inner_degrees));
    s->intensity = intensity;
    return true;
}

float lightmap_spot_irradiance(const lightmap_spot *s, const float p[3], const float n[3])
{
    vec3 to_light;
    glm_vec3_sub((float *)s->position, (float *)p, to_light);
    float d2 = glm_vec3_norm2(to_light), d = sqrtf(d2);
    if (!(d > 0))
        return 0.0f; /* at the lamp itself: no direction to light from */
    glm_vec3_scale(to_light, 1.0f / d, to_light);
    float incidence = glm_vec3_dot((float *)n, to_light);
    float axis = -glm_vec3_dot(to_light, (float *)s->direction); /* cos of the angle off the spot's axis */
    if (incidence <= 0 || axis <= s->cos_outer)
        return 0.0f;
    float x = (axis - s->cos_outer) / (s->cos_inner - s->cos_outer);
    float cone = x >= 1 ? 1.0f : x * x * (3 - 2 * x); /* smoothstep */
    return s->intensity * incidence * cone / (d2 + 0.25f);
}

float lightmap_irradiance(float ambient, const lightmap_spot *spots, int count, const float p[3], const float n[3])
{
    float e = ambient;
    for (int i = 0; i < count; i++)
        e += lightmap_spot_irradiance(&spots[i], p, n);
    return e;
}

void lightmap_room_spots(lightmap_spot out[LIGHTMAP_ROOM_SPOTS])
{
    lightmap_spot_aim(&out[0], (float[]){0, 2.85f, -1.2f}, (float[]){0, 1.4f, -4}, 26, 12, 5);
    lightmap_spot_aim(&out[1], (float[]){-2.5f, 2.9f, 1.5f}, (float[]){-4, 1.0f, 0.5f}, 35, 15, 4);
    lightmap_spot_aim(&out[2], (float[]){2.0f, 2.9f, -1.0f}, (float[]){2.4f, 0, 1.2f}, 40, 25, 5);
}

float *lightmap_bake(int size, lightmap_texel_fn texel, void *user)
{
    float *values = malloc((size_t)size * (size_t)size * LIGHTMAP_SURFACES * sizeof *values);
    if (!values)
        return NULL;
    for (int k = 0; k < LIGHTMAP_SURFACES; k++) {
        lightmap_surface s;
        lightmap_room_surface(k, &s);
        for (int j = 0; j < size; j++)
            for (int i = 0; i < size; i++) {
                float p[3];
                lightmap_surface_point(&s, ((float)i + 0.5f) / (float)size, ((float)j + 0.5f) / (float)size, p);
                values[((size_t)k * (size_t)size + (size_t)j) * (size_t)size + (size_t)i] = texel(k, p, s.normal, user);
            }
    }
    return values;
}

typedef struct border_point {
    float along; /* the perimeter parameter: 0..1 bottom, 1..2 right, 2..3 top, 3..4 left */
    float position[3];
} border_point;

static int by_along(const void *a, const void *b)
{
    float x = ((const border_point *)a)->along, y = ((const border_point *)b)->along;
    return (x > y) - (x < y);
}

/* Where (s, t) lies on the border of [0, 1]^2, counter-clockwise; -1 when inside. */
static float perimeter(float si, float ti)
{
    const float e = 1e-4f;
    if (fabsf(ti) < e)
        return si;
    if (fabsf(si - 1) < e)
        return 1 + ti;
    if (fabsf(ti - 1) < e)
        return 2 + (1 - si);
    if (fabsf(si) < e)
        return 3 + (1 - ti);
    return -1;
}

/* Where (s, t) lies on the border of the rectangle r = (s0, s1, t0, t1), as perimeter() does for
 * the unit square; -1 off it. */
static float rect_perimeter(float si, float ti, const float r[4])
{
    const float e = 1e-4f, u = (si - r[0]) / (r[1] - r[0]), v = (ti - r[2]) / (r[3] - r[2]);
    return u < -e || u > 1 + e || v < -e || v > 1 + e ? -1 : perimeter(u, v);
}

/* The border points of surface k's base vertices, sorted counter-clockwise and unique: on the unit
 * square's border (hole NULL), or on the hole's. */
static int border_points(int k, const bl_mesh_data *const *base, int count, const float *hole, border_point *pts)
{
    lightmap_surface s;
    lightmap_room_surface(k, &s);
    float uu = glm_vec3_norm2(s.u), vv = glm_vec3_norm2(s.v);
    int n = 0;
    for (int m = 0; m < count; m++)
        for (int i = 0; i < base[m]->vertex_count; i++) {
            const bl_vertex *v = &base[m]->vertices[i];
            if (lightmap_surface_of(v->normal) != k)
                continue;
            vec3 d;
            glm_vec3_sub((float *)v->position, s.origin, d);
            float si = glm_vec3_dot(d, s.u) / uu, ti = glm_vec3_dot(d, s.v) / vv;
            float along = hole ? rect_perimeter(si, ti, hole) : perimeter(si, ti);
            if (along >= 0) {
                pts[n].along = along >= 4 - 1e-4f ? 0 : along;
                glm_vec3_copy((float *)v->position, pts[n++].position);
            }
        }
    qsort(pts, (size_t)n, sizeof *pts, by_along);
    int unique = 0;
    for (int i = 0; i < n; i++)
        if (unique == 0 || pts[i].along - pts[unique - 1].along > 1e-5f)
            pts[unique++] = pts[i];
    return unique;
}

static void set_vertex(bl_vertex *v, const float position[3], const lightmap_surface *s)
{
    glm_vec3_copy((float *)position, v->position);
    glm_vec3_copy((float *)s->normal, v->normal);
    glm_vec4_copy((vec4){1, 1, 1, 1}, v->color);
}

/* The points of one side (k = 0 bottom, 1 right, 2 top, 3 left) of a sorted border, both corners
 * included: the indices into pts, the side's first corner again at the end for the last side. */
static int side_chain(const border_point *pts, int n, int k, int *chain)
{
    int c = 0;
    for (int i = 0; i < n; i++)
        if (pts[i].along >= k - 1e-4f && pts[i].along <= k + 1 + 1e-4f)
            chain[c++] = i;
    if (k == 3 && n > 0 && pts[0].along < 1e-4f)
        chain[c++] = 0; /* the corner at 0 is also the end at 4 */
    return c;
}

static float side_fraction(const border_point *p, int k)
{
    return p->along < 1e-4f && k == 3 ? 1.0f : p->along - (float)k;
}

/* The ring between the outer border and a rectangular hole: on each side the strip between the two
 * parallel chains, zipped (a convex region, so any such triangulation is valid), counter-clockwise
 * in (s, t). */
static bool ring_mesh(const lightmap_surface *s, const border_point *outer, int no, const border_point *inner, int ni,
                      bl_mesh_data *out)
{
    int *a = malloc((size_t)(no + 1) * sizeof *a), *b = malloc((size_t)(ni + 1) * sizeof *b);
    bl_mesh_data ring = {.vertices = calloc((size_t)(no + ni + 8), sizeof(bl_vertex)),
                         .indices = malloc((size_t)(no + ni + 8) * 3 * sizeof(uint32_t))};
    bool ok = a && b && ring.vertices && ring.indices;
    for (int i = 0; ok && i < no; i++)
        set_vertex(&ring.vertices[i], outer[i].position, s);
    for (int i = 0; ok && i < ni; i++)
        set_vertex(&ring.vertices[no + i], inner[i].position, s);
    ring.vertex_count = no + ni;
    for (int k = 0; ok && k < 4; k++) {
        int na = side_chain(outer, no, k, a), nb = side_chain(inner, ni, k, b), i = 0, j = 0;
        while (ok && (i + 1 < na || j + 1 < nb)) {
            uint32_t *t = ring.indices + ring.index_count;
            bool outer_next =
                j + 1 >= nb || (i + 1 < na && side_fraction(&outer[a[i + 1]], k) <= side_fraction(&inner[b[j + 1]], k));
            t[0] = (uint32_t)a[i];
            t[1] = outer_next ? (uint32_t)a[i + 1] : (uint32_t)(no + b[j + 1]);
            t[2] = (uint32_t)(no + b[j]);
            outer_next ? i++ : j++;
            ring.index_count += 3;
            ok = ring.index_count + 3 <= (no + ni + 8) * 3;
        }
    }
    ok = ok && bl_mesh_append(out, &ring);
    bl_mesh_data_free(&ring);
    free(a), free(b);
    return ok;
}

/* Surface k's outline: a fan from its centre to its border points, or, around a hole (s0, s1, t0,
 * t1 in the surface's frame, or NULL), the ring between its border and the hole's. */
static bool outline_surface(int k, const bl_mesh_data *const *base, int count, const float *hole, bl_mesh_data *out)
{
    lightmap_surface s;
    lightmap_room_surface(k, &s);
    int capacity = 0;
    for (int m = 0; m < count; m++)
        capacity += base[m]->vertex_count;
    border_point *pts = malloc((size_t)(capacity ? capacity : 1) * sizeof *pts);
    border_point *inner = hole ? malloc((size_t)(capacity ? capacity : 1) * sizeof *inner) : NULL;
    if (!pts || (hole && !inner)) {
        free(pts), free(inner);
        return false;
    }
    int unique = border_points(k, base, count, NULL, pts);
    int holes = hole ? border_points(k, base, count, hole, inner) : 0;
    bool ok = true;
    if (unique >= 3 && holes >= 4) {
        ok = ring_mesh(&s, pts, unique, inner, holes, out);
    } else if (unique >= 3) {
        bl_mesh_data fan = {.vertices = calloc((size_t)unique + 1, sizeof(bl_vertex)),
                            .indices = malloc((size_t)unique * 3 * sizeof(uint32_t)),
                            .vertex_count = unique + 1,
                            .index_count = unique * 3};
        ok = fan.vertices && fan.indices;
        if (ok) {
            float centre[3];
            lightmap_surface_point(&s, 0.5f, 0.5f, centre);
            set_vertex(&fan.vertices[0], centre, &s);
            for (int i = 0; i < unique; i++)
                set_vertex(&fan.vertices[i + 1], pts[i].position, &s);
            for (int i = 0; i < unique; i++) { /* (s, t) counter-clockwise: front faces the room */
                fan.indices[3 * i] = 0;
                fan.indices[3 * i + 1] = (uint32_t)(1 + i);
                fan.indices[3 * i + 2] = (uint32_t)(1 + (i + 1) % unique);
            }
            ok = bl_mesh_append(out, &fan);
        }
        bl_mesh_data_free(&fan);
    }
    free(pts), free(inner);
    return ok;
}

bl_mesh_data lightmap_quads_mesh(void)
{
    bl_mesh_data all = {0};
    for (int k = 0; k < LIGHTMAP_SURFACES; k++) {
        lightmap_surface s;
        lightmap_room_surface(k, &s);
        bl_mesh_data quad = bl_mesh_grid(s.origin, s.u, s.v, 1, 1, (float[]){1, 1});
        bool ok = quad.vertex_count && bl_mesh_append(&all, &quad);
        bl_mesh_data_free(&quad);
        if (!ok) {
            bl_mesh_data_free(&all);
            break;
        }
    }
    return all;
}

static bl_mesh_data outline_mesh(const bl_mesh_data *const *base, int count, int hole_surface, const float *hole)
{
    bl_mesh_data all = {0};
    for (int k = 0; k < LIGHTMAP_SURFACES; k++)
        if (!outline_surface(k, base, count, k == hole_surface ? hole : NULL, &all)) {
            bl_mesh_data_free(&all);
            break;
        }
    return all;
}

bl_mesh_data lightmap_outline_mesh(const bl_mesh_data *const *base, int count)
{
    return outline_mesh(base, count, -1, NULL);
}

void lightmap_set_surfaces(GLuint program)
{
    glUseProgram(program);
    for (int k = 0; k < LIGHTMAP_SURFACES; k++) {
        lightmap_surface s;
        lightmap_room_surface(k, &s);
        char name[48];
        snprintf(name, sizeof name, "u_surface_origin[%d]", k);
        bl_uniform_vec3(program, name, s.origin);
        snprintf(name, sizeof name, "u_surface_u[%d]", k);
        bl_uniform_vec3(program, name, s.u);
        snprintf(name, sizeof name, "u_surface_v[%d]", k);
        bl_uniform_vec3(program, name, s.v);
    }
}

const char *lightmap_surface_source(void) { return shader_surface; }

GLuint lightmap_program(int mode)
{
    static const char *const names[] = {LIGHTMAP_MODE_LIST(BL_MODE_NAME)};
    GLuint program = bl_program_of_mode("03_lightmap/lightmap.glsl", shader_lightmap, names, LIGHTMAP_MODE_COUNT, mode,
                                        shader_surface);
    if (program)
        lightmap_set_surfaces(program);
    return program;
}

bool lightmap_programs_init(GLuint program[LIGHTMAP_MODE_COUNT])
{
    bool ok = true;
    for (int mode = 0; mode < LIGHTMAP_MODE_COUNT; mode++)
        program[mode] = 0;
    for (int mode = 0; ok && mode < LIGHTMAP_MODE_COUNT; mode++)
        ok = (program[mode] = lightmap_program(mode)) != 0;
    if (!ok)
        bl_programs_delete(program, LIGHTMAP_MODE_COUNT);
    return ok;
}

void lightmap_programs_cleanup(GLuint program[LIGHTMAP_MODE_COUNT])
{
    bl_programs_delete(program, LIGHTMAP_MODE_COUNT);
}

static const int room_surface_parts[] = {BL_ROOM_FLOOR, BL_ROOM_CEILING, BL_ROOM_SIDE_WALLS, BL_ROOM_BACK_WALL,
                                         BL_ROOM_OPENING};
enum { ROOM_SURFACE_PARTS = sizeof room_surface_parts / sizeof room_surface_parts[0] };

bl_mesh_data lightmap_room_outline(const bl_room *room, unsigned parts)
{
    const bl_mesh_data *base[ROOM_SURFACE_PARTS];
    int n = 0;
    for (int i = 0; i < ROOM_SURFACE_PARTS; i++)
        if (parts & (1u << room_surface_parts[i]))
            base[n++] = &room->data[room_surface_parts[i]];
    /* The back wall without its opening (a mirror there, in 99): its light map leaves the hole. */
    unsigned wall = 1u << BL_ROOM_BACK_WALL, opening = 1u << BL_ROOM_OPENING;
    if ((parts & wall) && !(parts & opening) && !room->config.no_back_wall) {
        lightmap_surface s;
        lightmap_room_surface(LIGHTMAP_WALL_BACK, &s);
        const float *o = room->config.opening, z = -BL_ROOM_HALF_WIDTH;
        float corners[2][3] = {{o[0], o[2], z}, {o[1], o[3], z}}, hole[4];
        float uu = glm_vec3_norm2(s.u), vv = glm_vec3_norm2(s.v);
        for (int c = 0; c < 2; c++) {
            vec3 d;
            glm_vec3_sub(corners[c], s.origin, d);
            hole[c] = glm_vec3_dot(d, s.u) / uu, hole[2 + c] = glm_vec3_dot(d, s.v) / vv;
        }
        if (hole[0] > hole[1]) /* the frame's u may run against x */
            glm_swapf(&hole[0], &hole[1]);
        if (hole[2] > hole[3])
            glm_swapf(&hole[2], &hole[3]);
        return outline_mesh(base, n, LIGHTMAP_WALL_BACK, hole);
    }
    return lightmap_outline_mesh(base, n);
}

void lightmap_draw_room_surfaces(const bl_room *room, GLuint program, unsigned parts)
{
    glDisable(GL_BLEND); /* the base (or the one pass): replace, and the depth the multiply tests against */
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glUseProgram(program);
    glActiveTexture(GL_TEXTURE0);
    for (int i = 0; i < ROOM_SURFACE_PARTS; i++) {
        if (!(parts & (1u << room_surface_parts[i])))
            continue;
        glBindTexture(GL_TEXTURE_2D, room->texture[room_surface_parts[i]]);
        bl_mesh_draw(&room->mesh[room_surface_parts[i]]);
    }
}

void lightmap_draw_multiply(const bl_mesh *light_set, bool doubled, lightmap_depth_fix fix)
{
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    if (doubled)
        glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR); /* dst src + src dst = 2 dst src */
    else
        glBlendFunc(GL_DST_COLOR, GL_ZERO); /* dst src: the light map multiplies the frame */
    glDepthMask(GL_FALSE);                  /* the base pass's depth stays the one that counts */
    glDepthFunc(fix == LIGHTMAP_DEPTH_LESS ? GL_LESS : GL_LEQUAL);
    if (fix == LIGHTMAP_DEPTH_OFFSET) {
        /* Two tessellations of one plane round their depths differently, by a few units in the
         * last place, more where the plane is steep in depth (a grazing view). The offset pulls
         * the light map towards the eye by one pixel's worth of the plane's own depth slope plus
         * one unit: enough to win every tie, far too little to reach through anything that
         * stands off the wall by more than a pixel's footprint. */
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -1.0f);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    bl_mesh_draw(light_set);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

static float room_light(int surface, const float p[3], const float n[3], void *spots)
{
    (void)surface;
    return lightmap_irradiance(0.12f, spots, LIGHTMAP_ROOM_SPOTS, p, n);
}

GLuint lightmap_room_texture(int size)
{
    lightmap_spot spots[LIGHTMAP_ROOM_SPOTS];
    lightmap_room_spots(spots);
    float *values = lightmap_bake(size, room_light, spots);
    GLuint texture = values ? bl_texture_array_gray(size, size, LIGHTMAP_SURFACES, values, GL_R8) : 0;
    free(values);
    return texture;
}

void lightmap_texture_filter(GLuint sampler) { glBindSampler(0, sampler); }

GLuint lightmap_use(GLuint program, const float view_projection[16], GLuint lightmaps)
{
    glUseProgram(program);
    bl_uniform_mat4(program, "u_view_projection", view_projection);
    glBindSampler(0, 0);
    bl_uniform_int(program, "u_texture", 0);
    bl_uniform_int(program, "u_lightmap", 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_ARRAY, lightmaps);
    glActiveTexture(GL_TEXTURE0);
    return program;
}
