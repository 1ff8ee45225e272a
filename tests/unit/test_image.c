/* Reading images (common/image.c and the OpenImageIO shim): the file's signature, not its name,
 * picks the decoder; other formats, a header too large, and values that are not finite are refused
 * with one line; alpha comes back unassociated; a JPEG reads. The files are the image fuzz target's
 * seeds (tests/fuzz/image_seeds), whose first byte is the fuzzer's and is dropped here. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "image.h"

static const char *seeds;
static char dir[64] = "/tmp/bl-test-image-XXXXXX";

/* Writes seed `name` less its first byte as `as`, and reads it; err holds the reason on failure. */
static bool read_seed(const char *name, const char *as, bl_image *img, char *err, size_t errlen)
{
    char from[1024], to[128];
    snprintf(from, sizeof from, "%s/%s", seeds, name);
    snprintf(to, sizeof to, "%s/%s", dir, as);
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    if (!in || !out) {
        fprintf(stderr, "cannot copy %s to %s\n", from, to);
        exit(1);
    }
    unsigned char buf[4096];
    size_t n = fread(buf, 1, sizeof buf, in);
    fwrite(buf + 1, 1, n - 1, out);
    fclose(in), fclose(out);
    bool ok = bl_image_read(to, img, err, errlen);
    unlink(to);
    return ok;
}

int main(int argc, char **argv)
{
    if (argc != 2 || !mkdtemp(dir)) {
        fprintf(stderr, "usage: test_image SEEDS_DIR\n");
        return 2;
    }
    seeds = argv[1];
    bl_image img;
    char err[512];

    /* EXR bytes under a .png name: read as the EXR they are, values above 1 kept (the ramp's bottom
     * row is 2, 1, 0.5; half floats hold those exactly). */
    CHECK(read_seed("exr_named_png", "ramp.png", &img, err, sizeof err));
    CHECK(img.width == 4 && img.height == 4 && img.channels == 3);
    if (img.pixels)
        CHECK(bl_image_at(&img, 0, 3)[0] > 1.0f);
    bl_image_free(&img);

    /* A PNG with no extension at all, and its alpha unassociated: the checker's second colour is
     * stored as (51, 255, 255) at alpha 128, and must not come back multiplied by the alpha. */
    CHECK(read_seed("no_extension", "rgba", &img, err, sizeof err));
    CHECK(img.channels == 4);
    if (img.pixels) {
        float *p = bl_image_at(&img, 2, 0);
        CHECK_NEAR(p[3], 128 / 255.0, 1e-6);
        CHECK_NEAR(p[0], 51 / 255.0, 1e-6);
        CHECK_NEAR(p[2], 1.0, 1e-6);
    }
    bl_image_free(&img);

    CHECK(read_seed("checker.jpg", "checker.jpeg", &img, err, sizeof err));
    CHECK(img.width == 8 && img.height == 8 && img.channels == 3);
    bl_image_free(&img);

    /* Refusals: one line, naming the file, no pixels left behind. */
    const struct {
        const char *seed, *as, *why;
    } refused[] = {
        {"text_named_png", "text.png", "not a PNG, EXR or JPEG image"},
        {"grey.tif", "grey.tif", "not a PNG, EXR or JPEG image"},
        {"checker.gif", "checker.gif", "not a PNG, EXR or JPEG image"},
        {"huge_header.png", "huge.png", "unsupported image size 100000x100000"},
        {"with_inf.exr", "inf.exr", "NaN or infinite"},
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        err[0] = '\0';
        bool ok = read_seed(refused[i].seed, refused[i].as, &img, err, sizeof err);
        CHECK(!ok && img.pixels == NULL);
        CHECK(strstr(err, refused[i].why) && strstr(err, refused[i].as) && !strchr(err, '\n'));
        if (!strstr(err, refused[i].why))
            fprintf(stderr, "  %s: got '%s'\n", refused[i].seed, err);
    }
    rmdir(dir);
    return check_report();
}
