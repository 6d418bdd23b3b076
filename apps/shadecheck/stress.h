// `shadecheck stress`: seeded random and extreme scenes (stress_scenes.h) written as case
// files and run through the ordinary harness (run.h) on the reference and the drivers, so
// every divergence is judged, explained and shown in the run's report like a catalogue
// case's; the reference must stay finite (docs/stress.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "worker.h"

namespace shadecheck {

struct StressOptions {
    std::uint64_t seed = 1;
    std::size_t count = 30;
    // The drivers; the reference is run first in any case (every scene gets a row judged by
    // the reference's band, so a band that is not finite is found even where every driver
    // skips the scene).
    std::vector<std::string> backends;
    std::string outDir = "shadecheck-stress";  // the run; its scenes go to stressCasesFolder
    std::size_t jobs = 1;
    double timeoutSeconds = 60.0;  // per scene and backend
    // The catalogue: its PNG files are copied for the scenes to texture with. Empty: none.
    std::string textureSource;
    BackendFactory makeBackend = createBackend;
};

// `outDir` + ".cases": beside the run folder, which the run replaces whole.
std::string stressCasesFolder(const std::string& outDir);

// 0: the harness worked and the reference stayed finite, whatever the drivers did; 1: a
// reference value that is not finite, or an internal error; 2: bad input, or a scene the
// parser rejects (a bug of the generator, reported with the parser's file:line:col).
int stressCommand(const StressOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck
