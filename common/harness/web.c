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

static void describe_method(bl_json *j, const bl_sample *s, int m)
{
    int passes[BL_MAX_PASSES], n = bl_method_passes(s, m, passes);
    bl_json_object(j, NULL, true);
    bl_json_str(j, "name", s->methods[m].name);
    bl_json_str(j, "summary", s->methods[m].summary);
    bl_json_bool(j, "reference", s->methods[m].reference);
    bl_json_bool(j, "float", s->methods[m].target_format != 0);
    bl_json_array(j, "passes", true);
    for (int i = 0; i < n; i++) {
        bl_json_object(j, NULL, true);
        bl_json_str(j, "name", s->passes[passes[i]].name);
        bl_json_str(j, "summary", s->passes[passes[i]].summary);
        bl_json_end(j);
    }
    bl_json_end(j);
    bl_json_end(j);
}

static void describe_option(bl_json *j, const bl_option *o)
{
    bl_json_object(j, NULL, true);
    bl_json_str(j, "name", o->name);
    bl_json_str(j, "arg", o->arg);
    bl_json_str(j, "help", o->help);
    bl_json_str(j, "type", type_names[o->type]);
    bl_json_num(j, "min", o->min, -9);
    bl_json_num(j, "max", o->max, -9);
    bl_json_int(j, "count", o->count);
    bl_json_bool(j, "live", bl_option_live(o));
    bl_json_array(j, "choices", true);
    for (int k = 0; o->type == BL_OPTION_CHOICE && o->choices[k]; k++)
        bl_json_str(j, NULL, o->choices[k]);
    bl_json_end(j);
    bl_json_end(j);
}

/* The sample as the page builds itself from it: methods with their passes, options with ranges, the
 * most samples a pixel the GL allows. */
EMSCRIPTEN_KEEPALIVE const char *bl_web_describe(void)
{
    bl_run_view v;
    if (!web.started || !bl_controls_view(&v))
        return "null";
    const bl_sample *s = v.sample;
    bl_text *t = &web.describe;
    t->length = 0;
    bl_json j;
    bl_json_begin(&j, t);
    bl_json_str(&j, "name", s->name);
    bl_json_str(&j, "summary", s->summary);
    bl_json_str(&j, "keys", s->keys_help ? s->keys_help : ""); /* the sample's own keys, as --help says */
    bl_json_array(&j, "size", true);
    bl_json_int(&j, NULL, v.width);
    bl_json_int(&j, NULL, v.height);
    bl_json_end(&j);
    bl_json_bool(&j, "float_targets", bl_web_float_targets());
    bl_json_int(&j, "max_samples", v.max_samples);
    bl_json_array(&j, "methods", false);
    for (int m = 0; m < s->method_count; m++)
        describe_method(&j, s, m);
    bl_json_end(&j);
    bl_json_array(&j, "options", false);
    for (int i = 0; i < s->option_count; i++)
        describe_option(&j, &s->options[i]);
    bl_json_end(&j);
    /* GL's own lists, for the page's blend fields (a pass's blend tried in its place). */
    bl_json_array(&j, "blend_equations", true);
    for (int k = 0; k < 5; k++)
        bl_json_str(&j, NULL, bl_gl_enum_name(bl_gl_blend_equations[k]));
    bl_json_end(&j);
    bl_json_array(&j, "blend_factors", true);
    for (int k = 0; k < 15; k++)
        bl_json_str(&j, NULL, bl_gl_enum_name(bl_gl_blend_factors[k]));
    bl_json_end(&j);
    bl_json_finish(&j);
    return t->data;
}

static void option_value(bl_json *j, const bl_option *o)
{
    char floats[16 * 24];
    switch (o->type) {
    case BL_OPTION_INT: bl_json_int(j, NULL, *(const int *)o->value); break;
    case BL_OPTION_FLOAT: bl_json_num(j, NULL, *(const float *)o->value, -6); break;
    case BL_OPTION_CHOICE: bl_json_str(j, NULL, o->choices[*(const int *)o->value]); break;
    case BL_OPTION_FLAG: bl_json_bool(j, NULL, *(const bool *)o->value); break;
    case BL_OPTION_FLOATS: {
        int n = 0;
        floats[0] = '\0';
        for (int k = 0; k < o->count && n < (int)sizeof floats - 24; k++)
            n += snprintf(floats + n, sizeof floats - (size_t)n, "%s%.6g", k ? "," : "", ((const float *)o->value)[k]);
        bl_json_str(j, NULL, floats);
        break;
    }
    case BL_OPTION_CUSTOM:
        if (o->show) { /* as the command line writes it */
            o->show(o->value, floats, sizeof floats);
            bl_json_str(j, NULL, floats);
            break;
        }
        bl_json_null(j, NULL);
        break;
    default: bl_json_null(j, NULL); break; /* set only through the query */
    }
}

/* The Flybox or gamepad, for the page's gauges: axes in [-1, 1], the buttons as bits. */
static void input_state(bl_json *j, const bl_input_state *in)
{
    bl_json_object(j, "input", true);
    bl_json_bool(j, "connected", in->connected);
    bl_json_num(j, "x", in->x, 4);
    bl_json_num(j, "y", in->y, 4);
    bl_json_num(j, "twist", in->twist, 4);
    bl_json_num(j, "lever1", in->lever1, 4);
    bl_json_num(j, "lever2", in->lever2, 4);
    bl_json_int(j, "buttons", in->buttons);
    bl_json_end(j);
}

/* What the page shows each moment: the method, the pass it stops at with its blend, the view, the
 * frame time, the options' values, the samples and the difference view, a clicked pixel's history. */
EMSCRIPTEN_KEEPALIVE const char *bl_web_state(void)
{
    bl_run_view v;
    if (!web.started || !bl_controls_view(&v))
        return "null";
    const bl_sample *s = v.sample;
    bl_text *t = &web.state;
    t->length = 0;
    bl_json j;
    bl_json_begin(&j, t);
    bl_json_int(&j, "method", v.method);
    bl_json_int(&j, "stop", v.stop);
    bl_json_bool(&j, "term", v.show_term);
    bl_json_num(&j, "time", v.time, 4);
    bl_json_bool(&j, "paused", v.paused);
    bl_json_num(&j, "frame_ms", v.frame_ms, 3);
    bl_json_str(&j, "blend", v.blend);
    bl_json_bool(&j, "mixed", v.mixed);
    bl_json_bool(&j, "blend_changed", v.blend_changed);
    bl_json_str(&j, "blend_equation", v.blend_equation ? v.blend_equation : "add");
    bl_json_str(&j, "blend_src", v.blend_src ? v.blend_src : "one");
    bl_json_str(&j, "blend_dst", v.blend_dst ? v.blend_dst : "zero");
    bl_json_array(&j, "options", true);
    for (int i = 0; i < s->option_count; i++)
        option_value(&j, &s->options[i]);
    bl_json_end(&j);
    bl_json_str(&j, "status", v.status); /* the sample's own HUD line (07's factor), or the input's warning */
    bl_json_int(&j, "samples", v.samples);
    bl_json_bool(&j, "truth", v.truth);
    bl_json_str(&j, "truth_status", v.truth_status);
    if (v.picked) {
        bl_json_array(&j, "pixel", true);
        bl_json_int(&j, NULL, v.pixel[0]);
        bl_json_int(&j, NULL, v.pixel[1]);
        bl_json_end(&j);
    } else {
        bl_json_null(&j, "pixel");
    }
    bl_json_str(&j, "history", v.history);
    bl_json_str(&j, "table", v.history_table); /* the same history as cells: a row a line, tabs between */
    if (v.input)
        input_state(&j, v.input);
    bl_json_finish(&j);
    return t->data;
}

/* A key as the window has them: '[' ']' '0'-'9' passes, 'T' term or total, ' ' pause, 'H' HUD. */
EMSCRIPTEN_KEEPALIVE void bl_web_key(int key) { bl_web_queue_key(key); }

/* "method" N (its index), "samples" N, "time" S, "option" "--name value", "pass" N (-1 all), "command" a
 * README's command line (a live link), or "blend" "PASS=EQ:SRC:DST" ("PASS=": its own). (A click is
 * the canvas's own, backend_web.c.) */
EMSCRIPTEN_KEEPALIVE void bl_web_set(const char *what, const char *value)
{
    if (!strcmp(what, "method"))
        bl_controls_request_method(atoi(value));
    else if (!strcmp(what, "pass"))
        bl_controls_request_pass(atoi(value));
    else if (!strcmp(what, "command"))
        bl_controls_request_command(value);
    else if (!strcmp(what, "blend"))
        bl_controls_request_blend(value);
    else if (!strcmp(what, "option"))
        bl_controls_request_option(value);
    else if (!strcmp(what, "samples"))
        bl_controls_request_samples(atoi(value));
    else if (!strcmp(what, "time")) /* the time slider: that moment, held */
        bl_controls_request_time(strtod(value, NULL));
}
