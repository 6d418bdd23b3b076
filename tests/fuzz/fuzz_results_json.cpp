// libFuzzer target: the results.json reader that compare and merge use (parseResultsJson)
// on any text. Beyond "no crash": whatever it reads, it writes back (resultsJson) as a
// document it reads again to the same report, i.e. that writes the same text.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "results_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    shadecheck::Result<shadecheck::RunReport> first = shadecheck::parseResultsJson(text);
    if (!first) {
        if (first.error().message.empty()) __builtin_trap();
        return 0;
    }
    const std::string written = shadecheck::resultsJson(*first);
    shadecheck::Result<shadecheck::RunReport> again = shadecheck::parseResultsJson(written);
    if (!again || shadecheck::resultsJson(*again) != written) __builtin_trap();
    return 0;
}
