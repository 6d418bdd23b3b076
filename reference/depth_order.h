// The order that decides which fragment a pixel shows (GL 2.1 section 4.1.6, the depth
// test with the depth mask open): for the band, each fragment's key in that order.
#pragma once

#include <cstddef>
#include <limits>

#include "case.h"

namespace shadecheck {

constexpr double kFar = std::numeric_limits<double>::infinity();

// A fragment's place in the order that decides the visible fragment, for the band: the
// least key wins. With a depth function that orders depths (LESS, LEQUAL, GREATER, GEQUAL)
// `order` is the depth (negated for GREATER and GEQUAL) and `tiebreak` the draw order among
// equal depths (the first drawn wins a strict function, the last a non-strict one); with
// ALWAYS or the depth test off, the last drawn wins. `exact` marks a depth that is exact: its
// triangle's window z is constant, so the plane equation (3.5.1) gives that constant.
struct DepthKey {
    double order = kFar;
    double tiebreak = kFar;
    bool exact = false;
    bool operator<(const DepthKey& k) const {
        return order < k.order || (order == k.order && tiebreak < k.tiebreak);
    }
    bool operator!=(const DepthKey& k) const { return order != k.order || tiebreak != k.tiebreak; }
    bool far() const { return order == kFar; }
};

// EQUAL and NOTEQUAL decide by the depth each earlier fragment left: no order of fragments
// gives the visible one, so their band is the union of every fragment that may pass.
inline bool ordersFragments(const RenderState& r) {
    return !r.depthTest || (r.depthFunc != DepthFunc::equal && r.depthFunc != DepthFunc::notequal);
}

// The fragment's key in the order that decides the visible fragment (DepthKey).
inline DepthKey depthKey(const RenderState& r, double depth, bool exact, std::size_t sequence) {
    const double n = static_cast<double>(sequence);
    if (!r.depthTest || r.depthFunc == DepthFunc::always) return {-n, 0.0};
    const DepthFunc f = r.depthFunc;
    const bool greater = f == DepthFunc::greater || f == DepthFunc::gequal;
    const bool strict = f == DepthFunc::less || f == DepthFunc::greater;
    return {greater ? -depth : depth, strict ? n : -n, exact};
}

}  // namespace shadecheck
