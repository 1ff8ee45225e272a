/* The run's controls: the window's keys, the page's requests (controls.h) and the options they
 * change, all applied in one place once a frame. */
#include "controls.h"
#include "sample.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render.h"
#include "run.h"

int bl_pass_key(int stop, int n, int key)
{
    if (key >= '1' && key <= '9')
        return key - '1' < n ? key - '1' : stop;
    if (key == '0')
        return -1;
    if (key == ']') /* the next pass; after the last, all of them */
        return stop < 0 ? 0 : stop + 1 < n ? stop + 1 : -1;
    if (key == '[') /* the previous pass; before the first, all of them */
        return stop < 0 ? n - 1 : stop - 1;
    return stop;
}

/* The sample made again after its option o changed (init sees every option: no sample needs code
 * of its own for this); a value its init refuses is taken back (undo). */
static bool remake(bl_app *app, const bl_option *o, void (*undo)(const bl_option *o, const void *ctx), const void *ctx)
{
    const bl_sample *s = app->sample;
    if (s->init(&app->frame))
        return true;
    s->cleanup();
    undo(o, ctx);
    if (s->init(&app->frame))
        return true;
    bl_error("cannot initialise again after changing %s", o->name);
    return false;
}

static void step_back(const bl_option *o, const void *dir) { bl_option_step(o, -*(const int *)dir); }

/* + or -: the option stepped. */
static bool change_option(bl_app *app, int dir)
{
    const bl_option *o = &app->sample->options[app->option];
    app->sample->cleanup();
    bl_option_step(o, dir);
    return remake(app, o, step_back, &dir);
}

typedef union option_value {
    int i;
    float f[16];
    bool b;
} option_value;

static size_t option_size(const bl_option *o)
{
    switch (o->type) {
    case BL_OPTION_INT:
    case BL_OPTION_CHOICE: return sizeof(int);
    case BL_OPTION_FLOAT: return sizeof(float);
    case BL_OPTION_FLOATS: return sizeof(float) * (size_t)(o->count < 16 ? o->count : 16);
    case BL_OPTION_FLAG: return sizeof(bool);
    case BL_OPTION_CUSTOM: /* one the sample can show: its value's size */
        return o->show && o->count > 0 && (size_t)o->count <= sizeof(option_value) ? (size_t)o->count : 0;
    default: return 0; /* files, and custom values it cannot show: the command line's only */
    }
}

bool bl_option_live(const bl_option *o) { return option_size(o) > 0; }

static void restore(const bl_option *o, const void *saved) { memcpy(o->value, saved, option_size(o)); }

bool bl_controls_set_option(bl_app *app, const char *text)
{
    const bl_sample *s = app->sample;
    const char *space = strchr(text, ' ');
    const char *value = space ? space + 1 : "";
    size_t name_len = space ? (size_t)(space - text) : strlen(text);
    const bl_option *o = NULL;
    for (int i = 0; i < s->option_count && !o; i++)
        if (strlen(s->options[i].name) == name_len && !strncmp(s->options[i].name, text, name_len))
            o = &s->options[i];
    if (!o || !option_size(o)) {
        bl_error("%.*s: not an option the page can change (give it in the query)", (int)name_len, text);
        return true;
    }
    /* Parsed into a copy first: a bad value changes nothing, and the sample is taken down with the
     * value it was made with. */
    char err[400];
    option_value saved, changed;
    bl_option probe = *o;
    probe.value = &changed;
    memcpy(&changed, o->value, option_size(o));
    if (o->type == BL_OPTION_FLAG) {
        changed.b = strcmp(value, "0") && strcmp(value, "off");
    } else if (bl_option_parse(&probe, value, err, sizeof err) != BL_CLI_RUN) {
        bl_error("%s", err);
        return true;
    }
    memcpy(&saved, o->value, option_size(o));
    s->cleanup();
    memcpy(o->value, &changed, option_size(o));
    return remake(app, o, restore, &saved);
}

/* The frame multisampled at n samples a pixel from the next frame on: its targets made again. */
static void set_samples(bl_app *app, int n)
{
    /* The count the GL really gives (llvmpipe: 4 for 2), so that every label says what is drawn. */
    n = n > 1 ? bl_target_samples_given(app->sample->methods[app->frame.method].target_format, n) : n;
    if (n < 1 || n > bl_target_max_samples() || n == app->cli.samples)
        return;
    bl_render_drop_targets(app);
    bl_step_term_free(app);
    app->cli.samples = n;
}

/* A: the next count of samples a pixel the GL has, after the most of them 1 again. */
static int next_samples(const bl_app *app, int samples)
{
    GLenum format = app->sample->methods[app->frame.method].target_format;
    for (int n = samples * 2; n <= 8 && n <= bl_target_max_samples(); n *= 2)
        if (bl_target_samples_given(format, n) > samples) /* a count the GL rounds up to one seen is skipped */
            return bl_target_samples_given(format, n);
    return 1;
}

/* Handles the window's keys; returns false to quit. */
static bool handle_keys(bl_app *app, const bl_input *in)
{
    const bl_sample *s = app->sample;
    for (int i = 0; i < in->key_count; i++) {
        int k = in->keys[i];
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, app->frame.method, passes);
        if (k == BL_KEY_ESCAPE && app->picked) {
            app->picked = false; /* Esc first clears the marked pixel */
            continue;
        }
        if (k == BL_KEY_ESCAPE && !app->backend->run_loop) /* a page is not quit by a key */
            return false;
        if ((k >= '0' && k <= '9') || k == '[' || k == ']')
            app->stop = bl_pass_key(app->stop, n, k);
        else if (k == 'M') {
            app->frame.method = (app->frame.method + 1) % s->method_count;
            n = bl_method_passes(s, app->frame.method, passes);
            if (app->stop >= n)
                app->stop = -1;
        } else if (k == ' ') {
            app->loop.paused = !app->loop.paused;
        } else if (k == 'H') {
            app->loop.hud = !app->loop.hud;
        } else if (k == 'T') {
            app->show_term = !app->show_term;
        } else if (k == 'D') {
            bl_truth_view_toggle(app);
        } else if (k == 'A') {
            set_samples(app, next_samples(app, app->cli.samples));
        } else if (k == 'O') {
            app->option = bl_option_next_adjustable(s, app->option);
        } else if ((k == '+' || k == '-') && app->option >= 0) {
            if (!change_option(app, k == '+' ? 1 : -1))
                return false;
        } else if (s->key && s->key(k)) {
            continue;
        } else if (k == BL_KEY_F12) {
            app->loop.screenshot_due = true;
        }
    }
    return !in->close_requested;
}

/* What the run began with, for a page's live link to start from (the technique's own). */
static struct {
    bool taken;
    option_value options[BL_MAX_OPTIONS];
    int method, stop, samples;
    bl_camera camera;
    float light[3];
    bool light_given;
} start;

static void take_start(const bl_app *app)
{
    const bl_sample *s = app->sample;
    for (int i = 0; i < s->option_count && i < BL_MAX_OPTIONS; i++)
        memcpy(&start.options[i], s->options[i].value, option_size(&s->options[i]));
    start.method = app->frame.method, start.stop = app->stop, start.samples = app->cli.samples;
    start.camera = app->camera;
    memcpy(start.light, app->frame.light, sizeof start.light);
    start.light_given = app->frame.light_given;
    start.taken = true;
}

/* What a live link cannot change in a running page: it writes files, sizes the canvas or opens a
 * device. Skipped, with its value. */
static bool not_live(const char *name, bool *takes_value)
{
    static const char *const with_value[] = {"--size",         "--out",         "--step",         "--frames",
                                             "--bench-json",   "--bench-csv",   "--bench-frames", "--bench-seconds",
                                             "--bench-warmup", "--compare",     "--backend",      "--supersample",
                                             "--flybox",       "--flybox-rate", "--deadzone"};
    static const char *const flags[] = {"--headless", "--hud", "-v", "--verbose", "--bench", "--gamepad"};
    for (size_t i = 0; i < sizeof with_value / sizeof *with_value; i++)
        if (!strcmp(name, with_value[i]))
            return *takes_value = true;
    for (size_t i = 0; i < sizeof flags / sizeof *flags; i++)
        if (!strcmp(name, flags[i]))
            return !(*takes_value = false);
    return false;
}

/* The state a live link asks for, gathered before anything changes. */
typedef struct live_state {
    option_value options[BL_MAX_OPTIONS];
    int method, samples;
    const char *pass;
    double time;
    bool has_time, has_eye, has_look, has_light, has_pixel;
    int pixel[2], size[2]; /* the command's --pixel, in its --size's pixels (0: the frame's) */
    float eye[3], look[3], light[3];
    bl_blend_override blend[BL_MAX_PASSES];
} live_state;

static bool parse_live_floats(const char *name, const char *value, float out[3])
{
    float v[3];
    bl_option probe = {name, "X,Y,Z", "", BL_OPTION_FLOATS, v, -BL_COORD_LIMIT, BL_COORD_LIMIT, NULL, 3, NULL, NULL};
    char err[300];
    if (bl_option_parse(&probe, value, err, sizeof err) != BL_CLI_RUN) {
        bl_error("%s", err);
        return false;
    }
    memcpy(out, v, sizeof v);
    return true;
}

/* One argument of a live link (name and value) into the state; false said why. */
static bool live_argument(const bl_sample *s, const char *name, const char *value, live_state *l)
{
    char err[400];
    if (!strcmp(name, "--method")) {
        for (int m = 0; m < s->method_count; m++)
            if (!strcmp(s->methods[m].name, value))
                return (l->method = m), true;
        bl_error("--method: unknown method '%s'", value);
        return false;
    }
    if (!strcmp(name, "--pass"))
        return (l->pass = value), true;
    if (!strcmp(name, "--time")) {
        double t;
        if (!bl_parse_decimal(value, &t) || fabs(t) > BL_TIME_LIMIT) {
            bl_error("--time: expected seconds, got '%s'", value);
            return false;
        }
        return (l->time = t), (l->has_time = true);
    }
    if (!strcmp(name, "--eye"))
        return (l->has_eye = parse_live_floats(name, value, l->eye));
    if (!strcmp(name, "--look"))
        return (l->has_look = parse_live_floats(name, value, l->look));
    if (!strcmp(name, "--light"))
        return (l->has_light = parse_live_floats(name, value, l->light));
    if (!strcmp(name, "--samples"))
        return (l->samples = atoi(value)), true;
    if (!strcmp(name, "--pixel")) { /* the pixel marked, its history shown, as a click would */
        if (!bl_parse_pair(value, ',', 0, BL_SIZE_MAX, l->pixel)) { /* as the command line takes it */
            bl_error("--pixel: expected X,Y, whole pixels from the top left, got '%s'", value);
            return false;
        }
        return (l->has_pixel = true);
    }
    if (!strcmp(name, "--blend")) {
        if (bl_blend_parse(s, value, l->blend, err, sizeof err) == BL_CLI_RUN)
            return true;
        bl_error("%s", err);
        return false;
    }
    for (int i = 0; i < s->option_count && i < BL_MAX_OPTIONS; i++) {
        const bl_option *o = &s->options[i];
        if (strcmp(o->name, name))
            continue;
        if (!option_size(o)) {
            bl_error("%s: not an option the page can change (give it in the query)", name);
            return false;
        }
        bl_option probe = *o;
        probe.value = &l->options[i];
        if (o->type == BL_OPTION_FLAG)
            return (l->options[i].b = true), true;
        if (bl_option_parse(&probe, value, err, sizeof err) == BL_CLI_RUN)
            return true;
        bl_error("%s", err);
        return false;
    }
    bl_error("%s: not an option of %s", name, s->name);
    return false;
}

/* The passes of method whose name or number pass gives, as an index (-1: all, or none such). */
static int live_pass(const bl_sample *s, int method, const char *pass)
{
    int passes[BL_MAX_PASSES], n = bl_method_passes(s, method, passes);
    if (!pass)
        return -1;
    int number = atoi(pass);
    if (number >= 1 && number <= n)
        return number - 1;
    for (int k = 0; k < n; k++)
        if (!strcmp(s->passes[passes[k]].name, pass))
            return k;
    return -1;
}

/* A page's live link (its README's command, clicked): the run as that command would start it,
 * from the technique's own start (the method, passes, options, camera and blends the page began
 * with), without a reload. What a running page cannot change (the size, the files) is left out;
 * a bad argument is said in one line and changes nothing. False: the sample could not be made. */
/* The clock at seconds, held there: the frame of that time, until ' ' plays on from it. */
static void hold_time(bl_app *app, double seconds)
{
    bl_frame_loop *loop = &app->loop;
    app->cli.time = seconds;
    loop->start = loop->paused_at = loop->last = bl_now();
    loop->paused_total = 0;
    loop->paused = true;
}

static bool apply_command(bl_app *app, char *text)
{
    const bl_sample *s = app->sample;
    live_state l = {.method = start.method, .samples = start.samples};
    memcpy(l.options, start.options, sizeof l.options);
    char *words[64];
    int n = 0;
    for (char *w = strtok(text, " \t"); w && n < 64; w = strtok(NULL, " \t"))
        words[n++] = w;
    int i = n > 0 && words[0][0] != '-' ? 1 : 0; /* the program's name */
    for (; i < n; i++) {
        char *name = words[i], *eq = strchr(name, '=');
        const char *value = NULL;
        if (eq)
            *eq = '\0', value = eq + 1;
        if (!strcmp(name, "--size")) { /* the size a --pixel is counted in */
            const char *size = value ? value : i + 1 < n ? words[i + 1] : "";
            if (!bl_parse_pair(size, 'x', 1, BL_SIZE_MAX, l.size))
                l.size[0] = l.size[1] = 0; /* no size given: the pixel is the frame's */
        }
        bool takes_value = true;
        const bl_option *own = NULL;
        for (int k = 0; k < s->option_count; k++)
            own = !strcmp(s->options[k].name, name) ? &s->options[k] : own;
        if (not_live(name, &takes_value) || (own && own->type == BL_OPTION_FLAG)) {
            if (takes_value && !eq)
                i++;
            if (!own)
                continue;
        } else if (!value && i + 1 < n) {
            value = words[++i];
        }
        if (!live_argument(s, name, value ? value : "", &l))
            return true;
    }
    /* The options first: the sample made again only when one of them changes. */
    bool changed = false;
    for (int k = 0; k < s->option_count && k < BL_MAX_OPTIONS; k++)
        changed |= memcmp(&l.options[k], s->options[k].value, option_size(&s->options[k])) != 0;
    if (changed) {
        option_value before[BL_MAX_OPTIONS];
        s->cleanup();
        for (int k = 0; k < s->option_count && k < BL_MAX_OPTIONS; k++) {
            memcpy(&before[k], s->options[k].value, option_size(&s->options[k]));
            memcpy(s->options[k].value, &l.options[k], option_size(&s->options[k]));
        }
        if (!s->init(&app->frame)) {
            s->cleanup();
            for (int k = 0; k < s->option_count && k < BL_MAX_OPTIONS; k++)
                memcpy(s->options[k].value, &before[k], option_size(&s->options[k]));
            if (!s->init(&app->frame)) {
                bl_error("cannot initialise again after a live link");
                return false;
            }
            bl_error("the sample refused those options: kept as it was");
            return true;
        }
    }
    app->frame.method = l.method;
    app->stop = live_pass(s, l.method, l.pass);
    set_samples(app, l.samples);
    memcpy(app->cli.blend, l.blend, sizeof l.blend);
    app->camera = start.camera;
    if (l.has_eye || l.has_look) {
        bl_camera_init(&app->camera, l.has_eye ? l.eye : start.camera.eye, l.has_look ? l.look : start.camera.look,
                       start.camera.aspect);
    }
    /* The light: the command's, or the one the run began with (a sample animates it unless given). */
    memcpy(app->frame.light, l.has_light ? l.light : start.light, sizeof start.light);
    app->frame.light_given = l.has_light || start.light_given;
    if (l.has_pixel) { /* marked at the next frame, its history made there: the command's point */
        int frame[2] = {app->cli.width, app->cli.height};
        for (int k = 0; k < 2; k++)
            app->pick_pixel[k] = l.size[k] > 0 ? (int)((l.pixel[k] + 0.5) * frame[k] / l.size[k]) : l.pixel[k];
        app->pick_asked = true;
    }
    if (l.has_time) /* the frame of that time, held: as the command's still shows it */
        hold_time(app, l.time);
    return true;
}

/* A pass's blend tried from the page or the panel ("PASS=EQUATION:SRC:DST"), or its own again
 * ("PASS="); the other passes' as they are. */
static void apply_blend(bl_app *app, const char *spec)
{
    const bl_sample *s = app->sample;
    const char *eq = strchr(spec, '=');
    if (eq && !eq[1]) {
        for (int k = 0; k < s->pass_count; k++)
            if (strlen(s->passes[k].name) == (size_t)(eq - spec) && !strncmp(s->passes[k].name, spec, eq - spec))
                app->cli.blend[k] = (bl_blend_override){0};
        return;
    }
    bl_blend_override one[BL_MAX_PASSES];
    char err[400];
    if (bl_blend_parse(s, spec, one, err, sizeof err) != BL_CLI_RUN) {
        bl_error("%s", err);
        return;
    }
    for (int k = 0; k < s->pass_count; k++)
        if (one[k].on)
            app->cli.blend[k] = one[k];
}

/* The page's method selector and option fields (web.c, through controls.h): the requests since
 * the last frame, applied after the keys. */
static bool apply_requests(bl_app *app)
{
    const bl_sample *s = app->sample;
    bl_requests r = app->requests;
    app->requests = (bl_requests){0};
    int passes[BL_MAX_PASSES];
    if (r.method > 0 && r.method <= s->method_count) {
        app->frame.method = r.method - 1;
        if (app->stop >= bl_method_passes(s, app->frame.method, passes))
            app->stop = -1;
    }
    if (r.stop > 0)
        app->stop = r.stop - 2 < bl_method_passes(s, app->frame.method, passes) ? r.stop - 2 : -1;
    if (r.samples > 0)
        set_samples(app, r.samples);
    if (r.has_time && isfinite(r.time) && fabs(r.time) <= BL_TIME_LIMIT)
        hold_time(app, r.time);
    if (r.blend[0])
        apply_blend(app, r.blend);
    if (!start.taken)
        take_start(app);
    if (r.command[0] && !apply_command(app, r.command))
        return false;
    bl_input keys = {0};
    for (int i = 0; i < r.key_count; i++)
        keys.keys[keys.key_count++] = r.keys[i];
    return handle_keys(app, &keys) && (!r.option[0] || bl_controls_set_option(app, r.option));
}

bool bl_controls_apply(bl_app *app, const bl_input *in) { return handle_keys(app, in) && apply_requests(app); }

/* The run the page sees: attached when its frames begin. */
static bl_app *attached;

void bl_controls_attach(bl_app *app) { attached = app; }

void bl_run_view_of(const bl_app *app, bl_run_view *v)
{
    static char blend[200];
    const bl_sample *s = app->sample;
    blend[0] = '\0';
    if (app->stop >= 0 && app->shown_blend_states > 0)
        bl_step_operation_text(&app->shown_blend, blend, sizeof blend);
    else if (app->stop >= 0)
        snprintf(blend, sizeof blend, "(drew nothing here)");
    /* The sample's own line, or the input device's warning (no gamepad, a silent Flybox) while it
     * stands. */
    int passes[BL_MAX_PASSES], n = bl_method_passes(s, app->frame.method, passes);
    bool blend_changed = app->stop >= 0 && app->stop < n && app->cli.blend[passes[app->stop]].on;
    const char *own = app->frame.input.warning[0] || !s->hud_text ? app->frame.input.warning : s->hud_text();
    if (app->notice[0] && bl_now() < app->notice_until)
        own = app->notice; /* for a few seconds, before the sample's own line */
    *v = (bl_run_view){.sample = s,
                       .width = app->cli.width,
                       .height = app->cli.height,
                       .method = app->frame.method,
                       .stop = app->stop,
                       .show_term = app->show_term,
                       .time = app->frame.time,
                       .frame_ms = app->loop.frame_ms,
                       .blend = blend,
                       .mixed = app->shown_blend_states > 1,
                       .status = own ? own : "",
                       .picked = app->picked,
                       .pixel = {app->pick_pixel[0], app->pick_pixel[1]},
                       .history = app->picked && app->pick_full.data ? app->pick_full.data : "",
                       .history_table = app->picked && app->pick_cells.data ? app->pick_cells.data : "",
                       .history_short = app->picked && app->pick_text.data ? app->pick_text.data : "",
                       .shown = app->loop.hud,
                       .paused = app->loop.paused,
                       .samples = app->cli.samples,
                       .max_samples = bl_target_max_samples(),
                       .truth = app->truth_view.on,
                       .truth_status = app->truth_view.on ? app->truth_view.status : "",
                       .option = app->option,
                       .blend_known = app->capture_blend,
                       .in_window = app->frame.in_window,
                       .blend_changed = blend_changed,
                       .blend_equation =
                           bl_gl_enum_name(app->shown_blend.enabled ? app->shown_blend.equation : GL_FUNC_ADD),
                       .blend_src = bl_gl_enum_name(app->shown_blend.enabled ? app->shown_blend.src : GL_ONE),
                       .blend_dst = bl_gl_enum_name(app->shown_blend.enabled ? app->shown_blend.dst : GL_ZERO),
                       .backend = app->backend->describe(),
                       .input = app->frame.input.active ? &app->frame.input : NULL};
}

bool bl_controls_view(bl_run_view *v)
{
    if (!attached)
        return false;
    bl_run_view_of(attached, v);
    return true;
}

void bl_controls_request_pass(int stop)
{
    if (attached)
        attached->requests.stop = stop < 0 ? 1 : 2 + stop;
}

void bl_controls_request_key(int key)
{
    bl_requests *r = attached ? &attached->requests : NULL;
    if (r && r->key_count < (int)(sizeof r->keys / sizeof r->keys[0]))
        r->keys[r->key_count++] = key;
}

void bl_controls_request_method(int method)
{
    if (attached)
        attached->requests.method = 1 + method;
}

void bl_controls_request_time(double seconds)
{
    if (attached)
        attached->requests.has_time = true, attached->requests.time = seconds;
}

void bl_controls_request_samples(int samples)
{
    if (attached)
        attached->requests.samples = samples;
}

void bl_controls_request_command(const char *text)
{
    if (attached)
        snprintf(attached->requests.command, sizeof attached->requests.command, "%s", text);
}

void bl_controls_request_blend(const char *spec)
{
    if (attached)
        snprintf(attached->requests.blend, sizeof attached->requests.blend, "%s", spec);
}

void bl_controls_request_option(const char *text)
{
    if (attached)
        snprintf(attached->requests.option, sizeof attached->requests.option, "%s", text);
}
