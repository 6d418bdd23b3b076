// The analytic renderer's images (analytic.h): lighting, two-sided lighting, the background,
// the torus from above, the depth test, and agreement with the reference on a flat quad.
#include <gtest/gtest.h>

#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "analytic.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

using test::orthoCase;
using test::quad;

Object torusObject(double R1, double R2, const Transform& tf = {}) {
    Object o;
    o.shape = Torus{R1, R2, 32, 16};
    o.transform = tf;
    return o;
}

// --- (d) Images: an orthographic camera whose view volume is [-1, 1]^2, from z = 2.

int unorm8(double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

TEST(AnalyticImage, LitQuadUnderADirectionalLightByHand) {
    // Diffuse (0.6, 0.3, 0.9), ambient 0.2 by default, global ambient 0.2: 0.04 + d (n . l),
    // with light 0 from (0, 1, 1) in eye space: n . l = 1 / sqrt(2) in every pixel.
    Case c = orthoCase(8, 8);
    c.render.lighting = true;
    Light l = Light::defaults(0);
    l.position = {0, 1, 1, 0};
    c.lights.push_back(l);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.material.diffuse = {0.6, 0.3, 0.9, 1.0};
    c.objects.push_back(o);
    Image img = renderAnalytic(c);
    ASSERT_EQ(img.width, 8);
    ASSERT_EQ(img.height, 8);
    double k = 1.0 / std::sqrt(2.0);
    const int expected[4] = {unorm8(0.04 + 0.6 * k), unorm8(0.04 + 0.3 * k), unorm8(0.04 + 0.9 * k),
                             255};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(img.pixel(x, y)[ch], expected[ch]);
}

TEST(AnalyticImage, TwoSidedLightingTakesTheBackMaterialAndTheReversedNormal) {
    // The quad turned away from the viewer (its normal -z), lit from the viewer's side.
    Case c = orthoCase(4, 4);
    c.render.lighting = true;
    c.lights.push_back(Light::defaults(0));  // from +z in eye space
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.transform.rotateDegrees = 180.0;
    o.transform.rotateAxis = {0, 1, 0};
    o.backMaterial = Material{};
    o.backMaterial->diffuse = {0.1, 0.7, 0.2, 1.0};
    c.objects.push_back(o);
    c.lightModel.twoSide = true;
    Image lit = renderAnalytic(c);
    EXPECT_EQ(lit.pixel(1, 2)[0], unorm8(0.04 + 0.1));
    EXPECT_EQ(lit.pixel(1, 2)[1], unorm8(0.04 + 0.7));
    EXPECT_EQ(lit.pixel(1, 2)[2], unorm8(0.04 + 0.2));
    c.lightModel.twoSide = false;  // the front normal faces away: ambient only
    Image unlit = renderAnalytic(c);
    for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(unlit.pixel(1, 2)[ch], unorm8(0.04));
}

TEST(AnalyticImage, RowZeroIsTheTopAndTheBackgroundIsClamped) {
    Case c = orthoCase(4, 4);
    c.background = {-1.0, 0.5, 2.0, 1.0};
    c.objects.push_back(quad({2, 1}, {0, 0.5, 0}, {1, 0, 0, 1}));  // the upper half
    Image img = renderAnalytic(c);
    EXPECT_EQ(img.pixel(1, 0)[0], 255);
    EXPECT_EQ(img.pixel(1, 1)[0], 255);
    EXPECT_EQ(img.pixel(1, 2)[0], 0);
    EXPECT_EQ(img.pixel(1, 3)[1], 128);
    EXPECT_EQ(img.pixel(1, 3)[2], 255);
}

// --- (e) A torus from above.

Case torusFromAbove(bool perspective) {
    Case c;
    c.width = 64;
    c.height = 64;
    c.background = {0, 0, 1, 1};
    if (perspective) {
        c.camera.projection = Perspective{45.0, 1.0, 20.0};
        c.camera.eye = {0, 8, 0};
    } else {
        c.camera.projection = Orthographic{-3, 3, -3, 3, 0.1, 20};
        c.camera.eye = {0, 10, 0};
    }
    c.camera.center = {0, 0, 0};
    c.camera.up = {0, 0, -1};  // image right is +x, image up is -z
    Object o = torusObject(2.0, 0.5);
    o.color = {1, 0.5, 0, 1};
    c.objects.push_back(o);
    return c;
}

void expectBackground(const Image& img, int x, int y) {
    EXPECT_EQ(img.pixel(x, y)[0], 0) << x << "," << y;
    EXPECT_EQ(img.pixel(x, y)[2], 255) << x << "," << y;
}
void expectTorus(const Image& img, int x, int y) {
    EXPECT_EQ(img.pixel(x, y)[0], 255) << x << "," << y;
    EXPECT_EQ(img.pixel(x, y)[1], 128) << x << "," << y;
    EXPECT_EQ(img.pixel(x, y)[2], 0) << x << "," << y;
}

TEST(AnalyticImage, TorusFromAboveShowsTheHoleAndTheTube) {
    // Orthographic over [-3, 3]^2: pixel i's center is at (i + 0.5) * 6 / 64 - 3.
    Image ortho = renderAnalytic(torusFromAbove(false));
    expectBackground(ortho, 32, 32);  // (0.05, -0.05): the hole
    expectTorus(ortho, 53, 32);       // x = 2.02 over the tube
    expectTorus(ortho, 32, 10);       // z = -2.02, image up
    expectTorus(ortho, 11, 32);       // x = -2.02
    expectBackground(ortho, 1, 1);    // the corner, 4.0 from the axis
    expectBackground(ortho, 32, 60);  // z = 2.72, outside the tube

    // Perspective from 8 above: the tube top (radius 2, 7.5 away) is at tan = 2 / 7.5, at
    // 0.64 of the half-height, window row 52.6: image row 11.
    Image persp = renderAnalytic(torusFromAbove(true));
    expectBackground(persp, 32, 32);
    expectTorus(persp, 32, 11);
    expectTorus(persp, 52, 32);
    expectBackground(persp, 32, 1);
}

TEST(AnalyticImage, LitTorusFromAboveIsBrightestOverTheTubeTop) {
    // Light 0 from the viewer (+y in world); the tube's top faces it (n . l = 1), its inner
    // slope less: the top renders as d + 0.04, the exact value.
    Case c = torusFromAbove(false);
    c.render.lighting = true;
    c.lights.push_back(Light::defaults(0));
    Image img = renderAnalytic(c);
    // Pixel (53, 32) looks down at x = 53.5 * 6 / 64 - 3, z = -(31.5 * 6 / 64 - 3) (window
    // row 31; image up is -z): rho - R1 off the tube's top, where n.y = sin psi.
    double x = 53.5 * 6.0 / 64.0 - 3.0, z = -(31.5 * 6.0 / 64.0 - 3.0);
    double offset = (std::hypot(x, z) - 2.0) / 0.5;
    double sinPsi = std::sqrt(1.0 - offset * offset);
    EXPECT_EQ(img.pixel(53, 32)[0], unorm8(0.04 + 0.8 * sinPsi));
    EXPECT_LT(img.pixel(57, 32)[0], img.pixel(53, 32)[0]);  // x = 2.39, on the outer slope
}

// --- (f) The depth test, and drawing order without it.

TEST(AnalyticImage, DepthTestKeepsTheNearestAndWithoutItTheLastDrawnWins) {
    Case c = orthoCase(4, 4);
    c.objects.push_back(quad({2, 2}, {0, 0, 0.5}, {1, 0, 0, 1}));   // near, drawn first
    c.objects.push_back(quad({2, 2}, {0, 0, -0.5}, {0, 1, 0, 1}));  // far, drawn last
    c.render.depthTest = true;
    EXPECT_EQ(renderAnalytic(c).pixel(2, 2)[0], 255);
    EXPECT_EQ(castRay(c, {0, 0, 5}, {0, 0, -1}).object, 0u);
    c.render.depthTest = false;
    EXPECT_EQ(renderAnalytic(c).pixel(2, 2)[1], 255);
    EXPECT_EQ(castRay(c, {0, 0, 5}, {0, 0, -1}).object, 1u);
    // The far plane: a quad beyond it is not drawn.
    Case beyond = orthoCase(4, 4);
    beyond.objects.push_back(quad({2, 2}, {0, 0, -9.0}, {1, 0, 0, 1}));
    EXPECT_EQ(renderAnalytic(beyond).pixel(2, 2)[0], 0);
}

TEST(AnalyticImage, DepthFunctionDecidesTiesAndFarther) {
    // Two quads in one plane, red first: LESS keeps red, LEQUAL takes green; GREATER against
    // the cleared far depth passes nothing.
    Case c = orthoCase(4, 4);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 0, 0, 1}));
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {0, 1, 0, 1}));
    c.render.depthTest = true;
    EXPECT_EQ(castRay(c, {0, 0, 5}, {0, 0, -1}).object, 0u);
    c.render.depthFunc = DepthFunc::lequal;
    EXPECT_EQ(castRay(c, {0, 0, 5}, {0, 0, -1}).object, 1u);
    c.render.depthFunc = DepthFunc::greater;
    EXPECT_FALSE(castRay(c, {0, 0, 5}, {0, 0, -1}).hit);
}

// --- A differential check: a flat quad has no tessellation error, so the analytic image
// equals the reference's wherever coverage is not ambiguous.

TEST(AnalyticImage, AgreesWithTheReferenceOnAPerspectiveQuad) {
    Case c;
    c.width = 32;
    c.height = 24;
    c.camera.projection = Perspective{50.0, 0.5, 20.0};
    c.camera.eye = {0.3, 0.8, 4.0};
    c.camera.center = {0, 0, 0};
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::flat;
    Light l = Light::defaults(0);
    l.position = {0.3, -0.2, 1.0, 0.0};  // near the mirror direction: a visible highlight
    c.lights.push_back(l);
    Object o = quad({2.5, 1.5}, {0.1, -0.2, 0}, {1, 1, 1, 1});
    o.transform.rotateDegrees = 30.0;
    o.transform.rotateAxis = {1, 1, 0};
    o.material.diffuse = {0.6, 0.3, 0.9, 1.0};
    o.material.specular = {0.5, 0.5, 0.5, 1.0};
    o.material.shininess = 20.0;
    c.objects.push_back(o);
    // OpenGL's specular term, and the lecture's classic Phong variant (darker here).
    int centerRed[2] = {0, 0};
    for (SpecularModel model : {SpecularModel::blinnPhong, SpecularModel::phong}) {
        c.render.specularModel = model;
        Image analytic = renderAnalytic(c);
        centerRed[model == SpecularModel::phong] = analytic.pixel(16, 12)[0];
        BandImage band = renderReference(c, buildGeometry(c), PrecisionProfile{});
        Image reference = band.nominalImage();
        int compared = 0;
        for (int y = 0; y < c.height; ++y)
            for (int x = 0; x < c.width; ++x) {
                if (band.coverageAmbiguous[band.index(x, y)]) continue;
                ++compared;
                for (int ch = 0; ch < 4; ++ch)
                    EXPECT_NEAR(analytic.pixel(x, y)[ch], reference.pixel(x, y)[ch], 1)
                        << x << "," << y << " channel " << ch;
            }
        EXPECT_GT(compared, 300);
    }
    EXPECT_GT(centerRed[0], centerRed[1] + 5);
}

// --- (e) Coverage: which pixels the exact surface covers, against the closed form.

// Pixel (x, y) of a 16 x 16 orthographic view of [-1, 1]^2, row 0 the top: its center in
// world x and y.
double centerX(int x) {
    return (2 * x + 1) / 16.0 - 1.0;
}
double centerY(int y) {
    return 1.0 - (2 * y + 1) / 16.0;
}

TEST(AnalyticCoverage, ASphereCoversTheCentersWithinItsRadius) {
    // Radius 0.7: 256 r^2 = 125.44 while 256 (x^2 + y^2) is a sum of two odd squares, an
    // integer: no center lies on the outline.
    Case c = orthoCase(16, 16);
    Object o;
    o.shape = Sphere{0.7, 32, 16};
    c.objects.push_back(o);
    std::vector<std::uint8_t> covered = analyticCoverage(c);
    ASSERT_EQ(covered.size(), 256u);
    int count = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            double r2 = centerX(x) * centerX(x) + centerY(y) * centerY(y);
            bool inside = r2 < 0.49;
            count += inside;
            EXPECT_EQ(covered[y * 16 + x], inside ? 1 : 0) << x << "," << y;
        }
    EXPECT_GT(count, 0);
}

TEST(AnalyticCoverage, ATorusSeenAlongItsAxisCoversTheRingAndNotTheHole) {
    // The torus turned so that its axis is z, seen along it: a center at distance rho from
    // the axis is covered when |rho - R1| < R2. R1 = 0.6, R2 = 0.25: 256 rho^2 would have to
    // be 31.36 or 184.96, and it is an integer.
    Case c = orthoCase(16, 16);
    Object o;
    o.shape = Torus{0.6, 0.25, 32, 16};
    o.transform.rotateDegrees = 90.0;
    o.transform.rotateAxis = {1, 0, 0};
    c.objects.push_back(o);
    std::vector<std::uint8_t> covered = analyticCoverage(c);
    ASSERT_EQ(covered.size(), 256u);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            double rho = std::hypot(centerX(x), centerY(y));
            bool inside = std::abs(rho - 0.6) < 0.25;
            EXPECT_EQ(covered[y * 16 + x], inside ? 1 : 0) << x << "," << y;
        }
}

TEST(AnalyticCoverage, NothingInViewCoversNothingAndAnEmptyImageHasNoPixels) {
    Case c = orthoCase(8, 4);
    Object o;
    o.shape = Sphere{0.5, 32, 16};
    o.transform.translate = {5, 0, 0};  // outside [-1, 1]^2
    c.objects.push_back(o);
    EXPECT_EQ(analyticCoverage(c), std::vector<std::uint8_t>(32, 0));
    c.width = 0;
    EXPECT_TRUE(analyticCoverage(c).empty());
}

}  // namespace
}  // namespace shadecheck
