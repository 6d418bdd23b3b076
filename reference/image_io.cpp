#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <optional>
#include <utility>

#include "texture.h"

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

namespace {

// A PNG as texels in `format`: grey is replicated, a missing alpha is opaque, RGB drops
// alpha; row 0 of the result is the picture's bottom row (t = 0). The values are the file's
// own: OpenImageIO premultiplies color by alpha on reading unless asked not to, and GL takes
// texels as given (glTexImage2D does no premultiplication), so this asks.
Result<TexelImage> readTexels(const std::string& path, TexelFormat format) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) return Error{path + ": " + OIIO::geterror()};
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1)
        return Error{path + ": the image is empty"};
    const auto n = static_cast<std::size_t>(spec.nchannels);
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(spec.width) * spec.height * n);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        return Error{path + ": " + in->geterror()};

    TexelImage texels;
    texels.width = spec.width;
    texels.height = spec.height;
    texels.format = format;
    const auto channels = static_cast<std::size_t>(texels.channels());
    texels.texels.resize(static_cast<std::size_t>(spec.width) * spec.height * channels);
    for (int j = 0; j < spec.height; ++j)
        for (int i = 0; i < spec.width; ++i) {
            // Texel row j is the picture's row height - 1 - j (rows stored top first).
            const std::uint8_t* src =
                &raw[(static_cast<std::size_t>(spec.height - 1 - j) * spec.width + i) * n];
            std::uint8_t* dst =
                &texels.texels[(static_cast<std::size_t>(j) * spec.width + i) * channels];
            for (std::size_t ch = 0; ch < 3; ++ch) dst[ch] = n >= 3 ? src[ch] : src[0];
            if (channels == 4) dst[3] = n == 2 ? src[1] : n >= 4 ? src[3] : 255;
        }
    return texels;
}

std::optional<Error> loadTexture(Texture& tex, const std::filesystem::path& caseDir,
                                 const std::string& what) {
    if (const auto* file = std::get_if<FileImage>(&tex.source)) {
        auto texels = readTexels((caseDir / file->path).string(), tex.format);
        if (!texels) return Error{what + ": " + texels.error().message};
        tex.image = std::move(texels.value());
        return std::nullopt;
    }
    if (tex.width < 1 || tex.height < 1)
        return Error{what + ": size " + std::to_string(tex.width) + "x" +
                     std::to_string(tex.height) + " is below 1x1"};
    tex.image = generateTexels(tex);
    return std::nullopt;
}

}  // namespace

Result<bool> loadTextures(Case& c) {
    const std::filesystem::path caseDir = std::filesystem::path(c.path).parent_path();
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
        Object& object = c.objects[i];
        const std::string which = c.path + ": object " + std::to_string(i);
        if (object.texture)
            if (auto error = loadTexture(*object.texture, caseDir, which + " texture"))
                return *error;
        if (object.normalMap)
            if (auto error = loadTexture(*object.normalMap, caseDir, which + " normal map"))
                return *error;
    }
    return true;
}

}  // namespace shadecheck
