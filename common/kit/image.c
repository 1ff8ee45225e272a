/* Images: pixels in memory, read from PNG, EXR or JPEG, encoded, compared. PNG, the format of every
 * frame, step and golden image, is encoded here with stb_image_write and read with stb_image (fast,
 * values as they are: alpha never premultiplied), so a sample that reads PNG slices starts without
 * OpenImageIO. Everything else (EXR, JPEG and the other formats, the error metrics) goes through
 * OpenImageIO, whose module is loaded with dlopen the first time it is needed (see image_oiio.cpp
 * for why). Writing a file whole, as an output of a run, is the harness's (image_out.c). */
#define _XOPEN_SOURCE 700 /* realpath */
#include "image.h"

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "image_oiio.h"
#include "module.h"
#include "text.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
/* PNG only, from memory, with no float conversion of its own (stb_image's applies a gamma). */
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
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

/* ---- the modules, each loaded on first use ---- */

BL_MODULE(oiio, BL_OIIO_FUNCTIONS, "lib/libbl_oiio.so", "BL_OIIO_MODULE", "OpenImageIO");
static bool load_oiio(char *err, size_t errlen) { return bl_module_load(&oiio_module, err, errlen); }

/* ---- PNG ---- */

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

bool bl_image_png(const bl_image *img, bl_text *out)
{
    size_t n = (size_t)img->width * img->height * img->channels;
    unsigned char *bytes = malloc(n);
    if (!bytes)
        return false;
    for (size_t i = 0; i < n; i++) {
        float v = img->pixels[i];
        v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; /* NaN becomes 0 too */
        bytes[i] = (unsigned char)lrintf(v * 255.0f);
    }
    png_sink sink = {0};
    stbi_write_png_compression_level = 6;
    bool ok = stbi_write_png_to_func(append_bytes, &sink, img->width, img->height, img->channels, bytes,
                                     img->width * img->channels) != 0 &&
              !sink.failed && sink.bytes.data;
    free(bytes);
    if (ok)
        *out = sink.bytes;
    else
        bl_text_free(&sink.bytes);
    return ok;
}

/* ---- what a file holds, before any decoder sees it ---- */

/* The formats read are PNG, EXR and JPEG, told by their signatures, never by the name. Each header
 * is checked here first, for a size no frame exceeds and (EXR) attributes that fit in the file: a
 * decoder handed a header that claims gigabytes allocates and clears them, and hangs or dies
 * (the image fuzz target found such a hang in OpenEXR and in the GIF reader within a minute; the
 * decoders of other formats were dropped rather than vouched for). The bytes checked are the bytes
 * decoded: the file is read once, into memory. */
enum {
    EXR_HEADER_MAX = 64 << 20, /* bytes of attributes: far more than any real header */
    JPEG_SCANS_MAX = 64,       /* a progressive JPEG has ten or so; each scan is a pass over the image */
};
#define FILE_MAX ((size_t)3 << 29) /* 1.5 GiB: the largest float EXR a side of BL_IMAGE_SIDE_MAX makes */

static uint32_t be32(const unsigned char *b)
{
    return (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3];
}
static uint32_t le32(const unsigned char *b)
{
    return (uint32_t)b[3] << 24 | (uint32_t)b[2] << 16 | (uint32_t)b[1] << 8 | b[0];
}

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
static uint64_t le64(const unsigned char *b) { return (uint64_t)le32(b + 4) << 32 | le32(b); }

/* EXR, after its header: the offset table and the chunks it points at, each inside the file. A cut
 * file has a table that runs past its end or offsets past it, which OpenEXR would fill in by
 * scanning, reading what is left and leaving the rest of the image black, without a word. The
 * table ends where the first chunk begins. */
static bool exr_chunks_ok(const unsigned char *b, size_t n, size_t table, bool tiled, char *why, size_t whylen)
{
    uint64_t first = UINT64_MAX;
    size_t count = 0, at = table;
    for (; at + 8 <= n && at < first; at += 8, count++) {
        uint64_t offset = le64(b + at);
        if (offset < table + 8 || offset >= n) {
            snprintf(why, whylen, "a truncated EXR (chunk %zu lies past the end of the file)", count);
            return false;
        }
        first = offset < first ? offset : first;
    }
    if (!count || at != first) {
        snprintf(why, whylen, "a truncated EXR (its offset table runs past the end of the file)");
        return false;
    }
    size_t header = tiled ? 20 : 8; /* tile x, y, levels and the size; or the scan line y and the size */
    for (size_t k = 0; k < count; k++) {
        uint64_t offset = le64(b + table + 8 * k);
        if (offset + header > n || le32(b + offset + header - 4) > n - offset - header) {
            snprintf(why, whylen, "a truncated EXR (chunk %zu runs past the end of the file)", k);
            return false;
        }
    }
    return true;
}

static bool exr_header_ok(const unsigned char *b, size_t n, int64_t size_out[2], char *why, size_t whylen)
{
    unsigned flags = b[5];
    if (b[4] != 2 || (flags & (0x08 | 0x10))) {
        snprintf(why, whylen, "a deep or multi-part EXR (only single-part images are read)");
        return false;
    }
    size_t at = 8;
    int64_t w = -1, h = -1;
    while (at < n) {
        if (at > EXR_HEADER_MAX) {
            snprintf(why, whylen, "an EXR header of more than the %d MiB accepted", EXR_HEADER_MAX >> 20);
            return false;
        }
        const unsigned char *name = b + at, *end = memchr(name, '\0', n - at < 256 ? n - at : 256);
        if (!end)
            break;
        if (end == name) { /* the empty name: the end of the header */
            if (w < 0) {
                snprintf(why, whylen, "an EXR header without dataWindow");
                return false;
            }
            size_out[0] = w, size_out[1] = h;
            return side_ok(w, h, why, whylen) && exr_chunks_ok(b, n, at + 1, (flags & 0x02) != 0, why, whylen);
        }
        size_t type_at = (size_t)(end - b) + 1;
        const unsigned char *tend =
            type_at < n ? memchr(b + type_at, '\0', n - type_at < 256 ? n - type_at : 256) : NULL;
        if (!tend || (size_t)(tend - b) + 5 > n)
            break;
        size_t size_at = (size_t)(tend - b) + 1;
        uint32_t size = le32(b + size_at);
        size_t value_at = size_at + 4;
        if (size > n - value_at) {
            char shown[41]; /* the name as far as it is printable: the message stays one line */
            size_t k = 0;
            for (; k < sizeof shown - 1 && name[k] >= 0x20 && name[k] < 0x7f; k++)
                shown[k] = (char)name[k];
            shown[k] = '\0';
            snprintf(why, whylen, "a corrupt EXR header (attribute '%s' is longer than the file)", shown);
            return false;
        }
        if (!strcmp((const char *)name, "dataWindow") && size == 16) {
            int64_t box[4];
            for (int k = 0; k < 4; k++)
                box[k] = (int32_t)le32(b + value_at + 4 * k);
            w = box[2] - box[0] + 1, h = box[3] - box[1] + 1;
        }
        at = value_at + size;
    }
    snprintf(why, whylen, "a truncated or corrupt EXR header");
    return false;
}

/* After a scan's header, its entropy-coded data: up to a marker, 0xff followed by anything but a
 * stuffed 0 or a restart marker. */
static size_t skip_entropy_data(const unsigned char *b, size_t n, size_t at)
{
    while (at + 1 < n && !(b[at] == 0xff && b[at + 1] != 0 && !(b[at + 1] >= 0xd0 && b[at + 1] <= 0xd7)))
        at++;
    return at;
}

/* JPEG: the frame's height and width from the first start of frame (SOF0..SOF15 but DHT, JPG and
 * DAC), and a count of the scans (SOS) in the whole file: a progressive JPEG that repeats a scan
 * thousands of times makes the decoder run over the image as often. */
static bool jpeg_header_ok(const unsigned char *b, size_t n, int64_t size_out[2], char *why, size_t whylen)
{
    size_t at = 2;
    int64_t w = -1, h = -1;
    int scans = 0;
    bool ended = false; /* the end-of-image marker reached */
    while (at + 2 <= n && b[at] == 0xff) {
        unsigned marker = b[at + 1];
        if (marker == 0xff || marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker == 0x01) {
            at += marker == 0xff ? 1 : 2; /* fill bytes and markers that carry no length */
            continue;
        }
        if (marker == 0xd9) {
            ended = true; /* the end of the image */
            break;
        }
        if (at + 4 > n)
            break;
        size_t length = (size_t)b[at + 2] << 8 | b[at + 3];
        if (length < 2)
            break;
        if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc && w < 0) {
            if (at + 9 > n)
                break;
            h = (int64_t)b[at + 5] << 8 | b[at + 6], w = (int64_t)b[at + 7] << 8 | b[at + 8];
            if (!side_ok(w, h, why, whylen))
                return false;
        }
        at += 2 + length;
        if (marker == 0xda) {
            if (w < 0)
                break; /* scan data before any frame header */
            if (++scans > JPEG_SCANS_MAX) {
                snprintf(why, whylen, "a JPEG of more than %d scans (a progressive JPEG has ten or so)",
                         JPEG_SCANS_MAX);
                return false;
            }
            at = skip_entropy_data(b, n, at);
        }
    }
    if (w < 0 || scans == 0) {
        snprintf(why, whylen, "a truncated or corrupt JPEG header");
        return false;
    }
    /* libjpeg meets a cut file with a warning ("premature end of data"), fills the rest of the image
     * with grey and returns it as a success: a file without its end is refused here instead. */
    if (!ended) {
        snprintf(why, whylen, "a truncated JPEG (its data ends before the end-of-image marker)");
        return false;
    }
    size_out[0] = w, size_out[1] = h;
    return true;
}

/* PNG: every chunk inside the file, up to IEND. A PNG cut short makes libpng fail inside
 * OpenImageIO's read callback, which leaks its error message (libpng's longjmp skips a std::string's
 * destructor): a truncated file is refused here instead. */
static bool png_chunks_ok(const unsigned char *b, size_t n)
{
    uint64_t at = 8;
    while (at + 12 <= n) {
        uint32_t length = be32(b + at);
        if (length > 0x7fffffffu || at + 12 + length > n)
            return false;
        if (!memcmp(b + at + 4, "IEND", 4))
            return true;
        at += 12 + (uint64_t)length;
    }
    return false;
}

/* CRC-32 as the PNG specification gives it (ISO 3309), over a chunk's type and data. */
static uint32_t png_crc(const unsigned char *p, size_t n)
{
    static uint32_t table[256];
    if (!table[1])
        for (uint32_t k = 0; k < 256; k++) {
            uint32_t c = k;
            for (int i = 0; i < 8; i++)
                c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
            table[k] = c;
        }
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++)
        c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

/* The bytes a PNG's image data inflates to, by its header: a filter byte and the packed samples of
 * each row, of each of Adam7's seven passes if interlaced. 0 for a header PNG does not allow. */
static uint64_t png_inflated_size(const unsigned char *ihdr)
{
    uint64_t w = be32(ihdr), h = be32(ihdr + 4);
    int depth = ihdr[8], type = ihdr[9], interlaced = ihdr[12];
    int channels = type == 0 || type == 3 ? 1 : type == 2 ? 3 : type == 4 ? 2 : type == 6 ? 4 : 0;
    if (!channels || (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16))
        return 0;
    static const int adam7[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                    {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    static const int whole[1][4] = {{0, 0, 1, 1}};
    const int(*pass)[4] = interlaced ? adam7 : whole;
    uint64_t total = 0;
    for (int p = 0; p < (interlaced ? 7 : 1); p++) {
        uint64_t pw = w > (uint64_t)pass[p][0] ? (w - pass[p][0] + pass[p][2] - 1) / pass[p][2] : 0;
        uint64_t ph = h > (uint64_t)pass[p][1] ? (h - pass[p][1] + pass[p][3] - 1) / pass[p][3] : 0;
        if (pw && ph)
            total += ph * (1 + (pw * (uint64_t)channels * (uint64_t)depth + 7) / 8);
    }
    return total;
}

/* A PNG's chunks all whole with their CRCs right, and its image data inflating to exactly the size
 * its header gives: a decompression bomb (a small header, gigabytes of data) stops at that size
 * instead of taking the memory (stb_image grows its buffer to whatever the data holds). */
static bool png_data_ok(const unsigned char *b, size_t n, char *why, size_t whylen)
{
    uint64_t expected = png_inflated_size(b + 16), idat = 0;
    if (!expected) {
        snprintf(why, whylen, "a PNG whose header gives no valid bit depth and colour type");
        return false;
    }
    for (uint64_t at = 8; at + 12 <= n;) {
        uint32_t length = be32(b + at);
        char name[17] = ""; /* the chunk's type as printable text: a damaged one may hold anything */
        for (int k = 0; k < 4; k++) {
            unsigned char c = b[at + 4 + (uint64_t)k];
            size_t used = strlen(name);
            snprintf(name + used, sizeof name - used, c >= 0x20 && c < 0x7f && c != '\'' ? "%c" : "\\x%02x", c);
        }
        if (at + 12 + (uint64_t)length > n) {
            snprintf(why, whylen, "a PNG chunk '%s' that runs past the end of the file (a truncated file)", name);
            return false;
        }
        if (png_crc(b + at + 4, 4 + (size_t)length) != be32(b + at + 8 + length)) {
            snprintf(why, whylen, "a PNG chunk '%s' whose CRC is wrong (a damaged file)", name);
            return false;
        }
        if (!memcmp(b + at + 4, "IDAT", 4))
            idat += length;
        if (!memcmp(b + at + 4, "IEND", 4))
            break;
        at += 12 + (uint64_t)length;
    }
    if (expected > INT_MAX - 1 || idat > INT_MAX)
        return true; /* too large to check here: the size limits refuse what is too large to read */
    char *data = malloc(idat ? idat : 1), *inflated = malloc(expected + 1);
    bool ok = data && inflated;
    if (ok) {
        size_t k = 0;
        for (uint64_t at = 8; at + 12 <= n; at += 12 + (uint64_t)be32(b + at)) {
            uint32_t length = be32(b + at);
            if (!memcmp(b + at + 4, "IDAT", 4))
                memcpy(data + k, b + at + 8, length), k += length;
            if (!memcmp(b + at + 4, "IEND", 4))
                break;
        }
        /* One byte of room past the size: data that inflates further fails to fit, and stops there. */
        ok = stbi_zlib_decode_buffer(inflated, (int)expected + 1, data, (int)idat) == (int)expected;
        if (!ok)
            snprintf(why, whylen,
                     "a PNG whose image data does not inflate to the %llu bytes its %ux%u header gives "
                     "(corrupt, or a decompression bomb)",
                     (unsigned long long)expected, be32(b + 16), be32(b + 20));
    } else {
        snprintf(why, whylen, "out of memory for the PNG's image data");
    }
    free(data);
    free(inflated);
    return ok;
}

/* The decoder's name for OpenImageIO and the image's size, or NULL with the reason in why. */
static const char *image_format(const unsigned char *b, size_t n, int64_t size[2], char *why, size_t whylen)
{
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char exr[4] = {0x76, 0x2f, 0x31, 0x01};
    if (n >= 8 && !memcmp(b, png, 8)) {
        /* IHDR comes first, its width and height right after the chunk's length and type. */
        if (n < 24 || memcmp(b + 12, "IHDR", 4) || !png_chunks_ok(b, n)) {
            snprintf(why, whylen, "a truncated or corrupt PNG file");
            return NULL;
        }
        size[0] = be32(b + 16), size[1] = be32(b + 20);
        return side_ok(size[0], size[1], why, whylen) ? "png" : NULL;
    }
    if (n >= 8 && !memcmp(b, exr, 4))
        return exr_header_ok(b, n, size, why, whylen) ? "openexr" : NULL;
    if (n >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff)
        return jpeg_header_ok(b, n, size, why, whylen) ? "jpeg" : NULL;
    snprintf(why, whylen, "not a PNG, EXR or JPEG image");
    return NULL;
}

/* The whole file, read once through one open: what is checked is what is decoded. The open does
 * not wait (O_NONBLOCK: a FIFO would block it until a writer came), and anything but a regular file
 * is refused before a byte is read. */
static unsigned char *read_whole(const char *path, size_t *size, char *err, size_t errlen)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        if (fd >= 0)
            close(fd);
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: not a regular file", path);
        close(fd);
        return NULL;
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        close(fd);
        return NULL;
    }
    if ((uint64_t)st.st_size > FILE_MAX) {
        snprintf(err, errlen, "%s: a file of %lld bytes, more than the %zu MiB accepted", path, (long long)st.st_size,
                 FILE_MAX >> 20);
        fclose(f);
        return NULL;
    }
    size_t n = (size_t)st.st_size;
    unsigned char *data = malloc(n ? n : 1);
    size_t got = data ? fread(data, 1, n, f) : 0;
    fclose(f);
    if (!data || got != n) {
        snprintf(err, errlen, "%s: %s", path, data ? "cannot read the whole file" : "out of memory");
        free(data);
        return NULL;
    }
    *size = n;
    return data;
}

/* PNG, already checked: every bit depth as 16 bits (stb_image widens 8-bit values by 257, so k / 255
 * exactly), the file's channels as they are: grey, grey + alpha, RGB or RGBA. */
static bool read_png(const char *path, const unsigned char *data, size_t n, bl_image *img, char *err, size_t errlen)
{
    int w = 0, h = 0, channels = 0;
    stbi_us *v = n <= INT_MAX ? stbi_load_16_from_memory(data, (int)n, &w, &h, &channels, 0) : NULL;
    if (!v) {
        snprintf(err, errlen, "%s: corrupt image: %s", path, n <= INT_MAX ? stbi_failure_reason() : "too large");
        return false;
    }
    bool ok = channels >= 1 && channels <= 4 && bl_image_alloc(img, w, h, channels);
    if (ok)
        for (size_t i = 0, count = (size_t)w * (size_t)h * (size_t)channels; i < count; i++)
            img->pixels[i] = (float)(v[i] / 65535.0);
    else
        snprintf(err, errlen, "%s: out of memory", path);
    stbi_image_free(v);
    return ok;
}

/* A JPEG without the metadata segments before its first scan (APP1 to APP13, APP15, comments),
 * which nothing here reads: OpenImageIO 2.4 parses them (EXIF, IPTC) and reads past its buffer on
 * a malformed IPTC block (found by tests/fuzz/fuzz_image.c). APP0 (JFIF) and APP14 (Adobe: the
 * colour transform) stay, as the decoder needs them. A copy the caller frees; NULL when out of memory. */
static unsigned char *jpeg_without_metadata(const unsigned char *b, size_t n, size_t *out_size)
{
    unsigned char *out = malloc(n ? n : 1);
    if (!out)
        return NULL;
    size_t at = 2, o = 2;
    memcpy(out, b, n < 2 ? n : 2); /* SOI */
    while (at + 4 <= n && b[at] == 0xff) {
        unsigned marker = b[at + 1];
        if (marker == 0xff || marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7) || marker == 0x01) {
            size_t k = marker == 0xff ? 1 : 2;
            memcpy(out + o, b + at, k);
            at += k, o += k;
            continue;
        }
        if (marker == 0xda || marker == 0xd9)
            break; /* the first scan: from here on the rest, as it is */
        size_t length = (size_t)b[at + 2] << 8 | b[at + 3];
        if (length < 2 || at + 2 + length > n)
            break;
        bool metadata = (marker >= 0xe1 && marker <= 0xed) || marker == 0xef || marker == 0xfe;
        if (!metadata) {
            memcpy(out + o, b + at, 2 + length);
            o += 2 + length;
        }
        at += 2 + length;
    }
    memcpy(out + o, b + at, n - at);
    *out_size = o + (n - at);
    return out;
}

/* ---- the API ---- */

bool bl_image_read_sized(const char *path, int width, int height, bl_image *img, char *err, size_t errlen)
{
    *img = (bl_image){0};
    size_t n = 0;
    unsigned char *data = read_whole(path, &n, err, errlen);
    if (!data)
        return false;
    char why[256];
    int64_t size[2] = {0, 0};
    const char *format = image_format(data, n, size, why, sizeof why);
    bool ok = false;
    if (!format)
        snprintf(err, errlen, "%s: %s", path, why);
    else if (width > 0 && (size[0] != width || size[1] != height))
        snprintf(err, errlen, "%s is %lldx%lld, the frame is %dx%d", path, (long long)size[0], (long long)size[1],
                 width, height);
    else if (!strcmp(format, "png") && !png_data_ok(data, n, why, sizeof why))
        snprintf(err, errlen, "%s: %s", path, why);
    else if (!strcmp(format, "png"))
        ok = read_png(path, data, n, img, err, errlen);
    else if (!strcmp(format, "jpeg")) {
        size_t clean_size = 0;
        unsigned char *clean = jpeg_without_metadata(data, n, &clean_size);
        if (!clean)
            snprintf(err, errlen, "%s: out of memory", path);
        else
            ok = load_oiio(err, errlen) && oiio.bl_oiio_read(path, format, clean, clean_size, img, err, errlen);
        free(clean);
    } else {
        ok = load_oiio(err, errlen) && oiio.bl_oiio_read(path, format, data, n, img, err, errlen);
    }
    free(data);
    return ok;
}

bool bl_image_read(const char *path, bl_image *img, char *err, size_t errlen)
{
    return bl_image_read_sized(path, 0, 0, img, err, errlen);
}

/* The formats OpenImageIO writes only through a file of its own (SGI, HEIF, FITS, ICO, RLA, zfile):
 * their writers do not all report a failed write (a full disk leaves holes that even read back). */

/* ---- through OpenImageIO: a format's abilities, a write into a file of the caller's ---- */

bool bl_image_formats_available(char *err, size_t errlen) { return load_oiio(err, errlen); }

bool bl_image_output_format(const char *path, int width, int height, bl_image_format *out, char *err, size_t errlen)
{
    bl_oiio_format f = {0};
    *out = (bl_image_format){0};
    if (!load_oiio(err, errlen))
        return false;
    if (!oiio.bl_oiio_output_format(path, width, height, &f, err, errlen)) {
        out->machine_limit = f.machine_limit;
        return false;
    }
    *out = (bl_image_format){.through_fd = f.through_fd, .alpha = f.alpha, .floats = f.floats};
    return true;
}

bool bl_image_encode(const char *path, int fd, const bl_image *img, char *err, size_t errlen)
{
    return load_oiio(err, errlen) && oiio.bl_oiio_write(path, fd, img, err, errlen);
}

bool bl_image_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen)
{
    return load_oiio(err, errlen) && oiio.bl_oiio_compare(a, b, m, err, errlen);
}
