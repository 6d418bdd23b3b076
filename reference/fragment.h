// The fragment stage of the reference: the color of one fragment from its interpolated
// inputs (Gouraud color, or Phong lighting per pixel), texturing (GL 2.1 section 3.8) and the
// color sum (section 3.9); and the band of colors a conformant implementation may produce
// there.
#pragma once

#include <array>
#include <vector>

#include "lighting.h"
#include "precision.h"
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
};

struct FragmentBand {
    Rgba lo{}, hi{};
    bool textureAmbiguous = false;  // the texel choice or filter weights widened it
};

class FragmentStage {
  public:
    FragmentStage(const Case& c, const std::vector<EyeSpaceLight>& lights,
                  const PrecisionProfile& precision);

    // `f` at the pixel center, `fx` and `fy` one pixel to the right and up (extrapolated
    // on the triangle's plane): their differences are the screen derivatives.
    Rgba nominal(const Object& o, bool front, const FragmentInputs& f, const FragmentInputs& fx,
                 const FragmentInputs& fy) const;
    // positionError: how far (pixels) a vertex may move by snapping and float error.
    FragmentBand band(const Object& o, bool front, const FragmentInputs& f,
                      const FragmentInputs& fx, const FragmentInputs& fy,
                      double positionError) const;

  private:
    const Case& c_;
    const std::vector<EyeSpaceLight>& lights_;
    PrecisionProfile precision_;
    LightingOptions options_;
};

}  // namespace shadecheck
