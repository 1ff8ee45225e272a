/* The bench's parts (bench.c: plan the rows, render the truths, time each row; bench_calibrate.c:
 * what a fragment, a vertex and a triangle cost; bench_report.c: the table, the JSON and the CSV).
 * Inside the harness: nothing else includes it. */
#ifndef BL_BENCH_PARTS_H
#define BL_BENCH_PARTS_H

#include "render.h"
#include "sample.h"

#include "image.h"

/* What the bench explains a frame by, measured at the bench's size in the same run:
 * - the time one fragment costs, from full-screen textured passes each ended with glFinish:
 *   the fill-rate bound of a frame is its fragments (occlusion queries) times this;
 * - the time one vertex and one triangle cost beyond that, from closed meshes (a knot, as the
 *   room's logo is, half its triangles facing away and culled) drawn through the room's lit program:
 *   one of 32768 triangles collapsed to a point (every vertex shaded, no triangle with an area)
 *   gives a vertex's cost; then the same knot and one of 512 triangles over the same third of the
 *   target (near enough the same fragments, counted and charged at a fragment's cost), whose difference
 *   less the vertices' gives a submitted triangle's. The geometry bound of a pass is what it submits
 *   times these.
 * Frame = fill + geometry + what neither explains (draw calls, state, clears, waits). */
typedef struct calibration {
    double ms_per_fragment, fullscreen_pass_ms, ms_per_vertex, ms_per_triangle;
    double ms_per_lit_fragment; /* the same full-screen pass through the room's lit program */
} calibration;

/* The calibration, measured at the bench's size in this run (bench_calibrate.c). */
calibration bench_calibrate(bl_app *app);

enum { SETTINGS_MAX = BL_MAX_SWEEP * BL_MAX_SWEEP_VARIANTS };
enum { ROWS_MAX = BL_MAX_METHODS + SETTINGS_MAX + 8, TRUTHS_MAX = SETTINGS_MAX + 4 };

typedef struct bench_row {
    int method, sweep;        /* the sweep's setting, or -1 */
    int samples, supersample; /* --samples and --supersample it is rendered with */
    int against;              /* the method whose truth it is compared with */
    int frames;
    double min_ms, p5_ms, median_ms, p95_ms;
    double gpu_ms[BL_MAX_PASSES], wall_ms[BL_MAX_PASSES];
    unsigned long long fragments_drawn[BL_MAX_PASSES]; /* fragments that passed, by occlusion query */
    int pass_count;
    bool has_error, has_own_error, has_edges_error;
    bl_metrics error; /* against the truth */
    /* against the truth's samples reading textures at the pixel's footprint: its error with the
     * texture filter's part left out (its edges, and its own approximation) */
    bl_metrics edges_error;
    bl_metrics own_error; /* against its reference rendered alike (the same samples a pixel): the
                           * technique's approximation alone, the aliasing both share left out */
    double fill_bound_ms, geometry_bound_ms;
    bl_geometry_count geometry[BL_MAX_PASSES]; /* what each pass submits a frame */
    char detail[BL_MAX_PASSES][64];            /* the sample's pass_detail, of the last timed frame */
    double update_ms; /* the sample's update(): its CPU work a frame (per-vertex Fresnel, emboss shifts, ...) */
} bench_row;

/* A truth: a method (the reference, or the one another method is compared with) in a sweep's
 * setting, at grid x grid samples a pixel. */
typedef struct bench_truth {
    int method, sweep;
    bl_image image;
    double ms;            /* the time it took to render */
    bool has_convergence; /* against 2 grid x 2 grid, for the sample's own reference */
    bl_metrics convergence;
    bool has_scale; /* against the truth at twice the size reduced 2 x 2: the same image at any size */
    bl_metrics scale;
    /* The same samples reading textures at the output pixel's footprint, and how far that is from
     * the truth: the part of an error that is the texture filter's. */
    bool has_pixel_footprint;
    bl_image pixel_image;
    bl_metrics pixel_footprint;
} bench_truth;

typedef struct bench {
    bl_app *app;
    calibration cal;
    int grid; /* the truth's N: N x N samples a pixel */
    bench_row rows[ROWS_MAX];
    int count;
    bench_truth truths[TRUTHS_MAX];
    int truth_count;
} bench;

/* The sample's reference method (its truth's); a sweep's setting's value; the geometry bound of a
 * row's pass k at the calibration's prices. */
int bench_reference_method(const bl_sample *s);
double bench_sweep_value(const bl_sweep *sw, int setting);
double bench_pass_geometry_ms(const bench_row *r, int k, const calibration *c);
/* "8", "0.5 bicubic": a sweep's setting as the rows name it. */
const char *bench_sweep_label(const bl_sweep *sw, int setting, char *buf, size_t len);

/* What the rows measured: the table on stdout, --bench-json and --bench-csv (bench_report.c). */
void bench_print_table(const bench *b);
bool bench_write_json(const bench *b);
bool bench_write_csv(const bench *b);

#endif
