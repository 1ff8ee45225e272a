/* libFuzzer target for the Flybox record parser: whatever the bytes, parsing never reads past
 * them, and a record it accepts is exactly the encoding of what it returned (so nothing corrupted
 * gets through as a value). Built with clang -fsanitize=fuzzer when clang is there; with
 * -DREPLAY it is a program that runs the committed seeds (and every one-byte change of them). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flybox.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* A copy of exactly size bytes, so a read past the end is a heap overflow the sanitizer sees. */
    char *line = malloc(size ? size : 1);
    if (!line)
        return 0;
    memcpy(line, data, size);
    flybox_raw raw;
    if (flybox_parse_record(line, size, &raw)) {
        char again[FLYBOX_RECORD];
        flybox_encode_record(&raw, again);
        if (size != FLYBOX_RECORD || memcmp(again, line, size) != 0)
            __builtin_trap(); /* accepted something that is not the record of its value */
        for (int c = 0; c < FLYBOX_ANALOG; c++)
            if (raw.analog[c] > 4095)
                __builtin_trap();
    }
    free(line);
    return 0;
}

#ifdef REPLAY
#include "replay.h"
int main(int argc, char **argv) { return replay_main(argc, argv, 1); }
#endif
