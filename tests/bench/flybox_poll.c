/* A bench, not a test (timings vary with the machine's load): how much a paced poll of the Flybox
 * over the emulator's pseudo-terminal adds to the record's time on the wire (16 bytes, 8.3 ms at
 * 19200 baud). scripts/report.sh runs it.
 *   bench_flybox_poll [POLLS]   (default 30) */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "flybox.h"
#include "flybox_emulator.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 30;
    char path[128], err[256];
    flybox_emulator *e = flybox_emulator_start(NULL, path, sizeof path, err, sizeof err);
    flybox box;
    if (n < 1 || !e || !flybox_open(&box, path, 19200, err, sizeof err)) {
        fprintf(stderr, "bench_flybox_poll: %s\n", n < 1 ? "usage: bench_flybox_poll [POLLS]" : err);
        flybox_emulator_stop(e);
        return 1;
    }
    flybox_emulator_pace(e, true);
    flybox_raw raw;
    int good = 0;
    double t0 = now();
    for (int i = 0; i < n; i++)
        good += flybox_read(&box, &raw, err, sizeof err) == 1;
    double per = (now() - t0) / n * 1000, wire = 1000.0 * FLYBOX_RECORD * 10 / 19200;
    printf("flybox paced poll: %.3f ms a record (%d of %d good), the wire %.3f ms: %.3f ms more (%.3fx)\n", per, good,
           n, wire, per - wire, per / wire);
    flybox_close(&box);
    flybox_emulator_stop(e);
    return 0;
}
