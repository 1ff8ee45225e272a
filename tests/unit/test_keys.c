/* The window's pass keys (bl_pass_key): every pass of every method is reached with ] and [, which
 * go through "all" at either end; 1-9 and 0 work as before, a digit past the last pass does nothing. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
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
    /* + and - on a FLOAT option: round steps (1, 2 or 5 times a power of ten) onto round values, within
     * the range, and back again. */
    float v = 0.4f;
    bl_option bump = BL_FLOAT("--bump-scale", "K", "", &v, 0, 8);
    CHECK(bl_option_step_size(&bump) > 0.0199 && bl_option_step_size(&bump) < 0.0201, "0.4 in [0, 8]: step %g",
          bl_option_step_size(&bump));
    for (int k = 0; k < 5; k++)
        bl_option_step(&bump, 1);
    CHECK(fabsf(v - 0.5f) < 1e-6f, "0.4 plus five steps: %.7g (0.5)", v);
    for (int k = 0; k < 5; k++) { /* down, by 0.05 while the value is at least 0.5, then by 0.02 */
        float was = v;
        bl_option_step(&bump, -1);
        CHECK(v < was && fabsf(100 * v - roundf(100 * v)) < 1e-4f, "down from %.7g: %.7g, a round value", was, v);
    }
    float ms = 16.7f;
    bl_option target = BL_FLOAT("--target-ms", "T", "", &ms, 0.01, 10000);
    bl_option_step(&target, 1); /* the range's thousandth (10) rounded down to 5: 21.7 onto the grid */
    CHECK(ms == 20.0f, "16.7 in [0.01, 10000] plus one step (5): %.7g", ms);
    float zero = 0, top = 8;
    bl_option at_zero = BL_FLOAT("--k", "K", "", &zero, 0, 8), at_top = BL_FLOAT("--k", "K", "", &top, 0, 8);
    bl_option_step(&at_zero, 1);
    CHECK(zero > 0 && zero <= 0.01f, "0 moves by at least a thousandth of the range: %g", zero);
    bl_option_step(&at_top, 1);
    CHECK(top == 8, "the top stays at the top: %g", top);
    printf("%d passed, %d failed\n", checked - failed, failed);
    return failed != 0;
}
