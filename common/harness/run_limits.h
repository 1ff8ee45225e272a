/* The machine's limits a run can meet (run_limits.c): the address space (ulimit -v) and the file size
 * (ulimit -f) named in the line that says why a run stopped, a run refused up front where its address
 * space cannot hold the GL driver, and a fault (SIGSEGV, SIGBUS, SIGFPE, SIGILL) ended with one line
 * of ours and the run's temporary files removed. */
#ifndef BL_RUN_LIMITS_H
#define BL_RUN_LIMITS_H

#include <stdbool.h>
#include <stddef.h>

/* "memory is limited to 256 MiB of address space (ulimit -v)" into text, true, where it is limited. */
bool bl_limit_memory(char *text, size_t size);
/* "files are limited to 0 bytes (ulimit -f)" into text, true, where they are limited. */
bool bl_limit_file_size(char *text, size_t size);
/* Whether an errno is a limit of the machine's (a full disk, a file-size limit, no memory), not the
 * request's. */
bool bl_limit_errno(int error);
/* Refuses (false, the line in err) a run whose address space is below what the GL driver and its
 * shader compiler need with targets of width x height at samples a pixel (and the supersampled
 * frame's float targets where accumulated). */
bool bl_limits_check(int width, int height, int samples, bool accumulates, char *err, size_t errlen);
/* From now on a fault ends the run with one line of ours, "<sample>: crashed (SIGSEGV) ...", naming
 * the memory limit where there is one, after removing what the run made. Not under a sanitizer,
 * which reports faults itself. */
void bl_limits_on_faults(const char *sample);

#endif
