/* The step-through's run (step.c), shared with its views (step_view.c: what a pixel sees, the
 * window's and the page's term view, a click's history). Inside the harness alone. */
#ifndef BL_STEP_PARTS_H
#define BL_STEP_PARTS_H

#include "step.h"
#include "sample.h"

#include "image.h"
#include "json.h"

typedef struct step_run {
    bl_app *app;
    const char *dir; /* where the files go (the staging directory), or NULL: --pixel alone */
    bl_target *frame;
    bl_target saved, term, raw_term; /* the frame before the pass; the pass alone; unclamped */
    int passes[BL_MAX_PASSES], n;
    bl_step_record rec[BL_MAX_PASSES];
    bl_image cleared; /* the frame before any pass, for --pixel's first "before" */
    float *agree;     /* multisampled: 1 where the pixel's samples agree after the passes so far */
    bool pixel, fixed_point;
    int samples, status;
    char err[512];
} step_run;

/* The pass alone over a cleared colour, on the depth and stencil the passes before it left (step.c):
 * drawn into into, read back into out (NULL: not read). */
bool bl_step_draw_term(step_run *r, int i, bl_target *into, float clear, bl_image *out);
/* What pixel x, y (from the top left) of target sees through the frame's camera (step_view.c). */
bl_pixel_point bl_step_pixel_point(const bl_frame *f, const bl_target *target, int x, int y);

#endif
