// The report's section on negative cases (expect = "fail"): for each kind of change the
// reference was rendered with (reference/perturbation.h), the smallest change the suite's
// own cases show it detects, and per backend whether the driver image was rejected
// (expected-fail) or not. html_report.cpp places it in index.html.
#pragma once

#include <string>

#include "run_report.h"

namespace shadecheck {

// "objects.0.material.shininess 32 -> 33" -> "material.shininess"; "lights.1.position (...)
// x 1.01" -> "light.position"; "provoking_vertex last -> first" -> "provoking_vertex".
std::string perturbationKind(const std::string& perturbation);

// <section id="negative-cases">: one row per negative case, sorted by kind and case id,
// one column per backend (those that started, then those skipped), each cell the row's
// status; every text escaped. "" when the run has no negative case.
std::string negativeCasesSection(const RunReport& report);

}  // namespace shadecheck
