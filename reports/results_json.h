// results.json, schema 1 (DESIGN.md): the machine-readable record of a run, which CI,
// `shadecheck compare` and `shadecheck merge` read.
#pragma once

#include <string>
#include <string_view>

#include "result.h"
#include "run_report.h"

namespace shadecheck {

// The schema-1 document, pretty-printed (two-space indent), in this key order:
//   schema, tool_version, heatmap_scale_lsb, band_width_scale_lsb,
//   backends[]          name, api, driver, renderer, version,
//                       precision {subpixel_bits, subtexel_bits, filtered_value_bits,
//                         color_bits, relative_error, provoking_vertex ("last" or "first")},
//                       precision_reason: every number with its reason, as one text,
//                       precision_reasons {subpixel_bits, subtexel_bits, filtered_value_bits,
//                         color_bits, relative_error, provoking_vertex}: the reason of each
//                       (backend_info_json.h: the one codec of BackendInfo),
//                       paths[]: the ways the backend draws ("fixed-function", "glsl",
//                         "cpu"), each a row of results[] with that "path" (BackendInfo)
//   skipped_backends[]  name, reason
//   case_errors[]       path, message
//   results[]           case, backend, path, status (statusName), reason, pixels,
//                       pixels_outside_band, max_error_lsb, mean_error_lsb, exact, time_ms,
//                       case_path, summary,
//                       baseline: the baseline's "FILE:LINE: reason", only for a row it names,
//                       perturbation: a negative case's change, e.g. "... 32 -> 33", only then,
//                       images {reference, driver, heatmap, mask, analytic, band_width,
//                         zoom_reference, zoom_driver, zoom_heatmap, error_exr}: only the
//                         images that exist, and only when one does,
//                       worst_pixel {x, y, nominal[4], lo[4], hi[4], driver[4], error_lsb,
//                         cause (causeName)}: only when the case was compared (worst.x >= 0).
//   artefacts[]         case, source ("reference" or "backend path"), not_expressible (only
//                       when set), images {gouraud, phong, truth: those that exist}; unless
//                       not_expressible: gouraud_phong, and where there is a truth
//                       gouraud_truth, phong_truth {max_lsb, mean_lsb, p99_lsb, image (only
//                       when written), regions (the truth's only, when known) {silhouette,
//                       interior {pixels, max_lsb, mean_lsb, fraction_over_1_lsb},
//                       background_pixels}}, highlight_energy_lost
//   driver_differences[] case, a, b, pixels_differing, stats {as above: every pixel},
//                       within_bands[] {cause (causeName), pixels, max_lsb}: differing pixels
//                         both drivers' bands allow, by the cause of the wider band ("none":
//                         both bands are the nominal value, either integer next to it),
//                       outside_band {pixels, max_lsb, mean_lsb, p99_lsb, worst {x, y,
//                         outside ("a", "b" or "both")} only when pixels > 0}: differing
//                         pixels where one or both drivers are outside their own bands
// nominal, lo and hi are in [0, 1]; driver is 0..255. A number that is not finite is null;
// text that is not valid UTF-8 has its bad bytes replaced by U+FFFD.
std::string resultsJson(const RunReport& report);

// Reads a document that resultsJson wrote (or any schema-1 document: keys beyond "schema",
// "backends" and "results" and a result's "case", "backend" and "status" may be missing),
// so that compare and merge work on runs, not on their HTML. An error names what is wrong.
Result<RunReport> parseResultsJson(std::string_view text);

}  // namespace shadecheck
