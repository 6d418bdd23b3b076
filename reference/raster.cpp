#include "raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "camera.h"
#include "lighting.h"

namespace shadecheck {

namespace {

constexpr int kChannels = 7;  // primary RGBA, secondary RGB
using Channels = std::array<double, kChannels>;

// A vertex's color: nominal value and band, for one face.
struct Shade {
    Channels nominal{}, lo{}, hi{};
};

// A vertex after the vertex stage: clip coordinates and both faces' colors.
struct ClipVertex {
    Vec4d clip;
    Shade front, back;
};

Shade lerp(const Shade& a, const Shade& b, double t) {
    Shade r;
    for (int k = 0; k < kChannels; ++k) {
        r.nominal[k] = a.nominal[k] + t * (b.nominal[k] - a.nominal[k]);
        r.lo[k] = a.lo[k] + t * (b.lo[k] - a.lo[k]);
        r.hi[k] = a.hi[k] + t * (b.hi[k] - a.hi[k]);
    }
    return r;
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
    auto l = [t](double x, double y) { return x + t * (y - x); };
    return {{l(a.clip.x, b.clip.x), l(a.clip.y, b.clip.y), l(a.clip.z, b.clip.z),
             l(a.clip.w, b.clip.w)},
            lerp(a.front, b.front, t),
            lerp(a.back, b.back, t)};
}

Shade shadeFrom(const VertexColor<double>& nominal, const VertexColor<Interval>& band) {
    Shade s;
    s.nominal = {nominal.primary.x,   nominal.primary.y,   nominal.primary.z,  nominal.alpha,
                 nominal.secondary.x, nominal.secondary.y, nominal.secondary.z};
    const Interval b[kChannels] = {band.primary.x,   band.primary.y,   band.primary.z,  band.alpha,
                                   band.secondary.x, band.secondary.y, band.secondary.z};
    for (int k = 0; k < kChannels; ++k) {
        s.lo[k] = std::min(b[k].lo, s.nominal[k]);
        s.hi[k] = std::max(b[k].hi, s.nominal[k]);
    }
    return s;
}

Shade unlitShade(const Vertex& v) {
    Shade s;
    for (int k = 0; k < 4; ++k)
        s.nominal[k] = std::clamp(static_cast<double>(v.color[k]), 0.0, 1.0);
    s.lo = s.hi = s.nominal;
    return s;
}

// Clips a polygon against the near (z >= -w) and far (z <= w) planes (GL 2.1 section 2.12):
// attributes are linear in clip space, which keeps their interpolation perspective-correct.
std::vector<ClipVertex> clipNearFar(std::vector<ClipVertex> poly) {
    for (double side : {1.0, -1.0}) {
        auto dist = [side](const ClipVertex& v) { return v.clip.w + side * v.clip.z; };
        std::vector<ClipVertex> out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const ClipVertex& a = poly[i];
            const ClipVertex& b = poly[(i + 1) % poly.size()];
            double da = dist(a), db = dist(b);
            if (da >= 0.0) out.push_back(a);
            if ((da >= 0.0) != (db >= 0.0)) out.push_back(lerp(a, b, da / (da - db)));
        }
        poly = std::move(out);
        if (poly.size() < 3) return {};
    }
    return poly;
}

// A window-space vertex of a triangle being rasterized.
struct WindowVertex {
    double x, y, z, invW;
    const Shade* shade;
};

// An edge by its window-space ends, in a canonical order: two triangles of a mesh that
// share an edge produce the same key, since they project the same float vertices.
struct EdgeKey {
    double ax, ay, bx, by;
    bool operator==(const EdgeKey&) const = default;
};
struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& k) const {
        std::size_t h = 0;
        for (double d : {k.ax, k.ay, k.bx, k.by}) h = h * 1000003u ^ std::hash<double>()(d);
        return h;
    }
};
EdgeKey edgeKey(const WindowVertex& a, const WindowVertex& b) {
    if (std::tie(a.x, a.y) < std::tie(b.x, b.y)) return {a.x, a.y, b.x, b.y};
    return {b.x, b.y, a.x, a.y};
}

enum class Pass { findSharedEdges, nominal, band };

class Rasterizer {
  public:
    Rasterizer(const Case& c, const PrecisionProfile& precision)
        : c_(c),
          band_(c.width, c.height),
          nearestKey_(band_.size(), kFar),
          definiteKey_(band_.size(), kFar),
          anyFragment_(band_.size(), 0) {
        // A vertex may land up to half a subpixel step away in each axis, plus the float
        // error of the transform at this viewport size.
        positionError_ = std::ldexp(0.5, -precision.subpixelBits) +
                         precision.relativeError * std::max(c.width, c.height);
        edgeTolerance_ = 2.0 * positionError_;
        depthTolerance_ = c.render.depthTest ? precision.relativeError : 0.0;
        for (std::size_t p = 0; p < band_.size(); ++p)
            for (int k = 0; k < 4; ++k)
                band_.nominal[p * 4 + k] = band_.lo[p * 4 + k] = band_.hi[p * 4 + k] =
                    background(k);
    }

    void beginPass(Pass pass) {
        pass_ = pass;
        sequence_ = 0;
    }

    // One primitive: clipped, its facing chosen, and rasterized as a fan. The first pass
    // finds the edges that triangles share; the second decides the nominal image and the
    // nearest fragment that surely covers each pixel; the third widens each pixel's band by
    // every fragment that may be the visible one.
    void triangle(const ClipVertex (&tri)[3]) {
        std::vector<ClipVertex> poly = clipNearFar({tri[0], tri[1], tri[2]});
        if (poly.empty()) return;
        std::vector<Vec4d> win;
        for (const ClipVertex& v : poly) win.push_back(windowFromClip(v.clip, c_.width, c_.height));
        // The facing, from the clipped polygon's signed area (2.6), counter-clockwise front.
        double area = 0.0;
        for (std::size_t i = 0; i < win.size(); ++i) {
            const Vec4d& a = win[i];
            const Vec4d& b = win[(i + 1) % win.size()];
            area += a.x * b.y - b.x * a.y;
        }
        bool front = area > 0.0 || !c_.lightModel.twoSide;
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
            auto wv = [&](std::size_t k) {
                return WindowVertex{win[k].x, win[k].y, win[k].z, win[k].w,
                                    front ? &poly[k].front : &poly[k].back};
            };
            rasterize({wv(0), wv(i), wv(i + 1)});
        }
        ++sequence_;
    }

    BandImage finish() {
        // Nothing surely covers an ambiguous pixel: the background may show.
        for (std::size_t p = 0; p < band_.size(); ++p)
            if (band_.coverageAmbiguous[p] && definiteKey_[p] == kFar)
                for (int k = 0; k < 4; ++k) {
                    band_.lo[p * 4 + k] = std::min(band_.lo[p * 4 + k], background(k));
                    band_.hi[p * 4 + k] = std::max(band_.hi[p * 4 + k], background(k));
                }
        return std::move(band_);
    }

  private:
    static constexpr double kFar = std::numeric_limits<double>::infinity();

    float background(int k) const {
        const Vec4d& b = c_.background;
        double v = k == 0 ? b.x : k == 1 ? b.y : k == 2 ? b.z : b.w;
        return static_cast<float>(std::clamp(v, 0.0, 1.0));
    }

    // Which fragment wins a pixel: the nearest with the depth test (GL_LESS, the first
    // drawn on a tie), the last drawn without it.
    double key(double depth) const {
        return c_.render.depthTest ? depth : -static_cast<double>(sequence_);
    }

    // The edge function of a -> b at p: positive on the left, twice the signed area.
    static double edge(const WindowVertex& a, const WindowVertex& b, double px, double py) {
        return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
    }
    // The tie rule for a center exactly on an edge: an edge owns its pixels if it points up
    // (or, horizontal, left). A shared edge runs opposite ways in its two triangles, so
    // exactly one of them draws each pixel on it.
    static bool ownsEdge(const WindowVertex& a, const WindowVertex& b) {
        return b.y > a.y || (b.y == a.y && b.x < a.x);
    }

    // The perspective-correct interpolation of the shade (lecture section 9), the window
    // barycentrics b weighted by 1/w.
    static void interpolate(const std::array<WindowVertex, 3>& v, const double (&b)[3],
                            Channels& nominal, Channels& lo, Channels& hi) {
        double w[3] = {b[0] * v[0].invW, b[1] * v[1].invW, b[2] * v[2].invW};
        double sum = w[0] + w[1] + w[2];
        for (double& x : w) x /= sum;
        for (int k = 0; k < kChannels; ++k) {
            nominal[k] = lo[k] = hi[k] = 0.0;
            for (int i = 0; i < 3; ++i) {
                nominal[k] += w[i] * v[i].shade->nominal[k];
                lo[k] += w[i] * v[i].shade->lo[k];
                hi[k] += w[i] * v[i].shade->hi[k];
            }
        }
    }

    // How a pixel center relates to one triangle.
    struct Coverage {
        bool may = true;         // within the edge tolerance of the triangle
        bool ambiguous = false;  // ... but not by a clear margin from every edge
        bool surely = true;      // this triangle, or its neighbour across a shared edge, covers it
        bool byRule = true;      // the reference's own decision, with the tie rule
    };

    void rasterize(std::array<WindowVertex, 3> v) {
        double area = edge(v[0], v[1], v[2].x, v[2].y);
        if (area == 0.0 || !std::isfinite(area)) return;
        if (area < 0.0) {
            std::swap(v[1], v[2]);
            area = -area;
        }
        const std::array<std::pair<int, int>, 3> edges = {{{1, 2}, {2, 0}, {0, 1}}};
        if (pass_ == Pass::findSharedEdges) {
            for (const auto& [a, b] : edges) ++edgeUses_[edgeKey(v[a], v[b])];
            return;
        }
        double edgeLength[3];
        bool shared[3];
        for (int e = 0; e < 3; ++e) {
            const WindowVertex& a = v[edges[e].first];
            const WindowVertex& b = v[edges[e].second];
            edgeLength[e] = std::hypot(b.x - a.x, b.y - a.y);
            auto it = edgeUses_.find(edgeKey(a, b));
            shared[e] = it != edgeUses_.end() && it->second >= 2;
        }
        double margin = edgeTolerance_ + 1.0;
        auto lowest = [&](double a, double b, double c) {
            return std::floor(std::min({a, b, c}) - margin);
        };
        auto highest = [&](double a, double b, double c) {
            return std::ceil(std::max({a, b, c}) + margin);
        };
        int x0 = std::max(0, static_cast<int>(lowest(v[0].x, v[1].x, v[2].x)));
        int x1 = std::min(c_.width - 1, static_cast<int>(highest(v[0].x, v[1].x, v[2].x)));
        int y0 = std::max(0, static_cast<int>(lowest(v[0].y, v[1].y, v[2].y)));
        int y1 = std::min(c_.height - 1, static_cast<int>(highest(v[0].y, v[1].y, v[2].y)));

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
                double depth = b[0] * v[0].z + b[1] * v[1].z + b[2] * v[2].z;
                // The depth test against the cleared 1.0 (GL_LESS), and the depth range.
                if (c_.render.depthTest && !(depth >= 0.0 && depth < 1.0)) continue;
                std::size_t p = band_.index(x, c_.height - 1 - y);
                if (pass_ == Pass::nominal)
                    nominalFragment(p, v, b, depth, cov);
                else
                    bandFragment(p, v, b, depth, cov, x, y, area);
            }
    }

    void nominalFragment(std::size_t p, const std::array<WindowVertex, 3>& v, const double (&b)[3],
                         double depth, const Coverage& cov) {
        double k = key(depth);
        if (cov.surely) definiteKey_[p] = std::min(definiteKey_[p], k);
        if (!cov.byRule || !(k < nearestKey_[p])) return;
        nearestKey_[p] = k;
        Channels nominal, lo, hi;
        interpolate(v, b, nominal, lo, hi);
        for (int ch = 0; ch < 4; ++ch)
            band_.nominal[p * 4 + ch] = static_cast<float>(colorSum(nominal, ch));
    }

    void bandFragment(std::size_t p, const std::array<WindowVertex, 3>& v, const double (&b)[3],
                      double depth, const Coverage& cov, int x, int y, double area) {
        double k = key(depth);
        // This fragment may be the visible one: it may cover the pixel and nothing that
        // surely covers it is nearer.
        if (!(k <= definiteKey_[p] + depthTolerance_)) return;
        Channels nominal, lo, hi;
        interpolate(v, b, nominal, lo, hi);
        // Snapped vertices move the interpolation: widen by the color's screen gradient.
        Channels gx, gy, unusedLo, unusedHi;
        auto at = [&](double px, double py, Channels& out) {
            double e[3] = {edge(v[1], v[2], px, py), edge(v[2], v[0], px, py),
                           edge(v[0], v[1], px, py)};
            double bb[3] = {e[0] / area, e[1] / area, e[2] / area};
            interpolate(v, bb, out, unusedLo, unusedHi);
        };
        at(x + 1.5, y + 0.5, gx);
        at(x + 0.5, y + 1.5, gy);
        if (cov.ambiguous) band_.coverageAmbiguous[p] = 1;
        bool depthTie = !cov.ambiguous && k != definiteKey_[p];
        for (int ch = 0; ch < 4; ++ch) {
            auto sum = [&](const Channels& c) { return colorSum(c, ch); };
            double slope = (std::abs(sum(gx) - sum(nominal)) + std::abs(sum(gy) - sum(nominal))) *
                           positionError_;
            float l = static_cast<float>(std::clamp(sum(lo) - slope, 0.0, 1.0));
            float h = static_cast<float>(std::clamp(sum(hi) + slope, 0.0, 1.0));
            float& bl = band_.lo[p * 4 + ch];
            float& bh = band_.hi[p * 4 + ch];
            bl = anyFragment_[p] ? std::min(bl, l) : l;
            bh = anyFragment_[p] ? std::max(bh, h) : h;
        }
        anyFragment_[p] = 1;
        Cause cause = cov.ambiguous ? Cause::coverage : depthTie ? Cause::depth : Cause::color;
        if (band_.widest[p] == Cause::none || cause == Cause::coverage ||
            (cause == Cause::depth && band_.widest[p] == Cause::color))
            band_.widest[p] = cause;
    }

    // The color sum (GL 2.1 section 3.9): primary plus secondary, clamped; alpha is primary.
    static double colorSum(const Channels& c, int ch) {
        return ch == 3 ? c[3] : std::clamp(c[ch] + c[4 + ch], 0.0, 1.0);
    }

    const Case& c_;
    BandImage band_;
    std::vector<double> nearestKey_;   // the nominal fragment's key
    std::vector<double> definiteKey_;  // the nearest surely covering fragment's key
    std::vector<std::uint8_t> anyFragment_;
    std::unordered_map<EdgeKey, int, EdgeKeyHash> edgeUses_;
    double positionError_ = 0.0;
    double edgeTolerance_ = 0.0;
    double depthTolerance_ = 0.0;
    Pass pass_ = Pass::findSharedEdges;
    std::size_t sequence_ = 0;
};

template <class T>
Vec3<T> transformPoint(const Mat4& m, const float (&p)[3], double eps) {
    auto L = [eps](double x) { return lift<T>(x, eps); };
    auto row = [&](int r) {
        return L(m.at(r, 0)) * L(p[0]) + L(m.at(r, 1)) * L(p[1]) + L(m.at(r, 2)) * L(p[2]) +
               L(m.at(r, 3));
    };
    return {row(0), row(1), row(2)};
}

template <class T>
Vec3<T> transformNormal(const Mat4& m, const float (&n)[3], double eps) {
    auto L = [eps](double x) { return lift<T>(x, eps); };
    auto row = [&](int r) {
        return L(m.at(r, 0)) * L(n[0]) + L(m.at(r, 1)) * L(n[1]) + L(m.at(r, 2)) * L(n[2]);
    };
    return unit(Vec3<T>{row(0), row(1), row(2)});  // GL_NORMALIZE
}

}  // namespace

BandImage renderReference(const Case& c, const SceneGeometry& geometry,
                          const PrecisionProfile& precision) {
    CameraMatrices cam = cameraMatrices(c.camera, c.width, c.height);
    Mat4 normalFromWorld = normalMatrix(cam.eyeFromWorld);
    std::vector<EyeSpaceLight> lights;
    for (const Light& l : c.lights) {
        EyeLight e = eyeLight(l, cam.eyeFromWorld);
        lights.push_back({l, e.position, e.spotDirection});
    }
    const double eps = precision.relativeError;

    // The vertex stage, once per vertex: transform, light (both faces if two-sided).
    std::vector<ClipVertex> clipped(geometry.vertices.size());
    for (const Draw& d : geometry.draws) {
        const Object& object = c.objects[d.objectIndex];
        const Material& back = object.backMaterial ? *object.backMaterial : object.material;
        for (std::size_t i = d.firstVertex; i < d.firstVertex + d.vertexCount; ++i) {
            const Vertex& vx = geometry.vertices[i];
            Vec3d pEye = transformPoint<double>(cam.eyeFromWorld, vx.position, 0.0);
            ClipVertex& out = clipped[i];
            out.clip = cam.clipFromEye * Vec4d{pEye.x, pEye.y, pEye.z, 1.0};
            if (!c.render.lighting) {
                out.front = out.back = unlitShade(vx);
                continue;
            }
            Vec3d nEye = transformNormal<double>(normalFromWorld, vx.normal, 0.0);
            Vec3<Interval> pBand = transformPoint<Interval>(cam.eyeFromWorld, vx.position, eps);
            Vec3<Interval> nBand = transformNormal<Interval>(normalFromWorld, vx.normal, eps);
            auto light = [&](const Material& m, double sign) {
                return shadeFrom(
                    lightVertex<double>(m, c.lightModel, lights, pEye, nEye * sign, 0.0),
                    lightVertex<Interval>(m, c.lightModel, lights, pBand, nBand * Interval(sign),
                                          eps));
            };
            out.front = light(object.material, 1.0);
            out.back = c.lightModel.twoSide ? light(back, -1.0) : out.front;
        }
    }

    Rasterizer raster(c, precision);
    for (Pass pass : {Pass::findSharedEdges, Pass::nominal, Pass::band}) {
        raster.beginPass(pass);
        for (const Draw& d : geometry.draws)
            for (std::size_t i = d.firstVertex; i + 2 < d.firstVertex + d.vertexCount; i += 3) {
                ClipVertex tri[3] = {clipped[i], clipped[i + 1], clipped[i + 2]};
                // Flat shading: the provoking vertex, GL's last (section 2.14.7).
                if (c.render.shadeModel == ShadeModel::flat)
                    for (ClipVertex& v : tri) v.front = tri[2].front, v.back = tri[2].back;
                raster.triangle(tri);
            }
    }
    return raster.finish();
}

}  // namespace shadecheck
