/* The window's panel (Dear ImGui, in the module lib/libbl_panel.so, panel_imgui.cpp): the method,
 * the passes, term or total, pause, the sample's options, the frame time and a clicked pixel's
 * history, built from the sample's tables and the run's view alone (controls.h), with no code of
 * any sample's. What it asks for goes through the same requests as the page's (controls.h), so
 * keys, page and panel cannot disagree. The backend of a window loads it (backend_glfw.c); a run
 * without it keeps the HUD's text and every key. */
#ifndef BL_PANEL_H
#define BL_PANEL_H

#include <stdbool.h>
#include <stddef.h>

#include "controls.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the panel may call in the run: the view, the requests, an option's step and text. */
typedef struct bl_panel_calls {
    bool (*view)(bl_run_view *view);
    void (*request_method)(int method);
    void (*request_pass)(int stop);
    void (*request_option)(const char *text);
    void (*request_key)(int key);
    double (*option_step)(const bl_option *o);
    void (*request_samples)(int samples);
    /* A pass's blend tried in its place ("PASS=EQUATION:SRC:DST"; "PASS=" its own), from GL's own
     * lists of equations and factors (the names --blend takes). */
    void (*request_blend)(const char *spec);
    const char *const *blend_equations, *const *blend_factors;
    int blend_equation_count, blend_factor_count;
} bl_panel_calls;

/* The module's functions, looked up by name (kit/module.h's BL_MODULE). open: over a GLFW window
 * whose GL 3.3 context is current; draw: the panel over the window's framebuffer, false when the
 * view says it is hidden (H); wants_mouse, wants_keys: the panel has them this frame (the window's
 * own drag, scroll and keys wait); frame_area: where in the window the frame goes, at its aspect,
 * beside what the panel and a pixel's history took last frame (x, y from the top left, width,
 * height in window pixels); close: before the window goes. */
#define BL_PANEL_FUNCTIONS(X)                                                                                          \
    X(bool, bl_panel_open, (void *glfw_window, const bl_panel_calls *calls, char *err, size_t errlen))                 \
    X(bool, bl_panel_draw, (void))                                                                                     \
    X(bool, bl_panel_wants_mouse, (void))                                                                              \
    X(bool, bl_panel_wants_keys, (void))                                                                               \
    X(void, bl_panel_frame_area,                                                                                       \
      (int window_width, int window_height, int frame_width, int frame_height, float rect[4]))                         \
    X(void, bl_panel_close, (void))

#define X(ret, name, params) ret name params;
BL_PANEL_FUNCTIONS(X)
#undef X

#ifdef __cplusplus
}
#endif

#endif
