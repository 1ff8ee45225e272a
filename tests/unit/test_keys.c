/* The window's pass keys (bl_pass_key): every pass of every method is reached with ] and [, which
 * go through "all" at either end; 1-9 and 0 work as before, a digit past the last pass does nothing. */
#include <stdio.h>

#include "run.h"

static int failed, checked;
#define CHECK(cond, ...)                                                                                               \
    do {                                                                                                               \
        checked++;                                                                                                     \
        if (!(cond)) {                                                                                                 \
            failed++;                                                                                                  \
            printf("FAIL: " __VA_ARGS__);                                                                              \
            printf("\n");                                                                                              \
        }                                                                                                              \
    } while (0)

int main(void)
{
    for (int n = 1; n <= BL_MAX_PASSES; n++) {
        /* ] from "all" visits 0, 1, ..., n - 1 and comes back to all; [ the same backwards. */
        int stop = -1;
        for (int k = 0; k < n; k++) {
            stop = bl_pass_key(stop, n, ']');
            CHECK(stop == k, "n %d: ] number %d gave %d", n, k + 1, stop);
        }
        CHECK(bl_pass_key(stop, n, ']') == -1, "n %d: ] after the last pass is all", n);
        stop = -1;
        for (int k = n - 1; k >= 0; k--) {
            stop = bl_pass_key(stop, n, '[');
            CHECK(stop == k, "n %d: [ towards %d gave %d", n, k, stop);
        }
        CHECK(bl_pass_key(stop, n, '[') == -1, "n %d: [ before the first pass is all", n);
        for (int d = 1; d <= 9; d++)
            CHECK(bl_pass_key(2, n, '0' + d) == (d <= n ? d - 1 : 2), "n %d: key %d", n, d);
        CHECK(bl_pass_key(3, n, '0') == -1, "n %d: 0 is all", n);
        CHECK(bl_pass_key(1, n, 'Q') == 1, "n %d: another key changes nothing", n);
    }
    printf("%d passed, %d failed\n", checked - failed, failed);
    return failed != 0;
}
