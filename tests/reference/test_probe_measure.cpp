// The probes' exact mathematics, against closed forms computed here, and the measurement
// against synthetic driver images: an exact one is measured as exact and covered, one moved
// off the exact value or off the band is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "geometry.h"
#include "probe_measure.h"
#include "probes.h"

namespace shadecheck {
namespace {

TexelImage twoByTwo() {
    // Red channel 0, 60, 120, 240 at texels (0,0), (1,0), (0,1), (1,1).
    return TexelImage{
        2, 2, TexelFormat::rgba, {0, 0, 0, 255, 60, 0, 0, 255, 120, 0, 0, 255, 240, 0, 0, 255}};
}

TEST(ProbeMath, BilinearIsTheTexelAtItsCenterAndTheMeanBetweenFour) {
    const TexelImage image = twoByTwo();
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.25, 0.25, 0), 0.0);
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.75, 0.25, 0), 60.0 / 255);
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.75, 0.75, 0), 240.0 / 255);
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.5, 0.5, 0), (0.0 + 60 + 120 + 240) / 4 / 255);
    // A quarter of the way from texel (0,0)'s center to (1,0)'s: 3/4 * 0 + 1/4 * 60.
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.375, 0.25, 0), 15.0 / 255);
    // REPEAT: s = 0 lies halfway between texel 1 (wrapped from -1) and texel 0.
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.0, 0.25, 0), 30.0 / 255);
    EXPECT_DOUBLE_EQ(exactBilinear(image, 0.25, 0.25, 3), 1.0);
}

TEST(ProbeMath, NearestTakesTheTexelTheCoordinateFallsIn) {
    const TexelImage image = twoByTwo();
    EXPECT_DOUBLE_EQ(exactNearest(image, 0.49, 0.1, 0), 0.0);
    EXPECT_DOUBLE_EQ(exactNearest(image, 0.51, 0.1, 0), 60.0 / 255);
    EXPECT_DOUBLE_EQ(exactNearest(image, 1.6, 1.9, 0), 240.0 / 255);  // REPEAT
    EXPECT_DOUBLE_EQ(exactNearest(image, -0.2, 0.1, 0), 60.0 / 255);
}

TEST(ProbeMath, BarycentricWeightsSumToOneAndRejectOutsidePoints) {
    WindowTriangle t{{0, 4, 0}, {0, 0, 4}, {0, 0, 0}, {}, {}};
    double w[3];
    ASSERT_TRUE(barycentric(t, 1.0, 1.0, w));
    EXPECT_DOUBLE_EQ(w[0], 0.5);
    EXPECT_DOUBLE_EQ(w[1], 0.25);
    EXPECT_DOUBLE_EQ(w[2], 0.25);
    EXPECT_FALSE(barycentric(t, 3.0, 3.0, w));
}

const Probe& probeNamed(const std::vector<Probe>& probes, const std::string& id) {
    for (const Probe& p : probes)
        if (p.id == id) return p;
    ADD_FAILURE() << "no probe " << id;
    return probes.front();
}

// The image an exact filter gives: texcoords interpolated here in closed form. The aligned
// probe's quad is the viewport, texture coordinates (0, 0) at the bottom left: s = x / 64
// at window x, so the pixel center of column x samples at (x + 1/2) / 64.
FloatReadback exactAlignedImage(const Probe& p) {
    const TexelImage& texels = p.c.objects.front().texture->image;
    FloatReadback image(64, 64);
    for (int row = 0; row < 64; ++row)
        for (int x = 0; x < 64; ++x)
            for (int ch = 0; ch < 4; ++ch) {
                const double s = (x + 0.5) / 64, t = (63 - row + 0.5) / 64;
                image.pixel(x, row)[ch] = static_cast<float>(p.kind == ProbeKind::filterNearest
                                                                 ? exactNearest(texels, s, t, ch)
                                                                 : exactBilinear(texels, s, t, ch));
            }
    return image;
}

TEST(ProbeMeasure, AnExactFilterIsMeasuredExactAndCovered) {
    const std::vector<Probe> probes = probeCatalogue();
    for (const char* id : {"filter.linear.aligned", "filter.nearest.aligned"}) {
        const Probe& p = probeNamed(probes, id);
        Result<ProbeFigure> f =
            measureProbe(p, buildGeometry(p.c), exactAlignedImage(p), PrecisionProfile{});
        ASSERT_TRUE(f.ok()) << f.error().message;
        EXPECT_EQ(f->samples, 64 * 64 * 4) << id;
        EXPECT_LT(f->maxError, 1e-4) << id;  // the float image's own rounding
        EXPECT_EQ(f->outsideBand, 0) << id;
        EXPECT_TRUE(f->covered) << id;
    }
}

// An implementation that rounds the filtered value to 8 bits: every value on the grid,
// errors up to half an LSB, outside the weights' band in places but inside the band of a
// profile whose filtered value has the format's 8 bits (PrecisionProfile::filteredValueBits).
TEST(ProbeMeasure, AFilterRoundedToEightBitsIsSeenOnTheGridAndCoveredByTheFormatsPrecision) {
    const std::vector<Probe> probes = probeCatalogue();
    const Probe& p = probeNamed(probes, "filter.linear.aligned");
    FloatReadback image = exactAlignedImage(p);
    for (float& v : image.rgba) v = static_cast<float>(std::round(v * 255.0) / 255.0);
    Result<ProbeFigure> f = measureProbe(p, buildGeometry(p.c), image, PrecisionProfile{});
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_DOUBLE_EQ(f->onGrid, 1.0);
    EXPECT_GT(f->maxError, 0.4);
    EXPECT_LE(f->maxError, 0.5 + 1e-4);
    EXPECT_EQ(f->outsideBand, 0);
    EXPECT_GT(f->outsideWeightsBand, 0);  // the weights alone do not allow it
    EXPECT_GT(f->beyondWeightsBand, 0.0);
    EXPECT_TRUE(f->covered);
    // A profile whose filtered value is exact does not cover it.
    PrecisionProfile exact;
    exact.filteredValueBits = 0;
    Result<ProbeFigure> strict = measureProbe(p, buildGeometry(p.c), image, exact);
    ASSERT_TRUE(strict.ok()) << strict.error().message;
    EXPECT_GT(strict->outsideBand, 0);
    EXPECT_EQ(strict->outsideWeightsBand, -1);
    EXPECT_FALSE(strict->covered);
}

TEST(ProbeMeasure, AFilterTwoLsbOffIsNotCovered) {
    const std::vector<Probe> probes = probeCatalogue();
    const Probe& p = probeNamed(probes, "filter.linear.aligned");
    FloatReadback image = exactAlignedImage(p);
    image.pixel(10, 20)[1] += 2.0f / 255;
    Result<ProbeFigure> f = measureProbe(p, buildGeometry(p.c), image, PrecisionProfile{});
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_NEAR(f->maxError, 2.0, 1e-3);
    EXPECT_GE(f->outsideBand, 1);
    EXPECT_FALSE(f->covered);
}

// Edges followed to 2^-k: white where the strip's left edge is left of the pixel center.
FloatReadback subpixelImage(int followedTo, bool horizontalEdges) {
    FloatReadback image(64, 64);
    for (int k = 1; k <= kMaxSubpixelStep; ++k)
        for (int side = 0; side < 2; ++side)
            for (int r = 0; r < 2; ++r) {
                const bool inside = side == 0;
                const bool drawn = k <= followedTo ? inside : true;  // coarser: both covered
                const int across = 2 * (2 * (k - 1) + side) + r;
                float* p = horizontalEdges ? image.pixel(across, 63 - kSubpixelColumn)
                                           : image.pixel(kSubpixelColumn, 63 - across);
                for (int ch = 0; ch < 4; ++ch) p[ch] = drawn ? 1.0f : 0.0f;
            }
    return image;
}

TEST(ProbeMeasure, SubpixelBitsAreTheFinestStepFollowed) {
    const std::vector<Probe> probes = probeCatalogue();
    for (const char* id : {"subpixel.edges", "subpixel.rows"}) {
        const Probe& p = probeNamed(probes, id);
        PrecisionProfile eight;
        eight.subpixelBits = 8;
        Result<ProbeFigure> f =
            measureProbe(p, buildGeometry(p.c), subpixelImage(8, p.horizontalEdges), eight);
        ASSERT_TRUE(f.ok()) << f.error().message;
        EXPECT_EQ(f->maxError, 8.0) << id;
        EXPECT_TRUE(f->covered) << id;
        f = measureProbe(p, buildGeometry(p.c), subpixelImage(5, p.horizontalEdges), eight);
        ASSERT_TRUE(f.ok());
        EXPECT_EQ(f->maxError, 5.0) << id;
        EXPECT_FALSE(f->covered) << id;  // advertises 8, snaps coarser
        // The other orientation's image: the examined pixels are all background.
        f = measureProbe(p, buildGeometry(p.c), subpixelImage(16, !p.horizontalEdges), eight);
        ASSERT_TRUE(f.ok());
        EXPECT_EQ(f->maxError, 0.0) << id;
    }
}

// The subpixel probes' strips, as the reference draws them: the geometry puts each near edge
// where the probe says (exact in float32).
TEST(ProbeMeasure, TheSubpixelStripsHaveTheirEdgesWhereTheProbeSays) {
    const std::vector<Probe> probes = probeCatalogue();
    for (const char* id : {"subpixel.edges", "subpixel.rows"}) {
        const Probe& p = probeNamed(probes, id);
        const std::vector<WindowTriangle> tris = windowTriangles(p.c, buildGeometry(p.c));
        ASSERT_EQ(tris.size(), 2u * 2 * kMaxSubpixelStep);
        for (int k = 1; k <= kMaxSubpixelStep; ++k)
            for (int side = 0; side < 2; ++side) {
                const WindowTriangle& t = tris[static_cast<std::size_t>(4 * (k - 1) + 2 * side)];
                const double* c = p.horizontalEdges ? t.y : t.x;
                const double step = std::ldexp(1.0, -k);
                EXPECT_EQ(std::min({c[0], c[1], c[2]}),
                          kSubpixelColumn + 0.5 + (side == 0 ? -step : step))
                    << id << " k " << k;
            }
    }
}

// The tilted plane's window z, in closed form: the quad's normal is R (0, 0, 1), R the
// rotation by 35 degrees about (1, 0.6, 0)/|.|, through (0, 0, -0.5); glOrtho's near -4 and
// far 4 give window z = (-z_eye + 4) / 8.
TEST(ProbeMeasure, DepthOfTheTiltedPlaneAgainstItsPlaneEquation) {
    const std::vector<Probe> probes = probeCatalogue();
    const Probe& p = probeNamed(probes, "depth.plane");
    const double len = std::sqrt(1.0 + 0.36), ax = 1.0 / len, ay = 0.6 / len;
    const double th = 35.0 * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
    // Rodrigues: R e_z for the axis (ax, ay, 0).
    const double nx = ay * s, ny = -ax * s, nz = c;
    FloatReadback image(64, 64);
    image.depth.resize(64 * 64);
    for (int row = 0; row < 64; ++row)
        for (int x = 0; x < 64; ++x) {
            const double xe = (x + 0.5) / 32 - 1, ye = (63 - row + 0.5) / 32 - 1;
            const double ze = -0.5 - (nx * xe + ny * ye) / nz;
            image.depth[image.index(x, row)] = static_cast<float>((-ze + 4.0) / 8.0);
        }
    Result<ProbeFigure> f = measureProbe(p, buildGeometry(p.c), image, PrecisionProfile{});
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_EQ(f->samples, 64 * 64);
    // The float32 vertices and the float32 image: a few units of 2^-24, no more.
    EXPECT_LT(f->maxError, 8.0);
    EXPECT_TRUE(f->covered);
    image.depth[100] += 1e-3f;  // beyond any band of window z
    f = measureProbe(p, buildGeometry(p.c), image, PrecisionProfile{});
    ASSERT_TRUE(f.ok());
    EXPECT_FALSE(f->covered);
}

TEST(ProbeMeasure, ADepthProbeWithoutDepthIsAnError) {
    const std::vector<Probe> probes = probeCatalogue();
    const Probe& p = probeNamed(probes, "depth.constant");
    Result<ProbeFigure> f =
        measureProbe(p, buildGeometry(p.c), FloatReadback(64, 64), PrecisionProfile{});
    ASSERT_FALSE(f.ok());
    EXPECT_NE(f.error().message.find("no depth"), std::string::npos);
}

TEST(ProbeMeasure, AnImageOfTheWrongSizeIsAnError) {
    const std::vector<Probe> probes = probeCatalogue();
    const Probe& p = probeNamed(probes, "lighting.vertex");
    EXPECT_FALSE(measureProbe(p, buildGeometry(p.c), FloatReadback(8, 8), PrecisionProfile{}).ok());
}

TEST(Probes, TheCatalogueIsDeterministicAndItsIdsUnique) {
    const std::vector<Probe> a = probeCatalogue(), b = probeCatalogue();
    ASSERT_EQ(a.size(), b.size());
    std::set<std::string> ids;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE(ids.insert(a[i].id).second) << a[i].id;
        EXPECT_EQ(a[i].c.id, "probe." + a[i].id);
        if (a[i].c.objects.front().texture) {
            EXPECT_EQ(a[i].c.objects.front().texture->image.texels,
                      b[i].c.objects.front().texture->image.texels);
        }
    }
    // The constant probe's texels are all (128, 128, 230, 255).
    const TexelImage& constant =
        probeNamed(a, "filter.linear.constant").c.objects.front().texture->image;
    for (std::size_t i = 0; i < constant.texels.size(); i += 4)
        EXPECT_EQ(std::vector<int>(constant.texels.begin() + static_cast<long>(i),
                                   constant.texels.begin() + static_cast<long>(i) + 4),
                  (std::vector<int>{128, 128, 230, 255}));
}

}  // namespace
}  // namespace shadecheck
