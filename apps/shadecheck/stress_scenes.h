// The scenes of `shadecheck stress` (docs/stress.md): seeded random scenes and extreme ones
// (grazing angles, tiny and huge coordinates, high shininess, REPEAT coordinates up to 1e4,
// the near plane, slivers, zero-area triangles, lights on the surface, 8 saturating lights),
// each a Case within the limits of docs/cases.md, reproducible from (seed, index) alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "case.h"

namespace shadecheck {

enum class StressFamily {
    ordinary,          // random lights, materials, shade model, shapes, textures, filters, wraps
    grazing,           // the eye and a light within a few degrees of a plane (or in it)
    tiny,              // a random scene scaled down by 2^-14 .. 2^-20
    huge,              // scaled up, or moved far from the origin, up to the 1e6 limit
    shininess,         // shininess near 128, at 128, and beyond it (up to 4096: reference only)
    repeat,            // REPEAT and MIRRORED_REPEAT texture coordinates from 1e3 to 1e4
    nearPlane,         // triangles crossing the near plane, or lying in it
    sliver,            // triangles thousands of times longer than wide
    degenerate,        // zero-area triangles: an object scaled by 0 along an axis
    lightOnSurface,    // a positional light on the surface, at a vertex or inside a triangle
    saturatingLights,  // 8 lights brighter than 1: every channel clamps
};
inline constexpr std::size_t kStressFamilies = 11;
const char* familyName(StressFamily f);  // "near_plane", ...

// Scene `index`'s family: the families in turn, ordinary ones twice in every 12, so any 12
// consecutive scenes hold every family.
StressFamily stressFamily(std::size_t index);

struct StressScene {
    std::string id;  // "s<seed>_<index, 4 digits>_<family>": the case file's name and id
    StressFamily family;
    Case c;  // its summary says what the scene is
};

// Scene `index` of the run with this seed. `textureFiles` are the PNG files a scene may
// texture with, as paths relative to the folder the scene's file is written to; none: only
// generated textures. The same arguments give the same scene, on any machine.
StressScene stressScene(std::uint64_t seed, std::size_t index,
                        const std::vector<std::string>& textureFiles);

}  // namespace shadecheck
