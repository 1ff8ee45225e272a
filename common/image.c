/* Image files. PNG, the format of every frame, step and golden image, is written here with
 * stb_image_write (fast, values as they are: alpha never premultiplied). Everything else (reading,
 * EXR and the other formats, the error metrics) goes through OpenImageIO, whose module is loaded
 * with dlopen the first time it is needed (see image_oiio.cpp for why). */
#include "image.h"

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "files.h"
#include "image_oiio.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

bool bl_image_alloc(bl_image *img, int width, int height, int channels)
{
    img->width = width, img->height = height, img->channels = channels;
    img->pixels = calloc((size_t)width * (size_t)height * (size_t)channels, sizeof(float));
    return img->pixels != NULL;
}

void bl_image_free(bl_image *img)
{
    free(img->pixels);
    *img = (bl_image){0};
}

/* ---- the OpenImageIO module, loaded on first use ---- */

static struct {
    bool tried;
    void *lib;
    char error[600];
#define X(ret, name, params) ret(*name) params;
    BL_OIIO_FUNCTIONS(X)
#undef X
} oiio;

/* The module sits in lib/ beside the executables' bin/ (BL_OIIO_MODULE overrides the path). */
static bool load_oiio(char *err, size_t errlen)
{
    if (!oiio.tried) {
        oiio.tried = true;
        char path[PATH_MAX + 64] = "";
        const char *env = getenv("BL_OIIO_MODULE");
        if (env && *env) {
            snprintf(path, sizeof path, "%s", env);
        } else if (!bl_install_path("lib/libbl_oiio.so", path, sizeof path)) {
            path[0] = '\0';
        }
        oiio.lib = path[0] ? dlopen(path, RTLD_NOW | RTLD_LOCAL) : NULL;
        if (!oiio.lib) {
            const char *why = dlerror();
            snprintf(oiio.error, sizeof oiio.error, "cannot load the OpenImageIO module %.300s: %.200s", path, why ? why : "?");
        } else {
#define X(ret, name, params) *(void **)&oiio.name = dlsym(oiio.lib, #name);
            BL_OIIO_FUNCTIONS(X)
#undef X
            if (!oiio.bl_oiio_read || !oiio.bl_oiio_write || !oiio.bl_oiio_check_output || !oiio.bl_oiio_compare) {
                snprintf(oiio.error, sizeof oiio.error, "%.400s: not the OpenImageIO module", path);
                oiio.lib = NULL;
            }
        }
    }
    if (!oiio.lib)
        snprintf(err, errlen, "%s", oiio.error);
    return oiio.lib != NULL;
}

/* ---- PNG ---- */

static bool is_png(const char *path)
{
    size_t n = strlen(path);
    return n > 4 && strcasecmp(path + n - 4, ".png") == 0;
}

typedef struct png_sink {
    bl_text bytes;
    bool failed; /* out of memory: the write fails rather than leaving a truncated file */
} png_sink;

static void append_bytes(void *context, void *data, int size)
{
    png_sink *sink = context;
    bl_text *t = &sink->bytes;
    if (sink->failed)
        return;
    if (t->length + (size_t)size > t->capacity) {
        size_t cap = 2 * t->capacity + (size_t)size;
        char *d = realloc(t->data, cap);
        if (!d) {
            sink->failed = true;
            return;
        }
        t->data = d, t->capacity = cap;
    }
    memcpy(t->data + t->length, data, (size_t)size);
    t->length += (size_t)size;
}

static bool write_png(const char *path, const bl_image *img, char *err, size_t errlen)
{
    size_t n = (size_t)img->width * img->height * img->channels;
    unsigned char *bytes = malloc(n);
    if (!bytes) {
        snprintf(err, errlen, "%s: out of memory", path);
        return false;
    }
    for (size_t i = 0; i < n; i++) {
        float v = img->pixels[i];
        v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; /* NaN becomes 0 too */
        bytes[i] = (unsigned char)lrintf(v * 255.0f);
    }
    png_sink sink = {0};
    stbi_write_png_compression_level = 6;
    bool ok = stbi_write_png_to_func(append_bytes, &sink, img->width, img->height, img->channels, bytes,
                                     img->width * img->channels) != 0 && !sink.failed && sink.bytes.data;
    free(bytes);
    if (!ok)
        snprintf(err, errlen, "%s: cannot encode PNG (out of memory)", path);
    else
        ok = bl_write_file(path, sink.bytes.data, sink.bytes.length, err, errlen);
    bl_text_free(&sink.bytes);
    return ok;
}

/* ---- the API ---- */

bool bl_image_read(const char *path, bl_image *img, char *err, size_t errlen)
{
    *img = (bl_image){0};
    return load_oiio(err, errlen) && oiio.bl_oiio_read(path, img, err, errlen);
}

bool bl_image_write(const char *path, const bl_image *img, char *err, size_t errlen)
{
    if (is_png(path))
        return write_png(path, img, err, errlen);
    return load_oiio(err, errlen) && oiio.bl_oiio_write(path, img, err, errlen);
}

bool bl_image_write_frames(const char *path, const bl_image *frames, int count, int fps, char *err, size_t errlen)
{
    return load_oiio(err, errlen) && oiio.bl_oiio_write_frames(path, frames, count, fps, err, errlen);
}

bool bl_image_check_output(const char *path, char *err, size_t errlen)
{
    if (!bl_check_output_file(path, err, errlen))
        return false;
    if (is_png(path))
        return true;
    return load_oiio(err, errlen) && oiio.bl_oiio_check_output(path, err, errlen);
}

bool bl_image_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen)
{
    return load_oiio(err, errlen) && oiio.bl_oiio_compare(a, b, m, err, errlen);
}
