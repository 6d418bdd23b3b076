// Isolation: each backend renders in a child process of its own, created once and reused
// for every case, so that a driver that crashes or hangs costs one case, not the run.
#pragma once

#include <sys/types.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backend.h"
#include "stop_signals.h"
#include "variant.h"

namespace shadecheck {

// What the parent and the child share: the cases, parsed before the fork. `geometry` is
// buildGeometry(c), or empty (no draws) where it is built only when the case is drawn:
// the child then builds it itself, the same floats, once for the requests of a case.
struct PreparedCase {
    Case c;
    SceneGeometry geometry;
};

// Starts a backend by name: createBackend, or a test's own.
using BackendFactory = std::function<Result<std::unique_ptr<Backend>>(const std::string& name)>;

// One drawing asked of a worker: case `caseIndex` on `path` (one of BackendInfo::paths), as
// `variant`.
struct RenderRequest {
    std::size_t caseIndex = 0;
    std::string path;
    Variant variant = Variant::asWritten;
};

struct RenderReply {
    enum class Kind { image, unsupported, error, crash, timeout };
    Kind kind = Kind::error;
    Image image;
    FloatReadback floatImage;  // renderFloat's image instead
    std::string message;       // the reason for anything but an image
    double timeMs = 0.0;       // the render call itself, measured in the child
};

class BackendWorker {
  public:
    // Forks a child that starts the backend; an error says why it could not start. The
    // child leads a process group of its own (its driver's processes with it); `stop`,
    // where given, kills that group on SIGINT or SIGTERM (stop_signals.h). The child reads
    // `cases` as the parent had them at the fork (a restart forks again): they must outlive
    // the worker, and must not lie on the stack of a thread other than main's or the one
    // that forks, since in the child glibc gives those stacks to the threads the driver
    // starts.
    static Result<std::unique_ptr<BackendWorker>> start(const std::string& backendName,
                                                        const BackendFactory& factory,
                                                        const std::vector<PreparedCase>& cases,
                                                        double startTimeoutSeconds,
                                                        StopActions* stop = nullptr);
    ~BackendWorker();
    BackendWorker(const BackendWorker&) = delete;
    BackendWorker& operator=(const BackendWorker&) = delete;

    const BackendInfo& info() const { return info_; }

    // Renders what `request` asks within the time limit. After a crash or a timeout the
    // child is gone; the next call starts a fresh one. A child found dead before the request
    // is sent (killed while idle, between cases) is replaced first, with the start-up limit:
    // its death is no case's doing.
    RenderReply render(const RenderRequest& request, double timeoutSeconds);
    // The same through Backend::renderFloat: the reply's floatImage instead of its image.
    RenderReply renderFloat(const RenderRequest& request, double timeoutSeconds);

  private:
    BackendWorker(std::string name, BackendFactory factory, const std::vector<PreparedCase>& cases)
        : name_(std::move(name)), factory_(std::move(factory)), cases_(cases) {}
    Result<void> spawn(double startTimeoutSeconds);
    RenderReply request(const RenderRequest& request, bool asFloat, double timeoutSeconds);
    void stop(bool kill);
    bool childAlive();
    void forgetStopAction();
    std::string reapReason();

    std::string name_;
    BackendFactory factory_;
    const std::vector<PreparedCase>& cases_;
    BackendInfo info_;
    pid_t pid_ = -1;
    int fd_ = -1;
    int lastStatus_ = 0;                 // the wait status of the last child reaped
    double startTimeoutSeconds_ = 60.0;  // for the first child and every restart
    StopActions* stopActions_ = nullptr;
    StopActions::Id stopId_ = 0;  // the action that kills this child's group
};

}  // namespace shadecheck
