#include "case_limits.h"

#include <variant>

namespace shadecheck {

namespace {

// Two triangles per cell of a grid, and per quad; a sphere's cells at the poles have one
// edge of no length, and one triangle each.
struct Triangles {
    std::size_t operator()(const Torus& t) const { return cells(t.N1, t.N2); }
    std::size_t operator()(const Sphere& s) const { return cells(s.slices, s.stacks - 1); }
    std::size_t operator()(const PlaneGrid& p) const { return cells(p.cellsX, p.cellsY); }
    std::size_t operator()(const Quad&) const { return 2; }
    static std::size_t cells(int nu, int nv) {
        return 2 * static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv);
    }
};

}  // namespace

std::size_t triangleCount(const Shape& shape) {
    return std::visit(Triangles{}, shape);
}

std::vector<LimitBreach> limitBreaches(const Case& c) {
    std::vector<LimitBreach> out;
    const std::size_t pixels =
        static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
    if (pixels > kMaxPixels)
        out.push_back({"image", "the image is " + std::to_string(c.width) + "x" +
                                    std::to_string(c.height) + " = " + std::to_string(pixels) +
                                    " pixels: a case may have at most " +
                                    std::to_string(kMaxPixels) + " (2048x2048)"});
    std::size_t triangles = 0;
    for (const Object& o : c.objects) triangles += triangleCount(o.shape);
    if (triangles > kMaxTriangles)
        out.push_back({"objects", "the objects have " + std::to_string(triangles) +
                                      " triangles: a case may have at most " +
                                      std::to_string(kMaxTriangles) + " (2^20)"});
    return out;
}

}  // namespace shadecheck
