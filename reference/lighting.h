// The OpenGL lighting equation, GL 2.1 section 2.14.1 (lecture sections 3 and 5), written
// once and templated on the scalar: double gives the nominal color, Interval its band.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "case.h"
#include "interval.h"

namespace shadecheck {

// A light as the lighting equation sees it: its parameters, with the position and spot
// direction already in eye coordinates (camera.h's eyeLight).
struct EyeSpaceLight {
    Light light;
    Vec4d position;
    Vec3d spotDirection;
};

// Which form of each term: OpenGL's by default, or the lecture's variants (case.h).
struct LightingOptions {
    SpecularModel specular = SpecularModel::blinnPhong;
    DiffuseFalloff diffuse = DiffuseFalloff::attenuation;
    SpotFactor spot = SpotFactor::exponent;

    static LightingOptions of(const RenderState& r) {
        return {r.specularModel, r.diffuseFalloff, r.spotFactor};
    }
};

template <class T>
struct VertexColor {
    Vec3<T> primary;    // c_pri, clamped to [0, 1]
    T alpha{};          // the diffuse material's alpha
    Vec3<T> secondary;  // c_sec (separate specular color), clamped to [0, 1]
};

// The unit vector in v's direction. A zero vector has no direction: GL leaves the result
// unspecified (a division by zero, section 2.1.1). The nominal value takes the zero vector,
// so that every dot product with it is 0; the band takes every value.
inline Vec3d unit(const Vec3d& v) {
    return normalize(v);
}
inline Vec3<Interval> unit(const Vec3<Interval>& v) {
    Interval len = sqrt(dot(v, v));
    // A length that may be 0: the division is unspecified, and so is everything computed
    // from it (an implementation may produce NaN, which contaminates the sum).
    if (len.lo <= 1e-12) return {Interval::anything(), Interval::anything(), Interval::anything()};
    return {v.x / len, v.y / len, v.z / len};
}

template <class T>
Vec3<T> liftRgb(const Vec4d& c, double eps) {
    return {lift<T>(c.x, eps), lift<T>(c.y, eps), lift<T>(c.z, eps)};
}

// The light's contribution before the sum: its terms, attenuation and spot factor.
template <class T>
struct LightTerms {
    Vec3<T> ambientDiffuse;  // a_cm * a_cli + (n . VP) d_cm * d_cli
    Vec3<T> specular;        // f (n . h)^s_rm s_cm * s_cli
    T scale;                 // att_i * spot_i
    // The parts of the sum, for a trace (explain): each term on its own.
    Vec3<T> ambient;     // a_cm * a_cli
    Vec3<T> diffuse;     // (n . VP) d_cm * d_cli
    T nDotL{};           // n . VP_pli, before the clamp at 0
    T specularCosine{};  // n . h (or r . e), clamped at 0
    T attenuation{};     // att_i
    T spot{};            // spot_i
};

template <class T>
LightTerms<T> lightTerms(const EyeSpaceLight& el, const Material& m, const LightModel& model,
                         const Vec3<T>& v, const Vec3<T>& n, double eps,
                         const LightingOptions& options) {
    const Light& l = el.light;
    auto L = [&](double x) { return lift<T>(x, eps); };

    // VP_pli: the unit vector from the vertex to the light, and the attenuation (2.4).
    Vec3<T> toLight;
    T att = L(1.0);
    T inverseDistance = L(1.0);  // the lecture's 1/d (section 1); 1 for a directional light
    if (el.position.w != 0.0) {
        Vec3<T> p{L(el.position.x / el.position.w), L(el.position.y / el.position.w),
                  L(el.position.z / el.position.w)};
        Vec3<T> d = p - v;
        T dist = sqrt(dot(d, d));
        toLight = unit(d);
        att = T(1.0) / (L(l.constantAttenuation) + L(l.linearAttenuation) * dist +
                        L(l.quadraticAttenuation) * dist * dist);
        if (options.diffuse == DiffuseFalloff::inverseDistance) inverseDistance = T(1.0) / dist;
    } else {
        toLight = unit(Vec3<T>{L(el.position.x), L(el.position.y), L(el.position.z)});
    }

    // The spot factor (2.5): (P_pli V . s_dli)^s_rli inside the cone, 0 outside.
    T spot = L(1.0);
    if (l.spotCutoff != 180.0) {
        Vec3<T> sd =
            unit(Vec3<T>{L(el.spotDirection.x), L(el.spotDirection.y), L(el.spotDirection.z)});
        T cosine = max(dot(-toLight, sd), 0.0);
        double cosCutoff = std::cos(l.spotCutoff * std::numbers::pi / 180.0);
        // The lecture writes the factor without the exponent (section 5).
        T inside = options.spot == SpotFactor::lecture ? cosine : pow(cosine, l.spotExponent);
        spot = selectIfGreaterEqual(cosine, cosCutoff, inside, T(0.0));
    }

    // Diffuse: n . VP, clamped at 0 (with the lecture's variant, over d).
    T nDotL = dot(n, toLight);
    T diffuse = max(nDotL, 0.0) * inverseDistance;

    // Specular: the half vector (2.3) with the local or the infinite viewer, and f_i (2.2);
    // or the classic Phong term (r . e)^s with r = 2 (n . l) n - l, the reflected light.
    Vec3<T> toEye = model.localViewer ? unit(-v) : Vec3<T>{L(0.0), L(0.0), L(1.0)};
    T specularCosine = options.specular == SpecularModel::phong
                           ? max(dot(n * (T(2.0) * nDotL) - toLight, toEye), 0.0)
                           : max(dot(n, unit(toLight + toEye)), 0.0);
    // A black specular color (the material's or the light's, in each channel) adds nothing:
    // no power is taken.
    const bool specularBlack = m.specular.x * l.specular.x == 0.0 &&
                               m.specular.y * l.specular.y == 0.0 &&
                               m.specular.z * l.specular.z == 0.0;
    T specular = specularBlack
                     ? T(0.0)
                     : selectIfGreater(nDotL, 0.0, pow(specularCosine, m.shininess), T(0.0));

    Vec3<T> ambient = liftRgb<T>(m.ambient, eps) * liftRgb<T>(l.ambient, eps);
    Vec3<T> diffuseTerm = liftRgb<T>(m.diffuse, eps) * liftRgb<T>(l.diffuse, eps) * diffuse;
    Vec3<T> spec = liftRgb<T>(m.specular, eps) * liftRgb<T>(l.specular, eps) * specular;
    return {ambient + diffuseTerm, spec, att * spot, ambient, diffuseTerm, nDotL,
            specularCosine,        att,  spot};
}

// What lightVertex summed, term by term (a trace for `shadecheck explain`).
template <class T>
struct LightingTrace {
    Vec3<T> emission;       // e_cm
    Vec3<T> globalAmbient;  // a_cm * a_cs
    std::vector<LightTerms<T>> lights;
};

// c_pri and c_sec of one vertex at eye-space position v with unit normal n.
template <class T>
VertexColor<T> lightVertex(const Material& m, const LightModel& model,
                           const std::vector<EyeSpaceLight>& lights, const Vec3<T>& v,
                           const Vec3<T>& n, double eps, const LightingOptions& options = {},
                           LightingTrace<T>* trace = nullptr) {
    // e_cm + a_cm * a_cs
    Vec3<T> emission = liftRgb<T>(m.emission, eps);
    Vec3<T> globalAmbient = liftRgb<T>(m.ambient, eps) * liftRgb<T>(model.ambient, eps);
    Vec3<T> primary = emission + globalAmbient;
    if (trace) *trace = {emission, globalAmbient, {}};
    Vec3<T> secondary{T(0.0), T(0.0), T(0.0)};
    bool separate = model.colorControl == ColorControl::separateSpecular;
    for (const EyeSpaceLight& el : lights) {
        LightTerms<T> t = lightTerms(el, m, model, v, n, eps, options);
        if (trace) trace->lights.push_back(t);
        primary += t.ambientDiffuse * t.scale;
        (separate ? secondary : primary) += t.specular * t.scale;
    }
    // Clamp each channel to [0, 1] (section 2.14 before rasterization).
    auto c = [](const Vec3<T>& x) {
        return Vec3<T>{clamp(x.x, 0.0, 1.0), clamp(x.y, 0.0, 1.0), clamp(x.z, 0.0, 1.0)};
    };
    return {c(primary), clamp(lift<T>(m.diffuse.w, eps), 0.0, 1.0), c(secondary)};
}

}  // namespace shadecheck
