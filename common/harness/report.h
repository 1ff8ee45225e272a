/* The run's reporter: every line a run says on stderr, "<sample>: message" (sample.h's bl_error,
 * bl_usage_error and bl_note), in a file of its own, so that the files that report need nothing of
 * the run loop's (app.c). Inside the harness: a sample sees only sample.h's three. */
#ifndef BL_REPORT_H
#define BL_REPORT_H

#include <stdbool.h>

/* The name every line begins with (before a run: "bumplogo"). */
void bl_report_begin(const char *sample_name);
const char *bl_report_name(void);
/* Whether a run said why it failed (bl_error or bl_usage_error), and whether as bad usage (exit 2). */
bool bl_report_said(void);
bool bl_report_usage(void);

#endif
