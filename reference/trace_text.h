// A pixel trace as text, for a terminal (shadecheck explain) and the report's worst-pixel box:
// stage by stage, in the words and section numbers of the GL 2.1 specification.
#pragma once

#include <array>
#include <string>

#include "band.h"
#include "judge.h"
#include "trace.h"

namespace shadecheck {

// The driver's value at the traced pixel and the judge's verdict on it.
struct DriverSample {
    std::string source;  // "gl-llvmpipe glsl"
    bool rendered = false;
    std::string problem;  // when not rendered: why (unsupported, crash, timeout, ...)
    std::array<int, 4> rgba{};
    float errorLsb = 0.f;       // judge.h: against the nominal value
    float excessLsb = 0.f;      // judge.h: beyond the band (outside when 1 or more)
    Cause cause = Cause::none;  // the bound broken, none inside
    bool outside = false;
};

// The judge's worst pixel (judge.h) as a DriverSample.
DriverSample driverSampleOf(const WorstPixel& worst, const std::string& source);

// `driver` may be null (the reference alone).
std::string traceText(const PixelTrace& trace, const DriverSample* driver);

}  // namespace shadecheck
