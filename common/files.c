#define _XOPEN_SOURCE 700 /* realpath */
#define _DEFAULT_SOURCE   /* syscall: renameat2's exchange */
#include "files.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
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

void bl_cleanup_add(const char *path, bool directory)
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

void bl_cleanup_forget(const char *path)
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

void bl_cleanup_run(void)
{
    sigset_t saved;
    hold_signals(&saved);
    remove_made();
    for (int i = 0; i < made.count; i++)
        free(made.path[i]);
    made.count = 0;
    sigprocmask(SIG_SETMASK, &saved, NULL);
}

void bl_cleanup_keep_all(void)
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

void bl_cleanup_on_signals(void)
{
    struct sigaction sa = {.sa_handler = on_signal};
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
}

/* ---- paths ---- */

bool bl_check_output_file(const char *path, char *err, size_t errlen)
{
    struct stat st;
    char dir[4096];
    if (!*path) {
        snprintf(err, errlen, "empty output path");
        return false;
    }
    if (strlen(path) >= sizeof dir) {
        snprintf(err, errlen, "%.200s...: the path is too long", path);
        return false;
    }
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: exists and is not a regular file", path);
        return false;
    }
    const char *base = base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: names a directory, not a file", path);
        return false;
    }
    directory_of(path, dir, sizeof dir);
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: directory %s does not exist", path, dir);
        return false;
    }
    if (access(dir, W_OK) != 0) {
        snprintf(err, errlen, "%s: directory %s is not writable", path, dir);
        return false;
    }
    long name_max = pathconf(dir, _PC_NAME_MAX);
    if (name_max > 0 && (long)strlen(base) > name_max) {
        snprintf(err, errlen, "%.200s...: the file name is longer than the %ld characters this file system allows",
                 path, name_max);
        return false;
    }
    return true;
}

bool bl_same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    bool ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea && eb)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (ea != eb)
        return false;
    char da[4096], db[4096], ra[4096], rb[4096];
    directory_of(a, da, sizeof da);
    directory_of(b, db, sizeof db);
    if (!realpath(da, ra) || !realpath(db, rb))
        return !strcmp(a, b);
    return !strcmp(ra, rb) && !strcmp(base_of(a), base_of(b));
}

/* path resolved: realpath where it exists, else its directory's realpath and its name. */
static bool resolve(const char *path, char *out, size_t size)
{
    char dir[4096], real[4096];
    if (realpath(path, real))
        return snprintf(out, size, "%s", real) < (int)size;
    directory_of(path, dir, sizeof dir);
    if (!realpath(dir, real))
        return false;
    return snprintf(out, size, "%s/%s", strcmp(real, "/") ? real : "", base_of(path)) < (int)size;
}

bool bl_path_inside(const char *file, const char *dir)
{
    char f[4096], d[4096], fd[4096];
    directory_of(file, fd, sizeof fd);
    if (!resolve(fd, f, sizeof f) || !resolve(dir, d, sizeof d))
        return false;
    size_t n = strlen(d);
    return !strncmp(f, d, n) && (f[n] == '\0' || f[n] == '/');
}

bool bl_make_directory(const char *path, char *err, size_t errlen)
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
                bl_cleanup_add(buf, true); /* this run made it: a failed run takes it back */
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

/* ---- outputs ---- */

/* Outputs held back (bl_outputs_hold): each committed file's temporary name and target, and the
 * staged directories, put in place together by bl_outputs_publish. */
enum { HELD_MAX = 512 };
static struct {
    bool on;
    int count;
    char *tmp[HELD_MAX], *path[HELD_MAX];
    char staging[4096], target[4096]; /* one staged directory: --step's */
} held;

void bl_outputs_hold(bool on) { held.on = on; }

/* A step run's own names: NN_NAME_{total,term,mask}.{png,exr}, steps.json, contact.png, pixel.json. */
static bool step_file_name(const char *name)
{
    size_t n = strlen(name);
    if (!strcmp(name, "steps.json") || !strcmp(name, "contact.png") || !strcmp(name, "pixel.json"))
        return true;
    return n > 8 && name[0] >= '0' && name[0] <= '9' && name[1] >= '0' && name[1] <= '9' && name[2] == '_' &&
           (!strcmp(name + n - 4, ".png") || !strcmp(name + n - 4, ".exr"));
}

const char *bl_stage_directory(const char *given, char *err, size_t errlen)
{
    char parent[4096], path[4096];
    struct stat st;
    if (!*given || strlen(given) >= sizeof parent - 32) {
        snprintf(err, errlen, "bad directory name '%.200s'", given);
        return NULL;
    }
    snprintf(path, sizeof path, "%s", given);
    for (size_t n = strlen(path); n > 1 && path[n - 1] == '/'; n--) /* "steps/" is steps */
        path[n - 1] = '\0';
    const char *base = base_of(path);
    if (!*base || !strcmp(base, ".") || !strcmp(base, "..")) {
        snprintf(err, errlen, "%s: name the step directory itself, not . or ..", path);
        return NULL;
    }
    if (lstat(path, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            snprintf(err, errlen, "%s: exists and is not a directory", path);
            return NULL;
        }
        DIR *d = opendir(path);
        if (!d) {
            snprintf(err, errlen, "%s: cannot read the directory: %s", path, strerror(errno));
            return NULL;
        }
        const struct dirent *e;
        char foreign[256] = "";
        while ((e = readdir(d)) && !foreign[0])
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && !step_file_name(e->d_name))
                snprintf(foreign, sizeof foreign, "%s", e->d_name);
        closedir(d);
        if (foreign[0]) { /* the directory is replaced whole: nothing of anyone else's may be in it */
            snprintf(err, errlen,
                     "%s: holds '%s', which no step run writes: --step replaces its directory whole, "
                     "so name an empty or a step directory",
                     path, foreign);
            return NULL;
        }
    }
    directory_of(path, parent, sizeof parent);
    if (!bl_make_directory(parent, err, errlen))
        return NULL;
    char staging[sizeof held.staging];
    int n = snprintf(staging, sizeof staging, "%s/.bl-step-XXXXXX", parent);
    if (n < 0 || (size_t)n >= sizeof staging) {
        snprintf(err, errlen, "%.200s: the path is too long", path);
        return NULL;
    }
    sigset_t saved;
    hold_signals(&saved); /* made and registered as one step */
    bool made_it = mkdtemp(staging) != NULL;
    int made_errno = errno;
    if (made_it)
        bl_cleanup_add(staging, true);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (!made_it) {
        snprintf(err, errlen, "%s: cannot create directory: %s", path, strerror(made_errno));
        return NULL;
    }
    mode_t mask = umask(0);
    umask(mask);
    chmod(staging, 0777 & ~mask);
    memcpy(held.staging, staging, sizeof staging);
    snprintf(held.target, sizeof held.target, "%s", path);
    return held.staging;
}

/* Empties and removes dir (the old step directory, swapped out): its files are a step run's. */
static void remove_old_directory(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        const struct dirent *e;
        char path[4600];
        while ((e = readdir(d)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
                snprintf(path, sizeof path, "%s/%s", dir, e->d_name) < (int)sizeof path)
                unlink(path);
        closedir(d);
    }
    rmdir(dir);
}

/* The staged directory into the target's place: swapped with an existing one in one step (Linux's
 * renameat2 exchange), so that no moment and no signal leaves the target missing or mixed. */
static int put_directory_in_place(const char *staging, const char *target)
{
    if (rename(staging, target) == 0)
        return 0; /* no target yet, or an empty one */
    if (errno != ENOTEMPTY && errno != EEXIST)
        return errno;
#if defined(__linux__) && defined(SYS_renameat2)
    if (syscall(SYS_renameat2, AT_FDCWD, staging, AT_FDCWD, target, 2 /* RENAME_EXCHANGE */) == 0) {
        remove_old_directory(staging); /* the old one, now under the staging name */
        return 0;
    }
    if (errno != EINVAL && errno != ENOSYS)
        return errno;
#endif
    /* No exchange on this file system: the old one aside, the new one in, the old one removed. */
    char aside[4200];
    snprintf(aside, sizeof aside, "%s.old", staging);
    if (rename(target, aside) != 0)
        return errno;
    if (rename(staging, target) != 0) {
        int why = errno;
        rename(aside, target);
        return why;
    }
    remove_old_directory(aside);
    return 0;
}

bool bl_outputs_publish(char *err, size_t errlen)
{
    sigset_t saved;
    hold_signals(&saved); /* all of them or, failing, none of what is left */
    int why = 0;
    const char *failed = NULL;
    for (int i = 0; i < held.count; i++) {
        if (!why && rename(held.tmp[i], held.path[i]) != 0)
            why = errno, failed = held.path[i];
        if (!why)
            bl_cleanup_forget(held.tmp[i]); /* in place; the cleanup still takes back what was not */
    }
    if (!why && held.staging[0]) { /* the step directory, whole, after its files are in it */
        if ((why = put_directory_in_place(held.staging, held.target)) != 0) {
            failed = held.target;
            remove_old_directory(held.staging); /* this run's files: the old directory stays as it was */
        }
        bl_cleanup_forget(held.staging);
    } else if (why && held.staging[0]) {
        remove_old_directory(held.staging);
        bl_cleanup_forget(held.staging);
    }
    for (int i = 0; i < held.count; i++)
        free(held.tmp[i]), free(held.path[i]);
    held.count = 0, held.staging[0] = held.target[0] = '\0';
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (why)
        snprintf(err, errlen, "%s: cannot write: %s", failed, strerror(why));
    return !why;
}

bool bl_output_open(bl_output *o, const char *path, char *err, size_t errlen)
{
    char dir[4096];
    *o = (bl_output){0};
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
        bl_cleanup_add(o->tmp, false);
    sigprocmask(SIG_SETMASK, &saved, NULL);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(made_errno));
        return false;
    }
    /* mkstemp makes 0600; an output gets what any new file of the user's gets. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    if (!(o->file = fdopen(fd, "wb"))) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        close(fd);
        bl_output_abandon(o);
        return false;
    }
    return true;
}

void bl_output_abandon(bl_output *o)
{
    if (o->file)
        fclose(o->file);
    o->file = NULL;
    if (o->tmp[0]) {
        unlink(o->tmp);
        bl_cleanup_forget(o->tmp);
    }
    o->tmp[0] = '\0';
}

bool bl_output_commit(bl_output *o, char *err, size_t errlen)
{
    int why = 0;
    if (fflush(o->file) != 0 || ferror(o->file))
        why = errno ? errno : EIO;
    if (fclose(o->file) != 0 && !why)
        why = errno ? errno : EIO;
    o->file = NULL;
    if (!why && held.on) { /* renamed with the run's other outputs, at its end */
        if (held.count == HELD_MAX || !(held.tmp[held.count] = strdup(o->tmp)) ||
            !(held.path[held.count] = strdup(o->path))) {
            free(held.tmp[held.count]);
            held.tmp[held.count] = NULL;
            why = ENOMEM;
        } else {
            held.count++;
            o->tmp[0] = '\0'; /* still registered for cleanup until it is published */
            return true;
        }
    }
    if (!why && rename(o->tmp, o->path) != 0)
        why = errno;
    if (why) {
        snprintf(err, errlen, "%s: cannot write: %s", o->path, strerror(why));
        bl_output_abandon(o);
        return false;
    }
    bl_cleanup_forget(o->tmp);
    o->tmp[0] = '\0';
    return true;
}

bool bl_write_file(const char *path, const char *data, size_t size, char *err, size_t errlen)
{
    bl_output o;
    if (!bl_output_open(&o, path, err, errlen))
        return false;
    errno = 0;
    if (size && fwrite(data, 1, size, o.file) != size) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno ? errno : EIO));
        bl_output_abandon(&o);
        return false;
    }
    return bl_output_commit(&o, err, errlen);
}

#include <stdarg.h>

void bl_text_printf(bl_text *t, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    int n = vsnprintf(NULL, 0, format, args);
    va_end(args);
    if (n < 0)
        return;
    if (t->length + (size_t)n + 1 > t->capacity) {
        size_t cap = (t->capacity ? t->capacity * 2 : 1024) + (size_t)n;
        char *d = realloc(t->data, cap);
        if (!d)
            return;
        t->data = d, t->capacity = cap;
    }
    va_start(args, format);
    vsnprintf(t->data + t->length, t->capacity - t->length, format, args);
    va_end(args);
    t->length += (size_t)n;
}

void bl_text_free(bl_text *t)
{
    free(t->data);
    *t = (bl_text){0};
}

bool bl_install_path(const char *relative, char *out, size_t size)
{
#ifdef __EMSCRIPTEN__
    int at = snprintf(out, size, "/%s", relative); /* the page's files, preloaded at the same paths */
    return at > 0 && (size_t)at < size;
#endif
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return false;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (slash)
        *slash = '\0';
    int len = snprintf(out, size, "%s/../%s", exe, relative);
    return len > 0 && (size_t)len < size;
}

bool bl_module_load(bl_module *m, bool (*look_up)(void *lib), char *err, size_t errlen)
{
#ifdef __EMSCRIPTEN__
    (void)look_up; /* a page loads no modules: PNG alone, through stb */
    snprintf(err, errlen, "a web page has no %s module: PNG only here (the native build reads and writes the rest)",
             m->what);
    return false;
#endif
    if (!m->tried) {
        m->tried = true;
        char path[PATH_MAX + 64] = "", prefix[PATH_MAX + 64] = "", real[PATH_MAX];
        const char *env = m->env ? getenv(m->env) : NULL;
        bool ours = true;
        if (env && *env) {
            /* The override (the image fuzzer's instrumented build of the module) must be a file of
             * this build, links resolved: a constructor runs at dlopen, before anything of the module
             * could be checked. */
            snprintf(path, sizeof path, "%s", env);
            ours = bl_install_path("", prefix, sizeof prefix) && realpath(path, real) && bl_path_inside(real, prefix);
        } else if (!bl_install_path(m->file, path, sizeof path)) {
            path[0] = '\0';
        }
        m->lib = path[0] && ours ? dlopen(path, RTLD_NOW | RTLD_LOCAL) : NULL;
        if (!ours) {
            snprintf(m->error, sizeof m->error, "%s=%.300s: not a file of this build (%.200s): not loaded", m->env,
                     path, prefix);
        } else if (!m->lib) {
            const char *why = dlerror();
            snprintf(m->error, sizeof m->error, "cannot load the %s module %.300s: %.200s", m->what, path,
                     why ? why : "?");
        } else if (!look_up(m->lib)) {
            snprintf(m->error, sizeof m->error, "%.400s: not the %s module", path, m->what);
            m->lib = NULL;
        }
    }
    if (!m->lib)
        snprintf(err, errlen, "%s", m->error);
    return m->lib != NULL;
}
