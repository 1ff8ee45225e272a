/* The bench's reports (bench_parts.h): the table it prints, and --bench-json and --bench-csv, from
 * the rows bench.c measured. */
#include "bench_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "files.h"
#include "json.h"

/* ---- what the rows say ---- */

/* "emboss", "vertex_fresnel --grid 16", "emboss --samples 4", "reference --supersample 2". */
static const char *label(const bl_sample *s, const bench_row *r, char *buf, size_t len)
{
    int n = snprintf(buf, len, "%s", s->methods[r->method].name);
    char setting[64];
    if (r->sweep >= 0 && n > 0 && (size_t)n < len)
        n += snprintf(buf + n, len - (size_t)n, " %s %s", s->bench.sweep->name,
                      bench_sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
    if (r->samples > 1 && n > 0 && (size_t)n < len)
        n += snprintf(buf + n, len - (size_t)n, " --samples %d", r->samples);
    if (r->supersample > 1 && n > 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, " --supersample %d", r->supersample);
    return buf;
}

/* A plain row (no sweep, one sample, one frame) of the method named, with an error, or -1. */
static int method_row(const bench *b, const char *name)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; name && i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        if (r->sweep < 0 && r->samples == 1 && r->supersample == 1 && r->has_error &&
            !strcmp(s->methods[r->method].name, name))
            return i;
    }
    return -1;
}

/* The error budget's rows: every plain row but the reference's, each against its baseline (its
 * method's budget_baseline where that ran, else the sample's); -1 where the row is none. */
static int budget_baseline_of(const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    int base = method_row(b, s->bench.budget_baseline);
    if (base < 0 || r->sweep >= 0 || r->samples > 1 || r->supersample > 1 || !r->has_error ||
        r->method == bench_reference_method(s))
        return -1;
    int own = method_row(b, s->methods[r->method].budget_baseline);
    return own >= 0 ? own : base;
}

/* What of the baseline's error (against the truth) a row removes: 1 - rmse / baseline rmse. */
static double removed(const bench_row *row, const bench_row *base)
{
    return base->error.rmse > 0 ? 1 - row->error.rmse / base->error.rmse : 0;
}

/* The frame's fragments at the lit program's cost: the fill bound of shaders like the scene's own. */
static double lit_bound_ms(const bench_row *r, const calibration *c)
{
    return c->ms_per_fragment > 0 ? r->fill_bound_ms / c->ms_per_fragment * c->ms_per_lit_fragment : 0;
}

static void print_truth(const bench *b)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; i < b->truth_count; i++) {
        const bench_truth *t = &b->truths[i];
        if (!t->has_convergence)
            continue;
        printf("truth: %s at %dx%d samples a pixel, each at its own footprint (%d jittered frames, %.0f ms): "
               "%.2f dB from %dx%d, %.2f dB from itself at %dx%d reduced 2x2; its samples read at the pixel's "
               "footprint: %.2f dB from it\n",
               s->methods[t->method].name, b->grid, b->grid, b->grid * b->grid, t->ms, t->convergence.psnr, 2 * b->grid,
               2 * b->grid, t->has_scale ? t->scale.psnr : NAN, 2 * b->app->cli.width, 2 * b->app->cli.height,
               t->has_pixel_footprint ? t->pixel_footprint.psnr : NAN);
    }
}

static void print_row(const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    const calibration *cal = &b->cal;
    char error[200] = "-", name[120];
    if (r->has_error)
        snprintf(error, sizeof error, "%s%s%spsnr %.2f rmse %.5f max %.4f >1lsb %.3f%%; alike psnr %.2f",
                 r->against != bench_reference_method(s) ? "vs " : "",
                 r->against != bench_reference_method(s) ? s->methods[r->against].name : "",
                 r->against != bench_reference_method(s) ? ": " : "", r->error.psnr, r->error.rmse, r->error.max_abs,
                 r->error.pct_over_1lsb, r->has_own_error ? r->own_error.psnr : NAN);
    printf("%-34s %7d %9.3f %9.3f %9.3f %8.1f   %s\n", label(s, r, name, sizeof name), r->frames, r->min_ms,
           r->median_ms, r->p95_ms, 1000.0 / r->median_ms, error);
    int passes[BL_MAX_PASSES];
    bl_method_passes(s, r->method, passes);
    for (int k = 0; k < r->pass_count; k++) {
        /* What the pass took beyond its fill and its geometry; negative where the two overlapped
         * (a rasteriser shades one triangle while it sets up the next): an overlap, not a time. */
        double fill = (double)r->fragments_drawn[k] * cal->ms_per_fragment,
               geometry = bench_pass_geometry_ms(r, k, cal);
        double rest = r->wall_ms[k] - fill - geometry;
        printf("    %-18s gpu %7.3f ms  wall %7.3f ms = fill %6.3f + geometry %6.3f %s %6.3f  %8llu fragments "
               "%6llu vertices %6llu triangles%s%s\n",
               s->passes[passes[k]].name, r->gpu_ms[k], r->wall_ms[k], fill, geometry,
               rest >= 0 ? "+ other" : "- overlap", fabs(rest), r->fragments_drawn[k], r->geometry[k].vertices,
               r->geometry[k].triangles, r->detail[k][0] ? "  " : "", r->detail[k]);
    }
    double rest = r->median_ms - r->fill_bound_ms - r->geometry_bound_ms;
    printf("    update (the CPU's per-frame work) %.3f ms a frame\n", r->update_ms);
    printf("    fill-rate bound %.3f ms (%.3f ns a fragment): the median frame is %.2fx it\n", r->fill_bound_ms,
           1e6 * cal->ms_per_fragment, r->fill_bound_ms > 0 ? r->median_ms / r->fill_bound_ms : 0.0);
    printf("    geometry bound %.3f ms (%.1f ns a vertex, %.1f ns a triangle); fill + geometry %.3f ms, %s %.3f ms\n",
           r->geometry_bound_ms, 1e6 * cal->ms_per_vertex, 1e6 * cal->ms_per_triangle,
           r->fill_bound_ms + r->geometry_bound_ms, rest >= 0 ? "the rest" : "overlapping by", fabs(rest));
    printf("    the median frame takes as long as %.2f passes over the whole screen (one takes %.3f ms); "
           "shading its fragments\n    with the room's lit program (%.3f ns a fragment) would take %.3f ms, and "
           "the frame takes %.2f times that\n",
           cal->fullscreen_pass_ms > 0 ? r->median_ms / cal->fullscreen_pass_ms : 0.0, cal->fullscreen_pass_ms,
           1e6 * cal->ms_per_lit_fragment, lit_bound_ms(r, cal),
           lit_bound_ms(r, cal) > 0 ? r->median_ms / lit_bound_ms(r, cal) : 0.0);
}

static void print_budget(const bench *b)
{
    const bl_sample *s = b->app->sample;
    if (method_row(b, s->bench.budget_baseline) < 0)
        return;
    printf("\nError budget (from %s; errors against the truth, %s at %dx%d a pixel):\n", s->bench.budget_baseline,
           s->methods[bench_reference_method(s)].name, b->grid, b->grid);
    printf("%-16s %10s %10s %10s %10s %14s  %s\n", "method", "median ms", "vs base", "PSNR dB", "RMSE", "RMSE removed",
           "base");
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int base = budget_baseline_of(b, r);
        if (base < 0)
            continue;
        const bench_row *from = &b->rows[base];
        printf("%-16s %10.3f %+9.1f%% %10.2f %10.5f %13.0f%%  %s\n", s->methods[r->method].name, r->median_ms,
               100.0 * (r->median_ms / from->median_ms - 1), r->error.psnr, r->error.rmse, 100.0 * removed(r, from),
               s->methods[from->method].name);
    }
}

void bench_print_table(const bench *b)
{
    const bl_sample *s = b->app->sample;
    printf("%s  %dx%d  %s\n", s->name, b->app->cli.width, b->app->cli.height, b->app->backend->describe());
    print_truth(b);
    printf("%-34s %7s %9s %9s %9s %8s   %-26s\n", "method", "frames", "min ms", "median", "p95", "fps",
           "error against the truth; alike: against its reference sampled alike");
    for (int i = 0; i < b->count; i++)
        print_row(b, &b->rows[i]);
    print_budget(b);
}

/* ---- the reports ---- */

/* The metrics' members, into the object open. */
static void json_metrics(bl_json *j, const bl_metrics *m)
{
    bl_json_num(j, "rmse", m->rmse, -6);
    bl_json_num(j, "psnr", m->psnr, -6);
    bl_json_num(j, "max_abs", m->max_abs, -6);
    bl_json_num(j, "pct_over_1lsb", m->pct_over_1lsb, -6);
}

static void json_truth(bl_json *j, const bench *b)
{
    const bl_sample *s = b->app->sample;
    for (int i = 0; i < b->truth_count; i++) {
        const bench_truth *t = &b->truths[i];
        if (!t->has_convergence)
            continue;
        bl_json_object(j, "truth", false);
        bl_json_str(j, "method", s->methods[t->method].name);
        bl_json_int(j, "grid", b->grid);
        bl_json_int(j, "frames", b->grid * b->grid);
        bl_json_num(j, "ms", t->ms, 3);
        bl_json_object(j, "convergence", true);
        bl_json_int(j, "grid", 2 * b->grid);
        json_metrics(j, &t->convergence);
        bl_json_end(j);
        if (t->has_pixel_footprint) { /* its samples reading textures at the pixel's footprint */
            bl_json_object(j, "pixel_footprint", true);
            json_metrics(j, &t->pixel_footprint);
            bl_json_end(j);
        }
        if (t->has_scale) { /* the truth at twice the size, each 2 x 2 of its pixels averaged into one */
            bl_json_object(j, "scale", true);
            bl_json_array(j, "size", true);
            bl_json_int(j, NULL, 2 * b->app->cli.width);
            bl_json_int(j, NULL, 2 * b->app->cli.height);
            bl_json_end(j);
            json_metrics(j, &t->scale);
            bl_json_end(j);
        }
        bl_json_end(j);
    }
}

static void json_passes(bl_json *j, const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    int passes[BL_MAX_PASSES];
    bl_method_passes(s, r->method, passes);
    bl_json_array(j, "passes", false);
    for (int k = 0; k < r->pass_count; k++) {
        bl_json_object(j, NULL, true);
        bl_json_str(j, "name", s->passes[passes[k]].name);
        bl_json_bool(j, "output_space", s->bench.output_space & (1u << passes[k]));
        bl_json_num(j, "gpu_ms", r->gpu_ms[k], 4);
        bl_json_num(j, "wall_ms", r->wall_ms[k], 4);
        bl_json_int(j, "fragments", (long long)r->fragments_drawn[k]);
        bl_json_int(j, "vertices", (long long)r->geometry[k].vertices);
        bl_json_int(j, "triangles", (long long)r->geometry[k].triangles);
        bl_json_num(j, "fill_ms", (double)r->fragments_drawn[k] * b->cal.ms_per_fragment, 4);
        bl_json_num(j, "geometry_ms", bench_pass_geometry_ms(r, k, &b->cal), 4);
        if (r->detail[k][0])
            bl_json_str(j, "detail", r->detail[k]);
        bl_json_end(j);
    }
    bl_json_end(j);
}

static void json_row(bl_json *j, const bench *b, const bench_row *r)
{
    const bl_sample *s = b->app->sample;
    const calibration *cal = &b->cal;
    bl_json_object(j, NULL, false);
    bl_json_str(j, "method", s->methods[r->method].name);
    if (r->sweep >= 0) {
        bl_json_object(j, "sweep", true);
        bl_json_str(j, "name", s->bench.sweep->name);
        char setting[64];
        bl_json_str(j, "label", bench_sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
        bl_json_num(j, "value", bench_sweep_value(s->bench.sweep, r->sweep), -9);
        bl_json_end(j);
    }
    bl_json_bool(j, "default", r->method == 0 && r->sweep < 0 && r->samples == 1 && r->supersample == 1);
    bl_json_int(j, "samples", r->samples);
    bl_json_int(j, "supersample", r->supersample);
    bl_json_int(j, "frames", r->frames);
    bl_json_object(j, "frame_ms", true);
    bl_json_num(j, "min", r->min_ms, 4);
    bl_json_num(j, "p5", r->p5_ms, 4);
    bl_json_num(j, "median", r->median_ms, 4);
    bl_json_num(j, "p95", r->p95_ms, 4);
    bl_json_end(j);
    bl_json_num(j, "fill_bound_ms", r->fill_bound_ms, 4);
    bl_json_num(j, "geometry_bound_ms", r->geometry_bound_ms, 4);
    bl_json_num(j, "fullscreen_passes", cal->fullscreen_pass_ms > 0 ? r->median_ms / cal->fullscreen_pass_ms : 0, 3);
    bl_json_num(j, "lit_bound_ms", lit_bound_ms(r, cal), 4);
    bl_json_num(j, "update_ms", r->update_ms, 4);
    json_passes(j, b, r);
    if (r->has_own_error) {
        bl_json_object(j, "own_error", true);
        bl_json_str(j, "against", s->methods[r->against].name);
        json_metrics(j, &r->own_error);
        bl_json_end(j);
    }
    if (r->has_error) {
        bl_json_object(j, "error", true);
        bl_json_str(j, "against", s->methods[r->against].name);
        bl_json_int(j, "truth_grid", b->grid);
        json_metrics(j, &r->error);
        bl_json_end(j);
        if (r->has_edges_error) {
            bl_json_object(j, "edges_error", true);
            json_metrics(j, &r->edges_error);
            bl_json_end(j);
        }
    } else {
        bl_json_null(j, "error");
    }
    bl_json_end(j);
}

static void json_budget(bl_json *j, const bench *b)
{
    const bl_sample *s = b->app->sample;
    if (method_row(b, s->bench.budget_baseline) < 0)
        return;
    bl_json_object(j, "error_budget", false);
    bl_json_str(j, "baseline", s->bench.budget_baseline);
    bl_json_array(j, "rows", false);
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int base = budget_baseline_of(b, r);
        if (base < 0)
            continue;
        const bench_row *from = &b->rows[base];
        bl_json_object(j, NULL, true);
        bl_json_str(j, "method", s->methods[r->method].name);
        bl_json_str(j, "baseline", s->methods[from->method].name);
        bl_json_num(j, "median_ms", r->median_ms, 4);
        bl_json_num(j, "vs_baseline", r->median_ms / from->median_ms - 1, 4);
        bl_json_num(j, "psnr", r->error.psnr, -6);
        bl_json_num(j, "rmse", r->error.rmse, -6);
        bl_json_num(j, "rmse_removed", removed(r, from), 4);
        bl_json_end(j);
    }
    bl_json_end(j);
    bl_json_end(j);
}

bool bench_write_json(const bench *b)
{
    const bl_app *app = b->app;
    const bl_sample *s = app->sample;
    const calibration *cal = &b->cal;
    bl_text text = {0};
    bl_json j;
    bl_json_begin(&j, &text);
    bl_json_str(&j, "sample", s->name);
    bl_json_str(&j, "device", app->backend->describe()); /* the driver's words: quotes and all */
    bl_json_array(&j, "size", true);
    bl_json_int(&j, NULL, app->cli.width);
    bl_json_int(&j, NULL, app->cli.height);
    bl_json_end(&j);
    bl_json_int(&j, "frames", b->count ? b->rows[0].frames : 0);
    bl_json_int(&j, "max_samples", bl_target_max_samples());
    bl_json_num(&j, "fullscreen_pass_ms", cal->fullscreen_pass_ms, 4);
    bl_json_object(&j, "calibration", true);
    bl_json_num(&j, "ns_per_fragment", 1e6 * cal->ms_per_fragment, 4);
    bl_json_num(&j, "ns_per_vertex", 1e6 * cal->ms_per_vertex, 3);
    bl_json_num(&j, "ns_per_triangle", 1e6 * cal->ms_per_triangle, 3);
    bl_json_num(&j, "ns_per_lit_fragment", 1e6 * cal->ms_per_lit_fragment, 4);
    bl_json_end(&j);
    json_truth(&j, b);
    bl_json_array(&j, "methods", false);
    for (int i = 0; i < b->count; i++)
        json_row(&j, b, &b->rows[i]);
    bl_json_end(&j);
    json_budget(&j, b);
    if (s->bench.json)
        s->bench.json(&j);
    bl_json_finish(&j);
    char err[512];
    bool ok = text.data && bl_file_write(app->cli.bench_json, text.data, text.length, err, sizeof err);
    if (!ok)
        bl_error("%s", text.data ? err : "out of memory");
    bl_text_free(&text);
    return ok;
}

bool bench_write_csv(const bench *b)
{
    const bl_sample *s = b->app->sample;
    bl_text t = {0};
    bl_text_printf(&t, "sample,method,sweep,samples,supersample,pass,frames,frame_ms_min,frame_ms_median,frame_ms_p95,"
                       "gpu_ms,fragments,against,rmse,psnr,max_abs,pct_over_1lsb\n");
    for (int i = 0; i < b->count; i++) {
        const bench_row *r = &b->rows[i];
        int passes[BL_MAX_PASSES];
        bl_method_passes(s, r->method, passes);
        for (int k = -1; k < r->pass_count; k++) {
            char sweep[96] = "", setting[64];
            if (r->sweep >= 0)
                snprintf(sweep, sizeof sweep, "%s=%s", s->bench.sweep->name,
                         bench_sweep_label(s->bench.sweep, r->sweep, setting, sizeof setting));
            bl_text_printf(&t, "%s,%s,%s,%d,%d,%s,%d,%.4f,%.4f,%.4f,", s->name, s->methods[r->method].name, sweep,
                           r->samples, r->supersample, k < 0 ? "" : s->passes[passes[k]].name, r->frames, r->min_ms,
                           r->median_ms, r->p95_ms);
            if (k < 0)
                bl_text_printf(&t, ",,");
            else
                bl_text_printf(&t, "%.4f,%llu,", r->gpu_ms[k], r->fragments_drawn[k]);
            if (r->has_error)
                bl_text_printf(&t, "%s,%.6g,%.6g,%.6g,%.6g\n", s->methods[r->against].name, r->error.rmse,
                               r->error.psnr, r->error.max_abs, r->error.pct_over_1lsb);
            else
                bl_text_printf(&t, ",,,,\n");
        }
    }
    char err[512];
    bool ok = t.data && bl_file_write(b->app->cli.bench_csv, t.data, t.length, err, sizeof err);
    if (!ok)
        bl_error("%s", t.data ? err : "out of memory");
    bl_text_free(&t);
    return ok;
}
