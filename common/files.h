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



/* A growing text buffer for JSON, CSV and tables. */
typedef struct bl_text {
    char *data;
    size_t length, capacity;
} bl_text;
void bl_text_printf(bl_text *t, const char *format, ...) __attribute__((format(printf, 2, 3)));
void bl_text_free(bl_text *t);
#endif
