/* Small file helpers: atomic writes (temporary name, then rename) and path checks. */
#ifndef BL_FILES_H
#define BL_FILES_H

#include <stdbool.h>
#include <stddef.h>

/* Checks that path can be created or replaced as a regular file. */
bool bl_check_output_file(const char *path, char *err, size_t errlen);
/* Creates the directory and its parents (like mkdir -p); fails if it exists as a non-directory. */
bool bl_make_directory(const char *path, char *err, size_t errlen);
/* Writes data to path through a temporary file in the same directory. */
bool bl_write_file(const char *path, const char *data, size_t size, char *err, size_t errlen);
/* "<prefix>/relative", the prefix being the folder above the running executable's bin/ (so
 * build/lib/..., build/share/...): the binaries find their module and data from any directory.
 * False if it does not fit or the executable cannot be found. */
bool bl_install_path(const char *relative, char *out, size_t size);

/* A growing text buffer for JSON, CSV and tables. */
typedef struct bl_text {
    char *data;
    size_t length, capacity;
} bl_text;
void bl_text_printf(bl_text *t, const char *format, ...) __attribute__((format(printf, 2, 3)));
void bl_text_free(bl_text *t);
#endif
