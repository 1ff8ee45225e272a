/* Long work says how far it has come: what is being done, i of n, the time so far and the time
 * left. While stderr is a terminal it is one line redrawn in place. Elsewhere (a file, a pipe) it
 * is a line of its own at most every 5 s, so work under 5 s says nothing there. The panel and the
 * page read the same words (bl_progress_text). */
#ifndef BL_PROGRESS_H
#define BL_PROGRESS_H

#include <stdbool.h>
#include <stddef.h>

typedef struct bl_progress {
    const char *sample;
    char what[160];
    int done, total;
    double start, last_drawn;
    bool drawn;
} bl_progress;

/* Begins a piece of work of total steps; quiet unless stderr is a terminal. */
void bl_progress_begin(bl_progress *p, const char *sample, const char *what, int total);
/* done of total steps so far: the line redrawn at most ten times a second (a log line at most every
 * 5 s off a terminal). */
void bl_progress_step(bl_progress *p, int done);
/* The line taken away again. */
void bl_progress_end(bl_progress *p);
/* "the truth: frame 12 of 64, 3.2 s so far, about 10 s left" */
void bl_progress_text(const bl_progress *p, char *out, size_t size);

#endif
