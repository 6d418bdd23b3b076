// The fixture and scenes of the GL backends' known-answer tests (test_gl_backend.cpp,
// test_gl_texturing.cpp): one backend a test, gl-llvmpipe, gl-softpipe (OSMesa) or gl-zink
// (EGL), and quads simple enough that the expected pixels can be worked out by hand.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "egl_backend.h"
#include "geometry.h"
#include "osmesa_backend.h"
#include "texture.h"

namespace shadecheck::gl_test {

// Six vertices, two counter-clockwise triangles, covering [x0, x1] x [y0, y1] at height z,
// facing +z, with one color.
inline void addQuad(SceneGeometry& geometry, std::size_t objectIndex, float x0, float y0, float x1,
                    float y1, float z, const std::array<float, 4>& color) {
    Draw draw;
    draw.firstVertex = geometry.vertices.size();
    draw.vertexCount = 6;
    draw.objectIndex = objectIndex;
    const float corners[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
    for (const auto& corner : corners) {
        Vertex v{};
        v.position[0] = corner[0];
        v.position[1] = corner[1];
        v.position[2] = z;
        v.normal[2] = 1.0f;
        v.texcoord[0] = (corner[0] - x0) / (x1 - x0);
        v.texcoord[1] = (corner[1] - y0) / (y1 - y0);
        for (int i = 0; i < 4; ++i) v.color[i] = color[i];
        geometry.vertices.push_back(v);
    }
    geometry.draws.push_back(draw);
}

// The default camera: glOrtho(-1, 1, -1, 1, -1, 1) looking down -z from the origin, so
// world x, y in [-1, 1] fill the viewport.
inline Case orthoCase(int width, int height) {
    Case c;
    c.id = "test";
    c.width = width;
    c.height = height;
    c.background = {0.0, 0.0, 0.0, 1.0};
    c.objects.push_back(Object{});
    return c;
}

// A light that shines along -z in eye space, from (0, 0, 1, 0): directional, so att = 1, and
// spot = 1 with the default cutoff of 180.
inline Light whiteDirectionalLight() {
    Light light;
    light.space = LightSpace::eye;
    light.position = {0.0, 0.0, 1.0, 0.0};
    light.ambient = {0.0, 0.0, 0.0, 1.0};
    light.diffuse = {1.0, 1.0, 1.0, 1.0};
    light.specular = {0.0, 0.0, 0.0, 1.0};
    return light;
}

// Every pixel in rows [rowBegin, rowEnd) and columns [colBegin, colEnd) is within
// `toleranceLsb` of `expected` (8-bit units, maybe fractional: the unrounded value).
inline ::testing::AssertionResult pixelsNear(const Image& image, int colBegin, int colEnd,
                                             int rowBegin, int rowEnd,
                                             const std::array<double, 4>& expected,
                                             double toleranceLsb) {
    for (int y = rowBegin; y < rowEnd; ++y)
        for (int x = colBegin; x < colEnd; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            for (int i = 0; i < 4; ++i)
                if (std::abs(p[i] - expected[i]) > toleranceLsb)
                    return ::testing::AssertionFailure()
                           << "pixel (" << x << ", " << y << ") is (" << int{p[0]} << ", "
                           << int{p[1]} << ", " << int{p[2]} << ", " << int{p[3]} << "), channel "
                           << i << " should be " << expected[i] << " +- " << toleranceLsb;
        }
    return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult allPixelsAre(const Image& image,
                                               const std::array<double, 4>& expected,
                                               double toleranceLsb = 0.0) {
    return pixelsNear(image, 0, image.width, 0, image.height, expected, toleranceLsb);
}

// A 2x2 RGB texture, (i, j) = (0, 0), (1, 0), (0, 1), (1, 1); row 0 is t = 0, the bottom.
inline const std::array<std::array<int, 3>, 4> kTexels = {
    {{0, 255, 30}, {255, 0, 200}, {255, 255, 0}, {0, 60, 255}}};

inline Texture twoByTwoTexture(TextureFilter filter, int alignment) {
    Texture tex;
    tex.width = tex.height = 2;
    tex.format = TexelFormat::rgb;
    tex.unpackAlignment = alignment;
    tex.minFilter = tex.magFilter = filter;
    tex.wrapS = tex.wrapT = TextureWrap::clampToEdge;
    tex.image.width = tex.image.height = 2;
    tex.image.format = TexelFormat::rgb;
    for (const auto& texel : kTexels)
        for (int v : texel) tex.image.texels.push_back(static_cast<std::uint8_t>(v));
    return tex;
}

// One object with `tex`, filling a size x size viewport.
inline Case texturedCase(int size, const Texture& tex) {
    Case c = orthoCase(size, size);
    c.objects[0].texture = tex;
    return c;
}

// One GL backend a test, named by its driver (the test's parameter).
class GlDriver : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        auto started =
            GetParam() == "zink" ? createEglZinkBackend() : createOsmesaBackend(GetParam());
        ASSERT_TRUE(started.ok()) << started.error().message;
        backend_ = std::move(started.value());
    }

    Image render(const Case& c, const SceneGeometry& geometry) {
        auto image = backend_->render(c, geometry);
        EXPECT_TRUE(image.ok()) << image.error().message;
        return image.ok() ? std::move(image.value()) : Image{};
    }

    std::unique_ptr<Backend> backend_;
};

}  // namespace shadecheck::gl_test
