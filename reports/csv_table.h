// A table written as CSV (RFC 4180): a header row, then one row per measurement; a field
// with a comma, a double quote or a line break is quoted, its quotes doubled. Also read back,
// so that what bench writes can be checked as a reader sees it.
#pragma once

#include <string>
#include <vector>

#include "result.h"

namespace shadecheck {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    // The column's index, or -1.
    int column(const std::string& name) const;
};

std::string csvField(const std::string& field);

// Every row, header first, each ended by CRLF as RFC 4180 has it.
std::string csvText(const CsvTable& table);

// A number as a CSV field: the shortest text that reads back as the same double; "nan",
// "inf", "-inf" for those.
std::string csvNumber(double value);

// The text back into a table (the first row the header); an error for an unterminated quote
// or a row whose field count differs from the header's.
Result<CsvTable> parseCsv(const std::string& text);

}  // namespace shadecheck
