// A backend renders a case: the reference, or a driver under test. The set of backends is
// open (any Vulkan or EGL device a user has), so it is a small virtual interface.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "case.h"
#include "float_readback.h"
#include "geometry.h"
#include "image.h"
#include "precision.h"
#include "result.h"

namespace shadecheck {

struct BackendInfo {
    std::string name;      // gl-llvmpipe, vk-lavapipe, reference, ...
    std::string api;       // opengl, vulkan, reference
    std::string driver;    // llvmpipe, softpipe, zink, lavapipe, ...
    std::string renderer;  // GL_RENDERER or the device name
    std::string version;   // GL_VERSION or the driver version
    PrecisionProfile precision;
    // The ways it can draw a case, each a row of the results: "fixed-function" and "glsl"
    // for OpenGL, "glsl" for Vulkan, "cpu" for the reference and the analytic caster. The
    // first is the backend's own choice where a caller names none.
    std::vector<std::string> paths;
};

// The path names backends use (BackendInfo::paths).
inline constexpr const char* kFixedFunctionPath = "fixed-function";
inline constexpr const char* kGlslPath = "glsl";
inline constexpr const char* kCpuPath = "cpu";

class Backend {
  public:
    virtual ~Backend() = default;
    virtual const BackendInfo& describe() const = 0;
    // A backend vetoes a case it cannot express on `path` (one of describe().paths): a
    // skip, with the reason, not a failure. A path the backend lacks is a reason too.
    virtual std::optional<std::string> unsupportedReason(const Case& c,
                                                         const std::string& path) const = 0;
    // Draws `c` on `path`; a path the backend lacks is an Error.
    virtual Result<Image> render(const Case& c, const SceneGeometry& geometry,
                                 const std::string& path) = 0;
    // Draws `c` on `path` into a float color target (RGBA32F) with a float depth buffer and
    // reads both back as float, unrounded: the probes' minimal reproduction of a driver's
    // precision. A backend without such a target returns an Error saying so.
    virtual Result<FloatReadback> renderFloat(const Case& /*c*/, const SceneGeometry& /*geometry*/,
                                              const std::string& /*path*/) {
        return Error{describe().name + " has no float render target"};
    }

    // The same on the backend's first path.
    std::optional<std::string> unsupportedReason(const Case& c) const {
        return unsupportedReason(c, firstPath());
    }
    Result<Image> render(const Case& c, const SceneGeometry& geometry) {
        return render(c, geometry, firstPath());
    }

  private:
    std::string firstPath() const {
        const std::vector<std::string>& paths = describe().paths;
        return paths.empty() ? std::string() : paths.front();
    }
};

// The reason unsupportedReason gives, and the Error render gives, for a path `info` lacks.
inline std::string unknownPathReason(const BackendInfo& info, const std::string& path) {
    std::string known;
    for (const std::string& p : info.paths) known += (known.empty() ? "" : ", ") + p;
    return info.name + " has no path \"" + path + "\" (its paths: " + known + ")";
}

// Whether `info` lists `path`.
inline bool hasPath(const BackendInfo& info, const std::string& path) {
    for (const std::string& p : info.paths)
        if (p == path) return true;
    return false;
}

// Every backend name this build knows, whether or not it can start on this machine.
std::vector<std::string> knownBackendNames();

// Starts a backend: creates its context or device. Failure means "skipped on this machine",
// with the reason in the error.
Result<std::unique_ptr<Backend>> createBackend(const std::string& name);

}  // namespace shadecheck
