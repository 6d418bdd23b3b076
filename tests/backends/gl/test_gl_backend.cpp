// Known-answer tests of the GL backends, OSMesa (gl-llvmpipe, gl-softpipe) and EGL (gl-zink),
// which share their fixed-function drawing: scenes simple enough that the lighting equation
// (GL 2.1 section 2.14.1) can be worked out by hand, here in the comments.
//
// Mesa loads one Gallium driver per process, so each test must run in its own process: ctest
// does that (gtest_discover_tests). Run by hand, filter to one driver a run:
//   test_gl_backend --gtest_filter='*llvmpipe*:CreateOsmesaBackend.*'
//   test_gl_backend --gtest_filter='*softpipe*'
//   test_gl_backend --gtest_filter='*zink*'
//
// Texturing is test_gl_texturing.cpp's; the fixture and scenes are gl_driver_fixture.h's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "gl_driver_fixture.h"

namespace shadecheck::gl_test {
namespace {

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

}  // namespace

// llvmpipe and softpipe through OSMesa, zink (over lavapipe) through EGL and an FBO.
INSTANTIATE_TEST_SUITE_P(Gallium, GlDriver, ::testing::Values("llvmpipe", "softpipe", "zink"),
                         [](const ::testing::TestParamInfo<std::string>& driver) {
                             return driver.param;
                         });

}  // namespace shadecheck::gl_test
