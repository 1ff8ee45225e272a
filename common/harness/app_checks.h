/* What a run checks before its first frame (app_checks.c), apart from the run loop (app.c). Inside
 * the harness alone. */
#ifndef BL_APP_CHECKS_H
#define BL_APP_CHECKS_H

#include "run.h"

/* --list-methods, --list-passes: printed. */
int bl_app_print_lists(const bl_sample *s, const bl_cli *cli);
/* The run wants a window (not --headless, and a display there or GLFW asked for). */
bool bl_app_wants_window(const bl_cli *c);
/* Headless, a run shows nothing: it must write something, or it rendered for no one. */
bool bl_app_writes_something(const bl_app *app);
/* Every output path checked before anything renders: 0, or the exit status after one line. */
int bl_app_check_paths(bl_app *app);

#endif
