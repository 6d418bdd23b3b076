#include "texture.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace shadecheck {
namespace {

// The bilinear blend of GL 2.1 equation 3.26.
Rgba bilinear(const Rgba& t00, const Rgba& t10, const Rgba& t01, const Rgba& t11, double alpha,
              double beta) {
    Rgba out{};
    for (int ch = 0; ch < 4; ++ch)
        out[ch] = (1.0 - alpha) * (1.0 - beta) * t00[ch] + alpha * (1.0 - beta) * t10[ch] +
                  (1.0 - alpha) * beta * t01[ch] + alpha * beta * t11[ch];
    return out;
}

// How far apart in s (or t) two coordinates sample the same texels: 1 for REPEAT, 2 for
// MIRRORED_REPEAT (one period forward, one mirrored), none (0) for CLAMP_TO_EDGE.
double periodInCoordinate(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::repeat:
            return 1.0;
        case TextureWrap::mirroredRepeat:
            return 2.0;
        case TextureWrap::clampToEdge:
            break;
    }
    return 0.0;
}

// The same period in texels (0: none).
std::int64_t periodInTexels(TextureWrap wrap, int size) {
    return static_cast<std::int64_t>(periodInCoordinate(wrap)) * size;
}

// The unnormalized coordinate u = s * size (GL 2.1 section 3.8.8). Whole periods of REPEAT
// and MIRRORED_REPEAT are removed from s first (std::fmod is exact, and section 3.8.7 says
// only the fractional part counts), so that u stays within two periods of 0 and keeps its
// fraction bits even for s = 10^4; CLAMP_TO_EDGE clamps u just outside the texels, where
// every value samples the edge.
double unnormalized(TextureWrap wrap, double s, int size) {
    const double period = periodInCoordinate(wrap);
    if (period > 0.0) return std::fmod(s, period) * size;
    return std::clamp(s * size, -2.0, size + 2.0);
}

std::int64_t floorToInt(double x) {
    return static_cast<std::int64_t>(std::floor(x));
}

// LINEAR's fractions: alpha = frac(u - 1/2), beta = frac(v - 1/2).
struct LinearFractions {
    double alpha = 0.0, beta = 0.0;
};

// Calls tap(i, j, weight) for each texel `filter` takes at unnormalized (u, v) of a usable
// image, in the order of equation 3.26's terms (GL 2.1 section 3.8.8); LINEAR's fractions.
template <class Tap>
LinearFractions forEachTap(const Texture& tex, TextureFilter filter, double u, double v,
                           const Tap& tap) {
    const int w = tex.image.width, h = tex.image.height;
    // Step 1, NEAREST (equations 3.23, 3.24): i = floor(u), j = floor(v), wrapped.
    if (filter == TextureFilter::nearest) {
        tap(wrapTexel(tex.wrapS, floorToInt(u), w), wrapTexel(tex.wrapT, floorToInt(v), h), 1.0);
        return {};
    }
    // Step 2, LINEAR: i0 = floor(u - 1/2), i1 = i0 + 1, alpha = frac(u - 1/2), the same in v
    // with beta, and the four texels weighted by equation 3.26.
    const double x = u - 0.5, y = v - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto i0 = static_cast<std::int64_t>(fx), j0 = static_cast<std::int64_t>(fy);
    const int ia = wrapTexel(tex.wrapS, i0, w), ib = wrapTexel(tex.wrapS, i0 + 1, w);
    const int ja = wrapTexel(tex.wrapT, j0, h), jb = wrapTexel(tex.wrapT, j0 + 1, h);
    const double alpha = x - fx, beta = y - fy;
    tap(ia, ja, (1.0 - alpha) * (1.0 - beta));
    tap(ib, ja, alpha * (1.0 - beta));
    tap(ia, jb, (1.0 - alpha) * beta);
    tap(ib, jb, alpha * beta);
    return {alpha, beta};
}

// The coordinates sampled: (0, 0) for those that are not finite, unnormalized (3.8.8).
std::pair<double, double> unnormalizedCoordinates(const Texture& tex, double s, double t) {
    if (!std::isfinite(s)) s = 0.0;
    if (!std::isfinite(t)) t = 0.0;
    return {unnormalized(tex.wrapS, s, tex.image.width),
            unnormalized(tex.wrapT, t, tex.image.height)};
}

// --- The band.

// The range of u an implementation may use along one axis, in texels; `all` when the
// coordinate or its error is not finite, or spans so much that every texel is possible.
struct AxisRange {
    double lo = 0.0;
    double hi = 0.0;
    bool all = false;
};

AxisRange axisRange(TextureWrap wrap, double s, double error, int size) {
    if (!std::isfinite(s) || !std::isfinite(error)) return {0.0, 0.0, true};
    error = std::abs(error);
    if (periodInCoordinate(wrap) == 0.0) {
        // CLAMP_TO_EDGE: from s itself (a box far outside [0, 1] may still reach into it).
        const double lo = std::clamp((s - error) * size, -2.0, size + 2.0);
        const double hi = std::clamp((s + error) * size, -2.0, size + 2.0);
        return {lo, hi, false};
    }
    const double center = unnormalized(wrap, s, size);
    const double reach = error * size;
    if (!std::isfinite(reach)) return {0.0, 0.0, true};
    return {center - reach, center + reach, false};
}

// The texel indices an axis may take, as wrapped indices: a contiguous run of unwrapped
// indices [first, last], or every index.
struct AxisTexels {
    std::int64_t first = 0;
    std::int64_t last = 0;
    bool all = false;
};

// Calls f(i) for each wrapped index of `run` (some maybe twice), without allocating: the
// band is computed per pixel.
template <class F>
void forEachTexel(const AxisTexels& run, TextureWrap wrap, int size, const F& f) {
    const std::int64_t period = periodInTexels(wrap, size);
    if (run.all || (period > 0 && run.last - run.first + 1 >= period)) {
        for (int i = 0; i < size; ++i) f(i);
        return;
    }
    std::int64_t first = run.first, last = run.last;
    if (period == 0) {
        // CLAMP_TO_EDGE: indices past an edge are the edge texel.
        first = std::clamp<std::int64_t>(first, 0, size - 1);
        last = std::clamp<std::int64_t>(last, 0, size - 1);
    }
    for (std::int64_t i = first; i <= last; ++i) f(wrapTexel(wrap, i, size));
}

// One LINEAR cell along an axis: texels i0 = cell and i1 = cell + 1 (unwrapped), with the
// weight alpha of i1 anywhere in [alphaLo, alphaHi].
struct Cell {
    std::int64_t cell = 0;
    double alphaLo = 0.0;
    double alphaHi = 0.0;
};

// Exact corner evaluation for up to this many cells an axis; beyond it, the covered texels.
constexpr int kMaxCells = 8;

struct LinearAxis {
    std::array<Cell, kMaxCells> cells{};
    int count = 0;         // 0: too many cells (or all), use `texels`
    AxisTexels texels;     // every texel with a weight that may be nonzero
    bool crosses = false;  // the range holds a texel-center breakpoint
};

// The cells that x = u - 1/2 may fall in over `range`, each with its range of alpha widened
// by the weight quantization q (and kept within [0, 1]).
LinearAxis linearAxis(const AxisRange& range, double q) {
    LinearAxis axis;
    if (range.all) {
        axis.texels.all = true;
        axis.crosses = true;
        return axis;
    }
    const double xLo = range.lo - 0.5, xHi = range.hi - 0.5;
    const double kLo = std::floor(xLo), kHi = std::floor(xHi);
    axis.crosses = kHi > kLo;
    if (kHi - kLo + 1.0 > kMaxCells) {
        // The range is bounded by a few periods of u or clamped (axisRange), so this fits.
        if (kHi - kLo > 1e9) {
            axis.texels.all = true;
        } else {
            axis.texels = {static_cast<std::int64_t>(kLo), static_cast<std::int64_t>(kHi) + 1,
                           false};
        }
        return axis;
    }
    const auto first = static_cast<std::int64_t>(kLo), last = static_cast<std::int64_t>(kHi);
    axis.texels = {first, last + 1, false};
    for (std::int64_t k = first; k <= last; ++k) {
        const double kd = static_cast<double>(k);
        const double aLo = std::max(xLo, kd) - kd, aHi = std::min(xHi, kd + 1.0) - kd;
        axis.cells[static_cast<std::size_t>(axis.count++)] = {k, std::max(0.0, aLo - q),
                                                              std::min(1.0, aHi + q)};
    }
    return axis;
}

// The texels NEAREST may pick over `range`, u itself quantized by up to q.
AxisTexels nearestAxis(const AxisRange& range, double q, bool& crosses) {
    if (range.all) {
        crosses = true;
        return {0, 0, true};
    }
    const double iLo = std::floor(range.lo - q), iHi = std::floor(range.hi + q);
    crosses = iHi > iLo;
    if (iHi - iLo > 1e9) return {0, 0, true};
    return {static_cast<std::int64_t>(iLo), static_cast<std::int64_t>(iHi), false};
}

// A running per-channel hull.
struct Hull {
    Rgba lo{};
    Rgba hi{};
    bool empty = true;

    void add(const Rgba& v) {
        for (int ch = 0; ch < 4; ++ch) {
            lo[ch] = empty ? v[ch] : std::min(lo[ch], v[ch]);
            hi[ch] = empty ? v[ch] : std::max(hi[ch], v[ch]);
        }
        empty = false;
    }
    void add(const Hull& other) {
        if (other.empty) return;
        add(other.lo);
        add(other.hi);
    }
};

// The hull of the texels in the product of two axes' runs (a convex combination of texels
// lies in their hull, so this bounds any filter over them).
void addCoveredTexels(const Texture& tex, const AxisTexels& runS, const AxisTexels& runT,
                      Hull& hull) {
    const TexelImage& image = tex.image;
    forEachTexel(runT, tex.wrapT, image.height, [&](int j) {
        forEachTexel(runS, tex.wrapS, image.width,
                     [&](int i) { hull.add(texelWithin(image, i, j)); });
    });
}

// One filter's band over the error box; sets `ambiguous` when other texels may be taken.
Hull filterBand(const Texture& tex, TextureFilter filter, const AxisRange& rangeS,
                const AxisRange& rangeT, double q, bool& ambiguous) {
    const TexelImage& image = tex.image;
    Hull hull;
    if (filter == TextureFilter::nearest) {
        // NEAREST: any texel whose square the (quantized) box reaches.
        bool crossesS = false, crossesT = false;
        const AxisTexels runS = nearestAxis(rangeS, q, crossesS);
        const AxisTexels runT = nearestAxis(rangeT, q, crossesT);
        ambiguous = ambiguous || crossesS || crossesT;
        addCoveredTexels(tex, runS, runT, hull);
        return hull;
    }
    // LINEAR: bilinear in (alpha, beta) within each cell, so its extremes over a cell's
    // rectangle of weights lie at the rectangle's corners.
    const LinearAxis axisS = linearAxis(rangeS, q), axisT = linearAxis(rangeT, q);
    ambiguous = ambiguous || axisS.crosses || axisT.crosses;
    if (axisS.count == 0 || axisT.count == 0) {
        addCoveredTexels(tex, axisS.texels, axisT.texels, hull);
        return hull;
    }
    for (int a = 0; a < axisS.count; ++a) {
        const Cell& cs = axisS.cells[static_cast<std::size_t>(a)];
        const int ia = wrapTexel(tex.wrapS, cs.cell, image.width);
        const int ib = wrapTexel(tex.wrapS, cs.cell + 1, image.width);
        for (int b = 0; b < axisT.count; ++b) {
            const Cell& ct = axisT.cells[static_cast<std::size_t>(b)];
            const int ja = wrapTexel(tex.wrapT, ct.cell, image.height);
            const int jb = wrapTexel(tex.wrapT, ct.cell + 1, image.height);
            const Rgba t00 = texelWithin(image, ia, ja), t10 = texelWithin(image, ib, ja);
            const Rgba t01 = texelWithin(image, ia, jb), t11 = texelWithin(image, ib, jb);
            for (double alpha : {cs.alphaLo, cs.alphaHi})
                for (double beta : {ct.alphaLo, ct.alphaHi})
                    hull.add(bilinear(t00, t10, t01, t11, alpha, beta));
        }
    }
    return hull;
}

// A filtered value rounded to `bits` bits per channel is one of the values k / (2^bits - 1)
// next to the exact one, either of them (the rounding mode is the implementation's): so the
// hull grows to the largest such value at or below lo and the smallest at or above hi. A bound
// within kRepresentableSlack of a step of such a value is that value: the double evaluation of
// a blend of representable texels errs by far less, and must not add a step of its own.
constexpr double kRepresentableSlack = 1e-9;

void widenToRepresentable(Hull& hull, int bits) {
    const double steps = std::ldexp(1.0, std::clamp(bits, 1, 32)) - 1.0;
    for (int ch = 0; ch < 4; ++ch) {
        hull.lo[ch] = std::max(0.0, std::floor(hull.lo[ch] * steps + kRepresentableSlack) / steps);
        hull.hi[ch] = std::min(1.0, std::ceil(hull.hi[ch] * steps - kRepresentableSlack) / steps);
    }
}

}  // namespace

int wrapTexel(TextureWrap wrap, std::int64_t i, int size) {
    if (size <= 1) return 0;
    const auto n = static_cast<std::int64_t>(size);
    // Within the texels every wrap mode leaves the index as it is: the common case, without
    // the divisions below.
    if (i >= 0 && i < n) return static_cast<int>(i);
    switch (wrap) {
        case TextureWrap::repeat: {
            const std::int64_t m = i % n;
            return static_cast<int>(m < 0 ? m + n : m);
        }
        case TextureWrap::mirroredRepeat: {
            // Even periods forward, odd periods mirrored: mirror(f) of section 3.8.7.
            std::int64_t m = i % (2 * n);
            if (m < 0) m += 2 * n;
            return static_cast<int>(m < n ? m : 2 * n - 1 - m);
        }
        case TextureWrap::clampToEdge:
            break;
    }
    return static_cast<int>(std::clamp<std::int64_t>(i, 0, n - 1));
}

TextureFilter filterAt(const Texture& tex, double rho) {
    // lambda = log2(rho) <= c = 0 (sections 3.8.8, 3.8.9), written as rho <= 1.
    return rho > 1.0 ? tex.minFilter : tex.magFilter;
}

bool filterDependsOnScale(const Texture& tex) {
    return tex.minFilter != tex.magFilter;
}

TextureTaps textureTaps(const Texture& tex, double s, double t, double rho) {
    TextureTaps out;
    out.filter = filterAt(tex, rho);
    if (!isUsable(tex.image)) return out;
    std::tie(out.u, out.v) = unnormalizedCoordinates(tex, s, t);
    const LinearFractions f =
        forEachTap(tex, out.filter, out.u, out.v, [&](int i, int j, double w) {
            out.slots[out.count++] = {i, j, w, texelWithin(tex.image, i, j)};
        });
    out.alpha = f.alpha;
    out.beta = f.beta;
    return out;
}

Rgba sampleTexture(const Texture& tex, double s, double t, double rho) {
    if (!isUsable(tex.image)) return {0.0, 0.0, 0.0, 1.0};
    const auto [u, v] = unnormalizedCoordinates(tex, s, t);
    // The weighted sum in the taps' order (equation 3.26's), as the taps come: textureTaps'
    // texels and weights, without keeping them. Weights and texels are at least +0, so the
    // first term added to 0 is that term exactly.
    Rgba out{};
    forEachTap(tex, filterAt(tex, rho), u, v, [&](int i, int j, double w) {
        const Rgba texel = texelWithin(tex.image, i, j);
        for (int ch = 0; ch < 4; ++ch) out[ch] += w * texel[ch];
    });
    return out;
}

TexelBand sampleTextureBand(const Texture& tex, double s, double t, double sError, double tError,
                            double rho, FilterPrecision precision) {
    TexelBand band;
    if (!isUsable(tex.image)) {
        band.lo = band.hi = {0.0, 0.0, 0.0, 1.0};
        return band;
    }
    // The weight (and NEAREST coordinate) quantization: 2^-bits either way.
    const double q = std::ldexp(1.0, -std::clamp(precision.weightBits, 0, 60));
    const AxisRange rangeS = axisRange(tex.wrapS, s, sError, tex.image.width);
    const AxisRange rangeT = axisRange(tex.wrapT, t, tError, tex.image.height);

    // Which filters may apply: the implementation's rho lies in [rho, 2 rho] (equation 3.21's
    // allowed approximation), give or take its own rounding.
    constexpr double kRhoSlack = 1e-6;
    const bool magPossible = !(rho * (1.0 - kRhoSlack) > 1.0);
    const bool minPossible = 2.0 * rho * (1.0 + kRhoSlack) > 1.0;
    Hull hull;
    bool ambiguous = false;
    if (magPossible) hull.add(filterBand(tex, tex.magFilter, rangeS, rangeT, q, ambiguous));
    if (minPossible && (!magPossible || tex.minFilter != tex.magFilter)) {
        hull.add(filterBand(tex, tex.minFilter, rangeS, rangeT, q, ambiguous));
        if (magPossible) ambiguous = true;
    }
    if (precision.valueBits > 0) widenToRepresentable(hull, precision.valueBits);
    band.lo = hull.lo;
    band.hi = hull.hi;
    band.ambiguous = ambiguous;
    return band;
}

// --- Texture environment, GL 2.1 section 3.8.13, table 3.21.

Rgba textureEnvironment(TextureEnvMode mode, TexelFormat format, const Rgba& fragment,
                        const Rgba& texel) {
    const bool hasAlpha = format == TexelFormat::rgba;
    Rgba out{};
    for (int ch = 0; ch < 3; ++ch)
        out[ch] = mode == TextureEnvMode::modulate ? fragment[ch] * texel[ch] : texel[ch];
    if (!hasAlpha)
        out[3] = fragment[3];  // RGB: Av = Ap for both
    else
        out[3] = mode == TextureEnvMode::modulate ? fragment[3] * texel[3] : texel[3];
    return out;
}

TexelBand textureEnvironment(TextureEnvMode mode, TexelFormat format, const TexelBand& fragment,
                             const TexelBand& texel) {
    // Colors are >= 0, so each product is monotone in both factors.
    Rgba fLo{}, tLo{};
    for (int ch = 0; ch < 4; ++ch) {
        fLo[ch] = std::max(0.0, fragment.lo[ch]);
        tLo[ch] = std::max(0.0, texel.lo[ch]);
    }
    TexelBand out;
    out.lo = textureEnvironment(mode, format, fLo, tLo);
    out.hi = textureEnvironment(mode, format, fragment.hi, texel.hi);
    out.ambiguous = fragment.ambiguous || texel.ambiguous;
    return out;
}

}  // namespace shadecheck
