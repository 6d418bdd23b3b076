#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>

namespace shadecheck {

Result<Image> readPng(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Error{path + ": " + OIIO::geterror()};
    const OIIO::ImageSpec& spec = in->spec();
    Image image(spec.width, spec.height);
    // Read RGBA whatever the file holds: missing channels are filled (alpha 1).
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(spec.width) * spec.height *
                                  spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        return Error{path + ": " + in->geterror()};
    // Grey, grey + alpha, RGB or RGBA: a missing alpha is opaque.
    const int n = spec.nchannels;
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
        const std::uint8_t* src = &raw[p * n];
        std::uint8_t* dst = &image.rgba[p * 4];
        for (int ch = 0; ch < 3; ++ch) dst[ch] = n >= 3 ? src[ch] : src[0];
        dst[3] = n == 2 ? src[1] : n >= 4 ? src[3] : 255;
    }
    return image;
}
Result<bool> writePng(const std::string& path, const Image& image) {
    std::string tmp = path + ".tmp";
    {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) return Error{path + ": " + OIIO::geterror()};
        OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
        // The format is chosen by the final name; the data goes to the temporary file.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        if (!out->open(tmp, spec)) return Error{path + ": " + out->geterror()};
        if (!out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data()) || !out->close()) {
            std::filesystem::remove(tmp);
            return Error{path + ": " + out->geterror()};
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return Error{path + ": " + ec.message()};
    return true;
}

}  // namespace shadecheck
