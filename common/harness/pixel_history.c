/* --pixel X,Y: one pixel's history through the passes, from the step-through's capture (step.c):
 * for each pass the term, the blend written out with its numbers, the totals before and after, and
 * whether the target clamped; printed, kept for the window's panel and the page as text and as a
 * table's cells, and with a step directory written as pixel.json. */
#include "step.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "json.h"

/* A blend factor's value for channel c (3: alpha), as GL defines it. */
static float blend_factor(GLenum f, int c, const float src[4], const float dst[4], const float k[4])
{
    switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 1;
    case GL_SRC_COLOR: return src[c];
    case GL_ONE_MINUS_SRC_COLOR: return 1 - src[c];
    case GL_DST_COLOR: return dst[c];
    case GL_ONE_MINUS_DST_COLOR: return 1 - dst[c];
    case GL_SRC_ALPHA: return src[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1 - src[3];
    case GL_DST_ALPHA: return dst[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1 - dst[3];
    case GL_CONSTANT_COLOR: return k[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1 - k[c];
    case GL_CONSTANT_ALPHA: return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1 - k[3];
    case GL_SRC_ALPHA_SATURATE: return c < 3 ? fminf(src[3], 1 - dst[3]) : 1;
    default: return NAN;
    }
}

/* A factor or value as a person writes it: 1, 0, 0.6, 0.796. */
static void short_number(char *out, size_t size, float v)
{
    snprintf(out, size, "%.3f", v);
    char *dot = strchr(out, '.');
    if (dot) {
        char *end = out + strlen(out) - 1;
        while (end > dot && *end == '0')
            *end-- = '\0';
        if (end == dot)
            *end = '\0';
    }
}

/* The blend as a person reads it: "src x dst_color + dst x zero", "dst x one - src x one". */
static void blend_equation(const bl_blend_state *b, char *text, size_t size)
{
    const char *src = bl_gl_enum_name(b->src), *dst = bl_gl_enum_name(b->dst);
    if (!b->enabled)
        snprintf(text, size, "replace");
    else if (b->equation == GL_FUNC_SUBTRACT)
        snprintf(text, size, "src \u00d7 %s \u2212 dst \u00d7 %s", src, dst);
    else if (b->equation == GL_FUNC_REVERSE_SUBTRACT)
        snprintf(text, size, "dst \u00d7 %s \u2212 src \u00d7 %s", dst, src);
    else if (b->equation == GL_MIN || b->equation == GL_MAX)
        snprintf(text, size, "%s(src, dst)", bl_gl_enum_name(b->equation));
    else
        snprintf(text, size, "src \u00d7 %s + dst \u00d7 %s", src, dst);
}

/* The operators the history writes: the terminal's and the page's, and the HUD's, whose font has
 * ASCII only. */
typedef struct operators {
    const char *times, *minus;
} operators;
static const operators PRINTED = {"\u00d7", "\u2212"}, HUD_ASCII = {"x", "-"};

/* What the blend makes of term (src) over before (dst) in channel c, unclamped, and its arithmetic
 * with the factors' values: "0.796 x src 0.122 + 0 x dst 0.796 = 0.097". An 8-bit target's inputs
 * are in [0, 1] already (read back from it); its constant is clamped. */
static float blend_channel(const bl_blend_state *b, int c, const float term[4], const float before[4], bool fixed_point,
                           operators op, char *text, size_t size)
{
    float k[4];
    for (int i = 0; i < 4; i++)
        k[i] = fixed_point ? fminf(fmaxf(b->constant[i], 0), 1) : b->constant[i];
    GLenum eq = c < 3 ? b->equation : b->equation_alpha;
    float fs = blend_factor(c < 3 ? b->src : b->src_alpha, c, term, before, k),
          fd = blend_factor(c < 3 ? b->dst : b->dst_alpha, c, term, before, k);
    char s[24], d[24];
    short_number(s, sizeof s, fs);
    short_number(d, sizeof d, fd);
    const char *x = op.times;
    float out;
    if (eq == GL_FUNC_SUBTRACT) {
        out = fs * term[c] - fd * before[c];
        snprintf(text, size, "%s %s src %.3f %s %s %s dst %.3f = %.3f", s, x, term[c], op.minus, d, x, before[c], out);
    } else if (eq == GL_FUNC_REVERSE_SUBTRACT) {
        out = fd * before[c] - fs * term[c];
        snprintf(text, size, "%s %s dst %.3f %s %s %s src %.3f = %.3f", d, x, before[c], op.minus, s, x, term[c], out);
    } else if (eq == GL_MIN || eq == GL_MAX) {
        out = eq == GL_MIN ? fminf(term[c], before[c]) : fmaxf(term[c], before[c]);
        snprintf(text, size, "%s(src %.3f, dst %.3f) = %.3f", bl_gl_enum_name(eq), term[c], before[c], out);
    } else {
        out = fs * term[c] + fd * before[c];
        snprintf(text, size, "%s %s src %.3f + %s %s dst %.3f = %.3f", s, x, term[c], d, x, before[c], out);
    }
    return out;
}

/* Printed width of UTF-8 text (the history's x and - are two and three bytes). */
static int text_width(const char *t)
{
    int w = 0;
    for (; *t; t++)
        w += ((unsigned char)*t & 0xC0) != 0x80;
    return w;
}

/* A cell of the history's table: text padded to width columns. */
static void cell(char *out, size_t size, const char *text, int width)
{
    int pad = width - text_width(text);
    snprintf(out, size, "%s%*s", text, pad > 0 ? pad : 0, "");
}

/* A line of the history: printed, and kept in full (the web page shows it) when full is not NULL. */
static void say(bl_text *full, const char *format, ...) __attribute__((format(printf, 2, 3)));
static void say(bl_text *full, const char *format, ...)
{
    char line[1536];
    va_list args;
    va_start(args, format);
    vsnprintf(line, sizeof line, format, args);
    va_end(args);
    fputs(line, stdout);
    if (full)
        bl_text_printf(full, "%s", line);
}

/* The history as a table of cells too, for a page's or a panel's table: a row a line, its cells
 * separated by tabs (#, pass, ch, blend, before -> after, stored, clamped); a line with no tab is a
 * caption. Kept while write_pixel_history runs, into the text it was given (or nowhere). */
static bl_text *table;

static void table_row(const char *number, const char *pass, const char *channel, const char *blend, const char *values,
                      const char *stored, const char *clamped)
{
    if (table)
        bl_text_printf(table, "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", number, pass, channel, blend, values, stored, clamped);
}

/* What the blend made of a pass at the pixel, a fragment at a time where several drew there: each
 * one's arithmetic, its dst (what the one before left, stored as the target stores it) and what it
 * left; and whether the 8-bit target clamped a fragment or a blend's result. */
typedef struct pass_sums {
    float computed[4]; /* the last fragment's blend, unclamped */
    int shown;         /* the fragments whose arithmetic is written out */
    bool more;         /* more drew than the step-through tells apart: the first, then the total */
    char arithmetic[BL_MAX_FRAGMENTS][4][160];
    float dst[BL_MAX_FRAGMENTS][4], left[BL_MAX_FRAGMENTS][4];
    bool clamped, raw_outside;
} pass_sums;

/* What the target stores of a blend's result v: an 8-bit one, clamped to n/255. */
static float stored_value(float v, bool fixed_point)
{
    return fixed_point ? lroundf(fminf(fmaxf(v, 0), 1) * 255) / 255.0f : v;
}

static pass_sums sums_of(const bl_step_record *r, const float after[4], bool fixed_point)
{
    pass_sums p = {.computed = {after[0], after[1], after[2], after[3]}, .shown = 1};
    if (r->touched && r->blend.enabled && r->fragments > 1) {
        p.more = r->fragments > BL_MAX_FRAGMENTS;
        p.shown = p.more ? 1 : r->fragments;
    }
    for (int k = 0; k < p.shown; k++) {
        const float *src = p.shown > 1 || p.more ? r->fragment_src[k] : r->at;
        memcpy(p.dst[k], k ? p.left[k - 1] : r->before, sizeof p.dst[k]);
        for (int c = 0; c < 4; c++) {
            float v = src[c];
            if (r->touched && r->blend.enabled)
                v = blend_channel(&r->blend, c, src, p.dst[k], fixed_point, PRINTED, p.arithmetic[k][c],
                                  sizeof p.arithmetic[k][c]);
            else
                snprintf(p.arithmetic[k][c], sizeof p.arithmetic[k][c], "src %.3f", src[c]);
            p.left[k][c] = k + 1 == p.shown && !p.more ? after[c] : stored_value(v, fixed_point);
            if (r->touched && r->blend.enabled && !p.more)
                p.computed[c] = v;
            if (r->touched && fixed_point && r->blend.enabled && (v < -1e-6f || v > 1 + 1e-6f))
                p.clamped = true; /* the blend's result */
        }
    }
    if (p.more)
        memcpy(p.computed, after, sizeof p.computed);
    for (int c = 0; c < 4; c++) {
        bool outside = r->raw[c] < -1e-6f || r->raw[c] > 1 + 1e-6f;
        p.raw_outside = p.raw_outside || outside;
        p.clamped = p.clamped || (r->touched && fixed_point && outside); /* the fragment */
    }
    return p;
}

/* One touched pass's rows of the table: its equation, a row a channel (channels with the same
 * arithmetic merged: a grey pixel's R, G, B), a fragment at a time where several drew, its term's
 * parts, what the shader wrote if the target clamped it. */
static void say_fragment(bl_text *full, const pass_sums *p, int k, bool fixed_point)
{
    char rows[4][1400], channels[4][5], values[4][48], stores[4][24];
    int row_count = 0, first[4];
    for (int c = 0; c < 4; c++) {
        char stored[24] = "", text[704];
        if (fixed_point)
            snprintf(stored, sizeof stored, " = %d/255", (int)lroundf(p->left[k][c] * 255));
        cell(text, sizeof text, p->arithmetic[k][c], 47);
        snprintf(rows[row_count], sizeof rows[row_count], "%s%.3f \u2192 %.3f%s", text, p->dst[k][c], p->left[k][c],
                 stored);
        if (row_count && c < 3 && strcmp(rows[row_count], rows[row_count - 1]) == 0) {
            strncat(channels[row_count - 1], &"RGBA"[c], 1);
            continue;
        }
        snprintf(values[row_count], sizeof values[0], "%.3f \u2192 %.3f", p->dst[k][c], p->left[k][c]);
        snprintf(stores[row_count], sizeof stores[0], "%s", stored[0] ? stored + 3 : "");
        first[row_count] = c;
        snprintf(channels[row_count++], sizeof channels[0], "%.1s", &"RGBA"[c]);
    }
    for (int row = 0; row < row_count; row++) {
        say(full, "%25s%-5s%s\n", "", channels[row], rows[row]);
        table_row("", "", channels[row], p->arithmetic[k][first[row]], values[row], stores[row], "");
    }
}

static void say_pass(bl_text *full, int index, const char *pass_cell, const char *name, const bl_step_record *r,
                     const float after[4], const pass_sums *p, bool fixed_point)
{
    char equation[160];
    blend_equation(&r->blend, equation, sizeof equation);
    say(full, "%3d  %s%s%s%s\n", index, pass_cell, equation, p->clamped ? "   CLAMPED" : "",
        r->blend_states > 1 ? "   (more than one blend state: the first shown)" : "");
    char number[16], several[64];
    snprintf(number, sizeof number, "%d", index);
    snprintf(several, sizeof several, "%s", r->blend_states > 1 ? " (more than one blend state: the first shown)" : "");
    strncat(equation, several, sizeof equation - strlen(equation) - 1);
    table_row(number, name, "", equation, "", "", p->clamped ? "CLAMPED" : "");
    for (int k = 0; k < p->shown; k++) {
        char caption[160] = "";
        if (p->more)
            snprintf(caption, sizeof caption,
                     "more than %d fragments drew here, each blending; the first:", BL_MAX_FRAGMENTS);
        else if (p->shown > 1)
            snprintf(caption, sizeof caption, "fragment %d of the %d that drew here, in the order drawn:", k + 1,
                     p->shown);
        if (caption[0]) {
            say(full, "%25s%s\n", "", caption);
            table_row("", "", "", caption, "", "", "");
        }
        say_fragment(full, p, k, fixed_point);
    }
    if (p->more) {
        char total[160];
        snprintf(total, sizeof total, "after them all: %.3f %.3f %.3f %.3f", after[0], after[1], after[2], after[3]);
        say(full, "%25s%s\n", "", total);
        table_row("", "", "", total, "", "", "");
    }
    if (r->part_count) {                                /* the term's parts, as the pass's shader computes them there */
        char line[256] = "parts:", all[512] = "parts:"; /* wrapped for the text; whole in the table's cell */
        for (int k = 0; k < r->part_count; k++) {
            char item[80], value[24];
            short_number(value, sizeof value, r->parts[k].value);
            snprintf(item, sizeof item, " %s %s%s", r->parts[k].name, value, k + 1 < r->part_count ? "," : "");
            if (text_width(line) + text_width(item) > 74) { /* 25 + 74: the table's 100 columns */
                say(full, "%25s%s\n", "", line);
                snprintf(line, sizeof line, "      ");
            }
            strncat(line, item, sizeof line - strlen(line) - 1);
            strncat(all, item, sizeof all - strlen(all) - 1);
        }
        say(full, "%25s%s\n", "", line);
        table_row("", "", "", all, "", "", "");
    }
    if (fixed_point && p->raw_outside) {
        char wrote[160];
        snprintf(wrote, sizeof wrote, "the shader wrote %.3f %.3f %.3f %.3f: the 8-bit target clamps it", r->raw[0],
                 r->raw[1], r->raw[2], r->raw[3]);
        say(full, "%25s%s\n", "", wrote);
        table_row("", "", "", wrote, "", "", "");
    }
}

/* The history's title and its table's heading. */
static void say_heading(const bl_app *app, bool fixed_point, int samples, bl_text *full, bl_text *cells)
{
    const bl_sample *s = app->sample;
    const int *px = app->cli.pixel;
    char many[64] = "";
    if (samples > 1)
        snprintf(many, sizeof many, ", %d samples a pixel", samples);
    /* Two lines: with a long sample's and method's name, one would pass the 100 columns. */
    say(full, "%s, %s: pixel %d,%d (from the top left)\n%s%s\n", s->name, s->methods[app->frame.method].name, px[0],
        px[1], fixed_point ? "an 8-bit target (values in [0, 1])" : "a float target (values unclamped)", many);
    char heading[160];
    cell(heading, sizeof heading, "blend: factor \u00d7 src (the term) + factor \u00d7 dst", 47);
    say(full, "  #  %-20s%-5s%s%s\n", "pass", "ch", heading, "before \u2192 after");
    if (cells) {
        bl_text_printf(cells, "%s, %s: pixel %d,%d, %s%s\n", s->name, s->methods[app->frame.method].name, px[0], px[1],
                       fixed_point ? "an 8-bit target" : "a float target (values unclamped)", many);
        table_row("#", "pass", "ch", "blend: factor \u00d7 src (the term) + factor \u00d7 dst", "before \u2192 after",
                  fixed_point ? "stored" : "", "");
    }
}

/* One pass's lines: its blend and arithmetic, or that it left the pixel alone; with several samples a
 * pixel, where they differ, why the total is no blend of the resolved term and total before. */
static void say_one_pass(const bl_app *app, const bl_step_record *r, int i, const pass_sums *p, bool fixed_point,
                         int samples, bl_text *hud_history, bl_text *full)
{
    const int *px = app->cli.pixel;
    const float *after = bl_image_at(&r->total_img, r->xy[0], r->xy[1]);
    char where[48] = ""; /* a pass read where it drew what the pixel shows (a resized pass) */
    if (r->xy[0] != px[0] || r->xy[1] != px[1])
        snprintf(where, sizeof where, " at %d,%d", r->xy[0], r->xy[1]);
    if (hud_history && r->touched) {              /* the red channel's arithmetic, in ASCII: the HUD is narrow */
        char red[160] = "replace", many[48] = ""; /* several fragments: the last one's */
        int last = p->shown - 1;
        if (r->blend.enabled && !p->more)
            blend_channel(&r->blend, 0, last ? r->fragment_src[last] : r->at, p->dst[last], fixed_point, HUD_ASCII, red,
                          sizeof red);
        else if (r->blend.enabled)
            snprintf(red, sizeof red, "(more than %d fragments)", BL_MAX_FRAGMENTS);
        if (p->shown > 1)
            snprintf(many, sizeof many, " (the last of %d fragments)", p->shown);
        bl_text_printf(hud_history, "%2d %s%s: R %s -> %.3f %.3f %.3f%s%s\n", i + 1, r->name, where, red, after[0],
                       after[1], after[2], many, p->clamped ? " CLAMPED" : "");
    }
    char label[64], pass_cell[128];
    snprintf(label, sizeof label, "%s%s", r->name, where); /* the table's cell; the text says where below */
    /* The pass's name and the empty channel column, 25 wide: a name past 20 takes from the channel's
     * 5, so that no line passes 100 columns (05's half_inverted_shifted). */
    char named[80];
    snprintf(named, sizeof named, "%s ", r->name);
    cell(pass_cell, sizeof pass_cell, named, 25);
    if (r->touched) {
        say_pass(full, i + 1, pass_cell, label, r, after, p, fixed_point);
    } else {
        say(full, "%3d  %s%-47s%.3f %.3f %.3f %.3f\n", i + 1, pass_cell, "left the pixel alone", after[0], after[1],
            after[2], after[3]);
        char number[16], kept[64];
        snprintf(number, sizeof number, "%d", i + 1);
        snprintf(kept, sizeof kept, "%.3f %.3f %.3f %.3f", after[0], after[1], after[2], after[3]);
        table_row(number, label, "", "left the pixel alone", kept, "", "");
    }
    if (where[0]) /* within the 100 columns: a line of its own */
        say(full, "%25sread%s: where this pass drew what the pixel shows\n", "", where);
    if (samples > 1 && !r->agree_at) {
        char differ[200];
        snprintf(differ, sizeof differ,
                 "its %d samples differ here (an edge): the total averages each sample's blend, not the blend "
                 "of the averages",
                 samples);
        /* Two lines within the 100 columns; whole in the table's cell. */
        say(full,
            "%25sits %d samples differ here (an edge): the total averages each\n%25ssample's blend, not "
            "the blend of the averages\n",
            "", samples, "");
        table_row("", "", "", differ, "", "", "");
    }
}

static void json_four(bl_json *j, const char *key, const float v[4])
{
    bl_json_array(j, key, true);
    for (int c = 0; c < 4; c++)
        bl_json_num(j, NULL, v[c], 6);
    bl_json_end(j);
}

/* pixel.json's entry for one pass. */
static void json_pass(bl_json *j, const bl_step_record *r, const pass_sums *p, int samples)
{
    const float *after = bl_image_at(&r->total_img, r->xy[0], r->xy[1]);
    bl_json_object(j, NULL, true);
    bl_json_str(j, "name", r->name);
    bl_json_array(j, "at", true);
    bl_json_int(j, NULL, r->xy[0]);
    bl_json_int(j, NULL, r->xy[1]);
    bl_json_end(j);
    bl_json_bool(j, "touched", r->touched);
    json_four(j, "term", r->at);
    json_four(j, "before", r->before);
    json_four(j, "after", after);
    json_four(j, "computed", p->computed);
    json_four(j, "term_unclamped", r->raw);
    bl_json_bool(j, "clamped", p->clamped);
    if (r->blend.enabled && r->touched) { /* 0: not counted (the pass tests the stencil itself) */
        bl_json_int(j, "fragments", r->counted ? r->fragments : 0);
        if (p->shown > 1) { /* each one's src, in the order drawn */
            bl_json_array(j, "fragment_terms", false);
            for (int k = 0; k < p->shown; k++)
                json_four(j, NULL, k + 1 < p->shown ? r->fragment_src[k] : r->at);
            bl_json_end(j);
        }
    }
    bl_json_int(j, "blend_states", r->blend_states);
    if (samples > 1)
        bl_json_bool(j, "samples_agree", r->agree_at);
    bl_json_object(j, "parts", true);
    for (int k = 0; k < r->part_count; k++)
        bl_json_num(j, r->parts[k].name, r->parts[k].value, -6);
    bl_json_end(j);
    bl_json_end(j);
}

bool bl_pixel_history(const bl_app *app, const bl_step_record *rec, int n, bool fixed_point, int samples,
                      bl_text *hud_history, bl_text *full, bl_text *cells, bl_text *json)
{
    table = cells;
    bl_json j;
    if (json) {
        bl_json_begin(&j, json);
        bl_json_array(&j, "pixel", true);
        bl_json_int(&j, NULL, app->cli.pixel[0]);
        bl_json_int(&j, NULL, app->cli.pixel[1]);
        bl_json_end(&j);
        bl_json_str(&j, "format", fixed_point ? "rgba8" : "float");
        bl_json_int(&j, "samples", samples);
        bl_json_array(&j, "passes", false);
    }
    say_heading(app, fixed_point, samples, full, cells);
    for (int i = 0; i < n; i++) {
        const float *after = bl_image_at(&rec[i].total_img, rec[i].xy[0], rec[i].xy[1]);
        pass_sums p = sums_of(&rec[i], after, fixed_point);
        say_one_pass(app, &rec[i], i, &p, fixed_point, samples, hud_history, full);
        if (json)
            json_pass(&j, &rec[i], &p, samples);
    }
    if (fixed_point) {
        /* Measured over every pass of the suite with stepcheck.py, whose tolerance is this 2/255. */
        say(full, "An 8-bit target stores n/255: its blender works in fixed point on those steps, rounding each\n"
                  "product: after can differ from the = by up to 2/255 (measured: 1/255 llvmpipe, 1.35/255 "
                  "softpipe).\n");
        if (cells)
            bl_text_printf(cells, "An 8-bit target stores n/255: its blender works in fixed point on those steps, "
                                  "rounding each product: after can differ from the = by up to 2/255 (measured: "
                                  "1/255 llvmpipe, 1.35/255 softpipe).\n");
    }
    table = NULL;
    if (json)
        bl_json_finish(&j);
    return !json || json->data != NULL;
}
