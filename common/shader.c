#include "shader.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Rewrites driver logs ("0:12(5): error: ...", "0(12) : error ...") as "file:12: ...". */
static void print_log(const char *file, const char *stage, const char *log)
{
    const char *line = log;
    while (*line) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        int source = 0, lineno = 0, used = 0;
        if ((sscanf(line, "%d:%d(%*d): %n", &source, &lineno, &used) == 2 ||
             sscanf(line, "%d(%d) : %n", &source, &lineno, &used) == 2) && used > 0 && (size_t)used <= len)
            fprintf(stderr, "%s:%d: %s: %.*s\n", file, lineno, stage, (int)(len - (size_t)used), line + used);
        else if (len)
            fprintf(stderr, "%s: %s: %.*s\n", file, stage, (int)len, line);
        line += len + (end ? 1 : 0);
    }
}

static GLuint compile(const char *file, GLenum type, const char *source, const char *defines)
{
    const char *stage = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
    const char *parts[] = {"#version 330 core\n",
                           type == GL_VERTEX_SHADER ? "#define VERTEX_SHADER\n" : "#define FRAGMENT_SHADER\n",
                           defines ? defines : "", "\n#line 1\n", source};
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 5, parts, NULL);
    glCompileShader(shader);
    GLint ok = 0, len = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
        char *log = calloc((size_t)len + 1, 1);
        if (log) {
            glGetShaderInfoLog(shader, len, NULL, log);
            print_log(file, stage, log);
            free(log);
        }
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint bl_program(const char *file, const char *source, const char *defines)
{
    GLuint vs = compile(file, GL_VERTEX_SHADER, source, defines);
    GLuint fs = vs ? compile(file, GL_FRAGMENT_SHADER, source, defines) : 0;
    if (!fs) {
        if (vs)
            glDeleteShader(vs);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    /* Attribute slots shared by every mesh (mesh.h). */
    glBindAttribLocation(program, 0, "a_position");
    glBindAttribLocation(program, 1, "a_normal");
    glBindAttribLocation(program, 2, "a_tangent");
    glBindAttribLocation(program, 3, "a_texcoord");
    glBindAttribLocation(program, 4, "a_color");
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0, len = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
        char *log = calloc((size_t)len + 1, 1);
        if (log) {
            glGetProgramInfoLog(program, len, NULL, log);
            print_log(file, "link", log);
            free(log);
        }
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

void bl_uniform_int(GLuint p, const char *name, int v) { glUniform1i(glGetUniformLocation(p, name), v); }
void bl_uniform_float(GLuint p, const char *name, float v) { glUniform1f(glGetUniformLocation(p, name), v); }
void bl_uniform_vec2(GLuint p, const char *name, const float *v) { glUniform2f(glGetUniformLocation(p, name), v[0], v[1]); }
void bl_uniform_vec3(GLuint p, const char *name, const float *v) { glUniform3fv(glGetUniformLocation(p, name), 1, v); }
void bl_uniform_vec4(GLuint p, const char *name, const float *v) { glUniform4fv(glGetUniformLocation(p, name), 1, v); }
void bl_uniform_mat4(GLuint p, const char *name, const float *m) { glUniformMatrix4fv(glGetUniformLocation(p, name), 1, GL_FALSE, m); }
