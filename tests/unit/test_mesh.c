/* Procedural meshes: tangent frames from texture coordinates, with their degenerate cases. */
#include <cglm/cglm.h>
#include <math.h>
#include <stdbool.h>

#include "check.h"
#include "mesh.h"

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

    bl_mesh_data box = bl_mesh_box((float[]){-1, 0, -1}, (float[]){1, 1, 1}, BL_BOX_NEG_Y);
    CHECK(box.index_count == 5 * 6);
    for (int i = 0; i < box.vertex_count; i++)
        CHECK(box.vertices[i].normal[1] > -0.5f); /* the bottom face was left out */
    bl_mesh_data_free(&box);
    return check_report();
}
