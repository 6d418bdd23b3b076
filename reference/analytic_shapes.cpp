// The exact surfaces a ray meets (analytic_shapes.h): the torus by its quartic, the sphere,
// the quad and the plane, each with its own frame (normal and texture coordinates).
#include "analytic_shapes.h"
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace shadecheck {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

bool finite(const Vec3d& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// x mod 1 in [0, 1).
double wrap01(double x) {
    double r = x - std::floor(x);
    return r < 1.0 ? r : 0.0;
}

// A ray o + t d re-expressed as c + s u with u = d / |d| and c its point nearest the origin
// (c . u = 0): the shapes are centered at the origin, so the polynomials in s are well
// scaled however far away the ray starts. t = (tc + s) / |d|.
struct CenteredRay {
    Vec3d c, u;
    double tc = 0.0, length = 0.0;

    double t(double s) const { return (tc + s) / length; }
};

std::optional<CenteredRay> centered(const Vec3d& o, const Vec3d& d) {
    if (!finite(o) || !finite(d)) return std::nullopt;
    CenteredRay r;
    r.length = length(d);
    if (!(r.length > 0.0) || !std::isfinite(r.length)) return std::nullopt;
    r.u = d * (1.0 / r.length);
    r.tc = -dot(o, r.u);
    r.c = o + r.u * r.tc;
    // One more projection removes what rounding left of c . u.
    double residual = dot(r.c, r.u);
    r.c = r.c - r.u * residual;
    r.tc -= residual;
    return r;
}

// The root of g in [lo, hi], where g is monotone and g(lo), g(hi) have opposite signs:
// Newton's step where it stays inside the bracket, bisection where it does not, so the
// bracket shrinks at every step and the iteration cannot leave it.
template <class G, class DG>
double rootInBracket(G g, DG dg, double lo, double hi, double gLo) {
    double s = 0.5 * (lo + hi);
    for (int i = 0; i < 200; ++i) {
        double gs = g(s);
        if (gs == 0.0) return s;
        if ((gs < 0.0) == (gLo < 0.0))
            lo = s;
        else
            hi = s;
        double slope = dg(s);
        double next = slope != 0.0 ? s - gs / slope : lo;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == s || hi - lo <= 4.0 * kEpsilon * std::max(std::abs(lo), std::abs(hi)))
            return next;
        s = next;
    }
    return s;
}

// Every root of g on [breaks.front(), breaks.back()], ascending, where g is monotone between
// consecutive breaks: a piece holds a root exactly when g changes sign (or vanishes) on it.
template <class G, class DG>
std::vector<double> rootsOnPieces(G g, DG dg, const std::vector<double>& breaks) {
    std::vector<double> roots;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        double a = breaks[k], b = breaks[k + 1];
        double ga = g(a), gb = g(b);
        double root;
        if (ga == 0.0)
            root = a;
        else if (gb == 0.0)
            root = b;
        else if ((ga < 0.0) != (gb < 0.0))
            root = rootInBracket(g, dg, a, b, ga);
        else
            continue;
        if (roots.empty() || root != roots.back()) roots.push_back(root);
    }
    return roots;
}

// --- The torus (lecture section 4), about the y axis.

// The distance from the ray's point at s to the tube, g = |p - P| - R2 with P the circle
// point P(phi) under p (side 1), or the opposite one P(phi + pi) (side -1), which a spindle
// torus (R2 > R1) also wraps; and dg/ds, the unit normal there dotted with the ray.
struct TubeDistance {
    double g = 0.0, slope = 0.0;
};
TubeDistance tubeDistance(const CenteredRay& ray, double R1, double R2, double side, double s) {
    Vec3d p = ray.c + ray.u * s;
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    double radial = side * rho - R1;
    double d = std::sqrt(radial * radial + p.y * p.y);
    TubeDistance out{d - R2, 0.0};
    if (d > 0.0 && rho > 0.0)
        out.slope = (radial * side * (p.x * ray.u.x + p.z * ray.u.z) / rho + p.y * ray.u.y) / d;
    return out;
}
double nearerSide(const CenteredRay& ray, double R1, double R2, double s) {
    return std::abs(tubeDistance(ray, R1, R2, -1.0, s).g) <
                   std::abs(tubeDistance(ray, R1, R2, 1.0, s).g)
               ? -1.0
               : 1.0;
}

// Newton's method on the distance to the tube. The quartic loses the tube's own scale as
// R2 / R1 shrinks (its error in position grows like eps R1^2 / R2); g keeps it, so a few
// steps from the quartic's root restore full precision. A step is kept only while it is
// short and brings g closer to 0, so a grazing contact, where g' vanishes, stays put.
double polishOnTube(const CenteredRay& ray, double R1, double R2, double s) {
    double side = nearerSide(ray, R1, R2, s);
    TubeDistance at = tubeDistance(ray, R1, R2, side, s);
    for (int i = 0; i < 4 && at.g != 0.0 && at.slope != 0.0; ++i) {
        double step = at.g / at.slope;
        if (!(std::abs(step) <= 0.1 * R2)) break;
        TubeDistance next = tubeDistance(ray, R1, R2, side, s - step);
        if (!(std::abs(next.g) < std::abs(at.g))) break;
        s -= step;
        at = next;
    }
    return s;
}

std::optional<ShapeHit> intersect(const Torus& torus, const Vec3d& o, const Vec3d& d, double tMin,
                                  double tMax) {
    std::optional<CenteredRay> ray = centered(o, d);
    if (!ray) return std::nullopt;
    const Vec3d& c = ray->c;
    const Vec3d& u = ray->u;
    double R1 = std::abs(torus.R1), R2 = std::abs(torus.R2);

    // Step 1: every point of the torus has |p| <= R1 + R2, so every root has |s| <= h.
    double outer = R1 + R2;
    double cc = dot(c, c);
    if (cc > outer * outer * (1.0 + 1e-9)) return std::nullopt;
    double h = std::sqrt(std::max(outer * outer - cc, 0.0)) + 1e-6 * outer;

    // Step 2: the implicit equation (|p|^2 + R1^2 - R2^2)^2 - 4 R1^2 (x^2 + z^2) = 0 at
    // p = c + s u, with |u| = 1 and c . u = 0: |p|^2 = s^2 + |c|^2, and so the quartic
    // f(s) = s^4 + a2 s^2 + a1 s + a0 has no cubic term.
    double k = cc + R1 * R1 - R2 * R2;
    double e2 = u.x * u.x + u.z * u.z, e1 = 2.0 * (c.x * u.x + c.z * u.z),
           e0 = c.x * c.x + c.z * c.z;
    double fourR1Sq = 4.0 * R1 * R1;
    double a2 = 2.0 * k - fourR1Sq * e2, a1 = -fourR1Sq * e1, a0 = k * k - fourR1Sq * e0;
    auto f = [&](double s) { return ((s * s + a2) * s + a1) * s + a0; };
    auto df = [&](double s) { return (4.0 * s * s + 2.0 * a2) * s + a1; };
    auto ddf = [&](double s) { return 12.0 * s * s + 2.0 * a2; };

    // Step 3: f's critical points. f'' = 12 s^2 + 2 a2 vanishes at most at +-sqrt(-a2 / 6),
    // so f' is monotone between those points and its roots are found by sign changes.
    std::vector<double> breaks = {-h};
    if (a2 < 0.0) {
        double inflection = std::sqrt(-a2 / 6.0);
        for (double s : {-inflection, inflection})
            if (s > -h && s < h) breaks.push_back(s);
    }
    breaks.push_back(h);
    std::vector<double> critical = rootsOnPieces(df, ddf, breaks);
    std::vector<double> pieces = {-h};
    for (double s : critical)
        if (s > pieces.back() && s < h) pieces.push_back(s);
    pieces.push_back(h);

    // Step 4: f is monotone on each piece, and f(+-h) > 0, so every root lies on a slope
    // down to a local minimum of f or up from one. A minimum clearly below 0 has a crossing
    // on each side where f is clearly positive. A minimum within f's rounding error of 0
    // is decided by the tube's distance g instead, which stays well conditioned however
    // thin the tube: the ray misses, touches (a double root, reported as one hit) or cuts a
    // short chord, whose ends g brackets.
    auto tolerance = [&](double s) {
        double magnitude = s * s + cc + R1 * R1 + R2 * R2;
        return 64.0 * kEpsilon * magnitude * magnitude;
    };
    double contact = 16.0 * kEpsilon * outer;
    std::vector<double> roots;
    for (std::size_t i = 1; i + 1 < pieces.size(); ++i) {
        double a = pieces[i - 1], m = pieces[i], b = pieces[i + 1];
        double fa = f(a), fm = f(m), fb = f(b);
        if (!(fm <= fa && fm <= fb) || fm > tolerance(m)) continue;  // no minimum at 0 or below
        if (fm < -tolerance(m)) {
            if (fa > 0.0) roots.push_back(rootInBracket(f, df, a, m, fa));
            if (fb > 0.0) roots.push_back(rootInBracket(f, df, m, b, fm));
            continue;
        }
        double side = nearerSide(*ray, R1, R2, m);
        auto g = [&](double s) { return tubeDistance(*ray, R1, R2, side, s).g; };
        auto dg = [&](double s) { return tubeDistance(*ray, R1, R2, side, s).slope; };
        double gm = g(m);
        if (gm > contact) continue;
        if (gm >= -contact) {
            roots.push_back(m);
            continue;
        }
        double ga = g(a), gb = g(b);
        if (ga > 0.0) roots.push_back(rootInBracket(g, dg, a, m, ga));
        if (gb > 0.0) roots.push_back(rootInBracket(g, dg, m, b, gm));
    }
    std::sort(roots.begin(), roots.end());

    // Step 5: the nearest root in [tMin, tMax], polished.
    for (double s : roots) {
        s = polishOnTube(*ray, R1, R2, s);
        double t = ray->t(s);
        if (t >= tMin && t <= tMax) return ShapeHit{t, c + u * s};
    }
    return std::nullopt;
}

SurfaceFrame frame(const Torus& torus, const Vec3d& p) {
    // phi = atan2(z, x) places P(phi) under the point; psi is the angle of p - P(phi) in the
    // plane of the tube's cross-section: then n(phi, psi), and Q(phi, psi) = p.
    double R1 = std::abs(torus.R1), R2 = std::abs(torus.R2);
    double phi = std::atan2(p.z, p.x);
    double rho = std::hypot(p.x, p.z);
    // A spindle torus (R2 > R1) also holds points nearer the opposite circle point
    // P(phi + pi): take the circle point the point is R2 away from.
    if (std::abs(std::hypot(rho + R1, p.y) - R2) < std::abs(std::hypot(rho - R1, p.y) - R2)) {
        phi += std::numbers::pi;
        rho = -rho;
    }
    double psi = std::atan2(p.y, rho - R1);
    Vec3d n{std::cos(phi) * std::cos(psi), std::sin(psi), std::sin(phi) * std::cos(psi)};
    return {n, {wrap01(phi / kTwoPi), wrap01(psi / kTwoPi)}};
}

// --- The sphere, |p| = radius.
std::optional<ShapeHit> intersect(const Sphere& sphere, const Vec3d& o, const Vec3d& d, double tMin,
                                  double tMax) {
    std::optional<CenteredRay> ray = centered(o, d);
    if (!ray) return std::nullopt;
    // |c + s u|^2 = s^2 + |c|^2 = r^2.
    double r = std::abs(sphere.radius);
    double q = r * r - dot(ray->c, ray->c);
    if (q < 0.0) return std::nullopt;
    double h = std::sqrt(q);
    for (double s : {-h, h}) {
        double t = ray->t(s);
        if (t >= tMin && t <= tMax) return ShapeHit{t, ray->c + ray->u * s};
    }
    return std::nullopt;
}

SurfaceFrame frame(const Sphere&, const Vec3d& p) {
    // geometry.cpp's UV sphere: n = (sin theta cos phi, cos theta, -sin theta sin phi), theta
    // from the +y pole, u = phi / 2 pi, v = 1 - theta / pi.
    Vec3d n = normalize(p);
    double theta = std::acos(std::clamp(n.y, -1.0, 1.0));
    double phi = std::atan2(-n.z, n.x);
    return {n, {wrap01(phi / kTwoPi), 1.0 - theta / std::numbers::pi}};
}

// --- The rectangle size.x x size.y in the plane z = 0, centered at the origin.
std::optional<ShapeHit> intersectRectangle(const Vec2d& size, const Vec3d& o, const Vec3d& d,
                                           double tMin, double tMax) {
    if (!finite(o) || !finite(d) || d.z == 0.0) return std::nullopt;  // edge-on: no area
    double t = -o.z / d.z;
    if (!(t >= tMin && t <= tMax)) return std::nullopt;
    Vec3d p{o.x + t * d.x, o.y + t * d.y, 0.0};
    if (std::abs(p.x) > 0.5 * size.x || std::abs(p.y) > 0.5 * size.y) return std::nullopt;
    return ShapeHit{t, p};
}

SurfaceFrame rectangleFrame(const Vec2d& size, const Vec3d& p) {
    return {{0.0, 0.0, 1.0}, {p.x / size.x + 0.5, p.y / size.y + 0.5}};
}

std::optional<ShapeHit> intersect(const Quad& q, const Vec3d& o, const Vec3d& d, double tMin,
                                  double tMax) {
    return intersectRectangle(q.size, o, d, tMin, tMax);
}
std::optional<ShapeHit> intersect(const PlaneGrid& g, const Vec3d& o, const Vec3d& d, double tMin,
                                  double tMax) {
    return intersectRectangle(g.size, o, d, tMin, tMax);
}
SurfaceFrame frame(const Quad& q, const Vec3d& p) {
    return rectangleFrame(q.size, p);
}
SurfaceFrame frame(const PlaneGrid& g, const Vec3d& p) {
    return rectangleFrame(g.size, p);
}

}  // namespace

std::optional<ShapeHit> intersectShape(const Shape& shape, const Vec3d& originObject,
                                       const Vec3d& directionObject, double tMin, double tMax) {
    return std::visit(
        [&](const auto& s) { return intersect(s, originObject, directionObject, tMin, tMax); },
        shape);
}

SurfaceFrame surfaceAt(const Shape& shape, const Vec3d& pObject) {
    return std::visit([&](const auto& s) { return frame(s, pObject); }, shape);
}

}  // namespace shadecheck
