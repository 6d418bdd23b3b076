#include <gtest/gtest.h>

#include "depth_order.h"

namespace shadecheck {
namespace {

RenderState depthTested(DepthFunc f) {
    RenderState r;
    r.depthTest = true;
    r.depthFunc = f;
    return r;
}

TEST(DepthOrder, LessTakesTheNearerAndAmongEqualDepthsTheFirstDrawn) {
    const RenderState r = depthTested(DepthFunc::less);
    EXPECT_TRUE(depthKey(r, 0.25, false, 5) < depthKey(r, 0.5, false, 0));
    EXPECT_TRUE(depthKey(r, 0.5, false, 0) < depthKey(r, 0.5, false, 1));
    EXPECT_FALSE(depthKey(r, 0.5, false, 1) < depthKey(r, 0.5, false, 0));
}

TEST(DepthOrder, LequalTakesTheLastDrawnAmongEqualDepths) {
    const RenderState r = depthTested(DepthFunc::lequal);
    EXPECT_TRUE(depthKey(r, 0.5, false, 1) < depthKey(r, 0.5, false, 0));
    EXPECT_TRUE(depthKey(r, 0.25, false, 0) < depthKey(r, 0.5, false, 1));
}

TEST(DepthOrder, GreaterTakesTheFartherAndGequalTheLastDrawnOfEqualDepths) {
    const RenderState g = depthTested(DepthFunc::greater);
    EXPECT_TRUE(depthKey(g, 0.75, false, 3) < depthKey(g, 0.5, false, 0));
    EXPECT_TRUE(depthKey(g, 0.5, false, 0) < depthKey(g, 0.5, false, 1));
    const RenderState ge = depthTested(DepthFunc::gequal);
    EXPECT_TRUE(depthKey(ge, 0.5, false, 1) < depthKey(ge, 0.5, false, 0));
}

TEST(DepthOrder, AlwaysAndNoDepthTestTakeTheLastDrawnWhateverTheDepth) {
    RenderState off;
    off.depthTest = false;
    for (const RenderState& r : {depthTested(DepthFunc::always), off}) {
        EXPECT_TRUE(depthKey(r, 0.9, false, 2) < depthKey(r, 0.1, false, 1));
        EXPECT_FALSE(depthKey(r, 0.1, false, 1) < depthKey(r, 0.9, false, 2));
    }
}

TEST(DepthOrder, EqualAndNotequalOrderNoFragments) {
    EXPECT_FALSE(ordersFragments(depthTested(DepthFunc::equal)));
    EXPECT_FALSE(ordersFragments(depthTested(DepthFunc::notequal)));
    EXPECT_TRUE(ordersFragments(depthTested(DepthFunc::less)));
    RenderState off;
    off.depthTest = false;
    off.depthFunc = DepthFunc::equal;  // no test: the function does not apply
    EXPECT_TRUE(ordersFragments(off));
}

TEST(DepthOrder, ADefaultKeyIsFarAndLosesToEveryFragment) {
    const RenderState r = depthTested(DepthFunc::less);
    EXPECT_TRUE(DepthKey{}.far());
    EXPECT_FALSE(depthKey(r, 1.0, false, 0).far());
    EXPECT_TRUE(depthKey(r, 1.0, false, 0) < DepthKey{});
}

}  // namespace
}  // namespace shadecheck
