#include "raster_setup.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "camera.h"
#include "parallel.h"

namespace shadecheck {

double vertexPositionError(const Case& c, const PrecisionProfile& precision) {
    return std::ldexp(0.5, -precision.subpixelBits) +
           precision.relativeError * std::max(c.width, c.height);
}

namespace {

// A primitive of the geometry: three consecutive vertices drawn with one object's state.
struct Primitive {
    std::size_t firstVertex = 0;
    const Object* object = nullptr;
};

class Setup {
  public:
    Setup(const Case& c, const VertexStage& stage, const PrecisionProfile& precision, double margin,
          bool edgeLengths)
        : c_(c), stage_(stage), precision_(precision), margin_(margin), edgeLengths_(edgeLengths) {}

    // The primitive's fan triangles appended to `out`; vertices clipping makes go to `store`.
    void primitive(const Primitive& p, std::size_t sequence, std::vector<SetupTriangle>& out,
                   std::deque<ClipVertex>& store) const {
        const std::array<std::uint32_t, 3> distinct = {stage_.vertexOf[p.firstVertex],
                                                       stage_.vertexOf[p.firstVertex + 1],
                                                       stage_.vertexOf[p.firstVertex + 2]};
        const std::array<const ClipVertex*, 3> tri = {&stage_.vertices[distinct[0]],
                                                      &stage_.vertices[distinct[1]],
                                                      &stage_.vertices[distinct[2]]};
        // Flat shading: the provoking vertex, GL's last (section 2.14.7), or the first where
        // the API being judged takes that one. Clipping keeps its color on every new vertex.
        const ClipVertex* provoking = nullptr;
        if (c_.render.shadeModel == ShadeModel::flat)
            provoking =
                tri[precision_.provokingVertex == PrecisionProfile::ProvokingVertex::last ? 2 : 0];
        // Most triangles lie within the near and far planes: those need no clipping, and no
        // copies of their vertices. A triangle clipped by two planes has at most 5 vertices.
        std::array<WindowVertex, 8> win;
        std::size_t n = 3;
        auto inside = [](const ClipVertex* v) {
            return v->clip.w + v->clip.z >= 0.0 && v->clip.w - v->clip.z >= 0.0;
        };
        if (std::all_of(tri.begin(), tri.end(), inside)) {
            for (std::size_t i = 0; i < 3; ++i) win[i] = stage_.window[distinct[i]];
        } else {
            std::vector<ClipVertex> clipped =
                clipNearFar({*tri[0], *tri[1], *tri[2]}, c_.render.texcoordInterpolation);
            n = std::min(clipped.size(), win.size());
            if (n < 3) return;
            for (std::size_t i = 0; i < n; ++i) {
                store.push_back(clipped[i]);
                const Vec4d w = windowFromClip(store.back().clip, c_.width, c_.height);
                win[i] = {w.x, w.y, w.z, w.w, &store.back()};
            }
        }
        double area = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const WindowVertex& a = win[i];
            const WindowVertex& b = win[(i + 1) % n];
            area += a.x * b.y - b.x * a.y;
        }
        // The facing, from the clipped polygon's signed area (2.6.1): counter-clockwise is
        // front unless glFrontFace says clockwise.
        const bool counterClockwise = area > 0.0, clockwise = area < 0.0;
        const bool front = (c_.render.frontFace == FrontFace::ccw ? counterClockwise : clockwise) ||
                           !c_.lightModel.twoSide;
        for (std::size_t i = 1; i + 1 < n; ++i) {
            SetupTriangle t;
            t.v = {win[0], win[i], win[i + 1]};
            t.front = front;
            t.object = p.object;
            t.sequence = sequence;
            t.provoking = provoking;
            if (triangle(t)) out.push_back(t);
        }
    }

  private:
    // Orders the triangle counter-clockwise and finds the pixels it may reach; false for a
    // triangle of no area.
    bool triangle(SetupTriangle& t) const {
        auto& v = t.v;
        t.area = edge(v[0], v[1], v[2].x, v[2].y);
        if (t.area == 0.0 || !std::isfinite(t.area)) return false;
        if (t.area < 0.0) {
            std::swap(v[1], v[2]);
            t.area = -t.area;
        }
        t.inverseArea = 1.0 / t.area;
        if (!std::isfinite(t.inverseArea)) t.inverseArea = 0.0;
        for (int e = 0; e < 3 && edgeLengths_; ++e) {
            const WindowVertex& a = v[kTriangleEdges[e].first];
            const WindowVertex& b = v[kTriangleEdges[e].second];
            t.edgeLength[e] = std::hypot(b.x - a.x, b.y - a.y);
        }
        t.exactDepth = v[0].z == v[1].z && v[1].z == v[2].z;
        // The bounding box within the viewport (clamped before the conversion to int); a
        // triangle wholly outside reaches no pixel, but its edges still count as shared.
        const double lowX = std::floor(std::min({v[0].x, v[1].x, v[2].x}) - margin_);
        const double highX = std::ceil(std::max({v[0].x, v[1].x, v[2].x}) + margin_);
        const double lowY = std::floor(std::min({v[0].y, v[1].y, v[2].y}) - margin_);
        const double highY = std::ceil(std::max({v[0].y, v[1].y, v[2].y}) + margin_);
        auto pixel = [](double coordinate, int size) {
            return static_cast<int>(std::clamp(coordinate, 0.0, static_cast<double>(size - 1)));
        };
        if (highX < 0.0 || highY < 0.0 || lowX > c_.width - 1 || lowY > c_.height - 1) {
            t.y0 = 1, t.y1 = 0;  // no row
            return true;
        }
        t.x0 = pixel(lowX, c_.width);
        t.x1 = pixel(highX, c_.width);
        t.y0 = pixel(lowY, c_.height);
        t.y1 = pixel(highY, c_.height);
        return true;
    }

    const Case& c_;
    const VertexStage& stage_;
    const PrecisionProfile& precision_;
    double margin_;
    bool edgeLengths_;
};

// Which ways triangles, wound counter-clockwise on screen, run along each edge: an
// open-addressing table over the edges' window-space ends. A slot names the first edge of
// its key as (triangle, edge), so it holds no copy of the key.
class EdgeTable {
  public:
    explicit EdgeTable(const std::vector<SetupTriangle*>& triangles) : triangles_(triangles) {
        std::size_t capacity = 16;
        while (capacity < 2 * 3 * triangles.size()) capacity *= 2;
        slots_.resize(capacity);
        mask_ = capacity - 1;
    }

    // The slot of triangle t's edge e, marked as run in its direction.
    std::uint32_t add(std::size_t t, int e) {
        const auto [a, b] = ends(t, e);
        const EdgeKey key = edgeKey(a, b);
        for (std::size_t h = hash(key) & mask_;; h = (h + 1) & mask_) {
            Slot& s = slots_[h];
            if (s.edge == 0) s.edge = static_cast<std::uint32_t>(3 * t + e + 1);
            const auto [sa, sb] = ends((s.edge - 1) / 3, static_cast<int>((s.edge - 1) % 3));
            if (edgeKey(sa, sb) == key) {
                s.use.run(forward(a, b));
                return static_cast<std::uint32_t>(h);
            }
        }
    }
    bool sealed(std::uint32_t slot) const { return slots_[slot].use.sealed(); }

  private:
    struct Slot {                // 8 bytes
        std::uint32_t edge = 0;  // 3 triangle + edge + 1; 0: empty
        EdgeUse use;
    };
    std::pair<const WindowVertex&, const WindowVertex&> ends(std::size_t t, int e) const {
        return {triangles_[t]->v[kTriangleEdges[e].first],
                triangles_[t]->v[kTriangleEdges[e].second]};
    }
    static std::size_t hash(const EdgeKey& k) {
        std::uint64_t h = 0;
        for (double d : {k.ax, k.ay, k.bx, k.by}) {
            d += 0.0;  // -0 and +0 are one coordinate
            std::uint64_t bits;
            std::memcpy(&bits, &d, sizeof bits);
            h = (h ^ bits) * 0xff51afd7ed558ccdull;
            h ^= h >> 29;
        }
        return static_cast<std::size_t>(h);
    }
    const std::vector<SetupTriangle*>& triangles_;
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
};

void markSharedEdges(std::vector<std::vector<SetupTriangle>>& parts) {
    std::vector<SetupTriangle*> triangles;
    for (std::vector<SetupTriangle>& part : parts)
        for (SetupTriangle& t : part) triangles.push_back(&t);
    EdgeTable table(triangles);
    std::vector<std::uint32_t> slots(3 * triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int e = 0; e < 3; ++e) slots[3 * t + e] = table.add(t, e);
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int e = 0; e < 3; ++e) triangles[t]->shared[e] = table.sealed(slots[3 * t + e]);
}

}  // namespace

PixelBox centersNearVertices(const SetupTriangle& t) {
    // The pixels p of [first, last] with p + 0.5 in [lo - s, hi + s].
    auto axis = [](double lo, double hi, int first, int last) {
        const double s = 1.0 / 1024 + 8.0 * std::numeric_limits<double>::epsilon() *
                                          std::max(std::abs(lo), std::abs(hi));
        const double from = std::ceil(lo - s - 0.5), to = std::floor(hi + s - 0.5);
        return std::pair{from > first ? static_cast<int>(std::min(from, last + 1.0)) : first,
                         to < last ? static_cast<int>(std::max(to, first - 1.0)) : last};
    };
    const auto& v = t.v;
    const auto [x0, x1] =
        axis(std::min({v[0].x, v[1].x, v[2].x}), std::max({v[0].x, v[1].x, v[2].x}), t.x0, t.x1);
    const auto [y0, y1] =
        axis(std::min({v[0].y, v[1].y, v[2].y}), std::max({v[0].y, v[1].y, v[2].y}), t.y0, t.y1);
    return {x0, x1, y0, y1};
}

RowSpans::RowSpans(const SetupTriangle& t, const std::array<double, 3>& threshold)
    : x0_(t.x0), x1_(t.x1) {
    for (std::size_t k = 0; k < 3; ++k) {
        const WindowVertex& a = t.v[static_cast<std::size_t>(kTriangleEdges[k].first)];
        const WindowVertex& b = t.v[static_cast<std::size_t>(kTriangleEdges[k].second)];
        // edge(a, b, px, py) = dx (py - ay) - dy (px - ax): linear in px, decreasing where
        // dy > 0. A horizontal edge is the same along the row, and left to the pixel test.
        const double dx = b.x - a.x, dy = b.y - a.y;
        if (dy == 0.0) continue;
        const double width = std::max(std::abs(t.x0 + 0.5 - a.x), std::abs(t.x1 + 0.5 - a.x));
        edges_[static_cast<std::size_t>(count_++)] = {
            a.x, a.y, dx, dy, std::abs(dx), std::abs(dy) * width + threshold[k], threshold[k]};
    }
}

Columns RowSpans::at(int y) const {
    Columns out{x0_, x1_};
    const double py = y + 0.5;
    for (int k = 0; k < count_; ++k) {
        const Edge& e = edges_[static_cast<std::size_t>(k)];
        // Over the box, the evaluated function is within 3 units in the last place of its
        // terms' magnitudes of its exact value, and the bound's numerator below rounds by 3
        // more: 8 DBL_EPSILON (16 units) covers both.
        const double magnitude = e.absDx * std::abs(py - e.ay) + e.rowFree;
        const double slack = 8.0 * std::numeric_limits<double>::epsilon() * magnitude;
        // The center px = x + 0.5 where the exact value reaches -threshold - slack. The
        // division and the sum round the bound by far less than the 1/1024 pixel kept.
        const double bound = e.ax + (e.dx * (py - e.ay) + e.threshold + slack) / e.dy - 0.5;
        constexpr double kKept = 1.0 / 1024;
        if (!std::isfinite(bound)) continue;
        if (e.dy > 0.0 && bound < out.end)
            out.end = static_cast<int>(std::max(std::floor(bound + kKept), -1.0));
        else if (e.dy < 0.0 && bound > out.begin)
            out.begin = static_cast<int>(std::min(std::ceil(bound - kKept), 1.0e9));
    }
    out.begin = std::max(out.begin, x0_);
    out.end = std::min(out.end, x1_);
    return out;
}

TriangleSetup setUpTriangles(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                             const PrecisionProfile& precision, double margin, bool forBands) {
    std::vector<Primitive> primitives;
    for (const Draw& d : geometry.draws)
        for (std::size_t i = d.firstVertex; i + 2 < d.firstVertex + d.vertexCount; i += 3)
            primitives.push_back({i, &c.objects[d.objectIndex]});

    // The primitives in contiguous chunks, one a thread, in draw order.
    const Setup setup(c, stage, precision, margin, forBands);
    const std::size_t chunks = workerCount(primitives.size(), 4096);
    TriangleSetup out;
    out.parts.resize(chunks);
    out.clipped.resize(chunks);
    forEachParallel(chunks, chunks, [&](std::size_t k) {
        const std::size_t begin = primitives.size() * k / chunks;
        const std::size_t end = primitives.size() * (k + 1) / chunks;
        out.parts[k].reserve(end - begin);  // most primitives make one triangle
        for (std::size_t i = begin; i < end; ++i)
            setup.primitive(primitives[i], i, out.parts[k], out.clipped[k]);
    });

    if (forBands) markSharedEdges(out.parts);

    const int strips = (c.height + out.stripHeight - 1) / out.stripHeight;
    out.strips.resize(static_cast<std::size_t>(strips));
    for (const std::vector<SetupTriangle>& part : out.parts)
        for (const SetupTriangle& tri : part) {
            if (tri.y0 > tri.y1) continue;
            for (int s = tri.y0 / out.stripHeight; s <= tri.y1 / out.stripHeight; ++s)
                out.strips[static_cast<std::size_t>(s)].push_back(&tri);
        }
    return out;
}

}  // namespace shadecheck
