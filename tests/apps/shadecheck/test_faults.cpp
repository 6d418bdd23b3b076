// A driver's worst behaviour, on demand (fault_backend.h): every fault gets the status
// docs/harness.md gives it, costs its own row only, and the worker comes back.
#include <gtest/gtest.h>

#include <chrono>

#include "fault_backend.h"
#include "probe.h"
#include "run_fixture.h"
#include "worker.h"

namespace shadecheck::harness_test {
namespace {

using Faults = RunFixture;

TEST_F(Faults, EveryFaultGetsItsStatusAndCostsOnlyItsRow) {
    FaultPlan plan;
    plan.byCase = {{"b_segfault", Fault::segfault},
                   {"d_abort", Fault::abort},
                   {"f_hang", Fault::hang},
                   {"h_error", Fault::error},
                   {"j_wrong_size", Fault::wrongSize},
                   {"l_garbage", Fault::garbage}};
    // A fine case before the first fault and after each one.
    for (const char* id :
         {"a_fine", "b_segfault", "c_fine", "d_abort", "e_fine", "f_hang", "g_fine", "h_error",
          "i_fine", "j_wrong_size", "k_fine", "l_garbage", "m_fine"})
        writeCase(std::string(id) + ".toml", quadCase(id));
    RunOptions o = options({"faulty"});
    o.makeBackend = faultyFactory(plan);
    o.timeoutSeconds = 0.5;
    EXPECT_EQ(run(o), 1) << out_.str() << err_.str();
    RunReport r = results();
    ASSERT_EQ(r.results.size(), 13u) << out_.str() << err_.str();

    for (const char* fine : {"a_fine", "c_fine", "e_fine", "g_fine", "i_fine", "k_fine", "m_fine"})
        if (const CaseResult* c = row(r, fine, "faulty")) {
            EXPECT_EQ(c->status, Status::pass) << fine << ": " << c->reason;
        }
    struct Expected {
        const char* id;
        Status status;
        const char* reason;  // found in the row's reason
    };
    for (const Expected& e : {Expected{"b_segfault", Status::crash, "signal 11"},
                              {"d_abort", Status::crash, "signal 6"},
                              {"f_hang", Status::timeout, "no answer within"},
                              {"h_error", Status::fail, "render failed: the driver said no"},
                              {"j_wrong_size", Status::fail, "the driver's image is 9x9"},
                              {"l_garbage", Status::fail, ""}})
        if (const CaseResult* c = row(r, e.id, "faulty")) {
            EXPECT_EQ(c->status, e.status) << e.id << ": " << c->reason;
            EXPECT_NE(c->reason.find(e.reason), std::string::npos) << e.id << ": " << c->reason;
        }
    // Garbage is judged, pixel by pixel: every one of the 8x8 lies outside the band.
    if (const CaseResult* garbage = row(r, "l_garbage", "faulty")) {
        EXPECT_EQ(garbage->judgement.pixelsOutsideBand, 64);
    }
}

// A worker that dies between cases (killed while idle) is replaced before the next
// request: the next case is drawn, not reported as a crash (issue 14, finding 10).
TEST(FaultWorker, AWorkerKilledWhileIdleIsNotBlamedOnTheNextCase) {
    std::vector<PreparedCase> cases(2);
    for (PreparedCase& pc : cases) {
        pc.c.width = 4;
        pc.c.height = 2;
    }
    cases[0].c.id = "dies_when_idle";
    cases[1].c.id = "fine";
    FaultPlan plan;
    plan.byCase = {{"dies_when_idle", Fault::dieWhenIdle}};
    auto w = BackendWorker::start("faulty", faultyFactory(plan), cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    RenderReply first = (*w)->render({0, "cpu"}, 10.0);
    EXPECT_EQ(first.kind, RenderReply::Kind::image) << first.message;
    usleep(300'000);  // the child kills itself 50 ms after its answer, while idle
    RenderReply next = (*w)->render({1, "cpu"}, 10.0);
    EXPECT_EQ(next.kind, RenderReply::Kind::image) << next.message;
    EXPECT_EQ((*w)->render({1, "cpu"}, 10.0).kind, RenderReply::Kind::image);
}

// The start-up limit and the per-case timeout are two limits: a backend slower to start
// than a case may take still starts (and its rows pass), and one slower than the start-up
// limit is a backend that could not start, not a case's timeout.
TEST_F(Faults, TheFirstStartHasTheStartUpLimitNotTheCaseTimeout) {
    writeCase("a.toml", quadCase("a"));
    writeCase("b.toml", quadCase("b"));
    FaultPlan plan;
    plan.startSeconds = 0.4;
    RunOptions o = options({"faulty"});
    o.makeBackend = faultyFactory(plan);
    o.timeoutSeconds = 0.2;
    EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
    RunReport r = results();
    ASSERT_EQ(r.results.size(), 2u);
    for (const CaseResult& row : r.results) EXPECT_EQ(row.status, Status::pass) << row.reason;

    std::vector<PreparedCase> cases(1);
    auto t0 = std::chrono::steady_clock::now();
    auto w = BackendWorker::start("faulty", faultyFactory(plan), cases, 0.1);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(formatError(w.error()).find("did not start within"), std::string::npos)
        << formatError(w.error());
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.35);
}

// A float target that returns NaN measures nothing: no probe is covered by NaN (a NaN
// compares false with both bounds of a band, so an unguarded check lets it through).
TEST(FaultWorker, NaNFromAFloatTargetCoversNoProbe) {
    FaultPlan plan;
    plan.otherwise = Fault::nan;
    ProbeRun run = runProbes({"faulty"}, 10.0, faultyFactory(plan));
    ASSERT_TRUE(run.skipped.empty());
    ASSERT_FALSE(run.rows.empty());
    for (const ProbeRow& row : run.rows) {
        EXPECT_TRUE(row.status == "measured" || row.status == "error")
            << row.probe << ": " << row.status << " " << row.message;
        EXPECT_FALSE(row.status == "measured" && row.figure.covered)
            << row.probe << " is covered by an image of NaN";
    }
    EXPECT_FALSE(probesCovered(run));
}

}  // namespace
}  // namespace shadecheck::harness_test
