// The OpenImageIO shim: the project's only C++ translation unit. It is built as a module that
// image.c loads with dlopen on first use: Debian's OpenImageIO pulls in some 260 shared libraries,
// whose loading alone (about 0.35 s here) would otherwise be paid by every process at start.
#include "image.h"
#include "image_oiio.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace OIIO;

static void set_error(char *err, size_t errlen, const std::string &msg)
{
    if (err && errlen) {
        std::string line = msg;
        for (char &c : line)
            if (c == '\n' || c == '\r')
                c = ' '; // one line, always
        while (!line.empty() && line.back() == ' ')
            line.pop_back();
        std::snprintf(err, errlen, "%s", line.c_str());
    }
}

// Points stderr at /dev/null for its lifetime (or until restore): the one-line error rule.
struct quiet_stderr {
    int saved = -1;
    quiet_stderr()
    {
        std::fflush(stderr);
        saved = dup(2);
        int null = open("/dev/null", O_WRONLY);
        if (saved >= 0 && null >= 0)
            dup2(null, 2);
        if (null >= 0)
            close(null);
    }
    void restore()
    {
        if (saved >= 0) {
            std::fflush(stderr);
            dup2(saved, 2);
            close(saved);
            saved = -1;
        }
    }
    ~quiet_stderr() { restore(); }
};

static bool alloc_image(bl_image *img, int width, int height, int channels)
{
    img->width = width, img->height = height, img->channels = channels;
    img->pixels = (float *)std::calloc((size_t)width * (size_t)height * (size_t)channels, sizeof(float));
    return img->pixels != nullptr;
}

static void free_image(bl_image *img)
{
    std::free(img->pixels);
    *img = bl_image{};
}

// format: the decoder image.c chose from the file's signature, after checking its header there.
extern "C" bool bl_oiio_read(const char *path, const char *format, bl_image *img, char *err, size_t errlen)
{
    *img = bl_image{};
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    quiet_stderr quiet; // libpng and others print on stderr themselves; OIIO hands their words back
    auto in = ImageInput::create(format, false, &config);
    ImageSpec opened;
    if (!in || !in->open(path, opened, config)) {
        std::string why = in ? in->geterror() : geterror();
        quiet.restore();
        set_error(err, errlen, std::string(path) + ": cannot read image: " + why);
        return false;
    }
    const ImageSpec &spec = in->spec();
    // No frame is larger (BL_SIZE_MAX), and a header alone must not make us allocate gigabytes.
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1 ||
        spec.width > BL_IMAGE_SIDE_MAX || spec.height > BL_IMAGE_SIDE_MAX) {
        quiet.restore();
        set_error(err, errlen, std::string(path) + ": unsupported image size " + std::to_string(spec.width) + "x" +
                                   std::to_string(spec.height) + " (at most " + std::to_string(BL_IMAGE_SIDE_MAX) +
                                   " a side)");
        return false;
    }
    int channels = spec.nchannels > 4 ? 4 : spec.nchannels;
    if (!alloc_image(img, spec.width, spec.height, channels)) {
        set_error(err, errlen, std::string(path) + ": out of memory");
        return false;
    }
    bool read_ok = in->read_image(0, 0, 0, channels, TypeDesc::FLOAT, img->pixels);
    quiet.restore();
    if (!read_ok) {
        set_error(err, errlen, std::string(path) + ": corrupt image: " + in->geterror());
        free_image(img);
        return false;
    }
    for (size_t i = 0, n = (size_t)img->width * img->height * channels; i < n; i++)
        if (!std::isfinite(img->pixels[i])) {
            set_error(err, errlen, std::string(path) + ": image holds NaN or infinite values");
            free_image(img);
            return false;
        }
    return true;
}

static std::string directory_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos)
        return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

static bool is_float_format(const std::string &path)
{
    size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    for (char &c : ext)
        c = (char)std::tolower((unsigned char)c);
    return ext == "exr" || ext == "hdr" || ext == "pfm";
}

// The path itself was checked by bl_check_output_file (files.c); here only the format.
extern "C" bool bl_oiio_check_output(const char *path, char *err, size_t errlen)
{
    std::string p(path);
    auto out = ImageOutput::create(p);
    if (!out) {
        set_error(err, errlen, p + ": no image format for this file name (use .png, .exr, ...)");
        (void)geterror();
        return false;
    }
    return true;
}

// The temporary name beside path (same directory: the rename is atomic there; same extension: the
// format follows it), and the rename that ends a write.
static std::string temporary_for(const std::string &p)
{
    std::string dir = directory_of(p), base = p.substr(p.find_last_of('/') + 1);
    return (dir == "." && p.find('/') == std::string::npos ? "" : dir + "/") + ".tmp-" + std::to_string(getpid()) +
           "-" + base;
}

static bool finish_write(const std::string &tmp, const char *path, char *err, size_t errlen)
{
    if (std::rename(tmp.c_str(), path) != 0) {
        set_error(err, errlen, std::string(path) + ": cannot write: " + std::strerror(errno));
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

extern "C" bool bl_oiio_write(const char *path, const bl_image *img, char *err, size_t errlen)
{
    std::string p(path);
    auto out = ImageOutput::create(p);
    if (!out) {
        set_error(err, errlen, p + ": no image format for this file name");
        (void)geterror();
        return false;
    }
    std::string tmp = temporary_for(p);
    ImageSpec spec(img->width, img->height, img->channels,
                   is_float_format(p) ? TypeDesc::FLOAT : TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (img->channels == 4)
        spec.alpha_channel = 3;
    if (!out->open(tmp, spec) || !out->write_image(TypeDesc::FLOAT, img->pixels) || !out->close()) {
        set_error(err, errlen, p + ": cannot write: " + out->geterror());
        std::remove(tmp.c_str());
        return false;
    }
    return finish_write(tmp, path, err, errlen);
}

// An animation: each frame a subimage (GIF frames are subimages in OpenImageIO), through the same
// temporary file and rename.
extern "C" bool bl_oiio_write_frames(const char *path, const bl_image *frames, int count, int fps, char *err,
                                     size_t errlen)
{
    std::string p(path);
    auto out = ImageOutput::create(p);
    if (!out || !out->supports("multiimage") || !out->supports("appendsubimage")) {
        set_error(err, errlen, p + ": this format holds no animation (try .gif)");
        return false;
    }
    std::string tmp = temporary_for(p);
    std::vector<ImageSpec> specs;
    for (int i = 0; i < count; i++) {
        ImageSpec spec(frames[i].width, frames[i].height, 3, TypeDesc::UINT8);
        const int rate[2] = {fps, 1};
        spec.attribute("FramesPerSecond", TypeDesc::TypeRational, rate);
        specs.push_back(spec);
    }
    bool ok = out->open(tmp, count, specs.data());
    for (int i = 0; ok && i < count; i++) {
        if (i > 0)
            ok = out->open(tmp, specs[i], ImageOutput::AppendSubimage);
        // RGB of the RGBA frames: stride past the alpha.
        ok = ok && out->write_image(TypeDesc::FLOAT, frames[i].pixels, frames[i].channels * sizeof(float));
    }
    ok = ok && out->close();
    if (!ok) {
        set_error(err, errlen, p + ": cannot write: " + out->geterror());
        std::remove(tmp.c_str());
        return false;
    }
    return finish_write(tmp, path, err, errlen);
}

extern "C" bool bl_oiio_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err,
                                 size_t errlen)
{
    if (a->width != b->width || a->height != b->height) {
        set_error(err, errlen, "images differ in size (" + std::to_string(a->width) + "x" +
                                   std::to_string(a->height) + " against " + std::to_string(b->width) +
                                   "x" + std::to_string(b->height) + ")");
        return false;
    }
    // Over RGB in [0, 1] (DESIGN.md section 6): a float target's values beyond the displayable range
    // count as the display would show them, so an 8-bit method is not charged for what no screen shows.
    ImageBuf A = ImageBufAlgo::clamp(ImageBuf(ImageSpec(a->width, a->height, a->channels, TypeDesc::FLOAT), a->pixels), 0.0f, 1.0f);
    ImageBuf B = ImageBufAlgo::clamp(ImageBuf(ImageSpec(b->width, b->height, b->channels, TypeDesc::FLOAT), b->pixels), 0.0f, 1.0f);
    int colour = std::min(std::min(a->channels, b->channels), 3);
    ROI roi = get_roi(A.spec());
    roi.chbegin = 0;
    roi.chend = colour;
    // "Off by more than 1/255": 2 or more 8-bit steps, so 1.5 steps is the robust threshold.
    auto r = ImageBufAlgo::compare(A, B, 1.5f / 255.0f, 1.5f / 255.0f, roi);
    // r.error only says that some pixel is over failthresh: not an error here, the count is used.
    if (A.has_error() || B.has_error()) {
        set_error(err, errlen, "image comparison failed: " + A.geterror() + B.geterror());
        return false;
    }
    m->rmse = r.rms_error;
    m->psnr = r.rms_error > 0 ? 20.0 * std::log10(1.0 / r.rms_error) : INFINITY;
    m->max_abs = r.maxerror;
    m->pct_over_1lsb = 100.0 * (double)r.nfail / ((double)a->width * a->height);
    return true;
}
