// Reading cases from TOML files (docs/cases.md documents every key and its default).
// Every problem is reported as "file:line:col: message"; one bad file never stops a run.
#pragma once

#include <string>
#include <vector>

#include "case.h"
#include "result.h"

namespace shadecheck {

// Parses one case. On failure the error holds one line per problem found.
Result<Case> parseCaseFile(const std::string& path, const std::string& id);
// The same from text in memory (path is used only in messages).
Result<Case> parseCaseText(const std::string& text, const std::string& path, const std::string& id);

struct CaseFile {
    std::string id;  // the dotted path below the cases folder, without ".toml"
    std::string path;
};
// Every *.toml below dir, sorted by id; an error if dir cannot be read.
Result<std::vector<CaseFile>> findCaseFiles(const std::string& dir);

}  // namespace shadecheck
