#include "progress.h"

#include <ostream>

#include "terminal_text.h"

namespace shadecheck {

namespace {

// The updating line stays shorter than a narrow terminal, so that it never wraps (a
// wrapped line cannot be redrawn with a carriage return).
constexpr std::size_t kLineWidth = 79;

}  // namespace

std::string resultLine(const CaseResult& r) {
    std::string line = std::string(statusName(r.status)) + " " + r.backend;
    if (!r.path.empty()) line += " (" + r.path + ")";
    line += " " + r.caseId;
    if (!r.reason.empty()) line += ": " + r.reason;
    if (!r.baseline.empty()) line += " [baseline " + r.baseline + "]";
    return terminalSafe(line);
}

std::string Progress::prefix() const {
    return "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] ";
}

void Progress::caseStarted(const std::string& caseId) {
    caseId_ = caseId;
    if (updatingLine_) redraw();
}

void Progress::result(const CaseResult& r) {
    ++done_;
    if (isUnexpected(r.status)) ++failures_;
    if (!updatingLine_) {
        out_ << prefix() << resultLine(r) << std::endl;
        return;
    }
    // A pass only moves the counter; anything else stays on the screen.
    if (r.status != Status::pass)
        note(prefix() + resultLine(r));  // which redraws the updating line below it
    else
        redraw();
}

void Progress::note(const std::string& line) {
    clear();
    out_ << terminalSafe(line) << std::endl;
    if (updatingLine_ && !caseId_.empty()) redraw();
}

void Progress::finish() {
    clear();
    out_.flush();
}

void Progress::clear() {
    if (updatingLine_ && lineShown_) out_ << "\r\033[K";
    lineShown_ = false;
}

void Progress::redraw() {
    std::string line =
        prefix() + std::to_string(failures_) + " unexpected  " + terminalSafe(caseId_);
    if (line.size() > kLineWidth) {
        // Cut at a character's first byte, never inside a UTF-8 sequence.
        std::size_t cut = kLineWidth - 3;
        while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xc0) == 0x80) --cut;
        line = line.substr(0, cut) + "...";
    }
    out_ << "\r\033[K" << line << std::flush;
    lineShown_ = true;
}

}  // namespace shadecheck
