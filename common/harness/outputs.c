/* The run's outputs: --out (a still, or an animation fed frame by frame), --compare, --step and
 * --pixel after the frames, and the window's F12 screenshot. Every file waits under a temporary
 * name until the run's end (files.c's bl_file_hold_all), except a screenshot. */
#include <limits.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include "render.h"

#include "sample.h"
#include "files.h"

int bl_frame_write(bl_app *app, const char *path)
{
    bl_image img;
    char err[512];
    if (app->animation) { /* every frame is in it already */
        bool ok = bl_animation_end(app->animation, true, err, sizeof err);
        app->animation = NULL;
        if (!ok) {
            bl_error("%s", err);
            return 1;
        }
        return 0;
    }
    bl_target *t = bl_render_result(app);
    if (!t || !bl_target_read(t, &img)) {
        bl_error("cannot read the frame back");
        return 1;
    }
    bool ok = bl_image_write(path, &img, err, sizeof err);
    bl_image_free(&img);
    if (!ok) {
        bl_error("%s", err);
        return 1;
    }
    return 0;
}

int bl_frame_compare(bl_app *app)
{
    bl_image img;
    bl_metrics m;
    char err[512];
    bl_target *t = bl_render_result(app);
    if (!t || !bl_target_read(t, &img))
        return 1;
    bool ok = bl_image_compare(&img, &app->reference, &m, err, sizeof err);
    bl_image_free(&img);
    if (!ok) {
        bl_error("--compare %s: %s", app->cli.compare, err);
        return 1;
    }
    printf("compare %s: rmse=%.6f psnr=%.2f max_abs=%.6f pct_over_1lsb=%.4f%% (of the pixels)\n", app->cli.compare,
           m.rmse, m.psnr, m.max_abs, m.pct_over_1lsb);
    return 0;
}

bool bl_frame_add_to_animation(bl_app *app)
{
    char err[512];
    bl_image img;
    bl_target *t = bl_render_result(app);
    if (!app->animation &&
        !(app->animation = bl_animation_begin(app->cli.out, t->width, t->height, 30, err, sizeof err))) {
        bl_error("%s", err);
        return false;
    }
    if (!bl_target_read(t, &img)) {
        bl_error("out of memory for the animation's frame");
        return false;
    }
    bool ok = bl_animation_add(app->animation, &img, err, sizeof err);
    bl_image_free(&img);
    if (!ok)
        bl_error("%s", err);
    return ok;
}

int bl_run_outputs(bl_app *app)
{
    int status = 0;
    if (app->cli.out && (status = bl_frame_write(app, app->cli.out)) == 0)
        bl_file_announce(app->cli.out);
    if (!status && app->reference.pixels)
        status = bl_frame_compare(app);
    return status;
}

void bl_frame_screenshot(bl_app *app)
{
    /* In the current directory, NN_name-screenshot-K.png with the first K no file has: a screenshot
     * never replaces a file, an earlier run's screenshot included. */
    char path[256], where[PATH_MAX + 300];
    struct stat st;
    for (int shot = 1; shot < 10000; shot++) {
        snprintf(path, sizeof path, "%s-screenshot-%d.png", app->sample->name, shot);
        if (lstat(path, &st) != 0)
            break;
    }
    bl_file_hold_all(false); /* a screenshot is there when it is taken */
    int status = bl_frame_write(app, path);
    bl_file_hold_all(true);
    char cwd[PATH_MAX];
    snprintf(where, sizeof where, "%s/%s", getcwd(cwd, sizeof cwd) ? cwd : ".", path);
    if (status == 0) {
        bl_file_announce(where);
        snprintf(app->notice, sizeof app->notice, "F12: the frame written to %.200s", where);
    } else {
        snprintf(app->notice, sizeof app->notice, "F12: no screenshot (the reason is on stderr)");
    }
    app->notice_until = bl_now() + 5;
}
