#include "target.h"

#include <stdio.h>
#include <string.h>

bool bl_target_create(bl_target *t, int width, int height, GLenum format, char *err, size_t errlen)
{
    *t = (bl_target){.width = width, .height = height, .format = format ? format : GL_RGBA8};
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size) {
        snprintf(err, errlen, "%dx%d is larger than this GL's largest target (%d)", width, height, max_size);
        return false;
    }
    glGenTextures(1, &t->color);
    glBindTexture(GL_TEXTURE_2D, t->color);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)t->format, width, height, 0, GL_RGBA,
                 t->format == GL_RGBA8 ? GL_UNSIGNED_BYTE : GL_FLOAT, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenRenderbuffers(1, &t->depth_stencil);
    glBindRenderbuffer(GL_RENDERBUFFER, t->depth_stencil);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glGenFramebuffers(1, &t->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t->color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t->depth_stencil);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    GLenum error = glGetError();
    if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
        snprintf(err, errlen, "cannot create a %dx%d render target (%s)", width, height,
                 error != GL_NO_ERROR ? bl_gl_error_name(error) : "framebuffer incomplete");
        bl_target_destroy(t);
        return false;
    }
    return true;
}

void bl_target_destroy(bl_target *t)
{
    if (t->fbo)
        glDeleteFramebuffers(1, &t->fbo);
    if (t->color)
        glDeleteTextures(1, &t->color);
    if (t->depth_stencil)
        glDeleteRenderbuffers(1, &t->depth_stencil);
    *t = (bl_target){0};
}

bool bl_target_read(const bl_target *t, bl_image *out)
{
    if (!bl_image_alloc(out, t->width, t->height, 4))
        return false;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t->fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    size_t row = (size_t)t->width * 4;
    /* GL's rows run bottom to top; images top to bottom. 8-bit targets are read as bytes so the
     * values are exact (k/255), float targets as float. */
    if (t->format == GL_RGBA8) {
        unsigned char *bytes = (unsigned char *)out->pixels; /* reuse: bytes fit in the float buffer */
        glReadPixels(0, 0, t->width, t->height, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
        for (size_t i = row * (size_t)t->height; i-- > 0;)
            out->pixels[i] = (float)bytes[i] / 255.0f; /* backwards: never overwrites unread bytes */
    } else {
        glReadPixels(0, 0, t->width, t->height, GL_RGBA, GL_FLOAT, out->pixels);
    }
    for (int y = 0; y < t->height / 2; y++) {
        float *a = out->pixels + row * (size_t)y, *b = out->pixels + row * (size_t)(t->height - 1 - y);
        for (size_t i = 0; i < row; i++) {
            float tmp = a[i];
            a[i] = b[i], b[i] = tmp;
        }
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return true;
}
