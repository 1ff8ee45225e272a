/* The run's reporter (report.h): one line each, "<sample>: message", a name with a newline in it
 * escaped so that a line stays one line. */
#include "report.h"

#include <stdarg.h>
#include <stdio.h>

#include "files.h"
#include "sample.h"

typedef struct reporter {
    const char *sample;
    bool said, usage;
} reporter;
static reporter report;

void bl_report_begin(const char *sample_name) { report = (reporter){.sample = sample_name}; }
const char *bl_report_name(void) { return report.sample ? report.sample : "bumplogo"; }
bool bl_report_said(void) { return report.said; }
bool bl_report_usage(void) { return report.usage; }

static void say_line(const char *format, va_list ap)
{
    char line[2048], shown[4096];
    vsnprintf(line, sizeof line, format, ap);
    bl_file_escape_name(line, shown, sizeof shown); /* a name with a newline in it: still one line */
    fprintf(stderr, "%s: %s\n", bl_report_name(), shown);
}

void bl_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    say_line(format, ap);
    va_end(ap);
    report.said = true;
}

void bl_usage_error(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    say_line(format, ap);
    va_end(ap);
    report.said = report.usage = true;
}

void bl_note(const char *format, ...)
{
    va_list ap;
    va_start(ap, format);
    say_line(format, ap);
    va_end(ap);
}
