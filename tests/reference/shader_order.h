// The lighting equation (GL 2.1 section 2.14.1) and the texture filter (sections 3.8.7 to
// 3.8.9) written again, independently of reference/lighting.h and reference/texture.h, in the
// order a shader computes them (backends/shaders/scene.glsl; a bilinear filter by hand), on
// GLM vectors of any floating-point scalar: float is what a GPU computes, long double the
// high-precision truth the reference's double nominal is held to.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "case.h"
#include "lighting.h"

namespace shadecheck::shader_order {

template <class S>
using V3 = glm::vec<3, S, glm::defaultp>;
template <class S>
using V4 = glm::vec<4, S, glm::defaultp>;

// What the lighting equation reads: the reference's own types, every value a float.
struct LightingInput {
    Material material;
    LightModel model;
    std::vector<EyeSpaceLight> lights;
    LightingOptions options;
    Vec3d v;  // eye-space position
    Vec3d n;  // eye-space normal
};

template <class S>
struct LitColor {
    V3<S> primary;
    S alpha;
    V3<S> secondary;
};

template <class S>
V3<S> vec3Of(const Vec3d& a) {
    return {static_cast<S>(a.x), static_cast<S>(a.y), static_cast<S>(a.z)};
}
template <class S>
V3<S> rgbOf(const Vec4d& c) {
    return {static_cast<S>(c.x), static_cast<S>(c.y), static_cast<S>(c.z)};
}

// A zero vector has no direction: zero, as the reference's nominal value.
template <class S>
V3<S> unitOrZero(const V3<S>& v) {
    S len = glm::length(v);
    return len > S(0) ? v / len : V3<S>(S(0));
}

// x^s with GL's 0^0 = 1, as GLSL defines pow: exp2(s log2 x).
template <class S>
S powGL(S x, S s) {
    if (s == S(0)) return S(1);
    if (x <= S(0)) return S(0);
    return std::exp2(s * std::log2(x));
}

template <class S>
LitColor<S> lightVertex(const LightingInput& in) {
    const Material& m = in.material;
    const V3<S> v = vec3Of<S>(in.v), n = vec3Of<S>(in.n);
    V3<S> primary = rgbOf<S>(m.emission) + rgbOf<S>(m.ambient) * rgbOf<S>(in.model.ambient);
    V3<S> secondary(S(0));
    for (const EyeSpaceLight& el : in.lights) {
        const Light& l = el.light;
        const V4<S> position{S(el.position.x), S(el.position.y), S(el.position.z),
                             S(el.position.w)};
        V3<S> toLight;
        S att = S(1), inverseDistance = S(1);
        if (position.w != S(0)) {
            V3<S> d = V3<S>(position) / position.w - v;
            S dist = glm::length(d);
            toLight = unitOrZero(d);
            att = S(1) / (S(l.constantAttenuation) + S(l.linearAttenuation) * dist +
                          S(l.quadraticAttenuation) * dist * dist);
            if (in.options.diffuse == DiffuseFalloff::inverseDistance)
                inverseDistance = S(1) / dist;
        } else {
            toLight = unitOrZero(V3<S>(position));
        }
        // The spot factor compares the dot product itself with cos(cutoff) (equation 2.5),
        // before any clamp: cos(90 degrees) in float is -4.4e-8, and a clamped 0 would pass.
        S spot = S(1);
        if (l.spotCutoff != 180.0) {
            S cosCutoff = std::cos(glm::radians(S(l.spotCutoff)));
            S cosine = glm::dot(-toLight, unitOrZero(vec3Of<S>(el.spotDirection)));
            S clamped = glm::max(cosine, S(0));
            S inside = in.options.spot == SpotFactor::lecture ? clamped
                                                              : powGL(clamped, S(l.spotExponent));
            spot = cosine >= cosCutoff ? inside : S(0);
        }
        S nDotL = glm::dot(n, toLight);
        S diffuse = glm::max(nDotL, S(0)) * inverseDistance;
        V3<S> toEye = in.model.localViewer ? unitOrZero(-v) : V3<S>(S(0), S(0), S(1));
        S specularCosine = in.options.specular == SpecularModel::phong
                               ? glm::max(glm::dot(n * (S(2) * nDotL) - toLight, toEye), S(0))
                               : glm::max(glm::dot(n, unitOrZero(toLight + toEye)), S(0));
        S specular = nDotL > S(0) ? powGL(specularCosine, S(m.shininess)) : S(0);
        S scale = att * spot;
        primary += (rgbOf<S>(m.ambient) * rgbOf<S>(l.ambient) +
                    rgbOf<S>(m.diffuse) * rgbOf<S>(l.diffuse) * diffuse) *
                   scale;
        V3<S> s = rgbOf<S>(m.specular) * rgbOf<S>(l.specular) * specular * scale;
        if (in.model.colorControl == ColorControl::separateSpecular)
            secondary += s;
        else
            primary += s;
    }
    return {glm::clamp(primary, S(0), S(1)), glm::clamp(S(m.diffuse.w), S(0), S(1)),
            glm::clamp(secondary, S(0), S(1))};
}

// --- The texture filter.

// An integer texel coordinate wrapped into [0, size - 1] (Vulkan's "Wrapping Operation").
inline std::int64_t wrap(TextureWrap mode, std::int64_t i, std::int64_t size) {
    switch (mode) {
        case TextureWrap::repeat:
            return ((i % size) + size) % size;
        case TextureWrap::mirroredRepeat: {
            std::int64_t m = ((i % (2 * size)) + 2 * size) % (2 * size);
            return m < size ? m : 2 * size - 1 - m;
        }
        case TextureWrap::clampToEdge:
            break;
    }
    return i < 0 ? 0 : i >= size ? size - 1 : i;
}

// The texel as texelFetch returns it: each byte c as c / 255, alpha 1 for RGB.
template <class S>
V4<S> fetch(const Texture& tex, std::int64_t i, std::int64_t j) {
    const TexelImage& image = tex.image;
    i = wrap(tex.wrapS, i, image.width);
    j = wrap(tex.wrapT, j, image.height);
    const std::size_t at = static_cast<std::size_t>((j * image.width + i) * image.channels());
    V4<S> c(S(0), S(0), S(0), S(1));
    for (int ch = 0; ch < image.channels(); ++ch)
        c[ch] = S(image.texels[at + static_cast<std::size_t>(ch)]) / S(255);
    return c;
}

// The filtered texel at (s, t) with scale factor rho (minified when rho > 1).
template <class S>
V4<S> sample(const Texture& tex, S s, S t, S rho) {
    const S w = S(tex.image.width), h = S(tex.image.height);
    if ((rho > S(1) ? tex.minFilter : tex.magFilter) == TextureFilter::nearest)
        return fetch<S>(tex, static_cast<std::int64_t>(std::floor(s * w)),
                        static_cast<std::int64_t>(std::floor(t * h)));
    const V3<S> x{s * w - S(0.5), t * h - S(0.5), S(0)};
    const S i0 = std::floor(x.x), j0 = std::floor(x.y);
    const S alpha = x.x - i0, beta = x.y - j0;
    const auto i = static_cast<std::int64_t>(i0), j = static_cast<std::int64_t>(j0);
    return glm::mix(glm::mix(fetch<S>(tex, i, j), fetch<S>(tex, i + 1, j), alpha),
                    glm::mix(fetch<S>(tex, i, j + 1), fetch<S>(tex, i + 1, j + 1), alpha), beta);
}

}  // namespace shadecheck::shader_order
