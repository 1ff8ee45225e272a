#define _XOPEN_SOURCE 700 /* realpath */
#define _GNU_SOURCE       /* syscall: renameat2's exchange */
#include "files.h"
#include "files_parts.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h> /* NAME_MAX */
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/syscall.h> /* SYS_renameat2: a rename that never replaces, an exchange */
#endif

/* The outputs a run writes (files.h), held under temporary names until its end, then put in place
 * together; a step directory staged beside its target. (Cleanup and paths: files.c.) */

/* ---- outputs held until the run's end, and put in place together ---- */

/* A committed output waiting under its temporary name, and while the outputs are placed, the old
 * target kept under a hard link beside it, so a failure can put it back. */
typedef struct held_file {
    char *tmp, *path, *backup;
    bool existed, placed, staged; /* staged: a file of the step directory, inside the staging directory */
    dev_t dev;
    ino_t ino;
} held_file;

/* How the step directory went into its target's place, so it can be taken back. */
typedef enum { DIR_NOT_PLACED, DIR_RENAMED, DIR_EXCHANGED, DIR_ASIDE } dir_placing;

enum { HELD_MAX = 512, CARRIED_MAX = 1024 };
static struct {
    bool on;
    int count;
    held_file file[HELD_MAX];
    char staging[4096], target[4096], aside[4200]; /* one staged directory: --step's */
    dir_placing dir;
    char *carried[CARRIED_MAX]; /* names carried from the old step directory into the new one */
    int carried_count;
    bl_text announced; /* the paths to print once every output is in place */
    char note[700];    /* what settling says: the files carried over into the new step directory */
    sigset_t saved;    /* the signal mask while the outputs are being placed */
    bool placing;
} held;

void bl_file_hold_all(bool on) { held.on = on; }

void bl_file_announce(const char *path)
{
    char shown[8300];
    bl_file_escape_name(path, shown, sizeof shown);
    if (held.on)
        bl_text_printf(&held.announced, "%s\n", shown);
    else
        printf("%s\n", shown);
}

/* A step run's own names: NN_NAME_{total,term,mask}.{png,exr}, steps.json, contact.png, pixel.json. */
static bool step_file_name(const char *name)
{
    size_t n = strlen(name);
    if (!strcmp(name, "steps.json") || !strcmp(name, "contact.png") || !strcmp(name, "pixel.json"))
        return true;
    return n > 8 && name[0] >= '0' && name[0] <= '9' && name[1] >= '0' && name[1] <= '9' && name[2] == '_' &&
           (!strcmp(name + n - 4, ".png") || !strcmp(name + n - 4, ".exr"));
}

/* A step run's own file: a regular file with a step run's name. Whatever else is in a step
 * directory is someone else's. */
static bool step_file(const char *dir, const char *name)
{
    char path[4400];
    struct stat st;
    return step_file_name(name) && snprintf(path, sizeof path, "%s/%s", dir, name) < (int)sizeof path &&
           lstat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* An existing step directory holds a step run's files and nothing else (2 and the reason
 * otherwise): it is replaced whole. */
static int check_old_entries(const char *path, char *err, size_t errlen)
{
    DIR *d = opendir(path);
    if (!d) {
        snprintf(err, errlen, "%s: cannot read the directory: %s", path, strerror(errno));
        return 1;
    }
    const struct dirent *e;
    int status = 0;
    while (!status && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && !step_file(path, e->d_name)) {
            snprintf(err, errlen,
                     "%s: holds %s'%s', which no step run writes: --step replaces its directory whole, "
                     "so name an empty or a step directory",
                     path, step_file_name(e->d_name) ? "the non-file " : "", e->d_name);
            status = 2;
        }
    closedir(d);
    return status;
}

int bl_file_stage_directory(const char *given, const char **staging_out, char *err, size_t errlen)
{
    char parent[4096], path[4096];
    struct stat st;
    *staging_out = NULL;
    if (!*given || strlen(given) >= sizeof parent - 32) {
        snprintf(err, errlen, "bad directory name '%.200s'", given);
        return 2;
    }
    snprintf(path, sizeof path, "%s", given);
    for (size_t n = strlen(path); n > 1 && path[n - 1] == '/'; n--) /* "steps/" is steps */
        path[n - 1] = '\0';
    const char *base = bl_file_base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: name the step directory itself, not . or ..", path);
        return 2;
    }
    bl_file_directory_of(path, parent, sizeof parent);
    /* The name must fit where it goes: the nearest directory that exists says how long one may be. */
    char nearest[4096];
    snprintf(nearest, sizeof nearest, "%s", parent);
    while (stat(nearest, &st) != 0 && strcmp(nearest, ".") && strcmp(nearest, "/")) {
        char up[4096];
        bl_file_directory_of(nearest, up, sizeof up);
        snprintf(nearest, sizeof nearest, "%s", up);
    }
    long name_max = pathconf(nearest, _PC_NAME_MAX);
    if (name_max <= 0)
        name_max = NAME_MAX;
    if ((long)strlen(base) > name_max) {
        snprintf(err, errlen, "%.200s...: the directory name is longer than the %ld characters this file system allows",
                 path, name_max);
        return 2;
    }
    if (lstat(path, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            snprintf(err, errlen, "%s: exists and is not a directory", path);
            return 2;
        }
        int status = check_old_entries(path, err, errlen);
        if (!status && access(path, W_OK) != 0) { /* its old files are removed when it is replaced */
            snprintf(err, errlen, "%s: the directory is not writable", path);
            status = 1;
        }
        if (!status)
            status = bl_file_check_replaceable(path, &st, parent, err, errlen);
        if (status)
            return status;
    }
    if (!bl_file_make_directory(parent, err, errlen))
        return 2;
    char staging[sizeof held.staging];
    int n = snprintf(staging, sizeof staging, "%s/.bl-step-XXXXXX", parent);
    if (n < 0 || (size_t)n >= sizeof staging) {
        snprintf(err, errlen, "%.200s: the path is too long", path);
        return 2;
    }
    sigset_t saved;
    bl_file_hold_signals(&saved); /* made and registered as one step */
    bool made_it = mkdtemp(staging) != NULL;
    int made_errno = errno;
    if (made_it)
        bl_file_cleanup_add(staging, true);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (!made_it) {
        snprintf(err, errlen, "%s: cannot create directory: %s", path, strerror(made_errno));
        return 2;
    }
    mode_t mask = umask(0);
    umask(mask);
    chmod(staging, 0777 & ~mask);
    memcpy(held.staging, staging, sizeof staging);
    snprintf(held.target, sizeof held.target, "%s", path);
    *staging_out = held.staging;
    return 0;
}

/* Removes a step run's files from dir, and dir itself if that empties it. */
static void remove_run_files(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        const struct dirent *e;
        char path[4600];
        while ((e = readdir(d)))
            if (step_file(dir, e->d_name) && snprintf(path, sizeof path, "%s/%s", dir, e->d_name) < (int)sizeof path)
                unlink(path);
        closedir(d);
    }
    rmdir(dir);
}

/* A rename that never replaces: Linux's RENAME_NOREPLACE, else a check just before. */
static int rename_no_replace(const char *from, const char *to)
{
#if defined(__linux__) && defined(SYS_renameat2)
    if (syscall(SYS_renameat2, AT_FDCWD, from, AT_FDCWD, to, 1 /* RENAME_NOREPLACE */) == 0)
        return 0;
    if (errno != EINVAL && errno != ENOSYS)
        return errno;
#endif
    struct stat st;
    if (lstat(to, &st) == 0)
        return EEXIST;
    return rename(from, to) == 0 ? 0 : errno;
}

/* The old step directory, swapped out to old_dir: whatever it holds that is not a step run's file
 * (a file or folder saved into it during the run) goes into the new directory. 0, or the
 * errno of an entry that could not be carried over, its new path in failed (the caller then takes
 * everything back, the carried entries with it). */
static int carry_over(const char *old_dir, char *failed, size_t failed_size)
{
    DIR *d = opendir(old_dir);
    if (!d)
        return 0;
    const struct dirent *e;
    int why = 0;
    while (!why && (e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char from[4600], to[4600];
        struct stat st;
        snprintf(from, sizeof from, "%s/%s", old_dir, e->d_name);
        snprintf(to, sizeof to, "%s/%s", held.target, e->d_name);
        if (lstat(from, &st) != 0 || step_file(old_dir, e->d_name))
            continue;
        char *name = held.carried_count < CARRIED_MAX ? strdup(e->d_name) : NULL;
        if (!name)
            why = ENOMEM;
        else if ((why = rename_no_replace(from, to)) != 0)
            free(name);
        else
            held.carried[held.carried_count++] = name;
        if (why)
            snprintf(failed, failed_size, "%s", to);
    }
    closedir(d);
    return why;
}

/* The carried entries back into the old directory, now at old_dir again. */
static void carry_back(const char *old_dir)
{
    for (int i = 0; i < held.carried_count; i++) {
        char from[4600], to[4600];
        snprintf(from, sizeof from, "%s/%s", held.staging, held.carried[i]);
        snprintf(to, sizeof to, "%s/%s", old_dir, held.carried[i]);
        rename_no_replace(from, to);
    }
}

/* "kept notes.txt, drafts" for settling's line. */
static void note_carried(void)
{
    size_t n = 0;
    held.note[0] = '\0';
    for (int i = 0; i < held.carried_count && n + 8 < sizeof held.note; i++) {
        char shown[300];
        bl_file_escape_name(held.carried[i], shown, sizeof shown);
        n += (size_t)snprintf(held.note + n, sizeof held.note - n, "%s%s", i ? ", " : "", shown);
    }
}

/* Deletes the old step files left in old_dir and old_dir itself (settling: nothing can fail). */
static void remove_old_directory(const char *old_dir)
{
    for (int attempt = 0; attempt < 3; attempt++) {
        char failed[16];
        carry_over(old_dir, failed, sizeof failed); /* anything saved there in the last moments */
        remove_run_files(old_dir);
        if (rmdir(old_dir) == 0 || errno != ENOTEMPTY)
            return;
    }
}

static int exchange(const char *a, const char *b)
{
#if defined(__linux__) && defined(SYS_renameat2)
    if (syscall(SYS_renameat2, AT_FDCWD, a, AT_FDCWD, b, 2 /* RENAME_EXCHANGE */) == 0)
        return 0;
    return errno;
#else
    (void)a, (void)b;
    return ENOSYS;
#endif
}

/* The staged directory into its target's place: a new name renamed, an existing directory swapped
 * with it in one step (Linux's renameat2 exchange), so that no moment leaves the target missing or
 * mixed; where a file system has no exchange, the old one set aside first. */
static int place_directory(void)
{
    struct stat st;
    if (lstat(held.target, &st) != 0) {
        if (rename(held.staging, held.target) != 0)
            return errno;
        held.dir = DIR_RENAMED;
        return 0;
    }
    int why = exchange(held.staging, held.target);
    if (why == 0) {
        held.dir = DIR_EXCHANGED;
        return 0;
    }
    if (why != EINVAL && why != ENOSYS)
        return why;
    snprintf(held.aside, sizeof held.aside, "%s.old", held.staging);
    if (rename(held.target, held.aside) != 0)
        return errno;
    if (rename(held.staging, held.target) != 0) {
        why = errno;
        rename(held.aside, held.target);
        return why;
    }
    held.dir = DIR_ASIDE;
    return 0;
}

/* Where the old step directory is while the new one is in place. */
static const char *old_directory(void)
{
    return held.dir == DIR_EXCHANGED ? held.staging : held.dir == DIR_ASIDE ? held.aside : NULL;
}

/* The new step directory taken out of its target's place again, the old one back. */
static void unplace_directory(void)
{
    if (held.dir == DIR_RENAMED)
        rename(held.target, held.staging);
    else if (held.dir == DIR_EXCHANGED)
        exchange(held.staging, held.target);
    else if (held.dir == DIR_ASIDE && rename(held.target, held.staging) == 0)
        rename(held.aside, held.target);
    held.dir = DIR_NOT_PLACED;
}

/* A file's target kept as it is, under a hard link beside it, while the outputs are placed. */
static void keep_old_target(held_file *f)
{
    struct stat st;
    f->existed = lstat(f->path, &st) == 0;
    if (!f->existed)
        return;
    char dir[4096], name[4200];
    bl_file_directory_of(f->path, dir, sizeof dir);
    for (int attempt = 0; attempt < 16 && !f->backup; attempt++) {
        snprintf(name, sizeof name, "%s/.bl-old-XXXXXX", dir);
        int fd = mkstemp(name);
        if (fd < 0)
            return;
        close(fd);
        unlink(name);
        if (link(f->path, name) == 0) {
            f->backup = strdup(name);
            if (f->backup)
                bl_file_cleanup_add(name, false);
            else
                unlink(name);
        } else if (errno != EEXIST) {
            return; /* no hard links here: this one is placed last, and cannot be taken back */
        }
    }
}

/* A placed file taken back: the old target restored, or a new one removed if it is still ours. */
static void unplace_file(held_file *f)
{
    if (!f->placed)
        return;
    f->placed = false;
    if (f->staged)
        return; /* inside the staging directory, which goes as a whole */
    struct stat st;
    if (f->backup) {
        if (rename(f->backup, f->path) == 0) {
            bl_file_cleanup_forget(f->backup);
            free(f->backup);
            f->backup = NULL;
        }
    } else if (!f->existed && lstat(f->path, &st) == 0 && st.st_dev == f->dev && st.st_ino == f->ino) {
        unlink(f->path);
    }
    /* the temporary name is gone: what was the new file is removed above or replaced */
}

static int place_file(held_file *f)
{
    struct stat st;
    if (lstat(f->tmp, &st) == 0)
        f->dev = st.st_dev, f->ino = st.st_ino;
    if (rename(f->tmp, f->path) != 0)
        return errno;
    f->placed = true;
    bl_file_cleanup_forget(f->tmp);
    return 0;
}

/* Everything held let go of: the kept old targets, the names, the signals. */
static void forget_held(void)
{
    for (int i = 0; i < held.count; i++) {
        if (held.file[i].backup) {
            unlink(held.file[i].backup);
            bl_file_cleanup_forget(held.file[i].backup);
        }
        free(held.file[i].tmp), free(held.file[i].path), free(held.file[i].backup);
    }
    for (int i = 0; i < held.carried_count; i++)
        free(held.carried[i]);
    held.carried_count = 0;
    held.count = 0, held.staging[0] = held.target[0] = '\0', held.dir = DIR_NOT_PLACED;
    bl_text_free(&held.announced);
    if (held.placing)
        sigprocmask(SIG_SETMASK, &held.saved, NULL);
    held.placing = false;
}

void bl_file_take_back_all(void)
{
    for (int i = held.count - 1; i >= 0; i--)
        if (!held.file[i].staged)
            unplace_file(&held.file[i]);
    bool swapped = held.dir == DIR_EXCHANGED || held.dir == DIR_ASIDE;
    unplace_directory();
    if (swapped)
        carry_back(held.target); /* the old directory is the target again */
    if (held.staging[0]) {
        remove_run_files(held.staging); /* this run's files: the old directory stays as it was */
        bl_file_cleanup_forget(held.staging);
    }
    held.note[0] = '\0';
    forget_held();
}

bool bl_file_place_all(char *err, size_t errlen)
{
    sigset_t saved;
    bl_file_hold_signals(&saved); /* all of them or none; held until they are settled or taken back */
    held.saved = saved, held.placing = true;
    int why = 0;
    char failed[4600] = "";
    const char *reason = NULL;
    size_t staging_length = strlen(held.staging);
    for (int i = 0; i < held.count; i++) {
        held_file *f = &held.file[i];
        f->staged = staging_length && !strncmp(f->path, held.staging, staging_length) && f->path[staging_length] == '/';
    }
    /* The step directory's own files first, inside the staging directory: nothing of anyone's yet. */
    for (int i = 0; i < held.count && !why; i++)
        if (held.file[i].staged && (why = place_file(&held.file[i])) != 0)
            snprintf(failed, sizeof failed, "%s", held.file[i].path);
    for (int i = 0; i < held.count && !why; i++)
        if (!held.file[i].staged)
            keep_old_target(&held.file[i]);
    if (!why && held.staging[0]) {
        if ((why = place_directory()) != 0)
            snprintf(failed, sizeof failed, "%s", held.target);
        else if (old_directory() && (why = carry_over(old_directory(), failed, sizeof failed)) != 0)
            reason = "was saved into the step directory during the run, and the new directory holds that name";
    }
    /* The files that can be taken back first; one without a kept old target (no hard links there) last. */
    for (int pass = 0; pass < 2 && !why; pass++)
        for (int i = 0; i < held.count && !why; i++) {
            held_file *f = &held.file[i];
            if (f->staged || f->placed || (pass == 0 && f->existed && !f->backup))
                continue;
            if ((why = place_file(f)) != 0)
                snprintf(failed, sizeof failed, "%s", f->path);
        }
    if (!why)
        return true;
    char shown[4600];
    bl_file_escape_name(failed, shown, sizeof shown);
    if (reason)
        snprintf(err, errlen, "%s %s: nothing was replaced", shown, reason);
    else
        snprintf(err, errlen, "%s: cannot write: %s (nothing was replaced)", shown, bl_file_write_failure(why));
    bl_file_take_back_all();
    return false;
}

const char *bl_file_announcements(void) { return held.announced.data ? held.announced.data : ""; }

const char *bl_file_settle_all(void)
{
    const char *old = old_directory();
    if (old)
        remove_old_directory(old);
    else if (held.staging[0] && held.dir == DIR_NOT_PLACED)
        remove_run_files(held.staging);
    if (held.staging[0])
        bl_file_cleanup_forget(held.staging);
    note_carried();
    forget_held();
    return held.note[0] ? held.note : NULL;
}

/* While outputs are held: tmp kept, to be renamed over path at the run's end. 1 held, 0 none are
 * held (rename it now), -1 out of memory. */
int bl_file_hold(const char *tmp, const char *path)
{
    if (!held.on)
        return 0;
    held_file *f = held.count < HELD_MAX ? &held.file[held.count] : NULL;
    if (!f || !(f->tmp = strdup(tmp)) || !(f->path = strdup(path))) {
        if (f)
            free(f->tmp), *f = (held_file){0};
        return -1;
    }
    held.count++;
    return 1;
}
