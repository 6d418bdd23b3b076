// What `shadecheck stress` counts from a run's rows (stress_summary.h).
#include <gtest/gtest.h>

#include <sstream>

#include "band.h"
#include "stress_summary.h"

namespace shadecheck {
namespace {

CaseResult row(const std::string& id, const std::string& backend, Status s,
               const std::string& reason = "") {
    CaseResult r;
    r.caseId = id;
    r.backend = backend;
    r.path = "glsl";
    r.status = s;
    r.reason = reason;
    return r;
}

TEST(StressSummary, CountsRowsPassesSkipsAndDivergencesByCauseAndFamily) {
    const std::vector<StressScene> scenes = {stressScene(1, 1, {}), stressScene(1, 6, {})};
    const std::string grazing = scenes[0].id, nearPlane = scenes[1].id;
    RunReport report;
    report.results.push_back(row(grazing, "reference", Status::pass));
    report.results.push_back(row(grazing, "gl-x", Status::skip, "a shininess above 128"));
    CaseResult outside = row(nearPlane, "gl-x", Status::fail, "3 of 9 pixels outside the band");
    outside.judgement.pixelsOutsideBand = 3;
    outside.judgement.worst.cause = Cause::coverage;
    report.results.push_back(outside);
    report.results.push_back(row(nearPlane, "vk-y", Status::crash, "SIGSEGV"));
    report.results.push_back(row(grazing, "vk-y", Status::skip, "a shininess above 128"));
    report.skippedBackends.push_back({"gl-z", "no display"});

    const StressSummary s = summarizeStress(report, scenes);
    ASSERT_EQ(s.backends.size(), 3u);
    EXPECT_EQ(s.backends[0].name, "reference");
    EXPECT_EQ(s.backends[0].passes, 1u);
    EXPECT_EQ(s.backends[1].name, "gl-x");
    EXPECT_EQ(s.backends[1].rows, 2u);
    EXPECT_EQ(s.backends[1].skips, 1u);
    EXPECT_EQ(s.backends[1].divergences, 1u);
    ASSERT_EQ(s.backends[1].byCause.size(), 1u);
    EXPECT_EQ(s.backends[1].byCause[0], (std::pair<std::string, std::size_t>{"coverage", 1}));
    EXPECT_EQ(s.backends[2].byCause[0], (std::pair<std::string, std::size_t>{"crash", 1}));
    ASSERT_EQ(s.divergencesByFamily.size(), 1u);
    EXPECT_EQ(s.divergencesByFamily[0], (std::pair<std::string, std::size_t>{"near_plane", 2}));
    ASSERT_EQ(s.skips.size(), 2u);
    EXPECT_EQ(s.skips[0].reason, "a shininess above 128");
    EXPECT_EQ(s.skips[0].count, 2u);
    EXPECT_EQ(s.skips[0].rows, (std::vector<std::string>{"gl-x glsl", "vk-y glsl"}));
    EXPECT_EQ(s.skips[1].reason, "not started: no display");
    EXPECT_EQ(s.skips[1].rows, (std::vector<std::string>{"gl-z"}));
    EXPECT_TRUE(s.nonFinite.empty());
}

// A row the judge refused because the band is not finite (judge.h) is named, with its scene.
TEST(StressSummary, ARowWithANonFiniteReferenceIsReported) {
    RunReport report;
    NonFiniteValue v;
    v.x = 4;
    v.y = 9;
    v.plane = "hi";
    v.value = std::numeric_limits<float>::infinity();
    report.results.push_back(row("s1_0002_tiny", "gl-x", Status::fail, describe(v)));
    const StressSummary s = summarizeStress(report, {stressScene(1, 2, {})});
    ASSERT_EQ(s.nonFinite.size(), 1u);
    EXPECT_EQ(s.nonFinite[0],
              "s1_0002_tiny gl-x glsl: the reference is not finite: hi of "
              "channel R at pixel (4, 9) is inf");
    EXPECT_EQ(s.backends[0].byCause[0].first, "error");
    std::ostringstream out;
    printStressSummary(s, 1, out);
    EXPECT_NE(out.str().find("NOT FINITE: s1_0002_tiny"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace shadecheck
