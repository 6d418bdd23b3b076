#include "analytic_backend.h"

#include "analytic.h"

namespace shadecheck {

namespace {

class AnalyticBackend final : public Backend {
  public:
    AnalyticBackend() {
        info_.name = "analytic";
        info_.api = "reference";
        info_.driver = "shadecheck";
        info_.renderer = "shadecheck analytic ray caster (exact surfaces)";
        info_.version = SHADECHECK_VERSION;
        info_.paths = {kCpuPath};
        // Each pixel's ray meets the true torus, sphere or plane and is lit with its analytic
        // normal, not a tessellation: how far the tessellated pipelines are from the surface.
        info_.precision.reasons = nominalReasons();
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&,
                                                 const std::string& path) const override {
        if (path != kCpuPath) return unknownPathReason(info_, path);
        return std::nullopt;
    }
    // The shared tessellation is not used: the surfaces are intersected exactly.
    Result<Image> render(const Case& c, const SceneGeometry&, const std::string& path) override {
        if (path != kCpuPath) return Error{unknownPathReason(info_, path)};
        return renderAnalytic(c);
    }

  private:
    BackendInfo info_;
};

}  // namespace

std::unique_ptr<Backend> createAnalyticBackend() {
    return std::make_unique<AnalyticBackend>();
}

}  // namespace shadecheck
