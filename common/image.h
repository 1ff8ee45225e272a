/* Image files and error metrics, through OpenImageIO (image_oiio.cpp is the one C++ file). */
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

/* Writes with the format of the extension (8-bit for png/jpg, float for exr; RGB where the format
 * has no alpha): into a temporary file made with O_EXCL beside the target, every write and the close
 * checked, renamed over the target only then. On failure the temporary file is gone, an existing
 * target is as it was, and err has one line. */
bool bl_image_write(const char *path, const bl_image *img, char *err, size_t errlen);

/* An animation, told by the extension: .gif (a palette a frame, from ImageMagick's quantiser,
 * dithered) or .webp (lossy, libwebp). Each frame goes into the encoder as it comes (a GIF's into the
 * temporary file, so memory stays one frame); end with keep false abandons it (nothing is left). */
bool bl_image_is_animation(const char *path);
typedef struct bl_animation bl_animation;
bl_animation *bl_animation_begin(const char *path, int width, int height, int fps, char *err, size_t errlen);
bool bl_animation_add(bl_animation *a, const bl_image *frame, char *err, size_t errlen);
bool bl_animation_end(bl_animation *a, bool keep, char *err, size_t errlen);

/* Checks, before any rendering, that path names a writable file of a format that takes frames of
 * width x height (an animation where the extension says so: frames of them, 0 for a window's
 * until it is closed). Returns an exit status: 0 fine, 2 bad usage, 1 a module that cannot be had. */
int bl_image_check_output(const char *path, int width, int height, int frames, char *err, size_t errlen);

typedef struct bl_metrics {
    double rmse, psnr, max_abs, pct_over_1lsb; /* over RGB in [0,1]; psnr is INFINITY if equal */
} bl_metrics;

/* Error of a against reference b (same size), over RGB: a grey image is R = G = B = its grey. */
bool bl_image_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
