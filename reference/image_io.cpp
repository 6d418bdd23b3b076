#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <utility>

namespace shadecheck {

// The file's own values: OpenImageIO premultiplies color by alpha on reading unless asked
// not to, and GL takes texels as given (glTexImage2D does no premultiplication).
Result<Image> readPng(const std::string& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) return Error{OIIO::geterror(), {path}};
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
        return Error{"the image is empty", {path}};
    Image image(spec.width, spec.height);
    const auto n = static_cast<std::size_t>(spec.nchannels);
    std::vector<std::uint8_t> raw(image.rgba.size() / 4 * n);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        return Error{in->geterror(), {path}};
    // Grey, grey + alpha, RGB or RGBA: grey is replicated, a missing alpha is opaque.
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
        const std::uint8_t* src = &raw[p * n];
        std::uint8_t* dst = &image.rgba[p * 4];
        for (std::size_t ch = 0; ch < 3; ++ch) dst[ch] = n >= 3 ? src[ch] : src[0];
        dst[3] = n == 2 ? src[1] : n >= 4 ? src[3] : 255;
    }
    return image;
}

namespace {

// Writes `pixels` (laid out as `spec` says) to `path` whole or not at all: to a temporary
// file first, renamed when complete. The format is chosen by the final name.
Result<void> writeWhole(const std::string& path, const OIIO::ImageSpec& spec, const void* pixels) {
    std::string tmp = path + ".tmp";
    {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) return Error{OIIO::geterror(), {path}};
        if (!out->open(tmp, spec)) return Error{out->geterror(), {path}};
        if (!out->write_image(spec.format, pixels) || !out->close()) {
            std::filesystem::remove(tmp);
            return Error{out->geterror(), {path}};
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return Error{ec.message(), {path}};
    return {};
}

}  // namespace

Result<void> writePng(const std::string& path, const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    return writeWhole(path, spec, image.rgba.data());
}

Result<void> writeExr(const std::string& path, int width, int height,
                      const std::vector<std::string>& channels, const std::vector<float>& values) {
    const auto n = static_cast<int>(channels.size());
    if (width < 1 || height < 1 || n < 1 ||
        values.size() !=
            static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels.size())
        return Error{std::to_string(values.size()) + " values for a " + std::to_string(width) +
                         "x" + std::to_string(height) + "x" + std::to_string(n) + " image",
                     {path}};
    OIIO::ImageSpec spec(width, height, n, OIIO::TypeDesc::FLOAT);
    spec.channelnames = channels;
    spec.alpha_channel = -1;  // no channel is alpha, whatever its name
    spec.attribute("compression", "zip");
    return writeWhole(path, spec, values.data());
}

Result<FloatImage> readExr(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Error{OIIO::geterror(), {path}};
    const OIIO::ImageSpec& spec = in->spec();
    FloatImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.channelnames;
    image.values.resize(static_cast<std::size_t>(spec.width) *
                        static_cast<std::size_t>(spec.height) *
                        static_cast<std::size_t>(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data()))
        return Error{in->geterror(), {path}};
    return image;
}

}  // namespace shadecheck
