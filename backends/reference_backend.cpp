#include "reference_backend.h"

#include "pipeline.h"

namespace shadecheck {

namespace {

class ReferenceBackend final : public Backend {
  public:
    ReferenceBackend() {
        info_.name = "reference";
        info_.api = "reference";
        info_.driver = "shadecheck";
        info_.renderer = "shadecheck exact reference (double precision)";
        info_.version = SHADECHECK_VERSION;
        info_.paths = {kCpuPath};
        info_.precision.reasons = nominalReasons();
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&,
                                                 const std::string& path) const override {
        if (path != kCpuPath) return unknownPathReason(info_, path);
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& geometry,
                         const std::string& path) override {
        if (path != kCpuPath) return Error{unknownPathReason(info_, path)};
        return renderNominal(c, geometry, info_.precision);
    }
    // The nominal value unrounded; the reference keeps no depth image, so none is given.
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& geometry,
                                      const std::string& path) override {
        if (path != kCpuPath) return Error{unknownPathReason(info_, path)};
        BandImage band = renderReference(c, geometry, info_.precision);
        FloatReadback image(band.width, band.height);
        image.rgba = std::move(band.nominal);
        return image;
    }

  private:
    BackendInfo info_;
};

}  // namespace

std::unique_ptr<Backend> createReferenceBackend() {
    return std::make_unique<ReferenceBackend>();
}

}  // namespace shadecheck
