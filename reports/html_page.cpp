#include "html_page.h"

#include "markup_escape.h"
#include "report_css.h"

namespace shadecheck {

std::string htmlPage(std::string_view title, std::string_view body) {
    std::string page =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src "
        "'unsafe-inline'; img-src 'self' file: data:\">"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>";
    page += escapeHtml(title);
    page += "</title><style>\n";
    page += kReportCss;
    page += "</style></head><body>\n";
    page += body;
    return page + "</body></html>\n";
}

}  // namespace shadecheck
