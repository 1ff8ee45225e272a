/* libFuzzer target for the command line parser: the input is split into arguments at newlines and
 * parsed against a sample that has an option of every kind. Whatever the arguments, the parser
 * returns (no crash, no hang, no read past them); when it accepts them, every value is in range.
 * With -DREPLAY it is a program that runs the committed seeds, and every truncation of them. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sample.h"
#include "cli.h"

static int grid, choice;
static float gain, plane[4];
static bool flag;
static bl_paths paths;
static float custom;

static bool parse_custom(const char *text, void *value, char *err, size_t errlen)
{
    char *end;
    double v = strtod(text, &end);
    if (*end || !(v > 0 && v <= 1)) {
        snprintf(err, errlen, "expected (0, 1]");
        return false;
    }
    *(float *)value = (float)v;
    return true;
}

static const char *const choices[] = {"a", "bb", NULL};
static const bl_option options[] = {
    BL_INT("--grid", "N", "", &grid, 1, 64),
    BL_FLOAT("--gain", "K", "", &gain, 0, 8),
    BL_CHOICE("--pick", "a|bb", "", &choice, choices),
    BL_FLAG("--flag", "", &flag),
    BL_FLOATS("--plane", "A,B,C,D", "", plane, 4, -10, 10),
    BL_PATHS("--files", "A...", "", &paths, 4),
    BL_CUSTOM("--dvr", "F", "", &custom, parse_custom, NULL),
};
static const bl_pass_info passes[] = {{"one", ""}, {"two", ""}};
static const bl_method_info methods[] = {{"m1", "", .passes = 1}, {"m2", "", .reference = true}};
static const bl_sample sample = {.name = "fuzz",
                                 .passes = passes,
                                 .pass_count = 2,
                                 .methods = methods,
                                 .method_count = 2,
                                 .options = options,
                                 .option_count = 7,
                                 .has_light = true,
                                 .eye = {0, 0, 1}};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4096)
        return 0;
    char *text = malloc(size + 1), *argv[130];
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    int argc = 0;
    argv[argc++] = "fuzz";
    for (char *p = text, *line; argc < 129 && (line = p) != NULL;) {
        p = strchr(p, '\n');
        if (p)
            *p++ = '\0';
        argv[argc++] = line;
        if (!p)
            break;
    }
    argv[argc] = NULL;
    bl_cli cli;
    char err[512];
    grid = 1, gain = 0, choice = 0, flag = false, paths.count = 0, custom = 0.5f;
    if (bl_cli_parse(&sample, argc, argv, &cli, err, sizeof err) == BL_CLI_RUN) {
        if (grid < 1 || grid > 64 || !(gain >= 0 && gain <= 8) || choice < 0 || choice > 1 || paths.count > 4 ||
            !(custom > 0 && custom <= 1) || cli.width < 1 || cli.height < 1 || !isfinite(cli.time))
            __builtin_trap();
        for (int k = 0; k < 4; k++)
            if (!(plane[k] >= -10 && plane[k] <= 10))
                __builtin_trap();
    } else if (!memchr(err, '\0', sizeof err) || strchr(err, '\n')) {
        __builtin_trap(); /* the reason is one line */
    }
    free(text);
    return 0;
}

#ifdef REPLAY
#include "replay.h"
int main(int argc, char **argv) { return replay_main(argc, argv, 0); }
#endif
