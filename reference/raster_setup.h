// Triangle setup, once per triangle before any pixel is drawn: each primitive clipped against
// the near and far planes (GL 2.1 section 2.12), taken to window coordinates, given its
// facing from its signed area (2.6.1) and drawn as a fan; the edges that the triangles of a
// mesh share; and, for each strip of rows, the triangles that reach it, in draw order, so
// that threads given disjoint strips rasterize without touching each other's pixels.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "case.h"
#include "edges.h"
#include "geometry.h"
#include "precision.h"
#include "vertex_stage.h"

namespace shadecheck {

// How far (pixels) a vertex may land from where the reference puts it: half a subpixel step
// in each axis, plus the float error of the transform at this viewport size.
double vertexPositionError(const Case& c, const PrecisionProfile& precision);

// A triangle ready to rasterize: counter-clockwise on screen, positive area.
struct SetupTriangle {
    std::array<WindowVertex, 3> v{};
    double area = 0.0;                   // the edge function of v0 -> v1 at v2: twice the area
    double inverseArea = 0.0;            // 1 / area, where that is finite; else 0
    std::array<double, 3> edgeLength{};  // with bands only (setUpTriangles)
    // Edge k (v1 -> v2, v2 -> v0, v0 -> v1) is run the other way by another triangle: a
    // shared edge, whose pixels the tie rule gives to exactly one of the two.
    std::array<bool, 3> shared{};
    bool front = true;                   // its facing, for two-sided lighting
    bool exactDepth = false;             // window z is the same at its three vertices
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // the pixels it may reach, inclusive (GL window y)
    const Object* object = nullptr;
    std::size_t sequence = 0;               // its primitive's place in the draw order
    const ClipVertex* provoking = nullptr;  // flat shading: whose color it takes
};

// The edges of triangle k: (v1, v2), (v2, v0), (v0, v1).
constexpr std::array<std::pair<int, int>, 3> kTriangleEdges = {{{1, 2}, {2, 0}, {0, 1}}};

// The window barycentrics of a point from its edge functions e (edges as kTriangleEdges):
// e_k / area, as products with 1 / area (a division per triangle, not three per pixel).
inline void barycentrics(const SetupTriangle& t, const double (&e)[3], double (&b)[3]) {
    for (int k = 0; k < 3; ++k) b[k] = t.inverseArea != 0.0 ? e[k] * t.inverseArea : e[k] / t.area;
}

// Columns [begin, end], inclusive (begin > end: none).
struct Columns {
    int begin = 0;
    int end = -1;
};

// Pixels [x0, x1] x [y0, y1], inclusive (GL window y); empty where x0 > x1 or y0 > y1.
struct PixelBox {
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
    bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// The pixels of the triangle's box whose centers lie within the box of its vertices, give or
// take 1/1024 pixel and the coordinates' rounding. Outside the vertices an edge function is
// negative, so the tie rule takes no pixel there: the nominal decision looks no further.
PixelBox centersNearVertices(const SetupTriangle& t);

// The columns of row y (GL window y) within the triangle's box whose centers may have
// edge(a, b, x + 0.5, y + 0.5) >= -threshold[k] for every edge k, as that function is
// evaluated in double: a superset, wider by the function's rounding error and half a pixel,
// so that testing only these columns decides every pixel as testing the whole box does.
// What does not change from row to row is worked out once per triangle.
class RowSpans {
  public:
    RowSpans(const SetupTriangle& t, const std::array<double, 3>& threshold);
    Columns at(int y) const;

  private:
    struct Edge {
        double ax, ay, dx, dy;
        double absDx;      // |dx|
        double rowFree;    // the magnitude's terms that do not depend on the row
        double threshold;  // the edge's threshold
    };
    std::array<Edge, 3> edges_{};
    int count_ = 0;  // the edges that are not horizontal, first in edges_
    int x0_, x1_;
};

struct TriangleSetup {
    // In draw order: the triangles of one part, then of the next. Each thread's part stays
    // where it was set up (joined into one vector, they were a serial copy of them all).
    std::vector<std::vector<SetupTriangle>> parts;
    int stripHeight = 16;
    std::vector<std::vector<const SetupTriangle*>> strips;  // per strip of rows, in draw order
    std::vector<std::deque<ClipVertex>> clipped;            // the vertices clipping made
};

// Every primitive of the geometry set up. `margin`: pixels beyond its edges a triangle may
// still reach (the snapping tolerance). `forBands`: whether to find the edges' lengths and
// the shared edges, which the band needs and the nominal image does not.
TriangleSetup setUpTriangles(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                             const PrecisionProfile& precision, double margin, bool forBands);

}  // namespace shadecheck
