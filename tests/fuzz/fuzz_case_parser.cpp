// libFuzzer target: the case parser (parseCaseText) on any text. Beyond "no crash": a case
// it accepts keeps the documented limits (case_limits.h), and every problem of a case it
// rejects is located inside the text it was given.
#include <cstddef>
#include <cstdint>
#include <string>

#include "case_limits.h"
#include "case_parser.h"

namespace {

constexpr const char* kPath = "fuzz.toml";

// Lines as an editor counts them: a last line without its newline still counts.
std::size_t lineCount(const std::string& text) {
    std::size_t lines = 0;
    for (char ch : text) lines += ch == '\n';
    return lines + (!text.empty() && text.back() != '\n');
}

// The bytes of line `line` (1-based), without its newline; 0 past the end.
std::size_t lineLength(const std::string& text, std::size_t line) {
    std::size_t begin = 0;
    for (std::size_t l = 1; l < line; ++l) {
        begin = text.find('\n', begin);
        if (begin == std::string::npos) return 0;
        ++begin;
    }
    const std::size_t end = text.find('\n', begin);
    return (end == std::string::npos ? text.size() : end) - begin;
}

// line >= 1, column >= 1, at most one line past the last, and at most one column past the
// end of its line (toml++ counts columns in code points, never more than the bytes).
bool locatedInside(const shadecheck::Error& e, const std::string& text) {
    if (e.message.empty() || !e.location || e.location->file != kPath) return false;
    const int line = e.location->line;
    const int column = e.location->column;
    if (line < 1 || column < 1) return false;
    const auto l = static_cast<std::size_t>(line);
    if (l > lineCount(text) + 1) return false;
    if (static_cast<std::size_t>(column) > lineLength(text, l) + 1) return false;
    for (const shadecheck::Error& f : e.further)
        if (!locatedInside(f, text)) return false;
    return true;
}

bool keepsLimits(const shadecheck::Case& c) {
    if (!shadecheck::limitBreaches(c).empty()) return false;
    if (c.width < 1 || c.height < 1) return false;
    if (c.objects.empty()) return false;
    return c.lights.size() <= static_cast<std::size_t>(shadecheck::kMaxLights);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    shadecheck::Result<shadecheck::Case> c = shadecheck::parseCaseText(text, kPath, "fuzz");
    if (c ? !keepsLimits(*c) : !locatedInside(c.error(), text)) __builtin_trap();
    return 0;
}
