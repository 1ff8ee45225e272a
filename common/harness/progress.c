#include "progress.h"

#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static bool on_terminal(void)
{
#ifdef __EMSCRIPTEN__
    return false; /* the page shows it itself */
#else
    return isatty(STDERR_FILENO);
#endif
}

void bl_progress_begin(bl_progress *p, const char *sample, const char *what, int total)
{
    *p = (bl_progress){.sample = sample, .total = total, .start = now()};
    snprintf(p->what, sizeof p->what, "%s", what);
}

void bl_progress_text(const bl_progress *p, char *out, size_t size)
{
    double spent = now() - p->start;
    int n = snprintf(out, size, "%s: %d of %d, %.1f s so far", p->what, p->done, p->total, spent);
    if (p->done > 0 && p->done < p->total && n > 0 && (size_t)n < size)
        snprintf(out + n, size - (size_t)n, ", about %.0f s left", spent / p->done * (p->total - p->done) + 0.5);
}

/* Off a terminal (stderr redirected to a file or a pipe) a line of its own, at most every
 * LOG_SECONDS and once more at the end of work that took that long: a log a reader can follow,
 * where the terminal's line redrawn in place would be one long line of carriage returns. */
enum { LOG_SECONDS = 5 };

void bl_progress_step(bl_progress *p, int done)
{
    p->done = done;
    double t = now();
    const char *who = p->sample ? p->sample : "bumplogo";
    char line[300];
    if (!on_terminal()) {
#ifndef __EMSCRIPTEN__
        double since = t - (p->last_drawn > 0 ? p->last_drawn : p->start);
        if (since < LOG_SECONDS && !(done == p->total && p->last_drawn > 0))
            return;
        bl_progress_text(p, line, sizeof line);
        fprintf(stderr, "%s: %s\n", who, line);
        p->last_drawn = t;
#endif
        return;
    }
    if ((t - p->last_drawn < 0.1 && done < p->total) || t - p->start < 0.5)
        return; /* quick work says nothing */
    bl_progress_text(p, line, sizeof line);
    fprintf(stderr, "\r\033[K%s: %s", who, line);
    fflush(stderr);
    p->last_drawn = t, p->drawn = true;
}

void bl_progress_end(bl_progress *p)
{
    if (p->drawn) {
        fprintf(stderr, "\r\033[K");
        fflush(stderr);
    }
    p->drawn = false;
}
