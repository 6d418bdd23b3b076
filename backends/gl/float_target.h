// The float render target of the GL backends: a framebuffer object with a GL_RGBA32F color
// and a GL_DEPTH_COMPONENT32F depth renderbuffer, drawn into by either path and read back
// with glReadPixels(GL_FLOAT), so that a driver's value is seen before any 8-bit conversion
// (the probes, probe.h). Works on any current context of GL 3.0 or later (OSMesa and EGL).
#pragma once

#include <optional>
#include <string>

#include "float_readback.h"
#include "result.h"

namespace shadecheck {

class GlFloatTarget {
  public:
    // Makes the framebuffer object (on first use) and its width x height renderbuffers (when
    // the size changes) on the current context, and binds it for drawing and reading.
    std::optional<std::string> bind(int width, int height);
    // Color and depth of the bound target as float, row 0 the top; leaves framebuffer 0
    // bound for drawing and reading.
    Result<FloatReadback> read(int width, int height);
    // Binds framebuffer 0 again, after a draw into the target failed.
    static void unbind();
    // Deletes the GL objects; the context that made them must be current.
    void release();

  private:
    unsigned int framebuffer_ = 0;
    unsigned int color_ = 0;
    unsigned int depth_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace shadecheck
