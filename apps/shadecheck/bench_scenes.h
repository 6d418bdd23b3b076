// The scenes `shadecheck bench` measures: the lecture's torus (as cases/torus/ draws it:
// R1 = 1, R2 = 0.35, seen from (0, 3, 4), a positional light at (2, 3, 2)) at any segment
// count and image size, and the feature ladder, the same torus with one feature after
// another turned on.
#pragma once

#include <string>
#include <vector>

#include "case.h"

namespace shadecheck {

// The lecture's torus of N1 x N2 segments drawn at width x height, Gouraud shaded.
Case lectureTorus(int n1, int n2, int width, int height);

struct FeatureStep {
    std::string name;  // "ambient + diffuse", "+ specular", ...
    Case c;
};

// Ambient and diffuse only, then adding (cumulatively) specular, a spotlight, attenuation,
// a texture, Phong shading and a normal map (which only Phong shading reads); the last step
// has every feature on. Textures generated (checkers on whole bytes: no texel on a tie).
std::vector<FeatureStep> featureLadder(int n1, int n2, int width, int height);

}  // namespace shadecheck
