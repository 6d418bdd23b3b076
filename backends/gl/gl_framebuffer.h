// A framebuffer object the GL backends draw into, on any current context of GL 3.0 or later:
// a color and a depth renderbuffer of one of two formats. RGBA8 with 24-bit depth is the
// EGL backend's target (its surfaceless context has no default framebuffer); RGBA32F with
// 32-bit float depth is renderFloat's, read back with readFloatImage (gl_core.h) so that a
// driver's value is seen before any 8-bit conversion (the probes, probe.h).
#pragma once

#include "result.h"

namespace shadecheck {

class GlFramebuffer {
  public:
    enum class Format { rgba8, rgba32f };
    explicit GlFramebuffer(Format format) : format_(format) {}

    // Makes the framebuffer object (on first use) and its width x height renderbuffers (when
    // the size changes) on the current context, and binds it for drawing and reading.
    Result<void> bind(int width, int height);
    // Binds framebuffer 0 again, after the target was read or a draw into it failed.
    static void unbind();
    // Deletes the GL objects; the context that made them must be current.
    void release();

  private:
    Format format_;
    unsigned int framebuffer_ = 0;
    unsigned int color_ = 0;
    unsigned int depth_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace shadecheck
