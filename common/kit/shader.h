/* Shader programs from one GLSL source holding both stages (#ifdef VERTEX_SHADER / FRAGMENT_SHADER).
 * The loader prepends #version 330 core and keeps the file's own line numbers, so a compile or link
 * log reads "file.glsl:LINE: message". */
#ifndef BL_SHADER_H
#define BL_SHADER_H

#include "gl.h"

/* 0 on failure, after printing the log to stderr. defines: extra "#define ..." lines, or NULL. */
GLuint bl_program(const char *file, const char *source, const char *defines);

/* One program per mode of a source: program[k] built with "#define MODE k", every mode's name as
 * "#define MODE_NAME k" (names[k], so the GLSL reads MODE == MODE_COMBINE, never a number), and
 * then defines (or NULL); a constant mode lets the compiler drop the other modes' work. A family
 * lists its modes once, FAMILY_MODE_LIST(X) with X(NAME) a mode: its enum (ending FAMILY_MODE_COUNT)
 * and its names come from the one list (BL_MODE_NAME), so their count cannot part. One naming rule
 * for every family: FAMILY_MODE_LIST the list, FAMILY_MODE_COUNT the count. False, the ones built
 * so far deleted, when one fails. */
#define BL_MODE_NAME(name) #name,
bool bl_programs_by_mode(GLuint *program, int count, const char *const *names, const char *file, const char *source,
                         const char *defines);
/* The one program of mode, defined as bl_programs_by_mode defines it: for a user of one mode alone. */
GLuint bl_program_of_mode(const char *file, const char *source, const char *const *names, int count, int mode,
                          const char *defines);
void bl_programs_delete(GLuint *program, int count); /* each nonzero one; all set to 0 */

/* Uniform setters by name: the locations were looked up once, when bl_program made the program, and
 * are found here in its table (debug builds warn once of a name its source does not declare). */
void bl_uniform_int(GLuint program, const char *name, int v);
void bl_uniform_float(GLuint program, const char *name, float v);
void bl_uniform_vec2(GLuint program, const char *name, const float *v);
void bl_uniform_vec3(GLuint program, const char *name, const float *v);
void bl_uniform_vec4(GLuint program, const char *name, const float *v);
void bl_uniform_mat4(GLuint program, const char *name, const float *m);

/* One sample's place and footprint in a pixel, for every program: its vertices moved by (x, y) in
 * clip space per unit of w (bl_jitter, which every vertex shader adds to its position last), and,
 * on WebGL 2, its texture reads biased by lod_bias levels (bl_lod_bias, which BL_TEXTURE passes
 * there; natively the textures' own bias does it: bl_texture_set_frame_lod_bias). -log2 N reads a
 * texture at a pixel's 1/N, the footprint of one of N x N samples. (0, 0, 0) leaves every frame as
 * it was. */
void bl_shader_set_footprint(float x, float y, float lod_bias);

#endif
