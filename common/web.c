/* The page's side of a run (the Emscripten build only): what the page's script (web/bumplogo.js)
 * asks of the running sample, as JSON, and what it tells it. It sees the run through controls.h
 * alone, and everything it changes goes through the same controls as the window's keys (a key
 * through backend_web.c's queue, a method or an option as a request), so the page and the window
 * step, switch and pick alike. */
#include <emscripten.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controls.h"
#include "json.h"
#include "web.h"

static struct {
    bool started;
    bl_text describe, state;
} web;

void bl_web_started(void)
{
    web.started = true;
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
    bl_run_view v;
    if (!web.started || !bl_controls_view(&v))
        return "null";
    const bl_sample *s = v.sample;
    bl_text *j = &web.describe;
    j->length = 0;
    bl_text_printf(j, "{\"name\": ");
    bl_json_string(j, s->name);
    bl_text_printf(j, ", \"summary\": ");
    bl_json_string(j, s->summary);
    bl_text_printf(j, ", \"size\": [%d, %d], \"float_targets\": %s, \"methods\": [", v.width, v.height,
                   bl_web_float_targets() ? "true" : "false");
    for (int m = 0; m < s->method_count; m++) {
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, m, passes);
        bl_text_printf(j, "%s{\"name\": ", m ? ", " : "");
        bl_json_string(j, s->methods[m].name);
        bl_text_printf(j, ", \"summary\": ");
        bl_json_string(j, s->methods[m].summary);
        bl_text_printf(j, ", \"reference\": %s, \"float\": %s, \"passes\": [",
                       s->methods[m].reference ? "true" : "false", s->methods[m].target_format ? "true" : "false");
        for (int i = 0; i < n; i++) {
            bl_text_printf(j, "%s{\"name\": ", i ? ", " : "");
            bl_json_string(j, s->passes[passes[i]].name);
            bl_text_printf(j, ", \"summary\": ");
            bl_json_string(j, s->passes[passes[i]].summary);
            bl_text_printf(j, "}");
        }
        bl_text_printf(j, "]}");
    }
    bl_text_printf(j, "], \"options\": [");
    for (int i = 0; i < s->option_count; i++) {
        const bl_option *o = &s->options[i];
        bl_text_printf(j, "%s{\"name\": ", i ? ", " : "");
        bl_json_string(j, o->name);
        bl_text_printf(j, ", \"arg\": ");
        bl_json_string(j, o->arg);
        bl_text_printf(j, ", \"help\": ");
        bl_json_string(j, o->help);
        bl_text_printf(j, ", \"type\": \"%s\", \"min\": %.9g, \"max\": %.9g, \"count\": %d, \"choices\": [",
                       type_names[o->type], o->min, o->max, o->count);
        for (int k = 0; o->type == BL_OPTION_CHOICE && o->choices[k]; k++) {
            bl_text_printf(j, "%s", k ? ", " : "");
            bl_json_string(j, o->choices[k]);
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
    case BL_OPTION_CHOICE: bl_json_string(j, o->choices[*(const int *)o->value]); break;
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
    bl_run_view v;
    if (!web.started || !bl_controls_view(&v))
        return "null";
    const bl_sample *s = v.sample;
    bl_text *j = &web.state;
    j->length = 0;
    bl_text_printf(j, "{\"method\": %d, \"stop\": %d, \"term\": %s, \"time\": %.4f, \"frame_ms\": %.3f, \"blend\": ",
                   v.method, v.stop, v.show_term ? "true" : "false", v.time, v.frame_ms);
    bl_json_string(j, v.blend);
    bl_text_printf(j, ", \"mixed\": %s, \"options\": [", v.mixed ? "true" : "false");
    for (int i = 0; i < s->option_count; i++) {
        bl_text_printf(j, "%s", i ? ", " : "");
        option_value(j, &s->options[i]);
    }
    /* The sample's own HUD line (07's factor, 08's device), or the input's warning (no gamepad). */
    bl_text_printf(j, "], \"status\": ");
    bl_json_string(j, v.status);
    bl_text_printf(j, ", \"pixel\": ");
    if (v.picked)
        bl_text_printf(j, "[%d, %d]", v.pixel[0], v.pixel[1]);
    else
        bl_text_printf(j, "null");
    bl_text_printf(j, ", \"history\": ");
    bl_json_string(j, v.history);
    bl_text_printf(j, ", \"table\": "); /* the same history as cells: a row a line, tabs between */
    bl_json_string(j, v.history_table);
    /* The Flybox or gamepad, for the page's gauges: axes in [-1, 1], the buttons as bits. */
    if (v.input)
        bl_text_printf(j,
                       ", \"input\": {\"connected\": %s, \"x\": %.4f, \"y\": %.4f, \"twist\": %.4f, "
                       "\"lever1\": %.4f, \"lever2\": %.4f, \"buttons\": %u}",
                       v.input->connected ? "true" : "false", v.input->x, v.input->y, v.input->twist, v.input->lever1,
                       v.input->lever2, (unsigned)v.input->buttons);
    bl_text_printf(j, "}");
    return j->data;
}

/* A key as the window has them: '[' ']' '0'-'9' passes, 'T' term or total, ' ' pause, 'H' HUD. */
EMSCRIPTEN_KEEPALIVE void bl_web_key(int key) { bl_web_queue_key(key); }

/* "method" N (its index), or "option" "--name value". (A click is the canvas's own, backend_web.c.) */
EMSCRIPTEN_KEEPALIVE void bl_web_set(const char *what, const char *value)
{
    if (!strcmp(what, "method"))
        bl_controls_request_method(atoi(value));
    else if (!strcmp(what, "option"))
        bl_controls_request_option(value);
}
