#include "raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "depth_order.h"
#include "edges.h"
#include "fragment.h"
#include "parallel.h"
#include "vertex_stage.h"

namespace shadecheck {

namespace {

enum class Pass { findSharedEdges, nominal, band };

// A band of image rows, in GL window coordinates (y up): [begin, end).
struct Rows {
    int begin = 0;
    int end = 0;
};

class Rasterizer {
  public:
    Rasterizer(const Case& c, const VertexStage& stage, const PrecisionProfile& precision)
        : c_(c),
          fragments_(c, stage.lights, precision),
          band_(c.width, c.height),
          storedDepth_(band_.size(), 1.0),
          definiteKey_(band_.size()),
          anyFragment_(band_.size(), 0) {
        // A vertex may land up to half a subpixel step away in each axis, plus the float
        // error of the transform at this viewport size.
        positionError_ = std::ldexp(0.5, -precision.subpixelBits) +
                         precision.relativeError * std::max(c.width, c.height);
        edgeTolerance_ = 2.0 * positionError_;
        depthTolerance_ = c.render.depthTest ? precision.relativeError : 0.0;
        ordered_ = ordersFragments(c.render);
        for (std::size_t p = 0; p < band_.size(); ++p)
            for (int k = 0; k < 4; ++k)
                band_.nominal[p * 4 + k] = band_.lo[p * 4 + k] = band_.hi[p * 4 + k] =
                    background(k);
    }

    void beginPass(Pass pass) { pass_ = pass; }

    // Records every fragment at pixel (x, y), GL window coordinates, into `trace`.
    void traceAt(RasterTrace* trace, int x, int y) {
        trace_ = trace;
        tracedX_ = x;
        tracedY_ = y;
        trace->positionError = positionError_;
        trace->edgeTolerance = edgeTolerance_;
        trace->depthTolerance = depthTolerance_;
    }

    // One primitive: clipped, its facing chosen, and rasterized as a fan. The first pass
    // finds the edges that triangles share; the second decides the nominal image and the
    // nearest fragment that surely covers each pixel; the third widens each pixel's band by
    // every fragment that may be the visible one.
    // `sequence` is the primitive's place in the draw order; only rows in [rows.begin,
    // rows.end) are touched, so threads given disjoint rows share the rasterizer.
    void triangle(const std::array<const ClipVertex*, 3>& tri, const Object& object,
                  std::size_t sequence, Rows rows) {
        // Most triangles lie within the near and far planes: those need no clipping, and
        // no copies of their vertices.
        auto inside = [](const ClipVertex* v) {
            return v->clip.w + v->clip.z >= 0.0 && v->clip.w - v->clip.z >= 0.0;
        };
        std::vector<ClipVertex> clipped;
        std::vector<const ClipVertex*> poly(tri.begin(), tri.end());
        if (!std::all_of(tri.begin(), tri.end(), inside)) {
            clipped = clipNearFar({*tri[0], *tri[1], *tri[2]}, c_.render.texcoordInterpolation);
            if (clipped.empty()) return;
            poly.clear();
            for (const ClipVertex& v : clipped) poly.push_back(&v);
        }
        std::vector<Vec4d> win;
        for (const ClipVertex* v : poly)
            win.push_back(windowFromClip(v->clip, c_.width, c_.height));
        double area = 0.0;
        for (std::size_t i = 0; i < win.size(); ++i) {
            const Vec4d& a = win[i];
            const Vec4d& b = win[(i + 1) % win.size()];
            area += a.x * b.y - b.x * a.y;
        }
        // The facing, from the clipped polygon's signed area (2.6.1): counter-clockwise is
        // front unless glFrontFace says clockwise.
        bool counterClockwise = area > 0.0, clockwise = area < 0.0;
        bool front = (c_.render.frontFace == FrontFace::ccw ? counterClockwise : clockwise) ||
                     !c_.lightModel.twoSide;
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
            auto wv = [&](std::size_t k) {
                return WindowVertex{win[k].x, win[k].y, win[k].z, win[k].w, poly[k]};
            };
            rasterize({wv(0), wv(i), wv(i + 1)}, object, front, sequence, rows);
        }
    }

    BandImage finish() {
        // Nothing surely covers an ambiguous pixel: the background may show. Without an
        // order of fragments (EQUAL, NOTEQUAL), every fragment may fail the test.
        for (std::size_t p = 0; p < band_.size(); ++p)
            if ((band_.coverageAmbiguous[p] || (!ordered_ && anyFragment_[p])) &&
                definiteKey_[p].far()) {
                if (trace_ && p == tracedIndex()) trace_->backgroundJoins = true;
                for (int k = 0; k < 4; ++k) {
                    band_.lo[p * 4 + k] = std::min(band_.lo[p * 4 + k], background(k));
                    band_.hi[p * 4 + k] = std::max(band_.hi[p * 4 + k], background(k));
                }
            }
        if (trace_) {
            const std::size_t p = tracedIndex();
            for (int k = 0; k < 4; ++k) {
                trace_->nominal[k] = band_.nominal[p * 4 + k];
                trace_->lo[k] = band_.lo[p * 4 + k];
                trace_->hi[k] = band_.hi[p * 4 + k];
            }
            trace_->widest = band_.widest[p];
            trace_->coverageAmbiguous = band_.coverageAmbiguous[p] != 0;
            for (std::size_t i = 0; i < trace_->fragments.size() && i < nominalWins_.size(); ++i)
                trace_->fragments[i].nominal = nominalWins_[i];
        }
        return std::move(band_);
    }

  private:
    std::size_t tracedIndex() const { return band_.index(tracedX_, c_.height - 1 - tracedY_); }

    float background(int k) const {
        const Vec4d& b = c_.background;
        double v = k == 0 ? b.x : k == 1 ? b.y : k == 2 ? b.z : b.w;
        return static_cast<float>(std::clamp(v, 0.0, 1.0));
    }

    // The fragment's inputs at window barycentrics b: perspective-correct, weighted by
    // 1/w (lecture section 9); texture coordinates screen-linear where the case asks for
    // the affine artefact.
    FragmentInputs interpolate(const std::array<WindowVertex, 3>& v, const double (&b)[3],
                               bool front) const {
        double w[3] = {b[0] * v[0].invW, b[1] * v[1].invW, b[2] * v[2].invW};
        double sum = w[0] + w[1] + w[2];
        for (double& x : w) x /= sum;
        const double(&tw)[3] =
            c_.render.texcoordInterpolation == TexcoordInterpolation::affine ? b : w;
        FragmentInputs f;
        for (int i = 0; i < 3; ++i) {
            const ClipVertex& a = *v[i].attributes;
            const Shade& s = front ? a.front : a.back;
            addWeighted(f.shade, s, w[i]);
            f.pEye += a.pEye * w[i];
            f.nEye += a.nEye * w[i];
            f.texcoord.x += tw[i] * a.texcoord.x;
            f.texcoord.y += tw[i] * a.texcoord.y;
            f.weights[static_cast<std::size_t>(i)] = w[i];
        }
        return f;
    }

    // The triangle's dp/du and dp/dv in eye space: p = p0 + T (u - u0) + B (v - v0) on
    // its plane. Zero where its texture coordinates are degenerate.
    static void tangentFrame(const std::array<WindowVertex, 3>& v, FragmentInputs& f) {
        const ClipVertex &a = *v[0].attributes, &b = *v[1].attributes, &c = *v[2].attributes;
        Vec3d e1 = b.pEye - a.pEye, e2 = c.pEye - a.pEye;
        double du1 = b.texcoord.x - a.texcoord.x, dv1 = b.texcoord.y - a.texcoord.y;
        double du2 = c.texcoord.x - a.texcoord.x, dv2 = c.texcoord.y - a.texcoord.y;
        double det = du1 * dv2 - du2 * dv1;
        if (det == 0.0 || !std::isfinite(det)) return;
        f.tangent = (e1 * dv2 - e2 * dv1) * (1.0 / det);
        f.bitangent = (e2 * du1 - e1 * du2) * (1.0 / det);
    }

    // The inputs at the pixel center and one pixel right and up, for the derivatives.
    struct Neighbourhood {
        FragmentInputs f, fx, fy;
    };
    Neighbourhood neighbourhood(const std::array<WindowVertex, 3>& v, const double (&b)[3],
                                double area, int x, int y, const Object& object, bool front) const {
        auto at = [&](double px, double py) {
            double bb[3] = {edge(v[1], v[2], px, py) / area, edge(v[2], v[0], px, py) / area,
                            edge(v[0], v[1], px, py) / area};
            return interpolate(v, bb, front);
        };
        Neighbourhood n{interpolate(v, b, front), at(x + 1.5, y + 0.5), at(x + 0.5, y + 1.5)};
        if (object.normalMap) tangentFrame(v, n.f);
        return n;
    }

    // How a pixel center relates to one triangle.
    struct Coverage {
        bool may = true;         // within the edge tolerance of the triangle
        bool ambiguous = false;  // ... but not by a clear margin from every edge
        bool surely = true;      // this triangle, or its neighbour across a shared edge, covers it
        bool byRule = true;      // the reference's own decision, with the tie rule
    };

    void rasterize(std::array<WindowVertex, 3> v, const Object& object, bool front,
                   std::size_t sequence, Rows rows) {
        double area = edge(v[0], v[1], v[2].x, v[2].y);
        if (area == 0.0 || !std::isfinite(area)) return;
        if (area < 0.0) {
            std::swap(v[1], v[2]);
            area = -area;
        }
        const std::array<std::pair<int, int>, 3> edges = {{{1, 2}, {2, 0}, {0, 1}}};
        if (pass_ == Pass::findSharedEdges) {
            for (const auto& [a, b] : edges) {
                EdgeUse& use = edgeUses_[edgeKey(v[a], v[b])];
                ++(forward(v[a], v[b]) ? use.forward : use.backward);
            }
            return;
        }
        double edgeLength[3];
        bool shared[3];
        for (int e = 0; e < 3; ++e) {
            const WindowVertex& a = v[edges[e].first];
            const WindowVertex& b = v[edges[e].second];
            edgeLength[e] = std::hypot(b.x - a.x, b.y - a.y);
            auto it = edgeUses_.find(edgeKey(a, b));
            shared[e] = it != edgeUses_.end() && it->second.sealed();
        }
        const bool exactDepth = v[0].z == v[1].z && v[1].z == v[2].z;
        double margin = edgeTolerance_ + 1.0;
        auto lowest = [&](double a, double b, double c) {
            return std::floor(std::min({a, b, c}) - margin);
        };
        auto highest = [&](double a, double b, double c) {
            return std::ceil(std::max({a, b, c}) + margin);
        };
        // The bounding box within the viewport (clamped before the conversion to int).
        auto pixel = [](double coordinate, int size) {
            return static_cast<int>(std::clamp(coordinate, 0.0, static_cast<double>(size - 1)));
        };
        int x0 = pixel(lowest(v[0].x, v[1].x, v[2].x), c_.width);
        int x1 = pixel(highest(v[0].x, v[1].x, v[2].x), c_.width);
        int y0 = std::max(pixel(lowest(v[0].y, v[1].y, v[2].y), c_.height), rows.begin);
        int y1 = std::min(pixel(highest(v[0].y, v[1].y, v[2].y), c_.height), rows.end - 1);

        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                double px = x + 0.5, py = y + 0.5;  // the pixel center (GL 2.1 section 3.5.1)
                double e[3];
                Coverage cov;
                for (int k = 0; k < 3 && cov.may; ++k) {
                    const WindowVertex& a = v[edges[k].first];
                    const WindowVertex& b = v[edges[k].second];
                    e[k] = edge(a, b, px, py);
                    double distance = e[k] / edgeLength[k];
                    bool ruleInside = e[k] > 0.0 || (e[k] == 0.0 && ownsEdge(a, b));
                    cov.may = distance >= -edgeTolerance_;
                    cov.ambiguous = cov.ambiguous || distance < edgeTolerance_;
                    cov.surely =
                        cov.surely && (shared[k] ? ruleInside : distance >= edgeTolerance_);
                    cov.byRule = cov.byRule && ruleInside;
                }
                if (!cov.may) continue;
                double b[3] = {e[0] / area, e[1] / area, e[2] / area};
                // Window z from the plane through the three vertices (GL 2.1 section
                // 3.5.1), written from vertex 0, so that a constant z is exactly that
                // constant and two such triangles at one depth tie exactly.
                double depth = v[0].z + b[1] * (v[1].z - v[0].z) + b[2] * (v[2].z - v[0].z);
                if (c_.render.depthTest && !(depth >= 0.0 && depth <= 1.0)) continue;
                std::size_t p = band_.index(x, c_.height - 1 - y);
                auto inputs = [&] { return neighbourhood(v, b, area, x, y, object, front); };
                const DepthKey k = depthKey(c_.render, depth, exactDepth, sequence);
                const bool traced = trace_ && x == tracedX_ && y == tracedY_;
                if (pass_ == Pass::nominal) {
                    const bool wrote = nominalFragment(p, depth, k, cov, inputs, object, front);
                    if (traced) nominalWins_.push_back(wrote);
                } else {
                    Neighbourhood n = inputs();
                    std::optional<FragmentBand> fb =
                        bandFragment(p, depth, k, cov, n, object, front);
                    if (traced)
                        record(v, b, e, edgeLength, depth, cov, n, fb, object, front, sequence);
                }
            }
    }

    // The traced pixel's fragment, as this pass saw it.
    void record(const std::array<WindowVertex, 3>& v, const double (&b)[3], const double (&e)[3],
                const double (&edgeLength)[3], double depth, const Coverage& cov,
                const Neighbourhood& n, const std::optional<FragmentBand>& fb, const Object& object,
                bool front, std::size_t sequence) {
        TracedFragment t;
        t.sequence = sequence;
        t.objectIndex = static_cast<std::size_t>(&object - c_.objects.data());
        t.front = front;
        for (std::size_t i = 0; i < 3; ++i) {
            t.window[i] = {v[i].x, v[i].y, v[i].z, v[i].invW};
            t.vertices[i] = *v[i].attributes;
            t.barycentric[i] = b[i];
            t.edgeDistance[i] = e[i] / edgeLength[i];
        }
        t.depth = depth;
        t.ambiguous = cov.ambiguous;
        t.surelyCovers = cov.surely;
        t.coversByRule = cov.byRule;
        t.visible = fb.has_value();
        t.f = n.f;
        t.fx = n.fx;
        t.fy = n.fy;
        if (fb) t.band = *fb;
        trace_->fragments.push_back(std::move(t));
    }

    // The fragment passes the depth test against the cleared depth 1.0 (an ordering function
    // needs nothing more to be a candidate for the visible fragment).
    bool passesClear(double depth) const {
        return !c_.render.depthTest || depthPasses(c_.render.depthFunc, depth, 1.0);
    }

    // The nominal image follows GL in draw order: the depth test against the stored depth,
    // which a passing fragment replaces (4.1.6, the depth mask open). Whether this fragment
    // wrote the nominal value.
    template <class Inputs>
    bool nominalFragment(std::size_t p, double depth, const DepthKey& k, const Coverage& cov,
                         Inputs inputs, const Object& object, bool front) {
        if (cov.surely && ordered_ && passesClear(depth) && k < definiteKey_[p])
            definiteKey_[p] = k;
        if (!cov.byRule) return false;
        if (c_.render.depthTest) {
            if (!depthPasses(c_.render.depthFunc, depth, storedDepth_[p])) return false;
            storedDepth_[p] = depth;
        }
        Neighbourhood n = inputs();
        Rgba color = fragments_.nominal(object, front, n.f, n.fx, n.fy);
        for (int ch = 0; ch < 4; ++ch) band_.nominal[p * 4 + ch] = static_cast<float>(color[ch]);
        return true;
    }

    // Whether a fragment may be the visible one, given the fragment that surely covers the
    // pixel and wins among those (`definite`): its depth within the relative error of the
    // winner's, or on the winning side of it. Two exact depths that are equal tie exactly,
    // and the depth function decides the tie.
    bool mayBeVisible(double depth, const DepthKey& k, const DepthKey& definite) const {
        if (!ordered_) {
            // EQUAL passes only what equals the stored depth, which stays the cleared 1.0.
            return c_.render.depthFunc == DepthFunc::notequal ||
                   std::abs(depth - 1.0) <= depthTolerance_;
        }
        if (!passesClear(depth)) return false;
        if (definite.far()) return true;
        if (k.exact && definite.exact && k.order == definite.order) return !(definite < k);
        return k.order <= definite.order + depthTolerance_;
    }

    // The fragment's band where it may be the visible one, else nothing.
    std::optional<FragmentBand> bandFragment(std::size_t p, double depth, const DepthKey& k,
                                             const Coverage& cov, const Neighbourhood& n,
                                             const Object& object, bool front) {
        // This fragment may be the visible one: it may cover the pixel and nothing that
        // surely covers it is nearer.
        if (!mayBeVisible(depth, k, definiteKey_[p])) return std::nullopt;
        FragmentBand fb = fragments_.band(object, front, n.f, n.fx, n.fy, positionError_);
        if (cov.ambiguous) band_.coverageAmbiguous[p] = 1;
        for (int ch = 0; ch < 4; ++ch) {
            float l = static_cast<float>(fb.lo[ch]), h = static_cast<float>(fb.hi[ch]);
            float& bl = band_.lo[p * 4 + ch];
            float& bh = band_.hi[p * 4 + ch];
            bl = anyFragment_[p] ? std::min(bl, l) : l;
            bh = anyFragment_[p] ? std::max(bh, h) : h;
        }
        anyFragment_[p] = 1;
        // What widened the band: coverage over depth over texture over color.
        bool depthTie = !cov.ambiguous && k != definiteKey_[p];
        Cause cause = cov.ambiguous         ? Cause::coverage
                      : depthTie            ? Cause::depth
                      : fb.textureAmbiguous ? Cause::texture
                                            : Cause::color;
        auto rank = [](Cause c) {
            return c == Cause::coverage  ? 4
                   : c == Cause::depth   ? 3
                   : c == Cause::texture ? 2
                   : c == Cause::color   ? 1
                                         : 0;
        };
        if (rank(cause) > rank(band_.widest[p])) band_.widest[p] = cause;
        return fb;
    }

    const Case& c_;
    FragmentStage fragments_;
    BandImage band_;
    std::vector<double> storedDepth_;    // the nominal image's depth buffer, cleared to 1
    std::vector<DepthKey> definiteKey_;  // the winning surely covering fragment's key
    std::vector<std::uint8_t> anyFragment_;
    std::unordered_map<EdgeKey, EdgeUse, EdgeKeyHash> edgeUses_;
    double positionError_ = 0.0;
    double edgeTolerance_ = 0.0;
    double depthTolerance_ = 0.0;
    bool ordered_ = true;
    Pass pass_ = Pass::findSharedEdges;
    RasterTrace* trace_ = nullptr;  // traceAt: the one pixel's record
    int tracedX_ = -1, tracedY_ = -1;
    std::vector<bool> nominalWins_;  // per traced fragment, in draw order
};

}  // namespace

namespace {

// The three passes over every primitive; with a trace, the nominal and band passes draw only
// the traced pixel's row.
BandImage drawPasses(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                     const PrecisionProfile& precision, RasterTrace* trace) {
    Rasterizer raster(c, stage, precision);
    if (trace) raster.traceAt(trace, trace->x, trace->y);
    // Every primitive in draw order, over the given rows.
    auto draw = [&](Rows rows) {
        std::size_t sequence = 0;
        for (const Draw& d : geometry.draws)
            for (std::size_t i = d.firstVertex; i + 2 < d.firstVertex + d.vertexCount; i += 3) {
                std::array<const ClipVertex*, 3> tri = {&stage.vertices[i], &stage.vertices[i + 1],
                                                        &stage.vertices[i + 2]};
                // Flat shading: the provoking vertex, GL's last (section 2.14.7), or the
                // first where the API being judged takes that one.
                std::optional<std::array<ClipVertex, 3>> flat;
                if (c.render.shadeModel == ShadeModel::flat) {
                    flat.emplace();
                    const ClipVertex& provoking =
                        *tri[precision.provokingVertex == PrecisionProfile::ProvokingVertex::last
                                 ? 2
                                 : 0];
                    for (std::size_t k = 0; k < 3; ++k) {
                        (*flat)[k] = *tri[k];
                        (*flat)[k].front = provoking.front;
                        (*flat)[k].back = provoking.back;
                        tri[k] = &(*flat)[k];
                    }
                }
                raster.triangle(tri, c.objects[d.objectIndex], sequence++, rows);
            }
    };
    // The shared edges are found once; the nominal and band passes split the rows between
    // the cores, each strip's pixels written by one thread only.
    raster.beginPass(Pass::findSharedEdges);
    draw({0, c.height});
    for (Pass pass : {Pass::nominal, Pass::band}) {
        raster.beginPass(pass);
        if (trace) {
            draw({trace->y, trace->y + 1});
            continue;
        }
        parallelFor(static_cast<std::size_t>(c.height), 16,
                    [&](std::size_t begin, std::size_t end) {
                        draw({static_cast<int>(begin), static_cast<int>(end)});
                    });
    }
    return raster.finish();
}

}  // namespace

BandImage rasterize(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                    const PrecisionProfile& precision) {
    return drawPasses(c, geometry, stage, precision, nullptr);
}

RasterTrace traceReferencePixel(const Case& c, const SceneGeometry& geometry,
                                const VertexStage& stage, const PrecisionProfile& precision, int x,
                                int y) {
    RasterTrace trace;
    trace.x = x;
    trace.y = y;
    if (x < 0 || y < 0 || x >= c.width || y >= c.height) return trace;
    drawPasses(c, geometry, stage, precision, &trace);
    return trace;
}

}  // namespace shadecheck
