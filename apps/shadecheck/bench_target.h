// f. The torus issue 13's targets name: the catalogue's lit, MODULATE-textured torus
// (texture/modulate_lit_torus.toml) with 256 x 256 segments (131072 triangles) at
// 1024 x 1024: the reference's nominal image, alone and with its band, against each driver's
// render of the same case, in process, side by side (docs/bench.md).
#pragma once

#include <optional>
#include <string>

#include "bench_studies.h"

namespace shadecheck {

struct TargetPlan {
    std::optional<Case> c;  // absent where the case file could not be read
    std::string failure;    // why
    std::size_t job = 0;
};
// --quick: 64 x 64 segments at 256 x 256.
TargetPlan planTarget(const BenchSettings& s, DriverJobs& jobs);
BenchStudy finishTarget(const TargetPlan& p, const BenchSettings& s, const DriverJobs& jobs);

}  // namespace shadecheck
