// What a case may ask for (docs/cases.md, "Limits"): bounds on memory (triangles, pixels)
// and on the magnitude of every number, checked when the case is read, before anything of
// its size is allocated.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "case.h"

namespace shadecheck {

// Triangles of all objects together: the reference keeps about 0.5 KB per triangle and per
// vertex in each render. Measured at this limit (a 1024 x 512 torus at 256^2 pixels): its
// nominal image alone peaks at 1.0 GB, a run of it on one driver at 2.4 GB (the band, both
// views and the coverage regions are drawn at once).
inline constexpr std::size_t kMaxTriangles = std::size_t{1} << 20;
// Pixels of the image: the band keeps about 100 bytes per pixel (nominal, lower and upper
// bound, depth, the deciding fragment), 2048^2 about 420 MB.
inline constexpr std::size_t kMaxPixels = std::size_t{2048} * 2048;
// The largest magnitude of any number a case gives (a coordinate, a scale, a color
// component, a size, a coefficient): the drivers compute in float32, and the squares and
// products the lighting equation takes of world coordinates (at most 1e6 + 1e6 * 1e6) stay
// far inside its range (3.4e38).
inline constexpr double kMaxMagnitude = 1e6;

// The triangles an object's shape is drawn with (geometry.h builds them).
std::size_t triangleCount(const Shape& shape);

struct LimitBreach {
    std::string key;  // where in the case: a top-level key ("image", "objects")
    std::string message;
};
// The limits the parsed case breaks, none if it keeps them.
std::vector<LimitBreach> limitBreaches(const Case& c);

}  // namespace shadecheck
