// The OpenImageIO shim: the project's only C++ translation unit. It is built as a module that
// image.c loads with dlopen on first use: Debian's OpenImageIO pulls in some 260 shared libraries,
// whose loading alone (about 0.35 s here) would otherwise be paid by every process at start.
#include "image.h"
#include "image_oiio.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <new>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>
#include <fcntl.h>
#include <sys/mman.h>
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

// No C++ exception may cross into C (its caller has no unwinding, and std::terminate aborts with no
// word): every entry point runs its body through guarded(), which turns one into the entry's
// one-line error. The words are written with snprintf, which allocates nothing: the exception may
// be std::bad_alloc.
// Set when an entry failed for a limit of the machine's (no memory, a file-size limit, a full disk),
// not for what was asked: the caller's exit status tells the two apart.
static bool limit_hit;

static bool limit_errno(int e) { return e == ENOMEM || e == EFBIG || e == ENOSPC || e == EDQUOT; }

template <typename Body>
static bool guarded(const char *what, char *err, size_t errlen, Body body) noexcept
{
    limit_hit = false;
    try {
        return body();
    } catch (const std::bad_alloc &) {
        limit_hit = true;
        if (err && errlen)
            std::snprintf(err, errlen, "%s: out of memory (OpenImageIO could not allocate)", what);
    } catch (const std::exception &e) {
        if (err && errlen)
            std::snprintf(err, errlen, "%s: OpenImageIO failed: %s", what, e.what());
    } catch (...) {
        if (err && errlen)
            std::snprintf(err, errlen, "%s: OpenImageIO failed", what);
    }
    return false;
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

// A file descriptor of image.c's as OpenImageIO's I/O proxy. Every write is checked here, and the
// first failure kept: the libraries are told every byte went out, because some of them end the
// process on a write error (libjpeg's default error_exit) and others ignore it (the GIF writer),
// so the failure is reported once, by the caller, after the close.
class checked_fd : public Filesystem::IOProxy
{
  public:
    explicit checked_fd(int fd) : IOProxy("", Write), m_fd(fd) {}
    const char *proxytype() const override { return "bumplogo-checked-fd"; }
    size_t pwrite(const void *buf, size_t size, int64_t offset) override
    {
        const char *p = (const char *)buf;
        size_t left = size;
        int64_t at = offset;
        while (left && !m_failed) {
            ssize_t n = ::pwrite(m_fd, p, left, (off_t)at);
            if (n > 0)
                p += n, left -= (size_t)n, at += n;
            else if (n < 0 && errno == EINTR)
                continue;
            else
                m_failed = n < 0 ? errno : ENOSPC;
        }
        m_end = std::max(m_end, offset + (int64_t)size);
        return size;
    }
    size_t pread(void *buf, size_t size, int64_t offset) override
    {
        ssize_t n = ::pread(m_fd, buf, size, (off_t)offset);
        return n > 0 ? (size_t)n : 0;
    }
    size_t write(const void *buf, size_t size) override
    {
        size_t n = pwrite(buf, size, m_pos);
        m_pos += (int64_t)n;
        return n;
    }
    size_t read(void *buf, size_t size) override
    {
        size_t n = pread(buf, size, m_pos);
        m_pos += (int64_t)n;
        return n;
    }
    size_t size() const override { return (size_t)m_end; }
    int failed() const { return m_failed; }

  private:
    int m_fd, m_failed = 0;
    int64_t m_end = 0;
};

static int channel_named(const ImageSpec &spec, const char *name)
{
    for (int c = 0; c < spec.nchannels; c++)
        if (spec.channel_name(c) == name)
            return c;
    return -1;
}

// The channels read, by name: R, G, B (and A), or Y (and A) for grey; a grey image compares as
// R = G = B = Y. Anything else (a Z-only EXR, say) is refused, naming what it has.
static bool colour_channels(const ImageSpec &spec, int pick[4], int *count, std::string &why)
{
    int r = channel_named(spec, "R"), g = channel_named(spec, "G"), b = channel_named(spec, "B");
    int y = channel_named(spec, "Y"), a = channel_named(spec, "A");
    if (r >= 0 && g >= 0 && b >= 0) {
        pick[0] = r, pick[1] = g, pick[2] = b, pick[3] = a;
        *count = a >= 0 ? 4 : 3;
        return true;
    }
    if (y >= 0) {
        pick[0] = y, pick[1] = a;
        *count = a >= 0 ? 2 : 1;
        return true;
    }
    std::string names;
    for (int c = 0; c < spec.nchannels && c < 8; c++)
        names += std::string(c ? "," : "") + std::string(spec.channel_name(c));
    why = "has " + std::to_string(spec.nchannels) + " channel" + (spec.nchannels == 1 ? "" : "s") + " (" + names +
          (spec.nchannels > 8 ? ",..." : "") + "): a colour image needs R, G and B, or Y for grey, and A if any";
    return false;
}

// The image's bytes as an IOProxy that never reads past them. OpenImageIO 2.4's own IOMemReader
// copies past its buffer when a reader (OpenEXR, on a malformed file) asks for more than is left
// at an offset near the end (tests/fuzz/fuzz_image.c found it, in its EXR reader): here every read
// is cut to the bytes there are, and an offset past the end reads nothing.
class BoundedMemReader final : public Filesystem::IOProxy
{
  public:
    BoundedMemReader(const void *data, size_t size)
        : IOProxy("", Read), m_data(static_cast<const unsigned char *>(data)), m_size(size)
    {
    }
    const char *proxytype() const override { return "bl_memreader"; }
    size_t read(void *buf, size_t size) override
    {
        size_t n = pread(buf, size, m_pos);
        m_pos += int64_t(n);
        return n;
    }
    size_t pread(void *buf, size_t size, int64_t offset) override
    {
        if (offset < 0 || uint64_t(offset) >= m_size)
            return 0;
        size_t n = std::min(size, m_size - size_t(offset));
        std::memcpy(buf, m_data + offset, n);
        return n;
    }
    size_t size() const override { return m_size; }
    bool seek(int64_t offset) override
    {
        if (offset < 0)
            return false;
        m_pos = offset;
        return true;
    }

  private:
    const unsigned char *m_data;
    size_t m_size;
};

// format: the decoder image.c chose from the bytes' signature, after checking their header there;
// the bytes are the ones checked (read once into memory), so nothing can swap the file between.
static bool bl_oiio_read_unguarded(const char *name, const char *format, const void *data, size_t size, bl_image *img,
                                   char *err, size_t errlen)
{
    *img = bl_image{};
    // OpenImageIO's JPEG reader takes only its own memory reader (and reads the buffer directly
    // through libjpeg, not through pread); every other reader gets the bounded one.
    Filesystem::IOMemReader jpeg_memory(data, size);
    BoundedMemReader memory(data, size);
    Filesystem::IOProxy *proxy = std::strcmp(format, "jpeg") ? static_cast<Filesystem::IOProxy *>(&memory)
                                                             : static_cast<Filesystem::IOProxy *>(&jpeg_memory);
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy);
    quiet_stderr quiet; // libpng and others print on stderr themselves; OIIO hands their words back
    auto in = ImageInput::create(format, false, &config);
    ImageSpec opened;
    if (!in || !in->open(name, opened, config)) {
        std::string why = in ? in->geterror() : geterror();
        quiet.restore();
        set_error(err, errlen, std::string(name) + ": cannot read image: " + why);
        return false;
    }
    const ImageSpec &spec = in->spec();
    // No frame is larger (BL_SIZE_MAX), and a header alone must not make us allocate gigabytes.
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1 ||
        spec.width > BL_IMAGE_SIDE_MAX || spec.height > BL_IMAGE_SIDE_MAX) {
        quiet.restore();
        set_error(err, errlen,
                  std::string(name) + ": unsupported image size " + std::to_string(spec.width) + "x" +
                      std::to_string(spec.height) + " (at most " + std::to_string(BL_IMAGE_SIDE_MAX) + " a side)");
        return false;
    }
    int pick[4], channels;
    std::string why;
    if (!colour_channels(spec, pick, &channels, why)) {
        quiet.restore();
        set_error(err, errlen, std::string(name) + ": " + why);
        return false;
    }
    if (!alloc_image(img, spec.width, spec.height, channels)) {
        quiet.restore();
        set_error(err, errlen, std::string(name) + ": out of memory");
        return false;
    }
    // One channel at a time, into its place: the file's order and its other channels do not matter.
    bool read_ok = true;
    for (int k = 0; k < channels && read_ok; k++)
        read_ok = in->read_image(0, 0, pick[k], pick[k] + 1, TypeDesc::FLOAT, img->pixels + k,
                                 (stride_t)(channels * sizeof(float)));
    quiet.restore();
    if (!read_ok) {
        set_error(err, errlen, std::string(name) + ": corrupt image: " + in->geterror());
        free_image(img);
        return false;
    }
    for (size_t i = 0, n = (size_t)img->width * img->height * channels; i < n; i++)
        if (!std::isfinite(img->pixels[i])) {
            set_error(err, errlen, std::string(name) + ": image holds NaN or infinite values");
            free_image(img);
            return false;
        }
    return true;
}

extern "C" bool bl_oiio_read(const char *name, const char *format, const void *data, size_t size, bl_image *img,
                             char *err, size_t errlen)
{
    bool ok =
        guarded(name, err, errlen, [&] { return bl_oiio_read_unguarded(name, format, data, size, img, err, errlen); });
    if (!ok)
        free_image(img); // what an exception left half made
    return ok;
}

static std::string extension_of(const std::string &path)
{
    size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
    std::string ext =
        dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
    for (char &c : ext)
        c = (char)std::tolower((unsigned char)c);
    return ext;
}

static bool is_float_format(const std::string &path)
{
    std::string ext = extension_of(path);
    return ext == "exr" || ext == "hdr" || ext == "pfm";
}

// The largest side a format holds where OpenImageIO finds out only when writing.
static int max_side(const std::string &format)
{
    return format == "gif" || format == "jpeg" || format == "targa" ? 65535 : format == "webp" ? 16383 : 1 << 30;
}

static bool write_and_read_back(const char *name, int fd, const bl_image *img, char *err, size_t errlen);

// A frame of this size written in this format into memory and read back, before anything is
// rendered, so that a format that cannot hold it (JPEG 2000 under 32 pixels a side) is refused up
// front rather than after seconds of rendering. Frames over a megapixel are checked when written.
static bool probe_write(const std::string &path, int width, int height, char *err, size_t errlen)
{
    if ((long long)width * height > (1 << 20))
        return true;
    int fd = memfd_create("bl-probe", MFD_CLOEXEC);
    if (fd < 0)
        return true; // no memory file here: the write's own read-back still checks
    bl_image img{};
    bool ok = alloc_image(&img, width, height, 4);
    if (ok)
        ok = write_and_read_back(path.c_str(), fd, &img, err, errlen);
    else
        ok = true;
    free_image(&img);
    close(fd);
    return ok;
}

static bool bl_oiio_output_format_unguarded(const char *path, int width, int height, bl_oiio_format *out, char *err,
                                            size_t errlen)
{
    std::string p(path);
    auto o = ImageOutput::create(p);
    if (!o) {
        set_error(err, errlen, p + ": no image format for this file name (use .png, .exr, ...)");
        (void)geterror();
        return false;
    }
    std::string format = o->format_name();
    int side = max_side(format);
    if (width > side || height > side) {
        set_error(err, errlen,
                  p + ": " + format + " images are at most " + std::to_string(side) + " pixels a side, the frame is " +
                      std::to_string(width) + "x" + std::to_string(height));
        return false;
    }
    out->through_fd = o->supports("ioproxy");
    out->alpha = o->supports("alpha");
    out->floats = is_float_format(p);
    return !out->through_fd || probe_write(p, width, height, err, errlen);
}

extern "C" bool bl_oiio_output_format(const char *path, int width, int height, bl_oiio_format *out, char *err,
                                      size_t errlen)
{
    *out = bl_oiio_format{};
    bool ok = guarded(path, err, errlen,
                      [&] { return bl_oiio_output_format_unguarded(path, width, height, out, err, errlen); });
    out->machine_limit = !ok && limit_hit;
    return ok;
}

static ImageSpec output_spec(const std::string &name, ImageOutput &out, int width, int height, int channels)
{
    int kept = channels == 4 && !out.supports("alpha") ? 3 : channels; // no alpha there: the RGB
    ImageSpec spec(width, height, kept, is_float_format(name) ? TypeDesc::FLOAT : TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (kept == 4)
        spec.alpha_channel = 3;
    // The same pixels, the same bytes: no time of writing in the file. TIFF's and EXR's writers add
    // the current DateTime where the spec has none, and leave it out where it is empty.
    spec.attribute("DateTime", "");
    return spec;
}

// What was written, read back by the format's own reader before the run says it wrote it: a writer
// that reports success for a file nobody can read (OpenJPEG's for a side under 32 pixels, a 77-byte
// file "expected a SOC marker") is caught here, naming the reader's reason.
static bool read_back(const std::string &name, const char *format, int fd, const ImageSpec &written, char *err,
                      size_t errlen)
{
    char path[64];
    std::snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    quiet_stderr quiet;
    auto in = ImageInput::create(format);
    ImageSpec opened;
    bool ok = in && in->open(path, opened);
    std::string why = !in ? geterror() : ok ? "" : in->geterror();
    for (size_t at; (at = why.find(path)) != std::string::npos;)
        why.replace(at, std::strlen(path), name); // the reader names the file it was given
    while (!why.empty() && (why.back() == ' ' || why.back() == '\n'))
        why.pop_back();
    if (ok && (in->spec().width != written.width || in->spec().height != written.height)) {
        why = "it reads back as " + std::to_string(in->spec().width) + "x" + std::to_string(in->spec().height);
        ok = false;
    }
    if (ok) {
        std::vector<float> pixels((size_t)in->spec().width * in->spec().height * in->spec().nchannels);
        ok = in->read_image(0, 0, 0, in->spec().nchannels, TypeDesc::FLOAT, pixels.data());
        if (!ok)
            why = in->geterror();
    }
    if (in)
        in->close();
    quiet.restore();
    if (!ok)
        set_error(err, errlen,
                  name + ": the " + format + " writer reported success, but the file does not read back (" + why +
                      "): this format cannot hold a " + std::to_string(written.width) + "x" +
                      std::to_string(written.height) + " frame here; use .png or .exr");
    return ok;
}

static bool bl_oiio_write_unguarded(const char *name, int fd, const bl_image *img, char *err, size_t errlen)
{
    return write_and_read_back(name, fd, img, err, errlen);
}

extern "C" bool bl_oiio_write(const char *name, int fd, const bl_image *img, char *err, size_t errlen)
{
    return guarded(name, err, errlen, [&] { return bl_oiio_write_unguarded(name, fd, img, err, errlen); });
}

static bool write_and_read_back(const char *name, int fd, const bl_image *img, char *err, size_t errlen)
{
    std::string n(name);
    auto out = ImageOutput::create(n);
    if (!out) {
        set_error(err, errlen, n + ": no image format for this file name");
        (void)geterror();
        return false;
    }
    ImageSpec spec = output_spec(n, *out, img->width, img->height, img->channels);
    checked_fd proxy(fd);
    out->set_ioproxy(&proxy);
    quiet_stderr quiet;
    bool ok = out->open(n, spec) &&
              out->write_image(TypeDesc::FLOAT, img->pixels, (stride_t)(img->channels * sizeof(float))) && out->close();
    std::string why = ok ? "" : out->geterror();
    if (ok && proxy.failed())
        ok = false, why = std::strerror(proxy.failed()), limit_hit = limit_errno(proxy.failed());
    quiet.restore();
    if (!ok) {
        set_error(err, errlen, n + ": cannot write: " + why);
        return false;
    }
    return read_back(n, out->format_name(), fd, spec, err, errlen);
}

// RGB in [0, 1] of an image read or rendered: grey is R = G = B.
static ImageBuf rgb_of(const bl_image *img)
{
    ImageBuf out(ImageSpec(img->width, img->height, 3, TypeDesc::FLOAT));
    std::vector<float> rgb((size_t)img->width * img->height * 3);
    for (size_t i = 0, n = (size_t)img->width * img->height; i < n; i++)
        for (int k = 0; k < 3; k++) {
            float v = img->pixels[i * img->channels + (img->channels >= 3 ? k : 0)];
            rgb[3 * i + k] = v < 0 ? 0 : v > 1 ? 1 : v;
        }
    out.set_pixels(get_roi(out.spec()), TypeDesc::FLOAT, rgb.data());
    return out;
}

static bool bl_oiio_compare_unguarded(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen)
{
    if (a->width != b->width || a->height != b->height) {
        set_error(err, errlen,
                  "images differ in size (" + std::to_string(a->width) + "x" + std::to_string(a->height) + " against " +
                      std::to_string(b->width) + "x" + std::to_string(b->height) + ")");
        return false;
    }
    // Over RGB in [0, 1]: a float target's values beyond the displayable range count as the display
    // would show them, so an 8-bit method is not charged for what no screen shows; grey compares as
    // the grey RGB it shows.
    ImageBuf A = rgb_of(a), B = rgb_of(b);
    // "Off by more than 1/255": 2 or more 8-bit steps, so 1.5 steps is the robust threshold.
    auto r = ImageBufAlgo::compare(A, B, 1.5f / 255.0f, 1.5f / 255.0f);
    // r.error only says that some pixel is over failthresh: not an error here, the count is used.
    if (A.has_error() || B.has_error()) {
        set_error(err, errlen, "image comparison failed: " + A.geterror() + B.geterror());
        return false;
    }
    // Below a millionth, a difference is the same 8-bit value converted to float two ways (the GL
    // read-back's k / 255 against the PNG decoder's): equal images, PSNR infinite, as the bench says.
    bool equal = r.maxerror < 1e-6;
    m->rmse = equal ? 0 : r.rms_error;
    m->psnr = m->rmse > 0 ? 20.0 * std::log10(1.0 / m->rmse) : INFINITY;
    m->max_abs = equal ? 0 : r.maxerror;
    m->pct_over_1lsb = 100.0 * (double)r.nfail / ((double)a->width * a->height);
    return true;
}

extern "C" bool bl_oiio_compare(const bl_image *a, const bl_image *b, bl_metrics *m, char *err, size_t errlen)
{
    return guarded("image comparison", err, errlen, [&] { return bl_oiio_compare_unguarded(a, b, m, err, errlen); });
}
