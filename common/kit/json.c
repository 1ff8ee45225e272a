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

/* What comes before a member: a comma after the first, a new line unless inline, the key. */
static void member(bl_json *j, const char *key)
{
    int d = j->depth;
    if (!j->empty[d])
        bl_text_printf(j->out, ",");
    if (!j->inlined[d])
        bl_text_printf(j->out, "\n%*s", d + 1, "");
    else if (!j->empty[d])
        bl_text_printf(j->out, " ");
    j->empty[d] = false;
    if (!j->is_array[d]) {
        bl_json_string(j->out, key);
        bl_text_printf(j->out, ": ");
    }
}

static void open(bl_json *j, const char *key, bool inlined, bool array)
{
    member(j, key);
    bl_text_printf(j->out, array ? "[" : "{");
    if (j->depth + 1 < BL_JSON_DEPTH)
        j->depth++;
    j->empty[j->depth] = true;
    j->inlined[j->depth] = inlined || j->inlined[j->depth - 1];
    j->is_array[j->depth] = array;
}

void bl_json_begin(bl_json *j, bl_text *out)
{
    *j = (bl_json){.out = out};
    j->empty[0] = true;
    bl_text_printf(out, "{");
}

void bl_json_object(bl_json *j, const char *key, bool inlined) { open(j, key, inlined, false); }
void bl_json_array(bl_json *j, const char *key, bool inlined) { open(j, key, inlined, true); }

void bl_json_end(bl_json *j)
{
    int d = j->depth;
    if (!j->empty[d] && !j->inlined[d])
        bl_text_printf(j->out, "\n%*s", d, "");
    bl_text_printf(j->out, j->is_array[d] ? "]" : "}");
    if (j->depth > 0)
        j->depth--;
}

void bl_json_finish(bl_json *j)
{
    while (j->depth > 0)
        bl_json_end(j);
    bl_text_printf(j->out, "%s}\n", j->empty[0] ? "" : "\n");
}

void bl_json_str(bl_json *j, const char *key, const char *value)
{
    member(j, key);
    bl_json_string(j->out, value);
}

void bl_json_num(bl_json *j, const char *key, double value, int digits)
{
    member(j, key);
    if (!isfinite(value))
        bl_text_printf(j->out, "null");
    else if (digits < 0)
        bl_text_printf(j->out, "%.*g", -digits, value);
    else
        bl_text_printf(j->out, "%.*f", digits, value);
}

void bl_json_int(bl_json *j, const char *key, long long value)
{
    member(j, key);
    bl_text_printf(j->out, "%lld", value);
}

void bl_json_bool(bl_json *j, const char *key, bool value)
{
    member(j, key);
    bl_text_printf(j->out, value ? "true" : "false");
}

void bl_json_null(bl_json *j, const char *key)
{
    member(j, key);
    bl_text_printf(j->out, "null");
}

/* A number as bl_json_num writes it at -6 digits, into t: %.6g, null where it is not finite. */
void bl_json_number(bl_text *t, double v)
{
    if (isfinite(v))
        bl_text_printf(t, "%.6g", v);
    else
        bl_text_printf(t, "null");
}
