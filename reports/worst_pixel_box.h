// The report's worst-pixel box: the pixel's nominal value, band and driver value, and the
// trace of how the reference arrives at it (shadecheck explain's text), collapsed.
#pragma once

#include <string>

#include "judge.h"

namespace shadecheck {

// HTML, every string escaped; "" when there is no worst pixel. `trace` may be empty.
std::string worstPixelBox(const WorstPixel& worst, const std::string& trace);

}  // namespace shadecheck
