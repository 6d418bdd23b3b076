// One entry of the reference cache on disk (reference_cache.h): a header, then the payload,
// an Image, a BandImage or the CoverageRegions. Every number is little endian.
//
//   magic          8 bytes  "shdcache"
//   format         u32      kCacheFormat: a change of the layout below is a new number
//   payload kind   u32      1 an Image, 2 a BandImage, 3 CoverageRegions
//   key           32 bytes  the SHA-256 the entry is filed under (reference_cache.cpp)
//   payload size   u64      bytes after the header
//   checksum      32 bytes  the SHA-256 of the payload
//   payload                 width i32, height i32, then for an Image its RGBA bytes; for a
//                           BandImage nominal, lo, hi (RGBA float32 each), widest (a Cause
//                           byte a pixel), coverageAmbiguous (0 or 1 a pixel); for
//                           CoverageRegions a Region byte a pixel
//
// Decoding checks every field: a short, long, corrupt or foreign entry (another key, kind or
// format) is no entry, never a wrong image.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "band.h"
#include "content_hash.h"
#include "coverage_regions.h"
#include "image.h"

namespace shadecheck {

inline constexpr std::uint32_t kCacheFormat = 1;

std::string encodeEntry(const Digest& key, const Image& image);
std::string encodeEntry(const Digest& key, const BandImage& band);
std::string encodeEntry(const Digest& key, const CoverageRegions& regions);

std::optional<Image> decodeImageEntry(std::string_view entry, const Digest& key);
std::optional<BandImage> decodeBandEntry(std::string_view entry, const Digest& key);
std::optional<CoverageRegions> decodeRegionsEntry(std::string_view entry, const Digest& key);

}  // namespace shadecheck
