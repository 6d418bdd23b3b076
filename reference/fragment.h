// The fragment stage of the reference: the color of one fragment from its interpolated
// inputs (Gouraud color, or Phong lighting per pixel), texturing (GL 2.1 section 3.8) and the
// color sum (section 3.9); and the band of colors a conformant implementation may produce
// there.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "lighting.h"
#include "precision.h"
#include "shade.h"
#include "texture.h"
#include "vertex_stage.h"

namespace shadecheck {

// A fragment's inputs, interpolated from its triangle's vertices.
struct FragmentInputs {
    Shade shade;  // the per-vertex color (flat, smooth)
    Vec3d pEye;   // phong
    Vec3d nEye;
    Vec2d texcoord;
    // The triangle's tangent frame in eye space, dp/du and dp/dv (normal maps); zero where
    // the texture coordinates do not span the triangle.
    Vec3d tangent;
    Vec3d bitangent;
    // The perspective-correct weights of the triangle's vertices (they sum to 1).
    std::array<double, 3> weights{};
};

struct FragmentBand {
    Rgba lo{}, hi{};
    bool textureAmbiguous = false;  // the texel choice or filter weights widened it
};

// One texture's sample at a fragment, nominal and band (a trace for `shadecheck explain`).
struct TextureTrace {
    double s = 0.0, t = 0.0;            // the interpolated coordinate
    double sError = 0.0, tError = 0.0;  // how far an implementation's may lie from it
    double rho = 0.0;                   // texels per pixel (section 3.8.8)
    TextureTaps taps;                   // the nominal sample's texels and weights
    Rgba value{};                       // the nominal sample
    TexelBand band;                     // sampleTextureBand
};

// What one evaluation of the fragment stage computed, stage by stage, in the scalar T.
template <class T>
struct FragmentStages {
    // The shading input: the interpolated vertex color, or Phong's per-pixel lighting.
    Color<T> primary{}, secondary{};
    Vec3<T> position{};  // phong: the eye position
    Vec3<T> normal{};    // phong: the shading normal (renormalized, mapped)
    LightingTrace<T> lighting;
    Color<T> textured{};  // after the texture environment (3.8.13)
    Color<T> sum{};       // after the color sum (3.9)
};

// What FragmentStage computed: nominal, and the band where `band` filled it.
struct FragmentTrace {
    bool phong = false;
    FragmentStages<double> nominal;
    FragmentStages<Interval> band;
    std::optional<TextureTrace> normalMap;
    std::optional<TextureTrace> texture;
};

// The color sum (GL 2.1 section 3.9): primary plus secondary, clamped; alpha is primary's.
Rgba colorSum(const Rgba& primary, const Rgba& secondary);

class FragmentStage {
  public:
    FragmentStage(const Case& c, const std::vector<EyeSpaceLight>& lights,
                  const PrecisionProfile& precision);

    // `f` at the pixel center, `fx` and `fy` one pixel to the right and up (extrapolated
    // on the triangle's plane): their differences are the screen derivatives. The nominal
    // value reads fx and fy only for a texture whose filter depends on the scale factor
    // (filterDependsOnScale) or for its trace. `trace`, where given, records each stage
    // (shadecheck explain).
    Rgba nominal(const Object& o, bool front, const FragmentInputs& f, const FragmentInputs& fx,
                 const FragmentInputs& fy, FragmentTrace* trace = nullptr) const;
    // The nominal value of a fragment that is not Phong-lit, from its interpolated vertex
    // color (`primary`, `secondary`) and texture coordinates alone: for an object whose
    // texture, if any, does not depend on the scale factor (filterDependsOnScale), so that
    // the sample needs no derivatives. The same value as nominal() from those inputs.
    Rgba vertexColorNominal(const Object& o, const Rgba& primary, const Rgba& secondary,
                            const Vec2d& texcoord) const;
    // positionError: how far (pixels) a vertex may move by snapping and float error.
    FragmentBand band(const Object& o, bool front, const FragmentInputs& f,
                      const FragmentInputs& fx, const FragmentInputs& fy, double positionError,
                      FragmentTrace* trace = nullptr) const;

  private:
    // The stage once, for T = double (the nominal value) and T = Interval (the band).
    template <class T>
    Color<T> evaluate(const Object& o, bool front, const FragmentInputs& f,
                      const FragmentInputs& fx, const FragmentInputs& fy, double positionError,
                      FragmentTrace* trace, bool& textureAmbiguous) const;

    const Case& c_;
    const std::vector<EyeSpaceLight>& lights_;
    PrecisionProfile precision_;
    LightingOptions options_;
};

}  // namespace shadecheck
