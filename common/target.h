/* The offscreen render target every frame goes through: a colour texture (RGBA8 or float) and a
 * depth-stencil buffer of the requested size, so all backends produce the same pixels. */
#ifndef BL_TARGET_H
#define BL_TARGET_H

#include <stdbool.h>
#include <stddef.h>
#include "gl.h"
#include "image.h"

typedef struct bl_target {
    GLuint fbo, color, depth_stencil;
    int width, height;
    GLenum format; /* GL_RGBA8, GL_RGBA16F or GL_RGBA32F */
} bl_target;

bool bl_target_create(bl_target *t, int width, int height, GLenum format, char *err, size_t errlen);
void bl_target_destroy(bl_target *t);
/* RGBA float, rows top to bottom. */
bool bl_target_read(const bl_target *t, bl_image *out);
static inline bool bl_target_is_float(const bl_target *t) { return t->format != GL_RGBA8; }

#endif
