#include "target.h"

#include <stdio.h>
#include <string.h>

int bl_target_samples_given(GLenum format, int samples)
{
    if (samples <= 1)
        return 1;
    GLuint rb = 0;
    GLint given = 0;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format ? format : GL_RGBA8, 4, 4);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &given);
    glDeleteRenderbuffers(1, &rb);
    while (glGetError() != GL_NO_ERROR)
        ;
    return given > 1 ? given : 1;
}

int bl_target_max_samples(void)
{
    GLint n = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &n);
    return n > 1 ? n : 1;
}

/* The multisampled framebuffer beside fbo: colour and depth-stencil renderbuffers of samples. */
static bool create_multisampled(bl_target *t, char *err, size_t errlen)
{
    /* Natively the colour is a multisampled texture, so the step-through can tell a pixel whose
     * samples differ (bl_target_samples_differ); WebGL 2 has only multisampled renderbuffers. */
    t->ms_color_texture = glTexImage2DMultisample != NULL;
    if (t->ms_color_texture) {
        glGenTextures(1, &t->ms_color);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t->ms_color);
        glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, t->samples, t->format, t->width, t->height, GL_TRUE);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    } else {
        glGenRenderbuffers(1, &t->ms_color);
        glBindRenderbuffer(GL_RENDERBUFFER, t->ms_color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, t->samples, t->format, t->width, t->height);
    }
    glGenRenderbuffers(1, &t->ms_depth_stencil);
    glBindRenderbuffer(GL_RENDERBUFFER, t->ms_depth_stencil);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, t->samples, GL_DEPTH24_STENCIL8, t->width, t->height);
    glGenFramebuffers(1, &t->ms_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t->ms_fbo);
    if (t->ms_color_texture)
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, t->ms_color, 0);
    else
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t->ms_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t->ms_depth_stencil);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    GLenum error = glGetError();
    GLint given = 0; /* a GL may give more samples than asked (llvmpipe: 4 for 2) */
    glBindRenderbuffer(GL_RENDERBUFFER, t->ms_depth_stencil);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &given);
    if (given > 1)
        t->samples = given;
    if (status == GL_FRAMEBUFFER_COMPLETE && error == GL_NO_ERROR)
        return true;
    snprintf(err, errlen, "cannot create a %dx%d render target of %d samples a pixel (%s)", t->width, t->height,
             t->samples, error != GL_NO_ERROR ? bl_gl_error_name(error) : "framebuffer incomplete");
    return false;
}

void bl_target_resolve(const bl_target *t)
{
    if (t->samples <= 1)
        return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t->ms_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t->fbo);
    glBlitFramebuffer(0, 0, t->width, t->height, 0, 0, t->width, t->height,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, t->fbo);
}

bool bl_target_create(bl_target *t, int width, int height, GLenum format, char *err, size_t errlen)
{
    return bl_target_create_multisampled(t, width, height, format, 1, err, errlen);
}

bool bl_target_create_multisampled(bl_target *t, int width, int height, GLenum format, int samples, char *err,
                                   size_t errlen)
{
    *t = (bl_target){.width = width, .height = height, .format = format ? format : GL_RGBA8, .samples = samples};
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
    if (t->samples > 1 && !create_multisampled(t, err, errlen)) {
        bl_target_destroy(t);
        return false;
    }
    char label[96]; /* as apitrace and RenderDoc list it */
    snprintf(label, sizeof label, "target %dx%d %s", width, height,
             t->format == GL_RGBA8     ? "rgba8"
             : t->format == GL_RGBA16F ? "rgba16f"
                                       : "rgba32f");
    bl_gl_label(GL_FRAMEBUFFER, t->fbo, label);
    bl_gl_label(GL_TEXTURE, t->color, label);
    if (t->samples > 1) {
        snprintf(label + strlen(label), sizeof label - strlen(label), ", %d samples", t->samples);
        bl_gl_label(GL_FRAMEBUFFER, t->ms_fbo, label);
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
    if (t->ms_fbo)
        glDeleteFramebuffers(1, &t->ms_fbo);
    if (t->ms_color && t->ms_color_texture)
        glDeleteTextures(1, &t->ms_color);
    else if (t->ms_color)
        glDeleteRenderbuffers(1, &t->ms_color);
    if (t->ms_depth_stencil)
        glDeleteRenderbuffers(1, &t->ms_depth_stencil);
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
