#include "run_folder.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "html_report.h"
#include "junit.h"
#include "results_json.h"

namespace shadecheck {

std::string safeName(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_')
            ch = '_';
    return r;
}

namespace fs = std::filesystem;

Result<RunReport> readRunFolder(const std::string& dir) {
    fs::path file = fs::path(dir) / "results.json";
    std::ifstream in(file, std::ios::binary);
    if (!in) return Error{"cannot open (is " + dir + " a run folder?)", {file.string()}};
    std::stringstream s;
    s << in.rdbuf();
    Result<RunReport> r = parseResultsJson(s.str());
    if (!r) return Error{formatError(r.error()), {file.string()}};
    return r;
}

Result<void> writeRunFiles(const std::string& dir, const RunReport& report) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error{ec.message(), {dir}};
    for (const auto& [name, text] :
         {std::pair<const char*, std::string>{"results.json", resultsJson(report)},
          {"junit.xml", junitXml(report)},
          {"index.html", htmlReport(report)}}) {
        Result<void> w = writeFileAtomically((fs::path(dir) / name).string(), text);
        if (!w) return w;
    }
    return {};
}

}  // namespace shadecheck
