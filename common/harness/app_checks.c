/* What a run checks before its first frame (app_checks.h): the lists --list-methods and
 * --list-passes print, whether it wants a window, whether headless it writes anything, and its
 * paths: each output writable, none the same file as another or an input. */
#include "app_checks.h"

#include <stdio.h>
#include <string.h>

#include "files.h"

int bl_app_print_lists(const bl_sample *s, const bl_cli *cli)
{
    int method_w = 0, pass_w = 0; /* columns as wide as the longest name */
    for (int i = 0; i < s->method_count; i++)
        method_w = (int)strlen(s->methods[i].name) > method_w ? (int)strlen(s->methods[i].name) : method_w;
    for (int i = 0; i < s->pass_count; i++)
        pass_w = (int)strlen(s->passes[i].name) > pass_w ? (int)strlen(s->passes[i].name) : pass_w;
    if (cli->list_methods)
        for (int i = 0; i < s->method_count; i++)
            printf("%-*s  %s%s\n", method_w, s->methods[i].name, s->methods[i].summary,
                   s->methods[i].reference ? " [reference]" : "");
    if (cli->list_passes) {
        int methods = cli->method >= 0 ? 1 : s->method_count;
        for (int m = 0; m < methods; m++) {
            int method = cli->method >= 0 ? cli->method : m;
            int passes[BL_MAX_PASSES], n = bl_method_passes(s, method, passes);
            if (cli->list_methods || methods > 1 || cli->method >= 0)
                printf("%s:\n", s->methods[method].name);
            for (int i = 0; i < n; i++)
                printf("  %2d %-*s  %s\n", i + 1, pass_w, s->passes[passes[i]].name, s->passes[passes[i]].summary);
        }
    }
    return 0;
}

/* No output may be an input or another output: --out r.png --compare r.png would replace the
 * reference it compares with, equal --bench-json and --bench-csv paths would lose one report. */
static bool paths_distinct(const bl_app *app, char *err, size_t errlen)
{
    const bl_cli *c = &app->cli;
    const char *outputs[][2] = {{"--out", c->out}, {"--bench-json", c->bench_json}, {"--bench-csv", c->bench_csv}};
    const char *inputs[1 + BL_MAX_OPTIONS * BL_MAX_PATHS][2] = {{"--compare", c->compare}};
    int n_in = 1;
    for (int i = 0; i < app->sample->option_count; i++) {
        const bl_option *o = &app->sample->options[i];
        if (o->type == BL_OPTION_PATHS)
            for (int k = 0; k < ((const bl_paths *)o->value)->count; k++) {
                inputs[n_in][0] = o->name;
                inputs[n_in++][1] = ((const bl_paths *)o->value)->path[k];
            }
    }
    for (int i = 0; i < BL_COUNT(outputs); i++) {
        if (!outputs[i][1])
            continue;
        if (c->step_dir && bl_file_inside(outputs[i][1], c->step_dir)) {
            snprintf(err, errlen, "%s %s is inside --step %s, which the step run replaces whole", outputs[i][0],
                     outputs[i][1], c->step_dir);
            return false;
        }
        for (int k = 0; k < n_in; k++)
            if (inputs[k][1] && bl_file_same(outputs[i][1], inputs[k][1])) {
                snprintf(err, errlen, "%s %s is also %s: it would be replaced by what it is read for", outputs[i][0],
                         outputs[i][1], inputs[k][0]);
                return false;
            }
        for (int k = i + 1; k < BL_COUNT(outputs); k++)
            if (outputs[k][1] && bl_file_same(outputs[i][1], outputs[k][1])) {
                snprintf(err, errlen, "%s and %s name the same file %s: one would replace the other", outputs[i][0],
                         outputs[k][0], outputs[i][1]);
                return false;
            }
    }
    return true;
}

/* Everything the command line names is checked before a context is made: nothing is rendered
 * for a run that would fail at its end. From here on every output waits under a temporary name
 * until the run's end (bl_file_hold_all), and a step directory is staged beside its target: a run
 * that fails takes back all of it (bl_file_cleanup_run) and leaves every old output as it was. */
/* Whether the run will draw in a window: glfw asked for, or found by auto with a display. */
bool bl_app_wants_window(const bl_cli *c)
{
    return !c->headless && (c->backend == BL_BACKEND_GLFW || (c->backend == BL_BACKEND_AUTO && bl_display_available()));
}

/* Headless, a run shows nothing: it must write something, or it rendered for no one. */
bool bl_app_writes_something(const bl_app *app)
{
    const bl_cli *c = &app->cli;
    return c->out || c->step_dir || c->has_pixel || c->bench || c->compare || c->verbose ||
           (app->sample->writes && app->sample->writes());
}

int bl_app_check_paths(bl_app *app)
{
    const bl_cli *c = &app->cli;
    char err[512];

    /* The frames an animated --out gets: --frames, or one headless, or a window's until it is closed (0). */
    int frames = c->frames ? c->frames : bl_app_wants_window(c) ? 0 : 1;
    int status = c->out ? bl_image_check_output(c->out, c->width, c->height, frames, err, sizeof err) : 0;
    if (!status && c->bench_json)
        status = bl_file_check_output(c->bench_json, err, sizeof err);
    if (!status && c->bench_csv)
        status = bl_file_check_output(c->bench_csv, err, sizeof err);
    if (!status && !paths_distinct(app, err, sizeof err))
        status = 2;
    if (!status && c->step_dir)
        status = bl_file_stage_directory(c->step_dir, &app->step_staging, err, sizeof err);
    if (status) {
        bl_error("%s", err);
        return status;
    }
    bl_file_hold_all(true);
    return 0;
}
