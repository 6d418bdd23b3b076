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

// The nominal sample at the fragment; `trace` records its texels and weights.
Rgba textureSample(const Texture& t, const FragmentInputs& f, const FragmentInputs& fx,
                   const FragmentInputs& fy, std::optional<TextureTrace>* trace = nullptr) {
    const double rho = texelsPerPixel(t, f, fx, fy);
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

// The color sum (GL 2.1 section 3.9): primary plus secondary, clamped; alpha is primary's.
Rgba colorSum(const Rgba& primary, const Rgba& secondary) {
    Rgba r;
    for (int ch = 0; ch < 3; ++ch) r[ch] = std::clamp(primary[ch] + secondary[ch], 0.0, 1.0);
    r[3] = primary[3];
    return r;
}

Rgba channels(const ShadeChannels& s, int first, double alpha) {
    return {s[first], s[first + 1], s[first + 2], first == 0 ? s[3] : alpha};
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

}  // namespace

FragmentStage::FragmentStage(const Case& c, const std::vector<EyeSpaceLight>& lights,
                             const PrecisionProfile& precision)
    : c_(c), lights_(lights), precision_(precision), options_(LightingOptions::of(c.render)) {}

Rgba FragmentStage::nominal(const Object& o, bool front, const FragmentInputs& f,
                            const FragmentInputs& fx, const FragmentInputs& fy,
                            FragmentTrace* trace) const {
    Rgba primary = channels(f.shade.nominal, 0, 1.0);
    Rgba secondary = channels(f.shade.nominal, 4, 1.0);
    if (c_.render.lighting && c_.render.shadeModel == ShadeModel::phong) {
        // Phong shading: the interpolated normal, renormalized, lit at the pixel.
        const Material& m = front || !o.backMaterial ? o.material : *o.backMaterial;
        Vec3d n = unit(f.nEye) * (front ? 1.0 : -1.0);
        if (const Texture* map = normalMapOf(o)) {
            Rgba c = textureSample(*map, f, fx, fy, trace ? &trace->normalMap : nullptr);
            n = mappedNormal(n, f.tangent, f.bitangent,
                             Vec3d{2 * c[0] - 1, 2 * c[1] - 1, 2 * c[2] - 1});
        }
        VertexColor<double> lit = lightVertex<double>(m, c_.lightModel, lights_, f.pEye, n, 0.0,
                                                      options_, trace ? &trace->lighting : nullptr);
        primary = {lit.primary.x, lit.primary.y, lit.primary.z, lit.alpha};
        secondary = {lit.secondary.x, lit.secondary.y, lit.secondary.z, 1.0};
        if (trace) trace->phong = true, trace->normal = n;
    }
    if (trace) trace->primary = primary, trace->secondary = secondary;
    if (const Texture* t = textureOf(o)) {
        Rgba texel = textureSample(*t, f, fx, fy, trace ? &trace->texture : nullptr);
        primary = textureEnvironment(t->envMode, t->format, primary, texel);
    }
    Rgba sum = colorSum(primary, secondary);
    if (trace) trace->textured = primary, trace->sum = sum;
    return sum;
}

FragmentBand FragmentStage::band(const Object& o, bool front, const FragmentInputs& f,
                                 const FragmentInputs& fx, const FragmentInputs& fy,
                                 double positionError, FragmentTrace* trace) const {
    const double eps = precision_.relativeError;
    Rgba priLo, priHi, secLo, secHi;
    bool textureAmbiguous = false;
    if (c_.render.lighting && c_.render.shadeModel == ShadeModel::phong) {
        // The interpolated position and normal move with the snapped vertices; light the
        // whole interval.
        const Material& m = front || !o.backMaterial ? o.material : *o.backMaterial;
        Vec3<Interval> p = uncertain(f.pEye, fx.pEye, fy.pEye, positionError, eps);
        Vec3<Interval> n = unit(uncertain(f.nEye, fx.nEye, fy.nEye, positionError, eps)) *
                           Interval(front ? 1.0 : -1.0);
        if (const Texture* map = normalMapOf(o)) {
            TexelBand c = textureBand(*map, f, fx, fy, positionError, precision_,
                                      trace ? &trace->normalMap : nullptr);
            auto component = [&](int k) { return Interval(2 * c.lo[k] - 1, 2 * c.hi[k] - 1, eps); };
            n = mappedNormal(n, f.tangent, f.bitangent,
                             Vec3<Interval>{component(0), component(1), component(2)});
            textureAmbiguous = c.ambiguous;
        }
        VertexColor<Interval> lit = lightVertex<Interval>(
            m, c_.lightModel, lights_, p, n, eps, options_, trace ? &trace->lightingBand : nullptr);
        if (trace) trace->positionBand = p, trace->normalBand = n;
        const Interval pri[4] = {lit.primary.x, lit.primary.y, lit.primary.z, lit.alpha};
        const Interval sec[3] = {lit.secondary.x, lit.secondary.y, lit.secondary.z};
        for (int ch = 0; ch < 4; ++ch) priLo[ch] = pri[ch].lo, priHi[ch] = pri[ch].hi;
        for (int ch = 0; ch < 3; ++ch) secLo[ch] = sec[ch].lo, secHi[ch] = sec[ch].hi;
    } else {
        // Gouraud: the vertex bands, interpolated, widened by the screen gradient.
        for (int k = 0; k < kShadeChannels; ++k) {
            double s =
                slope(f.shade.nominal[k], fx.shade.nominal[k], fy.shade.nominal[k]) * positionError;
            double lo = std::clamp(f.shade.lo[k] - s, 0.0, 1.0),
                   hi = std::clamp(f.shade.hi[k] + s, 0.0, 1.0);
            if (k < 4)
                priLo[k] = lo, priHi[k] = hi;
            else
                secLo[k - 4] = lo, secHi[k - 4] = hi;
        }
    }
    secLo[3] = secHi[3] = 1.0;
    if (trace) {
        trace->primaryLo = priLo, trace->primaryHi = priHi;
        trace->secondaryLo = secLo, trace->secondaryHi = secHi;
    }
    FragmentBand out;
    out.textureAmbiguous = textureAmbiguous;
    if (const Texture* t = textureOf(o)) {
        TexelBand texel = textureBand(*t, f, fx, fy, positionError, precision_,
                                      trace ? &trace->texture : nullptr);
        out.textureAmbiguous = out.textureAmbiguous || texel.ambiguous;
        // All values are >= 0, so the environment is monotone in each input.
        priLo = textureEnvironment(t->envMode, t->format, priLo, texel.lo);
        priHi = textureEnvironment(t->envMode, t->format, priHi, texel.hi);
    }
    out.lo = colorSum(priLo, secLo);
    out.hi = colorSum(priHi, secHi);
    if (trace) {
        trace->texturedLo = priLo, trace->texturedHi = priHi;
        trace->sumLo = out.lo, trace->sumHi = out.hi;
    }
    return out;
}

}  // namespace shadecheck
