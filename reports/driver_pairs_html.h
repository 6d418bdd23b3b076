// The report's driver-against-driver tables: the differences both drivers' bands allow, by
// cause, apart from those one band does not (run_report.h, DriverDifference).
#pragma once

#include <functional>
#include <string>

#include "run_report.h"

namespace shadecheck {

// The matrix section's summary, one row per pair over the cases both drew; caseLink gives
// the markup that names (and links) a case. Empty without pairs.
std::string driverPairsTable(const RunReport& report,
                             const std::function<std::string(const std::string&)>& caseLink);

// One case's pairs; empty where no two drivers drew it.
std::string caseDriverDifferences(const RunReport& report, const std::string& caseId);

}  // namespace shadecheck
