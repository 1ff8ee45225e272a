/* --help, a page's keys, and an option's step and text (cli_parts.h). */
#include "cli_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The sample's own options, each with its default unless its help says it already; the query's form
 * on a page (name=VALUE), the command line's in a terminal. */
static void print_own_options(const bl_sample *s, bool query)
{
    for (int i = 0; i < s->option_count; i++) {
        const bl_option *o = &s->options[i];
        char left[64];
        snprintf(left, sizeof left, "%s%s%s", query ? o->name + 2 : o->name, o->arg ? (query ? "=" : " ") : "",
                 o->arg ? o->arg : "");
        char given[64] = "";
        if (!strstr(o->help, "default")) {
            if (o->type == BL_OPTION_INT)
                snprintf(given, sizeof given, " (default %d)", *(const int *)o->value);
            else if (o->type == BL_OPTION_FLOAT)
                snprintf(given, sizeof given, " (default %g)", (double)*(const float *)o->value);
            else if (o->type == BL_OPTION_CHOICE)
                snprintf(given, sizeof given, " (default %s)", o->choices[*(const int *)o->value]);
        }
        /* Within 100 columns: a long name on a line of its own, a long help wrapped at a space. */
        char text[512];
        snprintf(text, sizeof text, "%s%s", o->help, given);
        if (strlen(left) > 24)
            printf("  %s\n%27s", left, "");
        else
            printf("  %-24s ", left);
        const char *t = text;
        while (strlen(t) > 73) {
            const char *cut = t + 73;
            while (cut > t && *cut != ' ')
                cut--;
            if (cut == t)
                break;
            printf("%.*s\n%27s", (int)(cut - t), t, "");
            t = cut + 1;
        }
        printf("%s\n", t);
    }
}

void bl_cli_print_help(const bl_sample *s, const char *program)
{
    bool long_title = strlen(s->name) + 2 + strlen(s->summary) > 100; /* within 100 columns */
    printf("%s:%s%s\n\nusage: %s [options]\n\n", s->name, long_title ? "\n  " : " ", s->summary, program);
    printf("  --headless               render offscreen (automatic when there is no display)\n"
           "  --backend auto|glfw|osmesa|egl\n"
           "  --size WxH               output size, W and H in 1..%d (default 1280x720)\n"
           "  --frames N               frames to render, then exit (headless default 1)\n"
           "  --time T                 animation time of the first frame, seconds (step 1/60 after; default %g)\n"
           "  --eye X,Y,Z --look X,Y,Z camera position and target\n",
           BL_SIZE_MAX, s->time);
    if (s->has_light)
        printf("  --light X,Y,Z            light position\n");
    printf("  --method NAME            technique variant (--list-methods); 'all' with --bench\n"
           "  --pass N|NAME            stop after that pass (--list-passes; keys 1-9 in a window)\n"
           "  --out FILE               write the last frame (png 8-bit, exr float, ...)\n"
           "  --step DIR               write every pass of the last frame: term, total, mask, steps.json\n"
           "  --pixel X,Y              print what every pass of the last frame did to that pixel (from the\n"
           "                           top left): term, blend with its numbers, total; with --step, pixel.json\n"
           "  --bench                  benchmark: a warm-up (--bench-warmup S, default 1), then timed frames:\n"
           "                           --bench-frames N of them, or for --bench-seconds S (default 5), not both;\n"
           "                           --bench-json FILE, --bench-csv FILE\n"
           "  --compare REF            print error metrics of the frame against image REF\n"
           "  --hud                    draw the HUD's text into a headless frame (a window has the panel; H)\n"
           "  --flybox DEV|sim         a BG Systems Flybox on serial device DEV, or the built-in emulator\n"
           "  --flybox-rate N          its rate (default 19200); --deadzone D (default 0.1, 0 none)\n"
           "  --gamepad                a gamepad, mapped onto the Flybox's axes and buttons\n"
           "  -v, --verbose            say which backend runs, and the last frame's HUD (all of it with --hud)\n"
           "  --samples N              multisample every pass: 1 (none), 2, 4 or 8 samples a pixel, as\n"
           "                           the GL allows (GL_MAX_SAMPLES), resolved before the frame is read\n"
           "  --supersample N          render N x N frames, each moved inside its pixels, and average them\n"
           "                           (1..16): the reference this way is the truth the bench measures by\n"
           "  --texture-footprint sample|pixel\n"
           "                           how those frames read textures: each at its own footprint, 1/N of\n"
           "                           a pixel (sample, the default: the scene's box-filtered image), or\n"
           "                           at the output pixel's (pixel: the pixel grid's filter, averaged)\n"
           "  --blend PASS=EQ:SRC:DST  draw that pass with another colour blend (GL's names: add:one:one),\n"
           "                           comma-separated for more passes; the technique's own is the default\n"
           "  --list-methods, --list-passes, --help, --version\n");
    if (s->option_count)
        printf("\n%s options:\n", s->name);
    print_own_options(s, false);
    printf("\nwindow keys (the panel does the same with the mouse):\n"
           "  1-9 stop after that pass, ] or Page Down next pass, [ or Page Up previous, 0 (zero) all\n"
           "  passes, T the pass's term alone or the total so far, M next method, O (letter) next option,\n"
           "  + and - step it, Space pause,\n"
           "  A the next count of samples a pixel (--samples), D the difference from the truth (|frame -\n"
           "  truth| x 32, its PSNR; pauses the clock while the truth is computed),\n"
           "  H the panel (or HUD), F12 screenshot, Ctrl+click a pixel's history (Esc clears it), Esc quit;\n"
           "  drag to orbit, scroll to zoom.\n");
    if (s->keys_help)
        printf("%s's own keys:\n  %s.\n", s->name, s->keys_help);
    printf("exit status: 0 ok, 1 run-time failure, 2 bad usage.\n");
}

void bl_cli_print_page_keys(const bl_sample *s)
{
    printf("%s's page takes these keys in its query (?time=1.5&method=NAME: each a long option of the\n"
           "native program, without its dashes):\n"
           "  size=WxH                 the frame's size, W and H in 1..%d (default 1280x720)\n"
           "  time=T                   the animation's time of the first frame, seconds (default %g)\n"
           "  eye=X,Y,Z look=X,Y,Z     the camera's position and target\n",
           s->name, BL_SIZE_MAX, s->time);
    if (s->has_light)
        printf("  light=X,Y,Z              the light's position\n");
    printf("  method=NAME              the technique's variant (the method selector lists them)\n"
           "  pass=N|NAME              stop after that pass (the stepper steps them)\n"
           "  pixel=X,Y                that pixel's history beside the frame (from the top left), as a click\n"
           "  samples=N                multisample every pass: 1, 2, 4 or 8 samples a pixel, as WebGL allows\n"
           "  supersample=N            N x N frames a frame, each moved inside its pixels, averaged (1..16)\n"
           "  blend=PASS=EQ:SRC:DST    draw that pass with another colour blend (GL's names: add:one:one)\n"
           "  hud                      draw the HUD's text into the frame\n"
           "  dump                     the frame at time, as a PNG data URL in the page (for scripts)\n");
    if (s->option_count)
        printf("\n%s's own:\n", s->name);
    print_own_options(s, true);
    printf("\nWhat the native program writes or measures (out, step, bench, compare) a page does not.\n");
}

bool bl_option_adjustable(const bl_option *o)
{
    return o->type == BL_OPTION_INT || o->type == BL_OPTION_FLOAT || o->type == BL_OPTION_CHOICE ||
           o->type == BL_OPTION_FLAG;
}

int bl_option_next_adjustable(const bl_sample *s, int option)
{
    for (int i = option + 1; i < s->option_count; i++)
        if (bl_option_adjustable(&s->options[i]))
            return i;
    return -1;
}

double bl_option_step_size(const bl_option *o)
{
    if (o->type != BL_OPTION_FLOAT)
        return 1;
    /* A round number (1, 2 or 5 times a power of ten): at most a tenth of the value, and at least a
     * thousandth of the range, so a value near 0 still moves. */
    double want = fmax(0.1 * fabs((double)*(const float *)o->value), (o->max - o->min) / 1000);
    double decade = pow(10, floor(log10(want > 0 ? want : 1e-6)));
    return want >= 5 * decade ? 5 * decade : want >= 2 * decade ? 2 * decade : decade;
}

void bl_option_step(const bl_option *o, int dir)
{
    switch (o->type) {
    case BL_OPTION_INT: {
        int *v = o->value;
        double next = (double)*v + dir;
        *v = (int)(next < o->min ? o->min : next > o->max ? o->max : next);
        break;
    }
    case BL_OPTION_FLOAT: {
        float *v = o->value;
        double step = bl_option_step_size(o);
        double next = step * round(((double)*v + dir * step) / step); /* on the step's grid: round numbers */
        *v = (float)(next < o->min ? o->min : next > o->max ? o->max : next);
        break;
    }
    case BL_OPTION_CHOICE: {
        int *v = o->value, n = 0;
        while (o->choices[n])
            n++;
        *v = ((*v + dir) % n + n) % n;
        break;
    }
    case BL_OPTION_FLAG: *(bool *)o->value = !*(bool *)o->value; break;
    default: break;
    }
}

void bl_option_text(const bl_option *o, char *out, size_t size)
{
    switch (o->type) {
    case BL_OPTION_INT: snprintf(out, size, "%s %d in [%g, %g]", o->name, *(int *)o->value, o->min, o->max); break;
    case BL_OPTION_FLOAT:
        snprintf(out, size, "%s %.4g in [%g, %g]", o->name, *(float *)o->value, o->min, o->max);
        break;
    case BL_OPTION_CHOICE: snprintf(out, size, "%s %s", o->name, o->choices[*(int *)o->value]); break;
    case BL_OPTION_FLAG: snprintf(out, size, "%s %s", o->name, *(bool *)o->value ? "on" : "off"); break;
    default: snprintf(out, size, "%s", o->name); break;
    }
}
