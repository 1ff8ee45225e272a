/* The one JSON writer: the bench's report, steps.json, pixel.json and the page's state all write
 * their strings and numbers through it, so a quote or a control character in a device string or a
 * file name still gives valid JSON. */
#ifndef BL_JSON_H
#define BL_JSON_H

#include "files.h"

/* s as a JSON string, quoted and escaped ('"', '\\', control characters); NULL as "". */
void bl_json_string(bl_text *t, const char *s);
/* A number (%.6g), or null when it is not finite (JSON has no infinity: a PSNR of identical images). */
void bl_json_number(bl_text *t, double v);
/* "key": s, with a leading ", " unless first. */
void bl_json_key_string(bl_text *t, const char *key, const char *s, bool first);

#endif
