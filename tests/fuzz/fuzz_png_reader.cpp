// libFuzzer target: decodePng, what readPng does with a texture file's bytes, on any bytes.
// Beyond "no crash, no leak": an image it returns is the size its header gave, within the
// limit, and 8-bit RGBA; an error has a message and names the file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    constexpr int maxSide = 64;  // as a case's limit would, so that no input allocates much
    const std::vector<unsigned char> bytes(data, data + size);
    shadecheck::Result<shadecheck::Image> image = shadecheck::decodePng(bytes, maxSide, "t.png");
    if (!image) {
        if (image.error().message.empty() || !image.error().location ||
            image.error().location->file != "t.png")
            __builtin_trap();
        return 0;
    }
    const auto header = [&](std::size_t at) {
        return std::uint32_t{bytes[at]} << 24 | std::uint32_t{bytes[at + 1]} << 16 |
               std::uint32_t{bytes[at + 2]} << 8 | std::uint32_t{bytes[at + 3]};
    };
    if (image->width < 1 || image->width > maxSide || image->height < 1 ||
        image->height > maxSide || static_cast<std::uint32_t>(image->width) != header(16) ||
        static_cast<std::uint32_t>(image->height) != header(20) ||
        image->rgba.size() != static_cast<std::size_t>(image->width) * image->height * 4)
        __builtin_trap();
    return 0;
}
