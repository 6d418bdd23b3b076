#include <gtest/gtest.h>

#include "negative_cases.h"

namespace shadecheck {
namespace {

CaseResult row(const std::string& caseId, const std::string& backend, Status status,
               const std::string& perturbation) {
    CaseResult r;
    r.caseId = caseId;
    r.backend = backend;
    r.status = status;
    r.perturbation = perturbation;
    return r;
}

std::size_t count(const std::string& haystack, const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t at = haystack.find(needle); at != std::string::npos;
         at = haystack.find(needle, at + needle.size()))
        ++n;
    return n;
}

TEST(NegativeCases, KindDropsListIndices) {
    EXPECT_EQ(perturbationKind("objects.0.material.shininess 32 -> 33"), "material.shininess");
    EXPECT_EQ(perturbationKind("objects.12.texture.min_filter linear -> nearest"),
              "texture.min_filter");
    EXPECT_EQ(perturbationKind("lights.3.position (1, 2, 3, 1) x 1.01"), "light.position");
    EXPECT_EQ(perturbationKind("lights.0.spot_cutoff 30 -> 31"), "light.spot_cutoff");
    EXPECT_EQ(perturbationKind("provoking_vertex last -> first"), "provoking_vertex");
}

TEST(NegativeCases, NoSectionWithoutNegativeCases) {
    RunReport report;
    report.results.push_back(row("lighting.emission", "gl-llvmpipe", Status::pass, ""));
    EXPECT_EQ(negativeCasesSection(report), "");
}

TEST(NegativeCases, OneRowPerCaseOneCellPerBackend) {
    RunReport report;
    report.backends.push_back(BackendInfo{});
    report.backends.back().name = "gl-llvmpipe";
    report.backends.push_back(BackendInfo{});
    report.backends.back().name = "vk-lavapipe";
    report.skippedBackends.push_back({"gl-zink", "no EGL"});
    const std::string shininess = "objects.0.material.shininess 32 -> 33";
    const std::string cutoff = "lights.0.spot_cutoff 30 -> 30.5";
    report.results.push_back(
        row("negative.shininess", "gl-llvmpipe", Status::expectedFail, shininess));
    report.results.push_back(
        row("negative.shininess", "vk-lavapipe", Status::unexpectedPass, shininess));
    report.results.push_back(row("negative.cutoff", "gl-llvmpipe", Status::expectedFail, cutoff));
    report.results.push_back(row("negative.cutoff", "gl-zink", Status::skip, ""));
    report.results.push_back(row("lighting.emission", "gl-llvmpipe", Status::pass, ""));

    std::string html = negativeCasesSection(report);
    EXPECT_EQ(count(html, "<section id=\"negative-cases\">"), 1u);
    ASSERT_NE(html.find("<tbody>"), std::string::npos);
    // Two negative cases; the passing case has no row.
    EXPECT_EQ(count(html.substr(html.find("<tbody>")), "<tr><th>"), 2u);
    EXPECT_EQ(html.find("lighting.emission"), std::string::npos);
    // Header: the two started backends, then the skipped one.
    std::size_t llvm = html.find("<th>gl-llvmpipe</th>");
    std::size_t lava = html.find("<th>vk-lavapipe</th>");
    std::size_t zink = html.find("<th>gl-zink</th>");
    ASSERT_NE(llvm, std::string::npos);
    ASSERT_NE(zink, std::string::npos);
    EXPECT_LT(llvm, lava);
    EXPECT_LT(lava, zink);
    // Rows sorted by kind: light.spot_cutoff before material.shininess.
    std::size_t cutoffRow = html.find("<th>light.spot_cutoff</th>");
    std::size_t shininessRow = html.find("<th>material.shininess</th>");
    ASSERT_NE(cutoffRow, std::string::npos);
    ASSERT_NE(shininessRow, std::string::npos);
    EXPECT_LT(cutoffRow, shininessRow);
    EXPECT_NE(html.find("32 -&gt; 33"), std::string::npos);  // escaped, never raw
    EXPECT_EQ(html.find("32 -> 33"), std::string::npos);
    EXPECT_EQ(count(html, "st-expected-fail"), 2u);
    EXPECT_EQ(count(html, "st-unexpected-pass"), 1u);
    EXPECT_EQ(count(html, "st-skip"), 1u);
    EXPECT_EQ(count(html, "<td class=\"muted\">-</td>"),
              2u);  // shininess on zink, cutoff on lavapipe
}

TEST(NegativeCases, EscapesCaseIdsAndBackendNames) {
    RunReport report;
    report.backends.push_back(BackendInfo{});
    report.backends.back().name = "vk-<b>";
    report.results.push_back(
        row("<script>x</script>", "vk-<b>", Status::expectedFail, "provoking_vertex \"a\" -> <i>"));
    std::string html = negativeCasesSection(report);
    EXPECT_EQ(html.find("<script>"), std::string::npos);
    EXPECT_EQ(html.find("<b>vk"), std::string::npos);
    EXPECT_EQ(html.find("<i>"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
