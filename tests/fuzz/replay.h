/* The replay driver of the fuzz targets, for builds without libFuzzer: each seed file whole, and
 * (with every_byte) each byte of it through all 256 values, then every truncation of it. */
#ifndef REPLAY_H
#define REPLAY_H

#include <stdint.h>
#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_main(int argc, char **argv, int every_byte)
{
    long runs = 0;
    for (int i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        if (!f) {
            fprintf(stderr, "%s: cannot open\n", argv[i]);
            return 1;
        }
        uint8_t buf[4096];
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, n), runs++;
        for (size_t at = 0; every_byte && at < n; at++)
            for (int v = 0; v < 256; v++) {
                uint8_t keep = buf[at];
                buf[at] = (uint8_t)v;
                LLVMFuzzerTestOneInput(buf, n), runs++;
                buf[at] = keep;
            }
        for (size_t cut = 0; cut < n; cut++)
            LLVMFuzzerTestOneInput(buf, cut), runs++;
    }
    printf("%ld inputs, no failure\n", runs);
    return 0;
}

#endif
