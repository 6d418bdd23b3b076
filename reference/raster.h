// Rasterization of the vertex stage's primitives (GL 2.1 section 3.5): coverage at pixel
// centers with the tie rule and the snapping tolerance, flat or perspective-correct
// interpolation of the fragment's inputs, the depth test, and the fragment stage's color and
// band joined per pixel into the band image (pipeline.h runs the whole pipeline).
#pragma once

#include <array>
#include <vector>

#include "band.h"
#include "case.h"
#include "fragment.h"
#include "geometry.h"
#include "precision.h"
#include "vertex_stage.h"

namespace shadecheck {

// The band image of the stage's primitives, drawn in the order of geometry's draws.
BandImage rasterize(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                    const PrecisionProfile& precision);

// The nominal image alone (rasterize(...).nominalImage() without the band's work): `stage`
// may be run with Bands::off.
Image rasterizeNominal(const Case& c, const SceneGeometry& geometry, const VertexStage& stage,
                       const PrecisionProfile& precision);

// --- A trace of one pixel (shadecheck explain): what the rasterizer did there.

// One fragment the rasterizer considered at the traced pixel, in draw order.
struct TracedFragment {
    std::size_t sequence = 0;     // the primitive's place in the draw order
    std::size_t objectIndex = 0;  // into Case::objects
    bool front = true;            // its facing (2.6), for two-sided lighting
    // The triangle as rasterized (after clipping, counter-clockwise on screen): window
    // x, y, z and 1/w, and each vertex's attributes (flat shading: the provoking vertex's).
    std::array<Vec4d, 3> window{};
    std::array<ClipVertex, 3> vertices{};
    std::array<double, 3> barycentric{};   // window-space (3.5.1), sum 1
    std::array<double, 3> edgeDistance{};  // pixels from each edge, positive inside
    double depth = 0.0;                    // window z at the center, interpolated linearly
    bool ambiguous = false;                // an edge lies within the snapping tolerance
    bool surelyCovers = false;             // it covers it, clear of every edge by the tolerance
    bool coversByRule = false;             // the reference's own decision, with the tie rule
    bool nominal = false;      // it wrote the nominal value (the last such is the visible one)
    bool visible = false;      // it may be the visible fragment: its band joins the pixel's
    FragmentInputs f, fx, fy;  // at the center, one pixel right, one pixel up
    FragmentBand band;         // visible only
};

struct RasterTrace {
    int x = 0, y = 0;             // GL window coordinates of the pixel (y up)
    double positionError = 0.0;   // pixels a vertex may move (snapping and float error)
    double edgeTolerance = 0.0;   // an edge this near may cover the center or not
    double depthTolerance = 0.0;  // fragments this near in window z both count
    std::vector<TracedFragment> fragments;
    bool backgroundJoins = false;  // nothing surely covers an ambiguous pixel
    // The pixel as rasterize gives it.
    Rgba nominal{}, lo{}, hi{};
    Cause widest = Cause::none;
    bool coverageAmbiguous = false;
};

// The pixel (x, y), GL window coordinates (y up), of rasterize(c, geometry, stage, precision):
// only its row is rasterized.
RasterTrace traceReferencePixel(const Case& c, const SceneGeometry& geometry,
                                const VertexStage& stage, const PrecisionProfile& precision, int x,
                                int y);

}  // namespace shadecheck
