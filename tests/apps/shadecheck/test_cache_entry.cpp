// The reference cache's entries (cache_entry.h): what is stored comes back bit for bit, and
// an entry damaged anywhere, cut short, grown or filed under another key or kind is no entry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "cache_entry.h"

namespace shadecheck {
namespace {

Digest keyOf(std::uint8_t seed) {
    Digest d{};
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<std::uint8_t>(seed + 7 * i);
    return d;
}

// A 3x2 band with every field different from pixel to pixel, negative zero and a value
// that is no multiple of 1/255 among them.
BandImage sampleBand() {
    BandImage b(3, 2);
    for (std::size_t i = 0; i < b.nominal.size(); ++i) {
        b.nominal[i] = static_cast<float>(i) / 23.f + 1e-7f;
        b.lo[i] = b.nominal[i] - 0.003f;
        b.hi[i] = b.nominal[i] + 0.004f;
    }
    b.lo[5] = -0.f;
    for (std::size_t p = 0; p < b.size(); ++p) {
        b.widest[p] = static_cast<Cause>(p % 5);
        b.coverageAmbiguous[p] = static_cast<std::uint8_t>(p % 2);
    }
    return b;
}

Image sampleImage() {
    Image img(2, 3);
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
        img.rgba[i] = static_cast<std::uint8_t>(i * 11);
    return img;
}

// 3 x 2 pixels of every region, in no order a rule would give.
CoverageRegions sampleRegions() {
    return {3,
            2,
            {Region::interior, Region::background, Region::silhouette, Region::silhouette,
             Region::interior, Region::background}};
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(CacheEntry, ABandComesBackBitForBit) {
    const BandImage b = sampleBand();
    std::optional<BandImage> back = decodeBandEntry(encodeEntry(keyOf(1), b), keyOf(1));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 3);
    EXPECT_EQ(back->height, 2);
    EXPECT_TRUE(sameBits(back->nominal, b.nominal));
    EXPECT_TRUE(sameBits(back->lo, b.lo));
    EXPECT_TRUE(std::signbit(back->lo[5]));
    EXPECT_TRUE(sameBits(back->hi, b.hi));
    EXPECT_EQ(back->widest, b.widest);
    EXPECT_EQ(back->coverageAmbiguous, b.coverageAmbiguous);
}

TEST(CacheEntry, AnImageComesBackByteForByte) {
    const Image img = sampleImage();
    std::optional<Image> back = decodeImageEntry(encodeEntry(keyOf(2), img), keyOf(2));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 2);
    EXPECT_EQ(back->height, 3);
    EXPECT_EQ(back->rgba, img.rgba);
}

TEST(CacheEntry, CoverageRegionsComeBackPixelForPixel) {
    const CoverageRegions regions = sampleRegions();
    std::optional<CoverageRegions> back =
        decodeRegionsEntry(encodeEntry(keyOf(9), regions), keyOf(9));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 3);
    EXPECT_EQ(back->height, 2);
    EXPECT_EQ(back->region, regions.region);
    const std::string e = encodeEntry(keyOf(9), regions);
    EXPECT_EQ(e.size(), 88u + 8u + 6u);                        // a byte a pixel
    EXPECT_EQ(e.substr(12, 4), std::string("\x03\0\0\0", 4));  // payload kind 3
}

TEST(CacheEntry, TheHeaderIsAsDocumented) {
    const std::string e = encodeEntry(keyOf(3), sampleImage());
    ASSERT_EQ(e.size(), 88u + 8u + 24u);
    EXPECT_EQ(e.substr(0, 8), "shdcache");
    EXPECT_EQ(e.substr(8, 4), std::string("\x01\0\0\0", 4));   // format 1, little endian
    EXPECT_EQ(e.substr(12, 4), std::string("\x01\0\0\0", 4));  // an Image
    EXPECT_EQ(std::memcmp(e.data() + 16, keyOf(3).data(), 32), 0);
    EXPECT_EQ(e.substr(48, 8), std::string("\x20\0\0\0\0\0\0\0", 8));  // 32 payload bytes
    const Digest checksum = sha256(std::string_view(e).substr(88));
    EXPECT_EQ(std::memcmp(e.data() + 56, checksum.data(), 32), 0);
}

TEST(CacheEntry, AnyByteChangedAnywhereIsNoEntry) {
    const std::string band = encodeEntry(keyOf(4), sampleBand());
    for (std::size_t i = 0; i < band.size(); ++i) {
        std::string damaged = band;
        damaged[i] = static_cast<char>(damaged[i] ^ 0x10);
        EXPECT_FALSE(decodeBandEntry(damaged, keyOf(4))) << "byte " << i;
    }
    const std::string image = encodeEntry(keyOf(4), sampleImage());
    for (std::size_t i = 0; i < image.size(); ++i) {
        std::string damaged = image;
        damaged[i] = static_cast<char>(damaged[i] ^ 0x01);
        EXPECT_FALSE(decodeImageEntry(damaged, keyOf(4))) << "byte " << i;
    }
    const std::string regions = encodeEntry(keyOf(4), sampleRegions());
    for (std::size_t i = 0; i < regions.size(); ++i) {
        std::string damaged = regions;
        damaged[i] = static_cast<char>(damaged[i] ^ 0x02);
        EXPECT_FALSE(decodeRegionsEntry(damaged, keyOf(4))) << "byte " << i;
    }
}

TEST(CacheEntry, AShortOrLongEntryIsNoEntry) {
    const std::string band = encodeEntry(keyOf(5), sampleBand());
    for (std::size_t n = 0; n < band.size(); ++n)
        EXPECT_FALSE(decodeBandEntry(band.substr(0, n), keyOf(5))) << n << " bytes";
    EXPECT_FALSE(decodeBandEntry(band + '\0', keyOf(5)));
    const std::string image = encodeEntry(keyOf(5), sampleImage());
    for (std::size_t n = 0; n < image.size(); ++n)
        EXPECT_FALSE(decodeImageEntry(image.substr(0, n), keyOf(5))) << n << " bytes";
    const std::string regions = encodeEntry(keyOf(5), sampleRegions());
    for (std::size_t n = 0; n < regions.size(); ++n)
        EXPECT_FALSE(decodeRegionsEntry(regions.substr(0, n), keyOf(5))) << n << " bytes";
    EXPECT_FALSE(decodeRegionsEntry(regions + '\0', keyOf(5)));
}

TEST(CacheEntry, AForeignEntryIsNoEntry) {
    const std::string band = encodeEntry(keyOf(6), sampleBand());
    const std::string image = encodeEntry(keyOf(6), sampleImage());
    EXPECT_FALSE(decodeBandEntry(band, keyOf(7)));  // filed under another key
    EXPECT_FALSE(decodeImageEntry(image, keyOf(7)));
    EXPECT_FALSE(decodeImageEntry(band, keyOf(6)));  // another kind
    EXPECT_FALSE(decodeBandEntry(image, keyOf(6)));
    const std::string regions = encodeEntry(keyOf(6), sampleRegions());
    EXPECT_FALSE(decodeRegionsEntry(regions, keyOf(7)));
    EXPECT_FALSE(decodeRegionsEntry(image, keyOf(6)));
    EXPECT_FALSE(decodeImageEntry(regions, keyOf(6)));
    EXPECT_FALSE(decodeBandEntry("", keyOf(6)));
    EXPECT_FALSE(decodeBandEntry(std::string(200, 'x'), keyOf(6)));
}

// A payload whose checksum holds but whose fields do not: a writer of another version, or a
// bug, never a band with a cause the judge does not know.
TEST(CacheEntry, AConsistentEntryWithBadFieldsIsNoEntry) {
    BandImage b = sampleBand();
    b.widest[0] = static_cast<Cause>(9);
    EXPECT_FALSE(decodeBandEntry(encodeEntry(keyOf(8), b), keyOf(8)));
    b = sampleBand();
    b.coverageAmbiguous[1] = 2;
    EXPECT_FALSE(decodeBandEntry(encodeEntry(keyOf(8), b), keyOf(8)));
    b = sampleBand();
    b.hi.pop_back();  // sizes that disagree with the width and height
    EXPECT_FALSE(decodeBandEntry(encodeEntry(keyOf(8), b), keyOf(8)));
    Image img = sampleImage();
    img.width = 0;
    img.rgba.clear();
    EXPECT_FALSE(decodeImageEntry(encodeEntry(keyOf(8), img), keyOf(8)));
    CoverageRegions regions = sampleRegions();
    regions.region[4] = static_cast<Region>(3);  // no region
    EXPECT_FALSE(decodeRegionsEntry(encodeEntry(keyOf(8), regions), keyOf(8)));
    regions = sampleRegions();
    regions.region.pop_back();
    EXPECT_FALSE(decodeRegionsEntry(encodeEntry(keyOf(8), regions), keyOf(8)));
}

TEST(ContentHash, FieldsAreDelimitedAndSha256IsTheStandardOne) {
    // FIPS 180-4's example "abc".
    EXPECT_EQ(hexDigest(sha256("abc")),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    ContentHash a, b;
    a.add("ab").add("c");
    b.add("a").add("bc");
    EXPECT_NE(a.finish(), b.finish());
    ContentHash c, d;
    c.add(0.0);
    d.add(-0.0);
    EXPECT_NE(c.finish(), d.finish());
}

}  // namespace
}  // namespace shadecheck
