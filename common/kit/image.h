/* Images in memory, read from files and compared (error metrics), through stb_image for PNG and
 * OpenImageIO for the rest (image_oiio.cpp, a C++ shim loaded as a module). */
#ifndef BL_IMAGE_H
#define BL_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Pixels as float, rows top to bottom, channels interleaved, alpha unassociated. */
typedef struct bl_image {
    int width, height, channels;
    float *pixels;
} bl_image;

bool bl_image_alloc(bl_image *img, int width, int height, int channels);
void bl_image_free(bl_image *img);
static inline float *bl_image_at(const bl_image *img, int x, int y)
{
    return img->pixels + ((size_t)y * (size_t)img->width + (size_t)x) * (size_t)img->channels;
}

enum { BL_IMAGE_SIDE_MAX = 8192 }; /* the largest image read: a side of the largest frame, BL_SIZE_MAX */

/* Reads PNG, EXR or JPEG (told by the file's signature, whatever its name), read once into memory
 * and its header checked before the decoder sees the same bytes; alpha never premultiplied or
 * divided, every value finite. The channels are taken by name: R, G, B (and A), or Y (and A) for
 * grey, so img->channels is 3 or 4, or 1 or 2 for grey; anything else is refused with a one-line
 * reason naming the channels. */
bool bl_image_read(const char *path, bl_image *img, char *err, size_t errlen);
/* The same, refused from the header, before any decoding, unless it is width x height. */
bool bl_image_read_sized(const char *path, int width, int height, bl_image *img, char *err, size_t errlen);

/* What a format can take, for checking an output before anything is rendered. */
typedef struct bl_image_format {
    bool through_fd;    /* written through a file descriptor of ours (OpenImageIO's I/O proxy) */
    bool alpha;         /* holds an alpha channel (else the frame's RGB is written) */
    bool floats;        /* holds float values (else 8 bits) */
    bool machine_limit; /* on failure: the machine's limit (memory, file size, disk), not the request */
} bl_image_format;
/* Whether the OpenImageIO module loads (it loads once, on first use): false with the reason. A
 * module that will not load is a fault of the install, not of the command line. */
bool bl_image_formats_available(char *err, size_t errlen);
/* The format path's extension names, and whether it holds width x height: false with the reason
 * (an unknown extension, a side too large, or no OpenImageIO module). */
bool bl_image_output_format(const char *path, int width, int height, bl_image_format *out, char *err, size_t errlen);
/* img in the format of path's extension, written into fd (a file the caller made) and read back by
 * that format's own reader: false with the reason where either fails. */
bool bl_image_encode(const char *path, int fd, const bl_image *img, char *err, size_t errlen);
/* img as PNG bytes (8 bits a channel, values clamped, never premultiplied) into out, which the
 * caller frees; false when out of memory. */
struct bl_text;
bool bl_image_png(const bl_image *img, struct bl_text *out);

typedef struct bl_metrics {
    double rmse, psnr, max_abs, pct_over_1lsb; /* over RGB in [0,1]; psnr is INFINITY if equal */
} bl_metrics;

/* Error of a against reference b (same size), over RGB: a grey image is R = G = B = its grey. */
bool bl_image_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
