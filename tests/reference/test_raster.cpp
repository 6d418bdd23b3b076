#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>

#include "camera.h"
#include "pipeline.h"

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

// The 2x2 quad as two triangles sharing its diagonal from (-1, -1) to (1, 1), which passes
// through every pixel center (i + 0.5, i + 0.5) of an 8x8 image: the lower right one red,
// the upper left one green.
SceneGeometry redAndGreenHalves() {
    auto vtx = [](float x, float y, float r) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, 1 - r, 0, 1}};
    };
    SceneGeometry g;
    g.vertices = {vtx(-1, -1, 1), vtx(1, -1, 1), vtx(1, 1, 1),
                  vtx(-1, -1, 0), vtx(1, 1, 0),  vtx(-1, 1, 0)};
    g.draws = {{0, 6, 0}};
    return g;
}

TEST(Raster, SharedEdgePixelsAreDrawnExactlyOnce) {
    // Two unlit, half-transparent-free triangles sharing the quad's diagonal, drawn without
    // the depth test in different colors: each pixel on the diagonal takes exactly one.
    Case c = orthoCase(8, 8);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g = redAndGreenHalves();
    Image img = renderReference(c, g, profile()).nominalImage();
    for (int i = 0; i < 8; ++i) {
        const std::uint8_t* p = img.pixel(i, 7 - i);
        EXPECT_EQ(p[0] + p[1], 255) << "pixel " << i;  // one triangle's color, not a blend
    }
    // And no pixel is missed: green + red covers every pixel.
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_EQ(img.pixel(x, y)[0] + img.pixel(x, y)[1], 255);
}

// A pixel center on the shared diagonal of two flat triangles of different colors (a tie, and
// within every snapping tolerance): an implementation may give it to either triangle (GL
// asks only that exactly one take it), so the band holds both colors, whichever was drawn
// last; never the background (one of the two covers it); and the pixels clear of the
// diagonal keep their own triangle's color alone. (The band used to hold only the
// triangle that owns the tie and is drawn later: stress seed 1 scene 23 failed on every
// driver for it.)
TEST(Raster, SharedEdgePixelsAcceptEitherTriangleButNotTheBackground) {
    Case c = orthoCase(8, 8);
    c.render.shadeModel = ShadeModel::flat;
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g = redAndGreenHalves();
    const BandImage band = renderReference(c, g, profile());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const std::size_t p = band.index(x, y) * 4;
            const double wx = x + 0.5, wy = 7.5 - y;          // image row 0 is the top
            EXPECT_EQ(band.lo[p + 3], 1.f) << x << "," << y;  // never the background
            if (std::abs(wx - wy) < 1e-9) {
                for (int ch : {0, 1}) {
                    EXPECT_EQ(band.lo[p + ch], 0.f) << x << "," << y;
                    EXPECT_EQ(band.hi[p + ch], 1.f) << x << "," << y;
                }
            } else {
                const float red = wx > wy ? 1.f : 0.f;  // the lower right triangle is red
                EXPECT_EQ(band.lo[p], red) << x << "," << y;
                EXPECT_EQ(band.hi[p], red) << x << "," << y;
            }
        }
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

TEST(Raster, EachFlatTriangleHasItsOwnProvokingColor) {
    // Two triangles of one quad, unlit, drawn flat: the lower right one's last vertex is
    // red, the upper left one's blue; each pixel has its triangle's color, none the other's.
    Case c = orthoCase(8, 8);
    c.render.shadeModel = ShadeModel::flat;
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g;
    auto vtx = [](float x, float y, float r, float b) {
        return Vertex{{x, y, 0}, {0, 0, 1}, {0, 0}, {r, 0, b, 1}};
    };
    g.vertices = {vtx(-1, -1, 0, 1), vtx(1, -1, 0, 1), vtx(1, 1, 1, 0),
                  vtx(-1, -1, 1, 0), vtx(1, 1, 1, 0),  vtx(-1, 1, 0, 1)};
    g.draws = {{0, 6, 0}};
    const Image image = renderNominal(c, g, PrecisionProfile{});
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            // Image row 0 is the top; the diagonal runs from (-1, -1) to (1, 1).
            const double wx = x + 0.5, wy = 7.5 - y;
            if (std::abs(wx - wy) < 1e-9) continue;
            const bool lowerRight = wx > wy;
            EXPECT_EQ(image.pixel(x, y)[0], lowerRight ? 255 : 0) << x << "," << y;
            EXPECT_EQ(image.pixel(x, y)[2], lowerRight ? 0 : 255) << x << "," << y;
        }
}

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

namespace shadecheck {
namespace {

// The depth test (GL 2.1 section 4.1.6) and the plane equation of window z (3.5.1).
// Pixel x of the 16-pixel-wide orthoCase is 8 (X + 1): these quads' edges lie a quarter pixel
// past pixel boundaries, never on a center.
Object overlapQuad(double pixelLow, Vec4d color) {
    const double size = 9.0 / 8.0, low = pixelLow / 8.0 - 1.0;  // 9 pixels wide
    return quad({size, size}, {low + size / 2, low + size / 2, 0.0}, color);
}

TEST(RasterDepth, EqualConstantDepthsTieExactlyAndTheFunctionDecides) {
    // Red from pixel 2.25 to 11.25, yellow drawn after it from 5.25 to 14.25, both at one
    // window z: pixels 5..10 in each axis are covered by both.
    const Vec4d red{1, 0, 0, 1}, yellow{1, 1, 0, 1};
    for (DepthFunc f : {DepthFunc::less, DepthFunc::lequal}) {
        Case c = orthoCase(16, 16);
        c.render.depthTest = true;
        c.render.depthFunc = f;
        c.objects.push_back(overlapQuad(2.25, red));
        c.objects.push_back(overlapQuad(5.25, yellow));
        BandImage band = render(c);
        const float green = f == DepthFunc::less ? 0.f : 1.f;  // red stays under LESS only
        for (int y = 5; y <= 10; ++y)
            for (int x = 5; x <= 10; ++x) {
                std::size_t p = band.index(x, y);
                EXPECT_EQ(band.nominal[p * 4 + 1], green) << nameOf(f) << " " << x << "," << y;
                EXPECT_EQ(band.lo[p * 4 + 1], green) << nameOf(f) << " " << x << "," << y;
                EXPECT_EQ(band.hi[p * 4 + 1], green) << nameOf(f) << " " << x << "," << y;
                EXPECT_NE(band.widest[p], Cause::depth);
            }
    }
}

TEST(RasterDepth, AQuadDrawnAgainFollowsEachOfTheEightFunctions) {
    // The decal technique: the same quad again, in green. Its depth (0.5 - 0 ...) is the
    // constant window z of z = 0, below the cleared 1.0, so GREATER, GEQUAL and EQUAL never
    // pass and NOTEQUAL passes the first draw only.
    struct Expected {
        DepthFunc f;
        Vec4d color;
    };
    const Vec4d blue{0, 0, 1, 1}, green{0, 1, 0, 1}, none{0, 0, 0, 0};
    for (const auto& [f, expected] :
         {Expected{DepthFunc::never, none}, Expected{DepthFunc::less, blue},
          Expected{DepthFunc::equal, none}, Expected{DepthFunc::lequal, green},
          Expected{DepthFunc::greater, none}, Expected{DepthFunc::notequal, blue},
          Expected{DepthFunc::gequal, none}, Expected{DepthFunc::always, green}}) {
        Case c = orthoCase(8, 8);
        c.render.depthTest = true;
        c.render.depthFunc = f;
        c.objects.push_back(quad({1.5, 1.5}, {0, 0, 0}, blue));
        c.objects.push_back(quad({1.5, 1.5}, {0, 0, 0}, green));
        BandImage band = render(c);
        std::size_t p = band.index(4, 3);
        const double want[4] = {expected.x, expected.y, expected.z, expected.w};
        for (int ch = 0; ch < 4; ++ch) {
            EXPECT_EQ(band.nominal[p * 4 + ch], want[ch]) << nameOf(f) << " channel " << ch;
            // The ordering functions decide exactly; EQUAL and NOTEQUAL allow what any order
            // of earlier fragments may leave.
            if (f != DepthFunc::equal && f != DepthFunc::notequal) {
                EXPECT_EQ(band.lo[p * 4 + ch], want[ch]) << nameOf(f) << " channel " << ch;
                EXPECT_EQ(band.hi[p * 4 + ch], want[ch]) << nameOf(f) << " channel " << ch;
            } else {
                EXPECT_LE(band.lo[p * 4 + ch], want[ch]);
                EXPECT_GE(band.hi[p * 4 + ch], want[ch]);
            }
        }
    }
}

TEST(RasterDepth, DepthsEqualOnlyNominallyStillAcceptEitherFragment) {
    // The same quad, tilted so that its depth varies, drawn twice: an implementation's two
    // depths at a pixel may differ by its rounding, so the band holds both colors.
    Case c = orthoCase(8, 8);
    c.render.depthTest = true;
    for (Vec4d color : {Vec4d{0, 0, 1, 1}, Vec4d{0, 1, 0, 1}}) {
        Object o = quad({1.5, 1.5}, {0, 0, 0}, color);
        o.transform.rotateDegrees = 30.0;
        o.transform.rotateAxis = {0, 1, 0};
        c.objects.push_back(o);
    }
    BandImage band = render(c);
    std::size_t p = band.index(4, 3);
    EXPECT_EQ(band.nominal[p * 4 + 2], 1.f);  // LESS: the first drawn, nominally
    EXPECT_EQ(band.hi[p * 4 + 1], 1.f);       // but the second is allowed
    EXPECT_EQ(band.widest[p], Cause::depth);
}

TEST(RasterFacing, FrontFaceChoosesWhichWindingTwoSidedLightingLightsAsFront) {
    // A counter-clockwise quad facing the light: the front material (diffuse red) lights it
    // with n . l = 1, unless glFrontFace(GL_CW) makes it a back face, lit with -n: then only
    // the back material's ambient, times the global 0.2, remains.
    Case c = orthoCase(4, 4);
    c.render.lighting = true;
    c.lightModel.twoSide = true;
    c.lights.push_back(Light::defaults(0));
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.material.ambient = {0, 0, 0, 1};
    o.material.diffuse = {1, 0, 0, 1};
    Material back;
    back.ambient = {0, 0, 1, 1};
    back.diffuse = {0, 0, 0, 1};
    o.backMaterial = back;
    c.objects.push_back(o);
    for (FrontFace f : {FrontFace::ccw, FrontFace::cw}) {
        c.render.frontFace = f;
        BandImage band = render(c);
        std::size_t p = band.index(1, 1);
        EXPECT_NEAR(band.nominal[p * 4 + 0], f == FrontFace::ccw ? 1.0 : 0.0, 1e-6) << nameOf(f);
        EXPECT_NEAR(band.nominal[p * 4 + 2], f == FrontFace::ccw ? 0.0 : 0.2, 1e-6) << nameOf(f);
    }
}

}  // namespace
}  // namespace shadecheck
