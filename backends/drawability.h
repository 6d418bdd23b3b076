// Whether a backend can draw a case as given: one check for every driver backend (OpenGL and
// Vulkan), parameterized by the backend's limits, run before any API call. A case the check
// rejects is malformed for that backend (an Error), not a skip: what a path cannot express is
// the backend's unsupportedReason.
#pragma once

#include <cstddef>
#include <string>

#include "case.h"
#include "geometry.h"
#include "result.h"

namespace shadecheck {

// What a backend draws at most, with each limit's name as its API spells it (for the reason).
struct DrawLimits {
    int maxWidth = 1;  // the largest image: the viewport's and the color buffer's limits
    int maxHeight = 1;
    int maxTextureSize = 64;  // the largest texture side (GL 2.1's minimum by default)
    std::string textureSizeName = "GL_MAX_TEXTURE_SIZE";
    std::size_t maxLights = static_cast<std::size_t>(kMaxLights);
    std::string lightsName = "GL_MAX_LIGHTS";
    std::size_t maxVertices = 0;  // the most vertices one draw call counts
    std::string drawCallName = "glDrawArrays";
};

// Why `c` with `geometry` cannot be drawn under `limits`, if it cannot: the image size, the
// number of lights, the vertex list and each draw's range and object, and every texture's
// texels (present, of their size and format, a valid unpack alignment, within the limit).
Result<void> checkDrawable(const Case& c, const SceneGeometry& geometry, const DrawLimits& limits);

}  // namespace shadecheck
