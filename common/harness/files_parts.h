/* What files.c (cleanup, paths, checks) and files_place.c (outputs held, then placed together)
 * share. Inside the harness alone. */
#ifndef BL_FILES_PARTS_H
#define BL_FILES_PARTS_H

#include <signal.h>
#include <stddef.h>
#include <sys/stat.h>

/* path's directory ("." or "/" where it has no other) into dir; path's last component. */
void bl_file_directory_of(const char *path, char *dir, size_t size);
const char *bl_file_base_of(const char *path);
/* Every signal held back, the mask before it into saved: a list changes whole, or not at all. */
void bl_file_hold_signals(sigset_t *saved);
/* Why a write failed, in words (strerror's, and the machine's limit where it is ulimit -f's). */
const char *bl_file_write_failure(int error);
/* Whether path (which exists, st its lstat) can be replaced by a rename from its directory dir: 0,
 * or 1 with the reason in err. */
int bl_file_check_replaceable(const char *path, const struct stat *st, const char *dir, char *err, size_t errlen);

/* While a run holds its outputs (files_place.c): tmp kept, to be renamed over path at the run's end.
 * 1 held, 0 none are held (rename it now), -1 out of memory. */
int bl_file_hold(const char *tmp, const char *path);

#endif
