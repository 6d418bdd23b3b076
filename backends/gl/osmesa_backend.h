// OpenGL through OSMesa, in client memory: the gl-llvmpipe and gl-softpipe backends. They
// draw each case on two paths: fixed function, with the lecture's own calls (glLightfv,
// glMaterialfv, glShadeModel), and GLSL (glsl_path.h) for what fixed function cannot
// express, so a difference from the reference is a difference of the driver.
#pragma once

#include <memory>
#include <string>

#include "../backend.h"

namespace shadecheck {

// Starts one OSMesa context on the Gallium driver `driver`, "llvmpipe" or "softpipe" (backend
// names gl-llvmpipe, gl-softpipe); any other name is an Error, checked before Mesa sees it.
// Mesa loads one Gallium driver per process, chosen by GALLIUM_DRIVER (which this sets) when
// the first context is made: asking one process for both drivers gives an Error for the
// second, since its renderer string then names the first.
Result<std::unique_ptr<Backend>> createOsmesaBackend(const std::string& driver);

}  // namespace shadecheck
