// What the GL backends (OSMesa: gl-llvmpipe, gl-softpipe; EGL: gl-zink) share once their
// context is current: the description read from the context, the drawability check, both
// paths (fixed_function_path.h, glsl_path.h) and the read-back, 8-bit and float. A subclass
// keeps only what differs: creating its context and making it current on a buffer to draw
// into, so that a difference between two GL backends is a difference of their drivers.
#pragma once

#include <optional>
#include <string>

#include "../backend.h"
#include "drawability.h"
#include "gl_framebuffer.h"
#include "glsl_path.h"

namespace shadecheck {

class GlBackend : public Backend {
  public:
    const BackendInfo& describe() const override { return info_; }
    // Fixed function vetoes what it cannot express, the GLSL path draws every case, any other
    // path is unknown.
    std::optional<std::string> unsupportedReason(const Case& c,
                                                 const std::string& path) const override;
    Result<Image> render(const Case& c, const SceneGeometry& geometry,
                         const std::string& path) override;
    // The same draw into an RGBA32F framebuffer object over what makeCurrent bound.
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& geometry,
                                      const std::string& path) override;

  protected:
    // Makes the context current, drawing into and reading from an RGBA8 color buffer with a
    // depth buffer of width x height.
    virtual Result<void> makeCurrent(int width, int height) = 0;

    // With the context current on the buffer its profile describes: fills in the API, the
    // paths, `driver`, the renderer and version strings, the precision the context advertises
    // and the limits for buffers of at most maxBufferWidth x maxBufferHeight. An Error when
    // GL_RENDERER does not name `driver` (`why` says what may have happened) or GL recorded
    // an error. The subclass gives the precision's driver-specific reasons afterwards.
    Result<void> describeContext(const std::string& driver, const std::string& why,
                                 int maxBufferWidth, int maxBufferHeight);

    // Deletes the float target's GL objects: the subclass's destructor calls it with its
    // context current.
    void releaseFloatTarget() { float_.release(); }

    BackendInfo info_;

  private:
    // The case checked, the context made current on a buffer of its size, then drawn on
    // `path` into what is bound (`floatTarget`: the float target over that buffer).
    Result<void> draw(const Case& c, const SceneGeometry& geometry, const std::string& path,
                      bool floatTarget);
    // The path checked, the case drawn and read back by `read`, framebuffer 0 bound again
    // after the float target; an Error names the backend and the case.
    template <class T>
    Result<T> drawAndRead(const Case& c, const SceneGeometry& geometry, const std::string& path,
                          bool floatTarget, Result<T> (*read)(int width, int height));

    DrawLimits limits_;  // GL 2.1's minimums until describeContext queries them
    GlslPath glsl_;      // its program lives as long as the context
    GlFramebuffer float_{GlFramebuffer::Format::rgba32f};  // renderFloat's
};

}  // namespace shadecheck
