#include "cli.h"
#include "serial.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bl_cli_status fail(char *err, size_t errlen, const char *format, ...) __attribute__((format(printf, 3, 4)));
static bl_cli_status fail(char *err, size_t errlen, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(err, errlen, format, args);
    va_end(args);
    return BL_CLI_USAGE_ERROR;
}

static bool parse_long(const char *s, long *out)
{
    if (!*s || isspace((unsigned char)*s))
        return false;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || *end)
        return false;
    *out = v;
    return true;
}

/* strtod for decimal numbers only: [+-] digits [. digits] [e [+-] digits]. strtod also takes
 * hexadecimal ("0x10" is 16), "inf", "nan" and "infinity", which no option means; for those end is s. */
static double decimal_strtod(const char *s, char **end)
{
    const char *p = s;
    p += *p == '+' || *p == '-';
    size_t digits = strspn(p, "0123456789");
    p += digits;
    if (*p == '.') {
        size_t fraction = strspn(p + 1, "0123456789");
        digits += fraction;
        p += 1 + fraction;
    }
    if (digits && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        q += *q == '+' || *q == '-';
        size_t exponent = strspn(q, "0123456789");
        if (exponent)
            p = q + exponent;
    }
    if (!digits) {
        *end = (char *)s;
        return 0;
    }
    double v = strtod(s, end);
    if (*end != p) /* strtod read another form than the one checked */
        *end = (char *)s;
    return v;
}

/* The common options whose value is a file's or directory's path. */
static bool is_path_option(const char *name)
{
    return !strcmp(name, "--out") || !strcmp(name, "--step") || !strcmp(name, "--compare") ||
           !strcmp(name, "--bench-json") || !strcmp(name, "--bench-csv");
}

const char *bl_decimal_trouble(const char *s, bool as_float)
{
    char *end;
    errno = 0;
    double v = decimal_strtod(s, &end);
    if (end == s || *end)
        return NULL;      /* not a decimal number at all: the option's own message says what it takes */
    bool nonzero = false; /* a digit of the mantissa other than 0: the number is not zero */
    for (const char *p = s; *p && *p != 'e' && *p != 'E'; p++)
        nonzero = nonzero || (*p >= '1' && *p <= '9');
    if (errno == ERANGE && fabs(v) > 1)
        return "is too large to represent";
    if (v != 0 && fabs(v) < DBL_MIN)
        return "is subnormal (under 2.2e-308 in size): too small to compute with";
    if (v == 0 && nonzero)
        return "is too small to represent: it underflows to zero";
    if (as_float && v != 0 && fabs(v) < FLT_MIN)
        return "is too small for the float it is held in (under 1.18e-38 in size, a float is subnormal or zero)";
    return NULL;
}

/* The message for a decimal value that failed: what is wrong with it where it is a number this
 * program cannot hold (too small, subnormal), else the option's own (its range). */
static bl_cli_status fail_number(char *err, size_t errlen, const char *name, const char *value, bool as_float,
                                 const char *format, ...) __attribute__((format(printf, 6, 7)));
static bl_cli_status fail_number(char *err, size_t errlen, const char *name, const char *value, bool as_float,
                                 const char *format, ...)
{
    const char *trouble = bl_decimal_trouble(value, as_float);
    if (trouble)
        return fail(err, errlen, "%s: '%s' %s", name, value, trouble);
    va_list args;
    va_start(args, format);
    vsnprintf(err, errlen, format, args);
    va_end(args);
    return BL_CLI_USAGE_ERROR;
}

bool bl_parse_decimal(const char *s, double *out)
{
    if (!*s || isspace((unsigned char)*s))
        return false;
    char *end;
    errno = 0;
    double v = decimal_strtod(s, &end);
    if (errno == ERANGE || *end || end == s || !isfinite(v) || bl_decimal_trouble(s, false))
        return false;
    *out = v;
    return true;
}

/* "AsepB": two integers in [lo, hi] around the separator, as --size's WxH and --pixel's X,Y. */
static bool parse_pair(const char *s, char separator, long lo, long hi, int out[2])
{
    const char *at = strchr(s, separator);
    char first[32];
    if (!at || at == s || (size_t)(at - s) >= sizeof first)
        return false;
    memcpy(first, s, (size_t)(at - s));
    first[at - s] = '\0';
    long a, b;
    if (!parse_long(first, &a) || !parse_long(at + 1, &b) || a < lo || b < lo || a > hi || b > hi)
        return false;
    out[0] = (int)a, out[1] = (int)b;
    return true;
}

/* X,Y,Z, each a decimal number within BL_COORD_LIMIT; false with the part that failed in bad (the
 * whole value where the commas are wrong). */
static bool parse_vec3(const char *s, float out[3], char *bad, size_t bad_size)
{
    char buf[128];
    snprintf(bad, bad_size, "%s", s);
    if (strlen(s) >= sizeof buf)
        return false;
    snprintf(buf, sizeof buf, "%s", s);
    char *parts[3], *p = buf;
    for (int i = 0; i < 3; i++) {
        parts[i] = p;
        char *comma = strchr(p, ',');
        if (i < 2) {
            if (!comma)
                return false;
            *comma = '\0';
            p = comma + 1;
        } else if (comma) {
            return false;
        }
    }
    for (int i = 0; i < 3; i++) {
        double v;
        if (!bl_parse_decimal(parts[i], &v) || fabs(v) > BL_COORD_LIMIT || bl_decimal_trouble(parts[i], true)) {
            snprintf(bad, bad_size, "%s", parts[i]);
            return false;
        }
        out[i] = (float)v;
    }
    return true;
}

static int find_method(const bl_sample *s, const char *name)
{
    for (int i = 0; i < s->method_count; i++)
        if (strcmp(s->methods[i].name, name) == 0)
            return i;
    return -2;
}

static void list_names(char *buf, size_t size, const char *const *names, int count, const char *extra)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < count && used < size; i++)
        used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "", names[i]);
    if (extra && used < size)
        snprintf(buf + used, size - used, ", %s", extra);
}

/* The edit distance between a and b (insertions, deletions, substitutions and swaps of two
 * neighbours, each 1), or more than limit once it must be: the words are short. */
static int edit_distance(const char *a, const char *b, int limit)
{
    enum { LONGEST = 64 };
    size_t n = strlen(a), m = strlen(b);
    if (n >= LONGEST || m >= LONGEST || (n > m ? n - m : m - n) > (size_t)limit)
        return limit + 1;
    int d[LONGEST + 1][LONGEST + 1];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            best = d[i - 1][j] + 1 < best ? d[i - 1][j] + 1 : best;
            best = d[i][j - 1] + 1 < best ? d[i][j - 1] + 1 : best;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[n][m];
}

const char *bl_did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    /* Near enough to be a slip: a third of the word's letters at most, and at least one; a word of
     * less than two letters of its own (a bare "--", "-") is too short to guess from. */
    size_t own = strlen(given) - strspn(given, "-");
    int limit = (int)strlen(given) / 3 > 1 ? (int)strlen(given) / 3 : 1, best = limit + 1;
    for (int i = 0; i < count && own >= 2; i++) {
        int d = edit_distance(given, names[i], limit);
        best = d < best ? d : best;
    }
    /* Every name as near as the nearest: "of" is as near "on" as "off", and a guess picks neither. */
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0, said = 0; i < count && best <= limit; i++)
        if (edit_distance(given, names[i], limit) == best && at < size)
            at += (size_t)snprintf(buf + at, size - at, "%s%s", said++ ? " or " : "did you mean ", names[i]);
    if (buf[0] && at < size)
        snprintf(buf + at, size - at, "?");
    return buf;
}

/* "did you mean X? ", or "" where nothing is near: to stand before more words. */
static const char *did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    size_t n = strlen(bl_did_you_mean(given, names, count, buf, size - 1));
    if (n)
        buf[n] = ' ', buf[n + 1] = '\0';
    return buf;
}

/* " (did you mean X?)", or "": to end a message. */
static const char *hint_after(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    char words[160];
    if (*bl_did_you_mean(given, names, count, words, sizeof words))
        snprintf(buf, size, " (%.*s)", size > 3 ? (int)size - 4 : 0, words);
    else
        buf[0] = '\0';
    return buf;
}

bl_cli_status bl_blend_parse(const bl_sample *s, const char *value, bl_blend_override blend[BL_MAX_PASSES], char *err,
                             size_t errlen)
{
    for (int k = 0; k < BL_MAX_PASSES; k++)
        blend[k] = (bl_blend_override){0};
    if (!*value)
        return fail(err, errlen, "--blend: expected PASS=EQUATION:SRC:DST (as bump_shifted=add:one:one), got ''");
    const char *at = value;
    for (bool more = true; more;) {
        char item[160], *fields[4];
        size_t n = strcspn(at, ",");
        if (n >= sizeof item)
            return fail(err, errlen, "--blend: '%.40s...' is too long for PASS=EQUATION:SRC:DST", at);
        memcpy(item, at, n);
        item[n] = '\0';
        more = at[n] == ','; /* a comma promises another item: "a=..., " with nothing after is refused */
        at += n + more;
        if (!n)
            return fail(err, errlen, "--blend: an empty item in '%s' (a comma with no PASS=EQUATION:SRC:DST after it)",
                        value);
        /* Exactly PASS=EQUATION:SRC:DST: one '=', then two ':' (a fourth field is no blend's). */
        char *eq = strchr(item, '=');
        int count = 0;
        if (eq) {
            *eq = '\0';
            fields[count++] = item;
            for (char *part = eq + 1; part && count < 5; count++) {
                char *colon = strchr(part, ':');
                if (count < 4)
                    fields[count] = part;
                if (colon)
                    *colon = '\0';
                part = colon ? colon + 1 : NULL;
            }
        }
        if (count != 4) {
            if (eq)
                *eq = '=';
            for (char *p = eq ? eq + 1 : item; eq && p < item + n; p++)
                if (!*p)
                    *p = ':';
            return fail(err, errlen,
                        "--blend: expected PASS=EQUATION:SRC:DST, three fields after the pass (as "
                        "bump_shifted=add:one:one), got '%s'",
                        item);
        }
        const char *names[BL_MAX_PASSES];
        int pass = -1;
        for (int k = 0; k < s->pass_count; k++) {
            names[k] = s->passes[k].name;
            if (!strcmp(names[k], fields[0]))
                pass = k;
        }
        char hint[96], list[512];
        if (pass < 0) {
            list_names(list, sizeof list, names, s->pass_count, NULL);
            return fail(err, errlen, "--blend: unknown pass '%s' (%sone of: %s)", fields[0],
                        did_you_mean(fields[0], names, s->pass_count, hint, sizeof hint), list);
        }
        bl_blend_override o = {.on = true};
        const char *equation_names[5], *factor_names[15];
        for (int k = 0; k < 5; k++)
            equation_names[k] = bl_gl_enum_name(bl_gl_blend_equations[k]);
        for (int k = 0; k < 15; k++)
            factor_names[k] = bl_gl_enum_name(bl_gl_blend_factors[k]);
        if (!bl_gl_blend_equation_named(fields[1], &o.equation)) {
            list_names(list, sizeof list, equation_names, 5, NULL);
            return fail(err, errlen, "--blend: unknown equation '%s' (%sone of: %s)", fields[1],
                        did_you_mean(fields[1], equation_names, 5, hint, sizeof hint), list);
        }
        for (int f = 2; f < 4; f++)
            if (!bl_gl_blend_factor_named(fields[f], f == 2 ? &o.src : &o.dst)) {
                list_names(list, sizeof list, factor_names, 15, NULL);
                return fail(err, errlen, "--blend: unknown factor '%s' (%sone of: %s)", fields[f],
                            did_you_mean(fields[f], factor_names, 15, hint, sizeof hint), list);
            }
        if (blend[pass].on)
            return fail(err, errlen, "--blend: pass '%s' is given twice in '%s': give each pass once", fields[0],
                        value);
        blend[pass] = o;
    }
    return BL_CLI_RUN;
}

/* A --blend for a pass the frame does not draw would change nothing, silently: the method's passes
 * (every method's, with --method all), up to --pass, are the ones a blend can be given. */
static bl_cli_status check_blend_passes(const bl_sample *s, const bl_cli *cli, char *err, size_t errlen)
{
    for (int pass = 0; pass < s->pass_count; pass++) {
        if (!cli->blend[pass].on)
            continue;
        const char *name = s->passes[pass].name;
        if (cli->method < 0) { /* --method all */
            bool drawn = false;
            for (int m = 0; m < s->method_count; m++)
                drawn |= !s->methods[m].passes || (s->methods[m].passes & (1u << pass));
            if (!drawn)
                return fail(err, errlen, "--blend: no method draws the pass '%s'", name);
            continue;
        }
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, cli->method, passes), at = -1;
        const char *names[BL_MAX_PASSES];
        for (int k = 0; k < n; k++) {
            names[k] = s->passes[passes[k]].name;
            at = passes[k] == pass ? k : at;
        }
        char list[512];
        if (at < 0) {
            list_names(list, sizeof list, names, n, NULL);
            return fail(err, errlen, "--blend: the method %s draws no pass '%s' (its passes: %s)",
                        s->methods[cli->method].name, name, list);
        }
        if (cli->stop_pass >= 0 && at > cli->stop_pass) {
            list_names(list, sizeof list, names, cli->stop_pass + 1, NULL);
            return fail(err, errlen, "--blend: the pass '%s' comes after --pass %d, where the frame stops (drawn: %s)",
                        name, cli->stop_pass + 1, list);
        }
    }
    return BL_CLI_RUN;
}

/* The common options: name, takes a value. */
static const struct {
    const char *name;
    bool value;
} common_options[] = {
    {"--headless", false},     {"--backend", true},
    {"--size", true},          {"--frames", true},
    {"--time", true},          {"--eye", true},
    {"--look", true},          {"--light", true},
    {"--method", true},        {"--pass", true},
    {"--out", true},           {"--step", true},
    {"--bench", false},        {"--bench-frames", true},
    {"--bench-seconds", true}, {"--bench-warmup", true},
    {"--bench-json", true},    {"--bench-csv", true},
    {"--compare", true},       {"--hud", false},
    {"--verbose", false},      {"-v", false},
    {"--list-methods", false}, {"--list-passes", false},
    {"--help", false},         {"-h", false},
    {"--version", false},      {"--pixel", true},
    {"--flybox", true},        {"--flybox-rate", true},
    {"--deadzone", true},      {"--gamepad", false},
    {"--samples", true},       {"--supersample", true},
    {"--blend", true},         {"--texture-footprint", true},
};
enum { COMMON_COUNT = sizeof common_options / sizeof common_options[0] };

bl_cli_status bl_option_parse(const bl_option *o, const char *v, char *err, size_t errlen)
{
    long iv;
    double dv;
    switch (o->type) {
    case BL_OPTION_FLAG: *(bool *)o->value = true; return BL_CLI_RUN;
    case BL_OPTION_INT:
        if (!parse_long(v, &iv) || iv < o->min || iv > o->max)
            return fail(err, errlen, "%s: expected an integer in %.0f..%.0f, got '%s'", o->name, o->min, o->max, v);
        *(int *)o->value = (int)iv;
        return BL_CLI_RUN;
    case BL_OPTION_FLOAT:
        if (!bl_parse_decimal(v, &dv) || dv < o->min || dv > o->max || bl_decimal_trouble(v, true))
            return fail_number(err, errlen, o->name, v, true, "%s: expected a number in [%g, %g], got '%s'", o->name,
                               o->min, o->max, v);
        *(float *)o->value = (float)dv;
        return BL_CLI_RUN;
    case BL_OPTION_FLOATS: {
        float parsed[16];
        const char *p = v;
        for (int k = 0; k < o->count && k < 16; k++) {
            char *end;
            const char *comma = strchr(p, ',');
            char part[64];
            size_t len = comma ? (size_t)(comma - p) : strlen(p);
            bool last = k == o->count - 1;
            if (len == 0 || len >= sizeof part || (last != !comma))
                return fail(err, errlen, "%s: expected %d comma-separated numbers in [%g, %g], got '%s'", o->name,
                            o->count, o->min, o->max, v);
            memcpy(part, p, len), part[len] = 0;
            double d = decimal_strtod(part, &end);
            if (*end || end == part || !isfinite(d) || d < o->min || d > o->max || bl_decimal_trouble(part, true))
                return fail_number(err, errlen, o->name, part, true,
                                   "%s: expected %d comma-separated numbers in [%g, %g], got '%s'", o->name, o->count,
                                   o->min, o->max, v);
            parsed[k] = (float)d;
            p = comma ? comma + 1 : p + len;
        }
        memcpy(o->value, parsed, sizeof(float) * (size_t)o->count);
        return BL_CLI_RUN;
    }
    case BL_OPTION_PATHS: {
        bl_paths *paths = o->value;
        if (!*v)
            return fail(err, errlen, "%s: an empty file name", o->name);
        if (paths->count >= o->count)
            return fail(err, errlen, "%s takes at most %d files", o->name, o->count);
        paths->path[paths->count++] = v;
        return BL_CLI_RUN;
    }
    case BL_OPTION_CUSTOM: {
        char why[400] = "";
        if (!o->parse(v, o->value, why, sizeof why))
            return fail(err, errlen, "%s: %s", o->name, why[0] ? why : "bad value");
        return BL_CLI_RUN;
    }
    case BL_OPTION_CHOICE:
        for (int i = 0; o->choices[i]; i++)
            if (strcmp(o->choices[i], v) == 0) {
                *(int *)o->value = i;
                return BL_CLI_RUN;
            }
        {
            char names[512], hint[96];
            int n = 0;
            while (o->choices[n])
                n++;
            list_names(names, sizeof names, o->choices, n, NULL);
            return fail(err, errlen, "%s: expected one of %s, got '%s'%s", o->name, names, v,
                        hint_after(v, o->choices, n, hint, sizeof hint));
        }
    }
    return BL_CLI_RUN;
}

/* What the loop over argv gathers for the checks after it. */
typedef struct parse_state {
    const char *method_name, *pass_arg; /* resolved once every option is known (--bench, the method) */
    bool bench_detail;                  /* an option that only --bench reads */
    bool bench_frames_given, bench_seconds_given;
} parse_state;

/* One common option's value, checked and stored. */
static bl_cli_status set_common(const bl_sample *s, const char *name, const char *value, bl_cli *cli, parse_state *ps,
                                char *err, size_t errlen)
{
    long iv;
    double dv;
    if (!strcmp(name, "--headless")) {
        cli->headless = true;
    } else if (!strcmp(name, "--backend")) {
        static const char *const names[] = {"auto", "glfw", "osmesa", "egl"};
        int found = -1;
        for (int k = 0; k < 4; k++)
            if (!strcmp(value, names[k]))
                found = k;
        char hint[96];
        if (found < 0)
            return fail(err, errlen, "--backend: expected one of auto, glfw, osmesa, egl, got '%s'%s", value,
                        hint_after(value, names, 4, hint, sizeof hint));
        cli->backend = (bl_backend_choice)found;
    } else if (!strcmp(name, "--size")) {
        int size[2];
        if (!parse_pair(value, 'x', 1, BL_SIZE_MAX, size))
            return fail(err, errlen, "--size: expected WxH with W and H in 1..%d, got '%s'", BL_SIZE_MAX, value);
        cli->width = size[0], cli->height = size[1];
    } else if (!strcmp(name, "--flybox")) {
        if (!*value)
            return fail(err, errlen, "--flybox: expected a serial device or 'sim'");
        cli->flybox = value;
    } else if (!strcmp(name, "--flybox-rate")) {
        if (!parse_long(value, &iv) || !bl_serial_rate_valid((int)iv))
            return fail(err, errlen,
                        "--flybox-rate: expected 2400, 4800, 9600, 19200, 38400, 57600 or 115200, got '%s'", value);
        cli->flybox_rate = (int)iv;
    } else if (!strcmp(name, "--deadzone")) {
        if (!bl_parse_decimal(value, &dv) || dv < 0 || dv >= 1 || bl_decimal_trouble(value, true))
            return fail_number(err, errlen, name, value, true, "--deadzone: expected a number in [0, 1), got '%s'",
                               value);
        cli->deadzone = (float)dv;
    } else if (!strcmp(name, "--gamepad")) {
        cli->gamepad = true;
    } else if (!strcmp(name, "--samples")) {
        if (!parse_long(value, &iv) || (iv != 1 && iv != 2 && iv != 4 && iv != 8))
            return fail(err, errlen, "--samples: expected 1, 2, 4 or 8 samples a pixel (multisampling), got '%s'",
                        value);
        cli->samples = (int)iv;
    } else if (!strcmp(name, "--blend")) {
        return bl_blend_parse(s, value, cli->blend, err, errlen);
    } else if (!strcmp(name, "--supersample")) {
        if (!parse_long(value, &iv) || iv < 1 || iv > BL_SUPERSAMPLE_MAX)
            return fail(err, errlen, "--supersample: expected N in 1..%d (N x N jittered frames averaged), got '%s'",
                        BL_SUPERSAMPLE_MAX, value);
        cli->supersample = (int)iv;
    } else if (!strcmp(name, "--texture-footprint")) {
        if (strcmp(value, "sample") && strcmp(value, "pixel"))
            return fail(err, errlen,
                        "--texture-footprint: expected sample (each sample reads textures at its own footprint) or "
                        "pixel (at the output pixel's), got '%s'",
                        value);
        cli->pixel_footprint = !strcmp(value, "pixel");
    } else if (!strcmp(name, "--frames")) {
        if (!parse_long(value, &iv) || iv < 1 || iv > BL_FRAMES_MAX)
            return fail(err, errlen, "--frames: expected an integer in 1..%d, got '%s'", BL_FRAMES_MAX, value);
        cli->frames = (int)iv;
    } else if (!strcmp(name, "--time")) {
        if (!bl_parse_decimal(value, &dv) || fabs(dv) > BL_TIME_LIMIT)
            return fail_number(err, errlen, name, value, false, "--time: expected seconds in [-%g, %g], got '%s'",
                               BL_TIME_LIMIT, BL_TIME_LIMIT, value);
        cli->time = dv;
    } else if (!strcmp(name, "--eye") || !strcmp(name, "--look") || !strcmp(name, "--light")) {
        bool light = !strcmp(name, "--light");
        if (light && !s->has_light)
            return fail(err, errlen, "--light: %s has no movable light", s->name);
        float *dst = light ? cli->light : !strcmp(name, "--eye") ? cli->eye : cli->look;
        char bad[128];
        if (!parse_vec3(value, dst, bad, sizeof bad))
            return fail_number(err, errlen, name, bad, true, "%s: expected X,Y,Z with each in [-%g, %g], got '%s'",
                               name, BL_COORD_LIMIT, BL_COORD_LIMIT, value);
        *(light ? &cli->has_light : !strcmp(name, "--eye") ? &cli->has_eye : &cli->has_look) = true;
    } else if (!strcmp(name, "--pixel")) {
        if (!parse_pair(value, ',', 0, BL_SIZE_MAX, cli->pixel))
            return fail(err, errlen, "--pixel: expected X,Y, whole pixels from the top left, got '%s'", value);
        cli->has_pixel = true;
    } else if (!strcmp(name, "--method")) {
        ps->method_name = value;
    } else if (!strcmp(name, "--pass")) {
        ps->pass_arg = value;
    } else if (is_path_option(name)) {
        if (!*value)
            return fail(err, errlen, "%s: empty path", name);
        const char **dst = !strcmp(name, "--out")          ? &cli->out
                           : !strcmp(name, "--step")       ? &cli->step_dir
                           : !strcmp(name, "--compare")    ? &cli->compare
                           : !strcmp(name, "--bench-json") ? &cli->bench_json
                                                           : &cli->bench_csv;
        *dst = value;
    } else if (!strcmp(name, "--bench")) {
        cli->bench = true;
    } else if (!strcmp(name, "--bench-frames")) {
        if (!parse_long(value, &iv) || iv < 1 || iv > BL_FRAMES_MAX)
            return fail(err, errlen, "--bench-frames: expected an integer in 1..%d, got '%s'", BL_FRAMES_MAX, value);
        cli->bench_frames = (int)iv;
        ps->bench_frames_given = true;
    } else if (!strcmp(name, "--bench-seconds") || !strcmp(name, "--bench-warmup")) {
        bool warmup = !strcmp(name, "--bench-warmup");
        if (!bl_parse_decimal(value, &dv) || dv > 3600 || dv < 0 || (!warmup && dv == 0))
            return fail_number(err, errlen, name, value, false, "%s: expected seconds in %s0, 3600], got '%s'", name,
                               warmup ? "[" : "(", value);
        *(warmup ? &cli->bench_warmup : &cli->bench_seconds) = dv;
        ps->bench_seconds_given = ps->bench_seconds_given || !warmup;
    } else if (!strcmp(name, "--hud")) {
        cli->hud = true;
    } else if (!strcmp(name, "--verbose") || !strcmp(name, "-v")) {
        cli->verbose = true;
    } else if (!strcmp(name, "--list-methods")) {
        cli->list_methods = true;
    } else if (!strcmp(name, "--list-passes")) {
        cli->list_passes = true;
    } else if (!strcmp(name, "--help") || !strcmp(name, "-h")) {
        cli->help = true;
    } else if (!strcmp(name, "--version")) {
        cli->version = true;
    }
    return BL_CLI_RUN;
}

/* --method NAME, or all (with --bench only). */
static bl_cli_status resolve_method(const bl_sample *s, const char *method_name, bl_cli *cli, char *err, size_t errlen)
{
    if (!method_name)
        return BL_CLI_RUN;
    if (!strcmp(method_name, "all")) {
        if (!cli->bench)
            return fail(err, errlen, "--method all needs --bench (it times and compares every method)");
        cli->method = -1;
    } else if ((cli->method = find_method(s, method_name)) < 0) {
        const char *names[BL_MAX_METHODS];
        for (int k = 0; k < s->method_count; k++)
            names[k] = s->methods[k].name;
        char list[512], hint[96];
        list_names(list, sizeof list, names, s->method_count, cli->bench ? "all" : NULL);
        return fail(err, errlen, "--method: unknown method '%s' (%sone of: %s)", method_name,
                    did_you_mean(method_name, names, s->method_count, hint, sizeof hint), list);
    }
    return BL_CLI_RUN;
}

/* --pass N|NAME within the method's passes; with --method all a name every method has. */
static bl_cli_status resolve_pass(const bl_sample *s, const char *pass_arg, bl_cli *cli, char *err, size_t errlen)
{
    if (!pass_arg)
        return BL_CLI_RUN;
    if (cli->method < 0) {
        /* --method all: the bench stops every method after the pass of that name (bench.c). */
        for (int m = 0; m < s->method_count; m++) {
            int passes[BL_MAX_PASSES], n = bl_method_passes(s, m, passes), found = 0;
            for (int k = 0; k < n; k++)
                found |= !strcmp(s->passes[passes[k]].name, pass_arg);
            if (!found)
                return fail(err, errlen,
                            "--pass with --method all needs the name of a pass every method has; "
                            "'%s' is not a pass of %s",
                            pass_arg, s->methods[m].name);
        }
        cli->stop_pass_name = pass_arg;
    } else {
        long iv;
        int passes[BL_MAX_PASSES];
        int n = bl_method_passes(s, cli->method, passes);
        if (parse_long(pass_arg, &iv)) {
            if (iv < 1 || iv > n)
                return fail(err, errlen, "--pass: expected a pass number in 1..%d or a name, got '%s'", n, pass_arg);
            cli->stop_pass = (int)iv - 1;
        } else {
            const char *names[BL_MAX_PASSES];
            for (int k = 0; k < n; k++) {
                names[k] = s->passes[passes[k]].name;
                if (!strcmp(names[k], pass_arg))
                    cli->stop_pass = k;
            }
            if (cli->stop_pass < 0) {
                char list[512], hint[96];
                list_names(list, sizeof list, names, n, NULL);
                return fail(err, errlen, "--pass: unknown pass '%s' (%sone of: %s, or 1..%d)", pass_arg,
                            did_you_mean(pass_arg, names, n, hint, sizeof hint), list, n);
            }
        }
    }
    return BL_CLI_RUN;
}

/* Options that make no sense together. */
/* The camera's view direction is look - eye in floats, normalised: points closer than a few
 * thousand float steps of their coordinates give a direction that is mostly rounding, and under
 * about 1e-7 none at all (cglm's normalisation returns zero, and the frame is blank). */
static bl_cli_status check_view(const bl_sample *s, const bl_cli *cli, char *err, size_t errlen)
{
    if (!cli->has_eye && !cli->has_look)
        return BL_CLI_RUN;
    const float *eye = cli->has_eye ? cli->eye : s->eye, *look = cli->has_look ? cli->look : s->look;
    double apart = 0, largest = 1;
    for (int k = 0; k < 3; k++) {
        double d = (double)(look[k] - eye[k]); /* as the camera computes it, in float */
        apart += d * d;
        largest = fmax(largest, fmax(fabs(eye[k]), fabs(look[k])));
    }
    apart = sqrt(apart);
    double least = 1e-4 * largest;
    if (apart < least) {
        const char *which = cli->has_eye && cli->has_look ? "--eye and --look"
                            : cli->has_eye                ? "--eye and the sample's look point"
                                                          : "--look and the sample's eye";
        if (apart == 0)
            return fail(err, errlen, "%s are the same point: the view direction would be undefined", which);
        return fail(err, errlen,
                    "%s are %.3g apart: the camera needs at least %.3g between them at these coordinates to tell "
                    "the view's direction (float precision)",
                    which, apart, least);
    }
    return BL_CLI_RUN;
}

static bl_cli_status check_combinations(const bl_cli *cli, const parse_state *ps, char *err, size_t errlen)
{
    if (ps->bench_detail && !cli->bench)
        return fail(err, errlen,
                    "--bench-frames, --bench-seconds, --bench-warmup, --bench-json and --bench-csv need --bench");
    if (cli->bench && (cli->out || cli->step_dir || cli->compare || cli->has_pixel))
        return fail(err, errlen, "--bench cannot be combined with --out, --step, --pixel or --compare");
    if (cli->has_pixel && (cli->pixel[0] >= cli->width || cli->pixel[1] >= cli->height))
        return fail(err, errlen, "--pixel: %d,%d is outside the %dx%d frame (x in 0..%d, y in 0..%d from the top left)",
                    cli->pixel[0], cli->pixel[1], cli->width, cli->height, cli->width - 1, cli->height - 1);
    if (cli->bench && cli->frames)
        return fail(err, errlen, "--bench times its own frames: --bench-frames N (or --bench-seconds S), not --frames");
    if (ps->bench_frames_given && ps->bench_seconds_given)
        return fail(err, errlen, "--bench-frames and --bench-seconds both say how long to time: give one of them");
    if (cli->pixel_footprint && cli->supersample == 1)
        return fail(err, errlen,
                    "--texture-footprint says how a supersampled frame's samples read textures: give "
                    "--supersample N (N of 2 or more) too");
    if (cli->supersample > 1 && (cli->step_dir || cli->has_pixel))
        return fail(err, errlen,
                    "--step and --pixel show the passes of one frame: not with --supersample, which averages many");
    return BL_CLI_RUN;
}

bl_cli_status bl_cli_parse(const bl_sample *s, int argc, char **argv, bl_cli *cli, char *err, size_t errlen)
{
    *cli = (bl_cli){.width = 1280,
                    .height = 720,
                    .method = 0,
                    .stop_pass = -1,
                    .flybox_rate = 19200,
                    .deadzone = 0.1f,
                    .bench_seconds = 5.0,
                    .bench_warmup = 1.0,
                    .samples = 1,
                    .supersample = 1,
                    .time = s->time};
    bool seen_common[COMMON_COUNT] = {0}, seen_sample[BL_MAX_OPTIONS] = {0};
    parse_state ps = {0};

    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (arg[0] != '-' || arg[1] == '\0')
            return fail(err, errlen, "unexpected argument '%s' (see --help)", arg);
        char name[64];
        const char *eq = strchr(arg, '=');
        size_t name_len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (name_len >= sizeof name)
            return fail(err, errlen, "unknown option '%.40s...' (see --help)", arg);
        memcpy(name, arg, name_len);
        name[name_len] = '\0';

        int common = -1, sample = -1;
        for (int k = 0; k < COMMON_COUNT; k++)
            if (strcmp(common_options[k].name, name) == 0)
                common = k;
        for (int k = 0; k < s->option_count && common < 0; k++)
            if (strcmp(s->options[k].name, name) == 0)
                sample = k;
        if (common < 0 && sample < 0) {
            const char *names[COMMON_COUNT + BL_MAX_OPTIONS];
            int n = 0;
            for (int k = 0; k < COMMON_COUNT; k++)
                names[n++] = common_options[k].name;
            for (int k = 0; k < s->option_count && n < COMMON_COUNT + BL_MAX_OPTIONS; k++)
                names[n++] = s->options[k].name;
            char hint[96];
            return fail(err, errlen, "unknown option '%s' (%ssee --help)", name,
                        did_you_mean(name, names, n, hint, sizeof hint));
        }
        bool takes_value = common >= 0 ? common_options[common].value : s->options[sample].type != BL_OPTION_FLAG;
        bool *seen = common >= 0 ? &seen_common[common] : &seen_sample[sample];
        if (*seen)
            return fail(err, errlen, "%s given more than once", name);
        *seen = true;
        const char *value = NULL;
        if (takes_value) {
            if (eq)
                value = eq + 1;
            else if (i + 1 < argc)
                value = argv[++i];
            else
                return fail(err, errlen, "%s needs a value (see --help)", name);
        } else if (eq) {
            return fail(err, errlen, "%s takes no value", name);
        }

        /* A file's name that is the next option is a missing value (--slices --out x.png), not a file. */
        bool takes_file = sample >= 0 ? s->options[sample].type == BL_OPTION_PATHS : is_path_option(name);
        if (takes_file && !eq && !strncmp(value, "--", 2))
            return fail(err, errlen, "%s needs a file name, got the option '%s' (a file named so: ./%s)", name, value,
                        value);
        if (common >= 0 && !strncmp(name, "--bench-", 8))
            ps.bench_detail = true;
        if (sample >= 0) {
            const bl_option *o = &s->options[sample];
            if (o->type == BL_OPTION_PATHS)
                ((bl_paths *)o->value)->count = 0;
            bl_cli_status st = bl_option_parse(o, value, err, errlen);
            /* A list of files: the arguments that follow, up to the next option. */
            while (st == BL_CLI_RUN && o->type == BL_OPTION_PATHS && !eq && i + 1 < argc && argv[i + 1][0] != '-')
                st = bl_option_parse(o, argv[++i], err, errlen);
            if (st != BL_CLI_RUN)
                return st;
            continue;
        }
        bl_cli_status st = set_common(s, name, value, cli, &ps, err, errlen);
        if (st != BL_CLI_RUN)
            return st;
    }
    if (cli->help || cli->version)
        return BL_CLI_EXIT_OK;
    bl_cli_status st = resolve_method(s, ps.method_name, cli, err, errlen);
    if (st == BL_CLI_RUN)
        st = resolve_pass(s, ps.pass_arg, cli, err, errlen);
    if (st == BL_CLI_RUN)
        st = check_combinations(cli, &ps, err, errlen);
    if (st == BL_CLI_RUN)
        st = check_blend_passes(s, cli, err, errlen);
    return st == BL_CLI_RUN ? check_view(s, cli, err, errlen) : st;
}

/* The sample's own options, each with its default unless its help says it already; the query's form
 * on a page (name=VALUE), the command line's in a terminal. */
static void print_own_options(const bl_sample *s, bool query)
{
    for (int i = 0; i < s->option_count; i++) {
        const bl_option *o = &s->options[i];
        char left[64];
        snprintf(left, sizeof left, "%s%s%s", query ? o->name + 2 : o->name, o->arg ? (query ? "=" : " ") : "",
                 o->arg ? o->arg : "");
        char given[64] = "";
        if (!strstr(o->help, "default")) {
            if (o->type == BL_OPTION_INT)
                snprintf(given, sizeof given, " (default %d)", *(const int *)o->value);
            else if (o->type == BL_OPTION_FLOAT)
                snprintf(given, sizeof given, " (default %g)", (double)*(const float *)o->value);
            else if (o->type == BL_OPTION_CHOICE)
                snprintf(given, sizeof given, " (default %s)", o->choices[*(const int *)o->value]);
        }
        /* Within 100 columns: a long name on a line of its own, a long help wrapped at a space. */
        char text[512];
        snprintf(text, sizeof text, "%s%s", o->help, given);
        if (strlen(left) > 24)
            printf("  %s\n%27s", left, "");
        else
            printf("  %-24s ", left);
        const char *t = text;
        while (strlen(t) > 73) {
            const char *cut = t + 73;
            while (cut > t && *cut != ' ')
                cut--;
            if (cut == t)
                break;
            printf("%.*s\n%27s", (int)(cut - t), t, "");
            t = cut + 1;
        }
        printf("%s\n", t);
    }
}

void bl_cli_print_help(const bl_sample *s, const char *program)
{
    bool long_title = strlen(s->name) + 2 + strlen(s->summary) > 100; /* within 100 columns */
    printf("%s:%s%s\n\nusage: %s [options]\n\n", s->name, long_title ? "\n  " : " ", s->summary, program);
    printf("  --headless               render offscreen (automatic when there is no display)\n"
           "  --backend auto|glfw|osmesa|egl\n"
           "  --size WxH               output size, W and H in 1..%d (default 1280x720)\n"
           "  --frames N               frames to render, then exit (headless default 1)\n"
           "  --time T                 animation time of the first frame, seconds (step 1/60 after; default %g)\n"
           "  --eye X,Y,Z --look X,Y,Z camera position and target\n",
           BL_SIZE_MAX, s->time);
    if (s->has_light)
        printf("  --light X,Y,Z            light position\n");
    printf("  --method NAME            technique variant (--list-methods); 'all' with --bench\n"
           "  --pass N|NAME            stop after that pass (--list-passes; keys 1-9 in a window)\n"
           "  --out FILE               write the last frame (png 8-bit, exr float, ...)\n"
           "  --step DIR               write every pass of the last frame: term, total, mask, steps.json\n"
           "  --pixel X,Y              print what every pass of the last frame did to that pixel (from the\n"
           "                           top left): term, blend with its numbers, total; with --step, pixel.json\n"
           "  --bench                  benchmark: a warm-up (--bench-warmup S, default 1), then timed frames:\n"
           "                           --bench-frames N of them, or for --bench-seconds S (default 5), not both;\n"
           "                           --bench-json FILE, --bench-csv FILE\n"
           "  --compare REF            print error metrics of the frame against image REF\n"
           "  --hud                    draw the HUD's text into a headless frame (a window has the panel; H)\n"
           "  --flybox DEV|sim         a BG Systems Flybox on serial device DEV, or the built-in emulator\n"
           "  --flybox-rate N          its rate (default 19200); --deadzone D (default 0.1, 0 none)\n"
           "  --gamepad                a gamepad, mapped onto the Flybox's axes and buttons\n"
           "  -v, --verbose            say which backend runs, and the last frame's HUD (all of it with --hud)\n"
           "  --samples N              multisample every pass: 1 (none), 2, 4 or 8 samples a pixel, as\n"
           "                           the GL allows (GL_MAX_SAMPLES), resolved before the frame is read\n"
           "  --supersample N          render N x N frames, each moved inside its pixels, and average them\n"
           "                           (1..16): the reference this way is the truth the bench measures by\n"
           "  --texture-footprint sample|pixel\n"
           "                           how those frames read textures: each at its own footprint, 1/N of\n"
           "                           a pixel (sample, the default: the scene's box-filtered image), or\n"
           "                           at the output pixel's (pixel: the pixel grid's filter, averaged)\n"
           "  --blend PASS=EQ:SRC:DST  draw that pass with another colour blend (GL's names: add:one:one),\n"
           "                           comma-separated for more passes; the technique's own is the default\n"
           "  --list-methods, --list-passes, --help, --version\n");
    if (s->option_count)
        printf("\n%s options:\n", s->name);
    print_own_options(s, false);
    printf("\nwindow keys (the panel does the same with the mouse):\n"
           "  1-9 stop after that pass, ] or Page Down next pass, [ or Page Up previous, 0 (zero) all\n"
           "  passes, T the pass's term alone or the total so far, M next method, O (letter) next option,\n"
           "  + and - step it, Space pause,\n"
           "  A the next count of samples a pixel (--samples), D the difference from the truth (|frame -\n"
           "  truth| x 32, its PSNR; pauses the clock while the truth is computed),\n"
           "  H the panel (or HUD), F12 screenshot, Ctrl+click a pixel's history (Esc clears it), Esc quit;\n"
           "  drag to orbit, scroll to zoom.\n");
    if (s->keys_help)
        printf("%s's own keys:\n  %s.\n", s->name, s->keys_help);
    printf("exit status: 0 ok, 1 run-time failure, 2 bad usage.\n");
}

void bl_cli_print_page_keys(const bl_sample *s)
{
    printf("%s's page takes these keys in its query (?time=1.5&method=NAME: each a long option of the\n"
           "native program, without its dashes):\n"
           "  size=WxH                 the frame's size, W and H in 1..%d (default 1280x720)\n"
           "  time=T                   the animation's time of the first frame, seconds (default %g)\n"
           "  eye=X,Y,Z look=X,Y,Z     the camera's position and target\n",
           s->name, BL_SIZE_MAX, s->time);
    if (s->has_light)
        printf("  light=X,Y,Z              the light's position\n");
    printf("  method=NAME              the technique's variant (the method selector lists them)\n"
           "  pass=N|NAME              stop after that pass (the stepper steps them)\n"
           "  pixel=X,Y                that pixel's history beside the frame (from the top left), as a click\n"
           "  samples=N                multisample every pass: 1, 2, 4 or 8 samples a pixel, as WebGL allows\n"
           "  supersample=N            N x N frames a frame, each moved inside its pixels, averaged (1..16)\n"
           "  blend=PASS=EQ:SRC:DST    draw that pass with another colour blend (GL's names: add:one:one)\n"
           "  hud                      draw the HUD's text into the frame\n"
           "  dump                     the frame at time, as a PNG data URL in the page (for scripts)\n");
    if (s->option_count)
        printf("\n%s's own:\n", s->name);
    print_own_options(s, true);
    printf("\nWhat the native program writes or measures (out, step, bench, compare) a page does not.\n");
}

bool bl_option_adjustable(const bl_option *o)
{
    return o->type == BL_OPTION_INT || o->type == BL_OPTION_FLOAT || o->type == BL_OPTION_CHOICE ||
           o->type == BL_OPTION_FLAG;
}

int bl_option_next_adjustable(const bl_sample *s, int option)
{
    for (int i = option + 1; i < s->option_count; i++)
        if (bl_option_adjustable(&s->options[i]))
            return i;
    return -1;
}

double bl_option_step_size(const bl_option *o)
{
    if (o->type != BL_OPTION_FLOAT)
        return 1;
    /* A round number (1, 2 or 5 times a power of ten): at most a tenth of the value, and at least a
     * thousandth of the range, so a value near 0 still moves. */
    double want = fmax(0.1 * fabs((double)*(const float *)o->value), (o->max - o->min) / 1000);
    double decade = pow(10, floor(log10(want > 0 ? want : 1e-6)));
    return want >= 5 * decade ? 5 * decade : want >= 2 * decade ? 2 * decade : decade;
}

void bl_option_step(const bl_option *o, int dir)
{
    switch (o->type) {
    case BL_OPTION_INT: {
        int *v = o->value;
        double next = (double)*v + dir;
        *v = (int)(next < o->min ? o->min : next > o->max ? o->max : next);
        break;
    }
    case BL_OPTION_FLOAT: {
        float *v = o->value;
        double step = bl_option_step_size(o);
        double next = step * round(((double)*v + dir * step) / step); /* on the step's grid: round numbers */
        *v = (float)(next < o->min ? o->min : next > o->max ? o->max : next);
        break;
    }
    case BL_OPTION_CHOICE: {
        int *v = o->value, n = 0;
        while (o->choices[n])
            n++;
        *v = ((*v + dir) % n + n) % n;
        break;
    }
    case BL_OPTION_FLAG: *(bool *)o->value = !*(bool *)o->value; break;
    default: break;
    }
}

void bl_option_text(const bl_option *o, char *out, size_t size)
{
    switch (o->type) {
    case BL_OPTION_INT: snprintf(out, size, "%s %d in [%g, %g]", o->name, *(int *)o->value, o->min, o->max); break;
    case BL_OPTION_FLOAT:
        snprintf(out, size, "%s %.4g in [%g, %g]", o->name, *(float *)o->value, o->min, o->max);
        break;
    case BL_OPTION_CHOICE: snprintf(out, size, "%s %s", o->name, o->choices[*(int *)o->value]); break;
    case BL_OPTION_FLAG: snprintf(out, size, "%s %s", o->name, *(bool *)o->value ? "on" : "off"); break;
    default: snprintf(out, size, "%s", o->name); break;
    }
}
