// SHA-256 (FIPS 180-4, through OpenSSL's libcrypto) of a sequence of typed fields: what the
// reference cache keys its entries by and checks their contents with. Each field is written
// with its length, so that ("ab", "c") and ("a", "bc") hash differently.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace shadecheck {

using Digest = std::array<std::uint8_t, 32>;

// 64 lowercase hex digits.
std::string hexDigest(const Digest& d);

// The SHA-256 of bytes, whole.
Digest sha256(std::string_view bytes);

class ContentHash {
  public:
    ContentHash();
    ~ContentHash();
    ContentHash(const ContentHash&) = delete;
    ContentHash& operator=(const ContentHash&) = delete;

    // A field: its length, then its bytes.
    ContentHash& add(std::string_view bytes);
    ContentHash& add(std::int64_t v);  // 8 bytes, little endian
    ContentHash& add(double v);        // its IEEE 754 bits, as add(int64_t)
    ContentHash& add(int v) { return add(static_cast<std::int64_t>(v)); }
    ContentHash& add(const char* s) { return add(std::string_view(s)); }
    Digest finish();

  private:
    void update(const void* data, std::size_t size);
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace shadecheck
