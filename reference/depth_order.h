// The order that decides which fragment a pixel shows (GL 2.1 section 4.1.6, the depth
// test with the depth mask open): for the band, each fragment's key in that order.
#pragma once

#include <cstddef>
#include <cstdint>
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
    // Plus or minus the primitive's place in the draw order: primitives are counted in 32
    // bits (each is set up in memory), so the key is 16 bytes, one for every pixel.
    std::int32_t tiebreak = std::numeric_limits<std::int32_t>::max();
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
    const auto n = static_cast<std::int32_t>(sequence);
    if (!r.depthTest || r.depthFunc == DepthFunc::always) return {-static_cast<double>(n), 0};
    const DepthFunc f = r.depthFunc;
    const bool greater = f == DepthFunc::greater || f == DepthFunc::gequal;
    const bool strict = f == DepthFunc::less || f == DepthFunc::greater;
    return {greater ? -depth : depth, strict ? n : -n, exact};
}

// A pixel that only triangles across shared edges surely cover together (either may
// take it) is surely covered by the worst of them: what all hide is hidden. The groups
// are taken per object (its triangles reach a pixel one after another, in draw order);
// two surfaces of one object in such doubt at one pixel count as one group, which only
// widens the band.
struct SharedEdgeCover {
    const Object* object = nullptr;  // the group being gathered
    DepthKey worst;                  // its worst key so far
    int members = 0;
    bool whole = true;    // every member passes the clear test
    bool byRule = false;  // a member covers it by the tie rule
    DepthKey best;        // the best worst key of the groups gathered
    void add(const Object* o, const DepthKey& k, bool passes, bool coversByRule) {
        if (o != object) {
            close();
            object = o;
            worst = k;
            members = 0;
            whole = true;
            byRule = false;
        }
        if (worst < k) worst = k;
        ++members;
        whole = whole && passes;
        byRule = byRule || coversByRule;
    }
    // A group counts where a member covers the pixel by the rule and another may instead
    // (a lone one: its neighbour is in doubt on another edge, and hides nothing).
    void close() {
        if (object && whole && byRule && members >= 2 && worst < best) best = worst;
        object = nullptr;
    }
};

}  // namespace shadecheck
