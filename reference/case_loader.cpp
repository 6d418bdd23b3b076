#include "case_loader.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "case_parser.h"
#include "image_io.h"
#include "texture.h"

namespace shadecheck {

namespace {

// A PNG as texels in `format` (RGB drops alpha); row 0 of the result is the picture's
// bottom row (t = 0), since images store the top row first.
Result<TexelImage> readTexels(const std::string& path, TexelFormat format) {
    Result<Image> image = readPng(path);
    if (!image) return image.error();
    TexelImage texels;
    texels.width = image->width;
    texels.height = image->height;
    texels.format = format;
    const auto channels = static_cast<std::size_t>(texels.channels());
    texels.texels.resize(static_cast<std::size_t>(texels.width) * texels.height * channels);
    for (int j = 0; j < texels.height; ++j)
        for (int i = 0; i < texels.width; ++i) {
            const std::uint8_t* src = image->pixel(i, texels.height - 1 - j);
            std::uint8_t* dst =
                &texels.texels[(static_cast<std::size_t>(j) * texels.width + i) * channels];
            std::copy(src, src + channels, dst);
        }
    return texels;
}

// One texture of `c`'s object: read from its file (relative to the case's folder) or
// generated. An Error is placed in the case file and names the object and the image file.
Result<void> loadTexture(Texture& tex, const Case& c, const std::string& what) {
    if (const auto* file = std::get_if<FileImage>(&tex.source)) {
        auto texels = readTexels(
            (std::filesystem::path(c.path).parent_path() / file->path).string(), tex.format);
        if (!texels) return Error{what + ": " + formatError(texels.error()), {c.path}};
        tex.image = std::move(texels.value());
        return {};
    }
    if (tex.width < 1 || tex.height < 1)
        return Error{what + ": size " + std::to_string(tex.width) + "x" +
                         std::to_string(tex.height) + " is below 1x1",
                     {c.path}};
    tex.image = generateTexels(tex);
    return {};
}

}  // namespace

Result<void> loadTextures(Case& c) {
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
        Object& object = c.objects[i];
        const std::string which = "object " + std::to_string(i);
        if (object.texture)
            if (Result<void> r = loadTexture(*object.texture, c, which + " texture"); !r) return r;
        if (object.normalMap)
            if (Result<void> r = loadTexture(*object.normalMap, c, which + " normal map"); !r)
                return r;
    }
    return {};
}

Result<Case> loadCase(const std::string& path, const std::string& id) {
    Result<Case> c = parseCaseFile(path, id);
    if (!c) return c;
    Result<void> textures = loadTextures(*c);
    if (!textures) return textures.error();
    return c;
}

}  // namespace shadecheck
