/* The functions of the OpenImageIO module (image_oiio.cpp), as image.c looks them up. Files are
 * opened by image.c: the module reads bytes image.c has checked, and writes into a file image.c
 * made. */
#ifndef BL_IMAGE_OIIO_H
#define BL_IMAGE_OIIO_H

#include "image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a format can take, for checking an output before anything is rendered. */
typedef struct bl_oiio_format {
    bool through_fd;    /* written through a file descriptor of ours (OpenImageIO's I/O proxy) */
    bool alpha;         /* holds an alpha channel (else the frame's RGB is written) */
    bool floats;        /* holds float values (else 8 bits) */
    bool machine_limit; /* on failure: the machine's limit (memory, file size, disk), not the request */
} bl_oiio_format;

#define BL_OIIO_FUNCTIONS(X)                                                                                           \
    X(bool, bl_oiio_read,                                                                                              \
      (const char *name, const char *format, const void *data, size_t size, bl_image *img, char *err, size_t errlen))  \
    X(bool, bl_oiio_output_format,                                                                                     \
      (const char *path, int width, int height, bl_oiio_format *out, char *err, size_t errlen))                        \
    X(bool, bl_oiio_write, (const char *name, int fd, const bl_image *img, char *err, size_t errlen))                  \
    X(bool, bl_oiio_compare, (const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen))

#define X(ret, name, params) ret name params;
BL_OIIO_FUNCTIONS(X)
#undef X

#ifdef __cplusplus
}
#endif

#endif
