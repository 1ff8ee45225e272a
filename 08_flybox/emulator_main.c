/* 08_flybox_emulator: the Flybox's box on a pseudo-terminal, for any program that speaks to one.
 *
 *   08_flybox_emulator [--script FILE] [--pace] [--fault NAME] [--every N]
 *
 * Prints the device's path, then answers until SIGINT or SIGTERM. --fault injects
 * that fault (noise, drop, truncate, header, delay, silence) into one record in every N (10). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flybox_emulator.h"

static volatile sig_atomic_t stop;
static void on_signal(int sig) { (void)sig, stop = 1; }

int main(int argc, char **argv)
{
    const char *script = NULL;
    int fault = FLYBOX_FAULT_NONE, every = 10;
    bool pace = false;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("usage: 08_flybox_emulator [--script FILE] [--pace] [--fault NAME] [--every N]\n\n"
                   "The Flybox's box (an LV824-G, firmware 3.10) on a pseudo-terminal: prints the device's path,\n"
                   "then answers T, s, r/R, o and O until SIGINT or SIGTERM.\n\n"
                   "  --script FILE  raw records to send in turn, a line each: x y twist lever1 lever2 buttons\n"
                   "                 (0..4095, buttons in hex); without it, a slow scripted motion\n"
                   "  --pace         send at the wire's speed (19200 baud: 8.3 ms a record)\n"
                   "  --fault NAME   one record in every N (--every, default 10) with a fault:\n"
                   "                 noise     garbage and a newline before the record\n"
                   "                 drop      a byte left out\n"
                   "                 truncate  no final newline\n"
                   "                 header    a wrong first character\n"
                   "                 delay     the record 500 ms late\n"
                   "                 silence   no answer at all\n");
            return 0;
        }
        if (!strcmp(argv[i], "--script") && i + 1 < argc)
            script = argv[++i];
        else if (!strcmp(argv[i], "--pace"))
            pace = true;
        else if (!strcmp(argv[i], "--every") && i + 1 < argc && (every = atoi(argv[++i])) > 0)
            ;
        else if (!strcmp(argv[i], "--fault") && i + 1 < argc) {
            for (fault = 0; flybox_fault_names[fault] && strcmp(flybox_fault_names[fault], argv[i + 1]); fault++)
                ;
            if (!flybox_fault_names[fault]) {
                fprintf(
                    stderr,
                    "08_flybox_emulator: --fault: expected none, noise, drop, truncate, header, delay or silence\n");
                return 2;
            }
            i++;
        } else {
            fprintf(stderr, "usage: 08_flybox_emulator [--script FILE] [--pace] [--fault NAME] [--every N]\n");
            return 2;
        }
    }
    char path[128], err[256];
    flybox_emulator *e = flybox_emulator_start(script, path, sizeof path, err, sizeof err);
    if (!e) {
        fprintf(stderr, "08_flybox_emulator: %s\n", err);
        return 1;
    }
    flybox_emulator_pace(e, pace);
    printf("%s\n", path);
    fflush(stdout);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    unsigned long next = (unsigned long)every;
    while (!stop) {
        nanosleep(&(struct timespec){0, 20000000}, NULL);
        if (fault && flybox_emulator_records(e) >= next) {
            flybox_emulator_fault(e, (flybox_fault)fault, 1);
            next += (unsigned long)every;
        }
    }
    flybox_emulator_stop(e);
    return 0;
}
