#include <gtest/gtest.h>

#include "edges.h"

namespace shadecheck {
namespace {

WindowVertex at(double x, double y) {
    return {x, y, 0.0, 1.0, nullptr};
}

TEST(Edges, EdgeFunctionIsTwiceTheSignedAreaPositiveOnTheLeft) {
    // a -> b along +x: (2, 3) lies left of it; the triangle (0,0), (4,0), (2,3) has area 6.
    EXPECT_DOUBLE_EQ(edge(at(0, 0), at(4, 0), 2, 3), 12.0);
    EXPECT_DOUBLE_EQ(edge(at(0, 0), at(4, 0), 2, -3), -12.0);
    EXPECT_DOUBLE_EQ(edge(at(0, 0), at(4, 0), 7, 0), 0.0);  // on the line
}

TEST(Edges, TieRuleGivesAnEdgeToExactlyOneOfItsTwoDirections) {
    EXPECT_TRUE(ownsEdge(at(0, 0), at(0, 1)));   // up
    EXPECT_FALSE(ownsEdge(at(0, 1), at(0, 0)));  // down
    EXPECT_TRUE(ownsEdge(at(1, 0), at(0, 0)));   // horizontal, left
    EXPECT_FALSE(ownsEdge(at(0, 0), at(1, 0)));  // horizontal, right
    EXPECT_TRUE(ownsEdge(at(1, 0), at(0, 2)) != ownsEdge(at(0, 2), at(1, 0)));
}

TEST(Edges, AnEdgeHasOneKeyBothWaysAndIsSealedOnlyWhenRunBothWays) {
    const WindowVertex a = at(1, 2), b = at(3, 1);
    EXPECT_EQ(edgeKey(a, b), edgeKey(b, a));
    EXPECT_FALSE(edgeKey(a, b) == edgeKey(a, at(3, 2)));
    EXPECT_NE(forward(a, b), forward(b, a));
    EdgeUse use;
    use.run(forward(a, b));
    use.run(forward(a, b));
    EXPECT_FALSE(use.sealed());  // a silhouette: two triangles on one side
    use.run(forward(b, a));
    EXPECT_TRUE(use.sealed());
}

}  // namespace
}  // namespace shadecheck
