#include "results_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "sample_report.h"

namespace shadecheck {
namespace {

using Json = nlohmann::json;
using shadecheck::testing::sampleReport;

std::set<std::string> keys(const Json& object) {
    std::set<std::string> names;
    for (const auto& item : object.items()) names.insert(item.key());
    return names;
}

Json parsed(const RunReport& report) {
    Json doc = Json::parse(resultsJson(report), nullptr, /*allow_exceptions=*/false);
    EXPECT_FALSE(doc.is_discarded());
    return doc;
}

TEST(ResultsJson, HasEverySchemaOneTopLevelField) {
    Json doc = parsed(sampleReport());
    EXPECT_EQ(keys(doc),
              (std::set<std::string>{"schema", "tool_version", "heatmap_scale_lsb",
                                     "band_width_scale_lsb", "backends", "skipped_backends",
                                     "case_errors", "results", "artefacts", "driver_differences"}));
    EXPECT_EQ(doc["schema"], 1);
    EXPECT_EQ(doc["tool_version"], "0.1.0-test");
    EXPECT_EQ(doc["heatmap_scale_lsb"], 4.0);
}

TEST(ResultsJson, BackendsCarryTheirPrecisionProfileAndItsReason) {
    Json doc = parsed(sampleReport());
    ASSERT_EQ(doc["backends"].size(), 2u);
    const Json& gl = doc["backends"][0];
    EXPECT_EQ(keys(gl),
              (std::set<std::string>{"name", "api", "driver", "renderer", "version", "precision",
                                     "precision_reason", "precision_reasons", "paths"}));
    EXPECT_EQ(gl["name"], "gl-llvmpipe");
    EXPECT_EQ(gl["api"], "opengl");
    EXPECT_EQ(gl["driver"], "llvmpipe");
    EXPECT_EQ(gl["renderer"], "llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(gl["version"], "4.5 (Compatibility Profile) Mesa 22.3.6");
    // Each number with its reason, one clause each; a number without a reason is left out.
    EXPECT_EQ(gl["precision_reason"],
              "subpixel bits 8: Mesa llvmpipe (documented); filtered value bits 8: the format's");
    EXPECT_EQ(gl["precision_reasons"]["subpixel_bits"], "Mesa llvmpipe (documented)");
    EXPECT_EQ(gl["precision_reasons"]["filtered_value_bits"], "the format's");
    EXPECT_EQ(gl["precision_reasons"]["color_bits"], "");
    EXPECT_EQ(keys(gl["precision_reasons"]),
              (std::set<std::string>{"subpixel_bits", "subtexel_bits", "filtered_value_bits",
                                     "color_bits", "relative_error", "provoking_vertex"}));
    EXPECT_EQ(keys(gl["precision"]),
              (std::set<std::string>{"subpixel_bits", "subtexel_bits", "filtered_value_bits",
                                     "color_bits", "relative_error", "provoking_vertex"}));
    EXPECT_EQ(gl["precision"]["filtered_value_bits"], 8);
    EXPECT_EQ(gl["precision"]["provoking_vertex"], "last");
    const Json& vk = doc["backends"][1];
    EXPECT_EQ(vk["name"], "vk-lavapipe");
    EXPECT_EQ(vk["renderer"], "llvmpipe <LLVM> & co");  // JSON needs no markup escaping
    EXPECT_EQ(vk["precision"]["subpixel_bits"], 4);
    EXPECT_EQ(vk["precision"]["subtexel_bits"], 6);
    EXPECT_EQ(vk["precision"]["color_bits"], 8);
    EXPECT_EQ(vk["precision"]["relative_error"], 2e-5);
    EXPECT_EQ(vk["precision"]["provoking_vertex"], "first");
}

TEST(ResultsJson, DriverDifferencesSeparateWhatBothBandsAllowFromWhatOneDoesNot) {
    Json doc = parsed(sampleReport());
    ASSERT_EQ(doc["driver_differences"].size(), 1u);
    const Json& d = doc["driver_differences"][0];
    EXPECT_EQ(keys(d), (std::set<std::string>{"case", "a", "b", "pixels_differing", "stats",
                                              "within_bands", "outside_band"}));
    EXPECT_EQ(d["pixels_differing"], 17);
    EXPECT_EQ(d["stats"]["max_lsb"], 255.0);
    EXPECT_EQ(d["within_bands"],
              (Json{{{"cause", "none"}, {"pixels", 2}, {"max_lsb", 1.0}},
                    {{"cause", causeName(Cause::coverage)}, {"pixels", 12}, {"max_lsb", 255.0}}}));
    EXPECT_EQ(d["outside_band"], (Json{{"max_lsb", 3.0},
                                       {"mean_lsb", 2.5},
                                       {"p99_lsb", 3.0},
                                       {"pixels", 3},
                                       {"worst", {{"x", 5}, {"y", 6}, {"outside", "b"}}}}));
    // No pixel outside a band: no worst pixel.
    RunReport report = sampleReport();
    report.driverDifferences[0].pixelsOutsideBand = 0;
    report.driverDifferences[0].worstX = report.driverDifferences[0].worstY = -1;
    EXPECT_FALSE(parsed(report)["driver_differences"][0]["outside_band"].contains("worst"));
}

TEST(ResultsJson, SkippedBackendsAndCaseErrorsAreListed) {
    Json doc = parsed(sampleReport());
    ASSERT_EQ(doc["skipped_backends"].size(), 1u);
    EXPECT_EQ(doc["skipped_backends"][0],
              (Json{{"name", "gl-zink"}, {"reason", "EGL: no device with \"zink\" <here>"}}));
    ASSERT_EQ(doc["case_errors"].size(), 2u);
    EXPECT_EQ(doc["case_errors"][0], (Json{{"path", "cases/bad/oops.toml"},
                                           {"line", 3},
                                           {"column", 7},
                                           {"message", "unknown key 'colour'"}}));
    // No line or column where the problem is the whole file.
    EXPECT_EQ(keys(doc["case_errors"][1]), (std::set<std::string>{"path", "message"}));
}

TEST(ResultsJson, AComparedResultHasNumbersImagesAndTheWorstPixel) {
    RunReport report = sampleReport();
    Json doc = parsed(report);
    ASSERT_EQ(doc["results"].size(), report.results.size());
    const Json& r = doc["results"][1];
    EXPECT_EQ(keys(r), (std::set<std::string>{"case", "backend", "path", "status", "reason",
                                              "pixels", "pixels_outside_band", "max_error_lsb",
                                              "mean_error_lsb", "exact", "time_ms", "case_path",
                                              "summary", "images", "worst_pixel"}));
    EXPECT_EQ(r["case"], "lighting.spot.cutoff");
    EXPECT_EQ(r["backend"], "vk-lavapipe");
    EXPECT_EQ(r["path"], "glsl");
    EXPECT_EQ(r["status"], "fail");
    EXPECT_EQ(r["reason"], "3 pixels outside the band");
    EXPECT_EQ(r["pixels"], 4096);
    EXPECT_EQ(r["pixels_outside_band"], 3);
    EXPECT_EQ(r["max_error_lsb"], 7.25);
    EXPECT_EQ(r["mean_error_lsb"], 0.25);
    EXPECT_EQ(r["exact"], false);
    EXPECT_EQ(r["time_ms"], 12.5);
    EXPECT_EQ(r["case_path"], "cases/lighting.spot.cutoff.toml");
    EXPECT_EQ(r["summary"], "summary of lighting.spot.cutoff");
    EXPECT_EQ(r["images"],
              (Json{{"reference", "lighting.spot.cutoff/reference.png"},
                    {"driver", "lighting.spot.cutoff/vk-lavapipe.png"},
                    {"heatmap", "lighting.spot.cutoff/vk-lavapipe.heatmap.png"},
                    {"mask", "lighting.spot.cutoff/vk-lavapipe.mask.png"},
                    {"analytic", "lighting.spot.cutoff/analytic.png"},
                    {"band_width", "lighting.spot.cutoff/vk-lavapipe.band.png"},
                    {"zoom_reference", "lighting.spot.cutoff/vk-lavapipe.zoom-reference.png"},
                    {"zoom_driver", "lighting.spot.cutoff/vk-lavapipe.zoom-driver.png"},
                    {"zoom_heatmap", "lighting.spot.cutoff/vk-lavapipe.zoom-heatmap.png"},
                    {"error_exr", "lighting.spot.cutoff/vk-lavapipe.error.exr"}}));
    const Json& w = r["worst_pixel"];
    EXPECT_EQ(keys(w), (std::set<std::string>{"x", "y", "nominal", "lo", "hi", "driver",
                                              "error_lsb", "cause"}));
    EXPECT_EQ(w["x"], 10);
    EXPECT_EQ(w["y"], 20);
    // Floats are written as their shortest decimal form.
    EXPECT_EQ(w["nominal"], (Json{0.5, 0.25, 0.125, 1.0}));
    EXPECT_EQ(w["lo"], (Json{0.49, 0.24, 0.12, 1.0}));
    EXPECT_EQ(w["hi"], (Json{0.51, 0.26, 0.13, 1.0}));
    EXPECT_EQ(w["driver"], (Json{128, 64, 40, 255}));
    EXPECT_EQ(w["error_lsb"], 7.25);
    EXPECT_EQ(w["cause"], causeName(Cause::color));
}

TEST(ResultsJson, EveryStatusIsSpelledAsTheSchemaSays) {
    Json doc = parsed(sampleReport());
    std::vector<std::string> statuses;
    for (const Json& r : doc["results"]) statuses.push_back(r["status"]);
    EXPECT_EQ(statuses,
              (std::vector<std::string>{"pass", "fail", "skip", "fail", "skip", "crash",
                                        "expected-fail", "unexpected-pass", "timeout", "flake"}));
}

TEST(ResultsJson, AResultThatWasNotComparedHasNoImagesAndNoWorstPixel) {
    Json doc = parsed(sampleReport());
    const Json& skip = doc["results"][2];
    EXPECT_EQ(skip["status"], "skip");
    EXPECT_EQ(skip["reason"], "EGL: no device");
    EXPECT_EQ(skip["pixels"], 0);
    EXPECT_EQ(skip["exact"], false);
    EXPECT_FALSE(skip.contains("images"));
    EXPECT_FALSE(skip.contains("worst_pixel"));
}

TEST(ResultsJson, OnlyTheImagesThatExistAreNamed) {
    RunReport report = sampleReport();
    CaseResult& r = report.results[0];
    for (std::string* image : {&r.heatmapImage, &r.maskImage, &r.analyticImage, &r.bandWidthImage,
                               &r.zoomReferenceImage, &r.zoomDriverImage, &r.zoomHeatmapImage})
        image->clear();
    Json doc = parsed(report);
    EXPECT_EQ(keys(doc["results"][0]["images"]),
              (std::set<std::string>{"reference", "driver", "error_exr"}));
}

// An artefact row states only what was compared: a source that cannot draw one of the
// views has no differences at all, and a case without an analytic truth (a texture) has
// none from the truth, rather than zeros that read as agreement.
TEST(ResultsJson, AnArtefactRowHasOnlyTheDifferencesThatWereComputed) {
    RunReport report = sampleReport();
    InterpolationArtefacts textured = report.artefacts[0];
    textured.caseId = "texture.torus";
    textured.truthImage.clear();
    textured.gouraudTruth = {};
    textured.phongTruth = {};
    textured.gouraudTruthRegions.reset();
    report.artefacts.push_back(textured);
    Json doc = parsed(report);
    const Json& withTruth = doc["artefacts"][0];
    EXPECT_EQ(keys(withTruth),
              (std::set<std::string>{"case", "source", "images", "gouraud_phong", "gouraud_truth",
                                     "phong_truth", "highlight_energy_lost"}));
    EXPECT_EQ(withTruth["gouraud_truth"]["max_lsb"], 13.5);
    const Json& notExpressible = doc["artefacts"][1];
    EXPECT_EQ(keys(notExpressible),
              (std::set<std::string>{"case", "source", "not_expressible", "images"}));
    EXPECT_TRUE(notExpressible["images"].empty());
    const Json& withoutTruth = doc["artefacts"][2];
    EXPECT_EQ(keys(withoutTruth),
              (std::set<std::string>{"case", "source", "images", "gouraud_phong",
                                     "highlight_energy_lost"}));
    EXPECT_EQ(keys(withoutTruth["images"]), (std::set<std::string>{"gouraud", "phong"}));
    EXPECT_EQ(withoutTruth["gouraud_phong"]["max_lsb"], 12.5);
    // Read back, the row is the same: what is absent reads as not computed.
    Result<RunReport> read = parseResultsJson(resultsJson(report));
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(resultsJson(*read), resultsJson(report));
    EXPECT_TRUE(read->artefacts[2].truthImage.empty());
}

TEST(ResultsJson, NumbersThatAreNotFiniteAreNull) {
    RunReport report = sampleReport();
    report.results[0].judgement.maxErrorLsb = std::numeric_limits<double>::infinity();
    report.results[0].judgement.worst.errorLsb = std::nanf("");
    Json doc = parsed(report);
    EXPECT_TRUE(doc["results"][0]["max_error_lsb"].is_null());
    EXPECT_TRUE(doc["results"][0]["worst_pixel"]["error_lsb"].is_null());
}

TEST(ResultsJson, TextThatIsNotUtf8IsReplacedNotThrown) {
    RunReport report = sampleReport();
    report.backends[0].renderer = "bad \xC3\x28 byte";
    Json doc = parsed(report);
    EXPECT_EQ(doc["backends"][0]["renderer"], "bad \xEF\xBF\xBD( byte");
}

TEST(ResultsJson, AnEmptyRunIsStillSchemaOne) {
    Json doc = parsed(RunReport{});
    EXPECT_EQ(doc["schema"], 1);
    EXPECT_TRUE(doc["backends"].is_array());
    EXPECT_TRUE(doc["results"].is_array());
    EXPECT_TRUE(doc["skipped_backends"].empty());
    EXPECT_TRUE(doc["case_errors"].empty());
}

TEST(ResultsJson, ReadsBackWhatItWrote) {
    RunReport report = sampleReport();
    Result<RunReport> read = parseResultsJson(resultsJson(report));
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(resultsJson(*read), resultsJson(report));
    ASSERT_EQ(read->results.size(), report.results.size());
    EXPECT_EQ(read->results[1].status, Status::fail);
    EXPECT_EQ(read->results[1].judgement.worst.cause, Cause::color);
    EXPECT_EQ(read->results[1].judgement.worst.lo[0], 0.49f);
    EXPECT_EQ(read->backends, report.backends);  // every field, by BackendInfo's ==
    EXPECT_EQ(read->backends[1].precision.filteredValueBits, 0);
    EXPECT_EQ(read->backends[1].precision.reasons.subpixel, "VkPhysicalDeviceLimits");
    EXPECT_EQ(read->skippedBackends[0].reason, report.skippedBackends[0].reason);
    ASSERT_EQ(read->artefacts.size(), report.artefacts.size());
    EXPECT_EQ(read->artefacts[1].notExpressible, report.artefacts[1].notExpressible);
    EXPECT_EQ(read->artefacts[0].gouraudPhong.p99Lsb, report.artefacts[0].gouraudPhong.p99Lsb);
    ASSERT_TRUE(read->artefacts[0].gouraudTruthRegions);
    EXPECT_FALSE(read->artefacts[0].phongTruthRegions);
    const CoverageSplit& split = *read->artefacts[0].gouraudTruthRegions;
    EXPECT_EQ(split.silhouette.pixels, 40u);
    EXPECT_EQ(split.silhouette.fractionOver1Lsb, 0.5);
    EXPECT_EQ(split.interior.maxLsb, 3.25);
    EXPECT_EQ(split.interior.meanLsb, 0.75);
    EXPECT_EQ(split.backgroundPixels, 1000u);
    ASSERT_EQ(read->driverDifferences.size(), report.driverDifferences.size());
    const DriverDifference &back = read->driverDifferences[0], &d = report.driverDifferences[0];
    EXPECT_EQ(back.pixelsDiffering, d.pixelsDiffering);
    ASSERT_EQ(back.withinBands.size(), 2u);
    EXPECT_EQ(back.withinBands[1].cause, Cause::coverage);
    EXPECT_EQ(back.withinBands[1].pixels, 12u);
    EXPECT_EQ(back.pixelsOutsideBand, 3u);
    EXPECT_EQ(back.outsideBand.meanLsb, 2.5);
    EXPECT_EQ(back.worstX, 5);
    EXPECT_EQ(back.worstY, 6);
    EXPECT_EQ(back.worstOutside, "b");
}

TEST(ResultsJson, ABaselineReasonAndAPerturbationAreWrittenOnlyWhereSetAndReadBack) {
    RunReport report = sampleReport();
    report.results[0].baseline = "baseline.txt:7: the driver rounds the filtered texel";
    report.results[1].perturbation = "objects.0.material.shininess 32 -> 33";
    Json doc = parsed(report);
    EXPECT_EQ(doc["results"][0]["baseline"], report.results[0].baseline);
    EXPECT_FALSE(doc["results"][0].contains("perturbation"));
    EXPECT_EQ(doc["results"][1]["perturbation"], report.results[1].perturbation);
    EXPECT_FALSE(doc["results"][1].contains("baseline"));
    Result<RunReport> read = parseResultsJson(resultsJson(report));
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->results[0].baseline, report.results[0].baseline);
    EXPECT_EQ(read->results[1].perturbation, report.results[1].perturbation);
}

// Each backend lists its paths in order, and they read back; a document without them (an
// older run) reads as a backend with none.
TEST(ResultsJson, BackendsListTheirPaths) {
    RunReport report = sampleReport();
    report.backends[0].paths = {"fixed-function", "glsl"};
    report.backends[1].paths = {"glsl"};
    Json doc = parsed(report);
    EXPECT_EQ(doc["backends"][0]["paths"], Json::array({"fixed-function", "glsl"}));
    EXPECT_EQ(doc["backends"][1]["paths"], Json::array({"glsl"}));
    Result<RunReport> read = parseResultsJson(resultsJson(report));
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->backends[0].paths, report.backends[0].paths);
    EXPECT_EQ(read->backends[1].paths, report.backends[1].paths);
    Result<RunReport> old =
        parseResultsJson(R"({"schema": 1, "backends": [{"name": "gl-x"}], "results": []})");
    ASSERT_TRUE(old.ok()) << old.error().message;
    EXPECT_TRUE(old->backends[0].paths.empty());
}

TEST(ResultsJson, ReadingNamesWhatIsWrong) {
    EXPECT_FALSE(parseResultsJson("{").ok());
    EXPECT_FALSE(parseResultsJson("[]").ok());
    EXPECT_FALSE(parseResultsJson(R"({"schema": 2, "backends": [], "results": []})").ok());
    Result<RunReport> badStatus = parseResultsJson(
        R"({"schema": 1, "backends": [], "results": [{"case": "a", "backend": "b",
            "status": "maybe"}]})");
    ASSERT_FALSE(badStatus.ok());
    EXPECT_NE(badStatus.error().message.find("results[0]"), std::string::npos);
    EXPECT_NE(badStatus.error().message.find("maybe"), std::string::npos);
    Result<RunReport> wrongType =
        parseResultsJson(R"({"schema": 1, "backends": [{"name": 3}], "results": []})");
    EXPECT_FALSE(wrongType.ok());
    Result<RunReport> minimal =
        parseResultsJson(R"({"schema": 1, "backends": [], "results": [{"case": "a",
                             "backend": "b", "status": "pass"}]})");
    ASSERT_TRUE(minimal.ok()) << minimal.error().message;
    EXPECT_EQ(minimal->results[0].caseId, "a");
}

TEST(ResultsJson, NumbersThatDoNotFitTheirFieldAreErrorsNotCasts) {
    // nlohmann would cast each of these with undefined behaviour (issue 14, finding 13).
    auto row = [](const std::string& fields) {
        return R"({"schema": 1, "backends": [], "results": [{"case": "a", "backend": "b",
                   "status": "fail", )" +
               fields + "}]}";
    };
    const std::string worst = R"("nominal": [0, 0, 0, 1], "lo": [0, 0, 0, 1], "hi": [0, 0, 0, 1],
                                 "driver": [0, 0, 0, 1])";
    for (const std::string& bad :
         {row(R"("pixels": 1e300)"), row(R"("pixels": -1)"), row(R"("pixels": 2.5)"),
          row(R"("pixels_outside_band": 18446744073709551616)"),
          row(R"("worst_pixel": {"x": 1e20, "y": 0, )" + worst + "}"),
          row(R"("worst_pixel": {"x": 0, "y": 2147483648, )" + worst + "}"),
          row(R"("worst_pixel": {"x": 0, "y": 0, "error_lsb": 1e300, )" + worst + "}"),
          row(R"("worst_pixel": {"x": 0, "y": 0, "nominal": [1e300, 0, 0, 1],
                 "lo": [0, 0, 0, 1], "hi": [0, 0, 0, 1], "driver": [0, 0, 0, 1]})")}) {
        Result<RunReport> r = parseResultsJson(bad);
        EXPECT_FALSE(r.ok()) << bad;
        if (!r.ok()) {
            EXPECT_NE(r.error().message.find("results[0]"), std::string::npos);
        }
    }
    Result<RunReport> fits = parseResultsJson(
        row(R"("pixels": 18446744073709551615, "worst_pixel": {"x": 2147483647, "y": 0, )" + worst +
            "}"));
    ASSERT_TRUE(fits.ok()) << fits.error().message;
    EXPECT_EQ(fits->results[0].judgement.pixels, 18446744073709551615u);
    EXPECT_EQ(fits->results[0].judgement.worst.x, 2147483647);
}

// Outside the rows too (found reviewing what fuzz_results_json reads; each a seed of it):
// the schema, a case error's line and column, and the pixel counts of an artefact's regions.
TEST(ResultsJson, NumbersOutsideTheRowsThatDoNotFitAreErrorsNotCasts) {
    Result<RunReport> schema =
        parseResultsJson(R"({"schema": 1e300, "backends": [], "results": []})");
    ASSERT_FALSE(schema.ok());
    EXPECT_EQ(schema.error().message, "not schema 1");
    auto doc = [](const std::string& fields) {
        return R"({"schema": 1, "backends": [], "results": [], )" + fields + "}";
    };
    auto regions = [](const std::string& silhouette, const std::string& background) {
        return R"("artefacts": [{"case": "c", "source": "reference", "gouraud_truth": {"regions":
                  {"silhouette": {"pixels": )" +
               silhouette + R"(}, "interior": {"pixels": 0}, "background_pixels": )" + background +
               "}}}]";
    };
    for (const std::string& bad :
         {doc(R"("case_errors": [{"path": "c.toml", "line": 1e300, "message": "m"}])"),
          doc(R"("case_errors": [{"path": "c.toml", "line": 1, "column": -3e9, "message": "m"}])"),
          doc(regions("-1e300", "0")), doc(regions("0", "1e20")), doc(regions("0.5", "0"))}) {
        Result<RunReport> r = parseResultsJson(bad);
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.error().message.find("must be an integer"), std::string::npos)
            << r.error().message;
    }
    Result<RunReport> fits = parseResultsJson(doc(
        R"("case_errors": [{"path": "c.toml", "line": 2147483647, "column": 3, "message": "m"}], )" +
        regions("18446744073709551615", "7")));
    ASSERT_TRUE(fits.ok()) << fits.error().message;
    EXPECT_EQ(fits->caseErrors[0].location->line, 2147483647);
    EXPECT_EQ(fits->artefacts[0].gouraudTruthRegions->silhouette.pixels, 18446744073709551615u);
    EXPECT_EQ(fits->artefacts[0].gouraudTruthRegions->backgroundPixels, 7u);
}

}  // namespace
}  // namespace shadecheck
