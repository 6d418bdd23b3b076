// The edges of a window-space triangle as the rasterizer decides coverage (GL 2.1 section
// 3.5.1): the edge function, the tie rule for a center on an edge, and the edges two
// triangles of a mesh share.
#pragma once

#include <cstddef>
#include <tuple>

namespace shadecheck {

struct ClipVertex;

// A window-space vertex of a triangle being rasterized.
struct WindowVertex {
    double x, y, z, invW;
    const ClipVertex* attributes;
};

// An edge by its window-space ends, in a canonical order: two triangles of a mesh that
// share an edge produce the same key, since they project the same float vertices.
struct EdgeKey {
    double ax, ay, bx, by;
    bool operator==(const EdgeKey&) const = default;
};
inline EdgeKey edgeKey(const WindowVertex& a, const WindowVertex& b) {
    if (std::tie(a.x, a.y) < std::tie(b.x, b.y)) return {a.x, a.y, b.x, b.y};
    return {b.x, b.y, a.x, a.y};
}
// Whether a -> b runs in the key's order.
inline bool forward(const WindowVertex& a, const WindowVertex& b) {
    return std::tie(a.x, a.y) < std::tie(b.x, b.y);
}
// Which ways triangles, wound counter-clockwise on screen, have run along an edge. Only an
// edge run both ways has its two triangles on opposite sides of it; at a silhouette a front
// and a back triangle fold onto the same side and run it the same way.
struct EdgeUse {
    bool forward = false;
    bool backward = false;
    void run(bool forwardWay) { (forwardWay ? forward : backward) = true; }
    bool sealed() const { return forward && backward; }
};

// The edge function of a -> b at p: positive on the left, twice the signed area.
inline double edge(const WindowVertex& a, const WindowVertex& b, double px, double py) {
    return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}
// The tie rule for a center exactly on an edge: an edge owns its pixels if it points up
// (or, horizontal, left). A shared edge runs opposite ways in its two triangles, so
// exactly one of them draws each pixel on it.
inline bool ownsEdge(const WindowVertex& a, const WindowVertex& b) {
    return b.y > a.y || (b.y == a.y && b.x < a.x);
}

}  // namespace shadecheck
