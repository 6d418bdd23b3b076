#include <gtest/gtest.h>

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

}  // namespace
}  // namespace shadecheck
