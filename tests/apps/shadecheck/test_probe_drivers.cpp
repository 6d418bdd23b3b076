// The probes on one real driver (SHADECHECK_PROBE_BACKEND, set per ctest entry): every probe
// is measured on every path (or skipped with its reason), every figure is sane, and the band
// of the driver's advertised profile covers what was measured. A backend that cannot start
// on this machine is skipped, not failed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "probe.h"

namespace shadecheck {
namespace {

TEST(ProbeDriver, TheBandCoversWhatWasMeasured) {
    const char* name = std::getenv("SHADECHECK_PROBE_BACKEND");
    if (!name || !*name) GTEST_SKIP() << "SHADECHECK_PROBE_BACKEND names no backend";
    ProbeRun run = runProbes({name}, 120.0);
    if (!run.skipped.empty()) GTEST_SKIP() << name << " cannot start: " << run.skipped[0].second;
    ASSERT_EQ(run.backends.size(), 1u);
    const PrecisionProfile& advertised = run.backends[0].precision;
    int measured = 0;
    for (const ProbeRow& r : run.rows) {
        const std::string where = r.backend + " " + r.path + " " + r.probe;
        if (r.status == "skip") {
            EXPECT_FALSE(r.message.empty()) << where;
            continue;
        }
        ASSERT_EQ(r.status, "measured") << where << ": " << r.message;
        ++measured;
        const ProbeFigure& f = r.figure;
        EXPECT_GT(f.samples, 0) << where;
        EXPECT_TRUE(f.covered) << where << ": " << f.outsideBand << " of " << f.samples
                               << " samples outside the band, by up to " << f.beyondBand << " "
                               << f.unit;
        // Sane figures: what a working implementation of each operation gives.
        if (r.probe == "filter.linear.constant") {
            EXPECT_LT(f.maxError, 1e-3) << where << ": four equal texels give c/255";
        } else if (r.kind == "filter-nearest") {
            EXPECT_LT(f.maxError, 1e-3) << where << ": NEAREST returns a texel unchanged";
        } else if (r.kind == "filter-linear") {
            EXPECT_LT(f.maxError, 2.0) << where;
            EXPECT_LT(f.rmsError, 0.6) << where;
        } else if (r.kind == "subpixel") {
            EXPECT_GE(f.maxError, advertised.subpixelBits) << where;
            EXPECT_LE(f.maxError, kMaxSubpixelStep) << where;
        } else if (r.probe == "depth.constant") {
            EXPECT_LT(f.maxError, 1.0) << where << ": constant depth interpolates exactly";
        } else if (r.kind == "depth") {
            EXPECT_LT(f.maxError, 16.0) << where;
        } else if (r.kind == "lighting") {
            EXPECT_LT(f.maxError, 0.5) << where << ": float32 lighting is within half an LSB";
            // The target really is float: lit values are not all whole 8-bit steps.
            EXPECT_LT(f.onGrid, 0.5) << where;
        }
    }
    EXPECT_GE(measured, 11) << "every probe measured on at least one path";
}

}  // namespace
}  // namespace shadecheck
