#include "baseline.h"

#include <re2/re2.h>
#include <filesystem>

#include <fstream>
#include <sstream>

namespace shadecheck {

namespace {

bool isSpace(char ch) {
    return ch == ' ' || ch == '\t' || ch == '\r';
}

// A word of a line and the 1-based column it starts at.
struct Word {
    std::string text;
    int column = 0;
};

std::vector<Word> words(std::string_view line) {
    std::vector<Word> out;
    for (std::size_t i = 0; i < line.size();) {
        if (isSpace(line[i])) {
            ++i;
            continue;
        }
        std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        out.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
    }
    return out;
}

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && isSpace(s[b])) ++b;
    while (e > b && isSpace(s[e - 1])) --e;
    return std::string(s.substr(b, e - b));
}

}  // namespace

std::string BaselineEntry::citation() const {
    return file + ":" + std::to_string(line) + ": " + reason;
}

bool isFailure(Status s) {
    return s == Status::fail || s == Status::crash || s == Status::timeout;
}

Result<Baseline> Baseline::parse(std::string_view text, const std::string& file) {
    Baseline b;
    // The comment block above the next entry; entries that follow one another share it.
    std::string reason;
    bool lastWasComment = false;
    int lineNo = 0;
    auto error = [&](int column, const std::string& message) {
        return Error{message, {file, lineNo, column}};
    };
    std::istringstream in{std::string(text)};
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        std::vector<Word> w = words(line);
        // A blank line ends the reason; a comment line adds to it, or starts a new one
        // after an entry.
        if (w.empty()) {
            reason.clear();
            lastWasComment = false;
            continue;
        }
        if (w[0].text[0] == '#') {
            if (!lastWasComment) reason.clear();
            std::string part = trim(std::string_view(line).substr(line.find('#') + 1));
            if (!part.empty()) reason += (reason.empty() ? "" : " ") + part;
            lastWasComment = true;
            continue;
        }
        lastWasComment = false;
        BaselineEntry e;
        e.file = file;
        e.line = lineNo;
        if (w[0].text == "fail") {
            e.kind = BaselineEntry::Kind::fail;
            if (w.size() < 3 || w.size() > 4)
                return error(w[0].column, "a fail entry is 'fail CASE BACKEND [PATH]', not " +
                                              std::to_string(w.size() - 1) + " words");
            e.caseId = w[1].text;
            e.backend = w[2].text;
            if (w.size() == 4) e.path = w[3].text;
            for (const BaselineEntry& other : b.entries_)
                if (other.kind == e.kind && other.caseId == e.caseId &&
                    other.backend == e.backend && other.path == e.path)
                    return error(w[1].column, "the same failure is listed on line " +
                                                  std::to_string(other.line));
        } else if (w[0].text == "flake" || w[0].text == "skip") {
            e.kind = w[0].text == "flake" ? BaselineEntry::Kind::flake : BaselineEntry::Kind::skip;
            if (w.size() < 2)
                return error(w[0].column, "a " + w[0].text + " entry needs a regular expression");
            int column = w[1].column;
            e.pattern = trim(std::string_view(line).substr(static_cast<std::size_t>(column - 1)));
            auto regex = std::make_shared<const RE2>(e.pattern, RE2::Quiet);
            if (!regex->ok())
                return error(column,
                             "bad regular expression '" + e.pattern + "': " + regex->error());
            e.regex = std::move(regex);
        } else {
            return error(w[0].column, "unknown entry '" + w[0].text +
                                          "' (an entry is fail, flake or skip; a comment starts "
                                          "with #)");
        }
        if (reason.empty())
            return error(w[0].column, "the entry has no reason: write it in a comment line above");
        e.reason = reason;
        b.entries_.push_back(std::move(e));
    }
    return b;
}

Result<Baseline> Baseline::load(const std::string& path) {
    // A folder opens as an empty stream, and a pipe or device may never end: only a file.
    std::error_code ec;
    std::filesystem::file_type type = std::filesystem::status(path, ec).type();
    if (ec || type == std::filesystem::file_type::not_found)
        return Error{"cannot open the baseline file", {path}};
    if (type != std::filesystem::file_type::regular)
        return Error{"the baseline is not a regular file", {path}};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{"cannot open the baseline file", {path}};
    std::stringstream s;
    s << in.rdbuf();
    return parse(s.str(), path);
}

const BaselineEntry* Baseline::find(BaselineEntry::Kind kind, const CaseResult& r) const {
    std::string key = resultKey(r);
    for (const BaselineEntry& e : entries_) {
        if (e.kind != kind) continue;
        if (kind == BaselineEntry::Kind::fail) {
            if (e.caseId == r.caseId && e.backend == r.backend &&
                (e.path.empty() || e.path == r.path))
                return &e;
        } else if (RE2::PartialMatch(key, *e.regex)) {
            return &e;
        }
    }
    return nullptr;
}

const BaselineEntry* Baseline::knownFailure(const CaseResult& r) const {
    return find(BaselineEntry::Kind::fail, r);
}
const BaselineEntry* Baseline::flake(const CaseResult& r) const {
    return find(BaselineEntry::Kind::flake, r);
}
const BaselineEntry* Baseline::skip(const CaseResult& r) const {
    return find(BaselineEntry::Kind::skip, r);
}

bool applyBaseline(const Baseline& baseline, CaseResult& r) {
    // A negative case judges itself (expected-fail / unexpected-pass by its expectation).
    if (const BaselineEntry* known = baseline.knownFailure(r)) {
        if (isFailure(r.status)) {
            r.status = Status::expectedFail;
            r.baseline = known->citation();
        } else if (r.status == Status::pass) {
            r.status = Status::unexpectedPass;
            r.baseline = known->citation();
            r.reason = "listed as a known failure, but passed";
        }
        return false;
    }
    if (!isFailure(r.status)) return false;
    if (const BaselineEntry* flaky = baseline.flake(r)) {
        r.status = Status::flake;
        r.baseline = flaky->citation();
        return false;
    }
    return true;
}

}  // namespace shadecheck
