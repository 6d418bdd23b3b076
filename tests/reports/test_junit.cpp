#include "junit.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <map>
#include <regex>
#include <string>

#include "sample_report.h"

namespace shadecheck {
namespace {

using namespace shadecheck::testing;

struct Counts {
    int tests = 0, failures = 0, errors = 0, skipped = 0;
    bool operator==(const Counts&) const = default;
};
std::ostream& operator<<(std::ostream& out, const Counts& c) {
    return out << "tests " << c.tests << ", failures " << c.failures << ", errors " << c.errors
               << ", skipped " << c.skipped;
}

// The count attributes of every <testsuite> (by name) and of <testsuites> (as "").
std::map<std::string, Counts> countsIn(const std::string& xml) {
    std::map<std::string, Counts> counts;
    std::regex element(
        R"re(<(testsuites?) name="([^"]*)" tests="(\d+)" failures="(\d+)" errors="(\d+)" skipped="(\d+)")re");
    for (std::sregex_iterator it(xml.begin(), xml.end(), element), end; it != end; ++it) {
        const std::smatch& m = *it;
        std::string name = m[1] == "testsuites" ? "" : m[2].str();
        counts[name] = {std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5]), std::stoi(m[6])};
    }
    return counts;
}

TEST(Junit, CountsMatchTheResults) {
    RunReport report = sampleReport();
    std::map<std::string, Counts> expected;
    for (const CaseResult& r : report.results) {
        Counts& c = expected[r.backend];
        ++c.tests;
        c.failures += isUnexpected(r.status);
        c.skipped += r.status == Status::skip;
    }
    expected["case-files"] = {2, 2, 0, 0};
    Counts total;
    for (const auto& [name, c] : expected) {
        total.tests += c.tests, total.failures += c.failures, total.skipped += c.skipped;
    }
    expected[""] = total;

    std::string xml = junitXml(report);
    EXPECT_EQ(countsIn(xml), expected) << xml;
    // By hand, so that the loop above cannot hide a mistake in both.
    EXPECT_EQ(expected["gl-llvmpipe"], (Counts{5, 2, 0, 1}));
    EXPECT_EQ(expected["vk-lavapipe"], (Counts{4, 3, 0, 0}));
    EXPECT_EQ(expected["gl-zink"], (Counts{1, 0, 0, 1}));
    EXPECT_EQ(occurrences(xml, "<testcase "), 12u);
    EXPECT_EQ(occurrences(xml, "<failure "), 7u);
    EXPECT_EQ(occurrences(xml, "<skipped "), 2u);
}

TEST(Junit, OneSuitePerBackendInOrderThenTheCaseFiles) {
    std::string xml = junitXml(sampleReport());
    std::size_t gl = xml.find("<testsuite name=\"gl-llvmpipe\"");
    std::size_t vk = xml.find("<testsuite name=\"vk-lavapipe\"");
    std::size_t zink = xml.find("<testsuite name=\"gl-zink\"");
    std::size_t files = xml.find("<testsuite name=\"case-files\"");
    ASSERT_NE(files, std::string::npos);
    EXPECT_LT(gl, vk);
    EXPECT_LT(vk, zink);
    EXPECT_LT(zink, files);
    EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
    EXPECT_NE(xml.find("<property name=\"skipped\" value=\"EGL: no device with &quot;zink&quot; "
                       "&lt;here&gt;\"/>"),
              std::string::npos);
}

TEST(Junit, ATestcaseNamesItsBackendCaseAndTimeInSeconds) {
    std::string xml = junitXml(sampleReport());
    EXPECT_NE(xml.find("<testcase classname=\"gl-llvmpipe\" name=\"lighting.spot.cutoff "
                       "[fixed-function]\" time=\"0.0125\"/>"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<failure message=\"3 pixels outside the band\" type=\"fail\">"),
              std::string::npos);
    EXPECT_NE(xml.find("max error: 7.25 LSB"), std::string::npos);
    EXPECT_NE(xml.find("pixels outside band: 3"), std::string::npos);
    EXPECT_NE(xml.find("<failure message=\"signal 11 (SIGSEGV)\" type=\"crash\">"),
              std::string::npos);
    EXPECT_NE(xml.find("<failure message=\"unexpected-pass\" type=\"unexpected-pass\">"),
              std::string::npos);
    EXPECT_NE(xml.find("<skipped message=\"needs GL_ARB_texture_float\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<testcase classname=\"case-files\" name=\"cases/bad/oops.toml\""),
              std::string::npos);
}

TEST(Junit, EscapesEveryStringFromACaseOrADriver) {
    std::string xml = junitXml(sampleReport());
    EXPECT_EQ(xml.find(kHostileId), std::string::npos);
    EXPECT_EQ(xml.find("<script"), std::string::npos);
    EXPECT_EQ(xml.find(kHostileReason), std::string::npos);
    EXPECT_EQ(xml.find("<b>"), std::string::npos);
    EXPECT_NE(xml.find("name=\"&lt;script&gt;alert(1)&lt;/script&gt; [fixed-function]\""),
              std::string::npos);
    EXPECT_NE(xml.find("message=\"&amp;&quot;&#39;\""), std::string::npos);
    EXPECT_NE(xml.find("name=\"cases/bad/&lt;b&gt;.toml\""), std::string::npos);
    // No raw ampersand: every '&' starts a reference.
    for (std::size_t at = xml.find('&'); at != std::string::npos; at = xml.find('&', at + 1)) {
        std::string rest = xml.substr(at, 6);
        EXPECT_TRUE(rest.rfind("&amp;", 0) == 0 || rest.rfind("&lt;", 0) == 0 ||
                    rest.rfind("&gt;", 0) == 0 || rest.rfind("&quot;", 0) == 0 ||
                    rest.rfind("&#", 0) == 0)
            << rest;
    }
}

TEST(Junit, AFailureCarriesItsImagesAsJenkinsAttachments) {
    RunReport report = sampleReport();
    std::string xml = junitXml(report);
    // The vk-lavapipe failure of lighting.spot.cutoff: after its <failure>, the images.
    std::size_t at = xml.find("name=\"lighting.spot.cutoff [glsl]\"");
    ASSERT_NE(at, std::string::npos);
    std::string testcase = xml.substr(at, xml.find("</testcase>", at) - at);
    std::size_t failure = testcase.find("</failure>");
    ASSERT_NE(failure, std::string::npos);
    std::string out = testcase.substr(failure);
    for (const char* path :
         {"lighting.spot.cutoff/reference.png", "lighting.spot.cutoff/vk-lavapipe.png",
          "lighting.spot.cutoff/vk-lavapipe.heatmap.png",
          "lighting.spot.cutoff/vk-lavapipe.mask.png",
          "lighting.spot.cutoff/vk-lavapipe.zoom-heatmap.png",
          "lighting.spot.cutoff/vk-lavapipe.error.exr"})
        // One a line (the text escapes the newline as a character reference).
        EXPECT_NE(out.find("[[ATTACHMENT|" + std::string(path) + "]]&#10;"), std::string::npos)
            << path << "\n"
            << testcase;
    EXPECT_NE(out.find("<system-out>[[ATTACHMENT|"), std::string::npos);
    // With the run folder known, the paths are absolute below it (the plugin's form).
    report.runFolder = "/ci/work/run";
    EXPECT_NE(junitXml(report).find(
                  "[[ATTACHMENT|/ci/work/run/lighting.spot.cutoff/vk-lavapipe.heatmap.png]]"),
              std::string::npos);
    // A pass has none.
    std::size_t pass = xml.find("name=\"lighting.spot.cutoff [fixed-function]\"");
    ASSERT_NE(pass, std::string::npos);
    EXPECT_EQ(xml.substr(pass, xml.find('\n', pass) - pass).find("ATTACHMENT"), std::string::npos);
    // A crash without images has a failure and no empty system-out.
    std::size_t crash = xml.find("name=\"texture.bilinear [glsl]\"");
    ASSERT_NE(crash, std::string::npos);
    std::string crashCase = xml.substr(crash, xml.find("</testcase>", crash) - crash);
    EXPECT_EQ(crashCase.find("<system-out>"), std::string::npos) << crashCase;
}

TEST(Junit, AKnownFailureSaysItIsKnownAndWhy) {
    RunReport report = sampleReport();
    EXPECT_EQ(junitXml(report).find("known, in the baseline"), std::string::npos);
    CaseResult& known =
        *std::find_if(report.results.begin(), report.results.end(),
                      [](const CaseResult& r) { return r.status == Status::expectedFail; });
    known.baseline = "baseline.txt:7: the sampler rounds texels";
    EXPECT_NE(junitXml(report).find("known, in the baseline: baseline.txt:7: the sampler rounds"),
              std::string::npos);
}

TEST(Junit, AnEmptyRunIsAnEmptyTestsuites) {
    std::string xml = junitXml(RunReport{});
    EXPECT_EQ(countsIn(xml), (std::map<std::string, Counts>{{"", Counts{}}}));
    EXPECT_NE(xml.find("</testsuites>"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
