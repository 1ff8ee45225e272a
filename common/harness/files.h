/* Small file helpers: outputs written whole or not at all, path checks, and the cleanup of what a
 * failed or interrupted run made. */
#ifndef BL_FILES_H
#define BL_FILES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "text.h"

/* Checks that path can be created or replaced as a regular file: its directory exists and is
 * writable, it is no directory or device, and its name fits the file system (2: bad usage); an
 * existing file can be replaced by a rename at the run's end: not another user's in a sticky
 * directory, not immutable, not a mount point (1). 0 when it can, else the status with the reason. */
int bl_file_check_output(const char *path, char *err, size_t errlen);
/* path with its control characters escaped (\n, \t, \xNN, and then \\ too) so that one name
 * prints as one line; unchanged when it has none. Returns the length it needed. */
size_t bl_file_escape_name(const char *path, char *out, size_t size);
/* True when a and b name the same file: the same inode if both exist, else the same directory (by
 * device and inode: a link or a bind mount is another name for it) and the same name. */
bool bl_file_same(const char *a, const char *b);
/* True when file would lie in dir or below it, by what the directories are (device and inode),
 * not how they are spelt: "./d/../d/x.png", a link to d and a bind mount of d are all inside d. */
bool bl_file_inside(const char *file, const char *dir);
/* Creates the directory and its parents (like mkdir -p); fails if it exists as a non-directory.
 * Every level it creates is removed again if the run fails (bl_file_cleanup_run). */
bool bl_file_make_directory(const char *path, char *err, size_t errlen);

/* An output being written: a temporary file beside the target, created with O_EXCL (mkstemp: no
 * name to guess, no link followed), renamed over the target only when every write and the close
 * succeeded; the target is then a plain file, and a target that existed stays as it was on any
 * failure. The temporary file is removed on failure and by a signal (bl_file_cleanup_run). */
typedef struct bl_file {
    char path[4096], tmp[4096];
    FILE *file;
} bl_file;
bool bl_file_open(bl_file *o, const char *path, char *err, size_t errlen);
/* Flushes and closes, checking both, then renames; false (and the temporary file removed) with a
 * one-line reason naming the target. */
bool bl_file_commit(bl_file *o, char *err, size_t errlen);
void bl_file_abandon(bl_file *o);
/* Outputs put in place together at the end of a run, after the last thing that can fail: from
 * bl_file_hold_all(true) on, a committed output waits under its temporary name (checked, closed).
 * bl_file_place_all then puts every one in place, the step directory too, keeping each old target
 * under a hard link beside it: if any fails, all are taken back and the reason names its path. The
 * caller then prints what it wrote (bl_file_announcements) and either settles (the old targets
 * and the old step directory deleted; what was saved into that directory during the run carried
 * into the new one, whose names settling returns, else NULL) or takes everything back (standard
 * output failed). Signals wait from placing to settling. A run that fails before placing takes
 * its files back with the rest (bl_file_cleanup_run): every old output stays as it was. */
void bl_file_hold_all(bool on);
bool bl_file_place_all(char *err, size_t errlen);
const char *bl_file_announcements(void);
const char *bl_file_settle_all(void);
void bl_file_take_back_all(void);
/* The path of an output, for standard output once it is in place (escaped: one output, one line);
 * printed at once when outputs are not held (a window's screenshot). */
void bl_file_announce(const char *path);
/* A step directory (--step DIR) is one output: its files go into a staging directory made beside
 * it (DIR's parent/.bl-step-XXXXXX, into *staging), which bl_file_place_all puts in DIR's place
 * whole, swapping it with an existing DIR in one step; any failure, signal or kill before that
 * leaves DIR as it was. An existing DIR may hold only a step run's regular files (NN_*.png or .exr,
 * steps.json, contact.png, pixel.json): anything else is refused (2), since the directory is
 * replaced; so is a name too long for the file system. DIR must be replaceable and writable (1:
 * a mount point, another user's in a sticky directory). 0, or the status with the reason. */
int bl_file_stage_directory(const char *path, const char **staging, char *err, size_t errlen);
/* Writes data to path as one bl_file. */
bool bl_file_write(const char *path, const char *data, size_t size, char *err, size_t errlen);

/* What a run made and must take back if it fails or is interrupted: files and directories, removed
 * in the reverse order of their making. bl_file_cleanup_forget drops an entry (the file was renamed,
 * the run kept it); bl_file_cleanup_keep_all ends a successful run. Every signal whose default ends the
 * process (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGABRT, ...) cleans up and then ends it with
 * that signal; SIGXFSZ is ignored, so a file-size limit fails the write that meets it
 * (bl_file_cleanup_on_signals). */
void bl_file_cleanup_add(const char *path, bool directory);
void bl_file_cleanup_forget(const char *path);
void bl_file_cleanup_run(void);
void bl_file_cleanup_keep_all(void);
void bl_file_cleanup_on_signals(void);
/* What the run made removed, from a signal handler (unlink and rmdir alone: no memory freed). */
void bl_file_cleanup_signal_safe(void);

#endif
