/* Images as a run's outputs: a still in its format (PNG here, the rest through the kit's
 * OpenImageIO), an animation frame by frame (GIF, WebP: the animation module), each written whole
 * through files.c and read back or checked before the run says it wrote it; and the checks made
 * before anything is rendered. */
#include "image_out.h"

#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "animation.h"
#include "files.h"
#include "module.h"
#include "run_limits.h"

BL_MODULE(anim, BL_ANIM_FUNCTIONS, "lib/libbl_anim.so", NULL, "animation");
static bool load_anim(char *err, size_t errlen) { return bl_module_load(&anim_module, err, errlen); }

static bool is_png(const char *path)
{
    size_t n = strlen(path);
    return n > 4 && strcasecmp(path + n - 4, ".png") == 0;
}

static uint32_t le32(const unsigned char *b)
{
    return (uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 | (uint32_t)b[1] << 8 | b[0];
}

static void refuse_unchecked_writer(const char *path, char *err, size_t errlen)
{
    snprintf(err, errlen,
             "%s: this format's writer cannot report a failed write: use .png, .exr, .tif, .jpg, .bmp, "
             ".tga, .webp, ...",
             path);
}

bool bl_image_write(const char *path, const bl_image *img, char *err, size_t errlen)
{
    if (is_png(path)) {
        bl_text png = {0};
        bool ok = bl_image_png(img, &png);
        if (!ok)
            snprintf(err, errlen, "%s: cannot encode PNG (out of memory)", path);
        ok = ok && bl_file_write(path, png.data, png.length, err, errlen);
        bl_text_free(&png);
        return ok;
    }
    bl_image_format format;
    if (!bl_image_output_format(path, img->width, img->height, &format, err, errlen))
        return false;
    if (format.through_fd) { /* the module writes into our temporary file, each write checked */
        bl_file o;
        if (!bl_file_open(&o, path, err, errlen))
            return false;
        if (!bl_image_encode(path, fileno(o.file), img, err, errlen)) {
            bl_file_abandon(&o);
            return false;
        }
        return bl_file_commit(&o, err, errlen);
    }
    refuse_unchecked_writer(path, err, errlen);
    return false;
}

bool bl_image_is_animation(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    return n > 4 && (!strcasecmp(path + n - 4, ".gif") || (n > 5 && !strcasecmp(path + n - 5, ".webp")));
}

static bl_anim_format animation_format(const char *path)
{
    size_t n = strlen(path);
    return n > 5 && !strcasecmp(path + n - 5, ".webp") ? BL_ANIM_WEBP : BL_ANIM_GIF;
}

struct bl_animation {
    bl_file file;
    bl_anim *encoder;
};

bl_animation *bl_animation_begin(const char *path, int width, int height, int fps, char *err, size_t errlen)
{
    bl_animation *a = calloc(1, sizeof *a);
    if (!a) {
        snprintf(err, errlen, "%s: out of memory", path);
        return NULL;
    }
    if (!load_anim(err, errlen) || !bl_file_open(&a->file, path, err, errlen)) {
        free(a);
        return NULL;
    }
    if (!(a->encoder = anim.bl_anim_begin(path, fileno(a->file.file), animation_format(path), width, height, fps, err,
                                          errlen))) {
        bl_file_abandon(&a->file);
        free(a);
        return NULL;
    }
    return a;
}

bool bl_animation_add(bl_animation *a, const bl_image *frame, char *err, size_t errlen)
{
    return anim.bl_anim_add(a->encoder, frame, err, errlen);
}

/* An animation as its format frames it: a GIF from its signature to its trailer byte, a WebP a RIFF
 * file whose size field is the file's. The encoders' writes were checked already; this checks the
 * file is whole, as the writer said, before the run says it wrote it. */
static bool animation_whole(const bl_animation *a, char *err, size_t errlen)
{
    int fd = fileno(a->file.file);
    struct stat st;
    unsigned char head[12] = {0}, last = 0;
    bool ok = fflush(a->file.file) == 0 && fstat(fd, &st) == 0 && st.st_size >= 14 &&
              pread(fd, head, sizeof head, 0) == (ssize_t)sizeof head && pread(fd, &last, 1, st.st_size - 1) == 1;
    if (ok && animation_format(a->file.path) == BL_ANIM_GIF)
        ok = !memcmp(head, "GIF89a", 6) && last == 0x3b;
    else if (ok)
        ok = !memcmp(head, "RIFF", 4) && !memcmp(head + 8, "WEBP", 4) && (off_t)le32(head + 4) + 8 == st.st_size;
    if (!ok)
        snprintf(err, errlen, "%s: cannot write: the animation's file is not whole (%lld bytes)", a->file.path,
                 (long long)st.st_size);
    return ok;
}

bool bl_animation_end(bl_animation *a, bool keep, char *err, size_t errlen)
{
    if (!a)
        return false;
    bool ok = anim.bl_anim_end(a->encoder, keep, err, errlen) && keep && animation_whole(a, err, errlen);
    ok = ok ? bl_file_commit(&a->file, err, errlen) : (bl_file_abandon(&a->file), false);
    free(a);
    return ok;
}

/* WebP's encoder holds every frame's compressed form until the end: about 0.11 bytes a pixel
 * measured (100 KB a 1280x720 frame), 0.25 allowed for, within this budget. */
#define WEBP_BYTES_PER_PIXEL 0.25
#define WEBP_BUDGET (1024.0 * 1024 * 1024)

int bl_image_check_output(const char *path, int width, int height, int frames, char *err, size_t errlen)
{
    int status = bl_file_check_output(path, err, errlen);
    if (status)
        return status;
    if (is_png(path))
        return 0;
    if (bl_image_is_animation(path)) {
        bool webp = animation_format(path) == BL_ANIM_WEBP;
        int side = webp ? 16383 : 65535; /* WebP's and GIF's largest sides */
        double pixels = (double)width * height;
        if (width > side || height > side) {
            snprintf(err, errlen, "%s: %s animations are at most %d pixels a side, the frame is %dx%d", path,
                     webp ? "WebP" : "GIF", side, width, height);
            return 2;
        }
        if (webp && frames <= 0) {
            snprintf(err, errlen, "%s: a WebP animation is held in memory until its end: give --frames N", path);
            return 2;
        }
        if (webp && frames * pixels * WEBP_BYTES_PER_PIXEL > WEBP_BUDGET) {
            snprintf(err, errlen,
                     "%s: %d frames of %dx%d would hold some %.1f GiB until the WebP is written, more than "
                     "the %.0f GiB allowed: fewer --frames, a smaller --size, or a GIF (written as it goes)",
                     path, frames, width, height, frames * pixels * WEBP_BYTES_PER_PIXEL / WEBP_BUDGET,
                     WEBP_BUDGET / (1 << 30));
            return 2;
        }
        if (!load_anim(err, errlen))
            return 1;
        double limit = webp ? INFINITY : anim.bl_anim_gif_pixel_limit();
        if (pixels > limit) {
            snprintf(err, errlen,
                     "%s: a GIF frame of %dx%d is more than ImageMagick's memory limit quantises (%.0f "
                     "megapixels, %.0fx%.0f): a smaller --size, or --out x.webp",
                     path, width, height, limit / 1e6, floor(sqrt(limit)), floor(sqrt(limit)));
            return 2;
        }
        return 0;
    }
    bl_image_format format;
    if (!bl_image_formats_available(err, errlen)) {
#ifdef __EMSCRIPTEN__
        return 2; /* a page writes PNG alone: the request's fault */
#else
        return 1; /* the install's fault: a run-time failure */
#endif
    }
    if (!bl_image_output_format(path, width, height, &format, err, errlen)) {
        /* The machine's limit (exit 1, the limit named) or the request's fault (exit 2). */
        char limit[128];
        if (format.machine_limit && (bl_limit_file_size(limit, sizeof limit) || bl_limit_memory(limit, sizeof limit) ||
                                     snprintf(limit, sizeof limit, "the disk is full or memory short") > 0))
            snprintf(err + strlen(err), errlen - strlen(err), " (%s)", limit);
        return format.machine_limit ? 1 : 2;
    }
    /* Formats whose writers open their own file may fail silently (a full disk leaves holes that
     * even read back): refused before anything is rendered. */
    if (!format.through_fd) {
        refuse_unchecked_writer(path, err, errlen);
        return 2;
    }
    return 0;
}
