// A driver's part of `shadecheck bench`: the backend created with the factory (createBackend)
// and its render() calls timed, in a child process forked from the bench for each driver,
// since Mesa loads one Gallium driver per process (osmesa_backend.h): llvmpipe and
// softpipe cannot be measured in one. Not the run's worker protocol: the child times the
// calls itself and hands back times and images through a file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend_info.h"
#include "case.h"
#include "image.h"

namespace shadecheck {

struct RenderJob {
    const Case* c = nullptr;
    // The path to draw on; empty: the first of the backend's paths that can express the case.
    std::string path;
    int repetitions = 1;     // timed renders, after one that is not timed (shaders, caches)
    bool keepImage = false;  // hand back the image (the last render's)
    bool warmUp = true;      // one render before the timed ones; without, the first is timed
};

struct JobResult {
    bool drawn = false;
    std::string failure;  // why not, where not drawn
    std::string path;
    std::vector<double> timesMs;  // one per repetition, of render() alone
    std::optional<Image> image;
};

struct DriverRun {
    std::string backend;
    std::optional<BackendInfo> info;  // none: it did not start (startFailure says why)
    std::string startFailure;
    std::vector<JobResult> results;  // by job
};

// The jobs drawn by backend `name` in a forked child, one after the other; a child that
// crashes or takes longer than timeoutSeconds leaves the jobs it did not finish undrawn,
// with the reason. `scratchFile` carries the results back and is removed.
DriverRun measureDriver(const std::string& name, const std::vector<RenderJob>& jobs,
                        const std::string& scratchFile, double timeoutSeconds);

}  // namespace shadecheck
