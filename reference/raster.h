// The reference pipeline: per-vertex lighting, clipping, rasterization at pixel centers,
// Gouraud or flat interpolation, the depth test, and for every pixel the band of values a
// conformant implementation with the given precision may produce.
#pragma once

#include "band.h"
#include "case.h"
#include "geometry.h"
#include "precision.h"

namespace shadecheck {

BandImage renderReference(const Case& c, const SceneGeometry& geometry,
                          const PrecisionProfile& precision);

}  // namespace shadecheck
