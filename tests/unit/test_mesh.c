/* Procedural meshes: tangent frames from texture coordinates, with their degenerate cases. */
#include <cglm/cglm.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "camera.h"
#include "check.h"
#include "mesh.h"

static int compare_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static bool frame_is_sane(const bl_vertex *v)
{
    float lt = glm_vec3_norm((float *)v->tangent), ln = glm_vec3_norm((float *)v->normal);
    return isfinite(lt) && fabsf(lt - 1) < 1e-4f && fabsf(ln - 1) < 1e-4f &&
           fabsf(glm_vec3_dot((float *)v->tangent, (float *)v->normal)) < 1e-4f &&
           (v->tangent[3] == 1 || v->tangent[3] == -1);
}

int main(void)
{
    const float uv[2] = {2, 3};
    bl_mesh_data g = bl_mesh_grid((float[]){0, 0, 0}, (float[]){4, 0, 0}, (float[]){0, 0, -2}, 3, 2, uv);
    CHECK(g.vertex_count == 12 && g.index_count == 36);
    for (int i = 0; i < g.vertex_count; i++) {
        CHECK_NEAR(g.vertices[i].normal[1], 1, 1e-6);  /* (4,0,0) x (0,0,-2) points up */
        CHECK_NEAR(g.vertices[i].tangent[0], 1, 1e-6); /* s grows along x */
        CHECK(g.vertices[i].tangent[3] == 1);
        CHECK(frame_is_sane(&g.vertices[i]));
    }
    /* Degenerate texture coordinates (all equal): an orthonormal fallback, never NaN. */
    for (int i = 0; i < g.vertex_count; i++)
        g.vertices[i].texcoord[0] = g.vertices[i].texcoord[1] = 0.5f;
    bl_mesh_compute_tangents(&g);
    for (int i = 0; i < g.vertex_count; i++)
        CHECK(frame_is_sane(&g.vertices[i]));
    /* Collinear texture coordinates (t constant) */
    for (int i = 0; i < g.vertex_count; i++)
        g.vertices[i].texcoord[0] = g.vertices[i].position[0], g.vertices[i].texcoord[1] = 0;
    bl_mesh_compute_tangents(&g);
    for (int i = 0; i < g.vertex_count; i++)
        CHECK(frame_is_sane(&g.vertices[i]));
    bl_mesh_data_free(&g);

    bl_mesh_data knot = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, 120, 8);
    bool sane = true, outward = true;
    for (int i = 0; i < knot.vertex_count; i++)
        sane = sane && frame_is_sane(&knot.vertices[i]);
    for (int t = 0; t < knot.index_count; t += 3) {
        const bl_vertex *a = &knot.vertices[knot.indices[t]], *b = &knot.vertices[knot.indices[t + 1]],
                        *c = &knot.vertices[knot.indices[t + 2]];
        vec3 e1, e2, n;
        glm_vec3_sub((float *)b->position, (float *)a->position, e1);
        glm_vec3_sub((float *)c->position, (float *)a->position, e2);
        glm_vec3_cross(e1, e2, n);
        outward = outward && glm_vec3_dot(n, (float *)a->normal) > 0;
    }
    CHECK(sane);
    CHECK(outward); /* the tube's triangles face out, like its normals */
    bl_mesh_data_free(&knot);

    /* Every level of the knot is closed: the seam's two rings (s = 0 and s = 8) are one ring, position
     * and normal bit for bit, and their tangents agree; every edge of the index mesh is shared by two
     * triangles once the seam's twin vertices count as one. */
    static const int levels[][2] = {{240, 16}, {160, 12}, {96, 10}, {60, 8}, {8, 3}};
    for (int l = 0; l < 5; l++) {
        int segs = levels[l][0], sides = levels[l][1];
        bl_mesh_data k = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, segs, sides);
        bool same = k.vertex_count == (segs + 1) * (sides + 1);
        for (int j = 0; same && j <= sides; j++) {
            const bl_vertex *a = &k.vertices[j], *b = &k.vertices[segs * (sides + 1) + j];
            same = !memcmp(a->position, b->position, sizeof a->position) &&
                   !memcmp(a->normal, b->normal, sizeof a->normal) &&
                   glm_vec3_dot((float *)a->tangent, (float *)b->tangent) > 0.9999f;
        }
        CHECK(same);
        /* Edges, with the seam ring's index folded onto the first ring's and j = sides onto j = 0:
         * sorted, each must come exactly twice (two triangles), none once (a crack). */
        size_t m = (size_t)k.index_count;
        uint64_t *edge = malloc(m * sizeof *edge);
        CHECK(edge != NULL);
        for (size_t t = 0; edge && t < m; t += 3)
            for (int e = 0; e < 3; e++) {
                uint32_t u = k.indices[t + e], v = k.indices[t + (e + 1) % 3];
                uint64_t a = (u / (uint32_t)(sides + 1)) % (uint32_t)segs * (uint32_t)sides +
                             (u % (uint32_t)(sides + 1)) % (uint32_t)sides;
                uint64_t b = (v / (uint32_t)(sides + 1)) % (uint32_t)segs * (uint32_t)sides +
                             (v % (uint32_t)(sides + 1)) % (uint32_t)sides;
                edge[t + e] = a < b ? a << 32 | b : b << 32 | a;
            }
        if (edge) {
            qsort(edge, m, sizeof *edge, compare_u64);
            bool paired = true;
            for (size_t x = 0; x < m;) {
                size_t y = x;
                while (y < m && edge[y] == edge[x])
                    y++;
                paired = paired && y - x == 2;
                x = y;
            }
            CHECK(paired);
        }
        free(edge);
        bl_mesh_data_free(&k);
    }

    /* Levels sample one frame: the 240-segment knot's ring 3i is the 160-segment knot's ring 2i (the
     * same parameter), and their normals agree to a float's rounding, where a frame transported in
     * each level's own steps came back turned by a few degrees. */
    {
        bl_mesh_data fine = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, 240, 16);
        bl_mesh_data coarse = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, 160, 16);
        float worst = 1;
        for (int i = 0; fine.vertex_count && coarse.vertex_count && i <= 80; i++)
            for (int j = 0; j <= 16; j++) {
                const bl_vertex *a = &fine.vertices[3 * i * 17 + j], *b = &coarse.vertices[2 * i * 17 + j];
                float d = glm_vec3_dot((float *)a->normal, (float *)b->normal);
                worst = d < worst ? d : worst;
            }
        CHECK(worst > 0.99999f);
        /* A positive texture scale keeps the seam's shared tangents (99 and 06 scale s by 12). */
        bl_mesh_scale_texcoords(&coarse, 12, 1);
        bool seam = true;
        for (int j = 0; j <= 16; j++)
            seam = seam && !memcmp(coarse.vertices[j].tangent, coarse.vertices[160 * 17 + j].tangent,
                                   sizeof coarse.vertices[j].tangent);
        CHECK(seam);
        bl_mesh_data_free(&fine);
        bl_mesh_data_free(&coarse);
    }

    /* A level's error: positive, smaller for a finer tessellation, and for many segments the flats'
     * own r (1 - cos(pi / sides)) plus a little. */
    {
        static const int tess[][2] = {{60, 8}, {96, 12}, {160, 16}, {240, 16}, {960, 48}};
        float previous = INFINITY;
        bool falling = true;
        for (int l = 0; l < 5; l++) {
            bl_mesh_data k = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, tess[l][0], tess[l][1]);
            float e = bl_mesh_torus_knot_error(&k, 2, 3, 0.75f, 0.17f, tess[l][0], tess[l][1]);
            bl_mesh_data_free(&k);
            falling = falling && e > 0 && e < previous;
            previous = e;
        }
        CHECK(falling);
        float flats = 0.17f * (1 - cosf(GLM_PIf / 16));
        bl_mesh_data k = bl_mesh_torus_knot(2, 3, 0.75f, 0.17f, 3840, 16);
        float e = bl_mesh_torus_knot_error(&k, 2, 3, 0.75f, 0.17f, 3840, 16);
        CHECK(e >= flats && e < flats * 1.05f);
        CHECK(isinf(bl_mesh_torus_knot_error(&k, 2, 3, 0.75f, 0.17f, 240, 16))); /* not that knot */
        bl_mesh_data_free(&k);
    }

    /* The rule: a smaller scale never gets a finer level; 0 pixels is the finest; the same inputs
     * give the same level; a level is taken exactly when its error in pixels is within the bound. */
    const float errors[] = {0.005f, 0.007f, 0.015f, 0.04f};
    int last = 0;
    for (double scale = 1e4; scale >= 1; scale /= 1.5) {
        int level = bl_lod_pick(errors, 4, scale, 1);
        CHECK(level >= last && level == bl_lod_pick(errors, 4, scale, 1));
        last = level;
    }
    CHECK(last == 3 && bl_lod_pick(errors, 4, 1e4, 1) == 0);
    CHECK(bl_lod_pick(errors, 4, 10, 0) == 0 && bl_lod_pick(errors, 4, 10, -1) == 0);
    CHECK(bl_lod_pick(errors, 4, 1 / 0.015, 1) == 2 && bl_lod_pick(errors, 4, 1 / 0.015 + 1, 1) == 1);
    CHECK(bl_lod_pick(errors, 4, INFINITY, 1) == 0);

    /* The scale the rule reads: a unit box at depth d, through a 60 degree camera on a 400 pixel
     * high viewport, spans 200 / tan(30 deg) / (d - its sphere's radius) pixels a unit at most;
     * farther is smaller, a mirror's copy as far away spans the same, an eye inside is infinite. */
    {
        bl_camera cam;
        bl_camera_init(&cam, (float[]){0, 0, 5}, (float[]){0, 0, 0}, 1.0f);
        cam.fovy_degrees = 60;
        bl_camera_update(&cam);
        bl_hull hull;
        bl_box_hull((float[]){-0.5f, -0.5f, -0.5f}, (float[]){0.5f, 0.5f, 0.5f}, hull);
        const int viewport[4] = {0, 0, 400, 400};
        double near = bl_hull_pixels_per_unit((float *)cam.view_projection, NULL, hull, viewport);
        double expected = 200 / tan(GLM_PI / 6) / (5 - sqrt(0.75));
        CHECK(fabs(near - expected) < 1e-3 * expected);
        const float away[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1}; /* 3 farther */
        CHECK(bl_hull_pixels_per_unit((float *)cam.view_projection, away, hull, viewport) < near);
        const float flip[16] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; /* mirrored in x = 0 */
        CHECK(fabs(bl_hull_pixels_per_unit((float *)cam.view_projection, flip, hull, viewport) - near) < 1e-6 * near);
        bl_camera_init(&cam, (float[]){0, 0, 0.2f}, (float[]){0, 0, 0}, 1.0f);
        CHECK(isinf(bl_hull_pixels_per_unit((float *)cam.view_projection, NULL, hull, viewport)));
    }

    bl_mesh_data box = bl_mesh_box((float[]){-1, 0, -1}, (float[]){1, 1, 1}, BL_BOX_NEG_Y);
    CHECK(box.index_count == 5 * 6);
    for (int i = 0; i < box.vertex_count; i++)
        CHECK(box.vertices[i].normal[1] > -0.5f); /* the bottom face was left out */
    bl_mesh_data_free(&box);
    return check_report();
}
