#include "image_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <set>
#include <utility>

#include "png_encoder.h"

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

struct PngSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

// PNG (ISO/IEC 15948) section 5.2: the signature; 5.3 and 11.2.2: the first chunk is IHDR,
// 13 bytes of data, the width and height first, 4-byte big-endian integers each. The size
// the header gives.
Result<PngSize> checkPngHeader(const std::vector<unsigned char>& bytes, int maxSide,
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
    // 5.3: each chunk is a 4-byte length, a 4-byte type, the data and a 4-byte CRC. A length
    // that runs past the end of the file is refused here: libpng allocates a chunk's length
    // before it reads the chunk (a tEXt claiming 1.3 GB in a file of 250 bytes took 1.4 GB,
    // found by fuzz_png_reader), so every chunk must fit in the bytes there are.
    for (std::size_t at = 8; at + 8 <= bytes.size();) {
        const std::uint32_t length = bigEndian32(&bytes[at]);
        if (length > bytes.size() - at - 8 || bytes.size() - at - 8 - length < 4)
            return Error{"a PNG chunk at byte " + std::to_string(at) + " claims " +
                             std::to_string(length) + " bytes, more than the file has left",
                         {path}};
        if (std::equal(bytes.begin() + static_cast<std::ptrdiff_t>(at) + 4,
                       bytes.begin() + static_cast<std::ptrdiff_t>(at) + 8, "IEND"))
            break;
        at += 12 + std::size_t{length};
    }
    return PngSize{width, height};
}

// libpng reports an error by calling its error function, which must not return: it keeps the
// message and jumps back to the setjmp of the function that called libpng. Everything those
// functions hold across setjmp is plain data owned by their callers, so the jump skips no
// destructor.
struct PngErrors {
    char message[256] = "";
};

[[noreturn]] void pngError(png_structp png, png_const_charp message) {
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", message);
    png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}  // a warning changes nothing read or written

struct PngBytes {
    const unsigned char* data;
    std::size_t size;
    std::size_t at;
};

void readPngBytes(png_structp png, png_bytep out, png_size_t n) {
    auto* bytes = static_cast<PngBytes*>(png_get_io_ptr(png));
    if (n > bytes->size - bytes->at) png_error(png, "the file ends inside the image");
    std::memcpy(out, bytes->data + bytes->at, n);
    bytes->at += n;
}

// Decodes `bytes` into rows of width x 4 bytes (RGBA, 8 bits a channel) whose width and height
// the caller took from the IHDR header: a palette becomes RGB, grey is replicated to RGB, a
// tRNS chunk becomes alpha, a missing alpha is 255, and 16-bit channels are rounded to the
// nearest 8-bit value (v * 255 / 65535). No gamma or color space is applied: like
// glTexImage2D, the texels are the file's own values. Returns false with `errors` set.
bool decodeRows(PngBytes* bytes, png_bytep* rows, png_uint_32 width, png_uint_32 height,
                PngErrors* errors) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, errors, pngError, pngWarning);
    if (!png) {
        std::snprintf(errors->message, sizeof errors->message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_set_read_fn(png, bytes, readPngBytes);
    png_set_user_limits(png, width, height);
    png_read_info(png, info);
    if (png_get_image_width(png, info) != width || png_get_image_height(png, info) != height)
        png_error(png, "the image is not the size its header gave");
    const png_byte color = png_get_color_type(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
    if (!(color & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
    if (!(color & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != std::size_t{width} * 4)
        png_error(png, "the image does not decode to 8-bit RGBA");
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

// The rows of an image's pixels, row 0 (the top) first, as libpng's reader fills them.
std::vector<png_bytep> rowPointers(Image& image) {
    std::uint8_t* pixels = image.rgba.data();
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (std::size_t y = 0; y < rows.size(); ++y)
        rows[y] = pixels + y * static_cast<std::size_t>(image.width) * 4;
    return rows;
}

// Writes a file whole or not at all: `write` fills a temporary file beside `path`, which is
// renamed into place when complete and removed otherwise.
template <typename Write>
Result<void> writeWhole(const std::string& path, Write write) {
    const std::string tmp = path + ".tmp";
    if (Result<void> w = write(tmp); !w) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        return w;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        return Error{ec.message(), {path}};
    }
    return {};
}

}  // namespace

Result<Image> decodePng(const std::vector<unsigned char>& bytes, int maxSide,
                        const std::string& name) {
    Result<PngSize> size = checkPngHeader(bytes, maxSide, name);
    if (!size) return size.error();
    Image image(static_cast<int>(size->width), static_cast<int>(size->height));
    std::vector<png_bytep> rows = rowPointers(image);
    PngBytes input{bytes.data(), bytes.size(), 0};
    PngErrors errors;
    if (!decodeRows(&input, rows.data(), size->width, size->height, &errors))
        return Error{std::string("not a readable PNG: ") + errors.message, {name}};
    return image;
}

Result<Image> readPng(const std::string& path, int maxSide) {
    Result<std::vector<unsigned char>> bytes = readRegularFile(path, maxPngBytes);
    if (!bytes) return bytes.error();
    return decodePng(*bytes, maxSide, path);
}

Result<void> writePng(const std::string& path, const Image& image) {
    if (image.width < 1 || image.height < 1 ||
        image.rgba.size() !=
            static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
        return Error{"an empty or malformed image", {path}};
    const std::vector<unsigned char> png = encodePng(image);
    if (png.empty()) return Error{"no memory to deflate the PNG", {path}};
    return writeWhole(path, [&](const std::string& tmp) -> Result<void> {
        std::FILE* file = std::fopen(tmp.c_str(), "wbe");
        if (!file) return Error{std::strerror(errno), {path}};
        const bool written =
            std::fwrite(png.data(), 1, png.size(), file) == png.size() && std::fflush(file) == 0;
        const int error = written ? 0 : errno;
        std::fclose(file);
        if (!written) return Error{std::strerror(error), {path}};
        return {};
    });
}

Result<void> writeExr(const std::string& path, int width, int height,
                      const std::vector<std::string>& channels, const std::vector<float>& values) {
    const auto n = channels.size();
    if (width < 1 || height < 1 || n < 1 ||
        values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * n)
        return Error{std::to_string(values.size()) + " values for a " + std::to_string(width) +
                         "x" + std::to_string(height) + "x" + std::to_string(n) + " image",
                     {path}};
    if (std::set<std::string>(channels.begin(), channels.end()).size() != n)
        return Error{"two channels of one name", {path}};
    return writeWhole(path, [&](const std::string& tmp) -> Result<void> {
        try {
            Imf::Header header(width, height);
            header.compression() = Imf::ZIP_COMPRESSION;
            Imf::FrameBuffer frame;
            const std::size_t pixelStride = sizeof(float) * n;
            for (std::size_t c = 0; c < n; ++c) {
                header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
                // The pixels are interleaved: channel c of pixel (x, y) is values[(y w + x) n + c].
                char* base = reinterpret_cast<char*>(const_cast<float*>(values.data() + c));
                frame.insert(channels[c],
                             Imf::Slice(Imf::FLOAT, base, pixelStride,
                                        pixelStride * static_cast<std::size_t>(width)));
            }
            Imf::OutputFile file(tmp.c_str(), header);
            file.setFrameBuffer(frame);
            file.writePixels(height);
        } catch (const std::exception& e) {
            return Error{e.what(), {path}};
        }
        return {};
    });
}

Result<FloatImage> readExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        FloatImage image;
        image.width = window.max.x - window.min.x + 1;
        image.height = window.max.y - window.min.y + 1;
        for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
            image.channels.emplace_back(it.name());
        const std::size_t n = image.channels.size();
        image.values.resize(static_cast<std::size_t>(image.width) *
                            static_cast<std::size_t>(image.height) * n);
        Imf::FrameBuffer frame;
        for (std::size_t c = 0; c < n; ++c)
            frame.insert(
                image.channels[c],
                Imf::Slice::Make(Imf::FLOAT, image.values.data() + c, window, sizeof(float) * n,
                                 sizeof(float) * n * static_cast<std::size_t>(image.width)));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const std::exception& e) {
        return Error{e.what(), {path}};
    }
}

}  // namespace shadecheck
