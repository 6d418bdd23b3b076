#include "png_encoder.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string_view>

namespace shadecheck {

namespace {

constexpr unsigned char kSignature[] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
constexpr int kDeflateLevel = 2;
constexpr std::size_t kMaxIdatBytes = std::size_t{1} << 20;  // the format allows 2^31 - 1
constexpr std::uint8_t kFilterSub = 1;
constexpr std::uint8_t kTruecolor = 2, kTruecolorAlpha = 6;

void putU32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(static_cast<unsigned char>(v >> shift));
}

// A chunk: its data's length, its type, the data, and the CRC-32 of type and data.
void putChunk(std::vector<unsigned char>& out, std::string_view type, const unsigned char* data,
              std::size_t size) {
    putU32(out, static_cast<std::uint32_t>(size));
    const std::size_t crcFrom = out.size();
    out.insert(out.end(), type.begin(), type.end());
    out.insert(out.end(), data, data + size);
    putU32(out, libdeflate_crc32(0, out.data() + crcFrom, out.size() - crcFrom));
}

bool opaque(const Image& image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4)
        if (image.rgba[i] != 255) return false;
    return true;
}

// The rows as the zlib stream takes them: each a filter type byte (Sub) and its pixels'
// `channels` bytes, each less the byte `channels` before it (0 for the first pixel). Every
// byte is written, so none is zeroed first (a 1024 x 1024 image's rows are 3 or 4 MB).
std::unique_ptr<unsigned char[]> subFilteredRows(const Image& image, std::size_t channels,
                                                 std::size_t& size) {
    const auto width = static_cast<std::size_t>(image.width);
    const std::size_t rowBytes = 1 + width * channels;
    size = rowBytes * static_cast<std::size_t>(image.height);
    auto out = std::make_unique_for_overwrite<unsigned char[]>(size);
    for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y) {
        const std::uint8_t* in = image.rgba.data() + y * width * 4;
        unsigned char* row = out.get() + y * rowBytes;
        row[0] = kFilterSub;
        for (std::size_t x = 0; x < width; ++x)
            for (std::size_t c = 0; c < channels; ++c) {
                const std::uint8_t left = x > 0 ? in[4 * (x - 1) + c] : 0;
                row[1 + channels * x + c] = static_cast<unsigned char>(in[4 * x + c] - left);
            }
    }
    return out;
}

struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::vector<unsigned char> encodePng(const Image& image) {
    if (image.width < 1 || image.height < 1 ||
        image.rgba.size() !=
            static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
        return {};
    const bool alpha = !opaque(image);
    std::size_t rowsSize = 0;
    const std::unique_ptr<unsigned char[]> rows = subFilteredRows(image, alpha ? 4 : 3, rowsSize);

    std::unique_ptr<libdeflate_compressor, FreeCompressor> compressor(
        libdeflate_alloc_compressor(kDeflateLevel));
    if (!compressor) return {};
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), rowsSize);
    const auto stream = std::make_unique_for_overwrite<unsigned char[]>(bound);
    const std::size_t streamSize =
        libdeflate_zlib_compress(compressor.get(), rows.get(), rowsSize, stream.get(), bound);
    if (streamSize == 0) return {};

    std::vector<unsigned char> png(std::begin(kSignature), std::end(kSignature));
    png.reserve(png.size() + 25 + streamSize + 12 * (streamSize / kMaxIdatBytes + 1) + 12);
    std::vector<unsigned char> header;
    putU32(header, static_cast<std::uint32_t>(image.width));
    putU32(header, static_cast<std::uint32_t>(image.height));
    header.insert(header.end(), {8, alpha ? kTruecolorAlpha : kTruecolor, 0, 0, 0});
    putChunk(png, "IHDR", header.data(), header.size());
    for (std::size_t at = 0; at < streamSize; at += kMaxIdatBytes)
        putChunk(png, "IDAT", stream.get() + at, std::min(kMaxIdatBytes, streamSize - at));
    putChunk(png, "IEND", nullptr, 0);
    return png;
}

}  // namespace shadecheck
