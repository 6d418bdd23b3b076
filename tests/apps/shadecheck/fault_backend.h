// A backend that fails the way drivers do, per case, as a test configures it: it crashes
// (SIGSEGV, abort), hangs, starts slowly, answers with an error, an image of the wrong size,
// garbage or NaN, or dies while idle just after answering. Otherwise it draws the
// reference's own (conformant) image.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "backend.h"
#include "pipeline.h"
#include "worker.h"

namespace shadecheck::harness_test {

enum class Fault {
    none,
    segfault,    // raise(SIGSEGV) in the render
    abort,       // std::abort() in the render
    hang,        // never answers
    error,       // returns an Error
    wrongSize,   // an image one pixel wider and taller than the case's
    garbage,     // the right size, every byte a fixed pattern unrelated to the scene
    nan,         // renderFloat: every value NaN
    dieWhenIdle  // answers correctly, then the process is killed (SIGKILL) 50 ms later
};

struct FaultPlan {
    std::map<std::string, Fault> byCase;  // by case id
    Fault otherwise = Fault::none;
    double startSeconds = 0.0;  // the context takes this long to create
    Fault of(const std::string& caseId) const {
        auto f = byCase.find(caseId);
        return f == byCase.end() ? otherwise : f->second;
    }
};

class FaultBackend final : public Backend {
  public:
    explicit FaultBackend(FaultPlan plan) : plan_(std::move(plan)) {
        info_.name = "faulty";
        info_.api = "test";
        info_.renderer = "a backend that fails on demand";
        info_.paths = {"cpu"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&, const std::string&) const override {
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string&) override {
        const Fault fault = plan_.of(c.id);
        misbehave(fault);
        if (fault == Fault::error) return Error{"the driver said no"};
        if (fault == Fault::wrongSize) return Image(c.width + 1, c.height + 1);
        Image image = renderReference(c, g, info_.precision).nominalImage();
        if (fault == Fault::garbage)
            for (std::size_t i = 0; i < image.rgba.size(); ++i)
                image.rgba[i] = static_cast<std::uint8_t>(i % 3 == 0 ? 0xA5 : 0x5A);
        return image;
    }
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry&,
                                      const std::string&) override {
        const Fault fault = plan_.of(c.id);
        misbehave(fault);
        if (fault != Fault::nan) return Error{"faulty has a float target only for NaN"};
        FloatReadback image(c.width, c.height);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        for (float& v : image.rgba) v = nan;
        image.depth.assign(static_cast<std::size_t>(c.width) * c.height, nan);
        return image;
    }

  private:
    static void misbehave(Fault fault) {
        if (fault == Fault::segfault) raise(SIGSEGV);
        if (fault == Fault::abort) std::abort();
        if (fault == Fault::hang)
            for (;;) pause();
        if (fault == Fault::dieWhenIdle)
            std::thread([] {
                usleep(50'000);
                raise(SIGKILL);
            }).detach();
    }

    FaultPlan plan_;
    BackendInfo info_;
};

// The factory of a run or worker with the faulty backend as `plan` says (and the real ones).
inline BackendFactory faultyFactory(FaultPlan plan) {
    return [plan](const std::string& name) -> Result<std::unique_ptr<Backend>> {
        if (name != "faulty") return createBackend(name);
        if (plan.startSeconds > 0) usleep(static_cast<useconds_t>(plan.startSeconds * 1e6));
        return std::unique_ptr<Backend>(new FaultBackend(plan));
    };
}

}  // namespace shadecheck::harness_test
