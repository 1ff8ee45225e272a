#define _XOPEN_SOURCE 700 /* realpath */
#define _GNU_SOURCE       /* syscall: renameat2's exchange; statx */
#include "files.h"
#include "run_limits.h"

#include <dirent.h>
#include <sys/ioctl.h>
#ifdef __linux__
#include <linux/fs.h>
#endif
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/syscall.h>
#endif

static void directory_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

static const char *base_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* ---- cleanup: what a failed run takes back ---- */

enum { CLEANUP_MAX = 256 };
static struct {
    char *path[CLEANUP_MAX];
    bool directory[CLEANUP_MAX];
    volatile sig_atomic_t count;
} made;

/* Entries change with the signals held back, so a handler never sees half an entry. */
static void hold_signals(sigset_t *saved)
{
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_BLOCK, &all, saved);
}

void bl_file_cleanup_add(const char *path, bool directory)
{
    char *copy = strdup(path);
    sigset_t saved;
    hold_signals(&saved);
    if (copy && made.count < CLEANUP_MAX) {
        made.path[made.count] = copy, made.directory[made.count] = directory;
        made.count++;
        copy = NULL;
    }
    sigprocmask(SIG_SETMASK, &saved, NULL);
    free(copy);
}

void bl_file_cleanup_forget(const char *path)
{
    sigset_t saved;
    hold_signals(&saved);
    char *gone = NULL;
    for (int i = made.count - 1; i >= 0; i--)
        if (!strcmp(made.path[i], path)) {
            gone = made.path[i];
            for (int k = i; k + 1 < made.count; k++)
                made.path[k] = made.path[k + 1], made.directory[k] = made.directory[k + 1];
            made.count--;
            break;
        }
    sigprocmask(SIG_SETMASK, &saved, NULL);
    free(gone);
}

/* Only unlink and rmdir: safe in a signal handler. A directory that is not empty (files of another
 * run in it) stays. */
static void remove_made(void)
{
    for (int i = made.count - 1; i >= 0; i--)
        made.directory[i] ? rmdir(made.path[i]) : unlink(made.path[i]);
}

void bl_file_cleanup_signal_safe(void) { remove_made(); }

void bl_file_cleanup_run(void)
{
    sigset_t saved;
    hold_signals(&saved);
    remove_made();
    for (int i = 0; i < made.count; i++)
        free(made.path[i]);
    made.count = 0;
    sigprocmask(SIG_SETMASK, &saved, NULL);
}

void bl_file_cleanup_keep_all(void)
{
    sigset_t saved;
    hold_signals(&saved);
    for (int i = 0; i < made.count; i++)
        free(made.path[i]);
    made.count = 0;
    sigprocmask(SIG_SETMASK, &saved, NULL);
}

static void on_signal(int sig)
{
    remove_made();
    signal(sig, SIG_DFL);
    raise(sig); /* the status a shell expects of a process ended by sig */
}

/* Every signal whose default ends the process, but the faults a sanitizer reports itself (SIGSEGV,
 * SIGBUS, SIGFPE, SIGILL): a closed pipe (SIGPIPE: `| head`), a timer, a user's signal, a CPU
 * limit, an abort (a library's failed assertion) all take back what the run made first. */
static const int ending_signals[] = {SIGHUP,  SIGINT,  SIGQUIT,   SIGTERM, SIGPIPE, SIGALRM,
                                     SIGUSR1, SIGUSR2, SIGVTALRM, SIGPROF, SIGXCPU, SIGABRT};

void bl_file_cleanup_on_signals(void)
{
    struct sigaction sa = {.sa_handler = on_signal};
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof ending_signals / sizeof ending_signals[0]; i++)
        sigaction(ending_signals[i], &sa, NULL);
    /* A file-size limit (ulimit -f) is a failed write like a full disk: EFBIG, reported by the
     * writer with the file's name, rather than a silent end. */
    signal(SIGXFSZ, SIG_IGN);
}

/* Why a write failed, in words: strerror's, and the limit where it is the machine's (ulimit -f). The
 * text lives until the next call (one error at a time is said). */
static const char *write_failure(int error)
{
    static char text[200];
    size_t size = sizeof text;
    char limit[96];
    if (error == EFBIG && bl_limit_file_size(limit, sizeof limit))
        snprintf(text, size, "%s (%s)", strerror(error), limit);
    else
        snprintf(text, size, "%s", strerror(error));
    return text;
}

/* ---- paths ---- */

size_t bl_file_escape_name(const char *in, char *out, size_t size)
{
    bool plain = true;
    for (const char *p = in; *p && plain; p++)
        plain = (unsigned char)*p >= 0x20 && *p != 0x7f;
    if (plain)
        return (size_t)snprintf(out, size, "%s", in);
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)in; *p; p++) {
        char piece[8];
        if (*p == '\n')
            snprintf(piece, sizeof piece, "\\n");
        else if (*p == '\t')
            snprintf(piece, sizeof piece, "\\t");
        else if (*p == '\r')
            snprintf(piece, sizeof piece, "\\r");
        else if (*p == '\\')
            snprintf(piece, sizeof piece, "\\\\");
        else if (*p < 0x20 || *p == 0x7f)
            snprintf(piece, sizeof piece, "\\x%02x", *p);
        else
            piece[0] = (char)*p, piece[1] = '\0';
        size_t k = strlen(piece);
        if (size && n + k < size)
            memcpy(out + n, piece, k + 1);
        else if (size)
            out[n < size ? n : size - 1] = '\0';
        n += k;
    }
    if (size && n < size)
        out[n] = '\0';
    return n;
}

/* statx's word on a mount's root (Linux 5.8, glibc 2.28); elsewhere a device that differs from the
 * parent's, which misses a bind mount of the same file system. */
static bool is_mount_point(const char *path, const struct stat *st, const char *parent)
{
    (void)path;
#if defined(STATX_ATTR_MOUNT_ROOT)
    struct statx sx;
    if (statx(AT_FDCWD, path, AT_SYMLINK_NOFOLLOW, STATX_BASIC_STATS, &sx) == 0 &&
        (sx.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT))
        return (sx.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
#endif
    struct stat up;
    return stat(parent, &up) == 0 && up.st_dev != st->st_dev;
}

/* Whether the file or directory at path (which exists, st its lstat) can be replaced by a rename
 * from its directory dir: 0, or 1 with the reason in err. A rename over another user's file in a
 * sticky directory (/tmp) fails with EPERM, an immutable or append-only file too, and a mount
 * point with EBUSY: each is found here, before anything is rendered, not at the run's end. */
static int check_replaceable(const char *path, const struct stat *st, const char *dir, char *err, size_t errlen)
{
    struct stat d;
    if (stat(dir, &d) == 0 && (d.st_mode & S_ISVTX) && geteuid() != 0 && st->st_uid != geteuid() &&
        d.st_uid != geteuid()) {
        snprintf(err, errlen,
                 "%s belongs to another user, and its directory %s is sticky (as /tmp is): it cannot be "
                 "replaced, so name another path",
                 path, dir);
        return 1;
    }
    if (is_mount_point(path, st, dir)) {
        snprintf(err, errlen, "%s is a mount point, which cannot be replaced: name a path inside it", path);
        return 1;
    }
#ifdef FS_IOC_GETFLAGS
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC | (S_ISDIR(st->st_mode) ? O_DIRECTORY : 0));
    int flags = 0;
    if (fd >= 0) {
        bool known = ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
        close(fd);
        if (known && (flags & (FS_IMMUTABLE_FL | FS_APPEND_FL))) {
            snprintf(err, errlen, "%s is %s (chattr), so it cannot be replaced", path,
                     flags & FS_IMMUTABLE_FL ? "immutable" : "append-only");
            return 1;
        }
    }
#endif
    return 0;
}

int bl_file_check_output(const char *path, char *err, size_t errlen)
{
    struct stat st;
    char dir[4096];
    if (!*path) {
        snprintf(err, errlen, "empty output path");
        return 2;
    }
    if (strlen(path) >= sizeof dir) {
        snprintf(err, errlen, "%.200s...: the path is too long", path);
        return 2;
    }
    bool exists = lstat(path, &st) == 0;
    if (exists && S_ISLNK(st.st_mode) && stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: exists and is not a regular file", path);
        return 2;
    }
    if (exists && !S_ISLNK(st.st_mode) && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: exists and is not a regular file", path);
        return 2;
    }
    const char *base = base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: names a directory, not a file", path);
        return 2;
    }
    directory_of(path, dir, sizeof dir);
    struct stat ds;
    if (stat(dir, &ds) != 0 || !S_ISDIR(ds.st_mode)) {
        snprintf(err, errlen, "%s: directory %s does not exist", path, dir);
        return 2;
    }
    if (access(dir, W_OK) != 0) {
        snprintf(err, errlen, "%s: directory %s is not writable", path, dir);
        return 2;
    }
    long name_max = pathconf(dir, _PC_NAME_MAX);
    if (name_max > 0 && (long)strlen(base) > name_max) {
        snprintf(err, errlen, "%.200s...: the file name is longer than the %ld characters this file system allows",
                 path, name_max);
        return 2;
    }
    if (exists && lstat(path, &st) == 0)
        return check_replaceable(path, &st, dir, err, errlen);
    return 0;
}

bool bl_file_same(const char *a, const char *b)
{
    struct stat sa, sb;
    bool ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea && eb)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (ea != eb)
        return false;
    char da[4096], db[4096];
    directory_of(a, da, sizeof da);
    directory_of(b, db, sizeof db);
    struct stat qa, qb; /* the directories by what they are (a bind mount is another name for one) */
    if (stat(da, &qa) != 0 || stat(db, &qb) != 0)
        return !strcmp(a, b);
    return qa.st_dev == qb.st_dev && qa.st_ino == qb.st_ino && !strcmp(base_of(a), base_of(b));
}

bool bl_file_inside(const char *file, const char *dir)
{
    /* What the directories are, not how they are spelt: walk up from the file's directory (links
     * resolved), comparing each level's device and inode with dir's. A bind mount of dir is dir. */
    struct stat d, at;
    char fd[4096], real[PATH_MAX];
    directory_of(file, fd, sizeof fd);
    if (stat(dir, &d) != 0 || !realpath(fd, real))
        return false; /* no such directory yet: nothing can lie inside it */
    for (;;) {
        if (stat(real, &at) == 0 && at.st_dev == d.st_dev && at.st_ino == d.st_ino)
            return true;
        char *slash = strrchr(real, '/');
        if (!slash || !strcmp(real, "/"))
            return false;
        slash == real ? (void)(real[1] = '\0') : (void)(*slash = '\0');
    }
}

bool bl_file_make_directory(const char *path, char *err, size_t errlen)
{
    char buf[4096];
    if (!*path || strlen(path) >= sizeof buf) {
        snprintf(err, errlen, "bad directory name '%.200s'", path);
        return false;
    }
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1;; p++) {
        bool end = *p == '\0';
        if (*p == '/' || end) {
            *p = '\0';
            struct stat st;
            if (stat(buf, &st) != 0) {
                if (mkdir(buf, 0777) != 0) {
                    snprintf(err, errlen, "%s: cannot create directory: %s", buf, strerror(errno));
                    return false;
                }
                bl_file_cleanup_add(buf, true); /* this run made it: a failed run takes it back */
            } else if (!S_ISDIR(st.st_mode)) {
                snprintf(err, errlen, "%s: exists and is not a directory", buf);
                return false;
            }
            if (end)
                break;
            *p = '/';
        }
    }
    if (access(path, W_OK) != 0) {
        snprintf(err, errlen, "%s: directory is not writable", path);
        return false;
    }
    return true;
}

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
    const char *base = base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: name the step directory itself, not . or ..", path);
        return 2;
    }
    directory_of(path, parent, sizeof parent);
    /* The name must fit where it goes: the nearest directory that exists says how long one may be. */
    char nearest[4096];
    snprintf(nearest, sizeof nearest, "%s", parent);
    while (stat(nearest, &st) != 0 && strcmp(nearest, ".") && strcmp(nearest, "/")) {
        char up[4096];
        directory_of(nearest, up, sizeof up);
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
            status = check_replaceable(path, &st, parent, err, errlen);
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
    hold_signals(&saved); /* made and registered as one step */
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
    directory_of(f->path, dir, sizeof dir);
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
    hold_signals(&saved); /* all of them or none; held until they are settled or taken back */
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
        snprintf(err, errlen, "%s: cannot write: %s (nothing was replaced)", shown, write_failure(why));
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

bool bl_file_open(bl_file *o, const char *path, char *err, size_t errlen)
{
    char dir[4096];
    *o = (bl_file){0};
    directory_of(path, dir, sizeof dir);
    int n = snprintf(o->tmp, sizeof o->tmp, "%s/.bl-tmp-XXXXXX", dir);
    if (n < 0 || (size_t)n >= sizeof o->tmp || snprintf(o->path, sizeof o->path, "%s", path) >= (int)sizeof o->path) {
        snprintf(err, errlen, "%.200s: the path is too long", path);
        return false;
    }
    sigset_t saved;
    hold_signals(&saved); /* made and registered as one step: no signal between them */
    int fd = mkstemp(o->tmp);
    int made_errno = errno;
    if (fd >= 0)
        bl_file_cleanup_add(o->tmp, false);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, write_failure(made_errno));
        return false;
    }
    /* mkstemp makes 0600; an output gets what any new file of the user's gets. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    if (!(o->file = fdopen(fd, "wb"))) {
        snprintf(err, errlen, "%s: cannot write: %s", path, write_failure(errno));
        close(fd);
        bl_file_abandon(o);
        return false;
    }
    return true;
}

void bl_file_abandon(bl_file *o)
{
    if (o->file)
        fclose(o->file);
    o->file = NULL;
    if (o->tmp[0]) {
        unlink(o->tmp);
        bl_file_cleanup_forget(o->tmp);
    }
    o->tmp[0] = '\0';
}

bool bl_file_commit(bl_file *o, char *err, size_t errlen)
{
    int why = 0;
    if (fflush(o->file) != 0 || ferror(o->file))
        why = errno ? errno : EIO;
    if (fclose(o->file) != 0 && !why)
        why = errno ? errno : EIO;
    o->file = NULL;
    if (!why && held.on) { /* renamed with the run's other outputs, at its end */
        held_file *f = held.count < HELD_MAX ? &held.file[held.count] : NULL;
        if (!f || !(f->tmp = strdup(o->tmp)) || !(f->path = strdup(o->path))) {
            if (f)
                free(f->tmp), *f = (held_file){0};
            why = ENOMEM;
        } else {
            held.count++;
            o->tmp[0] = '\0'; /* still registered for cleanup until it is placed */
            return true;
        }
    }
    if (!why && rename(o->tmp, o->path) != 0)
        why = errno;
    if (why) {
        snprintf(err, errlen, "%s: cannot write: %s", o->path, write_failure(why));
        bl_file_abandon(o);
        return false;
    }
    bl_file_cleanup_forget(o->tmp);
    o->tmp[0] = '\0';
    return true;
}

bool bl_file_write(const char *path, const char *data, size_t size, char *err, size_t errlen)
{
    bl_file o;
    if (!bl_file_open(&o, path, err, errlen))
        return false;
    errno = 0;
    if (size && fwrite(data, 1, size, o.file) != size) {
        snprintf(err, errlen, "%s: cannot write: %s", path, write_failure(errno ? errno : EIO));
        bl_file_abandon(&o);
        return false;
    }
    /* The file holds what was written, every byte, before the run says it wrote it. */
    struct stat st;
    if (fflush(o.file) == 0 && fstat(fileno(o.file), &st) == 0 && (uint64_t)st.st_size != (uint64_t)size) {
        snprintf(err, errlen, "%s: cannot write: the file holds %lld of the %zu bytes written", path,
                 (long long)st.st_size, size);
        bl_file_abandon(&o);
        return false;
    }
    return bl_file_commit(&o, err, errlen);
}
