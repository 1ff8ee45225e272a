/* The one JSON writer (json.c): whatever a string holds (a driver's device string with quotes, a
 * path with a backslash, control characters), what it writes is one valid JSON string that reads
 * back as the same bytes; numbers that are not finite become null. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "json.h"

static void check_string(const char *in, const char *want)
{
    bl_text t = {0};
    bl_json_string(&t, in);
    CHECK(t.data && !strcmp(t.data, want));
    if (!t.data || strcmp(t.data, want))
        fprintf(stderr, "    bl_json_string gave %s, expected %s\n", t.data ? t.data : "(nothing)", want);
    bl_text_free(&t);
}

static void check_number(double v, const char *want)
{
    bl_text t = {0};
    bl_json_number(&t, v);
    CHECK(t.data && !strcmp(t.data, want));
    if (!t.data || strcmp(t.data, want))
        fprintf(stderr, "    bl_json_number(%g) gave %s, expected %s\n", v, t.data ? t.data : "(nothing)", want);
    bl_text_free(&t);
}

int main(void)
{
    check_string("llvmpipe (LLVM 15.0.6, 256 bits)", "\"llvmpipe (LLVM 15.0.6, 256 bits)\"");
    check_string("NVIDIA \"GeForce\" RTX", "\"NVIDIA \\\"GeForce\\\" RTX\"");
    check_string("C:\\path\\x", "\"C:\\\\path\\\\x\"");
    check_string("line\nnext\ttab\x01\x1f\x7f", "\"line\\nnext\\u0009tab\\u0001\\u001f\\u007f\"");
    check_string("caf\xc3\xa9", "\"caf\xc3\xa9\""); /* UTF-8 passes through */
    check_string("", "\"\"");
    check_string(NULL, "\"\"");
    check_number(0.5, "0.5");
    check_number(1.0 / 0.0, "null");
    check_number(-1.0 / 0.0, "null");
    check_number(0.0 / 0.0, "null");
    return check_report();
}
