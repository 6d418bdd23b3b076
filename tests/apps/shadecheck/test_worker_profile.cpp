// The precision profile crosses the worker's process boundary whole: every number, the
// filtered value's precision included, and the reason of each.
#include <gtest/gtest.h>

#include "worker.h"

namespace shadecheck {
namespace {

class ProfiledBackend final : public Backend {
  public:
    ProfiledBackend() {
        info_.name = "profiled";
        info_.api = "test";
        info_.paths = {"cpu"};
        PrecisionProfile& p = info_.precision;
        p.subpixelBits = 5;
        p.subtexelBits = 6;
        p.filteredValueBits = 0;
        p.colorBits = 7;
        p.relativeError = 3e-6;
        p.provokingVertex = PrecisionProfile::ProvokingVertex::first;
        p.reasons = {"sub-pixel", "sub-texel", "unrounded", "seven", "tight", "Vulkan's"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&, const std::string&) const override {
        return std::nullopt;
    }
    Result<Image> render(const Case&, const SceneGeometry&, const std::string&) override {
        return Error{"not drawn"};
    }

  private:
    BackendInfo info_;
};

TEST(WorkerProfile, EveryNumberAndReasonArrives) {
    const std::vector<PreparedCase> cases;
    auto w = BackendWorker::start(
        "profiled",
        [](const std::string&) -> Result<std::unique_ptr<Backend>> {
            return std::unique_ptr<Backend>(new ProfiledBackend);
        },
        cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    const PrecisionProfile& p = (*w)->info().precision;
    EXPECT_EQ(p.subpixelBits, 5);
    EXPECT_EQ(p.subtexelBits, 6);
    EXPECT_EQ(p.filteredValueBits, 0);
    EXPECT_EQ(p.colorBits, 7);
    EXPECT_EQ(p.relativeError, 3e-6);
    EXPECT_EQ(p.reasons.subpixel, "sub-pixel");
    EXPECT_EQ(p.reasons.subtexel, "sub-texel");
    EXPECT_EQ(p.reasons.filteredValue, "unrounded");
    EXPECT_EQ(p.reasons.color, "seven");
    EXPECT_EQ(p.reasons.relativeError, "tight");
    EXPECT_EQ(p.reasons.provokingVertex, "Vulkan's");
}

}  // namespace
}  // namespace shadecheck
