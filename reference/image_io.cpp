#include "image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace shadecheck {

namespace {

// Closes a file descriptor when it goes out of scope.
struct FileDescriptor {
    int fd = -1;
    ~FileDescriptor() {
        if (fd >= 0) ::close(fd);
    }
};

// The whole of a regular file of at most maxBytes. Its type is checked before it is opened
// (a device is never opened) and again on the open file, which is opened without blocking:
// a FIFO put in the file's place in between is an Error too, not a read that waits.
Result<std::vector<unsigned char>> readRegularFile(const std::string& path,
                                                   std::uintmax_t maxBytes) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec) return Error{ec.message(), {path}};
    if (!std::filesystem::is_regular_file(status)) return Error{"not a regular file", {path}};
    FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
    if (file.fd < 0) return Error{std::strerror(errno), {path}};
    struct stat st {};
    if (::fstat(file.fd, &st) != 0) return Error{std::strerror(errno), {path}};
    if (!S_ISREG(st.st_mode)) return Error{"not a regular file", {path}};
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > maxBytes)
        return Error{std::to_string(size) + " bytes: a PNG file may have at most " +
                         std::to_string(maxBytes),
                     {path}};
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Error{std::strerror(errno), {path}};
        if (n == 0) break;  // shortened while read: what is there, which the decoder judges
        done += static_cast<std::size_t>(n);
    }
    bytes.resize(done);
    return bytes;
}

std::uint32_t bigEndian32(const unsigned char* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 |
           std::uint32_t{p[3]};
}

// PNG (ISO/IEC 15948) section 5.2: the signature; 5.3 and 11.2.2: the first chunk is IHDR,
// 13 bytes of data, the width and height first, 4-byte big-endian integers each.
Result<void> checkPngHeader(const std::vector<unsigned char>& bytes, int maxSide,
                            const std::string& path) {
    static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (bytes.size() < 8 || !std::equal(signature, signature + 8, bytes.begin()))
        return Error{"not a PNG file (its first bytes are not PNG's signature)", {path}};
    if (bytes.size() < 8 + 8 + 13 || bigEndian32(&bytes[8]) != 13 ||
        !std::equal(bytes.begin() + 12, bytes.begin() + 16, "IHDR"))
        return Error{"a PNG file without its IHDR header", {path}};
    const std::uint32_t width = bigEndian32(&bytes[16]);
    const std::uint32_t height = bigEndian32(&bytes[20]);
    const auto limit = static_cast<std::uint32_t>(maxSide);
    if (width < 1 || height < 1 || width > limit || height > limit)
        return Error{"the PNG is " + std::to_string(width) + "x" + std::to_string(height) +
                         ": its width and height must be 1 to " + std::to_string(maxSide),
                     {path}};
    return {};
}

}  // namespace

// The file's own values: OpenImageIO premultiplies color by alpha on reading unless asked
// not to, and GL takes texels as given (glTexImage2D does no premultiplication). The image is
// decoded from the bytes checked, not from the file again.
Result<Image> readPng(const std::string& path, int maxSide) {
    Result<std::vector<unsigned char>> bytes = readRegularFile(path, maxPngBytes);
    if (!bytes) return bytes.error();
    if (Result<void> header = checkPngHeader(*bytes, maxSide, path); !header) return header.error();
    OIIO::Filesystem::IOMemReader memory(bytes->data(), bytes->size());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    void* proxy = &memory;  // the plugin reads through it, not from the file by name
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::create("png", false, &config, &memory);
    OIIO::ImageSpec spec;
    if (!in || !in->open(path, spec, config)) return Error{OIIO::geterror(), {path}};
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
        return Error{"the image is empty", {path}};
    Image image(spec.width, spec.height);
    const auto n = static_cast<std::size_t>(spec.nchannels);
    std::vector<std::uint8_t> raw(image.rgba.size() / 4 * n);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        return Error{in->geterror(), {path}};
    // Grey, grey + alpha, RGB or RGBA: grey is replicated, a missing alpha is opaque.
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
        const std::uint8_t* src = &raw[p * n];
        std::uint8_t* dst = &image.rgba[p * 4];
        for (std::size_t ch = 0; ch < 3; ++ch) dst[ch] = n >= 3 ? src[ch] : src[0];
        dst[3] = n == 2 ? src[1] : n >= 4 ? src[3] : 255;
    }
    return image;
}

namespace {

// Writes `pixels` (laid out as `spec` says) to `path` whole or not at all: to a temporary
// file first, renamed when complete. The format is chosen by the final name.
Result<void> writeWhole(const std::string& path, const OIIO::ImageSpec& spec, const void* pixels) {
    std::string tmp = path + ".tmp";
    {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) return Error{OIIO::geterror(), {path}};
        if (!out->open(tmp, spec)) return Error{out->geterror(), {path}};
        if (!out->write_image(spec.format, pixels) || !out->close()) {
            std::filesystem::remove(tmp);
            return Error{out->geterror(), {path}};
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return Error{ec.message(), {path}};
    return {};
}

}  // namespace

Result<void> writePng(const std::string& path, const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    return writeWhole(path, spec, image.rgba.data());
}

Result<void> writeExr(const std::string& path, int width, int height,
                      const std::vector<std::string>& channels, const std::vector<float>& values) {
    const auto n = static_cast<int>(channels.size());
    if (width < 1 || height < 1 || n < 1 ||
        values.size() !=
            static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels.size())
        return Error{std::to_string(values.size()) + " values for a " + std::to_string(width) +
                         "x" + std::to_string(height) + "x" + std::to_string(n) + " image",
                     {path}};
    OIIO::ImageSpec spec(width, height, n, OIIO::TypeDesc::FLOAT);
    spec.channelnames = channels;
    spec.alpha_channel = -1;  // no channel is alpha, whatever its name
    spec.attribute("compression", "zip");
    return writeWhole(path, spec, values.data());
}

Result<FloatImage> readExr(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Error{OIIO::geterror(), {path}};
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.channelnames;
    image.values.resize(static_cast<std::size_t>(spec.width) *
                        static_cast<std::size_t>(spec.height) *
                        static_cast<std::size_t>(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data()))
        return Error{in->geterror(), {path}};
    return image;
}

}  // namespace shadecheck
