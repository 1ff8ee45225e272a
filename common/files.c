#include "files.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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

bool bl_check_output_file(const char *path, char *err, size_t errlen)
{
    struct stat st;
    char dir[4096];
    if (!*path) {
        snprintf(err, errlen, "empty output path");
        return false;
    }
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: exists and is not a regular file", path);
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
    return true;
}

bool bl_make_directory(const char *path, char *err, size_t errlen)
{
    char buf[4096];
    if (!*path || strlen(path) >= sizeof buf) {
        snprintf(err, errlen, "bad directory name '%s'", path);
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

bool bl_write_file(const char *path, const char *data, size_t size, char *err, size_t errlen)
{
    char dir[4096], tmp[4400];
    directory_of(path, dir, sizeof dir);
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    snprintf(tmp, sizeof tmp, "%s/.tmp-%ld-%s", dir, (long)getpid(), base);
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        return false;
    }
    bool ok = fwrite(data, 1, size, f) == size;
    ok = (fclose(f) == 0) && ok;
    if (!ok || rename(tmp, path) != 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
        remove(tmp);
        return false;
    }
    return true;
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
