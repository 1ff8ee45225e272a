#include "dvr.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shader.h"
#include "dvr_shaders.h"

void dvr_viewport(float factor, int width, int height, int *out_width, int *out_height)
{
    if (!(factor > 0))
        factor = 0;
    if (factor > 1)
        factor = 1;
    int w = (int)lroundf(factor * (float)width), h = (int)lroundf(factor * (float)height);
    *out_width = w < 1 ? 1 : w;
    *out_height = h < 1 ? 1 : h;
}

void dvr_source_pixel(int w, int h, int out_width, int out_height, int x, int y, int *source_x, int *source_y)
{
    /* The scaling maps the region's [0, w] onto the output's [0, out_width]: the output pixel's
     * centre lands at (x + 0.5) w / out_width, in the texel whose floor that is (GL's rows count
     * from the bottom, the history's from the top). */
    int gy = out_height - 1 - y;
    int sx = (int)floor((x + 0.5) * w / out_width), sgy = (int)floor((gy + 0.5) * h / out_height);
    *source_x = sx < 0 ? 0 : sx >= w ? w - 1 : sx;
    sgy = sgy < 0 ? 0 : sgy >= h ? h - 1 : sgy;
    *source_y = out_height - 1 - sgy;
}

bool dvr_controller_init(dvr_controller *c, float target_ms, float minimum, char *err, size_t errlen)
{
    if (!(target_ms > 0) || !isfinite(target_ms)) {
        snprintf(err, errlen, "the target frame time must be a positive number of milliseconds");
        return false;
    }
    if (!(minimum > 0 && minimum <= 1)) {
        snprintf(err, errlen, "the minimum factor must be in (0, 1]");
        return false;
    }
    *c = (dvr_controller){.target_ms = target_ms,
                          .minimum = minimum,
                          .low = 0.85f,
                          .high = 1.0f,
                          .max_change = 0.1f,
                          .quantum = 1.0f / 64,
                          .smoothing = 0.3f,
                          .load = 1,
                          .factor = 1};
    return true;
}

float dvr_controller_update(dvr_controller *c, float frame_ms)
{
    if (!(frame_ms >= 0) || !isfinite(frame_ms))
        return c->factor; /* no measurement: no change */
    float load = frame_ms / c->target_ms;
    c->load = c->smoothing * c->load + (1 - c->smoothing) * load;
    if (c->load >= c->low && c->load <= c->high)
        return c->factor; /* inside the band: hold, so it does not hunt */
    float want = c->factor / sqrtf(fmaxf(c->load, 1e-3f)), q = c->quantum;
    /* Quantised down (towards the safe side), and within the per-frame limit on the grid. */
    float lo = q * ceilf((c->factor - c->max_change) / q - 1e-4f),
          hi = q * floorf((c->factor + c->max_change) / q + 1e-4f);
    want = fminf(fmaxf(q * floorf(want / q + 1e-4f), lo), hi);
    if (c->load < c->low && want <= c->factor)
        want = c->factor + q; /* always at least one step back up */
    c->factor = fminf(fmaxf(want, c->minimum), 1.0f);
    return c->factor;
}

bool dvr_init(dvr *d)
{
    memset(d, 0, sizeof *d);
    static const char *const names[] = {DVR_MODE_LIST(BL_MODE_NAME)};
    if (!bl_programs_by_mode(d->program, DVR_MODE_COUNT, names, "07_dvr/dvr.glsl", shader_dvr, NULL))
        return false;
    glGenVertexArrays(1, &d->vao);
    glGenBuffers(1, &d->vbo);
    glBindVertexArray(d->vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), NULL);
    glBindVertexArray(0);
    glGenFramebuffers(1, &d->copy_fbo);
    glGenTextures(1, &d->copy_texture);
    return true;
}

void dvr_cleanup(dvr *d)
{
    bl_programs_delete(d->program, DVR_MODE_COUNT);
    glDeleteTextures(1, &d->white);
    glDeleteVertexArrays(1, &d->vao);
    glDeleteBuffers(1, &d->vbo);
    glDeleteFramebuffers(1, &d->copy_fbo);
    glDeleteTextures(1, &d->copy_texture);
    memset(d, 0, sizeof *d);
}

/* Draws count 2D vertices given in normalised device coordinates. */
static void draw_ndc(dvr *d, const float *xy, int count, GLenum primitive)
{
    glBindVertexArray(d->vao);
    glBindBuffer(GL_ARRAY_BUFFER, d->vbo);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(count * 2 * sizeof(float)), xy, GL_STREAM_DRAW);
    glDrawArrays(primitive, 0, count);
    glBindVertexArray(0);
}

static const float full_screen[] = {-1, -1, 3, -1, -1, 3}; /* one triangle covers the viewport */

void dvr_upscale(dvr *d, GLuint source_fbo, GLuint target_fbo, int w, int h, int out_width, int out_height,
                 dvr_filter filter)
{
    if (w == out_width && h == out_height)
        return; /* F = 1: the frame was rendered where it is shown */
    /* The region is copied into a texture of exactly its size, so that nothing beyond its edge
     * can be filtered in: the texture's wrap mode, GL_CLAMP_TO_EDGE, gives a filter that reaches
     * past the edge the edge's own texel. */
    if (d->copy_width != w || d->copy_height != h) {
        glBindTexture(GL_TEXTURE_2D, d->copy_texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindFramebuffer(GL_FRAMEBUFFER, d->copy_fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, d->copy_texture, 0);
        d->copy_width = w, d->copy_height = h;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d->copy_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (filter == DVR_BILINEAR) {
        /* The scaling blit: what the video hardware did, and the cheapest full-output pass here. */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, d->copy_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_fbo);
        glBlitFramebuffer(0, 0, w, h, 0, 0, out_width, out_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        glBindFramebuffer(GL_FRAMEBUFFER, target_fbo);
        return;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target_fbo);
    glViewport(0, 0, out_width, out_height);
    glDisable(GL_DEPTH_TEST);
    GLuint p = d->program[DVR_MODE_BICUBIC];
    glUseProgram(p);
    bl_uniform_int(p, "u_source", 0);
    bl_uniform_vec2(p, "u_region", (float[]){(float)w, (float)h});
    bl_uniform_vec2(p, "u_output", (float[]){(float)out_width, (float)out_height});
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, d->copy_texture);
    draw_ndc(d, full_screen, 3, GL_TRIANGLES);
    glEnable(GL_DEPTH_TEST);
}

void dvr_draw_cursor(dvr *d, int vw, int vh, float x, float y, float scale)
{
    /* The arrow in pixels, tip at the origin, y down: a head and a tail. */
    static const float arrow[] = {0, 0, 0, 17, 12, 12, 4, 13, 7, 20, 9, 19, 4, 13, 9, 19, 6, 12};
    float xy[18];
    GLuint p = d->program[DVR_MODE_FLAT];
    glUseProgram(p);
    glDisable(GL_DEPTH_TEST);
    for (int pass = 0; pass < 2; pass++) { /* a black outline, then the white arrow */
        float grow = pass == 0 ? 1.25f : 1.0f, nudge = pass == 0 ? -1.0f * scale : 0;
        for (int i = 0; i < 9; i++) {
            float px = x + nudge + grow * scale * arrow[2 * i], py = y + nudge + grow * scale * arrow[2 * i + 1];
            xy[2 * i] = 2 * px / (float)vw - 1;
            xy[2 * i + 1] = 1 - 2 * py / (float)vh;
        }
        bl_uniform_vec4(p, "u_colour", pass == 0 ? (float[]){0, 0, 0, 1} : (float[]){1, 1, 1, 1});
        draw_ndc(d, xy, 9, GL_TRIANGLES);
    }
    glEnable(GL_DEPTH_TEST);
}

void dvr_draw_load(dvr *d, int n)
{
    /* Each pass reads a (white) texture eight times a pixel and multiplies the result in: the fill
     * work of a small post-process filter, and the image stays exactly as it was. */
    if (!d->white) {
        static const unsigned char white[4 * 16 * 16] = {[0 ... 4 * 16 * 16 - 1] = 255};
        glGenTextures(1, &d->white);
        glBindTexture(GL_TEXTURE_2D, d->white);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    GLuint p = d->program[DVR_MODE_LOAD];
    glUseProgram(p);
    bl_uniform_int(p, "u_source", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, d->white);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    for (int i = 0; i < n; i++)
        draw_ndc(d, full_screen, 3, GL_TRIANGLES);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}
