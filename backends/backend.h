// A backend renders a case: the reference, or a driver under test. The set of backends is
// open (any Vulkan or EGL device a user has), so it is a small virtual interface.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend_info.h"
#include "case.h"
#include "float_readback.h"
#include "geometry.h"
#include "image.h"
#include "result.h"

namespace shadecheck {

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

// Every backend name this build knows, whether or not it can start on this machine.
std::vector<std::string> knownBackendNames();

// Starts a backend: creates its context or device. Failure means "skipped on this machine",
// with the reason in the error.
Result<std::unique_ptr<Backend>> createBackend(const std::string& name);

}  // namespace shadecheck
