// How the reference arrives at one pixel, stage by stage (shadecheck explain): the fragments
// that may cover it, their weights, each vertex's lighting terms, the fragment stage and the
// band after each stage. Every number comes from the reference's own code (raster.h's
// traceReferencePixel, FragmentStage's trace, lightVertex's trace), so the trace cannot
// drift from the band that judges.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "case.h"
#include "geometry.h"
#include "lighting.h"
#include "precision.h"
#include "raster.h"
#include "result.h"

namespace shadecheck {

// One vertex of a traced primitive: its lighting (section 2.14.1) term by term.
struct VertexTrace {
    std::size_t index = 0;  // into SceneGeometry::vertices
    Vec4d clip;             // its clip coordinates
    EyeVertex eye;          // the eye-space position and normal the equation takes
    bool lit = false;       // lit per vertex (flat or smooth shading with lighting)
    LightingTrace<double> terms;
    LightingTrace<Interval> termsBand;
    Shade shade;  // the vertex's color and band for the fragment's facing
};

// One fragment that may cover the pixel.
struct FragmentExplanation {
    TracedFragment raster;
    // The primitive's vertices in the order drawn (before clipping), and which of them gives
    // a flat-shaded triangle its color (2.14.7).
    std::array<VertexTrace, 3> vertices{};
    std::size_t provoking = 2;
    FragmentTrace stages;  // the fragment stage, nominal and band
};

struct PixelTrace {
    int x = 0, y = 0;  // as the report shows it: row 0 at the top
    int width = 0, height = 0;
    Case reference;              // the case as the reference renders it
    PrecisionProfile precision;  // as the reference renders (perturbations applied)
    std::string perturbation;    // what a negative case's reference changes; "" if none
    RasterTrace raster;
    std::vector<FragmentExplanation> fragments;  // in draw order
};

// The trace of pixel (x, y), row 0 at the top, of the band `shadecheck run` judges case `c`
// by under `precision` (renderPerturbedReference). An Error for a pixel outside the image.
Result<PixelTrace> tracePixel(const Case& c, const SceneGeometry& geometry,
                              const PrecisionProfile& precision, int x, int y);

}  // namespace shadecheck
