// Baselines (--baseline FILE): the known failures, flakes and skips of a run, each with the
// reason written above it, in the spirit of deqp-runner's fails/flakes/skips files. The
// format is described in docs/harness.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "result.h"
#include "run_report.h"

namespace re2 {
class RE2;
}

namespace shadecheck {

// One entry of the file: what it matches and where it was written.
struct BaselineEntry {
    enum class Kind { fail, flake, skip };
    Kind kind = Kind::fail;
    // fail: the exact case id and backend, and the path or "" for any path.
    std::string caseId, backend, path;
    // flake, skip: an RE2 regular expression searched in resultKey ("case backend path"), in
    // time linear in the key.
    std::string pattern;
    std::shared_ptr<const re2::RE2> regex;
    std::string file;
    int line = 0;
    std::string reason;  // the comment lines above the entry, joined by spaces

    // "FILE:LINE: reason", the text CaseResult::baseline holds.
    std::string citation() const;
};

class Baseline {
  public:
    // Parses the text of a baseline file; `file` names it in errors ("FILE:LINE:COL: message")
    // and in citations.
    static Result<Baseline> parse(std::string_view text, const std::string& file);
    // Reads and parses a file.
    static Result<Baseline> load(const std::string& path);

    // The first entry of that kind that names this row (case, backend, path), if any.
    const BaselineEntry* knownFailure(const CaseResult& r) const;
    const BaselineEntry* flake(const CaseResult& r) const;
    const BaselineEntry* skip(const CaseResult& r) const;

    const std::vector<BaselineEntry>& entries() const { return entries_; }

  private:
    const BaselineEntry* find(BaselineEntry::Kind kind, const CaseResult& r) const;
    std::vector<BaselineEntry> entries_;
};

// A failure that does not pass the run: fail, crash or timeout.
bool isFailure(Status s);

// Applies the baseline to a judged row, in place: a known failure that failed becomes
// expected-fail, one that passed unexpected-pass, a failure that matches a flake entry
// becomes flake; each such row gets `baseline` set. Returns true when the row is a failure
// that the baseline does not explain (which the run reruns once).
bool applyBaseline(const Baseline& baseline, CaseResult& r);

}  // namespace shadecheck
