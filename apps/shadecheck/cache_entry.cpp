#include "cache_entry.h"

#include <bit>
#include <cstring>

namespace shadecheck {

namespace {

constexpr std::string_view kMagic = "shdcache";
enum class PayloadKind : std::uint32_t { image = 1, band = 2, regions = 3 };
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 32 + 8 + 32;
// A side longer than this is no image of the suite's (cases are far smaller).
constexpr std::int64_t kMaxSide = 1 << 15;

void putU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void putU64(std::string& out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void putFloats(std::string& out, const std::vector<float>& values) {
    const std::size_t at = out.size();
    out.resize(at + 4 * values.size());
    char* bytes = out.data() + at;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto v = std::bit_cast<std::uint32_t>(values[i]);
        for (std::size_t b = 0; b < 4; ++b)
            bytes[4 * i + b] = static_cast<char>((v >> (8 * b)) & 0xff);
    }
}
void putBytes(std::string& out, const void* data, std::size_t size) {
    out.append(static_cast<const char*>(data), size);
}

// Reads fields from the front of the bytes; any read past the end fails the reader.
class Reader {
  public:
    explicit Reader(std::string_view bytes) : bytes_(bytes) {}
    bool ok() const { return ok_; }
    bool atEnd() const { return ok_ && bytes_.empty(); }
    std::string_view take(std::size_t n) {
        if (!ok_ || bytes_.size() < n) {
            ok_ = false;
            return {};
        }
        std::string_view s = bytes_.substr(0, n);
        bytes_.remove_prefix(n);
        return s;
    }
    std::uint64_t u(int size) {
        std::string_view s = take(static_cast<std::size_t>(size));
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
            v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(s[i])) << (8 * i);
        return v;
    }
    void floats(std::vector<float>& out, std::size_t n) {
        std::string_view s = take(n * 4);
        if (!ok_) return;
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t v = 0;
            for (std::size_t b = 0; b < 4; ++b)
                v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[4 * i + b])) << (8 * b);
            out[i] = std::bit_cast<float>(v);
        }
    }

  private:
    std::string_view bytes_;
    bool ok_ = true;
};

std::string withHeader(const Digest& key, PayloadKind kind, const std::string& payload) {
    std::string out(kMagic);
    putU32(out, kCacheFormat);
    putU32(out, static_cast<std::uint32_t>(kind));
    putBytes(out, key.data(), key.size());
    putU64(out, payload.size());
    const Digest checksum = sha256(payload);
    putBytes(out, checksum.data(), checksum.size());
    return out + payload;
}

// The payload of an entry whose header matches the key and kind and whose checksum holds.
std::optional<std::string_view> payloadOf(std::string_view entry, const Digest& key,
                                          PayloadKind kind) {
    Reader r(entry);
    if (r.take(kMagic.size()) != kMagic) return std::nullopt;
    if (r.u(4) != kCacheFormat || r.u(4) != static_cast<std::uint32_t>(kind)) return std::nullopt;
    std::string_view filedKey = r.take(key.size());
    if (!r.ok() || std::memcmp(filedKey.data(), key.data(), key.size()) != 0) return std::nullopt;
    const std::uint64_t size = r.u(8);
    std::string_view checksum = r.take(32);
    if (!r.ok() || entry.size() != kHeaderSize + size) return std::nullopt;
    std::string_view payload = entry.substr(kHeaderSize);
    const Digest actual = sha256(payload);
    if (std::memcmp(checksum.data(), actual.data(), actual.size()) != 0) return std::nullopt;
    return payload;
}

// The payload of an entry of this kind under this key, read past its width and height, which
// it sets if both lie in 1..kMaxSide; and the number of pixels they make.
struct Pixels {
    Reader rest;
    std::size_t count;
};
std::optional<Pixels> pixelsOf(std::string_view entry, const Digest& key, PayloadKind kind,
                               int& width, int& height) {
    std::optional<std::string_view> payload = payloadOf(entry, key, kind);
    if (!payload) return std::nullopt;
    Reader r(*payload);
    const auto w = static_cast<std::int64_t>(static_cast<std::int32_t>(r.u(4)));
    const auto h = static_cast<std::int64_t>(static_cast<std::int32_t>(r.u(4)));
    if (!r.ok() || w < 1 || h < 1 || w > kMaxSide || h > kMaxSide) return std::nullopt;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return Pixels{r, static_cast<std::size_t>(w * h)};
}

void putSize(std::string& out, int width, int height) {
    putU32(out, static_cast<std::uint32_t>(width));
    putU32(out, static_cast<std::uint32_t>(height));
}

}  // namespace

std::string encodeEntry(const Digest& key, const Image& image) {
    std::string payload;
    putSize(payload, image.width, image.height);
    putBytes(payload, image.rgba.data(), image.rgba.size());
    return withHeader(key, PayloadKind::image, payload);
}

std::string encodeEntry(const Digest& key, const BandImage& band) {
    std::string payload;
    payload.reserve(8 + band.size() * (3 * 16 + 2));
    putSize(payload, band.width, band.height);
    putFloats(payload, band.nominal);
    putFloats(payload, band.lo);
    putFloats(payload, band.hi);
    putBytes(payload, band.widest.data(), band.widest.size());
    putBytes(payload, band.coverageAmbiguous.data(), band.coverageAmbiguous.size());
    return withHeader(key, PayloadKind::band, payload);
}

std::string encodeEntry(const Digest& key, const CoverageRegions& regions) {
    std::string payload;
    putSize(payload, regions.width, regions.height);
    putBytes(payload, regions.region.data(), regions.region.size());
    return withHeader(key, PayloadKind::regions, payload);
}

std::optional<Image> decodeImageEntry(std::string_view entry, const Digest& key) {
    Image image;
    std::optional<Pixels> p = pixelsOf(entry, key, PayloadKind::image, image.width, image.height);
    if (!p) return std::nullopt;
    auto& [r, n] = *p;
    std::string_view rgba = r.take(n * 4);
    if (!r.atEnd()) return std::nullopt;
    image.rgba.assign(rgba.begin(), rgba.end());
    return image;
}

std::optional<BandImage> decodeBandEntry(std::string_view entry, const Digest& key) {
    BandImage band;
    std::optional<Pixels> p = pixelsOf(entry, key, PayloadKind::band, band.width, band.height);
    if (!p) return std::nullopt;
    auto& [r, n] = *p;
    r.floats(band.nominal, n * 4);
    r.floats(band.lo, n * 4);
    r.floats(band.hi, n * 4);
    std::string_view widest = r.take(n);
    std::string_view ambiguous = r.take(n);
    if (!r.atEnd()) return std::nullopt;
    for (char c : widest) {
        const auto cause = static_cast<std::uint8_t>(c);
        if (cause > static_cast<std::uint8_t>(Cause::texture)) return std::nullopt;
        band.widest.push_back(static_cast<Cause>(cause));
    }
    for (char c : ambiguous) {
        if (c != 0 && c != 1) return std::nullopt;
        band.coverageAmbiguous.push_back(static_cast<std::uint8_t>(c));
    }
    return band;
}

std::optional<CoverageRegions> decodeRegionsEntry(std::string_view entry, const Digest& key) {
    CoverageRegions regions;
    std::optional<Pixels> p =
        pixelsOf(entry, key, PayloadKind::regions, regions.width, regions.height);
    if (!p) return std::nullopt;
    auto& [r, n] = *p;
    std::string_view bytes = r.take(n);
    if (!r.atEnd()) return std::nullopt;
    regions.region.reserve(n);
    for (char c : bytes) {
        const auto region = static_cast<std::uint8_t>(c);
        if (region > static_cast<std::uint8_t>(Region::silhouette)) return std::nullopt;
        regions.region.push_back(static_cast<Region>(region));
    }
    return regions;
}

}  // namespace shadecheck
