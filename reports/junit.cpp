#include "junit.h"

#include <cmath>

#include "markup_escape.h"
#include "number_format.h"
#include "report_layout.h"

namespace shadecheck {
namespace {

struct Counts {
    std::size_t tests = 0, failures = 0, skipped = 0;
    double seconds = 0.0;

    void add(const Counts& o) {
        tests += o.tests, failures += o.failures, skipped += o.skipped, seconds += o.seconds;
    }
};

std::string attribute(const char* name, std::string_view value) {
    return std::string(" ") + name + "=\"" + escapeXml(value) + "\"";
}

std::string countAttributes(const Counts& c) {
    return attribute("tests", std::to_string(c.tests)) +
           attribute("failures", std::to_string(c.failures)) + attribute("errors", "0") +
           attribute("skipped", std::to_string(c.skipped)) +
           attribute("time", formatShort(std::isfinite(c.seconds) ? c.seconds : 0.0, 6));
}

double seconds(const CaseResult& r) {
    return std::isfinite(r.timeMs) && r.timeMs > 0.0 ? r.timeMs / 1000.0 : 0.0;
}

// What a failure's text says: everything a CI page needs to triage without the HTML.
std::string details(const CaseResult& r) {
    std::string text = std::string("status: ") + statusName(r.status) + "\n";
    if (!r.reason.empty()) text += "reason: " + r.reason + "\n";
    if (!r.baseline.empty()) text += "known, in the baseline: " + r.baseline + "\n";
    if (!r.perturbation.empty()) text += "reference drawn with: " + r.perturbation + "\n";
    if (!r.casePath.empty()) text += "case file: " + r.casePath + "\n";
    if (r.judgement.pixels > 0) {
        text += "pixels: " + std::to_string(r.judgement.pixels) + "\n";
        text += "pixels outside band: " + std::to_string(r.judgement.pixelsOutsideBand) + "\n";
        text += "max error: " + formatShort(r.judgement.maxErrorLsb, 3) + " LSB\n";
        text += "mean error: " + formatShort(r.judgement.meanErrorLsb, 3) + " LSB\n";
        text += std::string("exact: ") + (r.judgement.exact ? "yes" : "no") + "\n";
    }
    const WorstPixel& w = r.judgement.worst;
    if (w.x >= 0 && w.y >= 0) {
        text += "worst pixel: (" + std::to_string(w.x) + ", " + std::to_string(w.y) + "), cause " +
                causeName(w.cause) + ", error " + formatShort(w.errorLsb, 3) + " LSB\n";
        const char* channels = "RGBA";
        for (std::size_t c = 0; c < 4; ++c) {
            text += std::string("  ") + channels[c] + ": driver " + std::to_string(w.driver[c]) +
                    ", nominal " + formatShort(255.0 * w.nominal[c], 3) + ", band [" +
                    formatShort(255.0 * w.lo[c], 3) + ", " + formatShort(255.0 * w.hi[c], 3) +
                    "]\n";
        }
    }
    if (!r.driverImage.empty()) text += "driver image: " + r.driverImage + "\n";
    if (!r.maskImage.empty()) text += "cause mask: " + r.maskImage + "\n";
    return text;
}

// The Jenkins attachments convention: one [[ATTACHMENT|path]] line per image of a failure,
// the path absolute below the run folder where the report knows it, else relative to it
// (where junit.xml lies).
std::string attachments(const CaseResult& r, const std::string& runFolder) {
    std::string text;
    for (const std::string* path :
         {&r.referenceImage, &r.driverImage, &r.heatmapImage, &r.maskImage, &r.zoomDriverImage,
          &r.zoomHeatmapImage, &r.errorExr}) {
        if (!path->empty())
            text += "[[ATTACHMENT|" + (runFolder.empty() ? "" : runFolder + "/") + *path + "]]\n";
    }
    return text;
}

// The case id and, where the row names one, the path: "lighting.torus [glsl]".
std::string testName(const CaseResult& r) {
    return r.path.empty() ? r.caseId : r.caseId + " [" + r.path + "]";
}

std::string testcase(const CaseResult& r, const std::string& runFolder, Counts& counts) {
    ++counts.tests;
    counts.seconds += seconds(r);
    std::string xml = "    <testcase" + attribute("classname", r.backend) +
                      attribute("name", testName(r)) +
                      attribute("time", formatShort(seconds(r), 6));
    std::string message = r.reason.empty() ? statusName(r.status) : r.reason;
    if (isUnexpected(r.status)) {
        ++counts.failures;
        xml += ">\n      <failure" + attribute("message", message) +
               attribute("type", statusName(r.status)) + ">" + escapeXml(details(r)) +
               "</failure>\n";
        std::string files = attachments(r, runFolder);
        if (!files.empty()) xml += "      <system-out>" + escapeXml(files) + "</system-out>\n";
        xml += "    </testcase>\n";
    } else if (r.status == Status::skip) {
        ++counts.skipped;
        xml += ">\n      <skipped" + attribute("message", message) + "/>\n    </testcase>\n";
    } else if (!r.reason.empty() || r.status != Status::pass) {
        xml += ">\n      <system-out>" + escapeXml(details(r)) + "</system-out>\n    </testcase>\n";
    } else {
        xml += "/>\n";
    }
    return xml;
}

std::string property(const char* name, std::string_view value) {
    return "      <property" + attribute("name", name) + attribute("value", value) + "/>\n";
}

}  // namespace

std::string junitXml(const RunReport& report) {
    Counts total;
    std::string suites;
    for (const std::string& name : backendOrder(report)) {
        Counts counts;
        std::string cases;
        for (const CaseResult& r : report.results) {
            if (r.backend == name) cases += testcase(r, report.runFolder, counts);
        }
        std::string properties;
        for (const BackendInfo& b : report.backends) {
            if (b.name != name) continue;
            properties +=
                property("api", b.api) + property("driver", b.driver) +
                property("renderer", b.renderer) + property("version", b.version) +
                property("subpixel_bits", std::to_string(b.precision.subpixelBits)) +
                property("subtexel_bits", std::to_string(b.precision.subtexelBits)) +
                property("filtered_value_bits", std::to_string(b.precision.filteredValueBits)) +
                property("color_bits", std::to_string(b.precision.colorBits)) +
                property("precision_reason", precisionReason(b.precision));
        }
        for (const SkippedBackend& s : report.skippedBackends) {
            if (s.name == name) properties += property("skipped", s.reason);
        }
        suites += "  <testsuite" + attribute("name", name) + countAttributes(counts) + ">\n";
        if (!properties.empty())
            suites += "    <properties>\n" + properties + "    </properties>\n";
        suites += cases + "  </testsuite>\n";
        total.add(counts);
    }

    if (!report.caseErrors.empty()) {
        Counts counts;
        std::string cases;
        for (const CaseError& e : report.caseErrors) {
            ++counts.tests, ++counts.failures;
            cases += "    <testcase" + attribute("classname", "case-files") +
                     attribute("name", caseFileOf(e)) + attribute("time", "0") +
                     ">\n      <failure" + attribute("message", formatError(e)) +
                     attribute("type", "case-error") + ">" + escapeXml(formatError(e)) +
                     "</failure>\n    </testcase>\n";
        }
        suites += "  <testsuite" + attribute("name", "case-files") + countAttributes(counts) +
                  ">\n" + cases + "  </testsuite>\n";
        total.add(counts);
    }

    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" +
           attribute("name", "shadecheck") + countAttributes(total) + ">\n" + suites +
           "</testsuites>\n";
}

}  // namespace shadecheck
