// Numerical robustness (issue: no NaN or Inf from any valid case): each singular situation
// has a defined result, checked here, and seeded extreme scenes never produce NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "case_parser.h"
#include "lighting.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

bool finite(const VertexColor<double>& c) {
    for (double v : {c.primary.x, c.primary.y, c.primary.z, c.alpha, c.secondary.x, c.secondary.y,
                     c.secondary.z})
        if (!std::isfinite(v)) return false;
    return true;
}

VertexColor<double> lit(const Material& m, const Light& l, Vec3d v, Vec3d n,
                        LightModel model = {}) {
    return lightVertex<double>(m, model, {{l, l.position, l.spotDirection}}, v, n, 0.0);
}

TEST(Robustness, ZeroLengthNormalGivesNoDiffuseNorSpecular) {
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 10;
    VertexColor<double> c = lit(m, Light::defaults(0), {0, 0, -3}, {0, 0, 0});
    ASSERT_TRUE(finite(c));
    EXPECT_NEAR(c.primary.x, 0.2 * 0.2, 1e-12);  // a_m a_s alone
}

TEST(Robustness, LightExactlyAtTheVertex) {
    // VP has no direction: n . VP = 0, so only the light's ambient term remains, attenuated
    // by k_c (d = 0).
    Material m;
    Light l = Light::defaults(0);
    l.position = {1, 2, -3, 1};
    l.ambient = {0.5, 0.5, 0.5, 1};
    l.constantAttenuation = 2.0;
    l.linearAttenuation = 1.0;
    VertexColor<double> c = lit(m, l, {1, 2, -3}, {0, 0, 1});
    ASSERT_TRUE(finite(c));
    EXPECT_NEAR(c.primary.x, 0.2 * 0.2 + 0.2 * 0.5 / 2.0, 1e-12);
}

TEST(Robustness, LightAtTheVertexLeavesItsBandUnspecified) {
    // GL: normalizing VP = 0 divides by zero, an unspecified result; a conformant driver may
    // give that vertex any color (llvmpipe and softpipe differ there).
    Material m;
    Light l = Light::defaults(0);
    l.position = {1, 2, -3, 1};
    std::vector<EyeSpaceLight> lights = {{l, l.position, l.spotDirection}};
    auto L = [](double x) { return Interval::rounded(x, 1e-5); };
    VertexColor<Interval> band = lightVertex<Interval>(m, LightModel{}, lights, {L(1), L(2), L(-3)},
                                                       {L(0), L(0), L(1)}, 1e-5);
    EXPECT_DOUBLE_EQ(band.primary.x.lo, 0.0);
    EXPECT_DOUBLE_EQ(band.primary.x.hi, 1.0);
}

TEST(Robustness, AllAttenuationCoefficientsZeroIsRejected) {
    Result<Case> r = parseCaseText(R"([render]
lighting = true
[[lights]]
position = [0, 0, 1, 1]
constant_attenuation = 0
[[objects]]
shape = "quad"
)",
                                   "t.toml", "t");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(formatError(r.error()).find("t.toml:5:24: the attenuation coefficients"),
              std::string::npos)
        << r.error().message;
}

TEST(Robustness, ShininessZeroAndOneHundredTwentyEight) {
    // n = l = e: n . h = 1 for any shininess; at 30 degrees off, cos^128 is tiny but finite.
    Material m;
    m.ambient = m.diffuse = {0, 0, 0, 1};
    m.specular = {1, 1, 1, 1};
    for (double s : {0.0, 128.0}) {
        m.shininess = s;
        VertexColor<double> c = lit(m, Light::defaults(0), {0, 0, -1}, {0, 0, 1});
        EXPECT_NEAR(c.primary.x, 1.0, 1e-12);
    }
    Light l = Light::defaults(0);
    l.position = {0, std::sin(std::numbers::pi / 3), std::cos(std::numbers::pi / 3),
                  0};  // 60 degrees
    m.shininess = 128.0;
    VertexColor<double> c = lit(m, l, {0, 0, -1}, {0, 0, 1});
    EXPECT_NEAR(c.primary.x, std::pow(std::cos(std::numbers::pi / 6), 128.0), 1e-15);
    m.shininess = 1024.0;  // beyond GL's range, an extension: underflows to 0, no NaN
    VertexColor<double> beyond = lit(m, l, {0, 0, -1}, {0, 0, 1});
    ASSERT_TRUE(finite(beyond));
    EXPECT_NEAR(beyond.primary.x, std::pow(std::cos(std::numbers::pi / 6), 1024.0), 1e-60);
    m.shininess = 0.0;  // 0^0 = 1 wherever n . l > 0
    EXPECT_NEAR(lit(m, l, {0, 0, -1}, {0, 0, 1}).primary.x, 1.0, 1e-12);
}

TEST(Robustness, ConeEdgeExactlyOnAVertexIsInsideAndItsBandTakesBothSides) {
    // GL: spot = (v . -l)^e when (v . -l) >= cos(cutoff): the edge itself is inside.
    Material m;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {1, 1, 1, 1};
    LightModel model;
    model.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {0, 0, 0, 1};
    l.spotDirection = {0, 0, -1};
    l.spotCutoff = 45.0;
    Vec3d v{1, 0, -1};  // exactly 45 degrees off the axis (up to rounding of cos 45)
    VertexColor<double> nominal = lit(m, l, v, {0, 0, 1}, model);
    ASSERT_TRUE(finite(nominal));
    std::vector<EyeSpaceLight> lights = {{l, l.position, l.spotDirection}};
    auto L = [](double x) { return Interval::rounded(x, 1e-5); };
    VertexColor<Interval> band =
        lightVertex<Interval>(m, model, lights, {L(v.x), L(v.y), L(v.z)}, {L(0), L(0), L(1)}, 1e-5);
    EXPECT_LE(band.primary.x.lo, 0.0);  // outside the cone is conformant too
    EXPECT_GE(band.primary.x.hi, std::sqrt(0.5) - 1e-4);
}

Case sceneWith(ShadeModel model) {
    Case c;
    c.width = c.height = 16;
    c.render.lighting = true;
    c.render.shadeModel = model;
    c.camera.projection = Perspective{60.0, 0.1, 10.0};
    c.camera.eye = {0, 0, 2};
    c.camera.center = {0, 0, 0};
    c.lights.push_back(Light::defaults(0));
    Object o;
    o.material.specular = {1, 1, 1, 1};
    o.material.shininess = 128;
    c.objects.push_back(o);
    return c;
}

void expectFinite(const BandImage& b) {
    for (std::size_t i = 0; i < b.nominal.size(); ++i) {
        ASSERT_TRUE(std::isfinite(b.nominal[i]) && std::isfinite(b.lo[i]) &&
                    std::isfinite(b.hi[i]));
        ASSERT_LE(b.lo[i], b.nominal[i] + 1e-6f);
        ASSERT_GE(b.hi[i], b.nominal[i] - 1e-6f);
    }
}

TEST(Robustness, DegenerateSliverAndBehindTheEyeTriangles) {
    auto vtx = [](float x, float y, float z) {
        return Vertex{{x, y, z}, {0, 0, 1}, {0, 0}, {1, 1, 1, 1}};
    };
    SceneGeometry g;
    g.vertices = {
        vtx(0, 0, 0),   vtx(0, 0, 0),  vtx(0, 0, 0),        // a point
        vtx(-1, 0, 0),  vtx(0, 0, 0),  vtx(1, 0, 0),        // a line
        vtx(-1, -1, 0), vtx(1, -1, 0), vtx(1, -0.999f, 0),  // a sliver
        vtx(-1, -1, 5), vtx(1, -1, 5), vtx(0, 1, -1),       // two vertices behind the eye
        vtx(-1, -1, 2), vtx(1, -1, 2), vtx(0, 1, 2),        // exactly in the eye plane
    };
    g.draws = {{0, g.vertices.size(), 0}};
    for (ShadeModel m : {ShadeModel::flat, ShadeModel::smooth}) {
        Case c = sceneWith(m);
        expectFinite(renderReference(c, g, PrecisionProfile{}));
    }
}

TEST(Robustness, SeededExtremeScenesNeverGiveNaN) {
    std::mt19937 rng(20261213);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int scene = 0; scene < 30; ++scene) {
        Case c;
        c.width = c.height = 12;
        c.render.lighting = true;
        c.render.depthTest = scene % 2 == 0;
        c.render.shadeModel = scene % 3 == 0 ? ShadeModel::flat : ShadeModel::smooth;
        c.lightModel.localViewer = scene % 4 == 0;
        c.lightModel.twoSide = scene % 5 == 0;
        c.camera.projection = Perspective{50.0, 0.5, 20.0};
        c.camera.eye = {3 * u(rng), 3 * u(rng), 4};
        c.camera.center = {0, 0, 0};
        for (int i = 0; i < 1 + scene % kMaxLights; ++i) {
            Light l = Light::defaults(i);
            l.diffuse = l.specular = {1, 1, 1, 1};
            l.position = {u(rng), u(rng), u(rng), scene % 2 ? 1.0 : 0.0};
            if (l.position.w == 0.0) l.position.z += 2.0;
            l.spotCutoff = scene % 3 == 1 ? 90.0 * std::abs(u(rng)) : 180.0;
            l.spotExponent = 128.0 * std::abs(u(rng));
            l.constantAttenuation = 1e-3;
            l.quadraticAttenuation = 1e3 * std::abs(u(rng));
            c.lights.push_back(l);
        }
        Object o;
        o.shape = Torus{1.0, 0.4, 3 + scene, 3 + scene / 2};
        o.material.shininess = scene % 2 ? 128.0 : 0.0;
        o.material.specular = {1, 1, 1, 1};
        o.material.emission = {2, -1, 0.5, 1};
        c.objects.push_back(o);
        expectFinite(renderReference(c, buildGeometry(c), PrecisionProfile{}));
    }
}

}  // namespace
}  // namespace shadecheck
