// The fixed-function path of every GL backend (OSMesa, EGL): a case drawn with OpenGL 2.1's
// own calls (glLightfv, glMaterialfv, glShadeModel, glTexImage2D) on whatever context is
// current, so that a difference between two GL backends is a difference of their drivers.
// The caller makes a compatibility-profile context current on an RGBA8 color buffer with a
// depth buffer of the case's size, and reads the pixels back afterwards (gl_backend.h).
#pragma once

#include <optional>
#include <string>

#include "case.h"
#include "geometry.h"
#include "result.h"

namespace shadecheck {

// Why fixed function cannot express `c` (it needs the GLSL path), if it cannot.
std::optional<std::string> fixedFunctionUnsupported(const Case& c);

// Draws `c` on the current context (checkDrawable passed first): clears errors left by
// earlier cases, sets every piece of state a case controls (and the fixed state it does not),
// clears, draws, and finishes. An Error names the first GL error or a texture the driver
// would not store in 8 bits.
Result<void> drawFixedFunction(const Case& c, const SceneGeometry& geometry);

}  // namespace shadecheck
