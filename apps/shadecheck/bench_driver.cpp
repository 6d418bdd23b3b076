#include "bench_driver.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "backend.h"
#include "backend_info_json.h"

namespace shadecheck {
namespace {

// The scratch file: a sequence of records, each a length-prefixed string or number.
void putU64(std::ostream& o, std::uint64_t v) {
    o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
void putString(std::ostream& o, const std::string& s) {
    putU64(o, s.size());
    o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
void putDouble(std::ostream& o, double v) {
    o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
bool getU64(std::istream& i, std::uint64_t& v) {
    return static_cast<bool>(i.read(reinterpret_cast<char*>(&v), sizeof v));
}
bool getString(std::istream& i, std::string& s) {
    std::uint64_t n = 0;
    if (!getU64(i, n) || n > (std::uint64_t{1} << 32)) return false;
    s.resize(n);
    return static_cast<bool>(i.read(s.data(), static_cast<std::streamsize>(n)));
}
bool getDouble(std::istream& i, double& v) {
    return static_cast<bool>(i.read(reinterpret_cast<char*>(&v), sizeof v));
}

// The first of the backend's paths that can express c, or why none can.
std::string choosePath(const Backend& b, const Case& c, std::string& why) {
    for (const std::string& p : b.describe().paths) {
        std::optional<std::string> reason = b.unsupportedReason(c, p);
        if (!reason) return p;
        why += (why.empty() ? "" : "; ") + p + ": " + *reason;
    }
    return "";
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// The child's work: start the backend, draw every job, write each result as it is done
// (flushed, so that a crash later leaves the earlier ones).
void child(const std::string& name, const std::vector<RenderJob>& jobs, const std::string& file) {
    std::ofstream o(file, std::ios::binary);
    Result<std::unique_ptr<Backend>> backend = createBackend(name);
    if (!backend) {
        o.put(0);
        putString(o, formatError(backend.error()));
        return;
    }
    o.put(1);
    putString(o, backendInfoToJson((*backend)->describe()).dump());
    o.flush();
    for (const RenderJob& job : jobs) {
        std::string why, vetoes;
        std::string path = job.path.empty() ? choosePath(**backend, *job.c, vetoes) : job.path;
        if (path.empty()) why = vetoes.empty() ? name + " has no path" : vetoes;
        if (!job.path.empty())
            if (std::optional<std::string> r = (*backend)->unsupportedReason(*job.c, path))
                why = *r;
        std::vector<double> times;
        std::optional<Image> image;
        if (!path.empty() && why.empty()) {
            const SceneGeometry geometry = buildGeometry(*job.c);
            const int first = job.warmUp ? 0 : 1;
            for (int k = first; k <= job.repetitions && why.empty(); ++k) {
                auto start = std::chrono::steady_clock::now();
                Result<Image> drawn = (*backend)->render(*job.c, geometry, path);
                double ms = msSince(start);
                if (!drawn) {
                    why = formatError(drawn.error());
                } else {
                    if (k > 0) times.push_back(ms);  // a warm-up render is not timed
                    if (k == job.repetitions && job.keepImage) image = std::move(*drawn);
                }
            }
        }
        o.put(why.empty() ? 1 : 0);
        putString(o, why.empty() ? path : why);
        putU64(o, times.size());
        for (double t : times) putDouble(o, t);
        putU64(o, image ? static_cast<std::uint64_t>(image->width) : 0);
        putU64(o, image ? static_cast<std::uint64_t>(image->height) : 0);
        if (image)
            o.write(reinterpret_cast<const char*>(image->rgba.data()),
                    static_cast<std::streamsize>(image->rgba.size()));
        o.flush();
    }
}

DriverRun readBack(const std::string& name, const std::vector<RenderJob>& jobs,
                   const std::string& file, const std::string& ending) {
    DriverRun run;
    run.backend = name;
    std::ifstream in(file, std::ios::binary);
    int started = in.get();
    std::string text;
    if (started < 0 || !getString(in, text)) {
        run.startFailure = name + " " + ending + " before it started";
        return run;
    }
    if (started == 0) {
        run.startFailure = text;
        return run;
    }
    Result<BackendInfo> info =
        backendInfoFromJson(nlohmann::ordered_json::parse(text, nullptr, false));
    if (!info) {
        run.startFailure = formatError(info.error());
        return run;
    }
    run.info = *info;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        JobResult r;
        int drawn = in.get();
        std::uint64_t n = 0, w = 0, h = 0;
        bool ok = drawn >= 0 && getString(in, text) && getU64(in, n) && n < 1000000;
        for (std::uint64_t k = 0; ok && k < n; ++k) {
            double t = 0.0;
            ok = getDouble(in, t);
            r.timesMs.push_back(t);
        }
        ok = ok && getU64(in, w) && getU64(in, h) && w <= 65536 && h <= 65536;
        if (ok && w > 0 && h > 0) {
            Image image(static_cast<int>(w), static_cast<int>(h));
            ok = static_cast<bool>(in.read(reinterpret_cast<char*>(image.rgba.data()),
                                           static_cast<std::streamsize>(image.rgba.size())));
            r.image = std::move(image);
        }
        if (!ok) {
            r = JobResult{};
            r.failure = name + " " + ending + " before drawing this";
        } else {
            r.drawn = drawn == 1;
            (r.drawn ? r.path : r.failure) = text;
        }
        run.results.push_back(std::move(r));
    }
    return run;
}

}  // namespace

DriverRun measureDriver(const std::string& name, const std::vector<RenderJob>& jobs,
                        const std::string& scratchFile, double timeoutSeconds) {
    std::cout.flush();  // a forked child must not inherit unwritten output
    std::cerr.flush();
    std::error_code ec;
    std::filesystem::remove(scratchFile, ec);
    pid_t pid = fork();
    if (pid < 0) {
        DriverRun run;
        run.backend = name;
        run.startFailure = "fork failed";
        return run;
    }
    if (pid == 0) {
        child(name, jobs, scratchFile);
        _exit(0);
    }
    // Wait, up to the limit, then end the child.
    auto start = std::chrono::steady_clock::now();
    int status = 0;
    std::string ending = "crashed";
    while (true) {
        pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (msSince(start) > 1000.0 * timeoutSeconds) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            ending = "timed out";
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    DriverRun run = readBack(name, jobs, scratchFile, ending);
    std::filesystem::remove(scratchFile, ec);
    return run;
}

}  // namespace shadecheck
