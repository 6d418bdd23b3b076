// index.html: the run as a person reads it.
#pragma once

#include <string>

#include "run_report.h"

namespace shadecheck {

// One self-contained page: inline CSS, no script, nothing fetched from the network (a
// Content-Security-Policy says so to the browser too). The images are referenced by the
// relative paths in each CaseResult, which lie in the run folder next to index.html.
//
// In order: the verdict; the case files that could not be read (file:line:col: message);
// the counts by status per backend; the cases-by-backends matrix (status and max error,
// each cell a link to its row); each backend's renderer, version and precision profile
// with its reason, and the skipped backends with theirs; how to read the images; then a
// section per case with its id and summary and, per backend, a row with the status, the
// reason, the numbers, the reference, driver, heatmap (with its magma legend) and cause
// mask images enlarged with `image-rendering: pixelated`, and the worst pixel's nominal
// value, band and driver value. Every string from a case or a driver is HTML-escaped.
std::string htmlReport(const RunReport& report);

}  // namespace shadecheck
