/* The step-through's record of a pass (step.c), which its pixel history (pixel_history.c) and its
 * contact sheet (contact_sheet.c) read. Inside the harness: no sample includes it. */
#ifndef BL_STEP_H
#define BL_STEP_H

#include "run.h"

/* The fragments of one pass at one pixel the step-through tells apart: each one's src, in the order
 * drawn; a pixel where more drew says only how many. */
enum { BL_MAX_FRAGMENTS = 8 };

typedef struct bl_step_record {
    const char *name; /* the pass's */
    char total[96], term[96], mask[96], agree[96];
    bl_blend_state blend;
    int blend_states;
    bl_image term_img, total_img;
    bool touched;           /* at --pixel: the pass wrote a fragment there */
    bool agree_at;          /* at --pixel, multisampled: the pixel's samples agree after the pass */
    float before[4], at[4]; /* at --pixel: the total before the pass, and the term */
    float raw[4];           /* at --pixel: the term as the shader wrote it, before an 8-bit target clamps it */
    int xy[2];              /* at --pixel: where the pass wrote what the pixel shows (pixel_source) */
    bl_pixel_part parts[BL_MAX_PARTS]; /* at --pixel: the term's parts there (the sample's pixel_parts) */
    int part_count;
    /* A pass that blends, drawn again with the stencil counting the fragments that pass the depth
     * test: each of them blends, in the order drawn (a pass that tests the stencil itself is not
     * counted). */
    bool counted;                               /* its fragments were counted */
    char counts_file[96];                       /* NN_name_fragments.png: the count, over 16 */
    int layers;                                 /* NN_name_fragment_K files, K = 1 .. layers */
    char layer_files[BL_MAX_FRAGMENTS - 1][96]; /* the K-th fragment's src where more drew */
    int fragments;                              /* at --pixel: how many drew there (0: not counted) */
    float fragment_src[BL_MAX_FRAGMENTS][4];    /* at --pixel: each one's src; the last is at */
} bl_step_record;

/* The history at --pixel of the n passes recorded: printed, into hud_history (short, ASCII), full
 * (every line as printed), cells (a table's, tab-separated) and json (pixel.json), each that is
 * not NULL. samples: the frame's samples a pixel. False when out of memory. */
bool bl_pixel_history(const bl_app *app, const bl_step_record *rec, int n, bool fixed_point, int samples,
                      bl_text *hud_history, bl_text *full, bl_text *cells, bl_text *json);
/* contact.png: a row a pass, its term (over a checkerboard, brighter where it is dark), its
 * operation, its total. The image, to be written; false when out of memory. */
bool bl_contact_sheet(const bl_app *app, const bl_step_record *rec, int n, int samples, bl_image *sheet);

#endif
