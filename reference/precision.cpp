#include "precision.h"

#include <cstdio>

namespace shadecheck {
namespace {

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

void addClause(std::string& text, const std::string& number, const std::string& reason) {
    if (reason.empty()) return;
    if (!text.empty()) text += "; ";
    text += number + ": " + reason;
}

}  // namespace

std::string precisionReason(const PrecisionProfile& p) {
    const PrecisionProfile::Reasons& r = p.reasons;
    std::string text;
    addClause(text, "subpixel bits " + std::to_string(p.subpixelBits), r.subpixel);
    addClause(text, "subtexel bits " + std::to_string(p.subtexelBits), r.subtexel);
    addClause(text, "filtered value bits " + std::to_string(p.filteredValueBits), r.filteredValue);
    addClause(text, "color bits " + std::to_string(p.colorBits), r.color);
    addClause(text, "relative error " + shortNumber(p.relativeError), r.relativeError);
    addClause(text,
              std::string("provoking vertex ") +
                  (p.provokingVertex == PrecisionProfile::ProvokingVertex::last ? "last" : "first"),
              r.provokingVertex);
    return text;
}

std::string filteredValueReason(int bits) {
    if (bits == 0) return "the filtered value is taken unrounded";
    return "a filtered sample may be returned at the texture format's precision, per channel "
           "(RGB8, RGBA8: " +
           std::to_string(bits) +
           " bits), rounded either way: GL 2.1 defines the weighted average (equation 3.26) "
           "but not the precision of its arithmetic (section 2.1.1: \"We do not specify how "
           "floating-point numbers are to be represented or how operations on them are to be "
           "performed\"), nor does Vulkan's Texel Linear Filtering; a value converted to "
           "normalized fixed point may be \"one of the two unsigned binary integer values "
           "... closest\" (Vulkan, Conversion From Floating-Point to Normalized Fixed-Point); "
           "the conformance tests (dEQP's texture verifier) accept a result quantized to the "
           "format's bits";
}

std::string relativeErrorReason() {
    return "GL 2.1 section 2.1.1 (results \"accurate to about 1 part in 10^5\"), which the "
           "driver's float32 arithmetic meets";
}

PrecisionProfile::Reasons nominalReasons() {
    PrecisionProfile::Reasons r;
    const std::string nominal = "the default; this backend's image is the nominal value";
    r.subpixel = nominal;
    r.subtexel = nominal;
    r.filteredValue = nominal;
    r.color = nominal;
    r.relativeError = nominal;
    r.provokingVertex = "GL's (section 2.14.7)";
    return r;
}

}  // namespace shadecheck
