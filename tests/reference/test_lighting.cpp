#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lighting.h"

namespace shadecheck {
namespace {

EyeSpaceLight eyeSpace(const Light& l) {
    return {l, l.position, l.spotDirection};
}

VertexColor<double> light(const Material& m, const LightModel& model, const std::vector<Light>& ls,
                          Vec3d v, Vec3d n) {
    std::vector<EyeSpaceLight> e;
    for (const Light& l : ls) e.push_back(eyeSpace(l));
    return lightVertex<double>(m, model, e, v, n, 0.0);
}

TEST(Lighting, DirectionalLightOnAPlaneByHand) {
    // c = e_m + a_m a_s + a_m a_l + d_m d_l (n . l) with n . l = cos 60 degrees = 1/2.
    Material m;
    m.diffuse = {0.6, 0.4, 0.2, 0.7};
    m.ambient = {0.5, 0.5, 0.5, 1.0};
    m.emission = {0.05, 0.0, 0.0, 1.0};
    LightModel model;  // a_s = 0.2
    Light l = Light::defaults(0);
    l.ambient = {0.1, 0.2, 0.0, 1.0};
    l.position = {0.0, std::sin(std::numbers::pi / 3), 0.5, 0.0};  // 60 degrees from +z
    VertexColor<double> c = light(m, model, {l}, {0, 0, -5}, {0, 0, 1});
    EXPECT_NEAR(c.primary.x, 0.05 + 0.5 * 0.2 + 0.5 * 0.1 + 0.6 * 0.5, 1e-12);
    EXPECT_NEAR(c.primary.y, 0.0 + 0.5 * 0.2 + 0.5 * 0.2 + 0.4 * 0.5, 1e-12);
    EXPECT_NEAR(c.primary.z, 0.0 + 0.5 * 0.2 + 0.0 + 0.2 * 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(c.alpha, 0.7);  // alpha is the diffuse material's
}

TEST(Lighting, LightBehindTheSurfaceGivesNoDiffuseNorSpecular) {
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 0.0;  // 0^0 = 1 would show if f_i were ignored
    Light l = Light::defaults(0);
    l.position = {0, 0, -1, 0};
    VertexColor<double> c = light(m, LightModel{}, {l}, {0, 0, -5}, {0, 0, 1});
    EXPECT_NEAR(c.primary.x, 0.2 * 0.2, 1e-12);  // a_m a_s only
}

TEST(Lighting, BlinnPhongSpecularWithInfiniteViewer) {
    // l at 45 degrees from +z in the yz plane: h is halfway, 22.5 degrees from n = +z.
    Material m;
    m.diffuse = {0, 0, 0, 1};
    m.ambient = {0, 0, 0, 1};
    m.specular = {0.5, 1.0, 0.25, 1.0};
    m.shininess = 10.0;
    Light l = Light::defaults(0);
    l.position = {0, 1, 1, 0};
    VertexColor<double> c = light(m, LightModel{}, {l}, {3, -2, -5}, {0, 0, 1});
    double s = std::pow(std::cos(std::numbers::pi / 8), 10.0);
    EXPECT_NEAR(c.primary.x, 0.5 * s, 1e-12);
    EXPECT_NEAR(c.primary.y, 1.0 * s, 1e-12);
    EXPECT_NEAR(c.primary.z, 0.25 * s, 1e-12);
}

TEST(Lighting, ABlackSpecularColorAddsNothingEvenWhereThePowerIsOne) {
    // n . h = 1 and shininess 0: (n . h)^0 = 1, so only a black specular color (the
    // material's, or the light's) makes the term 0; then c = d_m (n . l) = d_m, exactly,
    // for the nominal value and for each end of the band.
    for (bool blackMaterial : {true, false}) {
        Material m;
        m.ambient = {0, 0, 0, 1};
        m.diffuse = {0.5, 0.25, 0.75, 1};
        m.specular = blackMaterial ? Vec4d{0, 0, 0, 1} : Vec4d{1, 1, 1, 1};
        m.shininess = 0.0;
        LightModel model;
        model.ambient = {0, 0, 0, 1};
        Light l = Light::defaults(0);
        l.position = {0, 0, 1, 0};
        if (!blackMaterial) l.specular = {0, 0, 0, 1};
        const EyeSpaceLight e = eyeSpace(l);
        const LightTerms<double> t =
            lightTerms<double>(e, m, model, Vec3d{0, 0, -5}, Vec3d{0, 0, 1}, 0.0, {});
        EXPECT_EQ(t.specular.x, 0.0);
        EXPECT_EQ(t.specular.y, 0.0);
        EXPECT_EQ(t.specular.z, 0.0);
        const LightTerms<Interval> b = lightTerms<Interval>(
            e, m, model, Vec3<Interval>{0.0, 0.0, -5.0}, Vec3<Interval>{0.0, 0.0, 1.0}, 1e-6, {});
        EXPECT_EQ(b.specular.x.lo, 0.0);
        EXPECT_EQ(b.specular.x.hi, 0.0);
        const VertexColor<double> c = light(m, model, {l}, {0, 0, -5}, {0, 0, 1});
        EXPECT_EQ(c.primary.x, 0.5);
        EXPECT_EQ(c.primary.y, 0.25);
        EXPECT_EQ(c.primary.z, 0.75);
    }
}

TEST(Lighting, ASpecularColorBlackInOneChannelStillLightsTheOthers) {
    // As above with s_m = (0, 0.5, 0.5): red has no specular, green and blue add 0.5.
    Material m;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {0.5, 0.25, 0.75, 1};
    m.specular = {0, 0.5, 0.5, 1};
    m.shininess = 0.0;
    LightModel model;
    model.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {0, 0, 1, 0};
    const VertexColor<double> c = light(m, model, {l}, {0, 0, -5}, {0, 0, 1});
    EXPECT_EQ(c.primary.x, 0.5);
    EXPECT_EQ(c.primary.y, 0.75);
    EXPECT_EQ(c.primary.z, 1.0);  // 1.25, clamped
}

TEST(Lighting, SeparateSpecularGoesToTheSecondaryColor) {
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 1.0;
    Light l = Light::defaults(0);
    LightModel model;
    model.colorControl = ColorControl::separateSpecular;
    VertexColor<double> c = light(m, model, {l}, {0, 0, -5}, {0, 0, 1});
    EXPECT_NEAR(c.primary.x, 0.2 * 0.2 + 0.8, 1e-12);
    EXPECT_NEAR(c.secondary.x, 1.0, 1e-12);  // n = l = h: (n . h)^1 = 1
}

TEST(Lighting, AttenuationOfAPositionalLight) {
    // A light 4 units above the vertex along n: att = 1 / (k_c + k_l 4 + k_q 16).
    Material m;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {1, 1, 1, 1};
    LightModel model;
    model.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {1, 2, -1, 1};
    l.constantAttenuation = 0.5;
    l.linearAttenuation = 0.25;
    l.quadraticAttenuation = 0.125;
    VertexColor<double> c = light(m, model, {l}, {1, 2, -5}, {0, 0, 1});
    EXPECT_NEAR(c.primary.x, 1.0 / (0.5 + 1.0 + 2.0), 1e-12);
}

TEST(Lighting, SpotlightConeAndExponent) {
    // A spot at the origin pointing down -z, cutoff 30 degrees, exponent 2; vertices on the
    // plane z = -1 at radius r see it at angle atan(r).
    Material m;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {1, 1, 1, 1};
    LightModel model;
    model.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {0, 0, 0, 1};
    l.spotDirection = {0, 0, -1};
    l.spotCutoff = 30.0;
    l.spotExponent = 2.0;
    double edge = std::tan(30.0 * std::numbers::pi / 180.0);
    for (double r : {0.0, 0.3, edge * 0.999, edge * 1.001, 1.0}) {
        VertexColor<double> c = light(m, model, {l}, {r, 0, -1}, {0, 0, 1});
        double cosine = 1.0 / std::sqrt(1.0 + r * r);  // angle to the spot axis, and n . l
        double expected = r < edge ? cosine * cosine * cosine : 0.0;
        EXPECT_NEAR(c.primary.x, expected, 1e-12) << "r = " << r;
    }
}

TEST(Lighting, EachChannelIsClampedToOne) {
    Material m;
    m.emission = {2.0, 0.5, -1.0, 1.0};
    VertexColor<double> c = light(m, LightModel{}, {}, {0, 0, -1}, {0, 0, 1});
    EXPECT_DOUBLE_EQ(c.primary.x, 1.0);
    EXPECT_NEAR(c.primary.y, 0.5 + 0.04, 1e-12);
    EXPECT_DOUBLE_EQ(c.primary.z, 0.0);
}

TEST(Lighting, UndefinedHalfVectorIsZeroNotNaN) {
    // Light exactly opposite the infinite viewer: l + e = 0. A back-facing normal toward the
    // light has n . l > 0, so f_i = 1 and only the half vector is undefined.
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 5.0;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {0, 0, -1, 0};
    VertexColor<double> c = light(m, LightModel{}, {l}, {0, 0, -5}, {0, 0, -1});
    EXPECT_FALSE(std::isnan(c.primary.x));
    EXPECT_DOUBLE_EQ(c.primary.x, 0.0);
}

TEST(LightingBand, ContainsTheNominalValueAndWidensWithError) {
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 64.0;
    Light l = Light::defaults(0);
    l.position = {1, 2, 3, 1};
    l.linearAttenuation = 0.1;
    std::vector<EyeSpaceLight> e = {eyeSpace(l)};
    Vec3d v{0.2, -0.1, -4}, n = normalize(Vec3d{0.1, 0.2, 1});
    VertexColor<double> nominal = lightVertex<double>(m, LightModel{}, e, v, n, 0.0);
    double previous = 0.0;
    for (double eps : {1e-7, 1e-5, 1e-3}) {
        auto L = [eps](double x) { return Interval::rounded(x, eps); };
        Vec3<Interval> vb{L(v.x), L(v.y), L(v.z)}, nb{L(n.x), L(n.y), L(n.z)};
        VertexColor<Interval> band = lightVertex<Interval>(m, LightModel{}, e, vb, nb, eps);
        EXPECT_LE(band.primary.x.lo, nominal.primary.x);
        EXPECT_GE(band.primary.x.hi, nominal.primary.x);
        EXPECT_GT(band.primary.x.width(), previous);
        previous = band.primary.x.width();
    }
}

}  // namespace
}  // namespace shadecheck
