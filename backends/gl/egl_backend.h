// OpenGL through EGL on Mesa's surfaceless platform, drawn into a framebuffer object: the
// gl-zink backend, GL on zink over lavapipe (Vulkan). It draws each case with the same calls
// as the OSMesa backends on the same two paths (fixed_function.h, glsl_path.h), so a
// difference between gl-zink and gl-llvmpipe is a difference of the drivers.
#pragma once

#include <memory>

#include "../backend.h"

namespace shadecheck {

// Starts one compatibility-profile context on zink: sets LIBGL_ALWAYS_SOFTWARE=1,
// MESA_LOADER_DRIVER_OVERRIDE=zink and a private XDG_RUNTIME_DIR before the display is made,
// and is an Error (the backend skipped) when GL_RENDERER does not name zink. Mesa keeps the
// driver it loads first for the process, so run it in a process of its own.
Result<std::unique_ptr<Backend>> createEglZinkBackend();

}  // namespace shadecheck
