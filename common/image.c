/* Image files. PNG, the format of every frame, step and golden image, is written here with
 * stb_image_write (fast, values as they are: alpha never premultiplied). Everything else (reading,
 * EXR and the other formats, the error metrics) goes through OpenImageIO, whose module is loaded
 * with dlopen the first time it is needed (see image_oiio.cpp for why). */
#include "image.h"

#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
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

/* ---- what a file holds, before any decoder sees it ---- */

/* The formats read are PNG, EXR and JPEG, told by their signatures, never by the name. Each header
 * is checked here first, for a size no frame exceeds and (EXR) attributes that fit in the file: a
 * decoder handed a header that claims gigabytes allocates and clears them, and hangs or dies
 * (the image fuzz target found such a hang in OpenEXR and in the GIF reader within a minute; the
 * decoders of other formats were dropped rather than vouched for). */
static uint32_t be32(const unsigned char *b) { return (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3]; }
static uint32_t le32(const unsigned char *b) { return (uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 | (uint32_t)b[1] << 8 | b[0]; }

static bool side_ok(int64_t w, int64_t h, char *why, size_t whylen)
{
    if (w >= 1 && h >= 1 && w <= BL_IMAGE_SIDE_MAX && h <= BL_IMAGE_SIDE_MAX)
        return true;
    snprintf(why, whylen, "unsupported image size %lldx%lld (at most %d a side)", (long long)w, (long long)h,
             BL_IMAGE_SIDE_MAX);
    return false;
}

/* EXR: a single-part scanline or tiled image; walks the header's attributes (name, type, size,
 * value) to the empty name that ends it, each inside the file, and takes dataWindow's size. */
static bool exr_header_ok(const unsigned char *b, size_t n, uint64_t file_size, char *why, size_t whylen)
{
    unsigned flags = b[5];
    if (b[4] != 2 || (flags & (0x08 | 0x10))) {
        snprintf(why, whylen, "a deep or multi-part EXR (only single-part images are read)");
        return false;
    }
    size_t at = 8;
    int64_t w = -1, h = -1;
    for (;;) {
        const unsigned char *name = b + at, *end = memchr(name, '\0', n > at ? (n - at < 256 ? n - at : 256) : 0);
        if (!end)
            break;
        if (end == name) /* the empty name: the end of the header */
            return w >= 0 ? side_ok(w, h, why, whylen) : (snprintf(why, whylen, "an EXR header without dataWindow"), false);
        size_t type_at = (size_t)(end - b) + 1;
        const unsigned char *tend = type_at < n ? memchr(b + type_at, '\0', n - type_at < 256 ? n - type_at : 256) : NULL;
        if (!tend || (size_t)(tend - b) + 5 > n)
            break;
        size_t size_at = (size_t)(tend - b) + 1;
        uint32_t size = le32(b + size_at);
        size_t value_at = size_at + 4;
        if ((uint64_t)value_at > file_size || size > file_size - value_at) {
            char shown[41]; /* the name as far as it is printable: the message stays one line */
            size_t k = 0;
            for (; k < sizeof shown - 1 && name[k] >= 0x20 && name[k] < 0x7f; k++)
                shown[k] = (char)name[k];
            shown[k] = '\0';
            snprintf(why, whylen, "a corrupt EXR header (attribute '%s' is longer than the file)", shown);
            return false;
        }
        if (!strcmp((const char *)name, "dataWindow") && size == 16 && value_at + 16 <= n) {
            int64_t box[4];
            for (int k = 0; k < 4; k++)
                box[k] = (int32_t)le32(b + value_at + 4 * k);
            w = box[2] - box[0] + 1, h = box[3] - box[1] + 1;
        }
        if (size > n - value_at)
            break;
        at = value_at + size;
    }
    snprintf(why, whylen, "a truncated or corrupt EXR header");
    return false;
}

/* JPEG: the segments up to the first start of frame (SOF0..SOF15 but DHT, JPG and DAC), whose
 * height and width follow its length and precision. */
static bool jpeg_header_ok(const unsigned char *b, size_t n, char *why, size_t whylen)
{
    size_t at = 2;
    while (at + 4 <= n && b[at] == 0xff) {
        unsigned marker = b[at + 1];
        if (marker == 0xff || marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker == 0x01) {
            at += marker == 0xff ? 1 : 2; /* fill bytes and markers that carry no length */
            continue;
        }
        size_t length = (size_t)b[at + 2] << 8 | b[at + 3];
        if (length < 2)
            break;
        if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc) {
            if (at + 9 > n)
                break;
            return side_ok((int64_t)b[at + 7] << 8 | b[at + 8], (int64_t)b[at + 5] << 8 | b[at + 6], why, whylen);
        }
        if (marker == 0xda || marker == 0xd9)
            break; /* scan data or the end before any frame header */
        at += 2 + length;
    }
    snprintf(why, whylen, "a truncated or corrupt JPEG header");
    return false;
}

/* PNG: every chunk inside the file, up to IEND. A PNG cut short makes libpng fail inside
 * OpenImageIO's read callback, which leaks its error message (libpng's longjmp skips a std::string's
 * destructor): a truncated file is refused here instead. */
static bool png_chunks_ok(FILE *f, uint64_t file_size)
{
    uint64_t at = 8;
    unsigned char chunk[8];
    while (at + 12 <= file_size && fseek(f, (long)at, SEEK_SET) == 0 && fread(chunk, 1, 8, f) == 8) {
        uint32_t length = be32(chunk);
        if (length > 0x7fffffffu || at + 12 + length > file_size)
            return false;
        if (!memcmp(chunk + 4, "IEND", 4))
            return true;
        at += 12 + (uint64_t)length;
    }
    return false;
}

/* The decoder's name for OpenImageIO, or NULL with the reason in why. */
static const char *image_format(FILE *f, const unsigned char *b, size_t n, uint64_t file_size, char *why, size_t whylen)
{
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
    if (n >= 8 && !memcmp(b, png, 8)) {
        /* IHDR comes first, its width and height right after the chunk's length and type. */
        if (n < 24 || memcmp(b + 12, "IHDR", 4) || !png_chunks_ok(f, file_size)) {
            snprintf(why, whylen, "a truncated or corrupt PNG file");
            return NULL;
        }
        return side_ok(be32(b + 16), be32(b + 20), why, whylen) ? "png" : NULL;
    }
    if (n >= 8 && !memcmp(b, exr, 4))
        return exr_header_ok(b, n, file_size, why, whylen) ? "openexr" : NULL;
    if (n >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff)
        return jpeg_header_ok(b, n, why, whylen) ? "jpeg" : NULL;
    snprintf(why, whylen, "not a PNG, EXR or JPEG image");
    return NULL;
}

/* ---- the API ---- */

bool bl_image_read(const char *path, bl_image *img, char *err, size_t errlen)
{
    enum { HEADER_MAX = 1 << 20 }; /* what is looked at before decoding: any header fits */
    *img = (bl_image){0};
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: not a regular file", path);
        return false;
    }
    FILE *f = fopen(path, "rb");
    unsigned char *head = malloc(HEADER_MAX);
    if (!f || !head) {
        snprintf(err, errlen, "%s: %s", path, f ? "out of memory" : strerror(errno));
        if (f)
            fclose(f);
        free(head);
        return false;
    }
    size_t n = fread(head, 1, HEADER_MAX, f);
    char why[256];
    const char *format = image_format(f, head, n, (uint64_t)st.st_size, why, sizeof why);
    fclose(f);
    free(head);
    if (!format) {
        snprintf(err, errlen, "%s: %s", path, why);
        return false;
    }
    return load_oiio(err, errlen) && oiio.bl_oiio_read(path, format, img, err, errlen);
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
