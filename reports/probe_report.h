// probe.json and the probe section of a report: per backend and path, the advertised
// profile, what each probe measured (probe_measure.h), and whether the band covers it.
#pragma once

#include <string>
#include <vector>

#include "backend_info.h"
#include "probe_measure.h"
#include "result.h"

namespace shadecheck {

struct ProbeRow {
    std::string probe;  // Probe::id
    std::string kind;   // probeKindName
    std::string what;
    std::string backend;
    std::string path;
    std::string status;   // "measured", "skip", "error", "crash", "timeout"
    std::string message;  // the reason for anything but "measured"
    ProbeFigure figure;   // "measured" only
};

struct ProbeRun {
    std::vector<BackendInfo> backends;                         // those that started
    std::vector<std::pair<std::string, std::string>> skipped;  // {name, reason}
    std::vector<ProbeRow> rows;
};

// Every measured row is covered and none crashed, timed out or failed to measure.
bool probesCovered(const ProbeRun& run);

// probe.json: {"schema": 1, "backends": [BackendInfo as results.json has it
// (backend_info_json.h)], "skipped_backends": [{name, reason}], "allowances":
// {float_readback_slack}, "probes": [{probe, kind, what, backend, path, status, message,
// unit, samples, excluded, max_error, rms_error, on_grid, band_allows, outside_band,
// beyond_band, outside_weights_band and beyond_weights_band (filters), covered, note}]}.
std::string probeJson(const ProbeRun& run);

// The section: a table per backend (its profile, then a row per probe and path). Every
// string from a driver is HTML-escaped.
std::string probeSectionHtml(const ProbeRun& run);
// A page of its own around the section (probe.html, html_page.h).
std::string probePageHtml(const ProbeRun& run);

}  // namespace shadecheck
