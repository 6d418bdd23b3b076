#include "worker.h"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>

#include "backend_info_json.h"

namespace shadecheck {

namespace {

// A request: the case's index, the path's length, the target (RGBA8 or float) and the
// variant, then the path's bytes. A reply: a fixed header, then `textLength` bytes of text, then
// the pixels: width * height * 4 bytes (image), or width * height * 4 floats of color and
// `depthLength` floats of depth (floatImage).
struct Request {
    std::uint32_t index = 0;
    std::uint32_t pathLength = 0;
    std::uint32_t asFloat = 0;
    std::uint32_t variant = 0;  // a Variant
};

enum class MessageKind : std::uint32_t {
    ready,
    startFailed,
    image,
    unsupported,
    error,
    floatImage
};
struct Header {
    MessageKind kind;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t textLength = 0;
    double timeMs = 0.0;
    std::uint32_t depthLength = 0;
};

bool writeAll(int fd, const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t n = send(fd, p, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool sendMessage(int fd, MessageKind kind, const std::string& text, const Image* image = nullptr,
                 double timeMs = 0.0) {
    Header h{kind, image ? static_cast<std::uint32_t>(image->width) : 0u,
             image ? static_cast<std::uint32_t>(image->height) : 0u,
             static_cast<std::uint32_t>(text.size()), timeMs};
    return writeAll(fd, &h, sizeof h) && writeAll(fd, text.data(), text.size()) &&
           (!image || writeAll(fd, image->rgba.data(), image->rgba.size()));
}

bool sendFloatImage(int fd, const FloatReadback& image, double timeMs) {
    Header h{MessageKind::floatImage,
             static_cast<std::uint32_t>(image.width),
             static_cast<std::uint32_t>(image.height),
             0,
             timeMs,
             static_cast<std::uint32_t>(image.depth.size())};
    return writeAll(fd, &h, sizeof h) &&
           writeAll(fd, image.rgba.data(), image.rgba.size() * sizeof(float)) &&
           writeAll(fd, image.depth.data(), image.depth.size() * sizeof(float));
}

// Reads exactly `size` bytes before the deadline. false: end of file, error or time out
// (timedOut says which).
bool readAll(int fd, void* data, std::size_t size, std::chrono::steady_clock::time_point deadline,
             bool& timedOut) {
    char* p = static_cast<char*>(data);
    timedOut = false;
    while (size > 0) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return !(timedOut = true);
        pollfd pfd{fd, POLLIN, 0};
        int r = poll(&pfd, 1, static_cast<int>(left.count()));
        if (r < 0 && errno == EINTR) continue;
        if (r == 0) return !(timedOut = true);
        if (r < 0) return false;
        ssize_t n = read(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// The backend's BackendInfo as the parent reads it; a renderer string that is not UTF-8
// has its bad bytes replaced rather than making dump() throw.
std::string describeAsJson(const Backend& backend) {
    return backendInfoToJson(backend.describe())
        .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

// The child: start the backend, then answer requests until the parent hangs up.
[[noreturn]] void childMain(int fd, const std::string& name, const BackendFactory& factory,
                            const std::vector<PreparedCase>& cases) {
    Result<std::unique_ptr<Backend>> backend = factory(name);
    if (!backend) {
        sendMessage(fd, MessageKind::startFailed, formatError(backend.error()));
        _exit(0);
    }
    if (!sendMessage(fd, MessageKind::ready, describeAsJson(**backend))) _exit(0);
    SceneGeometry built;  // the geometry of case `builtFor`, where the parent did not build it
    std::size_t builtFor = cases.size();
    for (;;) {
        Request request;
        bool timedOut = false;
        const auto never = std::chrono::steady_clock::time_point::max();
        if (!readAll(fd, &request, sizeof request, never, timedOut) ||
            request.index >= cases.size() || request.variant > std::uint32_t(Variant::phong))
            _exit(0);
        std::string path(request.pathLength, '\0');
        if (!readAll(fd, path.data(), path.size(), never, timedOut)) _exit(0);
        const PreparedCase& pc = cases[request.index];
        if (pc.geometry.draws.empty() && builtFor != request.index) {
            built = buildGeometry(pc.c);
            builtFor = request.index;
        }
        const SceneGeometry& geometry = pc.geometry.draws.empty() ? built : pc.geometry;
        const auto variant = static_cast<Variant>(request.variant);
        // A copy only for another variant: the case as written is drawn as it is.
        const Case variantCase =
            variant == Variant::asWritten ? Case{} : caseForVariant(pc.c, variant);
        const Case& drawn = variant == Variant::asWritten ? pc.c : variantCase;
        if (auto why = (*backend)->unsupportedReason(drawn, path)) {
            sendMessage(fd, MessageKind::unsupported, *why);
            continue;
        }
        auto t0 = std::chrono::steady_clock::now();
        auto elapsedMs = [&] {
            return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        };
        bool sent = false;
        if (request.asFloat != 0) {
            Result<FloatReadback> image = (*backend)->renderFloat(drawn, geometry, path);
            double ms = elapsedMs();
            sent = image ? sendFloatImage(fd, *image, ms)
                         : sendMessage(fd, MessageKind::error, formatError(image.error()), nullptr,
                                       ms);
        } else {
            Result<Image> image = (*backend)->render(drawn, geometry, path);
            double ms = elapsedMs();
            sent = image ? sendMessage(fd, MessageKind::image, "", &*image, ms)
                         : sendMessage(fd, MessageKind::error, formatError(image.error()), nullptr,
                                       ms);
        }
        if (!sent) _exit(0);
    }
}

}  // namespace

Result<std::unique_ptr<BackendWorker>> BackendWorker::start(const std::string& backendName,
                                                            const BackendFactory& factory,
                                                            const std::vector<PreparedCase>& cases,
                                                            double startTimeoutSeconds,
                                                            StopActions* stop) {
    std::unique_ptr<BackendWorker> w(new BackendWorker(backendName, factory, cases));
    w->startTimeoutSeconds_ = startTimeoutSeconds;
    w->stopActions_ = stop;
    Result<void> ok = w->spawn(startTimeoutSeconds);
    if (!ok) return ok.error();
    return w;
}

BackendWorker::~BackendWorker() {
    stop(false);
}

Result<void> BackendWorker::spawn(double startTimeoutSeconds) {
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        return Error{std::string("socketpair: ") + std::strerror(errno)};
    pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return Error{std::string("fork: ") + std::strerror(errno)};
    }
    if (pid == 0) {
        // A process group of its own, so that one kill stops the driver's processes too,
        // and the signals a SignalStop blocked in the parent as they are by default.
        setpgid(0, 0);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        // Keep only the standard streams and this worker's socket: a copy of another
        // worker's socket here would keep that worker from seeing its parent hang up.
        int fd = fds[1];
        if (fd != 3) {
            dup2(fd, 3);
            fd = 3;
        }
        close_range(4, ~0u, 0);
        childMain(fd, name_, factory_, cases_);
    }
    close(fds[1]);
    setpgid(pid, pid);  // as the child does: whichever runs first
    pid_ = pid;
    fd_ = fds[0];
    if (stopActions_)
        stopId_ = stopActions_->add([pid] {
            if (::kill(-pid, SIGKILL) != 0) ::kill(pid, SIGKILL);
        });

    auto deadline = std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(startTimeoutSeconds));
    Header h{};
    bool timedOut = false;
    std::string text;
    bool got = readAll(fd_, &h, sizeof h, deadline, timedOut);
    if (got) {
        text.resize(h.textLength);
        got = readAll(fd_, text.data(), text.size(), deadline, timedOut);
    }
    if (!got) {
        std::string why = timedOut
                              ? "did not start within " + std::to_string(startTimeoutSeconds) + " s"
                              : "crashed while starting";
        stop(true);
        std::string reaped = reapReason();
        return Error{why + (reaped.empty() ? "" : " (" + reaped + ")")};
    }
    if (h.kind != MessageKind::ready) {
        stop(false);
        return Error{text};
    }
    Result<BackendInfo> info = backendInfoFromJson(
        nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false));
    if (!info) {
        stop(false);
        return Error{name_ + " described itself in a form the parent cannot read: " +
                     formatError(info.error())};
    }
    info_ = std::move(*info);
    // Each path is a row of the results: a backend without one would vanish from them.
    if (info_.paths.empty()) {
        stop(false);
        return Error{name_ + " lists no paths to draw on (BackendInfo::paths)"};
    }
    return {};
}

void BackendWorker::stop(bool kill) {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    if (pid_ > 0) {
        if (kill && ::kill(-pid_, SIGKILL) != 0) ::kill(pid_, SIGKILL);
        forgetStopAction();  // before the reaping frees the process id for another
        int status = 0;
        waitpid(pid_, &status, 0);
        lastStatus_ = status;
    }
    pid_ = -1;
}

void BackendWorker::forgetStopAction() {
    if (stopActions_ && stopId_ != 0) stopActions_->remove(stopId_);
    stopId_ = 0;
}

bool BackendWorker::childAlive() {
    int status = 0;
    if (pid_ <= 0 || waitpid(pid_, &status, WNOHANG) != pid_) return pid_ > 0;
    forgetStopAction();
    lastStatus_ = status;
    pid_ = -1;  // reaped
    return false;
}

std::string BackendWorker::reapReason() {
    int s = lastStatus_;
    if (WIFSIGNALED(s))
        return "killed by signal " + std::to_string(WTERMSIG(s)) + " (" + strsignal(WTERMSIG(s)) +
               ")";
    if (WIFEXITED(s) && WEXITSTATUS(s) != 0) return "exit status " + std::to_string(WEXITSTATUS(s));
    return "";
}

RenderReply BackendWorker::render(const RenderRequest& r, double timeoutSeconds) {
    return request(r, false, timeoutSeconds);
}

RenderReply BackendWorker::renderFloat(const RenderRequest& r, double timeoutSeconds) {
    return request(r, true, timeoutSeconds);
}

RenderReply BackendWorker::request(const RenderRequest& r, bool asFloat, double timeoutSeconds) {
    RenderReply reply;
    if (fd_ >= 0 && !childAlive()) stop(false);  // died while idle: no case's doing
    if (fd_ < 0) {
        // A fresh child gets the start-up limit, not the case's: a driver that takes longer
        // to start than to draw must not turn one crash into a crash of every later case.
        Result<void> restarted = spawn(startTimeoutSeconds_);
        if (!restarted) {
            reply.kind = RenderReply::Kind::crash;
            reply.message = "the backend could not be restarted: " + formatError(restarted.error());
            return reply;
        }
    }
    auto t0 = std::chrono::steady_clock::now();
    auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(timeoutSeconds));
    const std::string& path = r.path;
    const Request request{static_cast<std::uint32_t>(r.caseIndex),
                          static_cast<std::uint32_t>(path.size()), asFloat ? 1u : 0u,
                          static_cast<std::uint32_t>(r.variant)};
    Header h{};
    bool timedOut = false;
    bool got = writeAll(fd_, &request, sizeof request) && writeAll(fd_, path.data(), path.size()) &&
               readAll(fd_, &h, sizeof h, deadline, timedOut);
    std::string text;
    if (got) {
        text.resize(h.textLength);
        got = readAll(fd_, text.data(), text.size(), deadline, timedOut);
    }
    if (got && h.kind == MessageKind::image) {
        reply.image = Image(static_cast<int>(h.width), static_cast<int>(h.height));
        got = readAll(fd_, reply.image.rgba.data(), reply.image.rgba.size(), deadline, timedOut);
    }
    if (got && h.kind == MessageKind::floatImage) {
        FloatReadback& f = reply.floatImage;
        f = FloatReadback(static_cast<int>(h.width), static_cast<int>(h.height));
        f.depth.resize(h.depthLength);
        got = readAll(fd_, f.rgba.data(), f.rgba.size() * sizeof(float), deadline, timedOut) &&
              readAll(fd_, f.depth.data(), f.depth.size() * sizeof(float), deadline, timedOut);
    }
    if (!got) {
        double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stop(timedOut);
        std::string reaped = reapReason();
        reply.kind = timedOut ? RenderReply::Kind::timeout : RenderReply::Kind::crash;
        reply.message = timedOut ? "no answer within " +
                                       std::to_string(static_cast<int>(timeoutSeconds)) +
                                       " s; the worker was killed"
                                 : "the worker died" + (reaped.empty() ? "" : ": " + reaped);
        reply.timeMs = waited * 1000.0;
        return reply;
    }
    reply.timeMs = h.timeMs;
    reply.message = text;
    reply.kind = h.kind == MessageKind::image || h.kind == MessageKind::floatImage
                     ? RenderReply::Kind::image
                 : h.kind == MessageKind::unsupported ? RenderReply::Kind::unsupported
                                                      : RenderReply::Kind::error;
    return reply;
}

}  // namespace shadecheck
