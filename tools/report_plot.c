/* The suite report's speed-against-error plot, drawn by the project's own code (the HUD's
 * stb_easy_font rasteriser, PNG through common/image): points "sample method ms psnr" on stdin,
 * one colour per sample, log frame time across, PSNR up.
 *
 *   report_plot OUT.png < points.txt */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hud.h"
#include "image.h"

enum { W = 960, H = 540, L = 70, R = 210, T = 30, B = 50, MAX = 128 };

static bl_image img;

static void put(int x, int y, const float c[3])
{
    if (x >= 0 && y >= 0 && x < W && y < H)
        memcpy(bl_image_at(&img, x, y), (float[]){c[0], c[1], c[2], 1}, 4 * sizeof(float));
}

static void box(int x0, int y0, int x1, int y1, const float c[3])
{
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++)
            put(x, y, c);
}

static void text(int x, int y, const float c[3], const char *s)
{
    bl_hud_rasterize(img.pixels, W, H, x, y, 1, (float[]){c[0], c[1], c[2], 1}, s);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: report_plot OUT.png < points\n");
        return 2;
    }
    char sample[MAX][64], method[MAX][64];
    double ms[MAX], psnr[MAX];
    int n = 0;
    while (n < MAX && scanf("%63s %63s %lf %lf", sample[n], method[n], &ms[n], &psnr[n]) == 4)
        n++;
    if (n == 0 || !bl_image_alloc(&img, W, H, 4)) {
        fprintf(stderr, "report_plot: no points\n");
        return 1;
    }
    const float white[3] = {1, 1, 1}, black[3] = {0, 0, 0}, grid[3] = {0.88f, 0.88f, 0.88f};
    const float colours[8][3] = {{0.12f, 0.30f, 0.55f}, {0.75f, 0.22f, 0.17f}, {0.13f, 0.55f, 0.13f}, {0.58f, 0.40f, 0.07f},
                                 {0.45f, 0.20f, 0.60f}, {0.10f, 0.55f, 0.60f}, {0.60f, 0.55f, 0.05f}, {0.35f, 0.35f, 0.35f}};
    box(0, 0, W - 1, H - 1, white);
    double lo = 1e9, hi = 0;
    for (int i = 0; i < n; i++)
        lo = fmin(lo, ms[i]), hi = fmax(hi, ms[i]);
    lo = log10(lo * 0.8), hi = log10(hi * 1.25);
    const double plo = 10, phi = 70;
#define X(v) (L + (int)((W - R - L) * (log10(v) - lo) / (hi - lo)))
#define Y(p) (H - B - (int)((H - B - T) * (fmin(fmax(p, plo), phi) - plo) / (phi - plo)))
    const double ticks[] = {1, 2, 5, 10, 20, 50, 100, 200};
    char label[96];
    for (int i = 0; i < 8; i++) {
        int x = X(ticks[i]);
        if (x < L || x > W - R)
            continue;
        box(x, T, x, H - B, grid);
        snprintf(label, sizeof label, "%g", ticks[i]);
        text(x - 4, H - B + 8, black, label);
    }
    for (int p = (int)plo; p <= (int)phi; p += 10) {
        box(L, Y(p), W - R, Y(p), grid);
        snprintf(label, sizeof label, "%d", p);
        text(L - 24, Y(p) - 4, black, label);
    }
    box(L, T, W - R, T, black), box(L, H - B, W - R, H - B, black);
    box(L, T, L, H - B, black), box(W - R, T, W - R, H - B, black);
    text(L + 180, H - 20, black, "median frame ms (log scale), 1280x720");
    text(8, 10, black, "PSNR dB against each sample's reference (identical: off the top)");
    int samples = 0;
    char names[16][64];
    for (int i = 0; i < n; i++) {
        int k = 0;
        while (k < samples && strcmp(names[k], sample[i]))
            k++;
        if (k == samples && samples < 16)
            strcpy(names[samples++], sample[i]);
        const float *c = colours[k % 8];
        int x = X(ms[i]), y = Y(psnr[i]);
        box(x - 3, y - 3, x + 3, y + 3, c);
        text(x + 6, y - 3, c, method[i]);
    }
    for (int k = 0; k < samples; k++) {
        box(W - R + 14, T + 8 + 16 * k, W - R + 24, T + 18 + 16 * k, colours[k % 8]);
        text(W - R + 30, T + 9 + 16 * k, black, names[k]);
    }
    char err[256];
    if (!bl_image_write(argv[1], &img, err, sizeof err)) {
        fprintf(stderr, "report_plot: %s\n", err);
        return 1;
    }
    printf("%s\n", argv[1]);
    return 0;
}
