// Known-answer tests of the GL backends' texturing (GL 2.1 sections 3.8.8, 3.8.9, 3.8.13) on
// every GL driver and both of its paths' shared upload (gl_texture.h): lighting off, the quad
// filling the viewport with s = x_window / width and t = y_window / height. The drivers are
// instantiated by test_gl_backend.cpp (one executable); each test runs in its own process.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "gl_driver_fixture.h"
#include "texture.h"

namespace shadecheck::gl_test {
namespace {

// The texel (i, j) in 8-bit units, opaque.
std::array<double, 4> texel(int i, int j) {
    const auto& t = kTexels[static_cast<std::size_t>(j * 2 + i)];
    return {double(t[0]), double(t[1]), double(t[2]), 255.0};
}

// The four quadrants of a size x size image: quadrant (i, j) is texel (i, j) under NEAREST
// magnification (u = 2 (x + 1/2) / size never reaches the boundary u = 1 at a pixel center).
// Image rows count from the top, t from the bottom.
::testing::AssertionResult quadrantsAre(const Image& image, int size,
                                        const std::function<std::array<double, 4>(int, int)>& f,
                                        double toleranceLsb) {
    const int h = size / 2;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            auto r = pixelsNear(image, i * h, (i + 1) * h, (1 - j) * h, (2 - j) * h, f(i, j),
                                toleranceLsb);
            if (!r) return r << " (quadrant " << i << ", " << j << ")";
        }
    return ::testing::AssertionSuccess();
}

// NEAREST, each quadrant its texel exactly, whatever GL_UNPACK_ALIGNMENT the rows come with:
// with 4 (or 8) each 6-byte RGB row is padded to 8 bytes, with 1 and 2 it is not.
TEST_P(GlDriver, NearestMagnificationShowsEachTexel) {
    for (int alignment : {1, 2, 4, 8}) {
        const Case c = texturedCase(16, twoByTwoTexture(TextureFilter::nearest, alignment));
        SceneGeometry geometry;
        addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f});
        EXPECT_TRUE(quadrantsAre(render(c, geometry), 16, texel, 0.0)) << "alignment " << alignment;
    }
}

// LINEAR, size x size pixels over 2x2 texels: u = 2 (x + 1/2) / size, alpha = u - 1/2
// clamped to [0, 1] (CLAMP_TO_EDGE), the same in y with beta, and equation 3.26. llvmpipe's
// filter weights have 8 fraction bits (platform-notes.md: up to ~1.3 LSB off), so 2 LSB are
// allowed; the largest error is printed. At size 16 every alpha is a multiple of 1/16, exact
// in 8 bits; 50 and 97 give weights that 8 bits cannot hold.
//   Each value must also lie in the band of sampleTextureBand at 8 subtexel bits, widened to
// the neighbouring integers (the UNORM8 conversion), with s and t off by up to 1/256 pixel
// (vertex snapping) plus float32 interpolation.
TEST_P(GlDriver, LinearMagnificationIsBilinear) {
    const std::array<std::pair<int, int>, 4> runs = {{{16, 1}, {16, 4}, {50, 4}, {97, 1}}};
    for (const auto& [size, alignment] : runs) {
        const Texture tex = twoByTwoTexture(TextureFilter::linear, alignment);
        const Case c = texturedCase(size, tex);
        SceneGeometry geometry;
        addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f});
        const Image image = render(c, geometry);
        ASSERT_EQ(image.width, size);
        const double coordError = 1.0 / (256.0 * size) + 1e-6;
        double maxError = 0.0;
        int outsideBand = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double u = 2.0 * (x + 0.5) / size, v = 2.0 * (y + 0.5) / size;
                const double a = std::clamp(u - 0.5, 0.0, 1.0);
                const double b = std::clamp(v - 0.5, 0.0, 1.0);
                std::array<double, 4> expected{};
                for (int ch = 0; ch < 4; ++ch)
                    expected[ch] = (1 - a) * (1 - b) * texel(0, 0)[ch] +
                                   a * (1 - b) * texel(1, 0)[ch] + (1 - a) * b * texel(0, 1)[ch] +
                                   a * b * texel(1, 1)[ch];
                const std::uint8_t* p = image.pixel(x, size - 1 - y);
                for (int ch = 0; ch < 4; ++ch)
                    maxError = std::max(maxError, std::abs(p[ch] - expected[ch]));
                EXPECT_TRUE(pixelsNear(image, x, x + 1, size - 1 - y, size - y, expected, 2.0));

                const TexelBand band = sampleTextureBand(tex, u / 2, v / 2, coordError, coordError,
                                                         2.0 / size, {8, 0});
                for (int ch = 0; ch < 4; ++ch)
                    if (p[ch] < std::floor(band.lo[ch] * 255 - 1e-9) ||
                        p[ch] > std::ceil(band.hi[ch] * 255 + 1e-9))
                        ++outsideBand;
            }
        EXPECT_EQ(outsideBand, 0) << "size " << size;
        std::printf("%s: bilinear magnification %dx%d, alignment %d: max error %.3f LSB\n",
                    GetParam().c_str(), size, size, alignment, maxError);
        RecordProperty("max_bilinear_error_lsb_" + std::to_string(size), std::to_string(maxError));
    }
}

// MODULATE (table 3.21, RGB): C = Cf Ct, A = Af. A vertex color of one half halves every
// texel; alpha is the fragment's. REPLACE: C = Ct, A = Af, the vertex color unseen.
TEST_P(GlDriver, TextureEnvironmentModulateAndReplace) {
    Case c = texturedCase(16, twoByTwoTexture(TextureFilter::nearest, 4));
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.5f, 0.5f, 0.5f, 0.75f});
    auto halved = [](int i, int j) {
        std::array<double, 4> t = texel(i, j);
        return std::array<double, 4>{t[0] / 2, t[1] / 2, t[2] / 2, 0.75 * 255};
    };
    EXPECT_TRUE(quadrantsAre(render(c, geometry), 16, halved, 1.0)) << "modulate";

    c.objects[0].texture->envMode = TextureEnvMode::replace;
    auto replaced = [](int i, int j) {
        std::array<double, 4> t = texel(i, j);
        return std::array<double, 4>{t[0], t[1], t[2], 0.75 * 255};
    };
    EXPECT_TRUE(quadrantsAre(render(c, geometry), 16, replaced, 0.5)) << "replace";
}

// RGBA: MODULATE multiplies alpha too (A = Af At), REPLACE takes the texel's (A = At).
TEST_P(GlDriver, RgbaTextureAlpha) {
    Texture tex;
    tex.format = TexelFormat::rgba;
    tex.minFilter = tex.magFilter = TextureFilter::nearest;
    tex.image.width = tex.image.height = 1;
    tex.image.format = TexelFormat::rgba;
    tex.image.texels = {200, 100, 50, 102};
    Case c = texturedCase(8, tex);
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {1.0f, 0.5f, 1.0f, 0.5f});
    EXPECT_TRUE(allPixelsAre(render(c, geometry), {200, 50, 50, 51}, 1.0)) << "modulate";
    c.objects[0].texture->envMode = TextureEnvMode::replace;
    EXPECT_TRUE(allPixelsAre(render(c, geometry), {200, 100, 50, 102}, 0.5)) << "replace";
}

// A texture binds for its own object's draw only: an untextured object drawn after it in the
// same case, and the next case, show their plain color.
TEST_P(GlDriver, TexturesDoNotLeakBetweenDrawsOrCases) {
    Case c = texturedCase(16, twoByTwoTexture(TextureFilter::nearest, 1));
    c.objects.push_back(Object{});  // object 1: untextured
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 0.0f, 1.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f});
    addQuad(geometry, 1, 0.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.25f, 0.5f, 0.75f, 1.0f});
    const Image image = render(c, geometry);
    EXPECT_TRUE(pixelsNear(image, 8, 16, 0, 16, {64, 128, 191, 255}, 0.0)) << "object 1";
    // Object 0's s runs 0 to 1 over its own half: texel column 0 in pixels 0-3, 1 in 4-7.
    EXPECT_TRUE(pixelsNear(image, 0, 4, 8, 16, texel(0, 0), 0.0)) << "object 0";
    EXPECT_TRUE(pixelsNear(image, 4, 8, 0, 8, texel(1, 1), 0.0)) << "object 0";

    Case plain = orthoCase(16, 16);
    SceneGeometry quad;
    addQuad(quad, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.25f, 0.5f, 0.75f, 1.0f});
    EXPECT_TRUE(allPixelsAre(render(plain, quad), {64, 128, 191, 255})) << "next case";
}

// A texture without texels (loadTextures not run), or with a bad alignment, is an Error.
TEST_P(GlDriver, RejectsTexturesItCannotUpload) {
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f});
    Case c = texturedCase(8, Texture{});
    auto empty = backend_->render(c, geometry);
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("no texels"), std::string::npos) << empty.error().message;
    c.objects[0].texture = twoByTwoTexture(TextureFilter::nearest, 3);
    EXPECT_FALSE(backend_->render(c, geometry).ok());
    c.objects[0].texture = twoByTwoTexture(TextureFilter::nearest, 4);
    c.objects[0].texture->image.texels.pop_back();
    EXPECT_FALSE(backend_->render(c, geometry).ok());
}

}  // namespace
}  // namespace shadecheck::gl_test
