// The color the rasterizer interpolates across a triangle (flat and smooth shading, GL 2.1
// section 2.14.7): per channel its nominal value and its band, for one face.
#pragma once

#include <array>

#include "interval.h"
#include "lighting.h"

namespace shadecheck {

constexpr int kShadeChannels = 7;  // primary RGBA, secondary RGB

// An RGBA color in the scalar T: double for the nominal value, Interval for the band.
template <class T>
using Color = std::array<T, 4>;

// One channel: the nominal value and the band of values an implementation may hold there.
// The band is a range, not a computation: interpolating it interpolates each end.
struct ShadeChannel {
    struct Range {
        double lo = 0.0, hi = 0.0;
    };
    double value = 0.0;
    Range band;
};
using Shade = std::array<ShadeChannel, kShadeChannels>;

// The lit color of a vertex: the nominal value, and the band around it (which holds it).
Shade shadeFrom(const VertexColor<double>& nominal, const VertexColor<Interval>& band);
// The lit color of a vertex whose band is not computed: the band is the value itself.
Shade shadeFrom(const VertexColor<double>& nominal);
// A color known exactly (lighting off): its band is the value itself; no secondary color.
Shade exactShade(const Color<double>& rgba);

// a + t (b - a), each channel's value and band ends.
Shade lerp(const Shade& a, const Shade& b, double t);
// sum += w s, each channel's value and band ends (a weighted sum of the vertices' shades).
void addWeighted(Shade& sum, const Shade& s, double w);
// sum += w s, each channel's value only (the band ends stay as they are).
void addWeightedValues(Shade& sum, const Shade& s, double w);

}  // namespace shadecheck
