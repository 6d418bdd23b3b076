// The silhouette and the interior (coverage_regions.h): the regions from two coverages, a
// difference split by them, and a sphere's regions against its outline in closed form.
#include "coverage_regions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadecheck {
namespace {

using T = TessellatedCoverage;

TEST(CoverageRegions, InteriorWhereBothSurelyCoverBackgroundWhereNeitherMayElseSilhouette) {
    const std::vector<std::uint8_t> exact = {1, 1, 1, 0, 0, 0};
    const std::vector<T> tess = {T::covered, T::maybe, T::none, T::covered, T::maybe, T::none};
    CoverageRegions r = coverageRegions(3, 2, exact, tess);
    const std::vector<Region> expected = {Region::interior,   Region::silhouette,
                                          Region::silhouette, Region::silhouette,
                                          Region::silhouette, Region::background};
    EXPECT_EQ(r.region, expected);
    EXPECT_EQ(r.count(Region::interior), 1u);
    EXPECT_EQ(r.count(Region::silhouette), 4u);
    EXPECT_EQ(r.count(Region::background), 1u);
}

TEST(CoverageRegions, SplitsADifferenceIntoTheMaxMeanAndShareOverOneLsbOfEachRegion) {
    CoverageRegions r{3,
                      2,
                      {Region::interior, Region::interior, Region::interior, Region::silhouette,
                       Region::silhouette, Region::background}};
    // Interior 0.5, 1.0, 2.5: max 2.5, mean 4/3, one of three above 1 LSB (1.0 is not).
    // Silhouette 255, 3: max 255, mean 129, both above. The background's 7 counts nowhere.
    CoverageSplit s = splitByRegion({0.5f, 1.0f, 2.5f, 255.f, 3.f, 7.f}, r);
    EXPECT_EQ(s.interior.pixels, 3u);
    EXPECT_DOUBLE_EQ(s.interior.maxLsb, 2.5);
    EXPECT_DOUBLE_EQ(s.interior.meanLsb, 4.0 / 3.0);
    EXPECT_DOUBLE_EQ(s.interior.fractionOver1Lsb, 1.0 / 3.0);
    EXPECT_EQ(s.silhouette.pixels, 2u);
    EXPECT_DOUBLE_EQ(s.silhouette.maxLsb, 255.0);
    EXPECT_DOUBLE_EQ(s.silhouette.meanLsb, 129.0);
    EXPECT_DOUBLE_EQ(s.silhouette.fractionOver1Lsb, 1.0);
    EXPECT_EQ(s.backgroundPixels, 1u);
}

TEST(CoverageRegions, AnEmptyRegionHasNoPixelsAndZeros) {
    CoverageSplit s = splitByRegion({4.f}, CoverageRegions{1, 1, {Region::interior}});
    EXPECT_EQ(s.silhouette.pixels, 0u);
    EXPECT_EQ(s.silhouette.meanLsb, 0.0);
    EXPECT_EQ(s.interior.fractionOver1Lsb, 1.0);
}

TEST(CoverageRegions, ACoarseSpheresSilhouetteIsTheRingBetweenItsOutlineAndItsPolygon) {
    // A sphere of radius 0.7 in an orthographic view of [-1, 1]^2 at 64 x 64 pixels (32 per
    // unit), tessellated in 8 slices and 4 stacks: seen from the side its vertices project to
    // a regular octagon with corners on the circle, whose edges lie 0.7 cos(22.5 deg) =
    // 0.6467 from the center. A pixel center nearer than 0.62 is covered by both, one farther
    // than 0.72 by neither.
    Case c;
    c.width = c.height = 64;
    c.camera.projection = Orthographic{-1, 1, -1, 1, 0.5, 10.0};
    c.camera.eye = {0, 0, 2};
    c.camera.center = {0, 0, 0};
    Object o;
    o.shape = Sphere{0.7, 8, 4};
    c.objects.push_back(o);
    CoverageRegions r = caseRegions(c, buildGeometry(c));
    ASSERT_EQ(r.region.size(), 4096u);
    auto at = [](int i) { return (2 * i + 1) / 64.0 - 1.0; };
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            double rho = std::hypot(at(x), at(y));
            Region got = r.region[(63 - y) * 64 + x];  // row 0 is the top
            if (rho < 0.62) {
                EXPECT_EQ(got, Region::interior) << x << "," << y;
            } else if (rho > 0.72) {
                EXPECT_EQ(got, Region::background) << x << "," << y;
            }
        }
    // The center (0.609, 0.266), 0.665 from the center at 23.6 degrees: inside the circle,
    // outside the octagon's edge (0.6468 away in that direction): silhouette.
    EXPECT_EQ(r.region[(63 - 40) * 64 + 51], Region::silhouette);
    EXPECT_EQ(r.count(Region::silhouette) + r.count(Region::interior) + r.count(Region::background),
              4096u);
}

}  // namespace
}  // namespace shadecheck
