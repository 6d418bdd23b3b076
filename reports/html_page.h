// The frame of every page the tool writes (a run's index.html, compare's index.html,
// probe.html): one head, one style sheet (reports/assets/report.css, embedded at build time),
// and a policy under which no script runs and nothing is fetched but the run's own images,
// so that a page opens from file:// with no network.
#pragma once

#include <string>
#include <string_view>

namespace shadecheck {

// "<!DOCTYPE html>..." up to "<body>\n", then `body` (markup, already escaped), then
// "</body></html>\n". `title` is escaped.
std::string htmlPage(std::string_view title, std::string_view body);

}  // namespace shadecheck
