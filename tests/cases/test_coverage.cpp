// docs/coverage.md is kept true: every numbered section of the lecture (the list in
// docs/lecture-sections.txt, a copy of lecture.md's headings, since CI has no ../shared/)
// appears in its table, in order, with at least one case, and every case it names exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "case_parser.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHADECHECK_SOURCE_DIR;

std::vector<std::string> readLines(const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string trim(const std::string& s) {
    std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

struct Row {
    std::string section;
    std::vector<std::string> cases;
    std::size_t line = 0;
};

// The table's rows: "| <section> | `case.id`, `case.id` |", a section being a row whose
// first cell starts with a number and a dot ("| section | cases |" and "|---|" are skipped).
std::vector<Row> coverageRows(const std::vector<std::string>& lines) {
    std::vector<Row> rows;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.size() < 3 || l[0] != '|' || !std::isdigit(static_cast<unsigned char>(l[2])))
            continue;
        std::size_t bar = l.find(" | ", 1);
        if (bar == std::string::npos) bar = l.find('|', 1);
        Row row;
        row.section = trim(l.substr(1, bar - 1));
        row.line = i + 1;
        std::string rest = l.substr(bar);
        for (std::size_t at = rest.find('`'); at != std::string::npos;) {
            std::size_t end = rest.find('`', at + 1);
            if (end == std::string::npos) break;
            row.cases.push_back(rest.substr(at + 1, end - at - 1));
            at = rest.find('`', end + 1);
        }
        rows.push_back(row);
    }
    return rows;
}

std::vector<std::string> lectureSections() {
    std::vector<std::string> sections;
    for (const std::string& l : readLines(kSource / "docs" / "lecture-sections.txt"))
        if (!trim(l).empty()) sections.push_back(trim(l));
    return sections;
}

TEST(Coverage, SectionsAreTheLecturesInOrder) {
    std::vector<std::string> sections = lectureSections();
    ASSERT_GE(sections.size(), 10u) << "docs/lecture-sections.txt is missing or short";
    std::vector<std::string> table;
    for (const Row& r : coverageRows(readLines(kSource / "docs" / "coverage.md")))
        table.push_back(r.section);
    EXPECT_EQ(table, sections) << "docs/coverage.md's sections differ from the lecture's";
}

TEST(Coverage, EverySectionHasCasesThatExist) {
    Result<std::vector<CaseFile>> files = findCaseFiles((kSource / "cases").string());
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    std::set<std::string> ids;
    for (const CaseFile& f : *files) ids.insert(f.id);
    std::vector<Row> rows = coverageRows(readLines(kSource / "docs" / "coverage.md"));
    ASSERT_FALSE(rows.empty());
    for (const Row& r : rows) {
        EXPECT_FALSE(r.cases.empty())
            << "docs/coverage.md:" << r.line << ": section '" << r.section << "' has no case";
        for (const std::string& id : r.cases)
            EXPECT_TRUE(ids.count(id))
                << "docs/coverage.md:" << r.line << ": no case '" << id << "' in cases/";
    }
}

TEST(Coverage, EveryNegativeCaseChangesItsReference) {
    // A negative case without a [perturb] table compares the driver against its own scene:
    // it could only show that conformant drivers pass. The catalogue's all perturb.
    Result<std::vector<CaseFile>> files = findCaseFiles((kSource / "cases").string());
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    std::size_t negatives = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = parseCaseFile(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        if (c->expect != Expectation::fail) continue;
        ++negatives;
        EXPECT_FALSE(c->perturbations.empty()) << f.path << ": expect = \"fail\" without [perturb]";
    }
    EXPECT_GE(negatives, 6u);  // one kind each: shininess, cutoff, filter, position, k_q, provoking
}

// Where the lecture itself is at hand (a developer's checkout beside ../shared/), its
// numbered headings are the list's.
TEST(Coverage, SectionListIsACopyOfTheLecturesHeadings) {
    fs::path lecture = kSource.parent_path() / "shared" / "docs" / "lecture.md";
    if (!fs::exists(lecture)) GTEST_SKIP() << lecture << " is not here (CI has no ../shared/)";
    std::vector<std::string> headings;
    for (const std::string& l : readLines(lecture))
        if (l.rfind("## ", 0) == 0 && l.size() > 3 &&
            std::isdigit(static_cast<unsigned char>(l[3])))
            headings.push_back(trim(l.substr(3)));
    EXPECT_EQ(headings, lectureSections());
}

}  // namespace
}  // namespace shadecheck
