#include "bench_page.h"

#include "html_page.h"
#include "markup_escape.h"

namespace shadecheck {

std::string benchPage(const std::vector<BenchStudy>& studies, const std::string& machine) {
    std::string body = "<header><h1>shadecheck bench: run time against error</h1><p>" +
                       escapeHtml(machine) + "</p><ul>";
    for (const BenchStudy& s : studies)
        body += "<li><a href=\"#" + escapeHtml(s.id) + "\">" + escapeHtml(s.title) + "</a></li>";
    body += "</ul></header>\n";
    for (const BenchStudy& s : studies) {
        body += "<section id=\"" + escapeHtml(s.id) + "\"><h2>" + escapeHtml(s.title) + "</h2><p>" +
                escapeHtml(s.what) + "</p>";
        for (const Plot& p : s.plots) body += "<figure>" + svgPlot(p) + "</figure>";
        if (!s.findings.empty()) {
            body += "<ul>";
            for (const std::string& f : s.findings) body += "<li>" + escapeHtml(f) + "</li>";
            body += "</ul>";
        }
        body += "<p>" + std::to_string(s.table.rows.size()) + " rows: <a href=\"" +
                escapeHtml(s.id) + ".csv\">" + escapeHtml(s.id) + ".csv</a></p></section>\n";
    }
    return htmlPage("shadecheck bench", body);
}

}  // namespace shadecheck
