#include "drawability.h"

#include "texture.h"

namespace shadecheck {
namespace {

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// Why `tex` cannot be uploaded as it is, if it cannot.
Result<void> checkTexture(const Texture& tex, const DrawLimits& limits) {
    const TexelImage& image = tex.image;
    if (image.width < 1 || image.height < 1)
        return Error{"texture has no texels (loadTextures fills them)"};
    if (image.width > limits.maxTextureSize || image.height > limits.maxTextureSize)
        return Error{"texture size " + sizeText(image.width, image.height) + " exceeds " +
                     limits.textureSizeName + " " + std::to_string(limits.maxTextureSize)};
    const std::size_t bytes = static_cast<std::size_t>(image.width) * image.height *
                              static_cast<std::size_t>(image.channels());
    if (image.texels.size() != bytes)
        return Error{"texture holds " + std::to_string(image.texels.size()) + " bytes, not the " +
                     std::to_string(bytes) + " of its size"};
    if (image.format != tex.format) return Error{"texture image format differs from the texture's"};
    const int a = tex.unpackAlignment;
    if (a != 1 && a != 2 && a != 4 && a != 8)
        return Error{"unpack alignment " + std::to_string(a) + " is not 1, 2, 4 or 8"};
    return {};
}

}  // namespace

Result<void> checkDrawable(const Case& c, const SceneGeometry& geometry, const DrawLimits& limits) {
    if (c.width < 1 || c.height < 1 || c.width > limits.maxWidth || c.height > limits.maxHeight)
        return Error{"image size " + sizeText(c.width, c.height) + " is outside 1x1 to " +
                     sizeText(limits.maxWidth, limits.maxHeight)};
    if (c.lights.size() > limits.maxLights)
        return Error{std::to_string(c.lights.size()) + " lights, more than " + limits.lightsName +
                     " " + std::to_string(limits.maxLights)};
    if (geometry.vertices.size() > limits.maxVertices)
        return Error{"too many vertices for " + limits.drawCallName};
    for (std::size_t i = 0; i < geometry.draws.size(); ++i) {
        const Draw& draw = geometry.draws[i];
        const std::string which = "draw " + std::to_string(i) + ": ";
        if (draw.objectIndex >= c.objects.size())
            return Error{which + "object " + std::to_string(draw.objectIndex) + " does not exist"};
        if (draw.vertexCount % 3 != 0)
            return Error{which + std::to_string(draw.vertexCount) +
                         " vertices, not whole triangles"};
        if (draw.firstVertex > geometry.vertices.size() ||
            draw.vertexCount > geometry.vertices.size() - draw.firstVertex)
            return Error{which + "vertices past the end of the vertex list"};
    }
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
        const std::string which = "object " + std::to_string(i) + ": ";
        if (const auto& tex = c.objects[i].texture)
            if (Result<void> r = checkTexture(*tex, limits); !r)
                return Error{which + r.error().message};
        if (const auto& map = c.objects[i].normalMap)
            if (Result<void> r = checkTexture(*map, limits); !r)
                return Error{which + "normal map: " + r.error().message};
    }
    return {};
}

}  // namespace shadecheck
