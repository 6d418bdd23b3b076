// encodePng (png_encoder.h) read back independently: its chunks walked by hand, each CRC-32
// and the zlib stream checked with zlib, the Sub filter undone in the test, and the file
// decoded by libpng (decodePng), which checks the same again.
#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "image_io.h"
#include "png_encoder.h"

namespace shadecheck {
namespace {

struct Chunk {
    std::string type;
    std::vector<unsigned char> data;
};

std::uint32_t bigEndian32(const unsigned char* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

// The chunks after the signature, each CRC checked with zlib's crc32; none when anything of
// the layout is wrong (the failure says what).
std::vector<Chunk> chunksOf(const std::vector<unsigned char>& png) {
    const std::vector<unsigned char> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (png.size() < 8 || !std::equal(signature.begin(), signature.end(), png.begin())) {
        ADD_FAILURE() << "no PNG signature";
        return {};
    }
    std::vector<Chunk> chunks;
    for (std::size_t at = 8; at < png.size();) {
        if (png.size() - at < 12) {
            ADD_FAILURE() << "a chunk cut short at byte " << at;
            return {};
        }
        const std::uint32_t length = bigEndian32(&png[at]);
        if (png.size() - at - 12 < length) {
            ADD_FAILURE() << "a chunk longer than the file at byte " << at;
            return {};
        }
        const unsigned char* type = &png[at + 4];
        const std::uint32_t crc = bigEndian32(type + 4 + length);
        EXPECT_EQ(crc, crc32(0, type, 4 + length)) << "chunk at byte " << at;
        chunks.push_back({std::string(type, type + 4), {type + 4, type + 4 + length}});
        at += 12 + length;
    }
    return chunks;
}

// The pixels as RGBA, from the IDAT chunks' zlib stream (inflated by zlib) with each row's
// Sub filter undone; `channels` 3 (alpha 255) or 4.
std::vector<std::uint8_t> unfiltered(const std::vector<Chunk>& chunks, int width, int height,
                                     int channels) {
    std::vector<unsigned char> stream;
    for (const Chunk& c : chunks)
        if (c.type == "IDAT") stream.insert(stream.end(), c.data.begin(), c.data.end());
    const std::size_t rowBytes = 1 + static_cast<std::size_t>(width * channels);
    std::vector<unsigned char> rows(rowBytes * static_cast<std::size_t>(height));
    uLongf size = static_cast<uLongf>(rows.size());
    EXPECT_EQ(uncompress(rows.data(), &size, stream.data(), static_cast<uLong>(stream.size())),
              Z_OK);
    EXPECT_EQ(size, rows.size());
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width * height) * 4, 255);
    for (int y = 0; y < height; ++y) {
        const unsigned char* row = &rows[static_cast<std::size_t>(y) * rowBytes];
        EXPECT_EQ(row[0], 1) << "row " << y << " is not filtered by Sub";
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c) {
                const std::size_t out = (static_cast<std::size_t>(y * width + x)) * 4 + c;
                const std::uint8_t left = x > 0 ? rgba[out - 4] : 0;
                rgba[out] = static_cast<std::uint8_t>(row[1 + x * channels + c] + left);
            }
    }
    return rgba;
}

// Every byte different from its neighbours, alpha 255 unless `alpha` says otherwise.
Image pattern(int width, int height, std::uint8_t alpha = 255) {
    Image img(width, height);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < img.rgba.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        img.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(state >> 24);
    }
    img.rgba[img.rgba.size() - 1] = alpha;  // the last pixel's alpha
    return img;
}

void expectHeader(const Chunk& ihdr, int width, int height, int colorType) {
    ASSERT_EQ(ihdr.type, "IHDR");
    ASSERT_EQ(ihdr.data.size(), 13u);
    EXPECT_EQ(bigEndian32(&ihdr.data[0]), static_cast<std::uint32_t>(width));
    EXPECT_EQ(bigEndian32(&ihdr.data[4]), static_cast<std::uint32_t>(height));
    EXPECT_EQ(ihdr.data[8], 8);  // bits a channel
    EXPECT_EQ(ihdr.data[9], colorType);
    EXPECT_EQ(ihdr.data[10], 0);  // deflate
    EXPECT_EQ(ihdr.data[11], 0);  // adaptive filtering, the only method
    EXPECT_EQ(ihdr.data[12], 0);  // not interlaced
}

TEST(PngEncoder, AnOpaqueImageIsTruecolorAndComesBackWithAlpha255) {
    const Image img = pattern(7, 5);
    const std::vector<unsigned char> png = encodePng(img);
    const std::vector<Chunk> chunks = chunksOf(png);
    ASSERT_GE(chunks.size(), 3u);
    expectHeader(chunks.front(), 7, 5, 2);
    EXPECT_EQ(chunks.back().type, "IEND");
    EXPECT_TRUE(chunks.back().data.empty());
    EXPECT_EQ(unfiltered(chunks, 7, 5, 3), img.rgba);
    Result<Image> back = decodePng(png, 7, "opaque.png");
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    EXPECT_EQ(back->rgba, img.rgba);
}

TEST(PngEncoder, OnePixelNotOpaqueMakesTheWholeImageTruecolorWithAlpha) {
    for (int a : {0, 1, 128, 254}) {
        const auto alpha = static_cast<std::uint8_t>(a);
        const Image img = pattern(6, 4, alpha);
        const std::vector<unsigned char> png = encodePng(img);
        const std::vector<Chunk> chunks = chunksOf(png);
        ASSERT_GE(chunks.size(), 3u);
        expectHeader(chunks.front(), 6, 4, 6);
        EXPECT_EQ(unfiltered(chunks, 6, 4, 4), img.rgba) << int(alpha);
        Result<Image> back = decodePng(png, 6, "alpha.png");
        ASSERT_TRUE(back.ok()) << formatError(back.error());
        EXPECT_EQ(back->rgba, img.rgba) << int(alpha);
    }
}

TEST(PngEncoder, ALargeImageIsCutIntoIdatChunksOfAtMostOneMebibyte) {
    const Image img = pattern(1100, 1000, 7);  // noise: about 4.4 MB deflated
    const std::vector<unsigned char> png = encodePng(img);
    const std::vector<Chunk> chunks = chunksOf(png);
    ASSERT_GE(chunks.size(), 4u);
    std::size_t idats = 0;
    for (std::size_t i = 1; i + 1 < chunks.size(); ++i) {
        EXPECT_EQ(chunks[i].type, "IDAT");
        EXPECT_LE(chunks[i].data.size(), std::size_t{1} << 20);
        ++idats;
    }
    EXPECT_GE(idats, 4u);
    EXPECT_EQ(unfiltered(chunks, 1100, 1000, 4), img.rgba);
    Result<Image> back = decodePng(png, 1100, "large.png");
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    EXPECT_EQ(back->rgba, img.rgba);
}

TEST(PngEncoder, AMalformedImageHasNoPng) {
    EXPECT_TRUE(encodePng(Image{}).empty());
    Image img(2, 2);
    img.rgba.pop_back();
    EXPECT_TRUE(encodePng(img).empty());
}

}  // namespace
}  // namespace shadecheck
