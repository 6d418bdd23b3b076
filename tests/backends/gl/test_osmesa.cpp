// Known-answer tests of the GL backends, OSMesa (gl-llvmpipe, gl-softpipe) and EGL (gl-zink),
// which share their fixed-function drawing: scenes simple enough that the lighting equation
// (GL 2.1 section 2.14.1) can be worked out by hand, here in the comments.
//
// Mesa loads one Gallium driver per process, so each test must run in its own process: ctest
// does that (gtest_discover_tests). Run by hand, filter to one driver a run:
//   test_gl_osmesa --gtest_filter='*llvmpipe*:CreateOsmesaBackend.*'
//   test_gl_osmesa --gtest_filter='*softpipe*'
//   test_gl_osmesa --gtest_filter='*zink*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "egl_backend.h"
#include "osmesa_backend.h"
#include "texture.h"

namespace shadecheck {
namespace {

// Six vertices, two counter-clockwise triangles, covering [x0, x1] x [y0, y1] at height z,
// facing +z, with one color.
void addQuad(SceneGeometry& geometry, std::size_t objectIndex, float x0, float y0, float x1,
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
Case orthoCase(int width, int height) {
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
Light whiteDirectionalLight() {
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
::testing::AssertionResult pixelsNear(const Image& image, int colBegin, int colEnd, int rowBegin,
                                      int rowEnd, const std::array<double, 4>& expected,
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

::testing::AssertionResult allPixelsAre(const Image& image, const std::array<double, 4>& expected,
                                        double toleranceLsb = 0.0) {
    return pixelsNear(image, 0, image.width, 0, image.height, expected, toleranceLsb);
}

// An unknown driver name is an Error, and Mesa never sees it (it would crash on it).
TEST(CreateOsmesaBackend, RejectsUnknownDriver) {
    const char* before = std::getenv("GALLIUM_DRIVER");
    const std::optional<std::string> driverBefore =
        before ? std::optional<std::string>(before) : std::nullopt;
    for (const std::string name : {"nonsense", "", "LLVMPIPE", "zink", "llvmpipe "}) {
        auto backend = createOsmesaBackend(name);
        ASSERT_FALSE(backend.ok()) << "\"" << name << "\"";
        EXPECT_NE(backend.error().message.find("\"" + name + "\""), std::string::npos)
            << backend.error().message;
    }
    const char* after = std::getenv("GALLIUM_DRIVER");
    EXPECT_EQ(driverBefore, after ? std::optional<std::string>(after) : std::nullopt);
}

// A second driver in one process is an Error, not a backend mislabelled with the first.
TEST(CreateOsmesaBackend, RejectsASecondDriverInOneProcess) {
    auto first = createOsmesaBackend("llvmpipe");
    ASSERT_TRUE(first.ok()) << first.error().message;
    auto second = createOsmesaBackend("softpipe");
    ASSERT_FALSE(second.ok());
    EXPECT_NE(second.error().message.find("one Gallium driver per process"), std::string::npos)
        << second.error().message;
}

// gl-zink sets what zink over lavapipe needs before EGL starts, and removes its private
// XDG_RUNTIME_DIR once Mesa has started (it is needed only then; workers end with _exit).
TEST(CreateEglZinkBackend, SetsTheDriverEnvironment) {
    auto backend = createEglZinkBackend();
    ASSERT_TRUE(backend.ok()) << backend.error().message;
    EXPECT_EQ(backend.value()->describe().name, "gl-zink");
    const char* software = std::getenv("LIBGL_ALWAYS_SOFTWARE");
    const char* override = std::getenv("MESA_LOADER_DRIVER_OVERRIDE");
    const char* runtimeDir = std::getenv("XDG_RUNTIME_DIR");
    ASSERT_NE(software, nullptr);
    ASSERT_NE(override, nullptr);
    ASSERT_NE(runtimeDir, nullptr);
    EXPECT_STREQ(software, "1");
    EXPECT_STREQ(override, "zink");
    EXPECT_NE(std::string(runtimeDir).find("shadecheck-xdg-"), std::string::npos) << runtimeDir;
    EXPECT_EQ(access(runtimeDir, F_OK), -1) << runtimeDir << " was left behind";
}

// An OSMesa and an EGL context in one process share libglapi's current context: each backend
// makes its own current again before every case, so they can take turns.
TEST(CreateEglZinkBackend, TakesTurnsWithAnOsmesaContext) {
    auto llvmpipe = createOsmesaBackend("llvmpipe");
    ASSERT_TRUE(llvmpipe.ok()) << llvmpipe.error().message;
    auto zink = createEglZinkBackend();
    ASSERT_TRUE(zink.ok()) << zink.error().message;
    Case c = orthoCase(8, 6);
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.25f, 0.5f, 0.75f, 1.0f});
    for (Backend* backend : {zink->get(), llvmpipe->get(), zink->get(), llvmpipe->get()}) {
        auto image = backend->render(c, geometry);
        ASSERT_TRUE(image.ok()) << image.error().message;
        EXPECT_TRUE(allPixelsAre(*image, {64, 128, 191, 255})) << backend->describe().name;
    }
}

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

TEST_P(GlDriver, DescribesTheRequestedDriver) {
    const BackendInfo& info = backend_->describe();
    EXPECT_EQ(info.name, "gl-" + GetParam());
    EXPECT_EQ(info.api, "opengl");
    EXPECT_EQ(info.driver, GetParam());
    EXPECT_NE(info.renderer.find(GetParam()), std::string::npos) << info.renderer;
    EXPECT_NE(info.version.find("Compatibility Profile"), std::string::npos) << info.version;
    // GL 2.1 asks SUBPIXEL_BITS >= 4; llvmpipe snaps to 1/256 pixel. zink reports 4 though
    // lavapipe underneath snaps to 1/256 too: the profile takes what the driver claims.
    EXPECT_GE(info.precision.subpixelBits, 4);
    if (GetParam() == "llvmpipe") {
        EXPECT_EQ(info.precision.subpixelBits, 8);
    }
    EXPECT_EQ(info.precision.subtexelBits, 8);
    EXPECT_EQ(info.precision.colorBits, 8);
    EXPECT_EQ(info.precision.relativeError, 1e-5);
    EXPECT_EQ(info.precision.filteredValueBits, 8);
    const PrecisionProfile::Reasons& r = info.precision.reasons;
    EXPECT_NE(r.subpixel.find("GL_SUBPIXEL_BITS"), std::string::npos) << r.subpixel;
    for (const std::string* reason :
         {&r.subtexel, &r.filteredValue, &r.color, &r.relativeError, &r.provokingVertex})
        EXPECT_FALSE(reason->empty());
    EXPECT_NE(r.filteredValue.find("2.1.1"), std::string::npos) << r.filteredValue;
    EXPECT_EQ(backend_->unsupportedReason(Case{}), std::nullopt);
}

// Lighting off: the color array's color, converted to UNORM8 (GL 2.1 section 2.14.9).
TEST_P(GlDriver, UnlitQuadIsItsColor) {
    Case c = orthoCase(16, 12);
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.25f, 0.5f, 0.75f, 1.0f});
    // 0.25 * 255 = 63.75 -> 64; 0.5 * 255 = 127.5 -> 128 (a tie, rounded up as toUnorm8
    // does); 0.75 * 255 = 191.25 -> 191; 1 -> 255.
    const Image image = render(c, geometry);
    ASSERT_EQ(image.width, 16);
    ASSERT_EQ(image.height, 12);
    EXPECT_TRUE(allPixelsAre(image, {64, 128, 191, 255}));
}

// One directional eye-space light on a quad facing it:
//   c = e_m + a_m a_s + d_m d_0 (n . l) = 0 + (0, 0, 0)(0.2, 0.2, 0.2) + (0.5, 0.25, 1) * 1 * 1
//     = (0.5, 0.25, 1.0), alpha = d_m's alpha = 1;
// in 8-bit units (127.5, 63.75, 255, 255), allowed 1 LSB either way.
TEST_P(GlDriver, LitQuadUnderEyeLight) {
    Case c = orthoCase(16, 16);
    c.render.lighting = true;
    c.lightModel.ambient = {0.2, 0.2, 0.2, 1.0};
    c.lights.push_back(whiteDirectionalLight());
    Material& m = c.objects[0].material;
    m.ambient = {0.0, 0.0, 0.0, 1.0};
    m.diffuse = {0.5, 0.25, 1.0, 1.0};
    m.specular = {0.0, 0.0, 0.0, 1.0};
    m.emission = {0.0, 0.0, 0.0, 1.0};
    SceneGeometry geometry;
    // The vertex color (green) must not show: lighting replaces it.
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.0f, 1.0f, 0.0f, 1.0f});
    EXPECT_TRUE(allPixelsAre(render(c, geometry), {127.5, 63.75, 255.0, 255.0}, 1.0));
}

// The Image's row 0 is the top: a quad over world y in [0, 1] (window rows h/2 .. h-1 from
// the bottom) colors Image rows 0 .. h/2-1. The edge y = 0 lies between pixel centers.
TEST_P(GlDriver, RowZeroIsTheTopRow) {
    Case c = orthoCase(10, 8);
    c.background = {0.0, 0.0, 1.0, 1.0};
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, 0.0f, 1.0f, 1.0f, 0.0f, {1.0f, 0.0f, 0.0f, 1.0f});
    const Image image = render(c, geometry);
    ASSERT_EQ(image.height, 8);
    EXPECT_TRUE(pixelsNear(image, 0, 10, 0, 4, {255, 0, 0, 255}, 0.0)) << "top half";
    EXPECT_TRUE(pixelsNear(image, 0, 10, 4, 8, {0, 0, 255, 255}, 0.0)) << "bottom half";
}

// One backend renders cases of different sizes, and nothing of one case (a light, the depth
// buffer) survives into the next.
//   A: light 0 red, a_m = d_m = 1, a_s = 0.4: (0.4 + 1, 0.4, 0.4) clamped = (255, 102, 102).
//   B, C: no light: a_m a_s = 0.4 -> (102, 102, 102); were light 0 still on, red would be 255.
//   C: same size as A, depth test on, its quad behind A's (window z 0.75 against 0.25): it
//   shows only if the depth buffer was cleared.
TEST_P(GlDriver, ReusesTheContextWithoutLeakingState) {
    Material white;
    white.ambient = {1.0, 1.0, 1.0, 1.0};
    white.diffuse = {1.0, 1.0, 1.0, 1.0};

    Case a = orthoCase(32, 16);
    a.render.lighting = true;
    a.render.depthTest = true;
    a.lightModel.ambient = {0.4, 0.4, 0.4, 1.0};
    a.objects[0].material = white;
    Light red = whiteDirectionalLight();
    red.diffuse = {1.0, 0.0, 0.0, 1.0};
    a.lights.push_back(red);
    SceneGeometry nearQuad;  // eye z = 0.5: window z = (1 - 0.5) / 2 = 0.25
    addQuad(nearQuad, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.5f, {0.0f, 1.0f, 0.0f, 1.0f});

    Case b = a;
    b.lights.clear();
    b.width = 8;
    b.height = 24;
    Case c = b;
    c.width = 32;
    c.height = 16;
    SceneGeometry farQuad;  // eye z = -0.5: window z = 0.75
    addQuad(farQuad, 0, -1.0f, -1.0f, 1.0f, 1.0f, -0.5f, {0.0f, 1.0f, 0.0f, 1.0f});

    const Image first = render(a, nearQuad);
    EXPECT_TRUE(allPixelsAre(first, {255, 102, 102, 255}, 0.5));
    const Image smaller = render(b, nearQuad);
    ASSERT_EQ(smaller.width, 8);
    ASSERT_EQ(smaller.height, 24);
    EXPECT_TRUE(allPixelsAre(smaller, {102, 102, 102, 255}, 0.5));
    EXPECT_TRUE(allPixelsAre(render(c, farQuad), {102, 102, 102, 255}, 0.5));
    const Image again = render(a, nearQuad);
    EXPECT_EQ(again.rgba, first.rgba);
}

// Lecture section 6: the modelview at glLightfv(GL_POSITION) decides the light's space. The
// camera looks from the origin along f = (-sin 60, 0, -cos 60); gluLookAt's rows are
// s = f x up = (cos 60, 0, -sin 60), u = (0, 1, 0), -f, so the quad's normal (0, 0, 1) is
// (-sin 60, 0, cos 60) in eye space and the quad spans eye x in [-cos 60, cos 60], the middle
// half of the viewport.
//   eye light (0, 0, 1, 0):   n . l = cos 60 = 0.5, c = 0.8 * 0.5 = 0.4 -> 102;
//   world light (0, 0, 1, 0): l = n in eye space too, n . l = 1, c = 0.8 -> 204.
TEST_P(GlDriver, LightSpaceChoosesTheModelview) {
    const double angle = 60.0 * std::acos(-1.0) / 180.0;
    Case c = orthoCase(32, 16);
    c.camera.center = {-std::sin(angle), 0.0, -std::cos(angle)};
    c.render.lighting = true;
    c.lightModel.ambient = {0.0, 0.0, 0.0, 1.0};
    c.objects[0].material.ambient = {0.0, 0.0, 0.0, 1.0};
    c.objects[0].material.diffuse = {0.8, 0.8, 0.8, 1.0};
    c.lights.push_back(whiteDirectionalLight());
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {0.0f, 1.0f, 0.0f, 1.0f});

    // Window x of the quad: [8, 24]; columns 9 .. 22 are inside by more than half a pixel.
    const Image eyeLit = render(c, geometry);
    EXPECT_TRUE(pixelsNear(eyeLit, 9, 23, 0, 16, {102, 102, 102, 255}, 1.0)) << "eye";
    EXPECT_TRUE(pixelsNear(eyeLit, 0, 7, 0, 16, {0, 0, 0, 255}, 0.0)) << "left of the quad";
    EXPECT_TRUE(pixelsNear(eyeLit, 25, 32, 0, 16, {0, 0, 0, 255}, 0.0)) << "right of it";
    c.lights[0].space = LightSpace::world;
    EXPECT_TRUE(pixelsNear(render(c, geometry), 9, 23, 0, 16, {204, 204, 204, 255}, 1.0))
        << "world";
}

// Malformed input and GL errors are Errors naming the cause; the next case still renders.
TEST_P(GlDriver, ReportsErrorsAndRecovers) {
    Case c = orthoCase(8, 8);
    SceneGeometry geometry;
    addQuad(geometry, 0, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, {1.0f, 1.0f, 1.0f, 1.0f});

    SceneGeometry noObject = geometry;
    noObject.draws[0].objectIndex = 1;
    auto missing = backend_->render(c, noObject);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("object 1"), std::string::npos)
        << missing.error().message;

    SceneGeometry pastTheEnd = geometry;
    pastTheEnd.draws[0].firstVertex = 3;
    EXPECT_FALSE(backend_->render(c, pastTheEnd).ok());

    Case empty = c;
    empty.width = 0;
    EXPECT_FALSE(backend_->render(empty, geometry).ok());

    // A spot cutoff outside [0, 90] and 180 is GL_INVALID_VALUE (GL 2.1 section 2.14.2).
    Case badCutoff = c;
    badCutoff.lights.push_back(whiteDirectionalLight());
    badCutoff.lights[0].spotCutoff = 100.0;
    auto invalid = backend_->render(badCutoff, geometry);
    ASSERT_FALSE(invalid.ok());
    EXPECT_NE(invalid.error().message.find("GL_INVALID_VALUE"), std::string::npos)
        << invalid.error().message;

    EXPECT_TRUE(allPixelsAre(render(c, geometry), {255, 255, 255, 255}));
}

// --- Texturing (GL 2.1 sections 3.8.8, 3.8.9, 3.8.13), lighting off, the quad filling the
// viewport with s = (x_window) / width and t = y_window / height.

// A 2x2 RGB texture, (i, j) = (0, 0), (1, 0), (0, 1), (1, 1); row 0 is t = 0, the bottom.
const std::array<std::array<int, 3>, 4> kTexels = {
    {{0, 255, 30}, {255, 0, 200}, {255, 255, 0}, {0, 60, 255}}};

Texture twoByTwoTexture(TextureFilter filter, int alignment) {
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

// The texel (i, j) in 8-bit units, opaque.
std::array<double, 4> texel(int i, int j) {
    const auto& t = kTexels[static_cast<std::size_t>(j * 2 + i)];
    return {double(t[0]), double(t[1]), double(t[2]), 255.0};
}

Case texturedCase(int size, const Texture& tex) {
    Case c = orthoCase(size, size);
    c.objects[0].texture = tex;
    return c;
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

// What fixed function cannot express is a skip with a reason naming the GLSL path.
TEST_P(GlDriver, VetoesCasesThatNeedGlsl) {
    std::vector<Case> cases(6);
    cases[0].render.shadeModel = ShadeModel::phong;
    cases[1].render.texcoordInterpolation = TexcoordInterpolation::affine;
    cases[2].render.specularModel = SpecularModel::phong;
    cases[3].render.diffuseFalloff = DiffuseFalloff::inverseDistance;
    cases[4].render.spotFactor = SpotFactor::lecture;
    cases[5].objects.push_back(Object{});
    cases[5].objects[0].normalMap = Texture{};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto reason = backend_->unsupportedReason(cases[i]);
        ASSERT_TRUE(reason.has_value()) << i;
        EXPECT_NE(reason->find("GLSL"), std::string::npos) << *reason;
    }
    Case textured = texturedCase(8, twoByTwoTexture(TextureFilter::linear, 4));
    textured.render.shadeModel = ShadeModel::flat;
    EXPECT_EQ(backend_->unsupportedReason(textured), std::nullopt);
}

// llvmpipe and softpipe through OSMesa, zink (over lavapipe) through EGL and an FBO.
INSTANTIATE_TEST_SUITE_P(Gallium, GlDriver, ::testing::Values("llvmpipe", "softpipe", "zink"),
                         [](const ::testing::TestParamInfo<std::string>& driver) {
                             return driver.param;
                         });

}  // namespace
}  // namespace shadecheck
