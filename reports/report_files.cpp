#include "report_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "atomic_file.h"
#include "html_report.h"
#include "junit.h"
#include "results_json.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

using NamedText = std::pair<std::string, std::string>;  // {file name, contents}

Result<void> writeFiles(const std::string& dir, const std::vector<NamedText>& files) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error{ec.message(), SourceLocation{dir}};
    for (const auto& [name, text] : files) {
        Result<void> w = writeFileAtomically((fs::path(dir) / name).string(), text);
        if (!w) return w;
    }
    return {};
}

}  // namespace

Result<RunReport> readRunFolder(const std::string& dir) {
    fs::path file = fs::path(dir) / "results.json";
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return Error{"cannot open (is " + dir + " a run folder?)", SourceLocation{file.string()}};
    std::stringstream s;
    s << in.rdbuf();
    Result<RunReport> r = parseResultsJson(s.str());
    if (!r) return Error{r.error().message, SourceLocation{file.string()}};
    return r;
}

Result<void> writeRunFiles(const std::string& dir, const RunReport& report) {
    std::vector<NamedText> files = {{"results.json", resultsJson(report)},
                                    {"junit.xml", junitXml(report)},
                                    {"index.html", htmlReport(report)}};
    if (report.probes) files.emplace_back("probe.json", probeJson(*report.probes));
    return writeFiles(dir, files);
}

Result<void> writeProbeFiles(const std::string& dir, const ProbeRun& run) {
    return writeFiles(dir, {{"probe.json", probeJson(run)}, {"probe.html", probePageHtml(run)}});
}

Result<void> writeCompareFiles(const std::string& dir, const Comparison& c, const std::string& runA,
                               const std::string& runB) {
    auto link = [&](const std::string& run) {
        return fs::relative(fs::absolute(fs::path(run) / "index.html"), fs::absolute(dir))
            .generic_string();
    };
    return writeFiles(dir, {{"compare.json", compareJson(c, runA, runB)},
                            {"index.html", compareHtml(c, runA, runB, link(runA), link(runB))}});
}

}  // namespace shadecheck
