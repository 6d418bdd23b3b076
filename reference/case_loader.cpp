#include "case_loader.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "case_parser.h"
#include "image_io.h"
#include "texture.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

// A PNG as texels in `format` (RGB drops alpha); row 0 of the result is the picture's
// bottom row (t = 0), since images store the top row first.
Result<TexelImage> readTexels(const std::string& path, TexelFormat format) {
    Result<Image> image = readPng(path, maxTextureSide);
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

// An absolute path without "." or ".." and symbolic links resolved where the file system has
// them; no trailing separator.
Result<fs::path> resolved(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(p.empty() ? fs::path(".") : p, ec);
    if (ec) return Error{ec.message()};
    return r.has_filename() ? r : r.parent_path();
}

// Whether `file` lies below `root`, component by component (both resolved).
bool isBelow(const fs::path& file, const fs::path& root) {
    auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
    return r == root.end() && f != file.end();
}

// The file a FileImage names: `written` relative to the case file's folder, inside the
// tree unless access allows any path. The path is checked as written first, then with its
// links followed, and both give one message: it tells nothing of what lies outside.
Result<std::string> texturePath(const std::string& written, const Case& c,
                                const TextureAccess& access) {
    Result<fs::path> folder = resolved(fs::path(c.path).parent_path());
    if (!folder) return folder.error();
    const fs::path file = (*folder / written).lexically_normal();
    if (access.allowOutside) return file.string();
    Result<fs::path> root = access.casesRoot.empty() ? folder : resolved(access.casesRoot);
    if (!root) return root.error();
    const Error outside{"the file lies outside the cases folder " + root->string() +
                        " (--allow-textures-outside-cases admits it)"};
    if (!isBelow(file, *root)) return outside;
    Result<fs::path> target = resolved(file);
    if (!target) return target.error();
    if (!isBelow(*target, *root)) return outside;
    return target->string();
}

// One texture of `c`'s object: read from its file or generated. An Error is placed at the
// texture's path in the case file and names the object and the path as written.
Result<void> loadTexture(Texture& tex, const Case& c, const std::string& what,
                         const TextureAccess& access) {
    if (const auto* file = std::get_if<FileImage>(&tex.source)) {
        const SourceLocation where =
            file->where.file.empty() ? SourceLocation{c.path} : file->where;
        const std::string prefix = what + " '" + file->path + "': ";
        Result<std::string> path = texturePath(file->path, c, access);
        if (!path) return Error{prefix + path.error().message, where};
        auto texels = readTexels(*path, tex.format);
        if (!texels) return Error{prefix + texels.error().message, where};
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

Result<void> loadTextures(Case& c, const TextureAccess& access) {
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
        Object& object = c.objects[i];
        const std::string which = "object " + std::to_string(i);
        if (object.texture)
            if (Result<void> r = loadTexture(*object.texture, c, which + " texture", access); !r)
                return r;
        if (object.normalMap)
            if (Result<void> r = loadTexture(*object.normalMap, c, which + " normal map", access);
                !r)
                return r;
    }
    return {};
}

Result<Case> loadCase(const std::string& path, const std::string& id, const TextureAccess& access) {
    Result<Case> c = parseCaseFile(path, id);
    if (!c) return c;
    Result<void> textures = loadTextures(*c, access);
    if (!textures) return textures.error();
    return c;
}

}  // namespace shadecheck
