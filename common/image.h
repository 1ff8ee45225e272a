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

/* Reads PNG, EXR or JPEG (told by the file's signature, whatever its name), alpha never
 * premultiplied or divided, every value finite; refuses anything else with a one-line reason. */
bool bl_image_read(const char *path, bl_image *img, char *err, size_t errlen);

/* Writes with the format of the extension (8-bit for png/jpg, float for exr), through a temporary
 * file in the same directory that is renamed at the end: never a half-written file. */
bool bl_image_write(const char *path, const bl_image *img, char *err, size_t errlen);

/* Writes frames as one animation (a GIF: each frame a subimage) at fps frames a second. */
bool bl_image_write_frames(const char *path, const bl_image *frames, int count, int fps, char *err, size_t errlen);

/* Checks, before any rendering, that path names a writable file of a format OpenImageIO writes. */
bool bl_image_check_output(const char *path, char *err, size_t errlen);

typedef struct bl_metrics {
    double rmse, psnr, max_abs, pct_over_1lsb; /* over RGB in [0,1]; psnr is INFINITY if equal */
} bl_metrics;

/* Error of a against reference b (same size; grey is compared as grey). */
bool bl_image_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
