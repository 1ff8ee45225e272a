#include "json.h"

#include <math.h>

void bl_json_string(bl_text *t, const char *s)
{
    bl_text_printf(t, "\"");
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            bl_text_printf(t, "\\%c", c);
        else if (c == '\n')
            bl_text_printf(t, "\\n");
        else if (c < 32 || c == 127)
            bl_text_printf(t, "\\u%04x", c);
        else
            bl_text_printf(t, "%c", c);
    }
    bl_text_printf(t, "\"");
}

void bl_json_number(bl_text *t, double v)
{
    if (isfinite(v))
        bl_text_printf(t, "%.6g", v);
    else
        bl_text_printf(t, "null");
}

void bl_json_key_string(bl_text *t, const char *key, const char *s, bool first)
{
    bl_text_printf(t, "%s\"%s\": ", first ? "" : ", ", key);
    bl_json_string(t, s);
}
