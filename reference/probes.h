// The probes: small scenes, built in code, that isolate one primitive operation the band
// models (texture filtering, subpixel snapping, depth interpolation, lighting per vertex and
// per pixel), drawn into a float target (Backend::renderFloat) so that a driver's value is
// measured before any 8-bit conversion. This is the suite's minimal reproduction of every
// driver precision fact (docs/harness.md). Every scene uses an orthographic camera with the
// identity view, so that window coordinates follow from world coordinates in closed form
// (probe_measure.h).
#pragma once

#include <string>
#include <vector>

#include "case.h"

namespace shadecheck {

enum class ProbeKind {
    filterLinear,   // LINEAR magnification of random RGBA8 texels, against exact bilinear
    filterNearest,  // NEAREST, against the exact texel
    subpixel,       // vertical edges 2^-k pixel either side of a pixel center
    depth,          // window z of a plane, against its plane equation
    lighting,       // the lighting equation (per vertex, or per pixel), against the reference
};
const char* probeKindName(ProbeKind kind);

struct Probe {
    std::string id;  // "filter.linear.rotated", stable
    ProbeKind kind;
    std::string what;  // one line: what is drawn and measured
    Case c;            // c.id is "probe." + id
    // Subpixel probes: the edges are horizontal (they measure y) instead of vertical (x).
    bool horizontalEdges = false;
};

// The finest subpixel step the subpixel probe tries: edges at 2^-1 ... 2^-kMaxSubpixelStep px.
inline constexpr int kMaxSubpixelStep = 16;
// Its edges sit either side of the pixel centers of this column (or row).
inline constexpr int kSubpixelColumn = 16;

// Every probe, deterministic (texels from a fixed seed).
std::vector<Probe> probeCatalogue();

// Random RGBA8 texels, width x height, from `seed` (the raw output of std::mt19937, the same
// on every platform).
TexelImage randomTexels(int width, int height, unsigned seed);

}  // namespace shadecheck
