#include "fragment.h"

#include <algorithm>
#include <cmath>

#include "texture.h"

namespace shadecheck {

namespace {

// How many floating-point operations interpolating one attribute takes: the bound on its
// rounding is this many times the relative error of one.
constexpr double kInterpolationOps = 8.0;

double mid(double v) {
    return v;
}
double mid(const Interval& v) {
    return v.mid();
}

// The screen-space change of a value over one pixel, summed over x and y.
double slope(double f, double fx, double fy) {
    return std::abs(fx - f) + std::abs(fy - f);
}

// A value known up to `spread`, then rounded like an input of the implementation.
Interval uncertain(double v, double spread, double eps) {
    double d = spread + std::abs(v) * eps;
    return {v - d, v + d, eps};
}

Vec3<Interval> uncertain(const Vec3d& v, const Vec3d& vx, const Vec3d& vy, double positionError,
                         double eps) {
    return {uncertain(v.x, slope(v.x, vx.x, vy.x) * positionError, eps),
            uncertain(v.y, slope(v.y, vx.y, vy.y) * positionError, eps),
            uncertain(v.z, slope(v.z, vx.z, vy.z) * positionError, eps)};
}

// Texels per pixel, GL 2.1 section 3.8.8's rho from the texcoord derivatives.
double texelsPerPixel(const Texture& t, const FragmentInputs& f, const FragmentInputs& fx,
                      const FragmentInputs& fy) {
    double w = t.image.width, h = t.image.height;
    return std::max(
        {std::abs(fx.texcoord.x - f.texcoord.x) * w, std::abs(fy.texcoord.x - f.texcoord.x) * w,
         std::abs(fx.texcoord.y - f.texcoord.y) * h, std::abs(fy.texcoord.y - f.texcoord.y) * h});
}

// How far an implementation's texture coordinate may lie from the nominal: the vertices'
// snapping moves it along its screen gradient, and interpolating it rounds.
double texcoordError(double v, double vx, double vy, double positionError, double eps) {
    return slope(v, vx, vy) * positionError + kInterpolationOps * eps * (std::abs(v) + 1.0);
}

// The band of a texture's sample at the fragment; `trace` records its inputs.
TexelBand textureBand(const Texture& t, const FragmentInputs& f, const FragmentInputs& fx,
                      const FragmentInputs& fy, double positionError, const PrecisionProfile& p,
                      std::optional<TextureTrace>* trace = nullptr) {
    const double eps = p.relativeError;
    const double sError =
        texcoordError(f.texcoord.x, fx.texcoord.x, fy.texcoord.x, positionError, eps);
    const double tError =
        texcoordError(f.texcoord.y, fx.texcoord.y, fy.texcoord.y, positionError, eps);
    const double rho = texelsPerPixel(t, f, fx, fy);
    TexelBand band = sampleTextureBand(t, f.texcoord.x, f.texcoord.y, sError, tError, rho,
                                       FilterPrecision{p.subtexelBits, p.filteredValueBits});
    if (trace) {
        TextureTrace& tr = trace->has_value() ? **trace : trace->emplace();
        tr.sError = sError;
        tr.tError = tError;
        tr.band = band;
    }
    return band;
}

// The nominal sample at the fragment; `trace` records its texels and weights. Its scale
// factor only where it decides the filter or the trace shows it (0, magnified, elsewhere).
Rgba textureSample(const Texture& t, const FragmentInputs& f, const FragmentInputs& fx,
                   const FragmentInputs& fy, std::optional<TextureTrace>* trace = nullptr) {
    const double rho = filterDependsOnScale(t) || trace ? texelsPerPixel(t, f, fx, fy) : 0.0;
    Rgba value = sampleTexture(t, f.texcoord.x, f.texcoord.y, rho);
    if (trace) {
        TextureTrace& tr = trace->has_value() ? **trace : trace->emplace();
        tr.s = f.texcoord.x;
        tr.t = f.texcoord.y;
        tr.rho = rho;
        tr.taps = textureTaps(t, f.texcoord.x, f.texcoord.y, rho);
        tr.value = value;
    }
    return value;
}

const Texture* textureOf(const Object& o) {
    return o.texture && !o.texture->image.texels.empty() ? &*o.texture : nullptr;
}

// The shading normal from a normal map (lecture section 8): the texel's RGB as a
// tangent-space normal (2 c - 1), in the frame of the interpolated normal N and the
// triangle's tangent T made orthogonal to it (Gram-Schmidt), B' = N x T' with the
// handedness of (T, B). Without a frame (degenerate texture coordinates) N stays.
template <class T>
Vec3<T> mappedNormal(const Vec3<T>& n, const Vec3d& tangent, const Vec3d& bitangent,
                     const Vec3<T>& texelNormal) {
    Vec3d tb = cross(tangent, bitangent);
    if (length(tangent) == 0.0 || length(tb) == 0.0) return n;
    Vec3<T> t{T(tangent.x), T(tangent.y), T(tangent.z)};
    Vec3<T> tOrtho = unit(t - n * dot(n, t));
    // The sign of (T x B) . N: which way the texture's v runs around N.
    Vec3d nMid = {mid(n.x), mid(n.y), mid(n.z)};
    T handedness = T(dot(tb, nMid) < 0.0 ? -1.0 : 1.0);
    Vec3<T> bOrtho = cross(n, tOrtho) * handedness;
    return unit(tOrtho * texelNormal.x + bOrtho * texelNormal.y + n * texelNormal.z);
}

const Texture* normalMapOf(const Object& o) {
    return o.normalMap && !o.normalMap->image.texels.empty() ? &*o.normalMap : nullptr;
}

// --- What differs between the nominal value (double) and the band (Interval): how each
// input is known. The stage itself (FragmentStage::evaluate) is written once for both.

// Where the fragment is and how far an implementation's inputs may be from it.
struct Neighbourhood {
    const FragmentInputs &f, &fx, &fy;  // at the center, one pixel right, one pixel up
    double positionError;               // pixels a vertex may move
    const PrecisionProfile& precision;
};

// The rounding allowance the lighting equation takes: none for the nominal value.
template <class T>
double epsilon(const PrecisionProfile& p);
template <>
double epsilon<double>(const PrecisionProfile&) {
    return 0.0;
}
template <>
double epsilon<Interval>(const PrecisionProfile& p) {
    return p.relativeError;
}

// Channel k of the interpolated vertex color. Its band is the vertex bands, interpolated,
// widened by the value's screen gradient times the snapping distance.
template <class T>
T shadeInput(const Neighbourhood& n, int k);
template <>
double shadeInput<double>(const Neighbourhood& n, int k) {
    return n.f.shade[k].value;
}
template <>
Interval shadeInput<Interval>(const Neighbourhood& n, int k) {
    const double s =
        slope(n.f.shade[k].value, n.fx.shade[k].value, n.fy.shade[k].value) * n.positionError;
    return {std::clamp(n.f.shade[k].band.lo - s, 0.0, 1.0),
            std::clamp(n.f.shade[k].band.hi + s, 0.0, 1.0), 0.0};
}

// An interpolated eye-space vector: for the band it moves with the snapped vertices, and is
// rounded like an input.
template <class T>
Vec3<T> eyeInput(const Neighbourhood& n, Vec3d FragmentInputs::*v);
template <>
Vec3d eyeInput<double>(const Neighbourhood& n, Vec3d FragmentInputs::*v) {
    return n.f.*v;
}
template <>
Vec3<Interval> eyeInput<Interval>(const Neighbourhood& n, Vec3d FragmentInputs::*v) {
    return uncertain(n.f.*v, n.fx.*v, n.fy.*v, n.positionError, n.precision.relativeError);
}

// A texture's sample at the fragment: nominal, or the band (then `ambiguous` learns whether
// other texels may be taken); `trace` records it.
template <class T>
Color<T> sample(const Texture& t, const Neighbourhood& n, std::optional<TextureTrace>* trace,
                bool& ambiguous);
template <>
Rgba sample<double>(const Texture& t, const Neighbourhood& n, std::optional<TextureTrace>* trace,
                    bool&) {
    return textureSample(t, n.f, n.fx, n.fy, trace);
}
template <>
Color<Interval> sample<Interval>(const Texture& t, const Neighbourhood& n,
                                 std::optional<TextureTrace>* trace, bool& ambiguous) {
    TexelBand b = textureBand(t, n.f, n.fx, n.fy, n.positionError, n.precision, trace);
    ambiguous = ambiguous || b.ambiguous;
    Color<Interval> c;
    for (int ch = 0; ch < 4; ++ch) c[ch] = {b.lo[ch], b.hi[ch], n.precision.relativeError};
    return c;
}

// A normal map's texel component c in [0, 1] as a tangent-space coordinate, 2 c - 1.
double signedComponent(double c) {
    return 2 * c - 1;
}
Interval signedComponent(const Interval& c) {
    return {signedComponent(c.lo), signedComponent(c.hi), c.eps};
}

// f(a, b) for a function of two colors that rises with every channel of each (the texture
// environment, the color sum: all values are >= 0): on bands, its value at the lower ends
// and at the upper ends.
template <class F>
Rgba rising(F f, const Rgba& a, const Rgba& b) {
    return f(a, b);
}
template <class F>
Color<Interval> rising(F f, const Color<Interval>& a, const Color<Interval>& b) {
    Rgba aLo, aHi, bLo, bHi;
    for (int ch = 0; ch < 4; ++ch)
        aLo[ch] = a[ch].lo, aHi[ch] = a[ch].hi, bLo[ch] = b[ch].lo, bHi[ch] = b[ch].hi;
    const Rgba lo = f(aLo, bLo), hi = f(aHi, bHi);
    Color<Interval> r;
    for (int ch = 0; ch < 4; ++ch) r[ch] = {lo[ch], hi[ch], 0.0};
    return r;
}

template <class T>
FragmentStages<T>& stagesOf(FragmentTrace& t);
template <>
FragmentStages<double>& stagesOf<double>(FragmentTrace& t) {
    return t.nominal;
}
template <>
FragmentStages<Interval>& stagesOf<Interval>(FragmentTrace& t) {
    return t.band;
}

}  // namespace

Rgba colorSum(const Rgba& primary, const Rgba& secondary) {
    Rgba r;
    for (int ch = 0; ch < 3; ++ch) r[ch] = std::clamp(primary[ch] + secondary[ch], 0.0, 1.0);
    r[3] = primary[3];
    return r;
}

FragmentStage::FragmentStage(const Case& c, const std::vector<EyeSpaceLight>& lights,
                             const PrecisionProfile& precision)
    : c_(c), lights_(lights), precision_(precision), options_(LightingOptions::of(c.render)) {}

template <class T>
Color<T> FragmentStage::evaluate(const Object& o, bool front, const FragmentInputs& f,
                                 const FragmentInputs& fx, const FragmentInputs& fy,
                                 double positionError, FragmentTrace* trace,
                                 bool& textureAmbiguous) const {
    const Neighbourhood at{f, fx, fy, positionError, precision_};
    FragmentStages<T>* stages = trace ? &stagesOf<T>(*trace) : nullptr;
    Color<T> primary, secondary;
    if (c_.render.lighting && c_.render.shadeModel == ShadeModel::phong) {
        // Phong shading: the interpolated normal, renormalized, lit at the pixel; for the
        // band, position and normal move with the snapped vertices and the whole interval
        // is lit.
        const Material& m = front || !o.backMaterial ? o.material : *o.backMaterial;
        const Vec3<T> p = eyeInput<T>(at, &FragmentInputs::pEye);
        Vec3<T> n = unit(eyeInput<T>(at, &FragmentInputs::nEye)) * T(front ? 1.0 : -1.0);
        if (const Texture* map = normalMapOf(o)) {
            Color<T> c = sample<T>(*map, at, trace ? &trace->normalMap : nullptr, textureAmbiguous);
            n = mappedNormal(
                n, f.tangent, f.bitangent,
                Vec3<T>{signedComponent(c[0]), signedComponent(c[1]), signedComponent(c[2])});
        }
        VertexColor<T> lit = lightVertex<T>(m, c_.lightModel, lights_, p, n, epsilon<T>(precision_),
                                            options_, stages ? &stages->lighting : nullptr);
        primary = {lit.primary.x, lit.primary.y, lit.primary.z, lit.alpha};
        secondary = {lit.secondary.x, lit.secondary.y, lit.secondary.z, T(1.0)};
        if (trace) trace->phong = true, stages->position = p, stages->normal = n;
    } else {
        // Gouraud or flat: the interpolated vertex color.
        primary = {shadeInput<T>(at, 0), shadeInput<T>(at, 1), shadeInput<T>(at, 2),
                   shadeInput<T>(at, 3)};
        secondary = {shadeInput<T>(at, 4), shadeInput<T>(at, 5), shadeInput<T>(at, 6), T(1.0)};
    }
    if (stages) stages->primary = primary, stages->secondary = secondary;
    if (const Texture* t = textureOf(o)) {
        Color<T> texel = sample<T>(*t, at, trace ? &trace->texture : nullptr, textureAmbiguous);
        primary = rising(
            [t](const Rgba& cf, const Rgba& ct) {
                return textureEnvironment(t->envMode, t->format, cf, ct);
            },
            primary, texel);
    }
    Color<T> sum = rising(colorSum, primary, secondary);
    if (stages) stages->textured = primary, stages->sum = sum;
    return sum;
}

Rgba FragmentStage::nominal(const Object& o, bool front, const FragmentInputs& f,
                            const FragmentInputs& fx, const FragmentInputs& fy,
                            FragmentTrace* trace) const {
    bool ambiguous = false;
    return evaluate<double>(o, front, f, fx, fy, 0.0, trace, ambiguous);
}

Rgba FragmentStage::vertexColorNominal(const Object& o, const Rgba& primary, const Rgba& secondary,
                                       const Vec2d& texcoord) const {
    Rgba textured = primary;
    if (const Texture* t = textureOf(o))
        textured = textureEnvironment(t->envMode, t->format, primary,
                                      sampleTexture(*t, texcoord.x, texcoord.y, 0.0));
    return colorSum(textured, secondary);
}

FragmentBand FragmentStage::band(const Object& o, bool front, const FragmentInputs& f,
                                 const FragmentInputs& fx, const FragmentInputs& fy,
                                 double positionError, FragmentTrace* trace) const {
    FragmentBand out;
    Color<Interval> sum =
        evaluate<Interval>(o, front, f, fx, fy, positionError, trace, out.textureAmbiguous);
    for (int ch = 0; ch < 4; ++ch) out.lo[ch] = sum[ch].lo, out.hi[ch] = sum[ch].hi;
    return out;
}

}  // namespace shadecheck
