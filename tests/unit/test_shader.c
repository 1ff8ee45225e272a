/* The uniform table (shader.c): a program's uniforms are looked up once, when bl_program makes it;
 * each setter then reaches the right location by name, an array's elements included, for every
 * program at once and after a program id is given again. Needs a headless context (osmesa or egl);
 * without one it is skipped (exit 77). */
#include <stdio.h>
#include <string.h>

#include "backend.h"
#include "check.h"
#include "shader.h"

static const char source[] =
    "uniform float u_scale;\n"
    "uniform vec3 u_colour;\n"
    "uniform float u_weights[3];\n"
    "uniform mat4 u_view_projection;\n"
    "#ifdef VERTEX_SHADER\n"
    "in vec3 a_position;\n"
    "void main() { gl_Position = BL_JITTERED(u_view_projection * vec4(a_position * u_scale, 1.0)); }\n"
    "#else\n"
    "out vec4 frag_color;\n"
    "void main() { frag_color = vec4(u_colour * (u_weights[0] + u_weights[1] + u_weights[2]), 1.0); }\n"
    "#endif\n";

static float read_uniform(GLuint program, const char *name, int component)
{
    float v[16] = {0};
    glGetUniformfv(program, glGetUniformLocation(program, name), v);
    return v[component];
}

static void check_program(GLuint p, float k)
{
    glUseProgram(p);
    bl_uniform_float(p, "u_scale", 2 * k);
    bl_uniform_vec3(p, "u_colour", (float[]){k, 3 * k, 5 * k});
    bl_uniform_float(p, "u_weights[0]", 7 * k);
    bl_uniform_float(p, "u_weights[2]", 11 * k);
    float m[16] = {0};
    m[5] = 13 * k;
    bl_uniform_mat4(p, "u_view_projection", m);
    CHECK(read_uniform(p, "u_scale", 0) == 2 * k);
    CHECK(read_uniform(p, "u_colour", 1) == 3 * k);
    CHECK(read_uniform(p, "u_weights[0]", 0) == 7 * k);
    CHECK(read_uniform(p, "u_weights[1]", 0) == 0);
    CHECK(read_uniform(p, "u_weights[2]", 0) == 11 * k);
    CHECK(read_uniform(p, "u_view_projection", 5) == 13 * k);
}

int main(void)
{
    const bl_backend *backends[] = {&bl_backend_osmesa, &bl_backend_egl}, *b = NULL;
    char err[512];
    for (int i = 0; i < 2 && !b; i++)
        if (backends[i]->open(16, 16, "test_shader", err, sizeof err)) {
            if (bl_gl_load(backends[i]->getproc, err, sizeof err))
                b = backends[i];
            else
                backends[i]->close();
        }
    if (!b) {
        printf("skipped: no headless context (%s)\n", err);
        return 77;
    }
    GLuint a = bl_program("test_a.glsl", source, NULL), c = bl_program("test_c.glsl", source, "#define UNUSED 1\n");
    CHECK(a && c);
    if (a && c) {
        check_program(a, 1);
        check_program(c, 2); /* the other program's table, not the last one's */
        check_program(a, 3);
        glDeleteProgram(a); /* an id given again gets a new table */
        GLuint again = bl_program("test_again.glsl", source, NULL);
        check_program(again, 4);
        glDeleteProgram(again);
        glDeleteProgram(c);
    }
    b->close();
    return check_report();
}
