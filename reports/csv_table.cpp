#include "csv_table.h"

#include <charconv>
#include <cmath>

namespace shadecheck {

int CsvTable::column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

std::string csvField(const std::string& field) {
    if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
    std::string out = "\"";
    for (char ch : field) {
        if (ch == '"') out += '"';
        out += ch;
    }
    return out + "\"";
}

std::string csvText(const CsvTable& table) {
    std::string out;
    auto row = [&](const std::vector<std::string>& fields) {
        for (std::size_t i = 0; i < fields.size(); ++i)
            out += (i == 0 ? "" : ",") + csvField(fields[i]);
        out += "\r\n";
    };
    row(table.header);
    for (const std::vector<std::string>& r : table.rows) row(r);
    return out;
}

std::string csvNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc() ? std::string(buffer, end) : std::string("nan");
}

Result<CsvTable> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false, fieldStarted = false;
    int line = 1;
    auto endRow = [&] {
        row.push_back(field);
        rows.push_back(row);
        row.clear();
        field.clear();
        fieldStarted = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        char ch = text[i];
        if (quoted) {
            if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (ch == '"') {
                quoted = false;
            } else {
                if (ch == '\n') ++line;
                field += ch;
            }
            continue;
        }
        if (ch == '"' && field.empty()) {
            quoted = fieldStarted = true;
        } else if (ch == ',') {
            row.push_back(field);
            field.clear();
            fieldStarted = true;
        } else if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            endRow();
            ++i;
            ++line;
        } else if (ch == '\n') {
            endRow();
            ++line;
        } else {
            field += ch;
            fieldStarted = true;
        }
    }
    if (quoted) return Error{"an unterminated quoted field", SourceLocation{"", line, 0}};
    if (fieldStarted || !field.empty() || !row.empty()) endRow();
    if (rows.empty()) return Error{"no header row"};
    CsvTable table;
    table.header = rows.front();
    for (std::size_t r = 1; r < rows.size(); ++r) {
        if (rows[r].size() != table.header.size())
            return Error{"row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                             " fields, the header " + std::to_string(table.header.size()),
                         SourceLocation{"", static_cast<int>(r + 1), 0}};
        table.rows.push_back(rows[r]);
    }
    return table;
}

}  // namespace shadecheck
