// probe.json and the probe section: every field, rows that were not measured, escaping.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "probe_report.h"

namespace shadecheck {
namespace {

ProbeRun sampleRun() {
    ProbeRun run;
    BackendInfo b;
    b.name = "gl-<b>test</b>";
    b.renderer = "renderer & co";
    b.paths = {"glsl"};
    b.precision.subpixelBits = 4;
    b.precision.provokingVertex = PrecisionProfile::ProvokingVertex::first;
    b.precision.reasons.subpixel = "because <i>";
    run.backends.push_back(b);
    run.skipped.emplace_back("vk-none", "no device <here>");
    ProbeRow measured{
        "filter.linear.aligned", "filter-linear", "LINEAR", b.name, "glsl", "measured", "", {}};
    measured.figure.unit = "LSB";
    measured.figure.samples = 100;
    measured.figure.maxError = 1.25;
    measured.figure.rmsError = 0.375;
    measured.figure.onGrid = 1.0;
    measured.figure.bandAllows = 2.0;
    measured.figure.outsideBand = 0;
    measured.figure.outsideWeightsBand = 3;
    measured.figure.beyondWeightsBand = 0.5;
    measured.figure.covered = true;
    ProbeRow crashed{
        "depth.plane", "depth", "a plane", b.name, "glsl", "crash", "killed by signal 11 <x>", {}};
    run.rows = {measured, crashed};
    return run;
}

TEST(ProbeJson, CarriesTheProfileTheFiguresAndTheRowsThatWereNotMeasured) {
    const nlohmann::json j = nlohmann::json::parse(probeJson(sampleRun()));
    EXPECT_EQ(j["schema"], 1);
    EXPECT_EQ(j["backends"][0]["precision"]["subpixel_bits"], 4);
    EXPECT_EQ(j["backends"][0]["precision"]["provoking_vertex"], "first");
    EXPECT_EQ(j["skipped_backends"][0]["reason"], "no device <here>");
    const auto& m = j["probes"][0];
    EXPECT_EQ(m["max_error"], 1.25);
    EXPECT_EQ(m["rms_error"], 0.375);
    EXPECT_EQ(m["on_grid"], 1.0);
    EXPECT_EQ(m["outside_band"], 0);
    EXPECT_EQ(m["outside_weights_band"], 3);
    EXPECT_EQ(m["beyond_weights_band"], 0.5);
    EXPECT_EQ(m["covered"], true);
    const auto& c = j["probes"][1];
    EXPECT_EQ(c["status"], "crash");
    EXPECT_FALSE(c.contains("max_error"));  // no figures where nothing was measured
}

TEST(ProbeHtml, EscapesDriverStringsAndShowsEachRow) {
    const std::string html = probePageHtml(sampleRun());
    EXPECT_EQ(html.find("<b>test</b>"), std::string::npos);
    EXPECT_NE(html.find("gl-&lt;b&gt;test&lt;/b&gt;"), std::string::npos);
    EXPECT_NE(html.find("renderer &amp; co"), std::string::npos);
    EXPECT_NE(html.find("killed by signal 11 &lt;x&gt;"), std::string::npos);
    EXPECT_NE(html.find("no device &lt;here&gt;"), std::string::npos);
    EXPECT_NE(html.find("provoking vertex first"), std::string::npos);
    EXPECT_NE(html.find(">1.25<"), std::string::npos);
}

TEST(ProbesCovered, AnUncoveredFigureOrACrashIsNotCoveredAndASkipIs) {
    ProbeRun run = sampleRun();
    EXPECT_FALSE(probesCovered(run));  // the crash
    run.rows[1].status = "skip";
    EXPECT_TRUE(probesCovered(run));
    run.rows[0].figure.covered = false;
    EXPECT_FALSE(probesCovered(run));
}

}  // namespace
}  // namespace shadecheck
