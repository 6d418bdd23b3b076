// The one drawability check of the driver backends (backends/drawability.h): each limit and
// each malformed piece of a case is a reason naming it, with the backend's own limit names;
// a well-formed case passes. No GPU, no backend started.
#include "drawability.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace shadecheck {
namespace {

DrawLimits smallLimits() {
    DrawLimits limits;
    limits.maxWidth = 16;
    limits.maxHeight = 8;
    limits.maxTextureSize = 4;
    limits.textureSizeName = "maxImageDimension2D";
    limits.maxLights = 2;
    limits.lightsName = "the shaders'";
    limits.maxVertices = 6;
    limits.drawCallName = "vkCmdDraw";
    return limits;
}

// A 4x4 RGB texture with every texel present, rows packed for alignment 1.
Texture texture4x4() {
    Texture tex;
    tex.format = TexelFormat::rgb;
    tex.unpackAlignment = 1;
    tex.image.width = tex.image.height = 4;
    tex.image.format = TexelFormat::rgb;
    tex.image.texels.assign(4 * 4 * 3, std::uint8_t{7});
    return tex;
}

// An 8x8 case of one textured object and one draw of two triangles.
struct Scene {
    Case c;
    SceneGeometry geometry;
    Scene() {
        c.width = c.height = 8;
        c.objects.push_back(Object{});
        c.objects[0].texture = texture4x4();
        geometry.vertices.resize(6);
        geometry.draws.push_back(Draw{0, 6, 0});
    }
};

// The reason `scene` fails with, "" when it passes.
std::string reason(const Scene& scene, const DrawLimits& limits = smallLimits()) {
    Result<void> r = checkDrawable(scene.c, scene.geometry, limits);
    return r ? std::string() : r.error().message;
}

TEST(CheckDrawable, AWellFormedCaseWithinTheLimitsPasses) {
    EXPECT_EQ(reason(Scene{}), "");
}

TEST(CheckDrawable, TheImageSizeIsWithinOneByOneAndTheLimits) {
    Scene wide;
    wide.c.width = 17;
    EXPECT_EQ(reason(wide), "image size 17x8 is outside 1x1 to 16x8");
    Scene empty;
    empty.c.height = 0;
    EXPECT_EQ(reason(empty), "image size 8x0 is outside 1x1 to 16x8");
}

TEST(CheckDrawable, LightsAndVerticesAreWithinTheBackendsLimitsByTheirNames) {
    Scene lights;
    lights.c.lights.resize(3);
    EXPECT_EQ(reason(lights), "3 lights, more than the shaders' 2");
    Scene vertices;
    vertices.geometry.vertices.resize(9);
    EXPECT_EQ(reason(vertices), "too many vertices for vkCmdDraw");
}

TEST(CheckDrawable, EachDrawNamesAnObjectAndWholeTrianglesInTheList) {
    Scene object;
    object.geometry.draws[0].objectIndex = 1;
    EXPECT_EQ(reason(object), "draw 0: object 1 does not exist");
    Scene partial;
    partial.geometry.draws[0].vertexCount = 4;
    EXPECT_EQ(reason(partial), "draw 0: 4 vertices, not whole triangles");
    Scene past;
    past.geometry.draws[0].firstVertex = 3;
    EXPECT_EQ(reason(past), "draw 0: vertices past the end of the vertex list");
}

TEST(CheckDrawable, ATextureIsPresentWithinTheLimitOfItsSizeAndFormat) {
    Scene none;
    none.c.objects[0].texture = Texture{};
    EXPECT_EQ(reason(none), "object 0: texture has no texels (loadTextures fills them)");
    DrawLimits three = smallLimits();
    three.maxTextureSize = 3;
    EXPECT_EQ(reason(Scene{}, three), "object 0: texture size 4x4 exceeds maxImageDimension2D 3");
    Scene shortTexels;
    shortTexels.c.objects[0].texture->image.texels.pop_back();
    EXPECT_EQ(reason(shortTexels), "object 0: texture holds 47 bytes, not the 48 of its size");
    Scene format;
    format.c.objects[0].texture->format = TexelFormat::rgba;
    EXPECT_EQ(reason(format), "object 0: texture image format differs from the texture's");
    Scene alignment;
    alignment.c.objects[0].texture->unpackAlignment = 3;
    EXPECT_EQ(reason(alignment), "object 0: unpack alignment 3 is not 1, 2, 4 or 8");
    Scene normalMap;
    normalMap.c.objects[0].normalMap = Texture{};
    EXPECT_EQ(reason(normalMap),
              "object 0: normal map: texture has no texels (loadTextures fills them)");
}

}  // namespace
}  // namespace shadecheck
