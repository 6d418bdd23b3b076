// RowSpans (raster_setup.h) against the edge functions evaluated at every pixel of
// the box: no pixel the test would take lies outside the columns, for triangles of every
// shape, at every threshold; and for an ordinary triangle the columns are the covered
// pixels and at most one more at each end. centersNearVertices against boxes worked out by
// hand, and against the same test at threshold 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "raster_setup.h"

namespace shadecheck {
namespace {

SetupTriangle triangleOf(double ax, double ay, double bx, double by, double cx, double cy,
                         int width, int height) {
    SetupTriangle t;
    t.v = {WindowVertex{ax, ay, 0.5, 1.0, nullptr}, WindowVertex{bx, by, 0.5, 1.0, nullptr},
           WindowVertex{cx, cy, 0.5, 1.0, nullptr}};
    t.area = edge(t.v[0], t.v[1], t.v[2].x, t.v[2].y);
    if (t.area < 0.0) std::swap(t.v[1], t.v[2]);
    auto clampTo = [](double v, int size) {
        return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(size - 1)));
    };
    t.x0 = clampTo(std::floor(std::min({ax, bx, cx}) - 2.0), width);
    t.x1 = clampTo(std::ceil(std::max({ax, bx, cx}) + 2.0), width);
    t.y0 = clampTo(std::floor(std::min({ay, by, cy}) - 2.0), height);
    t.y1 = clampTo(std::ceil(std::max({ay, by, cy}) + 2.0), height);
    return t;
}

bool reaches(const SetupTriangle& t, int x, int y, const std::array<double, 3>& threshold) {
    for (std::size_t k = 0; k < 3; ++k) {
        const WindowVertex& a = t.v[static_cast<std::size_t>(kTriangleEdges[k].first)];
        const WindowVertex& b = t.v[static_cast<std::size_t>(kTriangleEdges[k].second)];
        if (!(edge(a, b, x + 0.5, y + 0.5) >= -threshold[k])) return false;
    }
    return true;
}

// Every pixel of the box the edge test takes is within the row's columns; returns how many.
int checkRows(const SetupTriangle& t, const std::array<double, 3>& threshold) {
    int taken = 0;
    for (int y = t.y0; y <= t.y1; ++y) {
        const Columns c = RowSpans(t, threshold).at(y);
        for (int x = t.x0; x <= t.x1; ++x)
            if (reaches(t, x, y, threshold)) {
                EXPECT_TRUE(x >= c.begin && x <= c.end)
                    << "pixel (" << x << ", " << y << ") is taken outside [" << c.begin << ", "
                    << c.end << "] of triangle (" << t.v[0].x << ", " << t.v[0].y << ") ("
                    << t.v[1].x << ", " << t.v[1].y << ") (" << t.v[2].x << ", " << t.v[2].y << ")";
                ++taken;
            }
    }
    return taken;
}

TEST(RowSpans, AnOrdinaryTriangleGetsItsPixelsAndAtMostOneMoreAtEachEnd) {
    const SetupTriangle t = triangleOf(2.2, 1.3, 17.6, 4.1, 8.4, 12.9, 32, 32);
    const std::array<double, 3> none{};
    EXPECT_GT(checkRows(t, none), 50);
    for (int y = t.y0; y <= t.y1; ++y) {
        const Columns c = RowSpans(t, none).at(y);
        int first = t.x1 + 1, last = t.x0 - 1;
        for (int x = t.x0; x <= t.x1; ++x)
            if (reaches(t, x, y, none)) first = std::min(first, x), last = std::max(last, x);
        if (first > last) {
            EXPECT_LE(c.end - c.begin, 1) << "row " << y;
            continue;
        }
        EXPECT_GE(first - c.begin, 0);
        EXPECT_LE(first - c.begin, 1) << "row " << y;
        EXPECT_LE(c.end - last, 1) << "row " << y;
    }
}

TEST(RowSpans, CentersExactlyOnAnEdgeAreKept) {
    // Edges through pixel centers: x = 4.5 and the diagonal through (4.5, 4.5).
    const SetupTriangle t = triangleOf(4.5, 0.5, 12.5, 8.5, 4.5, 8.5, 16, 16);
    const std::array<double, 3> none{};
    checkRows(t, none);
    for (int y = 0; y < 8; ++y) {
        const Columns c = RowSpans(t, none).at(y);
        EXPECT_LE(c.begin, 4) << "row " << y;
        EXPECT_GE(c.end, 4 + y) << "row " << y;
    }
}

TEST(CentersNearVertices, TheBoxIsThePixelsWhoseCentersTheVerticesSpan) {
    // Centers x + 0.5 in [2.2, 17.6] and y + 0.5 in [1.3, 12.9]: x 2..17, y 1..12.
    const PixelBox box = centersNearVertices(triangleOf(2.2, 1.3, 17.6, 4.1, 8.4, 12.9, 32, 32));
    EXPECT_EQ(box.x0, 2);
    EXPECT_EQ(box.x1, 17);
    EXPECT_EQ(box.y0, 1);
    EXPECT_EQ(box.y1, 12);
    // Clamped to the triangle's box, itself within the viewport.
    const PixelBox edge = centersNearVertices(triangleOf(-5.0, -5.0, 40.0, 3.0, 3.0, 40.0, 8, 8));
    EXPECT_EQ(edge.x0, 0);
    EXPECT_EQ(edge.x1, 7);
    EXPECT_EQ(edge.y0, 0);
    EXPECT_EQ(edge.y1, 7);
}

TEST(CentersNearVertices, ACenterWithinA1024thOfAPixelOfTheVerticesIsKept) {
    // Pixel 4's center is 4.5: 0.0005 beyond the vertices' largest x is kept, 0.0015 is not.
    EXPECT_EQ(centersNearVertices(triangleOf(1.0, 1.0, 4.4995, 2.0, 2.0, 6.0, 16, 16)).x1, 4);
    EXPECT_EQ(centersNearVertices(triangleOf(1.0, 1.0, 4.4985, 2.0, 2.0, 6.0, 16, 16)).x1, 3);
    EXPECT_EQ(centersNearVertices(triangleOf(4.5005, 1.0, 9.0, 2.0, 6.0, 6.0, 16, 16)).x0, 4);
    EXPECT_EQ(centersNearVertices(triangleOf(4.5015, 1.0, 9.0, 2.0, 6.0, 6.0, 16, 16)).x0, 5);
}

TEST(RowSpans, NoPixelTakenIsLeftOutOfRandomTriangles) {
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int taken = 0, onlyNear = 0;
    for (int i = 0; i < 3000; ++i) {
        // Ordinary, sliver, nearly horizontal and nearly vertical edges, vertices far
        // outside the box, on pixel centers, and thresholds from none to several pixels.
        auto coordinate = [&](int size) {
            switch (i % 5) {
                case 0:
                    return unit(rng) * size;
                case 1:
                    return std::floor(unit(rng) * size) + 0.5;
                case 2:
                    return (unit(rng) - 0.5) * 1e6;
                default:
                    return size * 0.5 + (unit(rng) - 0.5) * 8.0;
            }
        };
        double ax = coordinate(64), ay = coordinate(64), bx = coordinate(64), by = coordinate(64);
        double cx = coordinate(64), cy = coordinate(64);
        if (i % 7 == 0) by = ay + (unit(rng) - 0.5) * 1e-12;   // nearly horizontal
        if (i % 11 == 0) bx = ax + (unit(rng) - 0.5) * 1e-12;  // nearly vertical
        if (i % 13 == 0) cx = ax + (bx - ax) * 0.5, cy = ay + (by - ay) * 0.5 + 1e-9;  // sliver
        const SetupTriangle t = triangleOf(ax, ay, bx, by, cx, cy, 64, 64);
        if (!(t.area != 0.0 && std::isfinite(t.area))) continue;
        const double tolerance = (i % 3) * 0.75;
        std::array<double, 3> threshold{};
        for (std::size_t k = 0; k < 3; ++k) {
            const WindowVertex& a = t.v[static_cast<std::size_t>(kTriangleEdges[k].first)];
            const WindowVertex& b = t.v[static_cast<std::size_t>(kTriangleEdges[k].second)];
            threshold[k] = tolerance * std::hypot(b.x - a.x, b.y - a.y);
        }
        taken += checkRows(t, threshold);
        // The pixels the edge test takes with no tolerance lie near the vertices.
        const PixelBox box = centersNearVertices(t);
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x)
                if (reaches(t, x, y, {})) {
                    EXPECT_TRUE(box.contains(x, y))
                        << "pixel (" << x << ", " << y << "), triangle " << i;
                    ++onlyNear;
                }
    }
    EXPECT_GT(taken, 100000);
    EXPECT_GT(onlyNear, 20000);
}

}  // namespace
}  // namespace shadecheck
