#include "shade.h"

#include <algorithm>

namespace shadecheck {

Shade shadeFrom(const VertexColor<double>& nominal, const VertexColor<Interval>& band) {
    const double n[kShadeChannels] = {nominal.primary.x,  nominal.primary.y,   nominal.primary.z,
                                      nominal.alpha,      nominal.secondary.x, nominal.secondary.y,
                                      nominal.secondary.z};
    const Interval b[kShadeChannels] = {band.primary.x,  band.primary.y,   band.primary.z,
                                        band.alpha,      band.secondary.x, band.secondary.y,
                                        band.secondary.z};
    Shade s;
    for (int k = 0; k < kShadeChannels; ++k)
        s[k] = {n[k], {std::min(b[k].lo, n[k]), std::max(b[k].hi, n[k])}};
    return s;
}

Shade shadeFrom(const VertexColor<double>& nominal) {
    const auto i = [](double v) { return Interval(v); };
    return shadeFrom(nominal,
                     {{i(nominal.primary.x), i(nominal.primary.y), i(nominal.primary.z)},
                      i(nominal.alpha),
                      {i(nominal.secondary.x), i(nominal.secondary.y), i(nominal.secondary.z)}});
}

Shade exactShade(const Color<double>& rgba) {
    Shade s;
    for (int k = 0; k < 4; ++k) s[k] = {rgba[k], {rgba[k], rgba[k]}};
    return s;
}

Shade lerp(const Shade& a, const Shade& b, double t) {
    auto mix = [t](double x, double y) { return x + t * (y - x); };
    Shade r;
    for (int k = 0; k < kShadeChannels; ++k)
        r[k] = {mix(a[k].value, b[k].value),
                {mix(a[k].band.lo, b[k].band.lo), mix(a[k].band.hi, b[k].band.hi)}};
    return r;
}

void addWeighted(Shade& sum, const Shade& s, double w) {
    for (int k = 0; k < kShadeChannels; ++k) {
        sum[k].value += w * s[k].value;
        sum[k].band.lo += w * s[k].band.lo;
        sum[k].band.hi += w * s[k].band.hi;
    }
}

void addWeightedValues(Shade& sum, const Shade& s, double w) {
    for (int k = 0; k < kShadeChannels; ++k) sum[k].value += w * s[k].value;
}

}  // namespace shadecheck
