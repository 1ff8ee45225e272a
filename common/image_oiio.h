/* The functions of the OpenImageIO module (image_oiio.cpp), as image.c looks them up. */
#ifndef BL_IMAGE_OIIO_H
#define BL_IMAGE_OIIO_H

#include "image.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BL_OIIO_FUNCTIONS(X)                                                                         \
    X(bool, bl_oiio_read, (const char *path, const char *format, bl_image *img, char *err, size_t errlen)) \
    X(bool, bl_oiio_write, (const char *path, const bl_image *img, char *err, size_t errlen))        \
    X(bool, bl_oiio_check_output, (const char *path, char *err, size_t errlen))                      \
    X(bool, bl_oiio_write_frames, (const char *path, const bl_image *frames, int count, int fps, char *err, size_t errlen)) \
    X(bool, bl_oiio_compare, (const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen))

#define X(ret, name, params) ret name params;
BL_OIIO_FUNCTIONS(X)
#undef X

#ifdef __cplusplus
}
#endif

#endif
