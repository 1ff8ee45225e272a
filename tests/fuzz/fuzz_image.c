/* libFuzzer target for the image comparison path (--compare, and --slices' reading): the input, after
 * its first byte, is written to a file whose name ends in the extension that byte picks, then read
 * with bl_image_read and compared with bl_image_compare as a sample's --compare does. Whatever the
 * bytes and the name, reading either fails with a one-line reason and no pixels, or gives a sane image
 * (1 to 4 channels, every value finite, no side over BL_IMAGE_SIDE_MAX); comparing it gives metrics in
 * their ranges, zero error against itself, and a refusal against an image of another size.
 * With -DREPLAY it is a program that runs the committed seeds, and every truncation of them. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char dir[64];

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_image: %s\n", what);
        abort();
    }
}

static void check_reason(const char *err)
{
    check(memchr(err, '\0', 512) && err[0], "a failure without a reason");
    check(!strchr(err, '\n'), "a reason of more than one line");
}

static void check_metrics(const bl_metrics *m)
{
    check(m->rmse >= 0 && m->rmse <= 1, "rmse out of [0, 1]");
    check(m->max_abs >= 0 && m->max_abs <= 1, "max_abs out of [0, 1]");
    check(m->pct_over_1lsb >= 0 && m->pct_over_1lsb <= 100, "pct_over_1lsb out of [0, 100]");
    check(m->psnr >= 0 && (isfinite(m->psnr) || m->rmse == 0), "psnr negative, or infinite with an error");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const names[] = {"in.png", "in.exr", "in.tif", "in.jpg", "in.gif", "in.bmp",
                                        "in.ppm", "in.pfm", "in.hdr", "in.tga", "in",     "in.txt"};
    if (size < 1 || size > (1 << 20))
        return 0;
    if (!dir[0]) {
        snprintf(dir, sizeof dir, "/tmp/bl-fuzz-image-XXXXXX");
        check(mkdtemp(dir) != NULL, "cannot make a temporary directory");
    }
    char path[128];
    snprintf(path, sizeof path, "%s/%s", dir, names[data[0] % (sizeof names / sizeof names[0])]);
    FILE *f = fopen(path, "wb");
    check(f && fwrite(data + 1, 1, size - 1, f) == size - 1 && fclose(f) == 0, "cannot write the input file");

    bl_image ref;
    char err[512] = "";
    if (!bl_image_read(path, &ref, err, sizeof err)) {
        check_reason(err);
        check(ref.pixels == NULL, "a failed read left pixels");
    } else {
        check(ref.width >= 1 && ref.height >= 1 && ref.width <= BL_IMAGE_SIDE_MAX && ref.height <= BL_IMAGE_SIDE_MAX,
              "an image of an impossible size");
        check(ref.channels >= 1 && ref.channels <= 4, "an impossible channel count");
        size_t n = (size_t)ref.width * ref.height * ref.channels;
        for (size_t i = 0; i < n; i++)
            check(isfinite(ref.pixels[i]), "a value that is not finite");

        bl_image frame; /* what a sample renders: RGBA, here a ramp with values past both ends */
        check(bl_image_alloc(&frame, ref.width, ref.height, 4), "out of memory");
        for (size_t i = 0; i < (size_t)ref.width * ref.height * 4; i++)
            frame.pixels[i] = (float)(i % 7) * 0.25f - 0.25f;
        bl_metrics m;
        if (!bl_image_compare(&frame, &ref, &m, err, sizeof err))
            fprintf(stderr, "fuzz_image: %s\n", err);
        check(bl_image_compare(&frame, &ref, &m, err, sizeof err), "comparing two images of one size failed");
        check_metrics(&m);
        check(bl_image_compare(&ref, &ref, &m, err, sizeof err), "comparing an image with itself failed");
        check_metrics(&m);
        check(m.rmse == 0 && m.max_abs == 0 && m.pct_over_1lsb == 0, "an image differs from itself");
        bl_image other;
        check(bl_image_alloc(&other, ref.width + 1, ref.height, 4), "out of memory");
        err[0] = '\0';
        check(!bl_image_compare(&other, &ref, &m, err, sizeof err), "images of two sizes compared");
        check_reason(err);
        bl_image_free(&other);
        bl_image_free(&frame);
        bl_image_free(&ref);
    }
    unlink(path);
    return 0;
}

#ifdef REPLAY
#include "replay.h"
int main(int argc, char **argv)
{
    int status = replay_main(argc, argv, 0);
    rmdir(dir);
    return status;
}
#endif
