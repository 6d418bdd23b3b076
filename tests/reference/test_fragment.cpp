// The fragment stage through the whole reference pipeline: Phong lighting per pixel,
// texturing and perspective correction, checked against closed forms computed here.
#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>
#include <numbers>

#include "camera.h"
#include "judge.h"
#include "pipeline.h"
#include "texture.h"

namespace shadecheck {
namespace {

using test::orthoCase;
using test::quad;

std::size_t band_center(const BandImage& b) {
    return b.index(b.width / 2, b.height / 2) * 4;
}

Texture withTexels(Texture t) {
    t.image = generateTexels(t);
    return t;
}

// A plane receding from a perspective camera, textured with t.
Case recedingPlane(Texture t) {
    Case c;
    c.width = c.height = 32;
    c.camera.projection = Perspective{60.0, 0.5, 50.0};
    c.camera.eye = {0, 1, 2};
    c.camera.center = {0, 0, -3};
    Object o;
    o.shape = Quad{{2, 8}, Diagonal::bottomLeftToTopRight};
    o.transform.rotateDegrees = -90;
    o.transform.rotateAxis = {1, 0, 0};
    o.transform.translate = {0, 0, -3};
    t.wrapS = t.wrapT = TextureWrap::clampToEdge;
    o.texture = withTexels(t);
    c.objects.push_back(o);
    return c;
}

TEST(Fragment, SpotConeEdgeOnAPlaneLiesAtItsRadius) {
    // A spot 1 above the plane z = 0, pointing down, cutoff 20 degrees: lit inside the
    // radius tan(20 degrees), black outside (no ambient), judged per pixel (Phong).
    Case c = orthoCase(64, 64);
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::phong;
    c.lightModel.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.space = LightSpace::world;
    l.position = {0, 0, 1, 1};
    l.spotCutoff = 20.0;
    c.lights.push_back(l);
    Object o;
    o.shape = PlaneGrid{{2, 2}, 4, 4};
    c.objects.push_back(o);
    Image img = renderReference(c, buildGeometry(c), PrecisionProfile{}).nominalImage();
    double edge = std::tan(20.0 * std::numbers::pi / 180.0);
    int lit = 0, dark = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            double wx = (x + 0.5) / 32.0 - 1.0, wy = 1.0 - (y + 0.5) / 32.0;  // row 0 is the top
            double r = std::hypot(wx, wy);
            if (r < edge - 0.02) {
                EXPECT_GT(img.pixel(x, y)[0], 100) << x << " " << y;
                ++lit;
            } else if (r > edge + 0.02) {
                EXPECT_EQ(img.pixel(x, y)[0], 0) << x << " " << y;
                ++dark;
            }
        }
    EXPECT_GT(lit, 300);
    EXPECT_GT(dark, 3000);
}

TEST(Fragment, OrthographicQuadWithA2x2TextureHasKnownBilinearValues) {
    // Texels T00 = 0, T10 = 255, T01 = 51, T11 = 204 (red). At pixel center (x + 0.5) / 8 =
    // s: u = 2 s, alpha = frac(u - 1/2) clamped to the edge texels (CLAMP_TO_EDGE).
    Case c = orthoCase(8, 8);
    Object o;
    o.shape = Quad{{2, 2}, Diagonal::bottomLeftToTopRight};
    Texture t;
    t.source = GradientImage{{0, 0, 0, 1}, {1, 0, 0, 1}, {0.2, 0, 0, 1}, {0.8, 0, 0, 1}};
    t.width = t.height = 2;
    t.wrapS = t.wrapT = TextureWrap::clampToEdge;
    t.envMode = TextureEnvMode::replace;
    o.texture = withTexels(t);
    c.objects.push_back(o);
    BandImage band = renderReference(c, buildGeometry(c), PrecisionProfile{});
    auto weight = [](double s) { return std::clamp(2.0 * s - 0.5, 0.0, 1.0); };
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            double a = weight((x + 0.5) / 8.0), b = weight((y + 0.5) / 8.0);  // y up
            double expected =
                ((1 - a) * (1 - b) * 0 + a * (1 - b) * 255 + (1 - a) * b * 51 + a * b * 204) /
                255.0;
            std::size_t p = band.index(x, 7 - y);
            EXPECT_NEAR(band.nominal[p * 4], expected, 1e-6) << x << " " << y;
            EXPECT_LE(band.lo[p * 4], band.nominal[p * 4]);
            EXPECT_GE(band.hi[p * 4], band.nominal[p * 4]);
        }
}

TEST(Fragment, PerspectiveTexcoordsAreTheLecturesRationalFunction) {
    // A receding plane; its texture is a 256-texel ramp read back as s. The lecture's
    // u(x, y) = (A x + B y + C) / (P x + Q y + R) follows from the projection: with
    // clip(s, t) = c0 + s c1 + t c2, the window point (x', y') in NDC satisfies
    // x' w = x and y' w = y, two equations linear in (s, t); Cramer's rule gives s as a
    // ratio whose x' y' terms cancel.
    Texture t;
    t.source = GradientImage{{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}};
    t.width = 256;
    t.height = 1;
    t.envMode = TextureEnvMode::replace;
    Case c = recedingPlane(t);
    const Object& o = c.objects[0];
    BandImage band = renderReference(c, buildGeometry(c), PrecisionProfile{});

    CameraMatrices m = cameraMatrices(c.camera, c.width, c.height);
    glm::dmat4 clipFromObject = m.clipFromEye * m.eyeFromWorld * o.transform.worldFromObject();
    Vec4d c0 = transform(clipFromObject, Vec4d{-1, -4, 0, 1});  // s = t = 0
    Vec4d c1 = transform(clipFromObject, Vec4d{2, 0, 0, 0});
    Vec4d c2 = transform(clipFromObject, Vec4d{0, 8, 0, 0});
    int checked = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            double xn = 2.0 * (x + 0.5) / 32 - 1, yn = 2.0 * (y + 0.5) / 32 - 1;
            double a1 = xn * c1.w - c1.x, b1 = xn * c2.w - c2.x, k1 = xn * c0.w - c0.x;
            double a2 = yn * c1.w - c1.y, b2 = yn * c2.w - c2.y, k2 = yn * c0.w - c0.y;
            double s = (b1 * k2 - b2 * k1) / (a1 * b2 - a2 * b1);
            double tt = (a2 * k1 - a1 * k2) / (a1 * b2 - a2 * b1);
            if (s < 0.01 || s > 0.99 || tt < 0.01 || tt > 0.99) continue;  // off the plane
            std::size_t p = band.index(x, 31 - y);
            // The ramp: texel i holds i / 255 at u = i + 1/2, linear between.
            double sampled = (255.0 * band.nominal[p * 4] + 0.5) / 256.0;
            if (sampled < 1.0 / 256 || sampled > 255.0 / 256) continue;  // the clamped ends
            EXPECT_NEAR(sampled, s, 1e-5) << x << " " << y;
            ++checked;
        }
    EXPECT_GT(checked, 200);
}

TEST(Fragment, AffineInterpolationDiffersFromPerspectiveOnARecedingPlane) {
    Texture t;
    t.source = GradientImage{{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}};  // ramp in t
    t.width = 1;
    t.height = 256;
    Case c = recedingPlane(t);
    BandImage perspective = renderReference(c, buildGeometry(c), PrecisionProfile{});
    c.render.texcoordInterpolation = TexcoordInterpolation::affine;
    BandImage affine = renderReference(c, buildGeometry(c), PrecisionProfile{});
    double maxDifference = 0.0;
    for (std::size_t i = 0; i < perspective.nominal.size(); i += 4)
        maxDifference = std::max(
            maxDifference, std::abs(double(perspective.nominal[i + 1]) - affine.nominal[i + 1]));
    EXPECT_GT(maxDifference, 0.1);  // the artefact is large on a plane receding this far
}

TEST(Fragment, PhongBandContainsTheNominalValueAndIsNarrowInside) {
    Case c = orthoCase(16, 16);
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::phong;
    Light l = Light::defaults(0);
    l.position = {0.3, 0.2, 1, 1};
    c.lights.push_back(l);
    Object o;
    o.shape = Sphere{0.9, 12, 6};
    o.material.specular = {1, 1, 1, 1};
    o.material.shininess = 30;
    c.objects.push_back(o);
    BandImage band = renderReference(c, buildGeometry(c), PrecisionProfile{});
    for (std::size_t i = 0; i < band.nominal.size(); ++i) {
        EXPECT_LE(band.lo[i], band.nominal[i] + 1e-6f);
        EXPECT_GE(band.hi[i], band.nominal[i] - 1e-6f);
    }
    std::size_t center = band.index(8, 8) * 4;
    EXPECT_LT(band.hi[center] - band.lo[center], 4.0f / 255.0f);
}

TEST(Fragment, NormalMapOfTheFlatNormalChangesNothing) {
    // A normal map whose every texel is (0.5, 0.5, 1), the tangent-space +z, gives the
    // interpolated normal back (up to the 8-bit texel: 128 / 255 is 0.502).
    Case c = orthoCase(8, 8);
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::phong;
    Light l = Light::defaults(0);
    l.position = {0.5, 0.5, 1, 0};
    c.lights.push_back(l);
    Object o;
    o.shape = Quad{{2, 2}, Diagonal::bottomLeftToTopRight};
    c.objects.push_back(o);
    BandImage plain = renderReference(c, buildGeometry(c), PrecisionProfile{});
    Texture flat;
    flat.source = CheckerImage{1, 1, {0.5, 0.5, 1, 1}, {0.5, 0.5, 1, 1}};
    flat.width = flat.height = 2;
    flat.format = TexelFormat::rgb;
    c.objects[0].normalMap = withTexels(flat);
    BandImage mapped = renderReference(c, buildGeometry(c), PrecisionProfile{});
    for (std::size_t i = 0; i < plain.nominal.size(); ++i)
        EXPECT_NEAR(plain.nominal[i], mapped.nominal[i], 0.01);
    // A normal map tilted toward +x (tangent = +s = +x here) brightens toward a light at +x.
    Texture tilted = flat;
    tilted.source = CheckerImage{1, 1, {0.85, 0.5, 0.85, 1}, {0.85, 0.5, 0.85, 1}};
    c.objects[0].normalMap = withTexels(tilted);
    c.lights[0].position = {1, 0, 0.3, 0};
    BandImage toward = renderReference(c, buildGeometry(c), PrecisionProfile{});
    c.objects[0].normalMap.reset();
    BandImage without = renderReference(c, buildGeometry(c), PrecisionProfile{});
    EXPECT_GT(toward.nominal[band_center(toward)], without.nominal[band_center(without)] + 0.1f);
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

TEST(Fragment, APixelOnATexelBoundaryHasTheTextureCause) {
    // A 2 x 1 NEAREST texture, black and white, across an 8-pixel-wide quad: the pixel
    // centers never fall on s = 1/2 exactly, but with 2 subtexel bits the boundary is
    // within the coordinate error of the pixels next to it.
    Case c = orthoCase(8, 1);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    Texture t;
    t.source = CheckerImage{2, 1, {0, 0, 0, 1}, {1, 1, 1, 1}};
    t.width = 2;
    t.height = 1;
    t.magFilter = t.minFilter = TextureFilter::nearest;
    t.wrapS = t.wrapT = TextureWrap::clampToEdge;  // no wrap-around at s = 0
    o.texture = withTexels(t);
    c.objects.push_back(o);
    PrecisionProfile coarse;
    coarse.subtexelBits = 2;
    BandImage band = renderReference(c, buildGeometry(c), coarse);
    // Pixel x samples u = 2 (x + 0.5) / 8, off by up to 1/4 texel: 3 and 4 straddle u = 1.
    std::size_t left = band.index(3, 0), right = band.index(4, 0), clear = band.index(1, 0);
    EXPECT_EQ(band.widest[left], Cause::texture);
    EXPECT_EQ(band.widest[right], Cause::texture);
    EXPECT_FLOAT_EQ(band.lo[left * 4], 0.f);  // either texel
    EXPECT_FLOAT_EQ(band.hi[left * 4], 1.f);
    EXPECT_NE(band.widest[clear], Cause::texture);
    // A driver that picked the wrong texel far from the boundary fails with that cause
    // (color: the texture was not ambiguous there), next to it passes.
    Image driver = band.nominalImage();
    driver.pixel(3, 0)[0] = driver.pixel(3, 0)[1] = driver.pixel(3, 0)[2] = 255;
    PixelJudgement j = *judge(band, driver, JudgeMode::band);
    EXPECT_TRUE(j.pass());
    driver.pixel(1, 0)[0] = 255;
    j = *judge(band, driver, JudgeMode::band);
    EXPECT_EQ(j.pixelsOutsideBand, 1u);
    EXPECT_EQ(j.cause[band.index(1, 0)], Cause::color);
}

}  // namespace
}  // namespace shadecheck
