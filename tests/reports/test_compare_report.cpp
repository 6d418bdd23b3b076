// compare's page and compare.json from a hand-built comparison: every changed row in its
// section, absent sides shown as such, every string escaped, the counts.
#include "compare_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sample_report.h"

namespace shadecheck {
namespace {

using testing::occurrences;

CaseResult row(const std::string& id, Status s, const std::string& reason = "") {
    CaseResult r;
    r.caseId = id;
    r.backend = "gl-llvmpipe";
    r.path = "glsl";
    r.status = s;
    r.reason = reason;
    return r;
}

Comparison sample() {
    Comparison c;
    CaseResult before = row("lighting.spot", Status::pass);
    CaseResult after = row("lighting.spot", Status::fail, "<script>3 of 64 outside</script>");
    after.judgement.maxErrorLsb = 2.5;
    after.judgement.pixelsOutsideBand = 3;
    c.regressions.push_back({resultKey(after), true, true, before, after});
    CaseResult fresh = row("texture.new", Status::skip, "no & reason");
    c.added.push_back({resultKey(fresh), false, true, {}, fresh});
    CaseResult gone = row("texture.gone", Status::pass);
    gone.baseline = "known.txt:3: flaky";
    c.removed.push_back({resultKey(gone), true, false, gone, {}});
    c.unchanged = 7;
    return c;
}

TEST(CompareHtml, ShowsEachChangedRowInItsSectionEscaped) {
    std::string page = compareHtml(sample(), "runs/<a>", "runs/b", "../a/index.html", "b.html");
    EXPECT_EQ(occurrences(page, "<script>"), 0u);
    EXPECT_EQ(occurrences(page, "&lt;script&gt;3 of 64 outside&lt;/script&gt;"), 1u);
    EXPECT_EQ(occurrences(page, "<code>runs/&lt;a&gt;</code>"), 1u);
    EXPECT_EQ(occurrences(page, "href=\"../a/index.html\""), 1u);
    EXPECT_EQ(occurrences(page, "3 regressions"), 0u);
    EXPECT_EQ(occurrences(page, "<p class=\"verdict bad\">1 regressions</p>"), 1u);
    // Each row after its own section's heading, and before the next one's.
    std::size_t regressions = page.find("<h2 id=\"regressions\">");
    std::size_t added = page.find("<h2 id=\"added\">");
    std::size_t removed = page.find("<h2 id=\"removed\">");
    ASSERT_NE(regressions, std::string::npos);
    ASSERT_NE(added, std::string::npos);
    ASSERT_NE(removed, std::string::npos);
    EXPECT_EQ(page.find("<h2 id=\"fixes\">"), std::string::npos);  // empty: no section
    std::size_t spot = page.find("<code>lighting.spot</code>");
    std::size_t fresh = page.find("<code>texture.new</code>");
    std::size_t gone = page.find("<code>texture.gone</code>");
    EXPECT_TRUE(regressions < spot && spot < added) << page;
    EXPECT_TRUE(added < fresh && fresh < removed) << page;
    EXPECT_TRUE(removed < gone) << page;
    // The regression's two sides, then the absent sides of the added and the removed row.
    EXPECT_NE(page.find("<span class=\"st st-pass\">pass</span>", spot), std::string::npos);
    EXPECT_LT(page.find("<span class=\"st st-fail\">fail</span>", spot), added);
    EXPECT_LT(page.find("<td class=\"n\">2.5</td>", spot), added);
    EXPECT_LT(page.find("<td class=\"muted\">absent</td>", fresh), removed);
    EXPECT_NE(page.find("<td class=\"muted\">absent</td>", gone), std::string::npos);
    EXPECT_NE(page.find("baseline known.txt:3: flaky", gone), std::string::npos);
    EXPECT_NE(page.find("no &amp; reason", fresh), std::string::npos);
    EXPECT_NE(page.find("<td>Unchanged</td><td class=\"n\">7</td>"), std::string::npos);
}

TEST(CompareHtml, NoChangesSaysSo) {
    EXPECT_NE(compareHtml(Comparison{}, "a", "b", "a", "b").find("No changes"), std::string::npos);
}

TEST(CompareJson, CountsEachListAndLeavesAnAbsentSideOut) {
    nlohmann::json j = nlohmann::json::parse(compareJson(sample(), "A", "B"));
    EXPECT_EQ(j["schema"], 1);
    EXPECT_EQ(j["run_a"], "A");
    EXPECT_EQ(j["counts"]["regressions"], 1);
    EXPECT_EQ(j["counts"]["fixes"], 0);
    EXPECT_EQ(j["counts"]["added"], 1);
    EXPECT_EQ(j["counts"]["removed"], 1);
    EXPECT_EQ(j["counts"]["unchanged"], 7);
    EXPECT_EQ(j["regressions"][0]["b"]["reason"], "<script>3 of 64 outside</script>");
    EXPECT_EQ(j["regressions"][0]["b"]["pixels_outside_band"], 3);
    EXPECT_FALSE(j["added"][0].contains("a"));
    EXPECT_FALSE(j["removed"][0].contains("b"));
    EXPECT_EQ(j["removed"][0]["a"]["baseline"], "known.txt:3: flaky");
}

}  // namespace
}  // namespace shadecheck
