// `shadecheck bench --quick` (ctest bench.quick): the files exist and are consistent: every
// CSV parses with its header, each backend has the rows its studies ask for, the numbers are
// finite, errors lie in [0, 255] and fractions in [0, 1], each study-a row's pixels add up
// to the image, and the page names every study and draws its plots. Never a time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "bench.h"
#include "csv_table.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

class BenchQuick : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(fs::temp_directory_path() /
                            ("shadecheck-bench-quick-" + std::to_string(::getpid())));
        fs::remove_all(*dir_);
        fs::create_directories(*dir_);
        std::string command = std::string("\"") + SHADECHECK_BINARY + "\" bench --quick --out \"" +
                              (*dir_ / "out").string() + "\" > \"" +
                              (*dir_ / "stdout.txt").string() + "\" 2>&1";
        status_ = std::system(command.c_str());
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }

    static CsvTable table(const std::string& id) {
        std::string text = readText(*dir_ / "out" / (id + ".csv"));
        Result<CsvTable> t = parseCsv(text);
        EXPECT_TRUE(t) << id << ": " << (t ? "" : t.error().message);
        return t ? *t : CsvTable{};
    }

    // The drivers the bench said started ("backend NAME: ..." lines), and the reference.
    static std::set<std::string> backends() {
        std::set<std::string> names = {"reference"};
        std::istringstream lines(readText(*dir_ / "stdout.txt"));
        for (std::string line; std::getline(lines, line);)
            if (line.rfind("backend ", 0) == 0) names.insert(line.substr(8, line.find(':') - 8));
        return names;
    }

    // Every cell of a numeric column (by its unit's name) finite, errors in [0, 255],
    // fractions in [0, 1].
    static void expectNumbers(const std::string& id, const CsvTable& t) {
        for (std::size_t c = 0; c < t.header.size(); ++c) {
            const std::string& h = t.header[c];
            bool lsb = endsWith(h, "_lsb"), fraction = h.find("fraction") != std::string::npos;
            bool numeric = lsb || fraction || endsWith(h, "_ms") || endsWith(h, "_ns") ||
                           endsWith(h, "pixels") || h == "repetitions" || h == "width" ||
                           h == "height" || h == "n1" || h == "n2" || h == "items" ||
                           h == "ratio_to_all_features";
            if (!numeric) continue;
            for (const std::vector<std::string>& row : t.rows) {
                double v = std::strtod(row[c].c_str(), nullptr);
                EXPECT_FALSE(row[c].empty()) << id << " " << h;
                EXPECT_TRUE(std::isfinite(v)) << id << " " << h << " " << row[c];
                EXPECT_GE(v, 0.0) << id << " " << h;
                if (lsb) {
                    EXPECT_LE(v, 255.0) << id << " " << h;
                }
                if (fraction) {
                    EXPECT_LE(v, 1.0) << id << " " << h;
                }
            }
        }
    }

    static std::map<std::string, std::size_t> rowsPer(const CsvTable& t, const std::string& key) {
        std::map<std::string, std::size_t> n;
        int k = t.column(key);
        EXPECT_GE(k, 0) << key;
        if (k >= 0)
            for (const std::vector<std::string>& row : t.rows) ++n[row[k]];
        return n;
    }

    static fs::path* dir_;
    static int status_;
};

fs::path* BenchQuick::dir_ = nullptr;
int BenchQuick::status_ = -1;

TEST_F(BenchQuick, ExitsZeroAndWritesEveryStudy) {
    EXPECT_EQ(status_, 0) << readText(*dir_ / "stdout.txt");
    for (const std::string& id : benchStudyIds())
        EXPECT_TRUE(fs::is_regular_file(*dir_ / "out" / (id + ".csv"))) << id;
    EXPECT_TRUE(fs::is_regular_file(*dir_ / "out" / "bench.html"));
}

TEST_F(BenchQuick, TessellationHasEveryLevelAndViewPerBackendAndItsPixelsAddUp) {
    CsvTable t = table("a_tessellation");
    for (const char* h :
         {"backend", "view", "n1", "n2", "time_ms", "interior_max_lsb", "interior_mean_lsb",
          "interior_fraction_over_1_lsb", "silhouette_max_lsb", "silhouette_fraction_over_1_lsb"})
        EXPECT_GE(t.column(h), 0) << h;
    expectNumbers("a_tessellation", t);
    // --quick: 3 segment counts, Gouraud and Phong each, for every backend that started.
    std::map<std::string, std::size_t> rows = rowsPer(t, "backend");
    for (const std::string& b : backends()) EXPECT_EQ(rows[b], 6u) << b;
    EXPECT_EQ(rows.size(), backends().size());
    for (const std::vector<std::string>& r : t.rows) {
        auto at = [&](const char* h) { return std::stod(r[t.column(h)]); };
        EXPECT_EQ(at("interior_pixels") + at("silhouette_pixels") + at("background_pixels"),
                  at("width") * at("height"));
        EXPECT_GT(at("interior_pixels"), 0.0);
        EXPECT_LE(at("interior_max_lsb"), at("max_lsb"));
    }
}

TEST_F(BenchQuick, SizesHaveTwoRowsPerBackendAndMode) {
    CsvTable t = table("b_sizes");
    EXPECT_GE(t.column("time_per_pixel_ns"), 0);
    expectNumbers("b_sizes", t);
    std::map<std::string, std::size_t> perMode;
    for (const std::vector<std::string>& r : t.rows)
        ++perMode[r[t.column("backend")] + " " + r[t.column("mode")]];
    EXPECT_EQ(perMode["reference nominal"], 2u);
    EXPECT_EQ(perMode["reference nominal + band"], 2u);
    for (const std::string& b : backends())
        if (b != "reference") {
            EXPECT_EQ(perMode[b + " render"], 2u) << b;
        }
}

TEST_F(BenchQuick, ReferenceModesHaveBothModesPerLevel) {
    CsvTable t = table("c_reference_modes");
    expectNumbers("c_reference_modes", t);
    std::map<std::string, std::size_t> modes = rowsPer(t, "mode");
    EXPECT_EQ(modes["nominal"], 2u);
    EXPECT_EQ(modes["nominal + band"], 2u);
    // The nominal image's error is its rounding: at most half an LSB.
    for (const std::vector<std::string>& r : t.rows)
        if (r[t.column("mode")] == "nominal") {
            EXPECT_LE(std::stod(r[t.column("max_lsb")]), 0.5);
        }
}

TEST_F(BenchQuick, FeaturesHaveEveryStepPerSourceAndTheLastIsTheWhole) {
    CsvTable t = table("d_features");
    expectNumbers("d_features", t);
    std::map<std::string, std::size_t> perSource;
    for (const std::vector<std::string>& r : t.rows) {
        ++perSource[r[t.column("backend")] + " " + r[t.column("mode")]];
        if (r[t.column("step_index")] == "7") {
            EXPECT_EQ(std::stod(r[t.column("ratio_to_all_features")]), 1.0);
        }
    }
    EXPECT_EQ(perSource["reference nominal"], 7u);
    EXPECT_EQ(perSource["reference nominal + band"], 7u);
    for (const std::string& b : backends())
        if (b != "reference") {
            EXPECT_EQ(perSource[b + " render"], 7u) << b;
        }
}

TEST_F(BenchQuick, StagesAreTheSixOfARun) {
    CsvTable t = table("e_stages");
    expectNumbers("e_stages", t);
    std::vector<std::string> stages;
    for (const std::vector<std::string>& r : t.rows) stages.push_back(r[t.column("stage")]);
    EXPECT_EQ(stages, (std::vector<std::string>{"parse", "geometry", "reference", "drivers",
                                                "judge", "report"}));
}

// Study f: the reference's two modes and each backend's render of the targets' torus
// (--quick: 256 x 256), each with its ratio to gl-llvmpipe's time.
TEST_F(BenchQuick, TheTargetsTorusHasTheReferenceAndEveryBackendAgainstLlvmpipe) {
    CsvTable t = table("f_target_torus");
    expectNumbers("f_target_torus", t);
    std::map<std::string, std::size_t> perSource;
    std::optional<double> llvmpipe;
    for (const std::vector<std::string>& r : t.rows) {
        ++perSource[r[t.column("backend")] + " " + r[t.column("mode")]];
        EXPECT_EQ(r[t.column("width")], "256");
        if (r[t.column("backend")] == "gl-llvmpipe") llvmpipe = std::stod(r[t.column("time_ms")]);
    }
    EXPECT_EQ(perSource["reference nominal"], 1u);
    EXPECT_EQ(perSource["reference nominal + band"], 1u);
    for (const std::string& b : backends())
        if (b != "reference") {
            EXPECT_EQ(perSource[b + " render"], 1u) << b;
        }
    ASSERT_EQ(llvmpipe.has_value(), backends().count("gl-llvmpipe") == 1);
    for (const std::vector<std::string>& r : t.rows) {
        const std::string& ratio = r[t.column("ratio_to_gl_llvmpipe")];
        if (!llvmpipe) {
            EXPECT_EQ(ratio, "");
            continue;
        }
        const double expected = std::stod(r[t.column("time_ms")]) / *llvmpipe;
        EXPECT_NEAR(std::stod(ratio), expected, 1e-9 * expected) << r[t.column("backend")];
    }
}

TEST_F(BenchQuick, ThePageNamesEveryStudyAndDrawsItsPlotsWithoutScript) {
    std::string page = readText(*dir_ / "out" / "bench.html");
    for (const std::string& id : benchStudyIds()) {
        EXPECT_NE(page.find("id=\"" + id + "\""), std::string::npos) << id;
        EXPECT_NE(page.find(id + ".csv"), std::string::npos) << id;
    }
    EXPECT_NE(page.find("<svg"), std::string::npos);
    EXPECT_NE(page.find("Pareto front"), std::string::npos);
    EXPECT_NE(page.find("Fitted order of convergence"), std::string::npos);
    EXPECT_NE(page.find("no float mode"), std::string::npos);
    EXPECT_EQ(page.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
