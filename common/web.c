/* The page's side of a run (the Emscripten build only): what the page's script (web/bumplogo.js)
 * asks of the running sample, as JSON, and what it tells it. Everything it changes goes through
 * the same input as the window's keys (backend_web.c queues it), so the page and the window step,
 * switch and pick alike. */
#include <emscripten.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app_internal.h"
#include "cli.h"

bl_input *bl_web_pending(void);      /* backend_web.c */
void bl_web_queue_key(int key);
bool bl_web_float_targets(void);

static struct {
    bl_app *app;
    bl_text describe, state;
} web;

static void json_string(bl_text *j, const char *s)
{
    bl_text_printf(j, "\"");
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            bl_text_printf(j, "\\%c", c);
        else if (c == '\n')
            bl_text_printf(j, "\\n");
        else if (c < 32)
            bl_text_printf(j, "\\u%04x", c);
        else
            bl_text_printf(j, "%c", c);
    }
    bl_text_printf(j, "\"");
}

void bl_web_started(bl_app *app)
{
    web.app = app;
    emscripten_run_script("if (Module.blStarted) Module.blStarted()");
}

void bl_web_finished(int status)
{
    char script[64];
    snprintf(script, sizeof script, "if (Module.blFinished) Module.blFinished(%d)", status);
    emscripten_run_script(script);
}

static const char *const type_names[] = {"int", "float", "choice", "flag", "floats", "paths", "custom"};

/* The sample as the page builds itself from it: methods with their passes, options with ranges. */
EMSCRIPTEN_KEEPALIVE const char *bl_web_describe(void)
{
    const bl_app *app = web.app;
    if (!app)
        return "null";
    const bl_sample *s = app->sample;
    bl_text *j = &web.describe;
    j->length = 0;
    bl_text_printf(j, "{\"name\": ");
    json_string(j, s->name);
    bl_text_printf(j, ", \"summary\": ");
    json_string(j, s->summary);
    bl_text_printf(j, ", \"size\": [%d, %d], \"float_targets\": %s, \"methods\": [", app->cli.width, app->cli.height,
                   bl_web_float_targets() ? "true" : "false");
    for (int m = 0; m < s->method_count; m++) {
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, m, passes);
        bl_text_printf(j, "%s{\"name\": ", m ? ", " : "");
        json_string(j, s->methods[m].name);
        bl_text_printf(j, ", \"summary\": ");
        json_string(j, s->methods[m].summary);
        bl_text_printf(j, ", \"reference\": %s, \"float\": %s, \"passes\": [", s->methods[m].reference ? "true" : "false",
                       s->methods[m].target_format ? "true" : "false");
        for (int i = 0; i < n; i++) {
            bl_text_printf(j, "%s{\"name\": ", i ? ", " : "");
            json_string(j, s->passes[passes[i]].name);
            bl_text_printf(j, ", \"summary\": ");
            json_string(j, s->passes[passes[i]].summary);
            bl_text_printf(j, "}");
        }
        bl_text_printf(j, "]}");
    }
    bl_text_printf(j, "], \"options\": [");
    for (int i = 0; i < s->option_count; i++) {
        const bl_option *o = &s->options[i];
        bl_text_printf(j, "%s{\"name\": ", i ? ", " : "");
        json_string(j, o->name);
        bl_text_printf(j, ", \"arg\": ");
        json_string(j, o->arg);
        bl_text_printf(j, ", \"help\": ");
        json_string(j, o->help);
        bl_text_printf(j, ", \"type\": \"%s\", \"min\": %.9g, \"max\": %.9g, \"count\": %d, \"choices\": [",
                       type_names[o->type], o->min, o->max, o->count);
        for (int k = 0; o->type == BL_OPTION_CHOICE && o->choices[k]; k++) {
            bl_text_printf(j, "%s", k ? ", " : "");
            json_string(j, o->choices[k]);
        }
        bl_text_printf(j, "]}");
    }
    bl_text_printf(j, "]}");
    return j->data;
}

static void option_value(bl_text *j, const bl_option *o)
{
    switch (o->type) {
    case BL_OPTION_INT: bl_text_printf(j, "%d", *(const int *)o->value); break;
    case BL_OPTION_FLOAT: bl_text_printf(j, "%.6g", *(const float *)o->value); break;
    case BL_OPTION_CHOICE: json_string(j, o->choices[*(const int *)o->value]); break;
    case BL_OPTION_FLAG: bl_text_printf(j, "%s", *(const bool *)o->value ? "true" : "false"); break;
    case BL_OPTION_FLOATS:
        bl_text_printf(j, "\"");
        for (int k = 0; k < o->count; k++)
            bl_text_printf(j, "%s%.6g", k ? "," : "", ((const float *)o->value)[k]);
        bl_text_printf(j, "\"");
        break;
    default: bl_text_printf(j, "null"); break; /* set only through the query */
    }
}

/* What the page shows each moment: the method, the pass it stops at with its blend, the view, the
 * frame time, the options' values, a clicked pixel's history. */
EMSCRIPTEN_KEEPALIVE const char *bl_web_state(void)
{
    const bl_app *app = web.app;
    if (!app)
        return "null";
    const bl_sample *s = app->sample;
    bl_text *j = &web.state;
    j->length = 0;
    char blend[200] = "";
    if (app->stop >= 0 && app->shown_blend_states > 0)
        bl_step_operation_text(&app->shown_blend, blend, sizeof blend);
    else if (app->stop >= 0)
        snprintf(blend, sizeof blend, "(drew nothing here)");
    bl_text_printf(j, "{\"method\": %d, \"stop\": %d, \"term\": %s, \"time\": %.4f, \"frame_ms\": %.3f, \"blend\": ",
                   app->frame.method, app->stop, app->show_term ? "true" : "false", app->frame.time, app->frame.frame_ms);
    json_string(j, blend);
    bl_text_printf(j, ", \"mixed\": %s, \"options\": [", app->shown_blend_states > 1 ? "true" : "false");
    for (int i = 0; i < s->option_count; i++) {
        bl_text_printf(j, "%s", i ? ", " : "");
        option_value(j, &s->options[i]);
    }
    /* The sample's own HUD line (07's factor, 08's device), or the input's warning (no gamepad). */
    const char *own = s->hud_text ? s->hud_text() : app->frame.input.warning;
    bl_text_printf(j, "], \"status\": ");
    json_string(j, own);
    bl_text_printf(j, ", \"pixel\": ");
    if (app->picked)
        bl_text_printf(j, "[%d, %d]", app->pick_pixel[0], app->pick_pixel[1]);
    else
        bl_text_printf(j, "null");
    bl_text_printf(j, ", \"history\": ");
    json_string(j, app->picked ? app->pick_full.data : "");
    bl_text_printf(j, "}");
    return j->data;
}

/* A key as the window has them: '[' ']' '0'-'9' passes, 'T' term or total, ' ' pause, 'H' HUD. */
EMSCRIPTEN_KEEPALIVE void bl_web_key(int key) { bl_web_queue_key(key); }

/* "method" N (its index), or "option" "--name value". (A click is the canvas's own, backend_web.c.) */
EMSCRIPTEN_KEEPALIVE void bl_web_set(const char *what, const char *value)
{
    bl_input *in = bl_web_pending();
    if (!strcmp(what, "method")) {
        in->set_method = 1 + atoi(value);
    } else if (!strcmp(what, "option")) {
        snprintf(in->set_option, sizeof in->set_option, "%s", value);
    }
}
