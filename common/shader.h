/* Shader programs from one GLSL source holding both stages (#ifdef VERTEX_SHADER / FRAGMENT_SHADER).
 * The loader prepends #version 330 core and keeps the file's own line numbers, so a compile or link
 * log reads "file.glsl:LINE: message". */
#ifndef BL_SHADER_H
#define BL_SHADER_H

#include "gl.h"

/* 0 on failure, after printing the log to stderr. defines: extra "#define ..." lines, or NULL. */
GLuint bl_program(const char *file, const char *source, const char *defines);

/* Uniform setters by name (locations are looked up each call: cheap, and the samples stay short). */
void bl_uniform_int(GLuint program, const char *name, int v);
void bl_uniform_float(GLuint program, const char *name, float v);
void bl_uniform_vec2(GLuint program, const char *name, const float *v);
void bl_uniform_vec3(GLuint program, const char *name, const float *v);
void bl_uniform_vec4(GLuint program, const char *name, const float *v);
void bl_uniform_mat4(GLuint program, const char *name, const float *m);

#endif
