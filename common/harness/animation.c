/* The animation module: --out x.gif and --out x.webp. A module loaded with dlopen by image.c the
 * first time an animation is written, so that no sample pays at start for ImageMagick's libraries.
 *
 * GIF holds 256 colours a frame. Each frame gets its own palette from ImageMagick's quantiser (an
 * adaptive octree), with Floyd-Steinberg dithering at half strength: full strength trades the
 * palette's bands on smooth gradients (the ceiling's lobe) for noise that puts 1.5 % of pixels more
 * than 0.1 off; half strength hides the bands and keeps the error under 1 % (issue 19's figures).
 * giflib writes the stream, frame by frame, so memory stays one frame whatever the length.
 *
 * WebP: libwebp's WebPAnimEncoder, lossy at quality 90 with the sharp RGB to YUV conversion: a
 * third of the GIF's size at the same PSNR (34 dB at 480x270; its error is the chroma at half
 * resolution, not noise). The encoder keeps each frame's compressed form (about 20 KiB) until the
 * end, where it writes the file. */
#include "animation.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gif_lib.h>
#include <webp/encode.h>
#include <webp/mux.h>

/* MagickCore 6 (Debian 12) and 7 (Debian 13) differ here alone: the header's folder, the dither
 * switch (7 has only the method), the exception argument of QuantizeImage, and how a pixel's
 * palette index is read (6: an index queue beside the pixels; 7: a channel of the pixel). CMake
 * passes pkg-config's major version. */
#if BL_MAGICKCORE_MAJOR >= 7
#include <MagickCore/MagickCore.h>
#define QUANTIZE(info, image, exception) QuantizeImage(info, image, exception)
#define QUANTIZE_EXCEPTION(image, exception) (exception)
#define SET_DITHER(info) ((info)->dither_method = FloydSteinbergDitherMethod)
typedef const Quantum *row_pixels;
#define ROW_INDEX(image, row, x) ((size_t)GetPixelIndex(image, (row) + (size_t)(x)*GetPixelChannels(image)))
#define READ_ROW(image, y, width, exception) GetVirtualPixels(image, 0, y, width, 1, exception)
#else
#include <magick/MagickCore.h>
#define QUANTIZE(info, image, exception) ((void)(exception), QuantizeImage(info, image))
#define QUANTIZE_EXCEPTION(image, exception) (&(image)->exception) /* 6 reports into the image */
#define SET_DITHER(info) ((info)->dither = MagickTrue, (info)->dither_method = FloydSteinbergDitherMethod)
typedef const IndexPacket *row_pixels;
#define ROW_INDEX(image, row, x) ((size_t)(row)[x])
#define READ_ROW(image, y, width, exception)                                                                           \
    (GetVirtualPixels(image, 0, y, width, 1, exception) ? GetVirtualIndexQueue(image) : NULL)
#endif

struct bl_anim {
    char name[512];
    int fd, error; /* error: the first failed write's errno */
    bl_anim_format format;
    int width, height, fps, frames;
    unsigned char *rgb; /* one frame, 8 bits */
    GifFileType *gif;
    GifByteType *row;
    WebPAnimEncoder *webp;
    WebPConfig webp_config;
};

static void say(char *err, size_t errlen, const bl_anim *a, const char *why)
{
    snprintf(err, errlen, "%s: cannot write: %s", a->name, why);
}

static bool write_all(bl_anim *a, const void *bytes, size_t n)
{
    const unsigned char *p = bytes;
    while (n > 0 && !a->error) {
        ssize_t k = write(a->fd, p, n);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            a->error = k < 0 ? errno : EIO;
        else
            p += k, n -= (size_t)k;
    }
    return !a->error;
}

/* giflib's output: a short count tells it the write failed, which it reports as its own error. */
static int gif_output(GifFileType *gif, const GifByteType *bytes, int n)
{
    bl_anim *a = gif->UserData;
    return n >= 0 && write_all(a, bytes, (size_t)n) ? n : 0;
}

static const char *gif_why(const bl_anim *a, int code) { return a->error ? strerror(a->error) : GifErrorString(code); }

/* ImageMagick's dithering allocates and clears a 128 MiB colour cache for every frame it quantises;
 * fresh pages each time made that 0.3 s a frame. Its aligned allocations come here, and the one
 * large block is kept between frames (it costs a clear, not 32768 page faults), freed at the end. */
enum { KEPT_BLOCK_MIN = 32 << 20 };
static struct {
    void *block, *lent;
    size_t size;
} kept;

static void *magick_acquire_aligned(const size_t size, const size_t alignment)
{
    if (size >= KEPT_BLOCK_MIN && kept.block && !kept.lent && size <= kept.size)
        return kept.lent = kept.block;
    void *p = NULL;
    if (posix_memalign(&p, alignment > sizeof(void *) ? alignment : sizeof(void *), size ? size : 1))
        return NULL;
    if (size >= KEPT_BLOCK_MIN && !kept.block)
        kept.block = kept.lent = p, kept.size = size;
    return p;
}

static void magick_relinquish_aligned(void *p)
{
    if (p && p == kept.block)
        kept.lent = NULL; /* kept for the next frame */
    else
        free(p);
}

static void release_kept_block(void)
{
    if (kept.block && !kept.lent) {
        free(kept.block);
        kept.block = NULL, kept.size = 0;
    }
}

/* The frame's RGB in 8 bits, rounded (the alpha left out: neither format's frames are composited). */
static void to_rgb8(bl_anim *a, const bl_image *frame)
{
    size_t n = (size_t)a->width * (size_t)a->height;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            float v = frame->pixels[i * (size_t)frame->channels + (size_t)(frame->channels >= 3 ? k : 0)];
            v = v > 0 ? (v < 1 ? v : 1) : 0; /* NaN: 0 */
            a->rgb[3 * i + (size_t)k] = (unsigned char)lrintf(v * 255.0f);
        }
}

static bool gif_begin(bl_anim *a, char *err, size_t errlen)
{
    int code = 0;
    if (!(a->gif = EGifOpen(a, gif_output, &code))) {
        say(err, errlen, a, GifErrorString(code));
        return false;
    }
    EGifSetGifVersion(a->gif, true); /* 89a: the frame delays and the loop */
    static const unsigned char loop_forever[3] = {1, 0, 0};
    if (EGifPutScreenDesc(a->gif, a->width, a->height, 8, 0, NULL) == GIF_ERROR ||
        EGifPutExtensionLeader(a->gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(a->gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(a->gif, 3, loop_forever) == GIF_ERROR || EGifPutExtensionTrailer(a->gif) == GIF_ERROR) {
        say(err, errlen, a, gif_why(a, a->gif->Error));
        return false;
    }
    return true;
}

/* One frame: its palette from ImageMagick, its pixels through giflib, row by row. */
static bool gif_add(bl_anim *a, char *err, size_t errlen)
{
    ExceptionInfo *exception = AcquireExceptionInfo();
    Image *image = ConstituteImage((size_t)a->width, (size_t)a->height, "RGB", CharPixel, a->rgb, exception);
    bool ok = image != NULL;
    if (ok) {
        QuantizeInfo quantize;
        GetQuantizeInfo(&quantize);
        quantize.number_colors = 256;
        SET_DITHER(&quantize);
        (void)SetImageArtifact(image, "dither:diffusion-amount", "50%");
        ok = QUANTIZE(&quantize, image, exception) == MagickTrue && image->storage_class == PseudoClass &&
             image->colors >= 1 && image->colors <= 256;
    }
    if (!ok) { /* ImageMagick's own words: "cache resources exhausted", say */
        const ExceptionInfo *said =
            image && QUANTIZE_EXCEPTION(image, exception)->reason ? QUANTIZE_EXCEPTION(image, exception) : exception;
        char why[400];
        snprintf(why, sizeof why, "the colour quantiser failed: %s%s%s",
                 said->reason ? said->reason : "no reason given", said->description ? ": " : "",
                 said->description ? said->description : "");
        say(err, errlen, a, why);
        if (image)
            DestroyImage(image);
        DestroyExceptionInfo(exception);
        return false;
    }
    GifColorType colours[256] = {{0}};
    for (size_t i = 0; i < image->colors; i++)
        colours[i] = (GifColorType){ScaleQuantumToChar(ClampToQuantum(image->colormap[i].red)),
                                    ScaleQuantumToChar(ClampToQuantum(image->colormap[i].green)),
                                    ScaleQuantumToChar(ClampToQuantum(image->colormap[i].blue))};
    ColorMapObject *map = GifMakeMapObject(256, colours);
    /* The delays are hundredths of a second: frame k ends at round(100 (k + 1) / fps), so 30 fps is
     * 3, 4, 3, ... and the animation keeps its length. */
    int delay = (int)lround(100.0 * (a->frames + 1) / a->fps) - (int)lround(100.0 * a->frames / a->fps);
    GraphicsControlBlock control = {.DisposalMode = DISPOSE_DO_NOT,
                                    .UserInputFlag = false,
                                    .DelayTime = delay,
                                    .TransparentColor = NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    size_t extension_size = EGifGCBToExtension(&control, extension);
    ok = map && EGifPutExtension(a->gif, GRAPHICS_EXT_FUNC_CODE, (int)extension_size, extension) != GIF_ERROR &&
         EGifPutImageDesc(a->gif, 0, 0, a->width, a->height, false, map) != GIF_ERROR;
    for (int y = 0; ok && y < a->height; y++) {
        row_pixels row = READ_ROW(image, y, (size_t)a->width, exception);
        if (!row) {
            ok = false;
            break;
        }
        for (int x = 0; x < a->width; x++)
            a->row[x] = (GifByteType)ROW_INDEX(image, row, x);
        ok = EGifPutLine(a->gif, a->row, a->width) != GIF_ERROR;
    }
    if (!ok)
        say(err, errlen, a, map ? gif_why(a, a->gif->Error) : "out of memory");
    GifFreeMapObject(map);
    DestroyImage(image);
    DestroyExceptionInfo(exception);
    return ok;
}

static bool webp_begin(bl_anim *a, char *err, size_t errlen)
{
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options) || !WebPConfigInit(&a->webp_config)) {
        say(err, errlen, a, "libwebp's version does not match its headers");
        return false;
    }
    options.anim_params.loop_count = 0; /* forever */
    a->webp_config.quality = 90;
    a->webp_config.use_sharp_yuv = 1; /* chroma at half resolution: the sharp conversion keeps the logo's stripes */
    if (!(a->webp = WebPAnimEncoderNew(a->width, a->height, &options))) {
        say(err, errlen, a, "out of memory");
        return false;
    }
    return true;
}

static int webp_timestamp_ms(const bl_anim *a, int frame) { return (int)lround(1000.0 * frame / a->fps); }

static bool webp_add(bl_anim *a, char *err, size_t errlen)
{
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) {
        say(err, errlen, a, "libwebp's version does not match its headers");
        return false;
    }
    picture.width = a->width, picture.height = a->height, picture.use_argb = 1;
    bool ok = WebPPictureImportRGB(&picture, a->rgb, 3 * a->width) &&
              WebPAnimEncoderAdd(a->webp, &picture, webp_timestamp_ms(a, a->frames), &a->webp_config);
    if (!ok)
        say(err, errlen, a, WebPAnimEncoderGetError(a->webp)[0] ? WebPAnimEncoderGetError(a->webp) : "out of memory");
    WebPPictureFree(&picture);
    return ok;
}

/* The frames an animation shows over time, at its fps: libwebp's encoder merges a frame identical
 * to the one before into it, its duration added (which loses nothing), so frames are counted by
 * their time, not as images. -1 where the data does not parse. */
static int webp_frames_shown(const bl_anim *a, const WebPData *data)
{
    WebPMux *mux = WebPMuxCreate(data, 0);
    int images = 0, total_ms = 0;
    if (!mux || WebPMuxNumChunks(mux, WEBP_CHUNK_ANMF, &images) != WEBP_MUX_OK) {
        WebPMuxDelete(mux);
        return -1;
    }
    if (images == 0) { /* one frame is assembled as a still image: it shows that frame */
        WebPMuxFrameInfo still;
        bool one = WebPMuxGetFrame(mux, 1, &still) == WEBP_MUX_OK;
        if (one)
            WebPDataClear(&still.bitstream);
        WebPMuxDelete(mux);
        return one ? 1 : -1;
    }
    for (int k = 1; k <= images; k++) {
        WebPMuxFrameInfo frame;
        if (WebPMuxGetFrame(mux, (uint32_t)k, &frame) == WEBP_MUX_OK) {
            total_ms += frame.duration;
            WebPDataClear(&frame.bitstream);
        }
    }
    WebPMuxDelete(mux);
    return (int)lround(total_ms * a->fps / 1000.0);
}

static bool webp_end(bl_anim *a, char *err, size_t errlen)
{
    WebPData data;
    WebPDataInit(&data);
    bool ok = WebPAnimEncoderAdd(a->webp, NULL, webp_timestamp_ms(a, a->frames), NULL) &&
              WebPAnimEncoderAssemble(a->webp, &data);
    int shown = ok ? webp_frames_shown(a, &data) : 0;
    if (!ok)
        say(err, errlen, a, WebPAnimEncoderGetError(a->webp));
    else if (shown != a->frames) { /* a frame lost: said, and the run fails */
        char why[128];
        snprintf(why, sizeof why, "%d frames were rendered, the animation shows %d", a->frames, shown);
        say(err, errlen, a, why), ok = false;
    } else if (!write_all(a, data.bytes, data.size))
        say(err, errlen, a, strerror(a->error)), ok = false;
    WebPDataClear(&data);
    return ok;
}

static void free_anim(bl_anim *a)
{
    if (a->webp)
        WebPAnimEncoderDelete(a->webp);
    free(a->rgb);
    free(a->row);
    free(a);
}

/* ImageMagick's start, once. Its pixel cache stays in memory: with no disk and no mapped files
 * allowed, a frame too large for its memory limit fails at once, saying so ("cache resources
 * exhausted"), where it would otherwise crawl through temporary files in /tmp (a 6000x6000 frame
 * took over 400 s, and an interrupted run left 350 MB of magick-* files behind). */
static void start_magick(void)
{
    static bool started;
    if (started)
        return;
    SetMagickAlignedMemoryMethods(magick_acquire_aligned, magick_relinquish_aligned);
    MagickCoreGenesis(NULL, MagickFalse);
    SetMagickResourceLimit(DiskResource, 0);
    SetMagickResourceLimit(MapResource, 0);
    started = true;
}

/* The largest GIF frame, in pixels, that ImageMagick's memory limit (its policy: 256 MiB on Debian)
 * quantises in memory: the frame's pixel cache, its palette indexes and the dither's copy, some 20
 * bytes a pixel (measured: 4096x4096, 16 bytes a pixel of the limit, fails; 3600x3600 passes). */
double bl_anim_gif_pixel_limit(void)
{
    start_magick();
    return (double)GetMagickResourceLimit(MemoryResource) / 20.0;
}

bl_anim *bl_anim_begin(const char *name, int fd, bl_anim_format format, int width, int height, int fps, char *err,
                       size_t errlen)
{
    bl_anim *a = calloc(1, sizeof *a);
    if (a) {
        a->rgb = malloc((size_t)width * (size_t)height * 3);
        a->row = malloc((size_t)width);
    }
    if (!a || !a->rgb || !a->row || width <= 0 || height <= 0 || fps <= 0) {
        snprintf(err, errlen, "%s: out of memory for the animation", name);
        if (a)
            free_anim(a);
        return NULL;
    }
    snprintf(a->name, sizeof a->name, "%s", name);
    a->fd = fd, a->format = format, a->width = width, a->height = height, a->fps = fps;
    if (format == BL_ANIM_GIF)
        start_magick();
    if (!(format == BL_ANIM_GIF ? gif_begin(a, err, errlen) : webp_begin(a, err, errlen))) {
        bl_anim_end(a, false, NULL, 0);
        return NULL;
    }
    return a;
}

bool bl_anim_add(bl_anim *a, const bl_image *frame, char *err, size_t errlen)
{
    if (frame->width != a->width || frame->height != a->height) {
        snprintf(err, errlen, "%s: a frame of %dx%d in an animation of %dx%d", a->name, frame->width, frame->height,
                 a->width, a->height);
        return false;
    }
    to_rgb8(a, frame);
    bool ok = a->format == BL_ANIM_GIF ? gif_add(a, err, errlen) : webp_add(a, err, errlen);
    a->frames += ok;
    return ok;
}

/* giflib's reader over the written file, from its start (pread: the writer's offset is left alone). */
typedef struct gif_source {
    int fd;
    off_t at;
} gif_source;

static int read_written(GifFileType *gif, GifByteType *into, int n)
{
    gif_source *s = gif->UserData;
    ssize_t k = pread(s->fd, into, (size_t)n, s->at);
    if (k <= 0)
        return 0;
    s->at += k;
    return (int)k;
}

/* The frames the written GIF holds, each one image with its own delay; -1 where it does not read. */
static int gif_frames_held(const bl_anim *a)
{
    gif_source source = {a->fd, 0};
    int code = 0;
    GifFileType *gif = DGifOpen(&source, read_written, &code);
    if (!gif)
        return -1;
    int held = DGifSlurp(gif) == GIF_OK ? gif->ImageCount : -1;
    DGifCloseFile(gif, &code);
    return held;
}

/* keep false: abandoned (image.c removes the file); the encoder is freed either way. */
bool bl_anim_end(bl_anim *a, bool keep, char *err, size_t errlen)
{
    if (!a)
        return false;
    char ignored[64];
    if (!err)
        err = ignored, errlen = sizeof ignored;
    bool ok = keep;
    if (a->format == BL_ANIM_WEBP && a->webp && keep)
        ok = webp_end(a, err, errlen);
    if (a->gif) {
        int code = 0;
        if (!keep)
            a->error = a->error ? a->error : ECANCELED; /* nothing more goes out: the trailer is not wanted */
        if (EGifCloseFile(a->gif, &code) == GIF_ERROR && keep) {
            say(err, errlen, a, gif_why(a, code));
            ok = false;
        }
        int held = ok && keep ? gif_frames_held(a) : a->frames;
        if (held != a->frames) { /* read back: every frame rendered is in the file, or the run fails */
            char why[128];
            snprintf(why, sizeof why, "%d frames were rendered, the file holds %d", a->frames, held);
            say(err, errlen, a, why);
            ok = false;
        }
    }
    free_anim(a);
    release_kept_block();
    return ok;
}
