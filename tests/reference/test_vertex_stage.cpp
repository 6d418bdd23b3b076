#include <gtest/gtest.h>

#include <cstring>

#include <glm/glm.hpp>

#include "geometry.h"
#include "scenes.h"
#include "vertex_stage.h"

namespace shadecheck {
namespace {

ClipVertex at(Vec4d clip, double s) {
    ClipVertex v;
    v.clip = clip;
    v.texcoord = {s, 0.0};
    return v;
}

TEST(VertexStage, NearPlaneClippingKeepsAttributesLinearInClipSpace) {
    // a inside (z + w = 1), b outside (z + w = -1): the cut is halfway in clip space.
    std::vector<ClipVertex> poly = {at({0, 0, 0, 1}, 0.0), at({4, 0, -3, 2}, 1.0),
                                    at({0, 1, 0, 1}, 0.0)};
    std::vector<ClipVertex> out = clipNearFar(poly);
    ASSERT_EQ(out.size(), 4u);
    EXPECT_DOUBLE_EQ(out[1].clip.z + out[1].clip.w, 0.0);  // on the near plane
    EXPECT_DOUBLE_EQ(out[1].texcoord.x, 0.5);              // perspective: linear in clip space
}

TEST(VertexStage, AffineTexcoordsOfAClippedVertexAreLinearOnScreen) {
    // The same edge on screen: a at x/w = 0, b at 4/2 = 2, the cut at 2/1.5 = 4/3, two thirds
    // of the way: a screen-linear coordinate is 2/3 there.
    std::vector<ClipVertex> poly = {at({0, 0, 0, 1}, 0.0), at({4, 0, -3, 2}, 1.0),
                                    at({0, 1, 0, 1}, 0.0)};
    std::vector<ClipVertex> out = clipNearFar(poly, TexcoordInterpolation::affine);
    ASSERT_EQ(out.size(), 4u);
    double screen = out[1].clip.x / out[1].clip.w;
    EXPECT_DOUBLE_EQ(screen, 4.0 / 3.0);
    EXPECT_NEAR(out[1].texcoord.x, (screen - 0.0) / (2.0 - 0.0), 1e-15);
}

TEST(VertexStage, APolygonWhollyBehindTheNearPlaneVanishes) {
    std::vector<ClipVertex> poly = {at({0, 0, -3, 1}, 0), at({1, 0, -3, 1}, 0),
                                    at({0, 1, -3, 1}, 0)};
    EXPECT_TRUE(clipNearFar(poly).empty());
}

// A lit torus seen from above its axis.
Case litTorus(int n1, int n2) {
    Case c = test::orthoCase(32, 32);
    c.camera.projection = Perspective{40.0, 1.0, 20.0};
    c.camera.eye = {0, 3, 4};
    c.render.lighting = true;
    Light l = Light::defaults(0);
    l.position = {2, 3, 2, 1};
    c.lights.push_back(l);
    Object o;
    o.shape = Torus{1.0, 0.4, n1, n2};
    c.objects.push_back(o);
    return c;
}

TEST(VertexStage, ATorusGridPointIsLitOnceForTheTrianglesThatShareIt) {
    // N1 x N2 quads, two triangles each, on a grid of (N1 + 1) x (N2 + 1) points (the seams'
    // points twice, with texture coordinates 0 and 1).
    const Case c = litTorus(12, 8);
    const SceneGeometry g = buildGeometry(c);
    ASSERT_EQ(g.vertices.size(), 6u * 12 * 8);
    const VertexStage stage = runVertexStage(c, g, PrecisionProfile{});
    EXPECT_EQ(stage.vertices.size(), 13u * 9);
    // Each geometry vertex maps to its own transform.
    const glm::dmat4 clipFromWorld = stage.camera.clipFromEye * stage.camera.eyeFromWorld;
    for (std::size_t i = 0; i < g.vertices.size(); ++i) {
        const float* p = g.vertices[i].position;
        const glm::dvec4 clip = clipFromWorld * glm::dvec4(p[0], p[1], p[2], 1.0);
        const Vec4d& got = stage.at(i).clip;
        ASSERT_NEAR(got.x, clip.x, 1e-12) << i;
        ASSERT_NEAR(got.y, clip.y, 1e-12) << i;
        ASSERT_NEAR(got.w, clip.w, 1e-12) << i;
    }
}

// The geometry's own copies (firstCopy) and the vertex stage's search for equal bytes give
// every geometry vertex the same transformed and lit values.
TEST(VertexStage, TheGeometrysCopiesAreTheVerticesOfEqualBytes) {
    Case c = litTorus(12, 8);
    Object sphere;
    sphere.shape = Sphere{0.5, 8, 6};
    c.objects.push_back(sphere);
    const SceneGeometry named = buildGeometry(c);
    ASSERT_EQ(named.firstCopy.size(), named.vertices.size());
    SceneGeometry searched = named;
    searched.firstCopy.clear();
    const VertexStage a = runVertexStage(c, named, PrecisionProfile{});
    const VertexStage b = runVertexStage(c, searched, PrecisionProfile{});
    EXPECT_EQ(a.vertices.size(), 13u * 9 + (9u * 7 - 2));  // the sphere: not 2 pole points
    for (std::size_t i = 0; i < named.vertices.size(); ++i) {
        const ClipVertex &x = a.at(i), &y = b.at(i);
        EXPECT_EQ(std::memcmp(&x.clip, &y.clip, sizeof x.clip), 0) << i;
        EXPECT_EQ(std::memcmp(&x.pEye, &y.pEye, sizeof x.pEye), 0) << i;
        EXPECT_EQ(std::memcmp(&x.nEye, &y.nEye, sizeof x.nEye), 0) << i;
        for (int k = 0; k < kShadeChannels; ++k) {
            EXPECT_EQ(x.front[k].value, y.front[k].value) << i;
            EXPECT_EQ(x.front[k].band.lo, y.front[k].band.lo) << i;
            EXPECT_EQ(x.front[k].band.hi, y.front[k].band.hi) << i;
        }
    }
}

TEST(VertexStage, EqualVerticesOfTwoObjectsAreLitWithEachObjectsMaterial) {
    // Two quads in one place, their vertices equal byte for byte: the second's diffuse
    // material is half the first's, and with no ambient and no specular so is its color.
    Case c = test::litQuad();
    Object second = c.objects[0];
    second.material.diffuse = {0.25, 0.25, 0.25, 1};
    c.objects.push_back(second);
    const SceneGeometry g = buildGeometry(c);
    ASSERT_EQ(g.vertices.size(), 12u);
    const VertexStage stage = runVertexStage(c, g, PrecisionProfile{});
    EXPECT_EQ(stage.vertices.size(), 8u);  // four corners each
    for (std::size_t i = 0; i < 6; ++i) {
        const double first = stage.at(i).front[0].value, half = stage.at(i + 6).front[0].value;
        EXPECT_GT(first, 0.0) << i;
        EXPECT_DOUBLE_EQ(first, 2.0 * half) << i;
    }
}

TEST(VertexStage, WithoutBandsTheValuesAreTheSameAndTheBandIsTheValue) {
    const Case c = litTorus(6, 4);
    const SceneGeometry g = buildGeometry(c);
    PrecisionProfile p;
    p.relativeError = 1e-6;
    const VertexStage on = runVertexStage(c, g, p, Bands::on);
    const VertexStage off = runVertexStage(c, g, p, Bands::off);
    ASSERT_EQ(on.vertices.size(), off.vertices.size());
    bool anyWidth = false;
    for (std::size_t i = 0; i < on.vertices.size(); ++i)
        for (int k = 0; k < kShadeChannels; ++k) {
            const ShadeChannel &a = on.vertices[i].front[k], &b = off.vertices[i].front[k];
            EXPECT_EQ(a.value, b.value);
            EXPECT_EQ(b.band.lo, b.value);
            EXPECT_EQ(b.band.hi, b.value);
            anyWidth = anyWidth || a.band.hi > a.band.lo;
        }
    EXPECT_TRUE(anyWidth);  // the band with bands on is not the value
}

}  // namespace
}  // namespace shadecheck
