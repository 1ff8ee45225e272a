#include "cli_parts.h"
#include "serial.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bl_cli_status bl_cli_fail(char *err, size_t errlen, const char *format, ...)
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

/* The common options whose value is a file's or directory's path. */
static bool is_path_option(const char *name)
{
    return !strcmp(name, "--out") || !strcmp(name, "--step") || !strcmp(name, "--compare") ||
           !strcmp(name, "--bench-json") || !strcmp(name, "--bench-csv");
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
        return bl_cli_fail(err, errlen, "%s: '%s' %s", name, value, trouble);
    va_list args;
    va_start(args, format);
    vsnprintf(err, errlen, format, args);
    va_end(args);
    return BL_CLI_USAGE_ERROR;
}

/* "AsepB": two integers in [lo, hi] around the separator, as --size's WxH and --pixel's X,Y. */
bool bl_parse_pair(const char *s, char separator, long lo, long hi, int out[2])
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
            return bl_cli_fail(err, errlen, "%s: expected an integer in %.0f..%.0f, got '%s'", o->name, o->min, o->max,
                               v);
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
                return bl_cli_fail(err, errlen, "%s: expected %d comma-separated numbers in [%g, %g], got '%s'",
                                   o->name, o->count, o->min, o->max, v);
            memcpy(part, p, len), part[len] = 0;
            double d = bl_cli_decimal_strtod(part, &end);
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
            return bl_cli_fail(err, errlen, "%s: an empty file name", o->name);
        if (paths->count >= o->count)
            return bl_cli_fail(err, errlen, "%s takes at most %d files", o->name, o->count);
        paths->path[paths->count++] = v;
        return BL_CLI_RUN;
    }
    case BL_OPTION_CUSTOM: {
        char why[400] = "";
        if (!o->parse(v, o->value, why, sizeof why))
            return bl_cli_fail(err, errlen, "%s: %s", o->name, why[0] ? why : "bad value");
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
            bl_cli_list_names(names, sizeof names, o->choices, n, NULL);
            return bl_cli_fail(err, errlen, "%s: expected one of %s, got '%s'%s", o->name, names, v,
                               bl_cli_hint_after(v, o->choices, n, hint, sizeof hint));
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
            return bl_cli_fail(err, errlen, "--backend: expected one of auto, glfw, osmesa, egl, got '%s'%s", value,
                               bl_cli_hint_after(value, names, 4, hint, sizeof hint));
        cli->backend = (bl_backend_choice)found;
    } else if (!strcmp(name, "--size")) {
        int size[2];
        if (!bl_parse_pair(value, 'x', 1, BL_SIZE_MAX, size))
            return bl_cli_fail(err, errlen, "--size: expected WxH with W and H in 1..%d, got '%s'", BL_SIZE_MAX, value);
        cli->width = size[0], cli->height = size[1];
    } else if (!strcmp(name, "--flybox")) {
        if (!*value)
            return bl_cli_fail(err, errlen, "--flybox: expected a serial device or 'sim'");
        cli->flybox = value;
    } else if (!strcmp(name, "--flybox-rate")) {
        if (!parse_long(value, &iv) || !bl_serial_rate_valid((int)iv))
            return bl_cli_fail(err, errlen,
                               "--flybox-rate: expected 2400, 4800, 9600, 19200, 38400, 57600 or 115200, got '%s'",
                               value);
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
            return bl_cli_fail(err, errlen,
                               "--samples: expected 1, 2, 4 or 8 samples a pixel (multisampling), got '%s'", value);
        cli->samples = (int)iv;
    } else if (!strcmp(name, "--blend")) {
        return bl_blend_parse(s, value, cli->blend, err, errlen);
    } else if (!strcmp(name, "--supersample")) {
        if (!parse_long(value, &iv) || iv < 1 || iv > BL_SUPERSAMPLE_MAX)
            return bl_cli_fail(err, errlen,
                               "--supersample: expected N in 1..%d (N x N jittered frames averaged), got '%s'",
                               BL_SUPERSAMPLE_MAX, value);
        cli->supersample = (int)iv;
    } else if (!strcmp(name, "--texture-footprint")) {
        if (strcmp(value, "sample") && strcmp(value, "pixel"))
            return bl_cli_fail(
                err, errlen,
                "--texture-footprint: expected sample (each sample reads textures at its own footprint) or "
                "pixel (at the output pixel's), got '%s'",
                value);
        cli->pixel_footprint = !strcmp(value, "pixel");
    } else if (!strcmp(name, "--frames")) {
        if (!parse_long(value, &iv) || iv < 1 || iv > BL_FRAMES_MAX)
            return bl_cli_fail(err, errlen, "--frames: expected an integer in 1..%d, got '%s'", BL_FRAMES_MAX, value);
        cli->frames = (int)iv;
    } else if (!strcmp(name, "--time")) {
        if (!bl_parse_decimal(value, &dv) || fabs(dv) > BL_TIME_LIMIT)
            return fail_number(err, errlen, name, value, false, "--time: expected seconds in [-%g, %g], got '%s'",
                               BL_TIME_LIMIT, BL_TIME_LIMIT, value);
        cli->time = dv;
    } else if (!strcmp(name, "--eye") || !strcmp(name, "--look") || !strcmp(name, "--light")) {
        bool light = !strcmp(name, "--light");
        if (light && !s->has_light)
            return bl_cli_fail(err, errlen, "--light: %s has no movable light", s->name);
        float *dst = light ? cli->light : !strcmp(name, "--eye") ? cli->eye : cli->look;
        char bad[128];
        if (!parse_vec3(value, dst, bad, sizeof bad))
            return fail_number(err, errlen, name, bad, true, "%s: expected X,Y,Z with each in [-%g, %g], got '%s'",
                               name, BL_COORD_LIMIT, BL_COORD_LIMIT, value);
        *(light ? &cli->has_light : !strcmp(name, "--eye") ? &cli->has_eye : &cli->has_look) = true;
    } else if (!strcmp(name, "--pixel")) {
        if (!bl_parse_pair(value, ',', 0, BL_SIZE_MAX, cli->pixel))
            return bl_cli_fail(err, errlen, "--pixel: expected X,Y, whole pixels from the top left, got '%s'", value);
        cli->has_pixel = true;
    } else if (!strcmp(name, "--method")) {
        ps->method_name = value;
    } else if (!strcmp(name, "--pass")) {
        ps->pass_arg = value;
    } else if (is_path_option(name)) {
        if (!*value)
            return bl_cli_fail(err, errlen, "%s: empty path", name);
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
            return bl_cli_fail(err, errlen, "--bench-frames: expected an integer in 1..%d, got '%s'", BL_FRAMES_MAX,
                               value);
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
            return bl_cli_fail(err, errlen, "--method all needs --bench (it times and compares every method)");
        cli->method = -1;
    } else if ((cli->method = bl_cli_find_method(s, method_name)) < 0) {
        const char *names[BL_MAX_METHODS];
        for (int k = 0; k < s->method_count; k++)
            names[k] = s->methods[k].name;
        char list[512], hint[96];
        bl_cli_list_names(list, sizeof list, names, s->method_count, cli->bench ? "all" : NULL);
        return bl_cli_fail(err, errlen, "--method: unknown method '%s' (%sone of: %s)", method_name,
                           bl_cli_did_you_mean(method_name, names, s->method_count, hint, sizeof hint), list);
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
                return bl_cli_fail(err, errlen,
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
                return bl_cli_fail(err, errlen, "--pass: expected a pass number in 1..%d or a name, got '%s'", n,
                                   pass_arg);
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
                bl_cli_list_names(list, sizeof list, names, n, NULL);
                return bl_cli_fail(err, errlen, "--pass: unknown pass '%s' (%sone of: %s, or 1..%d)", pass_arg,
                                   bl_cli_did_you_mean(pass_arg, names, n, hint, sizeof hint), list, n);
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
            return bl_cli_fail(err, errlen, "%s are the same point: the view direction would be undefined", which);
        return bl_cli_fail(
            err, errlen,
            "%s are %.3g apart: the camera needs at least %.3g between them at these coordinates to tell "
            "the view's direction (float precision)",
            which, apart, least);
    }
    return BL_CLI_RUN;
}

static bl_cli_status check_combinations(const bl_cli *cli, const parse_state *ps, char *err, size_t errlen)
{
    if (ps->bench_detail && !cli->bench)
        return bl_cli_fail(
            err, errlen, "--bench-frames, --bench-seconds, --bench-warmup, --bench-json and --bench-csv need --bench");
    if (cli->bench && (cli->out || cli->step_dir || cli->compare || cli->has_pixel))
        return bl_cli_fail(err, errlen, "--bench cannot be combined with --out, --step, --pixel or --compare");
    if (cli->has_pixel && (cli->pixel[0] >= cli->width || cli->pixel[1] >= cli->height))
        return bl_cli_fail(err, errlen,
                           "--pixel: %d,%d is outside the %dx%d frame (x in 0..%d, y in 0..%d from the top left)",
                           cli->pixel[0], cli->pixel[1], cli->width, cli->height, cli->width - 1, cli->height - 1);
    if (cli->bench && cli->frames)
        return bl_cli_fail(err, errlen,
                           "--bench times its own frames: --bench-frames N (or --bench-seconds S), not --frames");
    if (ps->bench_frames_given && ps->bench_seconds_given)
        return bl_cli_fail(err, errlen,
                           "--bench-frames and --bench-seconds both say how long to time: give one of them");
    if (cli->pixel_footprint && cli->supersample == 1)
        return bl_cli_fail(err, errlen,
                           "--texture-footprint says how a supersampled frame's samples read textures: give "
                           "--supersample N (N of 2 or more) too");
    if (cli->supersample > 1 && (cli->step_dir || cli->has_pixel))
        return bl_cli_fail(
            err, errlen,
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
            return bl_cli_fail(err, errlen, "unexpected argument '%s' (see --help)", arg);
        char name[64];
        const char *eq = strchr(arg, '=');
        size_t name_len = eq ? (size_t)(eq - arg) : strlen(arg);
        if (name_len >= sizeof name)
            return bl_cli_fail(err, errlen, "unknown option '%.40s...' (see --help)", arg);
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
            return bl_cli_fail(err, errlen, "unknown option '%s' (%ssee --help)", name,
                               bl_cli_did_you_mean(name, names, n, hint, sizeof hint));
        }
        bool takes_value = common >= 0 ? common_options[common].value : s->options[sample].type != BL_OPTION_FLAG;
        bool *seen = common >= 0 ? &seen_common[common] : &seen_sample[sample];
        if (*seen)
            return bl_cli_fail(err, errlen, "%s given more than once", name);
        *seen = true;
        const char *value = NULL;
        if (takes_value) {
            if (eq)
                value = eq + 1;
            else if (i + 1 < argc)
                value = argv[++i];
            else
                return bl_cli_fail(err, errlen, "%s needs a value (see --help)", name);
        } else if (eq) {
            return bl_cli_fail(err, errlen, "%s takes no value", name);
        }

        /* A file's name that is the next option is a missing value (--slices --out x.png), not a file. */
        bool takes_file = sample >= 0 ? s->options[sample].type == BL_OPTION_PATHS : is_path_option(name);
        if (takes_file && !eq && !strncmp(value, "--", 2))
            return bl_cli_fail(err, errlen, "%s needs a file name, got the option '%s' (a file named so: ./%s)", name,
                               value, value);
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
        st = bl_cli_check_blend_passes(s, cli, err, errlen);
    return st == BL_CLI_RUN ? check_view(s, cli, err, errlen) : st;
}
