/* The one JSON writer: the bench's report, steps.json, pixel.json and the page's state are written
 * through it, objects and arrays nested, so a quote or a control character in a device string or a
 * file name still gives valid JSON, and no caller counts commas. A container opened "inline" keeps
 * its members on its line ([0.5, 0.25, 1, 1]); otherwise each member starts a line of its own,
 * indented by its depth. */
#ifndef BL_JSON_H
#define BL_JSON_H

#include <stdbool.h>
#include "text.h"

enum { BL_JSON_DEPTH = 16 };
typedef struct bl_json {
    bl_text *out;
    int depth;
    bool empty[BL_JSON_DEPTH];    /* no member yet at this depth */
    bool inlined[BL_JSON_DEPTH];  /* this depth's members on its line */
    bool is_array[BL_JSON_DEPTH]; /* an array (no keys) */
} bl_json;

/* Begins the document: its top-level object, into out. */
void bl_json_begin(bl_json *j, bl_text *out);
/* Closes every container still open, and ends the document with a newline. */
void bl_json_finish(bl_json *j);
/* A member of the current container: in an object it takes a key, in an array NULL. */
void bl_json_object(bl_json *j, const char *key, bool inlined);
void bl_json_array(bl_json *j, const char *key, bool inlined);
void bl_json_end(bl_json *j);                                     /* the innermost container */
void bl_json_str(bl_json *j, const char *key, const char *value); /* NULL as "" */
/* A number with digits decimals (%.*f), or with -digits significant ones where digits < 0 (-6:
 * %.6g); null where it is not finite (JSON has no infinity: the PSNR of identical images). */
void bl_json_num(bl_json *j, const char *key, double value, int digits);
void bl_json_int(bl_json *j, const char *key, long long value);
void bl_json_bool(bl_json *j, const char *key, bool value);
void bl_json_null(bl_json *j, const char *key);
void bl_json_number(bl_text *t, double v);
/* s as a JSON string, quoted and escaped ('"', '\\', control characters); NULL as "". */
void bl_json_string(bl_text *t, const char *s);

#endif
