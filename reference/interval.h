// An interval of reals with a per-operation rounding allowance: the scalar type that turns
// the reference's formulas into the band of values a conformant implementation may compute.
//
// Each operation's result is the exact image of its operands' intervals, widened outward by
// `eps` times its magnitude: the "1 part in 10^5" that GL 2.1 section 2.1.1 allows every
// floating-point operation. eps travels with the values (the widest operand's wins), so no
// global state is needed; constants lifted with eps 0 take it from their partners.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadecheck {

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
    double eps = 0.0;

    Interval() = default;
    Interval(double v) : lo(v), hi(v) {}  // NOLINT: constants convert implicitly
    Interval(double l, double h, double e) : lo(l), hi(h), eps(e) {}

    // An input that was rounded to the implementation's precision.
    static Interval rounded(double v, double e) {
        double d = std::abs(v) * e;
        return {v - d, v + d, e};
    }
    // An unspecified value (GL 2.1 section 2.1.1: a division by zero): every result that
    // depends on it is unspecified too, and clamping a color then allows all of [0, 1].
    static Interval anything() {
        double inf = std::numeric_limits<double>::infinity();
        return {-inf, inf, 0.0};
    }
    bool bounded() const { return std::isfinite(lo) && std::isfinite(hi); }
    static Interval hull(const Interval& a, const Interval& b) {
        return {std::min(a.lo, b.lo), std::max(a.hi, b.hi), std::max(a.eps, b.eps)};
    }
    double mid() const { return 0.5 * (lo + hi); }
    double width() const { return hi - lo; }
};

namespace interval_detail {
// Below float32's smallest normal number, 2^-126, a result may be flushed to zero (GLSL 4.60
// section 4.7.1: "any denormalized value ... can be flushed to 0"), so a nonzero value there
// is allowed 2^-126 either way; 0 itself stays exact, as float arithmetic keeps it.
inline constexpr double kSmallestNormalFloat = 0x1p-126;
inline Interval widen(double lo, double hi, double eps) {
    auto d = [eps](double v) {
        if (!std::isfinite(v) || eps == 0.0) return 0.0;
        const double relative = std::abs(v) * eps;
        return v != 0.0 && std::abs(v) < kSmallestNormalFloat
                   ? std::max(relative, kSmallestNormalFloat)
                   : relative;
    };
    return {lo - d(lo), hi + d(hi), eps};
}
}  // namespace interval_detail

inline Interval operator+(const Interval& a, const Interval& b) {
    return interval_detail::widen(a.lo + b.lo, a.hi + b.hi, std::max(a.eps, b.eps));
}
inline Interval operator-(const Interval& a) {
    return {-a.hi, -a.lo, a.eps};
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return a + (-b);
}
inline Interval operator*(const Interval& a, const Interval& b) {
    // Even 0 times an unspecified value is unspecified (it may be NaN).
    if (!a.bounded() || !b.bounded()) return Interval::anything();
    // The least and greatest of the four products, the first of equals (as min_element and
    // max_element take them, which compiled to two loops with a branch an element).
    const double p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
    return interval_detail::widen(std::min(std::min(p0, p1), std::min(p2, p3)),
                                  std::max(std::max(p0, p1), std::max(p2, p3)),
                                  std::max(a.eps, b.eps));
}
// Division by an interval that holds 0 has no bound: the result is everything (GL leaves
// it unspecified); the callers keep divisors away from 0.
inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.lo <= 0.0 && b.hi >= 0.0) return Interval::anything();
    return a * Interval(1.0 / b.hi, 1.0 / b.lo, 0.0);
}
inline Interval& operator+=(Interval& a, const Interval& b) {
    return a = a + b;
}

inline Interval sqrt(const Interval& a) {
    return interval_detail::widen(std::sqrt(std::max(a.lo, 0.0)), std::sqrt(std::max(a.hi, 0.0)),
                                  a.eps);
}
inline Interval max(const Interval& a, double b) {
    return {std::max(a.lo, b), std::max(a.hi, b), a.eps};
}
inline Interval clamp(const Interval& a, double lo, double hi) {
    return {std::clamp(a.lo, lo, hi), std::clamp(a.hi, lo, hi), a.eps};
}
// x^s for x >= 0, s >= 0, with 0^0 = 1 (GL 2.1 section 2.1.1). Implementations evaluate it
// as exp2(s log2 x), whose error grows with s |log2 x|.
inline Interval pow(const Interval& x, double s) {
    auto p = [&](double v) { return v <= 0.0 ? (s == 0.0 ? 1.0 : 0.0) : std::pow(v, s); };
    double lo = std::max(x.lo, 0.0), hi = std::max(x.hi, 0.0);
    double growth = lo > 0.0 ? s * std::abs(std::log2(lo)) : s * 24.0;
    return interval_detail::widen(p(lo), p(hi), x.eps * (2.0 + growth));
}

// Branches on a comparison: a definite answer takes one side; an interval that straddles
// the threshold may go either way, so it takes the hull of both.
inline Interval selectIfGreaterEqual(const Interval& x, double threshold, const Interval& then,
                                     const Interval& otherwise) {
    if (x.lo >= threshold) return then;
    if (x.hi < threshold) return otherwise;
    return Interval::hull(then, otherwise);
}
inline Interval selectIfGreater(const Interval& x, double threshold, const Interval& then,
                                const Interval& otherwise) {
    if (x.lo > threshold) return then;
    if (x.hi <= threshold) return otherwise;
    return Interval::hull(then, otherwise);
}

// The same operations on double, so that templated formulas read alike for both.
inline double sqrt(double a) {
    return std::sqrt(a);
}
inline double max(double a, double b) {
    return std::max(a, b);
}
inline double clamp(double a, double lo, double hi) {
    return std::clamp(a, lo, hi);
}
inline double pow(double x, double s) {
    return x <= 0.0 ? (s == 0.0 ? 1.0 : 0.0) : std::pow(x, s);
}
inline double selectIfGreaterEqual(double x, double t, double then, double otherwise) {
    return x >= t ? then : otherwise;
}
inline double selectIfGreater(double x, double t, double then, double otherwise) {
    return x > t ? then : otherwise;
}

// How a value of the case becomes a value of the scalar type: exact for double, rounded to
// the implementation's precision for Interval.
template <class T>
T lift(double v, double eps);
template <>
inline double lift<double>(double v, double) {
    return v;
}
template <>
inline Interval lift<Interval>(double v, double eps) {
    return Interval::rounded(v, eps);
}

}  // namespace shadecheck
