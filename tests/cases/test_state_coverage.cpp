// docs/coverage.md's state table is kept true: its keys are the [perturb] keys the code
// declares (perturbableKeys), and for every row the case exists, and the reference's image of
// the row's alternative lies outside the case's band, under the narrowest and the widest
// precision profile the suite's drivers advertise. No driver is needed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "judge.h"
#include "perturbation.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHADECHECK_SOURCE_DIR;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trim(const std::string& s) {
    std::size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The text between the first pair of backticks of a cell, or "".
std::string backticked(const std::string& cell) {
    std::size_t a = cell.find('`');
    std::size_t b = a == std::string::npos ? a : cell.find('`', a + 1);
    return b == std::string::npos ? "" : cell.substr(a + 1, b - a - 1);
}

struct StateRow {
    std::string key;          // a pattern of perturbableKeys()
    std::string caseId;       // cases/<id with / for .>.toml
    std::string alternative;  // one [perturb] entry, as TOML
    std::size_t line = 0;
};

// The rows of the table below the heading "## Every piece of state": | state | OpenGL |
// Vulkan | `key` | `case` | `alternative` |.
std::vector<StateRow> stateRows() {
    std::istringstream in(readText(kSource / "docs" / "coverage.md"));
    std::vector<StateRow> rows;
    bool inSection = false;
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        if (line.rfind("## ", 0) == 0) inSection = line.rfind("## Every piece of state", 0) == 0;
        if (!inSection || line.rfind("| ", 0) != 0) continue;
        std::vector<std::string> cells;
        std::stringstream s(line.substr(1));
        for (std::string cell; std::getline(s, cell, '|');) cells.push_back(trim(cell));
        if (cells.size() < 6 || cells[0] == "state") continue;
        rows.push_back({backticked(cells[3]), backticked(cells[4]), backticked(cells[5]), n});
    }
    return rows;
}

std::string casePath(const std::string& id) {
    std::string rel = id;
    for (char& ch : rel)
        if (ch == '.') ch = '/';
    return (kSource / "cases" / (rel + ".toml")).string();
}

TEST(StateCoverage, TheTablesKeysAreTheDeclaredKeys) {
    std::set<std::string> table, declared;
    for (const StateRow& r : stateRows()) table.insert(r.key);
    for (const std::string& k : perturbableKeys()) declared.insert(k);
    EXPECT_GE(table.size(), 30u);
    for (const std::string& k : declared)
        EXPECT_TRUE(table.count(k)) << "docs/coverage.md has no row for '" << k << "'";
    for (const std::string& k : table)
        EXPECT_TRUE(declared.count(k))
            << "docs/coverage.md names '" << k << "', which perturbableKeys() does not declare";
}

TEST(StateCoverage, EveryAlternativeIsOutsideItsCasesBand) {
    std::vector<StateRow> rows = stateRows();
    ASSERT_FALSE(rows.empty()) << "docs/coverage.md has no state table";
    PrecisionProfile narrow, wide;  // llvmpipe and lavapipe; softpipe and zink
    wide.subpixelBits = 4;
    for (const StateRow& row : rows) {
        const std::string where = "docs/coverage.md:" + std::to_string(row.line) + ": ";
        const std::string path = casePath(row.caseId);
        ASSERT_TRUE(fs::exists(path)) << where << "no case " << row.caseId;
        // The case as a negative case whose reference takes the alternative: the parser
        // checks the entry against the case as it checks a [perturb] table.
        std::string text =
            "expect = \"fail\"\n" + readText(path) + "\n[perturb]\n" + row.alternative + "\n";
        Result<Case> c = parseCaseText(text, path, row.caseId);
        ASSERT_TRUE(c.ok()) << where << formatError(c.error());
        ASSERT_EQ(c->perturbations.size(), 1u) << where;
        // The perturbation's key is the row's.
        const std::string key = keyPattern(c->perturbations[0].key);
        EXPECT_EQ(key, row.key) << where << "the alternative changes another key";
        ASSERT_TRUE(loadTextures(*c).ok()) << where;
        SceneGeometry g = buildGeometry(*c);
        std::string counts;
        for (const PrecisionProfile& profile : {narrow, wide}) {
            BandImage band = renderReference(*c, g, profile);
            Result<PixelJudgement> own = judge(band, band.nominalImage(), JudgeMode::band);
            Image alternative = renderPerturbedReference(*c, g, profile).nominalImage();
            Result<PixelJudgement> other = judge(band, alternative, JudgeMode::band);
            ASSERT_TRUE(own.ok() && other.ok()) << where;
            EXPECT_TRUE(own->pass()) << where << row.caseId << " is outside its own band";
            EXPECT_FALSE(other->pass())
                << where << row.caseId << ": " << perturbationDescription(*c)
                << " is not detected with " << profile.subpixelBits << " subpixel bits";
            counts += (counts.empty() ? "" : " / ") + std::to_string(other->pixelsOutsideBand);
        }
        std::cout << row.caseId << ": " << perturbationDescription(*c) << ": " << counts
                  << " pixels outside the band\n";
    }
}

}  // namespace
}  // namespace shadecheck
