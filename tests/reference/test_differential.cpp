// The differential test of DESIGN.md and issue 11, deliverable 9: seeded random inputs over
// every parameter, evaluated (1) in float32 in the order a shader computes them, which must lie
// inside the reference's Interval band, and (2) in long double, which the reference's double
// nominal must match to 1e-12 relative. Both evaluations are tests/reference/shader_order.h,
// written independently of reference/lighting.h and reference/texture.h.
//
// The split of the 10^6 inputs: 500,000 lighting inputs (one to three lights, every one of
// their parameters) and 500,000 texture samples (every size up to 64, both formats, filters,
// wrap modes, texcoords up to 10^4; 62,500 textures, each sampled at 8 points). Besides, the
// vertex transform in float32 (GLM's mat4, as the shaders' uniforms) against the eye-space band.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>

#include "camera.h"
#include "lighting.h"
#include "shader_order.h"
#include "texture.h"
#include "vertex_stage.h"

namespace shadecheck {
namespace {

using shader_order::LightingInput;

constexpr int kLightingInputs = 500'000;
constexpr int kTextureSamples = 500'000;
constexpr int kSamplesPerTexture = 8;  // each random texture sampled at 8 random points
// GL 2.1 section 2.1.1: "about 1 part in 10^5" per operation, PrecisionProfile's default.
constexpr double kRelativeError = 1e-5;
constexpr int kSubtexelBits = 8;
constexpr double kNominalTolerance = 1e-12;
// Below this a channel counts as 0: long double keeps (n . h)^128 of a small cosine as
// 1e-1300, which double cannot hold, and no 8-bit color tells the two apart.
constexpr double kNegligible = 1e-30;

// Floats, so that the float32 evaluation reads exactly the numbers the reference reads.
class Inputs {
  public:
    explicit Inputs(std::uint64_t seed) : rng_(seed) {}

    double uniform(double lo, double hi) {
        return static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(rng_));
    }
    bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    Vec4d color() { return {uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)}; }
    // A direction, exactly as floats (so only about unit length).
    Vec3d direction() {
        Vec3d d;
        do {
            d = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        } while (length(d) < 0.1 || length(d) > 1.0);
        return asFloats(normalize(d));
    }
    Vec3d asFloats(const Vec3d& v) {
        return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
    }
    // A shininess or an exponent in [0, 128], now and then exactly 0 or 128.
    double exponent() {
        double e = uniform(0, 128);
        return chance(0.05) ? 0.0 : chance(0.05) ? 128.0 : e;
    }

    LightingInput lighting() {
        LightingInput in;
        Material& m = in.material;
        m.emission = chance(0.5) ? Vec4d{0, 0, 0, 1} : color();
        m.ambient = color();
        m.diffuse = color();
        m.specular = color();
        m.shininess = exponent();
        in.model.ambient = color();
        in.model.localViewer = chance(0.5);
        in.model.colorControl =
            chance(0.5) ? ColorControl::separateSpecular : ColorControl::singleColor;
        in.options.specular = chance(0.25) ? SpecularModel::phong : SpecularModel::blinnPhong;
        in.options.diffuse =
            chance(0.25) ? DiffuseFalloff::inverseDistance : DiffuseFalloff::attenuation;
        in.options.spot = chance(0.25) ? SpotFactor::lecture : SpotFactor::exponent;
        in.v = {uniform(-4, 4), uniform(-4, 4), uniform(-12, -0.5)};
        in.n = direction();
        const int count = integer(1, 3);
        for (int i = 0; i < count; ++i) in.lights.push_back(light(in.v));
        // A grazing angle: the normal all but perpendicular to the first light.
        if (chance(0.25)) in.n = grazing(in.v, in.lights.front());
        return in;
    }

    EyeSpaceLight light(const Vec3d& v) {
        EyeSpaceLight el;
        Light& l = el.light;
        l.ambient = color();
        l.diffuse = color();
        l.specular = color();
        if (chance(0.3)) {
            Vec3d d = direction();
            el.position = {d.x, d.y, d.z, 0.0};
        } else {
            // A point light, at times close to the surface (10^-3 to 10^-1 away).
            double distance = chance(0.3) ? std::pow(10.0, uniform(-3, -1)) : uniform(0.5, 10);
            Vec3d p = asFloats(v + direction() * distance);
            double w = chance(0.2) ? uniform(0.5, 2) : 1.0;
            el.position = {static_cast<float>(p.x * w), static_cast<float>(p.y * w),
                           static_cast<float>(p.z * w), w};
        }
        if (chance(0.5)) {
            l.constantAttenuation = uniform(0.1, 2);
            l.linearAttenuation = chance(0.5) ? uniform(0, 1) : 0.0;
            l.quadraticAttenuation = chance(0.5) ? uniform(0, 1) : 0.0;
        }
        if (chance(0.5)) {
            l.spotCutoff = chance(0.1) ? 90.0 : uniform(0, 90);
            l.spotExponent = exponent();
            el.spotDirection = direction();
        }
        return el;
    }

    // A unit normal at an angle of 10^-4 to 10^-2 from perpendicular to the light.
    Vec3d grazing(const Vec3d& v, const EyeSpaceLight& el) {
        const Vec4d& p = el.position;
        Vec3d toLight = normalize(p.w != 0.0 ? Vec3d{p.x / p.w, p.y / p.w, p.z / p.w} - v
                                             : Vec3d{p.x, p.y, p.z});
        Vec3d perpendicular = normalize(cross(toLight, direction()));
        double tilt = std::pow(10.0, uniform(-4, -2)) * (chance(0.5) ? 1.0 : -1.0);
        return asFloats(normalize(perpendicular + toLight * tilt));
    }

    Texture texture() {
        Texture tex;
        TexelImage& image = tex.image;
        image.width = integer(1, 64);
        image.height = integer(1, 64);
        image.format = chance(0.5) ? TexelFormat::rgb : TexelFormat::rgba;
        image.texels.resize(
            static_cast<std::size_t>(image.width * image.height * image.channels()));
        // Now and then all one texel value, where the band is a single point.
        const bool constant = chance(0.1);
        const auto value = static_cast<std::uint8_t>(integer(0, 255));
        std::uint64_t bits = 0;
        for (std::size_t k = 0; k < image.texels.size(); ++k) {
            if (k % 8 == 0) bits = rng_();  // eight texel bytes from each draw
            image.texels[k] = constant ? value : static_cast<std::uint8_t>(bits >> (k % 8 * 8));
        }
        tex.width = image.width;
        tex.height = image.height;
        tex.format = image.format;
        auto filter = [&] { return chance(0.5) ? TextureFilter::linear : TextureFilter::nearest; };
        auto wrap = [&] {
            int w = integer(0, 2);
            return w == 0   ? TextureWrap::repeat
                   : w == 1 ? TextureWrap::clampToEdge
                            : TextureWrap::mirroredRepeat;
        };
        tex.minFilter = filter();
        tex.magFilter = filter();
        tex.wrapS = wrap();
        tex.wrapT = wrap();
        return tex;
    }
    // Half within a few periods of 0, half of magnitude 10^-2 to 10^4, either sign.
    double texcoord() {
        if (chance(0.5)) return uniform(-3, 3);
        return static_cast<float>(std::pow(10.0, uniform(-2, 4)) * (chance(0.5) ? 1.0 : -1.0));
    }

  private:
    std::mt19937_64 rng_;
};

std::string describe(const Vec4d& c) {
    char b[128];
    std::snprintf(b, sizeof b, "(%.9g, %.9g, %.9g, %.9g)", c.x, c.y, c.z, c.w);
    return b;
}
std::string describe(const Vec3d& c) {
    return describe(Vec4d{c.x, c.y, c.z, 0.0});
}

// Every value of a lighting input, so that a failure can be reproduced.
std::string describe(const LightingInput& in) {
    const Material& m = in.material;
    std::string s =
        "material emission " + describe(m.emission) + " ambient " + describe(m.ambient) +
        " diffuse " + describe(m.diffuse) + " specular " + describe(m.specular) + " shininess " +
        std::to_string(m.shininess) + "; model ambient " + describe(in.model.ambient) +
        " local viewer " + std::to_string(in.model.localViewer) + " separate specular " +
        std::to_string(in.model.colorControl == ColorControl::separateSpecular) +
        "; options phong " + std::to_string(in.options.specular == SpecularModel::phong) + " 1/d " +
        std::to_string(in.options.diffuse == DiffuseFalloff::inverseDistance) + " lecture spot " +
        std::to_string(in.options.spot == SpotFactor::lecture) + "; v " + describe(in.v) + " n " +
        describe(in.n);
    for (const EyeSpaceLight& el : in.lights) {
        const Light& l = el.light;
        char att[160];
        std::snprintf(att, sizeof att, " cutoff %.9g exponent %.9g attenuation %.9g %.9g %.9g",
                      l.spotCutoff, l.spotExponent, l.constantAttenuation, l.linearAttenuation,
                      l.quadraticAttenuation);
        s += "; light position " + describe(el.position) + " ambient " + describe(l.ambient) +
             " diffuse " + describe(l.diffuse) + " specular " + describe(l.specular) +
             " spot direction " + describe(el.spotDirection) + att;
    }
    return s;
}

// How far x lies outside [lo, hi]; 0 inside.
double beyond(double x, double lo, double hi) {
    return std::max({lo - x, x - hi, 0.0});
}

// |nominal - truth| relative to the truth; where both are negligible, 0.
double relative(double nominal, long double truth) {
    long double t = std::abs(truth);
    if (t < kNegligible && std::abs(nominal) < kNegligible) return 0.0;
    return static_cast<double>(std::abs(static_cast<long double>(nominal) - truth) / t);
}

// The largest figure seen, and the input it came from.
template <class Input>
struct Worst {
    double value = 0.0;
    int channel = -1;
    Input input;
    void add(double v, int ch, const Input& in) {
        if (v > value || channel < 0) value = v, channel = ch, input = in;
    }
};

// The channels of a lit vertex in one order: primary RGB, alpha, secondary RGB.
template <class C>
auto channelsOf(const C& c) {
    using S = std::remove_cvref_t<decltype(c.alpha)>;
    return std::array<S, 7>{c.primary.x,   c.primary.y,   c.primary.z,  c.alpha,
                            c.secondary.x, c.secondary.y, c.secondary.z};
}

VertexColor<Interval> lightingBand(const LightingInput& in, double eps) {
    auto lift = [eps](const Vec3d& a) {
        return Vec3<Interval>{Interval::rounded(a.x, eps), Interval::rounded(a.y, eps),
                              Interval::rounded(a.z, eps)};
    };
    return lightVertex<Interval>(in.material, in.model, in.lights, lift(in.v), lift(in.n), eps,
                                 in.options);
}

TEST(Differential, LightingInFloat32LiesInTheBandAndTheNominalMatchesLongDouble) {
    Inputs inputs(20261215);
    Worst<LightingInput> excess, error, unexplained;
    int illConditioned = 0;
    for (int i = 0; i < kLightingInputs; ++i) {
        const LightingInput in = inputs.lighting();
        const auto band = channelsOf(lightingBand(in, kRelativeError));
        const auto nominal = channelsOf(
            lightVertex<double>(in.material, in.model, in.lights, in.v, in.n, 0.0, in.options));
        const auto f = channelsOf(shader_order::lightVertex<float>(in));
        const auto x = channelsOf(shader_order::lightVertex<long double>(in));
        // What double arithmetic cannot avoid on this input: the same band at double's own
        // rounding (2^-52 per operation covers the nominal's rounding and the band's own).
        const auto doubleBand = channelsOf(lightingBand(in, 0x1p-52));
        for (int ch = 0; ch < 7; ++ch) {
            excess.add(beyond(f[ch], band[ch].lo, band[ch].hi), ch, in);
            const double e = relative(nominal[ch], x[ch]);
            error.add(e, ch, in);
            if (e <= kNominalTolerance) continue;
            ++illConditioned;
            const double difference =
                static_cast<double>(std::abs(static_cast<long double>(nominal[ch]) - x[ch]));
            unexplained.add(difference / doubleBand[ch].width(), ch, in);
        }
    }
    std::printf(
        "lighting, %d inputs: largest float32 excess beyond the band %.3g (%.3g LSB); largest "
        "relative error of the double nominal against long double %.3g; %d channels beyond "
        "%.0e, the largest at %.3g of double's own bound on its input (at most 1)\n",
        kLightingInputs, excess.value, 255.0 * excess.value, error.value, illConditioned,
        kNominalTolerance, unexplained.value);
    EXPECT_EQ(excess.value, 0.0) << "channel " << excess.channel << " of "
                                 << describe(excess.input);
    // Agreement to 1e-12 relative, or, where the input is so ill-conditioned that double
    // cannot give it (a light 10^-3 from a surface it grazes), within double's own bound.
    EXPECT_LE(unexplained.value, 1.0)
        << "channel " << unexplained.channel << " of " << describe(unexplained.input);
}

struct TextureInput {
    Texture texture;
    double s = 0.0, t = 0.0, rho = 0.0;
};

std::string describe(const TextureInput& in) {
    const Texture& tex = in.texture;
    char b[256];
    std::snprintf(b, sizeof b,
                  "%dx%d %s, min %s mag %s, wrap %d %d, s %.9g t %.9g rho %.9g (seed and index "
                  "give the texels)",
                  tex.image.width, tex.image.height,
                  tex.format == TexelFormat::rgb ? "RGB" : "RGBA",
                  tex.minFilter == TextureFilter::linear ? "LINEAR" : "NEAREST",
                  tex.magFilter == TextureFilter::linear ? "LINEAR" : "NEAREST",
                  static_cast<int>(tex.wrapS), static_cast<int>(tex.wrapT), in.s, in.t, in.rho);
    return b;
}

// float32's own rounding of the filter, beyond the band: the texel c / 255 is rounded to
// float, and each of the three mixes x (1 - a) + y a rounds, a few units of 2^-24 for a
// value of at most 1. The band does not model it (it is exact where all taken texels are
// equal); the judge's UNORM slack of 1 LSB, 6e4 times larger, does.
constexpr double kFloatBlendRounding = 8 * 0x1p-24;

TEST(Differential, TextureFilterInFloat32LiesInTheBandAndTheNominalMatchesLongDouble) {
    Inputs inputs(20261216);
    Worst<TextureInput> excess, error;
    TextureInput in;
    for (int i = 0; i < kTextureSamples; ++i) {
        if (i % kSamplesPerTexture == 0) in.texture = inputs.texture();
        in.s = inputs.texcoord();
        in.t = inputs.texcoord();
        in.rho = inputs.uniform(0.05, 4);
        const Texture& tex = in.texture;
        // The coordinate error: one operation's worth of GL's 1 part in 10^5 (the suite's
        // fragment stage allows eight), the weights at kSubtexelBits, the value unrounded (a float
        // filter: the strictest band).
        const TexelBand band = sampleTextureBand(
            tex, in.s, in.t, kRelativeError * (std::abs(in.s) + 1.0),
            kRelativeError * (std::abs(in.t) + 1.0), in.rho, FilterPrecision{kSubtexelBits, 0});
        const Rgba nominal = sampleTexture(tex, in.s, in.t, in.rho);
        const auto f = shader_order::sample<float>(
            tex, static_cast<float>(in.s), static_cast<float>(in.t), static_cast<float>(in.rho));
        const auto x = shader_order::sample<long double>(tex, in.s, in.t, in.rho);
        for (int ch = 0; ch < 4; ++ch) {
            excess.add(beyond(f[ch], band.lo[ch], band.hi[ch]), ch, in);
            error.add(relative(nominal[ch], x[ch]), ch, in);
        }
    }
    std::printf(
        "texture, %d samples: largest float32 excess beyond the band %.3g (%.3g LSB); largest "
        "relative error of the double nominal against long double %.3g\n",
        kTextureSamples, excess.value, 255.0 * excess.value, error.value);
    EXPECT_LE(excess.value, kFloatBlendRounding)
        << "channel " << excess.channel << " of " << describe(excess.input);
    EXPECT_LE(error.value, kNominalTolerance)
        << "channel " << error.channel << " of " << describe(error.input);
}

// --- The vertex transform, as fixed_vertex.glsl computes it: the uniforms are the double
// matrices rounded to float (scene_block.cpp), eyeFromWorld * (p, 1) and mat3(normalFromWorld) * n
// in float32, each of which must lie in vertex_stage's eye-space band at GL's 1 part in 10^5.
TEST(Differential, VertexTransformInFloat32LiesInTheEyeSpaceBand) {
    constexpr int kVertices = 100'000;
    std::mt19937_64 rng(20261216);
    auto uniform = [&](double lo, double hi) {
        return static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(rng));
    };
    double positionExcess = 0.0, normalExcess = 0.0;
    int tested = 0;
    for (int i = 0; i < kVertices; ++i) {
        Camera cam;
        cam.eye = {uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)};
        cam.center = {uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)};
        cam.up = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        if (length(cross(cam.center - cam.eye, cam.up)) < 1e-3) continue;  // no view direction
        Vertex v{};
        for (float& x : v.position) x = uniform(-10, 10);
        const Vec3d n = normalize({uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)});
        v.normal[0] = static_cast<float>(n.x), v.normal[1] = static_cast<float>(n.y);
        v.normal[2] = static_cast<float>(n.z);

        const glm::dmat4 eyeFromWorld = cameraMatrices(cam, 8, 8).eyeFromWorld;
        const glm::dmat3 normalFromWorld = normalMatrix(eyeFromWorld);
        const EyeVertex band = eyeVertex(v, eyeFromWorld, normalFromWorld, kRelativeError);
        const glm::vec4 p =
            glm::mat4(eyeFromWorld) * glm::vec4(v.position[0], v.position[1], v.position[2], 1.0f);
        const glm::vec3 m = glm::normalize(glm::mat3(glm::mat4(glm::dmat4(normalFromWorld))) *
                                           glm::vec3(v.normal[0], v.normal[1], v.normal[2]));
        const Interval* pb[3] = {&band.pBand.x, &band.pBand.y, &band.pBand.z};
        const Interval* nb[3] = {&band.nBand.x, &band.nBand.y, &band.nBand.z};
        for (int k = 0; k < 3; ++k) {
            positionExcess = std::max(positionExcess, beyond(p[k], pb[k]->lo, pb[k]->hi));
            normalExcess = std::max(normalExcess, beyond(m[k], nb[k]->lo, nb[k]->hi));
        }
        ++tested;
    }
    std::printf(
        "vertex transform, %d vertices: largest float32 excess beyond the band: position %.3g, "
        "normal %.3g\n",
        tested, positionExcess, normalExcess);
    EXPECT_GT(tested, kVertices * 9 / 10);
    EXPECT_EQ(positionExcess, 0.0);
    EXPECT_EQ(normalExcess, 0.0);
}

}  // namespace
}  // namespace shadecheck
