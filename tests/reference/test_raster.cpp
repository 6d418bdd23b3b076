#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>

#include "camera.h"
#include "raster.h"

namespace shadecheck {
namespace {

using test::orthoCase;
using test::quad;

PrecisionProfile profile() {
    return PrecisionProfile{};
}

BandImage render(const Case& c) {
    return renderReference(c, buildGeometry(c), profile());
}

TEST(Raster, UnlitQuadFillsTheViewportWithItsColor) {
    Case c = orthoCase(16, 8);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {0.25, 0.5, 0.75, 1.0}));
    Image img = render(c).nominalImage();
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            EXPECT_EQ(img.pixel(x, y)[0], 64);   // round(0.25 * 255) = round(63.75)
            EXPECT_EQ(img.pixel(x, y)[1], 128);  // round(127.5) = 128
            EXPECT_EQ(img.pixel(x, y)[2], 191);  // round(191.25)
            EXPECT_EQ(img.pixel(x, y)[3], 255);
        }
}

TEST(Raster, FlatQuadUnderADirectionalLightByHand) {
    // Diffuse (0.6, 0.3, 0.9), ambient (0.2, 0.2, 0.2) default, global ambient 0.2, light 0
    // white from (0, 1, 1) in eye space: n . l = 1/sqrt(2).
    Case c = orthoCase(8, 8);
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::flat;
    Light l = Light::defaults(0);
    l.position = {0, 1, 1, 0};
    c.lights.push_back(l);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.material.diffuse = {0.6, 0.3, 0.9, 1.0};
    c.objects.push_back(o);
    BandImage band = render(c);
    double k = 1.0 / std::sqrt(2.0);
    double expected[3] = {0.04 + 0.6 * k, 0.04 + 0.3 * k, 0.04 + 0.9 * k};
    for (std::size_t p = 0; p < band.size(); ++p)
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_NEAR(band.nominal[p * 4 + ch], expected[ch], 1e-6);
            EXPECT_LE(band.lo[p * 4 + ch], band.nominal[p * 4 + ch]);
            EXPECT_GE(band.hi[p * 4 + ch], band.nominal[p * 4 + ch]);
            EXPECT_LT(band.hi[p * 4 + ch] - band.lo[p * 4 + ch], 1e-3);  // float32 lighting only
        }
}

TEST(Raster, ImageRowZeroIsTheTop) {
    Case c = orthoCase(4, 4);
    c.objects.push_back(quad({2, 1}, {0, 0.5, 0}, {1, 0, 0, 1}));  // the upper half
    Image img = render(c).nominalImage();
    EXPECT_EQ(img.pixel(1, 0)[0], 255);
    EXPECT_EQ(img.pixel(1, 1)[0], 255);
    EXPECT_EQ(img.pixel(1, 2)[0], 0);
    EXPECT_EQ(img.pixel(1, 3)[0], 0);
}

TEST(Raster, GouraudInterpolatesVertexColorsAtPixelCenters) {
    // One triangle with red, green, blue corners at window (0, 0), (8, 0), (0, 8): at the
    // pixel center (x + 0.5, y + 0.5) the weights are (1 - u - v, u, v) with u = (x + 0.5) / 8.
    Case c = orthoCase(8, 8);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g;
    auto vtx = [](float x, float y, float r, float gr, float b) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, gr, b, 1}};
    };
    g.vertices = {vtx(-1, -1, 1, 0, 0), vtx(1, -1, 0, 1, 0), vtx(-1, 1, 0, 0, 1)};
    g.draws = {{0, 3, 0}};
    BandImage band = renderReference(c, g, profile());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x + y < 7; ++x) {
            double u = (x + 0.5) / 8.0, v = (y + 0.5) / 8.0;
            std::size_t p = band.index(x, 7 - y);
            EXPECT_NEAR(band.nominal[p * 4 + 0], 1.0 - u - v, 1e-6);
            EXPECT_NEAR(band.nominal[p * 4 + 1], u, 1e-6);
            EXPECT_NEAR(band.nominal[p * 4 + 2], v, 1e-6);
        }
}

TEST(Raster, DepthTestKeepsTheNearerSurfaceWhateverTheOrder) {
    Case c = orthoCase(4, 4);
    c.objects.push_back(quad({2, 2}, {0, 0, 0.5}, {1, 0, 0, 1}));   // near, drawn first
    c.objects.push_back(quad({2, 2}, {0, 0, -0.5}, {0, 1, 0, 1}));  // far, drawn last
    c.render.depthTest = true;
    EXPECT_EQ(render(c).nominalImage().pixel(2, 2)[0], 255);
    c.render.depthTest = false;  // without it, the last drawn wins
    EXPECT_EQ(render(c).nominalImage().pixel(2, 2)[1], 255);
}

TEST(Raster, PixelsOnASilhouetteAcceptTheBackgroundToo) {
    // A quad whose left edge runs exactly through the centers of column 2.
    Case c = orthoCase(8, 8);
    c.background = {0, 0, 1, 1};
    c.objects.push_back(quad({2.0 - 2.5 / 4.0, 2}, {2.5 / 8.0, 0, 0}, {1, 0, 0, 1}));
    BandImage band = render(c);
    std::size_t edge = band.index(2, 4), inside = band.index(5, 4), outside = band.index(0, 4);
    EXPECT_TRUE(band.coverageAmbiguous[edge]);
    EXPECT_EQ(band.widest[edge], Cause::coverage);
    EXPECT_FLOAT_EQ(band.lo[edge * 4 + 0], 0.f);  // red may be missing
    EXPECT_FLOAT_EQ(band.hi[edge * 4 + 0], 1.f);
    EXPECT_FLOAT_EQ(band.hi[edge * 4 + 2], 1.f);  // the blue background may show
    EXPECT_FALSE(band.coverageAmbiguous[inside]);
    EXPECT_FLOAT_EQ(band.lo[inside * 4 + 2], 0.f);
    EXPECT_FLOAT_EQ(band.hi[inside * 4 + 2], 0.f);
    EXPECT_FALSE(band.coverageAmbiguous[outside]);
    EXPECT_FLOAT_EQ(band.hi[outside * 4 + 0], 0.f);
}

TEST(Raster, SharedEdgePixelsAreDrawnExactlyOnce) {
    // Two unlit, half-transparent-free triangles sharing the quad's diagonal, drawn without
    // the depth test in different colors: each pixel on the diagonal takes exactly one.
    Case c = orthoCase(8, 8);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g;
    auto vtx = [](float x, float y, float r) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, 1 - r, 0, 1}};
    };
    // The diagonal from (-1, -1) to (1, 1) passes through every pixel center (i + 0.5, i + 0.5).
    g.vertices = {vtx(-1, -1, 1), vtx(1, -1, 1), vtx(1, 1, 1),
                  vtx(-1, -1, 0), vtx(1, 1, 0),  vtx(-1, 1, 0)};
    g.draws = {{0, 6, 0}};
    Image img = renderReference(c, g, profile()).nominalImage();
    for (int i = 0; i < 8; ++i) {
        const std::uint8_t* p = img.pixel(i, 7 - i);
        EXPECT_EQ(p[0] + p[1], 255) << "pixel " << i;  // one triangle's color, not a blend
    }
    // And no pixel is missed: green + red covers every pixel.
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_EQ(img.pixel(x, y)[0] + img.pixel(x, y)[1], 255);
}

TEST(Raster, GouraudBandWidensWithTheColorGradient) {
    // Fewer subpixel bits move vertices further: the band of a steep gradient widens.
    Case c = orthoCase(16, 16);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g;
    auto vtx = [](float x, float y, float r) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, 0, 0, 1}};
    };
    g.vertices = {vtx(-1, -1, 0), vtx(1, -1, 1), vtx(-1, 1, 0)};
    g.draws = {{0, 3, 0}};
    PrecisionProfile fine = profile(), coarse = profile();
    fine.subpixelBits = 8;
    coarse.subpixelBits = 2;
    BandImage a = renderReference(c, g, fine), b = renderReference(c, g, coarse);
    std::size_t p = a.index(4, 12);
    EXPECT_GT(b.hi[p * 4] - b.lo[p * 4], a.hi[p * 4] - a.lo[p * 4]);
    EXPECT_LE(a.lo[p * 4], a.nominal[p * 4]);
    EXPECT_GE(a.hi[p * 4], a.nominal[p * 4]);
}

TEST(Raster, TrianglesBehindTheEyeAreClippedAtTheNearPlane) {
    Case c;
    c.width = c.height = 8;
    c.camera.projection = Perspective{90.0, 1.0, 10.0};
    c.camera.eye = {0, 0, 0};
    c.camera.center = {0, 0, -1};
    // A large floor that extends behind the eye.
    Object floor;
    floor.shape = PlaneGrid{{20, 20}, 1, 1};
    floor.transform.rotateDegrees = -90.0;
    floor.transform.rotateAxis = {1, 0, 0};
    floor.transform.translate = {0, -1, 0};
    floor.color = {0, 1, 0, 1};
    c.objects.push_back(floor);
    BandImage band = render(c);
    for (float v : band.nominal) EXPECT_FALSE(std::isnan(v));
    Image img = band.nominalImage();
    EXPECT_EQ(img.pixel(4, 7)[1], 255);  // the floor fills the lower half
    EXPECT_EQ(img.pixel(4, 0)[1], 0);    // and not the upper
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

TEST(Raster, FlatShadingTakesTheProvokingVertexOfTheAPI) {
    // One triangle, unlit, red, green and blue corners: GL colors it with the last vertex,
    // Vulkan by default with the first.
    Case c = orthoCase(8, 8);
    c.render.shadeModel = ShadeModel::flat;
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g;
    auto vtx = [](float x, float y, float r, float gr, float b) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, gr, b, 1}};
    };
    g.vertices = {vtx(-1, -1, 1, 0, 0), vtx(1, -1, 0, 1, 0), vtx(-1, 1, 0, 0, 1)};
    g.draws = {{0, 3, 0}};
    PrecisionProfile gl, vulkan;
    vulkan.provokingVertex = PrecisionProfile::ProvokingVertex::first;
    Image last = renderReference(c, g, gl).nominalImage();
    Image first = renderReference(c, g, vulkan).nominalImage();
    EXPECT_EQ(last.pixel(1, 6)[2], 255);
    EXPECT_EQ(last.pixel(1, 6)[0], 0);
    EXPECT_EQ(first.pixel(1, 6)[0], 255);
    EXPECT_EQ(first.pixel(1, 6)[2], 0);
}

}  // namespace
}  // namespace shadecheck
