#include "content_hash.h"

#include <openssl/evp.h>

#include <bit>
#include <new>

namespace shadecheck {

struct ContentHash::State {
    EVP_MD_CTX* context = EVP_MD_CTX_new();
    ~State() { EVP_MD_CTX_free(context); }
};

std::string hexDigest(const Digest& d) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string s;
    for (std::uint8_t b : d) {
        s += kHex[b >> 4];
        s += kHex[b & 15];
    }
    return s;
}

Digest sha256(std::string_view bytes) {
    Digest d{};
    unsigned int size = 0;
    EVP_Digest(bytes.data(), bytes.size(), d.data(), &size, EVP_sha256(), nullptr);
    return d;
}

// An allocation failure of OpenSSL's is one of memory, as std::bad_alloc is for new.
ContentHash::ContentHash() : state_(std::make_unique<State>()) {
    if (!state_->context || EVP_DigestInit_ex(state_->context, EVP_sha256(), nullptr) != 1)
        throw std::bad_alloc();
}
ContentHash::~ContentHash() = default;

void ContentHash::update(const void* data, std::size_t size) {
    EVP_DigestUpdate(state_->context, data, size);
}

ContentHash& ContentHash::add(std::int64_t v) {
    std::uint8_t bytes[8];
    for (int i = 0; i < 8; ++i)
        bytes[i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i));
    update(bytes, sizeof bytes);
    return *this;
}

ContentHash& ContentHash::add(double v) {
    return add(std::bit_cast<std::int64_t>(v));
}

ContentHash& ContentHash::add(std::string_view bytes) {
    add(static_cast<std::int64_t>(bytes.size()));
    update(bytes.data(), bytes.size());
    return *this;
}

Digest ContentHash::finish() {
    Digest d{};
    unsigned int size = 0;
    EVP_DigestFinal_ex(state_->context, d.data(), &size);
    return d;
}

}  // namespace shadecheck
