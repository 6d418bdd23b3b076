// What a probe (probes.h) measures in a driver's float image, against exact values computed
// here in closed form (texture filtering, the plane equation of depth, coverage of edges at
// known positions) or the reference's nominal value (lighting), and whether the band the
// driver's advertised profile gives covers what was measured. No GPU API.
#pragma once

#include <string>

#include "float_readback.h"
#include "geometry.h"
#include "precision.h"
#include "probes.h"
#include "result.h"

namespace shadecheck {

// The float target's own rounding: a value stored in float32 and compared with the band's
// float bounds may differ by a few float32 steps (1e-6 is about 2.6e-4 LSB).
inline constexpr double kFloatReadbackSlack = 1e-6;

struct ProbeFigure {
    std::string unit;       // "LSB" (1/255), "2^-24" (window z), "bits" (subpixel)
    int samples = 0;        // channel values (or edges) measured
    int excluded = 0;       // left out: a NEAREST sample within 1e-3 texel of a boundary, ...
    double maxError = 0.0;  // against the exact value, in `unit`; subpixel: the measured bits
    double rmsError = 0.0;
    // Colors: the share of values on the 8-bit grid (|255 v - round(255 v)| < 1e-3); -1 n/a.
    double onGrid = -1.0;
    // The largest error the advertised band allows at a measured sample, in `unit`
    // (subpixel: the advertised bits).
    double bandAllows = 0.0;
    int outsideBand = 0;      // samples outside the advertised band
    double beyondBand = 0.0;  // the farthest a sample lies outside the band, in `unit`
    // Filters: the samples outside the band of the weights alone (the profile with
    // filteredValueBits = 0), and how far: what the filtered-value term has to cover (an
    // implementation that filters at the format's precision, llvmpipe's AoS path, lands up
    // to about 0.9 LSB beyond it). -1: not a filter, or the profile has no such term.
    int outsideWeightsBand = -1;
    double beyondWeightsBand = 0.0;
    bool covered = false;  // outsideBand == 0 (subpixel: measured >= advertised bits)
    std::string note;
};

// Measures `image`, the driver's renderFloat of probe.c with `geometry`, judged by `profile`.
// An Error: the image has the wrong size, or a depth probe's image has no depth.
Result<ProbeFigure> measureProbe(const Probe& probe, const SceneGeometry& geometry,
                                 const FloatReadback& image, const PrecisionProfile& profile);

// Exact filtering as GL 2.1 section 3.8.8 defines it for one level, REPEAT wrap, texels as
// byte / 255: NEAREST takes texel (floor(s W), floor(t H)); LINEAR weighs the four texels
// around (s W - 1/2, t H - 1/2) by (1 - alpha)(1 - beta), ... (equation 3.26). Channel ch.
double exactNearest(const TexelImage& image, double s, double t, int ch);
double exactBilinear(const TexelImage& image, double s, double t, int ch);

// A point in a triangle of window coordinates: its barycentric weights, or none.
struct WindowTriangle {
    double x[3], y[3], z[3];
    double s[3], t[3];
};
bool barycentric(const WindowTriangle& tri, double px, double py, double weights[3]);

// The probe's triangles in window coordinates: world (= eye, the view is the identity)
// through its orthographic camera and a width x height viewport (glOrtho, glViewport,
// glDepthRange(0, 1)).
std::vector<WindowTriangle> windowTriangles(const Case& c, const SceneGeometry& geometry);

}  // namespace shadecheck
