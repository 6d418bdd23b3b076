#include "merge.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <utility>

#include "output_folder.h"
#include "report_files.h"
#include "staged_folder.h"
#include "stop_signals.h"
#include "terminal_text.h"

namespace shadecheck {

namespace fs = std::filesystem;

Result<RunReport> mergeReports(const std::vector<RunReport>& shards) {
    RunReport merged;
    if (shards.empty()) return Error{"merge needs at least one shard"};
    merged.toolVersion = shards[0].toolVersion;
    merged.heatmapScaleLsb = shards[0].heatmapScaleLsb;
    merged.bandWidthScaleLsb = shards[0].bandWidthScaleLsb;
    std::set<std::string> started, skipped, keys;
    for (const RunReport& s : shards) {
        for (const BackendInfo& b : s.backends)
            if (started.insert(b.name).second) merged.backends.push_back(b);
        for (const SkippedBackend& b : s.skippedBackends)
            if (skipped.insert(b.name).second) merged.skippedBackends.push_back(b);
        for (const CaseError& e : s.caseErrors) merged.caseErrors.push_back(e);
        for (const CaseResult& r : s.results) {
            if (!keys.insert(resultKey(r)).second)
                return Error{"the row '" + resultKey(r) +
                             "' is in two shards (shards of one run cover disjoint cases)"};
            merged.results.push_back(r);
        }
        merged.artefacts.insert(merged.artefacts.end(), s.artefacts.begin(), s.artefacts.end());
        merged.driverDifferences.insert(merged.driverDifferences.end(), s.driverDifferences.begin(),
                                        s.driverDifferences.end());
    }
    // A run writes its rows case by case, in --backends order within a case (a backend
    // that could not start included); a case lies in one shard, which keeps that order.
    std::stable_sort(merged.results.begin(), merged.results.end(),
                     [](const CaseResult& a, const CaseResult& b) { return a.caseId < b.caseId; });
    std::stable_sort(
        merged.caseErrors.begin(), merged.caseErrors.end(),
        [](const CaseError& a, const CaseError& b) { return caseFileOf(a) < caseFileOf(b); });
    // The artefacts and driver differences, case by case as a run writes them.
    auto byCase = [](const auto& a, const auto& b) { return a.caseId < b.caseId; };
    std::stable_sort(merged.artefacts.begin(), merged.artefacts.end(), byCase);
    std::stable_sort(merged.driverDifferences.begin(), merged.driverDifferences.end(), byCase);
    return merged;
}

namespace {

// A file by its device and inode: the names of one file have the same.
using FileId = std::pair<dev_t, ino_t>;

// The folder `from` copied into `to`, a name already there replaced: each of its files
// copied once, a file's further names (a run's equal images are names of one file,
// image_store.h) hard links to that copy, or copies of their own where a link cannot be
// made. `copied` holds each file's first copy.
Result<void> copyKeepingLinks(const fs::path& from, const fs::path& to,
                              std::map<FileId, fs::path>& copied) {
    std::error_code ec;
    fs::create_directories(to, ec);
    if (ec) return Error{ec.message(), {to.string()}};
    for (fs::recursive_directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path target = to / it->path().lexically_relative(from);
        if (it->is_directory(ec)) {
            fs::create_directories(target, ec);
            continue;
        }
        struct stat info {};
        if (::stat(it->path().c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
        auto [first, added] = copied.try_emplace(FileId{info.st_dev, info.st_ino}, target);
        if (!added) {
            fs::create_hard_link(first->second, target, ec);
            if (!ec) continue;
            ec.clear();  // a file system without links, or a name taken: a copy
        }
        // A name taken is replaced by a new file, never written through: it may be a link.
        std::error_code ignored;
        fs::remove(target, ignored);
        fs::copy_file(it->path(), target, ec);
        if (ec) return Error{ec.message(), {it->path().string()}};
    }
    if (ec) return Error{ec.message(), {from.string()}};
    return {};
}

// The merged run's files and the shards' images (their paths relative to the run folder
// kept, and their hard links) in `dir`.
Result<void> writeMergedRun(const std::string& dir, const RunReport& merged,
                            const std::vector<std::string>& shardDirs) {
    if (Result<void> w = writeRunFiles(dir, merged); !w) return w;
    std::map<FileId, fs::path> copied;
    for (const std::string& shard : shardDirs) {
        fs::path images = fs::path(shard) / "images";
        if (!fs::is_directory(images)) continue;
        if (Result<void> c = copyKeepingLinks(images, fs::path(dir) / "images", copied); !c)
            return c;
    }
    return {};
}

}  // namespace

int mergeRuns(const std::vector<std::string>& shardDirs, const std::string& outDir,
              std::ostream& out, std::ostream& err) {
    if (Result<void> apart = checkOutputApart(outDir, shardDirs); !apart) {
        err << formatError(apart.error()) << "\n";
        return 2;
    }
    std::vector<RunReport> shards;
    for (const std::string& dir : shardDirs) {
        Result<RunReport> r = readRunFolder(dir);
        if (!r) {
            err << formatError(r.error()) << "\n";
            return 2;
        }
        shards.push_back(std::move(*r));
    }
    Result<RunReport> merged = mergeReports(shards);
    if (!merged) {
        err << formatError(merged.error()) << "\n";
        return 2;
    }
    // Written into a temporary folder that replaces --out when complete.
    StopActions stop;
    SignalStop signals(stop);
    Result<std::unique_ptr<StagedFolder>> folder =
        StagedFolder::create(outDir, "results.json", stop);
    Result<void> written = folder ? (*folder)->write([&](const std::string& staging) {
        return writeMergedRun(staging, *merged, shardDirs);
    })
                                  : Result<void>(folder.error());
    if (written) written = (*folder)->commit();
    if (!written) {
        err << formatError(written.error()) << "\n";
        return 2;
    }
    bool unexpected = false;
    for (const CaseResult& r : merged->results) unexpected = unexpected || isUnexpected(r.status);
    out << "merged " << shardDirs.size() << " shards: " << merged->results.size() << " results"
        << (merged->caseErrors.empty()
                ? ""
                : ", " + std::to_string(merged->caseErrors.size()) + " bad case files")
        << "\nreport: " << terminalSafe(fs::absolute(fs::path(outDir) / "index.html").string())
        << "\n";
    if (!merged->caseErrors.empty()) return 2;
    return unexpected ? 1 : 0;
}

}  // namespace shadecheck
