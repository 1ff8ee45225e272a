#define _DEFAULT_SOURCE /* sigaltstack, SA_ONSTACK, NSIG: beyond POSIX.1-2008 base */
#include "run_limits.h"

#ifndef __EMSCRIPTEN__ /* a page has no rlimits and no signals: the functions below say nothing */
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "files.h"

/* The least address space a run needs, measured with ulimit -v on llvmpipe (Debian 12): the
 * simplest samples (01, 03, 08) start at 256 MiB and crash in Mesa's shader compiler at 224, 99
 * needs about 660. Below this no sample gets past its shaders' compile, where Mesa crashes rather
 * than fail; above it a crash is the fault handler's to report. Targets come on top. */
enum { DRIVER_MIB = 240 };

static bool limited(int resource, rlim_t *value)
{
    struct rlimit r;
    if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY)
        return false;
    *value = r.rlim_cur;
    return true;
}

bool bl_limit_memory(char *text, size_t size)
{
    rlim_t v;
    if (!limited(RLIMIT_AS, &v))
        return false;
    snprintf(text, size, "memory is limited to %llu MiB of address space (ulimit -v)", (unsigned long long)(v >> 20));
    return true;
}

bool bl_limit_file_size(char *text, size_t size)
{
    rlim_t v;
    if (!limited(RLIMIT_FSIZE, &v))
        return false;
    snprintf(text, size, "files are limited to %llu bytes (ulimit -f)", (unsigned long long)v);
    return true;
}

bool bl_limit_errno(int error) { return error == ENOSPC || error == EFBIG || error == ENOMEM || error == EDQUOT; }

bool bl_limits_check(int width, int height, int samples, bool accumulates, char *err, size_t errlen)
{
    rlim_t v;
    if (!limited(RLIMIT_AS, &v))
        return true;
    /* Colour and depth at samples a pixel, the resolved frame, and the float sum and average. */
    double pixels = (double)width * height;
    double targets = pixels * (8.0 * (samples > 1 ? samples : 0) + 8.0 + (accumulates ? 32.0 : 0));
    double need = DRIVER_MIB * 1048576.0 + 2 * targets; /* twice: the read-back's copy beside them */
    if ((double)v >= need)
        return true;
    snprintf(err, errlen,
             "memory is limited to %llu MiB of address space (ulimit -v): the GL driver, its shader compiler "
             "and this run's %.0f MiB of targets need at least %.0f MiB",
             (unsigned long long)(v >> 20), targets / 1048576.0, need / 1048576.0);
    return false;
}

/* The fault's line, made before any fault (a handler may only write), and a stack of its own for
 * the handler, so that a stack overflow is reported too. */
static char fault_line[NSIG][320];
static size_t fault_length[NSIG];

static void on_fault(int sig)
{
    bl_file_cleanup_signal_safe();
    if (sig > 0 && sig < NSIG && fault_length[sig])
        (void)!write(STDERR_FILENO, fault_line[sig], fault_length[sig]);
    signal(sig, SIG_DFL);
    raise(sig);
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
#define SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define SANITIZED 1
#endif
#endif

void bl_limits_on_faults(const char *sample)
{
#ifdef SANITIZED
    (void)sample;
#else
    static const struct {
        int sig;
        const char *name;
    } faults[] = {{SIGSEGV, "SIGSEGV"}, {SIGBUS, "SIGBUS"}, {SIGFPE, "SIGFPE"}, {SIGILL, "SIGILL"}};
    char memory[128];
    bool low = bl_limit_memory(memory, sizeof memory);
    for (size_t i = 0; i < sizeof faults / sizeof faults[0]; i++) {
        int sig = faults[i].sig;
        int n = snprintf(fault_line[sig], sizeof fault_line[sig],
                         "%s: crashed (%s), in the GL driver or in this program%s%s; what it was writing was removed\n",
                         sample, faults[i].name, low ? "; " : "", low ? memory : "");
        fault_length[sig] = n > 0 && (size_t)n < sizeof fault_line[sig] ? (size_t)n : 0;
    }
    static char *stack;
    if (!stack && (stack = malloc(SIGSTKSZ > 65536 ? SIGSTKSZ : 65536))) {
        stack_t ss = {.ss_sp = stack, .ss_size = SIGSTKSZ > 65536 ? SIGSTKSZ : 65536};
        sigaltstack(&ss, NULL);
    }
    struct sigaction sa = {.sa_handler = on_fault, .sa_flags = SA_ONSTACK};
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof faults / sizeof faults[0]; i++)
        sigaction(faults[i].sig, &sa, NULL);
#endif
}
#else
bool bl_limit_memory(char *text, size_t size) { return (void)text, (void)size, false; }
bool bl_limit_file_size(char *text, size_t size) { return (void)text, (void)size, false; }
bool bl_limit_errno(int error) { return (void)error, false; }
bool bl_limits_check(int width, int height, int samples, bool accumulates, char *err, size_t errlen)
{
    return (void)width, (void)height, (void)samples, (void)accumulates, (void)err, (void)errlen, true;
}
void bl_limits_on_faults(const char *sample) { (void)sample; }
#endif
