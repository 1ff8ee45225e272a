/* Sanitizer builds only: proves that LeakSanitizer, with tests/lsan.supp and the drivers kept loaded
 * (common/sanitizer_keep_modules.c), still reports a leak of the project's own. It opens and closes
 * each headless backend, so both drivers are loaded and torn down as in a sample, then drops one
 * allocation. The test passes when the report names leak_on_purpose and nothing unnamed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "backend.h"

static void *volatile kept; /* volatile: the compiler may not drop the allocation */

__attribute__((noinline)) static void leak_on_purpose(void)
{
    kept = malloc(4242);
    if (kept)
        memset(kept, 1, 4242);
    kept = NULL; /* the only pointer to it is gone */
}

int main(void)
{
    const bl_backend *backends[] = {&bl_backend_osmesa, &bl_backend_egl};
    for (size_t i = 0; i < sizeof backends / sizeof backends[0]; i++) {
        char err[256];
        if (!backends[i]->open(32, 32, "leak test", err, sizeof err)) {
            fprintf(stderr, "%s: %s\n", backends[i]->name, err);
            return 1;
        }
        backends[i]->close();
    }
    leak_on_purpose();
    return 0;
}
