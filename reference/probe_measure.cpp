#include "probe_measure.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "pipeline.h"

namespace shadecheck {
namespace {

int repeat(std::int64_t i, int size) {
    std::int64_t m = i % size;
    return static_cast<int>(m < 0 ? m + size : m);
}

double texel(const TexelImage& image, std::int64_t i, std::int64_t j, int ch) {
    const int x = repeat(i, image.width), y = repeat(j, image.height);
    return image.texels[(static_cast<std::size_t>(y) * image.width + x) * 4 + ch] / 255.0;
}

double distanceToInteger(double v) {
    return std::abs(v - std::round(v));
}

// Running error statistics.
struct Errors {
    int samples = 0;
    double max = 0.0, sumSquares = 0.0;
    void add(double e) {
        ++samples;
        max = std::max(max, std::abs(e));
        sumSquares += e * e;
    }
    double rms() const { return samples > 0 ? std::sqrt(sumSquares / samples) : 0.0; }
};

// Window center of the image pixel (x, row), row 0 at the top.
void pixelCenter(const FloatReadback& image, int x, int row, double& px, double& py) {
    px = x + 0.5;
    py = image.height - 1 - row + 0.5;
}

// The triangle whose interior holds window point (px, py), with its barycentric weights w.
const WindowTriangle* triangleAt(const std::vector<WindowTriangle>& tris, double px, double py,
                                 double (&w)[3]) {
    for (const WindowTriangle& t : tris)
        if (barycentric(t, px, py, w)) return &t;
    return nullptr;
}

// The texture-filter and lighting probes: each channel value against `exact`, and against
// the reference band of the advertised profile.
ProbeFigure measureColor(const Probe& probe, const SceneGeometry& geometry,
                         const FloatReadback& image, const PrecisionProfile& profile) {
    ProbeFigure f;
    f.unit = "LSB";
    const bool filter = probe.kind != ProbeKind::lighting;
    const BandImage band = renderReference(probe.c, geometry, profile);
    // The band of the weights alone, for what the filtered-value term covers.
    PrecisionProfile weightsOnly = profile;
    weightsOnly.filteredValueBits = 0;
    const bool split = filter && profile.filteredValueBits > 0;
    const BandImage weightsBand =
        split ? renderReference(probe.c, geometry, weightsOnly) : BandImage{};
    if (split) f.outsideWeightsBand = 0;
    const std::vector<WindowTriangle> tris = windowTriangles(probe.c, geometry);
    const TexelImage* texels = filter ? &probe.c.objects.front().texture->image : nullptr;
    Errors errors;
    int onGrid = 0;
    for (int row = 0; row < image.height; ++row)
        for (int x = 0; x < image.width; ++x) {
            const std::size_t i = band.index(x, row);
            double exact[4];
            if (filter) {
                double px, py, w[3];
                pixelCenter(image, x, row, px, py);
                const WindowTriangle* hit = triangleAt(tris, px, py, w);
                if (!hit) {
                    ++f.excluded;
                    continue;
                }
                const double s = w[0] * hit->s[0] + w[1] * hit->s[1] + w[2] * hit->s[2];
                const double t = w[0] * hit->t[0] + w[1] * hit->t[1] + w[2] * hit->t[2];
                if (probe.kind == ProbeKind::filterNearest &&
                    (distanceToInteger(s * texels->width) < 1e-3 ||
                     distanceToInteger(t * texels->height) < 1e-3)) {
                    ++f.excluded;
                    continue;
                }
                for (int ch = 0; ch < 4; ++ch)
                    exact[ch] = probe.kind == ProbeKind::filterNearest
                                    ? exactNearest(*texels, s, t, ch)
                                    : exactBilinear(*texels, s, t, ch);
            } else {
                // Silhouettes (either side may cover them) and the background are no lighting.
                if (band.coverageAmbiguous[i] || band.widest[i] == Cause::coverage ||
                    band.nominal[i * 4 + 3] < 1.0f) {
                    ++f.excluded;
                    continue;
                }
                for (int ch = 0; ch < 4; ++ch) exact[ch] = band.nominal[i * 4 + ch];
            }
            for (int ch = 0; ch < 4; ++ch) {
                const double v = image.rgba[i * 4 + ch];
                const double lo = band.lo[i * 4 + ch], hi = band.hi[i * 4 + ch];
                errors.add((v - exact[ch]) * 255.0);
                if (distanceToInteger(v * 255.0) < 1e-3) ++onGrid;
                f.bandAllows =
                    std::max(f.bandAllows, 255.0 * std::max(hi - exact[ch], exact[ch] - lo));
                // Written as "not inside": a NaN compares false with both bounds, and lies
                // outside every band.
                const double slack = kFloatReadbackSlack;
                if (!(v >= lo - slack && v <= hi + slack)) {
                    ++f.outsideBand;
                    f.beyondBand = std::max(f.beyondBand, 255.0 * std::max(lo - v, v - hi));
                }
                if (split) {
                    const double wlo = weightsBand.lo[i * 4 + ch], whi = weightsBand.hi[i * 4 + ch];
                    if (!(v >= wlo - slack && v <= whi + slack)) {
                        ++f.outsideWeightsBand;
                        f.beyondWeightsBand =
                            std::max(f.beyondWeightsBand, 255.0 * std::max(wlo - v, v - whi));
                    }
                }
            }
        }
    f.samples = errors.samples;
    f.maxError = errors.max;
    f.rmsError = errors.rms();
    if (f.samples > 0) f.onGrid = static_cast<double>(onGrid) / f.samples;
    f.covered = f.samples > 0 && f.outsideBand == 0;
    return f;
}

// Window z against the plane through the triangle's window-space vertices.
Result<ProbeFigure> measureDepth(const Probe& probe, const SceneGeometry& geometry,
                                 const FloatReadback& image, const PrecisionProfile& profile) {
    if (image.depth.size() != static_cast<std::size_t>(image.width) * image.height)
        return Error{"the backend read back no depth"};
    ProbeFigure f;
    f.unit = "2^-24";
    const double unit = std::ldexp(1.0, 24);
    const double snap = std::ldexp(1.0, -(profile.subpixelBits + 1));
    Errors errors;
    const std::vector<WindowTriangle> tris = windowTriangles(probe.c, geometry);
    for (int row = 0; row < image.height; ++row)
        for (int x = 0; x < image.width; ++x) {
            double px, py, w[3];
            pixelCenter(image, x, row, px, py);
            const WindowTriangle* hit = triangleAt(tris, px, py, w);
            if (!hit) {
                ++f.excluded;
                continue;
            }
            const WindowTriangle& t = *hit;
            const double exact = w[0] * t.z[0] + w[1] * t.z[1] + w[2] * t.z[2];
            // The band's depth model: window z to relative_error (it lies in [0, 1]), the
            // vertices snapped by half a subpixel step: the plane's gradient times that.
            const double area =
                (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
            const double dzdx =
                ((t.z[1] - t.z[0]) * (t.y[2] - t.y[0]) - (t.z[2] - t.z[0]) * (t.y[1] - t.y[0])) /
                area;
            const double dzdy =
                ((t.x[1] - t.x[0]) * (t.z[2] - t.z[0]) - (t.x[2] - t.x[0]) * (t.z[1] - t.z[0])) /
                area;
            const double allowed = profile.relativeError + (std::abs(dzdx) + std::abs(dzdy)) * snap;
            const double d = image.depth[image.index(x, row)];
            errors.add((d - exact) * unit);
            f.bandAllows = std::max(f.bandAllows, allowed * unit);
            if (!(std::abs(d - exact) <= allowed)) {  // NaN too
                ++f.outsideBand;
                f.beyondBand = std::max(f.beyondBand, (std::abs(d - exact) - allowed) * unit);
            }
        }
    f.samples = errors.samples;
    f.maxError = errors.max;
    f.rmsError = errors.rms();
    f.covered = f.samples > 0 && f.outsideBand == 0;
    return f;
}

// The finest step k whose edges all land on the side of the pixel center they were put on.
ProbeFigure measureSubpixel(const Probe& probe, const FloatReadback& image,
                            const PrecisionProfile& profile) {
    ProbeFigure f;
    f.unit = "bits";
    f.bandAllows = profile.subpixelBits;
    int measured = 0;
    bool following = true;
    for (int k = 1; k <= kMaxSubpixelStep; ++k) {
        bool all = true;
        for (int side = 0; side < 2; ++side)
            for (int r = 0; r < 2; ++r) {
                const int across = 2 * (2 * (k - 1) + side) + r;  // the strip's pixel
                const float* p = probe.horizontalEdges
                                     ? image.pixel(across, image.height - 1 - kSubpixelColumn)
                                     : image.pixel(kSubpixelColumn, image.height - 1 - across);
                const bool covered = p[0] > 0.5f;
                ++f.samples;
                if (covered != (side == 0)) {
                    all = false;
                    ++f.outsideBand;
                }
            }
        if (!all && following) f.note = "first step not followed: 2^-" + std::to_string(k);
        following = following && all;
        if (following) measured = k;
    }
    f.maxError = measured;
    f.rmsError = measured;
    if (following) f.note = "every step to 2^-" + std::to_string(kMaxSubpixelStep) + " followed";
    f.outsideBand = measured >= profile.subpixelBits ? 0 : 1;
    f.covered = measured >= profile.subpixelBits;
    return f;
}

}  // namespace

double exactNearest(const TexelImage& image, double s, double t, int ch) {
    return texel(image, static_cast<std::int64_t>(std::floor(s * image.width)),
                 static_cast<std::int64_t>(std::floor(t * image.height)), ch);
}

double exactBilinear(const TexelImage& image, double s, double t, int ch) {
    const double u = s * image.width - 0.5, v = t * image.height - 0.5;
    const double i0 = std::floor(u), j0 = std::floor(v);
    const double alpha = u - i0, beta = v - j0;
    const auto i = static_cast<std::int64_t>(i0), j = static_cast<std::int64_t>(j0);
    return (1 - alpha) * (1 - beta) * texel(image, i, j, ch) +
           alpha * (1 - beta) * texel(image, i + 1, j, ch) +
           (1 - alpha) * beta * texel(image, i, j + 1, ch) +
           alpha * beta * texel(image, i + 1, j + 1, ch);
}

bool barycentric(const WindowTriangle& t, double px, double py, double w[3]) {
    const double area =
        (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
    if (area == 0.0) return false;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        w[k] = ((t.x[b] - t.x[a]) * (py - t.y[a]) - (t.y[b] - t.y[a]) * (px - t.x[a])) / area;
        if (w[k] < 0.0) return false;
    }
    return true;
}

std::vector<WindowTriangle> windowTriangles(const Case& c, const SceneGeometry& geometry) {
    std::vector<WindowTriangle> out;
    const Orthographic* o = std::get_if<Orthographic>(&c.camera.projection);
    if (!o) return out;
    for (std::size_t v = 0; v + 2 < geometry.vertices.size(); v += 3) {
        WindowTriangle t{};
        for (int k = 0; k < 3; ++k) {
            const Vertex& vx = geometry.vertices[v + static_cast<std::size_t>(k)];
            t.x[k] = (vx.position[0] - o->left) / (o->right - o->left) * c.width;
            t.y[k] = (vx.position[1] - o->bottom) / (o->top - o->bottom) * c.height;
            t.z[k] = (-static_cast<double>(vx.position[2]) - o->near) / (o->far - o->near);
            t.s[k] = vx.texcoord[0];
            t.t[k] = vx.texcoord[1];
        }
        out.push_back(t);
    }
    return out;
}

Result<ProbeFigure> measureProbe(const Probe& probe, const SceneGeometry& geometry,
                                 const FloatReadback& image, const PrecisionProfile& profile) {
    if (image.width != probe.c.width || image.height != probe.c.height ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        return Error{"the float image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + ", not the probe's " +
                     std::to_string(probe.c.width) + "x" + std::to_string(probe.c.height)};
    switch (probe.kind) {
        case ProbeKind::subpixel:
            return measureSubpixel(probe, image, profile);
        case ProbeKind::depth:
            return measureDepth(probe, geometry, image, profile);
        case ProbeKind::filterLinear:
        case ProbeKind::filterNearest:
        case ProbeKind::lighting:
            return measureColor(probe, geometry, image, profile);
    }
    return Error{"unknown probe kind"};
}

}  // namespace shadecheck
