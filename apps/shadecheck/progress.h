// What a run prints while it runs. On a terminal: one line that updates in place (rows done
// of the total, the current case, the failures so far), with every result other than a pass
// printed above it. Elsewhere (a log, a pipe, ctest): one plain line per result.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

#include "run_report.h"

namespace shadecheck {

class Progress {
  public:
    // `totalRows` rows (results) in all; `updatingLine` for a terminal.
    Progress(std::ostream& out, bool updatingLine, std::size_t totalRows)
        : out_(out), updatingLine_(updatingLine), total_(totalRows) {}

    // A case begins.
    void caseStarted(const std::string& caseId);
    // One finished row of the current case: counted, and printed.
    void result(const CaseResult& r);
    // A line that is no result (a rerun, a measurement tag): printed whole, above the
    // updating line.
    void note(const std::string& line);
    // The run is over: the updating line is cleared.
    void finish();

    std::size_t failures() const { return failures_; }

  private:
    std::string prefix() const;
    void redraw();
    void clear();

    std::ostream& out_;
    bool updatingLine_;
    std::size_t total_;
    std::size_t done_ = 0;  // rows
    std::string caseId_;
    std::size_t failures_ = 0;
    bool lineShown_ = false;
};

// The one line a result gets: "status backend case: reason" (path too where there are
// several, and the baseline's reason for a known failure, flake or skip), made
// terminalSafe. Every line Progress prints is terminalSafe.
std::string resultLine(const CaseResult& r);

}  // namespace shadecheck
