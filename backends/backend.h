// A backend renders a case: the reference, or a driver under test. The set of backends is
// open (any Vulkan or EGL device a user has), so it is a small virtual interface.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "case.h"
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
};

class Backend {
  public:
    virtual ~Backend() = default;
    virtual const BackendInfo& describe() const = 0;
    // A backend vetoes a case it cannot express: a skip, with the reason, not a failure.
    virtual std::optional<std::string> unsupportedReason(const Case& c) const = 0;
    virtual Result<Image> render(const Case& c, const SceneGeometry& geometry) = 0;
};

// Every backend name this build knows, whether or not it can start on this machine.
std::vector<std::string> knownBackendNames();

// Starts a backend: creates its context or device. Failure means "skipped on this machine",
// with the reason in the error.
Result<std::unique_ptr<Backend>> createBackend(const std::string& name);

}  // namespace shadecheck
