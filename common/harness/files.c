#define _XOPEN_SOURCE 700 /* realpath */
#define _GNU_SOURCE       /* statx */
#include "files.h"
#include "files_parts.h"
#include "run_limits.h"

#include <sys/ioctl.h>
#ifdef __linux__
#include <linux/fs.h> /* FS_IOC_GETFLAGS: an immutable or append-only target */
#endif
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

void bl_file_directory_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else if (slash == path)
        snprintf(dir, size, "/");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

const char *bl_file_base_of(const char *path)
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
void bl_file_hold_signals(sigset_t *saved)
{
    sigset_t all;
    sigfillset(&all);
    sigprocmask(SIG_BLOCK, &all, saved);
}

void bl_file_cleanup_add(const char *path, bool directory)
{
    char *copy = strdup(path);
    sigset_t saved;
    bl_file_hold_signals(&saved);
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
    bl_file_hold_signals(&saved);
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
    bl_file_hold_signals(&saved);
    remove_made();
    for (int i = 0; i < made.count; i++)
        free(made.path[i]);
    made.count = 0;
    sigprocmask(SIG_SETMASK, &saved, NULL);
}

void bl_file_cleanup_keep_all(void)
{
    sigset_t saved;
    bl_file_hold_signals(&saved);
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
const char *bl_file_write_failure(int error)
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
int bl_file_check_replaceable(const char *path, const struct stat *st, const char *dir, char *err, size_t errlen)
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
    const char *base = bl_file_base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: names a directory, not a file", path);
        return 2;
    }
    bl_file_directory_of(path, dir, sizeof dir);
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
        return bl_file_check_replaceable(path, &st, dir, err, errlen);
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
    bl_file_directory_of(a, da, sizeof da);
    bl_file_directory_of(b, db, sizeof db);
    struct stat qa, qb; /* the directories by what they are (a bind mount is another name for one) */
    if (stat(da, &qa) != 0 || stat(db, &qb) != 0)
        return !strcmp(a, b);
    return qa.st_dev == qb.st_dev && qa.st_ino == qb.st_ino && !strcmp(bl_file_base_of(a), bl_file_base_of(b));
}

bool bl_file_inside(const char *file, const char *dir)
{
    /* What the directories are, not how they are spelt: walk up from the file's directory (links
     * resolved), comparing each level's device and inode with dir's. A bind mount of dir is dir. */
    struct stat d, at;
    char fd[4096], real[PATH_MAX];
    bl_file_directory_of(file, fd, sizeof fd);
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

/* ---- an output written whole, or not at all ---- */

bool bl_file_open(bl_file *o, const char *path, char *err, size_t errlen)
{
    char dir[4096];
    *o = (bl_file){0};
    bl_file_directory_of(path, dir, sizeof dir);
    int n = snprintf(o->tmp, sizeof o->tmp, "%s/.bl-tmp-XXXXXX", dir);
    if (n < 0 || (size_t)n >= sizeof o->tmp || snprintf(o->path, sizeof o->path, "%s", path) >= (int)sizeof o->path) {
        snprintf(err, errlen, "%.200s: the path is too long", path);
        return false;
    }
    sigset_t saved;
    bl_file_hold_signals(&saved); /* made and registered as one step: no signal between them */
    int fd = mkstemp(o->tmp);
    int made_errno = errno;
    if (fd >= 0)
        bl_file_cleanup_add(o->tmp, false);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, bl_file_write_failure(made_errno));
        return false;
    }
    /* mkstemp makes 0600; an output gets what any new file of the user's gets. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    if (!(o->file = fdopen(fd, "wb"))) {
        snprintf(err, errlen, "%s: cannot write: %s", path, bl_file_write_failure(errno));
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
    int held = why ? 0 : bl_file_hold(o->tmp, o->path); /* renamed with the run's other outputs, at its end */
    if (held < 0)
        why = ENOMEM;
    if (held > 0) {
        o->tmp[0] = '\0'; /* still registered for cleanup until it is placed */
        return true;
    }
    if (!why && rename(o->tmp, o->path) != 0)
        why = errno;
    if (why) {
        snprintf(err, errlen, "%s: cannot write: %s", o->path, bl_file_write_failure(why));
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
        snprintf(err, errlen, "%s: cannot write: %s", path, bl_file_write_failure(errno ? errno : EIO));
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
